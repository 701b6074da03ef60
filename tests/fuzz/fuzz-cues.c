/* fuzz-cues.c: the mouth cue reader of import cues (Rhubarb TSV and JSON,
 * Moho/Papagayo switch data) on any bytes, and the visual track of what
 * it reads. */
#include "config.h"

#include "fuzz.h"

#include <math.h>
#include <string.h>

#include "cueread.h"
#include "matrix.h"

/* The most frames a run makes a track of, to keep each run quick. */
#define FUZZ_CUES_FRAMES 100000

/* What reads is cues one after another, each of a shape, ending at end. */
static void
check_cues(const struct cue *c, size_t n, double end)
{
	if (n == 0 || n > CUEREAD_MAX_CUES || !isfinite(end))
		abort();
	for (size_t k = 0; k < n; k++) {
		if (!isfinite(c[k].start) || !isfinite(c[k].end) ||
		    c[k].start < 0 || !(c[k].end > c[k].start) ||
		    c[k].shape == '\0' || strchr("ABCDEFGHX", c[k].shape) == NULL)
			abort();
		if (k + 1 < n && fabs(c[k + 1].start - c[k].end) > 1e-6)
			abort();
	}
	if (c[n - 1].end != end)
		abort();
}

/* The cues of text at fps, read as import cues reads them. */
static void
one(const char *text, double fps)
{
	struct cue *c = NULL;
	struct matrix track;
	struct averr err;
	enum cueread_kind kind;
	size_t n = 0, frames;
	double end = 0;

	if (cueread_parse(text, "fuzz.cues", fps, &c, &n, &end, &kind, NULL,
	    &err) != 0) {
		/* One line naming the file. */
		if (strchr(err.msg, '\n') != NULL ||
		    strncmp(err.msg, "fuzz.cues: ", 11) != 0)
			abort();
		return;
	}
	if (strlen(cueread_kind_name(kind)) == 0)
		abort();
	check_cues(c, n, end);
	/* Its track, as import cues makes it without a sound. */
	if (end * fps <= (double)FUZZ_CUES_FRAMES) {
		frames = (size_t)ceil((end - fmin(0.005, 0.5 / fps)) * fps -
		    1e-6);
		if (frames == 0)
			frames = 1;
		if (cueread_track(c, n, fps, frames, &track, &err) != 0)
			abort();
		if (track.rows != frames || track.cols != 3 ||
		    !matrix_all_finite(&track, NULL, NULL))
			abort();
		matrix_free(&track);
	}
	free(c);
}

int
fuzz_cues(const uint8_t *data, size_t size)
{
	char *text;

	/* import cues refuses a NUL byte before it parses. */
	if (memchr(data, '\0', size) != NULL)
		return 0;
	text = malloc(size + 1);
	if (text == NULL)
		return 0;
	if (size > 0)
		memcpy(text, data, size);
	text[size] = '\0';
	/* The default rates (switch data's 24, the others' 30), and the
	 * ends of --fps's range. */
	one(text, 24);
	one(text, 30);
	one(text, 1000);
	one(text, 0.5);
	free(text);
	return 0;
}

FUZZ_ENTRY(fuzz_cues)
