/* stream.c: the front end frame by frame, as samples come. */
#include "config.h"

#include "stream.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

#include <soxr.h>

#include "libload.h"
#include "vec.h"

/*
 * A resampler from in_rate to rate Hz into *rs: the specification
 * audio_resample gives soxr_oneshot (double samples, very high quality),
 * run on one thread in the smallest DFTs, so that it gives out its
 * samples every few milliseconds of sound, not in blocks of a hundred
 * (the filter is the offline one, its output the same to rounding).
 */
static int
live_resampler(double in_rate, double rate, void **made, struct averr *err)
{
	return resampler_new(in_rate, rate, SOXR_VHQ, 1, made, err);
}

int
resampler_new(double in_rate, double rate, unsigned long recipe,
    int small_dfts, void **made, struct averr *err)
{
	soxr_io_spec_t io = soxr_io_spec(SOXR_FLOAT64_I, SOXR_FLOAT64_I);
	soxr_quality_spec_t q = soxr_quality_spec(recipe, 0);
	soxr_runtime_spec_t rt = soxr_runtime_spec(1);
	soxr_error_t e = NULL;
	soxr_t rs;

	if (small_dfts) {
		rt.log2_min_dft_size = 8;
		rt.log2_large_dft_size = 8;
	}
	rs = soxr_create(in_rate, rate, 1, &e, &io, &q, &rt);
	*made = rs;
	if (rs != NULL && e == NULL)
		return 0;
	if (rs != NULL)
		soxr_delete(rs);
	*made = NULL;
	return averr_set(err, "cannot resample %g Hz to %g Hz: %s", in_rate,
	    rate, soxr_strerror(e));
}

int
stream_fe_init(struct stream_fe *s, const struct audio_opts *o,
    double in_rate, struct averr *err)
{
	memset(s, 0, sizeof *s);
	if (o->cmn == FRONTEND_CMN_RECORDING)
		return averr_set(err, "a stream cannot take away the mean of "
		    "a whole recording: its features need cmn none or causal");
	if (!(in_rate >= AUDIO_MIN_RATE && in_rate <= AUDIO_MAX_RATE))
		return averr_set(err, "sample rate %g Hz, expected %d to %d",
		    in_rate, AUDIO_MIN_RATE, AUDIO_MAX_RATE);
	if (audio_opts_check(o, in_rate, "stream", err) != 0)
		return -1;
	s->o = *o;
	s->in_rate = in_rate;
	s->rate = o->rate > 0 ? o->rate : in_rate;
	s->dims = audio_feature_dims(o);
	s->ring_n = (size_t)(2 * o->context + 1);
	s->ring = malloc(s->ring_n * (size_t)o->coeffs * sizeof *s->ring);
	s->ring_e = malloc(s->ring_n * sizeof *s->ring_e);
	if (s->ring == NULL || s->ring_e == NULL) {
		stream_fe_free(s);
		return averr_set(err, "out of memory");
	}
	audio_cmn_init(&s->cmn, o);
	if (audio_analysis_init(&s->a, o, s->rate, err) != 0) {
		stream_fe_free(s);
		return -1;
	}
	if (s->rate != in_rate && (libload_soxr(err) != 0 ||
	    live_resampler(in_rate, s->rate, &s->rs, err) != 0)) {
		stream_fe_free(s);
		return -1;
	}
	return 0;
}

void
stream_fe_free(struct stream_fe *s)
{
	if (s->rs != NULL)
		soxr_delete(s->rs);
	audio_analysis_free(&s->a);
	free(s->x);
	free(s->tmp);
	free(s->ring);
	free(s->ring_e);
	free(s->out);
	memset(s, 0, sizeof *s);
}

double
stream_fe_frame_end_s(const struct stream_fe *s, size_t t)
{
	return (double)(audio_analysis_start(&s->a, t) + (long long)s->a.len) /
	    s->rate;
}

/* Seconds of silence the wait is measured on: the first half fills the
 * filter. */
#define WAIT_SECONDS 2

int
resampler_piece_wait(resampler_make_fn make, double in_rate, double rate,
    size_t piece, double *median_s, struct averr *err)
{
	void *made;
	soxr_t rs;
	size_t pieces, cap, nw = 0, out = 0, od;
	double *in, *buf, *wait;

	*median_s = 0;
	if (piece < 1)
		piece = 1;
	pieces = (size_t)ceil(WAIT_SECONDS * in_rate / (double)piece);
	cap = (size_t)ceil((double)piece * rate / in_rate) + 4096;
	if (make(in_rate, rate, &made, err) != 0)
		return -1;
	rs = made;
	in = calloc(piece, sizeof *in);
	buf = malloc(cap * sizeof *buf);
	wait = malloc((size_t)ceil(WAIT_SECONDS * rate + (double)cap) *
	    sizeof *wait);
	if (in == NULL || buf == NULL || wait == NULL) {
		soxr_delete(rs);
		free(in);
		free(buf);
		free(wait);
		return averr_set(err, "out of memory");
	}
	/* silence in pieces as they would come; each output sample waits
	 * from the time its own sound came until the piece that let it out
	 * (soxr gives sample j at the time j / rate of the input) */
	for (size_t i = 0; i < pieces; i++) {
		double now = (double)((i + 1) * piece) / in_rate;

		if (soxr_process(rs, in, piece, NULL, buf, cap, &od) != NULL)
			break;
		for (size_t k = 0; k < od; k++, out++)
			if (i >= pieces / 2)
				wait[nw++] = now - (double)(out + 1) / rate;
	}
	soxr_delete(rs);
	if (nw > 0) {
		qsort(wait, nw, sizeof *wait, vec_cmp_double);
		*median_s = wait[nw / 2] > 0 ? wait[nw / 2] : 0;
	}
	free(in);
	free(buf);
	free(wait);
	return 0;
}

int
stream_fe_resample_wait(const struct stream_fe *s, size_t piece,
    double *median_s, struct averr *err)
{
	*median_s = 0;
	if (s->rs == NULL)
		return 0;
	return resampler_piece_wait(live_resampler, s->in_rate, s->rate, piece,
	    median_s, err);
}

int
stream_fe_ahead(const struct stream_fe *s)
{
	return s->o.context;
}

/* Append n analysis samples, first dropping those no frame to come
 * needs. */
static int
keep_samples(struct stream_fe *s, const double *x, size_t n,
    struct averr *err)
{
	long long need = audio_analysis_start(&s->a, s->frames);

	if (need > (long long)s->x_first) {
		size_t drop = (size_t)need - s->x_first;

		if (drop > s->x_n)
			drop = s->x_n;
		memmove(s->x, s->x + drop, (s->x_n - drop) * sizeof *s->x);
		s->x_n -= drop;
		s->x_first += drop;
	}
	if (VEC_GROW(s->x, s->x_n + n, s->x_cap) != 0)
		return averr_set(err, "out of memory for %zu samples",
		    s->x_n + n);
	memcpy(s->x + s->x_n, x, n * sizeof *x);
	s->x_n += n;
	return 0;
}

/* The row of frame t from the ring (its context clamped to the frames
 * there are: the first, and once the stream ends the last), queued. */
static int
make_row(struct stream_fe *s, size_t t, struct averr *err)
{
	size_t nc = (size_t)s->o.coeffs, width = s->dims + 1;
	long long K = s->o.context;
	double *row;

	if (s->out_first > 0 && s->out_first == s->out_n)
		s->out_first = s->out_n = 0;
	if (VEC_GROW(s->out, (s->out_n + 1) * width, s->out_cap) != 0)
		return averr_set(err, "out of memory for a row");
	row = s->out + s->out_n * width;
	for (long long j = -K; j <= K; j++) {
		long long f = (long long)t + j;

		if (f < 0)
			f = 0;
		if ((size_t)f >= s->frames)
			f = (long long)s->frames - 1;
		memcpy(row + (size_t)(j + K) * nc, s->ring + ((size_t)f %
		    s->ring_n) * nc, nc * sizeof *row);
	}
	row[s->dims] = s->ring_e[t % s->ring_n];
	s->out_n++;
	s->rows++;
	return 0;
}

/* Analyse frame s->frames from the samples held, n the signal's length
 * as far as it is known. */
static void
analyse_next(struct stream_fe *s, size_t n)
{
	size_t t = s->frames, nc = (size_t)s->o.coeffs;
	double *cep = s->ring + (t % s->ring_n) * nc, *e = &s->ring_e[t %
	    s->ring_n];

	audio_analysis_frame(&s->a, s->x, s->x_first, n, t, cep, e);
	if (s->o.cmn == FRONTEND_CMN_CAUSAL)
		audio_cmn_frame(&s->cmn, cep, *e);
	s->frames++;
}

/* Make every frame and row the samples so far allow. */
static int
advance(struct stream_fe *s, struct averr *err)
{
	size_t frames = s->ended ? s->total : audio_frame_count(s->in_n,
	    s->in_rate, s->o.fps);
	/* analysis samples known to lie inside the whole signal */
	size_t safe = s->ended ? s->sig_n : (size_t)floor((double)s->in_n *
	    s->rate / s->in_rate);
	size_t have = s->x_first + s->x_n;

	if (have > safe && !s->ended)
		have = safe;
	while (s->frames < frames) {
		long long end = audio_analysis_start(&s->a, s->frames) +
		    (long long)s->a.len;

		if (!s->ended && end > (long long)have)
			break;
		/* a ring of 2K + 1 holds frames t - K .. t + K of row t */
		if (s->frames >= s->rows + s->ring_n)
			break;
		analyse_next(s, s->ended ? s->sig_n : have);
		while (s->rows + (size_t)s->o.context < s->frames)
			if (make_row(s, s->rows, err) != 0)
				return -1;
	}
	if (s->ended)
		while (s->rows < s->total)
			if (make_row(s, s->rows, err) != 0)
				return -1;
	return 0;
}

/* Run n input samples (NULL: the end) through the resampler into the
 * analysis samples. */
static int
resample(struct stream_fe *s, const double *x, size_t n, struct averr *err)
{
	size_t want = (size_t)ceil((double)n * s->rate / s->in_rate) + 1024;
	size_t used = 0;

	if (VEC_GROW(s->tmp, want, s->tmp_cap) != 0)
		return averr_set(err, "out of memory for %zu samples", want);
	for (;;) {
		size_t idone = 0, odone = 0;
		soxr_error_t e;

		e = soxr_process(s->rs, x != NULL ? x + used : NULL, n - used,
		    x != NULL ? &idone : NULL, s->tmp, s->tmp_cap, &odone);
		if (e != NULL)
			return averr_set(err, "cannot resample: %s",
			    soxr_strerror(e));
		used += idone;
		if (odone > 0 && keep_samples(s, s->tmp, odone, err) != 0)
			return -1;
		if (x != NULL && used >= n && odone < s->tmp_cap)
			return 0;
		if (x == NULL && odone == 0)
			return 0;
	}
}

int
stream_fe_push(struct stream_fe *s, const double *x, size_t n,
    struct averr *err)
{
	if (s->ended)
		return averr_set(err, "samples after the end of the stream");
	if (n == 0)
		return 0;
	if (s->in_n + n > AUDIO_MAX_SAMPLES * 64)
		return averr_set(err, "a stream of more than %zu samples",
		    AUDIO_MAX_SAMPLES * 64);
	if (s->rs != NULL) {
		if (resample(s, x, n, err) != 0)
			return -1;
	} else if (keep_samples(s, x, n, err) != 0) {
		return -1;
	}
	s->in_n += n;
	return advance(s, err);
}

int
stream_fe_end(struct stream_fe *s, struct averr *err)
{
	if (s->ended)
		return 0;
	if (s->in_n == 0)
		return averr_set(err, "no samples");
	if (s->rs != NULL && resample(s, NULL, 0, err) != 0)
		return -1;
	s->ended = 1;
	s->total = audio_frame_count(s->in_n, s->in_rate, s->o.fps);
	/* audio_resample's length: round(n * rate / in_rate), at least 1 */
	s->sig_n = s->rs != NULL ? (size_t)llround((double)s->in_n * s->rate /
	    s->in_rate) : s->in_n;
	if (s->sig_n == 0)
		s->sig_n = 1;
	/* what the resampler gave short of that length is silence, as in
	 * audio_resample */
	if (s->x_first + s->x_n < s->sig_n) {
		size_t pad = s->sig_n - s->x_first - s->x_n;

		if (VEC_GROW(s->x, s->x_n + pad, s->x_cap) != 0)
			return averr_set(err, "out of memory");
		memset(s->x + s->x_n, 0, pad * sizeof *s->x);
		s->x_n += pad;
	}
	return advance(s, err);
}

int
stream_fe_next(struct stream_fe *s, double *row, double *energy, size_t *t)
{
	size_t width = s->dims + 1;
	const double *r;

	if (s->out_first == s->out_n)
		return 0;
	r = s->out + s->out_first * width;
	memcpy(row, r, s->dims * sizeof *row);
	if (energy != NULL)
		*energy = r[s->dims];
	if (t != NULL)
		*t = s->rows - (s->out_n - s->out_first);
	s->out_first++;
	return 1;
}
