/* inputs.c: temporal context, regression deltas and the centring of
 * audio frames. */
#include "config.h"

#include "inputs.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "utterance.h"

/* The width of the course's features: 5 frames of 12 cepstra. */
#define COURSE_COLS 60
#define COURSE_OWN_FIRST 24
#define COURSE_OWN_N 12

/* The half-width of the regression deltas' window, frames. */
#define DELTA_N 2

void
inputs_own(int cols, int *first, int *n)
{
	if (cols == COURSE_COLS) {
		*first = COURSE_OWN_FIRST;
		*n = COURSE_OWN_N;
	} else {
		*first = 0;
		*n = cols;
	}
}

void
inputs_plain(struct inputs *in, int cols)
{
	memset(in, 0, sizeof *in);
	in->raw = cols;
	in->step = 1;
	in->ahead = -1;
	inputs_own(cols, &in->own_first, &in->own_n);
}

/* The last offset of the context: +context, or the last one at or
 * under ahead. */
static int
last_offset(const struct inputs *in)
{
	int last = in->context;

	if (in->ahead >= 0 && in->ahead < in->context)
		for (last = -in->context; last + in->step <= in->ahead;
		    last += in->step)
			;
	return last;
}

int
inputs_width(const struct inputs *in)
{
	int w = in->context > 0 ? ((last_offset(in) + in->context) / in->step +
	    1) * in->own_n : in->raw;

	return w + (in->deltas ? 2 * in->own_n : 0);
}

/* The frames ahead the deltas (pass 1) and the delta-deltas (pass 2)
 * look. */
static int
delta_ahead(const struct inputs *in, int pass)
{
	int a = in->ahead < 0 ? DELTA_N : pass == 1 ? (in->ahead + 1) / 2 :
	    in->ahead / 2;

	return a < DELTA_N ? a : DELTA_N;
}

int
inputs_future(const struct inputs *in)
{
	int f = in->context > 0 ? last_offset(in) : 0;
	int d = in->deltas ? delta_ahead(in, 1) + delta_ahead(in, 2) : 0;

	if (f < 0)
		f = 0;
	return f > d ? f : d;
}

int
inputs_is_plain(const struct inputs *in)
{
	return in->context == 0 && !in->deltas && in->center == 0;
}

int
inputs_check(const struct inputs *in, struct averr *err)
{
	if (in->raw < 1 || in->own_n < 1 || in->own_first < 0 ||
	    in->own_first + in->own_n > in->raw)
		return averr_set(err, "own coefficients %d to %d of %d "
		    "columns: outside the frame", in->own_first + 1,
		    in->own_first + in->own_n, in->raw);
	if (in->step < 1 || in->context < 0 ||
	    in->context > INPUTS_MAX_CONTEXT || in->context % in->step != 0)
		return averr_set(err, "context %d:%d: the context must be 0 "
		    "to %d frames, a multiple of the step", in->context,
		    in->step, INPUTS_MAX_CONTEXT);
	if (in->ahead < -1 || in->ahead > INPUTS_MAX_CONTEXT)
		return averr_set(err, "ahead %d: -1 (no bound) to %d frames",
		    in->ahead, INPUTS_MAX_CONTEXT);
	if (in->deltas != 0 && in->deltas != 1)
		return averr_set(err, "deltas %d: 0 or 1", in->deltas);
	if (in->center < 0 || in->center > INPUTS_MAX_CENTER)
		return averr_set(err, "centring over %d utterances: 0 to %d",
		    in->center, INPUTS_MAX_CENTER);
	return 0;
}

int
inputs_equal(const struct inputs *a, const struct inputs *b)
{
	return a->raw == b->raw && a->own_first == b->own_first &&
	    a->own_n == b->own_n && a->context == b->context &&
	    (a->context == 0 || a->step == b->step) &&
	    a->deltas == b->deltas && a->center == b->center &&
	    a->ahead == b->ahead;
}

void
inputs_text(const struct inputs *in, char *buf, size_t size)
{
	const char *d = in->deltas ? "+deltas" : "",
	    *c = in->center ? "+cmn" : "";

	char a[24] = "";

	if (in->ahead >= 0)
		snprintf(a, sizeof a, " ahead %d", in->ahead);
	if (in->context > 0 && in->step > 1)
		snprintf(buf, size, "context %d:%d%s%s%s", in->context,
		    in->step, a, d, c);
	else if (in->context > 0)
		snprintf(buf, size, "context %d%s%s%s", in->context, a, d, c);
	else
		snprintf(buf, size, "raw%s%s%s", a, d, c);
}

/* Frame t + off of n frames, clamped to the set. */
static size_t
clamp(size_t t, long off, size_t n)
{
	long v = (long)t + off;

	if (v < 0)
		return 0;
	if ((size_t)v >= n)
		return n - 1;
	return (size_t)v;
}

/* Regression deltas over +-DELTA_N frames of the k columns of src
 * (n rows, stride ss, starting at column s0) into dst (stride ds, from
 * column d0), looking at most ahead frames ahead (a later frame is taken
 * to be frame t + ahead, as the end of the set is taken to go on). */
static void
deltas(const double *src, size_t ss, int s0, double *dst, size_t ds,
    int d0, int k, size_t n, int ahead)
{
	double norm = 0;

	for (int j = 1; j <= DELTA_N; j++)
		norm += 2.0 * j * j;
	for (size_t t = 0; t < n; t++)
		for (int c = 0; c < k; c++) {
			double s = 0;

			for (int j = 1; j <= DELTA_N; j++)
				s += j * (src[clamp(t, j < ahead ? j : ahead,
				    n) * ss +
				    (size_t)(s0 + c)] - src[clamp(t, -j, n) *
				    ss + (size_t)(s0 + c)]);
			dst[t * ds + (size_t)(d0 + c)] = s / norm;
		}
}

int
inputs_apply(const struct inputs *in, const struct matrix *audio,
    struct matrix *out, struct averr *err)
{
	size_t n = audio->rows, w = (size_t)inputs_width(in), raw = audio->cols;
	int col = 0;

	if (inputs_check(in, err) != 0)
		return -1;
	if (raw != (size_t)in->raw)
		return averr_set(err, "%zu audio dimensions, the inputs are "
		    "made from %d", raw, in->raw);
	if (matrix_init(out, n, w, err) != 0)
		return -1;
	if (n == 0)
		return 0;
	if (in->context == 0) {
		for (size_t t = 0; t < n; t++)
			memcpy(out->data + t * w, audio->data + t * raw,
			    raw * sizeof(double));
		col = in->raw;
	} else {
		for (long off = -in->context; off <= last_offset(in);
		    off += in->step) {
			for (size_t t = 0; t < n; t++)
				memcpy(out->data + t * w + col, audio->data +
				    clamp(t, off, n) * raw +
				    (size_t)in->own_first,
				    (size_t)in->own_n * sizeof(double));
			col += in->own_n;
		}
	}
	if (in->deltas) {
		deltas(audio->data, raw, in->own_first, out->data, w, col,
		    in->own_n, n, delta_ahead(in, 1));
		deltas(out->data, w, col, out->data, w, col + in->own_n,
		    in->own_n, n, delta_ahead(in, 2));
	}
	return 0;
}

int
inputs_center(const struct featureset *fs, int rep_len, struct matrix *audio,
    struct averr *err)
{
	size_t nf = audio->rows, cols = audio->cols;
	int *rep, nreps;
	double *sum;
	size_t *count;

	if (nf == 0)
		return 0;
	rep = malloc(nf * sizeof *rep);
	if (rep == NULL)
		return averr_set(err, "out of memory for %zu frames", nf);
	nreps = utterance_frame_reps(fs, rep_len, rep);
	sum = calloc((size_t)nreps * cols, sizeof *sum);
	count = calloc((size_t)nreps, sizeof *count);
	if (sum == NULL || count == NULL) {
		free(rep);
		free(sum);
		free(count);
		return averr_set(err, "out of memory for %d repetitions",
		    nreps);
	}
	for (size_t t = 0; t < nf; t++) {
		if (!featureset_is_speech(fs, t))
			continue;
		count[rep[t]]++;
		for (size_t c = 0; c < cols; c++)
			sum[(size_t)rep[t] * cols + c] += MATRIX_AT(audio, t, c);
	}
	for (int r = 0; r < nreps; r++)
		for (size_t c = 0; count[r] > 0 && c < cols; c++)
			sum[(size_t)r * cols + c] /= (double)count[r];
	for (size_t t = 0; t < nf; t++)
		for (size_t c = 0; count[rep[t]] > 0 && c < cols; c++)
			MATRIX_AT(audio, t, c) -= sum[(size_t)rep[t] * cols + c];
	free(rep);
	free(sum);
	free(count);
	return 0;
}

int
inputs_apply_set(const struct inputs *in, const struct featureset *fs,
    struct matrix *out, struct averr *err)
{
	struct matrix centred = { 0 };
	int rc;

	if (in->center == 0)
		return inputs_apply(in, &fs->audio, out, err);
	if (inputs_check(in, err) != 0 ||
	    matrix_copy(&centred, &fs->audio, err) != 0)
		return -1;
	/* the speech mask is the set's own, from its uncentred frames */
	rc = inputs_center(fs, in->center, &centred, err);
	if (rc == 0)
		rc = inputs_apply(in, &centred, out, err);
	matrix_free(&centred);
	return rc;
}

/* The per-repetition means of fs's speech frames, as inputs_center takes
 * them away (the same sums in the same order, so the same bits). */
static int
maker_means(struct inputs_maker *mk, struct averr *err)
{
	const struct matrix *a = &mk->fs->audio;
	size_t nf = mk->n, cols = a->cols, *count;
	int nreps;

	mk->rep = malloc((nf ? nf : 1) * sizeof *mk->rep);
	if (mk->rep == NULL)
		return averr_set(err, "out of memory for %zu frames", nf);
	nreps = nf ? utterance_frame_reps(mk->fs, mk->in.center, mk->rep) : 0;
	mk->mean = calloc((size_t)nreps * cols + 1, sizeof *mk->mean);
	mk->has = calloc((size_t)nreps + 1, 1);
	count = calloc((size_t)nreps + 1, sizeof *count);
	if (mk->mean == NULL || mk->has == NULL || count == NULL) {
		free(count);
		return averr_set(err, "out of memory for %d repetitions",
		    nreps);
	}
	for (size_t t = 0; t < nf; t++) {
		if (!featureset_is_speech(mk->fs, t))
			continue;
		count[mk->rep[t]]++;
		for (size_t c = 0; c < cols; c++)
			mk->mean[(size_t)mk->rep[t] * cols + c] +=
			    MATRIX_AT(a, t, c);
	}
	for (int r = 0; r < nreps; r++) {
		mk->has[r] = count[r] > 0;
		for (size_t c = 0; count[r] > 0 && c < cols; c++)
			mk->mean[(size_t)r * cols + c] /= (double)count[r];
	}
	free(count);
	return 0;
}

int
inputs_maker_init(struct inputs_maker *mk, const struct inputs *in,
    const struct featureset *fs, size_t max_rows, struct averr *err)
{
	size_t rows;

	memset(mk, 0, sizeof *mk);
	if (inputs_check(in, err) != 0)
		return -1;
	if (fs->audio.cols != (size_t)in->raw)
		return averr_set(err, "%zu audio dimensions, the inputs are "
		    "made from %d", fs->audio.cols, in->raw);
	mk->in = *in;
	mk->fs = fs;
	mk->n = fs->audio.rows;
	mk->max_rows = max_rows ? max_rows : 1;
	mk->width = inputs_width(in);
	/* delta-deltas reach 2 DELTA_N frames away, context in->context */
	mk->margin = in->deltas && 2 * DELTA_N > in->context ? 2 * DELTA_N :
	    in->context;
	rows = mk->max_rows + 2 * (size_t)mk->margin;
	mk->win = malloc(rows * (size_t)in->raw * sizeof *mk->win);
	mk->dwin = malloc((mk->max_rows + 2 * DELTA_N) * (size_t)in->own_n *
	    sizeof *mk->dwin);
	if (mk->win == NULL || mk->dwin == NULL ||
	    (in->center > 0 && maker_means(mk, err) != 0)) {
		inputs_maker_free(mk);
		return averr_set(err, "out of memory for the inputs of %zu "
		    "frames", mk->max_rows);
	}
	return 0;
}

void
inputs_maker_free(struct inputs_maker *mk)
{
	free(mk->rep);
	free(mk->mean);
	free(mk->has);
	free(mk->win);
	free(mk->dwin);
	memset(mk, 0, sizeof *mk);
}

/* The deltas of the own coefficients of frame t (k values into d) from
 * the rows of win (frame lo first), as deltas() makes them. */
static void
delta_row(const struct inputs_maker *mk, const double *win, size_t lo,
    size_t t, double *d)
{
	size_t raw = (size_t)mk->in.raw;
	int ahead = delta_ahead(&mk->in, 1);
	double norm = 0;

	for (int j = 1; j <= DELTA_N; j++)
		norm += 2.0 * j * j;
	for (int c = 0; c < mk->in.own_n; c++) {
		double s = 0;
		size_t col = (size_t)(mk->in.own_first + c);

		/* no further ahead than the run may look, as deltas() */
		for (int j = 1; j <= DELTA_N; j++)
			s += j * (win[(clamp(t, j < ahead ? j : ahead, mk->n) -
			    lo) * raw + col] -
			    win[(clamp(t, -j, mk->n) - lo) * raw + col]);
		d[c] = s / norm;
	}
}

void
inputs_maker_rows(struct inputs_maker *mk, size_t t0, size_t t1,
    double *out)
{
	const struct inputs *in = &mk->in;
	size_t n = mk->n, raw = (size_t)in->raw, w = (size_t)mk->width,
	    own = (size_t)in->own_n, m = (size_t)mk->margin;
	size_t lo = t0 > m ? t0 - m : 0, hi = t1 + m < n ? t1 + m : n;
	const double *win;
	int col = 0;

	if (t0 >= t1)
		return;
	/* The frames the block reaches, centred when asked. */
	if (in->center > 0) {
		for (size_t t = lo; t < hi; t++) {
			const double *a = mk->fs->audio.data + t * raw;
			double *o = mk->win + (t - lo) * raw;
			int r = mk->rep[t];

			for (size_t c = 0; c < raw; c++)
				o[c] = mk->has[r] ? a[c] - mk->mean[(size_t)r *
				    raw + c] : a[c];
		}
		win = mk->win;
	} else {
		win = mk->fs->audio.data + lo * raw;
	}
	if (in->context == 0) {
		for (size_t t = t0; t < t1; t++)
			memcpy(out + (t - t0) * w, win + (t - lo) * raw,
			    raw * sizeof(double));
		col = in->raw;
	} else {
		for (long off = -in->context; off <= last_offset(in);
		    off += in->step) {
			for (size_t t = t0; t < t1; t++)
				memcpy(out + (t - t0) * w + col, win +
				    (clamp(t, off, n) - lo) * raw +
				    (size_t)in->own_first, own *
				    sizeof(double));
			col += in->own_n;
		}
	}
	if (in->deltas) {
		size_t dlo = t0 > DELTA_N ? t0 - DELTA_N : 0,
		    dhi = t1 + DELTA_N < n ? t1 + DELTA_N : n;
		double norm = 0;
		int ahead = delta_ahead(in, 2);

		for (int j = 1; j <= DELTA_N; j++)
			norm += 2.0 * j * j;
		for (size_t t = dlo; t < dhi; t++)
			delta_row(mk, win, lo, t, mk->dwin + (t - dlo) * own);
		for (size_t t = t0; t < t1; t++) {
			double *o = out + (t - t0) * w + (size_t)col;

			memcpy(o, mk->dwin + (t - dlo) * own,
			    own * sizeof(double));
			for (size_t c = 0; c < own; c++) {
				double s = 0;

				for (int j = 1; j <= DELTA_N; j++)
					s += j * (mk->dwin[(clamp(t, j < ahead ?
					    j : ahead, n) - dlo) * own + c] -
					    mk->dwin[(clamp(t,
					    -j, n) - dlo) * own + c]);
				o[own + c] = s / norm;
			}
		}
	}
}
