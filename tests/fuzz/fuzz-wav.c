/* fuzz-wav.c: the sound file reader (libsndfile) and the features on any bytes. */
#include "config.h"

#include "fuzz.h"

#include <math.h>
#include <stdlib.h>

#include "audio.h"

int
fuzz_wav(const uint8_t *data, size_t size)
{
	struct audio_signal s;
	struct audio_opts o;
	struct matrix f;
	struct averr err;

	if (audio_decode(data, size, "fuzz.wav", &s, &err) != 0)
		return 0;
	/* What reads has finite samples at an allowed rate. */
	if (s.n == 0 || s.rate < AUDIO_MIN_RATE || s.rate > AUDIO_MAX_RATE)
		abort();
	for (size_t i = 0; i < s.n; i++)
		if (!isfinite(s.x[i]))
			abort();
	/* Its features are finite, one row per frame (short files only, to
	 * keep each run quick). */
	audio_opts_default(&o);
	if (s.n <= 200000 && audio_features(&s, &o, &f, &err) == 0) {
		if (f.rows != audio_frame_count(s.n, s.rate, o.fps) ||
		    !matrix_all_finite(&f, NULL, NULL))
			abort();
		matrix_free(&f);
	}
	audio_signal_free(&s);
	return 0;
}

FUZZ_ENTRY(fuzz_wav)
