/* sync.c: coherence of the mouth opening with the sound's envelope, the
 * lag of their cross-correlation, and a null model from shifted and
 * re-paired sound. */
#include "config.h"

#include "sync.h"

#include <fftw3.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "libload.h"
#include "mesh.h"
#include "mouth.h"
#include "rig.h"
#include "vec.h"

static const double TWO_PI = 6.283185307179586476925;

void
sync_opts_default(struct sync_opts *o, double fps)
{
	o->fps = fps;
	o->segment_s = 2.0;
	o->band_lo_hz = 2.0;
	o->band_hi_hz = 7.0;
	o->max_lag_ms = 500.0;
	o->min_shift_s = 1.0;
	o->shifts = 200;
	o->pairings = 40;
}

void
sync_result_free(struct sync_result *r)
{
	free(r->utt);
	r->utt = NULL;
	r->nutt = 0;
}

/* Welch's machinery: a Hann window of nseg frames, one real FFT, and the
 * bins klo .. khi of the band. */
struct welch {
	size_t nseg, klo, nb;
	double *win, *in;
	fftw_complex *out;
	fftw_plan plan;
	double *xre, *xim;	/* the mouth segment's band bins */
};

/* Cross- and auto-spectra summed over segments, band bins only. */
struct spectra {
	double *sxx, *syy, *sre, *sim;
	size_t segments;
};

static void
welch_free(struct welch *w)
{
	if (w->plan != NULL)
		fftw_destroy_plan(w->plan);
	if (w->in != NULL)
		fftw_free(w->in);
	if (w->out != NULL)
		fftw_free(w->out);
	free(w->win);
	free(w->xre);
	free(w->xim);
	memset(w, 0, sizeof *w);
}

static int
welch_init(struct welch *w, size_t nseg, const struct sync_opts *o,
    struct averr *err)
{
	size_t khi;

	memset(w, 0, sizeof *w);
	if (libload_fftw(err) != 0)
		return -1;
	w->nseg = nseg;
	w->klo = (size_t)ceil(o->band_lo_hz * (double)nseg / o->fps);
	khi = (size_t)floor(o->band_hi_hz * (double)nseg / o->fps);
	if (khi > nseg / 2)
		khi = nseg / 2;
	if (w->klo < 1)
		w->klo = 1;
	if (khi < w->klo)
		return averr_set(err, "the band %g-%g Hz holds no frequency of "
		    "a %zu-frame segment at %g frames a second", o->band_lo_hz,
		    o->band_hi_hz, nseg, o->fps);
	w->nb = khi - w->klo + 1;
	w->win = malloc(nseg * sizeof *w->win);
	w->in = fftw_malloc(nseg * sizeof *w->in);
	w->out = fftw_malloc((nseg / 2 + 1) * sizeof *w->out);
	w->xre = malloc(w->nb * sizeof *w->xre);
	w->xim = malloc(w->nb * sizeof *w->xim);
	if (w->win == NULL || w->in == NULL || w->out == NULL ||
	    w->xre == NULL || w->xim == NULL) {
		welch_free(w);
		return averr_set(err, "out of memory");
	}
	w->plan = fftw_plan_dft_r2c_1d((int)nseg, w->in, w->out,
	    FFTW_ESTIMATE);
	if (w->plan == NULL) {
		welch_free(w);
		return averr_set(err, "cannot plan a %zu-point FFT", nseg);
	}
	for (size_t i = 0; i < nseg; i++)
		w->win[i] = 0.5 - 0.5 * cos(TWO_PI * ((double)i + 0.5) /
		    (double)nseg);
	return 0;
}

static int
spectra_init(struct spectra *s, size_t nb)
{
	s->sxx = calloc(nb, sizeof *s->sxx);
	s->syy = calloc(nb, sizeof *s->syy);
	s->sre = calloc(nb, sizeof *s->sre);
	s->sim = calloc(nb, sizeof *s->sim);
	s->segments = 0;
	return s->sxx && s->syy && s->sre && s->sim ? 0 : -1;
}

static void
spectra_zero(struct spectra *s, size_t nb)
{
	memset(s->sxx, 0, nb * sizeof *s->sxx);
	memset(s->syy, 0, nb * sizeof *s->syy);
	memset(s->sre, 0, nb * sizeof *s->sre);
	memset(s->sim, 0, nb * sizeof *s->sim);
	s->segments = 0;
}

static void
spectra_free(struct spectra *s)
{
	free(s->sxx);
	free(s->syy);
	free(s->sre);
	free(s->sim);
	memset(s, 0, sizeof *s);
}

static void
spectra_add(struct spectra *to, const struct spectra *from, size_t nb)
{
	for (size_t k = 0; k < nb; k++) {
		to->sxx[k] += from->sxx[k];
		to->syy[k] += from->syy[k];
		to->sre[k] += from->sre[k];
		to->sim[k] += from->sim[k];
	}
	to->segments += from->segments;
}

/* The windowed, mean-removed segment v[0 .. len) (len <= nseg, the rest
 * zero) through the FFT. */
static void
welch_transform(struct welch *w, const double *v, size_t len)
{
	double mean = 0;

	for (size_t i = 0; i < len; i++)
		mean += v[i];
	mean /= (double)len;
	/* a constant is exactly its mean: no rounding left to cohere */
	if (vec_constant(v, len))
		mean = v[0];
	for (size_t i = 0; i < w->nseg; i++)
		w->in[i] = i < len ? (v[i] - mean) * w->win[i] : 0;
	fftw_execute(w->plan);
}

/* Each segment's own band spectra, one after another (the segments of
 * each window in turn): units x nb each, next the one to fill. */
struct segment_spectra {
	double *sxx, *syy, *sre, *sim;
	size_t units, next;
};

/* Add the segment of len frames of the mouth at x and the sound at y;
 * with keep, keep its own spectra there too. */
static void
welch_segment(struct welch *w, const double *x, const double *y, size_t len,
    struct spectra *s, struct segment_spectra *keep)
{
	size_t at = keep != NULL ? keep->next++ * w->nb : 0;

	welch_transform(w, x, len);
	for (size_t k = 0; k < w->nb; k++) {
		w->xre[k] = w->out[w->klo + k][0];
		w->xim[k] = w->out[w->klo + k][1];
	}
	welch_transform(w, y, len);
	for (size_t k = 0; k < w->nb; k++) {
		double yr = w->out[w->klo + k][0], yi = w->out[w->klo + k][1];
		double xr = w->xre[k], xi = w->xim[k];
		double xx = xr * xr + xi * xi, yy = yr * yr + yi * yi;
		/* conj(X) Y */
		double re = xr * yr + xi * yi, im = xr * yi - xi * yr;

		s->sxx[k] += xx;
		s->syy[k] += yy;
		s->sre[k] += re;
		s->sim[k] += im;
		if (keep != NULL) {
			keep->sxx[at + k] = xx;
			keep->syy[at + k] = yy;
			keep->sre[at + k] = re;
			keep->sim[at + k] = im;
		}
	}
	s->segments++;
}

/* How many segments welch_span cuts len frames into. */
static size_t
span_segments(const struct welch *w, size_t len)
{
	size_t nseg = w->nseg, hop = nseg / 2 > 0 ? nseg / 2 : 1;

	return len <= nseg ? 1 : (len - nseg + hop - 1) / hop + 1;
}

/* Add the half-overlapping segments of len frames of x and y (the last
 * one flush with the end, so every frame is in one); with keep, keep
 * each one's spectra there. */
static void
welch_span(struct welch *w, const double *x, const double *y, size_t len,
    struct spectra *s, struct segment_spectra *keep)
{
	size_t nseg = w->nseg, count = span_segments(w, len);

	if (len <= nseg) {
		welch_segment(w, x, y, len, s, keep);
		return;
	}
	for (size_t i = 0; i < count; i++) {
		size_t off = (size_t)floor((double)i * (double)(len - nseg) /
		    (double)(count - 1) + 0.5);

		welch_segment(w, x + off, y + off, nseg, s, keep);
	}
}

/* The coherence averaged over the band bins; 0 where a signal has no
 * power (a track that does not move is in no sync). */
static double
spectra_coherence(const struct spectra *s, size_t nb)
{
	double sum = 0;

	for (size_t k = 0; k < nb; k++) {
		double d = s->sxx[k] * s->syy[k];

		if (d > 0)
			sum += (s->sre[k] * s->sre[k] + s->sim[k] * s->sim[k]) /
			    d;
	}
	return sum / (double)nb;
}

/* Cross-correlation sums over lags -maxlag .. maxlag: num[l] the sum of
 * co-deviations, cnt[l] the pairs, and the sums of squares. */
struct xcorr {
	double *num, *cnt;
	double sxx, syy, nx;
	int maxlag;
};

/* Add the window of len frames of x and y to c (means removed within
 * the window, so that slow drifts between windows do not count). */
static void
xcorr_add(struct xcorr *c, const double *x, const double *y, size_t len)
{
	double mx = 0, my = 0;

	for (size_t t = 0; t < len; t++) {
		mx += x[t];
		my += y[t];
	}
	mx /= (double)len;
	my /= (double)len;
	if (vec_constant(x, len))
		mx = x[0];
	if (vec_constant(y, len))
		my = y[0];
	for (size_t t = 0; t < len; t++) {
		c->sxx += (x[t] - mx) * (x[t] - mx);
		c->syy += (y[t] - my) * (y[t] - my);
	}
	c->nx += (double)len;
	for (int l = -c->maxlag; l <= c->maxlag; l++) {
		double sum = 0;
		size_t pairs = 0;

		for (size_t t = 0; t < len; t++) {
			long u = (long)t + l;

			if (u < 0 || u >= (long)len)
				continue;
			sum += (x[t] - mx) * (y[u] - my);
			pairs++;
		}
		c->num[l + c->maxlag] += sum;
		c->cnt[l + c->maxlag] += (double)pairs;
	}
}

/* The lag of the peak (frames, refined by a parabola through it and its
 * neighbours) and the correlation there; the lag is NaN when the
 * largest correlation is at either end of the search (a rise that goes
 * on past it is no peak). */
static void
xcorr_peak(const struct xcorr *c, double *lag, double *peak)
{
	int nl = 2 * c->maxlag + 1, best = -1;
	double norm = c->nx > 0 ? sqrt(c->sxx / c->nx * c->syy / c->nx) : 0;

	*lag = NAN;
	*peak = NAN;
	if (!(norm > 0))
		return;
	for (int i = 0; i < nl; i++)
		if (c->cnt[i] > 0 && (best < 0 || c->num[i] / c->cnt[i] >
		    c->num[best] / c->cnt[best]))
			best = i;
	if (best < 0)
		return;
	*peak = c->num[best] / c->cnt[best] / norm;
	if (c->maxlag > 0 && (best == 0 || best == nl - 1))
		return;
	*lag = best - c->maxlag;
	if (best > 0 && best < nl - 1 && c->cnt[best - 1] > 0 &&
	    c->cnt[best + 1] > 0) {
		double a = c->num[best - 1] / c->cnt[best - 1];
		double b = c->num[best] / c->cnt[best];
		double d = c->num[best + 1] / c->cnt[best + 1];
		double den = a - 2 * b + d;

		if (den < 0)
			*lag += 0.5 * (a - d) / den;
	}
}

/* Fill the null's figures of sc from its nnull values. */
static void
null_stats(struct sync_score *sc, const double *null, size_t nnull)
{
	double sum = 0, ss = 0, below = 0, ties = 0, above = 0;

	sc->nnull = nnull;
	for (size_t i = 0; i < nnull; i++)
		sum += null[i];
	sc->null_mean = sum / (double)nnull;
	for (size_t i = 0; i < nnull; i++) {
		ss += (null[i] - sc->null_mean) * (null[i] - sc->null_mean);
		if (null[i] < sc->coherence)
			below++;
		else if (null[i] == sc->coherence)
			ties++;
		if (null[i] >= sc->coherence)
			above++;
	}
	sc->null_sd = nnull > 1 ? sqrt(ss / (double)(nnull - 1)) : 0;
	if (sc->null_sd > 0)
		sc->z = (sc->coherence - sc->null_mean) / sc->null_sd;
	else
		sc->z = sc->coherence == sc->null_mean ? 0 :
		    sc->coherence > sc->null_mean ? INFINITY : -INFINITY;
	sc->percentile = 100.0 * (below + 0.5 * ties) / (double)nnull;
	sc->p = (1 + above) / (1 + (double)nnull);
}

/* Everything one measurement works with. */
struct job {
	const double *mouth, *sound;
	size_t n, nspan;
	struct sync_span *win;	/* the widened windows */
	const struct sync_opts *o;
	struct welch w;
	struct spectra one, all;
	double *shifted;	/* the sound circularly shifted */
	double *null;		/* (nspan + 1) x cap null values */
	size_t *nnull;		/* per span, then overall */
	size_t cap;
	int *still;		/* the mouth does not move in the window */
	double *coh;		/* nspan + 1 coherences of one pass */
};

static void
job_free(struct job *j)
{
	welch_free(&j->w);
	spectra_free(&j->one);
	spectra_free(&j->all);
	free(j->win);
	free(j->shifted);
	free(j->null);
	free(j->nnull);
	free(j->still);
	free(j->coh);
}

/* Utterance windows: each span widened about its middle to at least
 * minlen frames, inside the track. */
static int
make_windows(struct job *j, const struct sync_span *spans, size_t nspans,
    size_t minlen, struct averr *err)
{
	j->nspan = nspans > 0 ? nspans : 1;
	j->win = calloc(j->nspan, sizeof *j->win);
	if (j->win == NULL)
		return averr_set(err, "out of memory");
	for (size_t i = 0; i < j->nspan; i++) {
		size_t start = nspans > 0 ? spans[i].start : 0;
		size_t len = nspans > 0 ? spans[i].len : j->n;
		double mid = (double)start + (double)len / 2;

		if (start >= j->n || len == 0 || len > j->n - start)
			return averr_set(err, "utterance %zu (frames %zu+%zu) is "
			    "outside the %zu frames", i, start, len, j->n);
		if (len < minlen) {
			len = minlen < j->n ? minlen : j->n;
			mid -= (double)len / 2;
			start = mid < 0 ? 0 : (size_t)mid;
			if (start + len > j->n)
				start = j->n - len;
		}
		j->win[i].start = start;
		j->win[i].len = len;
	}
	return 0;
}

/* The coherence of every window of the mouth with sound (read at the
 * same frames) into coh[0 .. nspan), and of all pooled into coh[nspan];
 * with keep, each segment's spectra kept there. */
static void
score_windows(struct job *j, const double *sound, double *coh,
    struct segment_spectra *keep)
{
	spectra_zero(&j->all, j->w.nb);
	for (size_t i = 0; i < j->nspan; i++) {
		size_t a = j->win[i].start;

		spectra_zero(&j->one, j->w.nb);
		welch_span(&j->w, j->mouth + a, sound + a, j->win[i].len,
		    &j->one, keep);
		coh[i] = j->still[i] ? 0 : spectra_coherence(&j->one, j->w.nb);
		spectra_add(&j->all, &j->one, j->w.nb);
	}
	coh[j->nspan] = spectra_coherence(&j->all, j->w.nb);
}

static void
null_push(struct job *j, size_t row, double v)
{
	j->null[row * j->cap + j->nnull[row]++] = v;
}

/* The null from circular shifts of the whole sound by at least
 * min_shift_s either way, evenly spread. */
static void
null_shifts(struct job *j, size_t minshift)
{
	size_t span = j->n - 2 * minshift, last = (size_t)-1;
	double *coh = j->coh;

	for (int k = 0; k < j->o->shifts; k++) {
		size_t s = minshift + (j->o->shifts > 1 ? (size_t)floor(
		    (double)k * (double)span / (double)(j->o->shifts - 1) +
		    0.5) : span / 2);

		if (s == last)
			continue;
		last = s;
		for (size_t t = 0; t < j->n; t++)
			j->shifted[t] = j->sound[(t + j->n - s) % j->n];
		score_windows(j, j->shifted, coh, NULL);
		for (size_t i = 0; i <= j->nspan; i++)
			null_push(j, i, coh[i]);
	}
}

/* The null from pairing each utterance's mouth with the sound of the
 * k-th next utterance (k = 1 .. pairings), read from that utterance's
 * start; pairs closer than minshift frames are left out. The overall
 * null gets one value per k, every utterance paired. */
static void
null_pairings(struct job *j, size_t minshift)
{
	size_t m = j->nspan, kmax = m - 1;

	if ((size_t)j->o->pairings < kmax)
		kmax = (size_t)j->o->pairings;
	for (size_t k = 1; k <= kmax; k++) {
		spectra_zero(&j->all, j->w.nb);
		for (size_t i = 0; i < m; i++) {
			size_t a = j->win[i].start, len = j->win[i].len;
			size_t b = j->win[(i + k) % m].start;

			if (b + len > j->n)
				b = j->n - len;
			if ((a > b ? a - b : b - a) < minshift)
				continue;
			spectra_zero(&j->one, j->w.nb);
			welch_span(&j->w, j->mouth + a, j->sound + b, len,
			    &j->one, NULL);
			null_push(j, i, j->still[i] ? 0 :
			    spectra_coherence(&j->one, j->w.nb));
			spectra_add(&j->all, &j->one, j->w.nb);
		}
		if (j->all.segments > 0)
			null_push(j, m, spectra_coherence(&j->all, j->w.nb));
	}
}

/* The lag and peak of window i (or, with i == nspan, of all pooled). */
static int
window_lag(struct job *j, size_t i, struct sync_score *sc, struct averr *err)
{
	struct xcorr c;
	int maxlag = (int)floor(j->o->max_lag_ms * j->o->fps / 1000 + 0.5);
	size_t from = i < j->nspan ? i : 0, to = i < j->nspan ? i + 1 : j->nspan;
	double lag;

	memset(&c, 0, sizeof c);
	c.maxlag = maxlag;
	c.num = calloc((size_t)(2 * maxlag + 1), sizeof *c.num);
	c.cnt = calloc((size_t)(2 * maxlag + 1), sizeof *c.cnt);
	if (c.num == NULL || c.cnt == NULL) {
		free(c.num);
		free(c.cnt);
		return averr_set(err, "out of memory");
	}
	for (size_t k = from; k < to; k++)
		xcorr_add(&c, j->mouth + j->win[k].start,
		    j->sound + j->win[k].start, j->win[k].len);
	xcorr_peak(&c, &lag, &sc->peak_corr);
	sc->lag_ms = lag * 1000 / j->o->fps;
	free(c.num);
	free(c.cnt);
	return 0;
}

/* The Welch segment of o in frames, at least 4. */
static size_t
segment_frames(const struct sync_opts *o)
{
	size_t nseg = (size_t)floor(o->segment_s * o->fps + 0.5);

	return nseg < 4 ? 4 : nseg;
}

int
sync_score_at_null(const struct sync_score *s)
{
	return !(s->percentile >= 95);
}

int
sync_score_better(const struct sync_score *a, const struct sync_score *b)
{
	if (sync_score_at_null(a) != sync_score_at_null(b))
		return !sync_score_at_null(a);
	if (a->coherence != b->coherence)
		return a->coherence > b->coherence;
	return a->z > b->z;
}

size_t
sync_min_frames(const struct sync_opts *o)
{
	size_t nseg = segment_frames(o);
	size_t two = 2 * (size_t)ceil(o->min_shift_s * o->fps) + 1;

	return nseg > two ? nseg : two;
}

static int
check_input(const double *mouth, const double *sound, size_t n,
    const struct sync_opts *o, struct averr *err)
{
	if (!(o->fps > 0) || !(o->segment_s > 0) || o->shifts < 1 ||
	    o->pairings < 0 || !(o->max_lag_ms >= 0) ||
	    !(o->min_shift_s >= 0))
		return averr_set(err, "bad sync settings");
	if (n < sync_min_frames(o))
		return averr_set(err, "%zu frames (%.2f s) are too few: the "
		    "score needs one %g s segment and room for the null's "
		    "shifts of at least %g s either way", n, (double)n / o->fps,
		    o->segment_s, o->min_shift_s);
	for (size_t t = 0; t < n; t++)
		if (!isfinite(mouth[t]) || !isfinite(sound[t]))
			return averr_set(err, "frame %zu is not a finite number",
			    t);
	return 0;
}

static void
segment_spectra_free(struct segment_spectra *ss)
{
	free(ss->sxx);
	free(ss->syy);
	free(ss->sre);
	free(ss->sim);
}

/* Room in ss for the segments of all of j's windows. */
static int
segment_spectra_init(const struct job *j, struct segment_spectra *ss)
{
	size_t nb = j->w.nb, units = 0;

	for (size_t i = 0; i < j->nspan; i++)
		units += span_segments(&j->w, j->win[i].len);
	ss->units = units;
	ss->next = 0;
	ss->sxx = malloc(units * nb * sizeof *ss->sxx);
	ss->syy = malloc(units * nb * sizeof *ss->syy);
	ss->sre = malloc(units * nb * sizeof *ss->sre);
	ss->sim = malloc(units * nb * sizeof *ss->sim);
	return ss->sxx && ss->syy && ss->sre && ss->sim ? 0 : -1;
}

/* The spectra of every segment of every window of mouth against j's
 * sound into *ss. */
static int
segment_spectra(struct job *j, const double *mouth,
    struct segment_spectra *ss)
{
	if (segment_spectra_init(j, ss) != 0)
		return -1;
	for (size_t i = 0; i < j->nspan; i++) {
		size_t a = j->win[i].start;

		spectra_zero(&j->one, j->w.nb);
		welch_span(&j->w, mouth + a, j->sound + a, j->win[i].len,
		    &j->one, ss);
	}
	return 0;
}

/* The pooled coherence of all the segments of ss, summed in order into
 * sum. */
static double
pooled(const struct segment_spectra *ss, size_t nb, struct spectra *sum)
{
	spectra_zero(sum, nb);
	for (size_t i = 0; i < ss->units; i++) {
		size_t at = i * nb;

		for (size_t k = 0; k < nb; k++) {
			sum->sxx[k] += ss->sxx[at + k];
			sum->syy[k] += ss->syy[at + k];
			sum->sre[k] += ss->sre[at + k];
			sum->sim[k] += ss->sim[at + k];
		}
	}
	return spectra_coherence(sum, nb);
}

/* Student's t distribution's 97.5th percentile with df degrees of
 * freedom: the table's values to 30, then the Cornish-Fisher expansion
 * about the normal's (within 1e-4 there). */
static double
student_t975(size_t df)
{
	static const double table[] = { 0, 12.7062, 4.3027, 3.1824, 2.7764,
	    2.5706, 2.4469, 2.3646, 2.3060, 2.2622, 2.2281, 2.2010, 2.1788,
	    2.1604, 2.1448, 2.1314, 2.1199, 2.1098, 2.1009, 2.0930, 2.0860,
	    2.0796, 2.0739, 2.0687, 2.0639, 2.0595, 2.0555, 2.0518, 2.0484,
	    2.0452, 2.0423 };
	double z = 1.959964, v = (double)df, z2 = z * z;

	if (df < sizeof table / sizeof table[0])
		return table[df];
	return z + z * (z2 + 1) / (4 * v) + z * (5 * z2 * z2 + 16 * z2 + 3) /
	    (96 * v * v) + z * (3 * z2 * z2 * z2 + 19 * z2 * z2 + 17 * z2 -
	    15) / (384 * v * v * v);
}

/* The pooled coherence of ss with each segment left out in turn into
 * left[0 .. ss->units): the sums of all less the segment's, so that a
 * long set costs a pass, not a pass a segment. */
static void
leave_one_out(struct job *j, const struct segment_spectra *ss,
    double *left)
{
	size_t nb = j->w.nb;
	struct spectra *all = &j->all, *rest = &j->one;

	(void)pooled(ss, nb, all);
	for (size_t i = 0; i < ss->units; i++) {
		size_t at = i * nb;

		for (size_t k = 0; k < nb; k++) {
			rest->sxx[k] = all->sxx[k] - ss->sxx[at + k];
			rest->syy[k] = all->syy[k] - ss->syy[at + k];
			rest->sre[k] = all->sre[k] - ss->sre[at + k];
			rest->sim[k] = all->sim[k] - ss->sim[at + k];
		}
		left[i] = spectra_coherence(rest, nb);
	}
}

/* The jackknife's standard error from the m values of a statistic with
 * one segment left out in turn: sqrt((m - 1) / m sum (v_i - mean)^2). */
static double
jackknife_se(const double *left, size_t m)
{
	double mean = 0, ss = 0;

	for (size_t i = 0; i < m; i++)
		mean += left[i];
	mean /= (double)m;
	for (size_t i = 0; i < m; i++)
		ss += (left[i] - mean) * (left[i] - mean);
	return sqrt((double)(m - 1) / (double)m * ss);
}

/* Fisher's transform of a coherence, atanh of its magnitude, on which
 * the jackknife of one score works (the scale Thomson and Chave use:
 * near normal, and back inside 0 .. 1). */
static double
coherence_z(double c)
{
	double r = sqrt(c > 0 ? c : 0);

	return atanh(r < 1 - 1e-12 ? r : 1 - 1e-12);
}

/*
 * The interval of one score's coherence c: the jackknife over the
 * segments of ss on the transformed scale, Student's t times its
 * standard error either way, and back (tanh squared); NaN under
 * SYNC_DIFF_MIN_SEGMENTS segments. -1 when out of memory.
 */
static int
score_interval(struct job *j, const struct segment_spectra *ss,
    struct sync_score *sc)
{
	size_t m = ss->units;
	double *left, se, z = coherence_z(sc->coherence), t;

	sc->lo = sc->hi = NAN;
	if (m < SYNC_DIFF_MIN_SEGMENTS)
		return 0;
	if ((left = malloc(m * sizeof *left)) == NULL)
		return -1;
	leave_one_out(j, ss, left);
	for (size_t i = 0; i < m; i++)
		left[i] = coherence_z(left[i]);
	se = jackknife_se(left, m);
	free(left);
	t = student_t975(m - 1);
	sc->lo = z - t * se > 0 ? pow(tanh(z - t * se), 2) : 0;
	sc->hi = pow(tanh(z + t * se), 2);
	return 0;
}

/*
 * The interval of sync_diff: the jackknife over the m segments, as
 * Thomson and Chave (1991) give coherence its error: the difference with
 * each segment left out in turn, its standard error, and the difference
 * plus and minus Student's t (m - 1 degrees of freedom) times it.
 */
static int
diff_interval(struct job *j, const struct segment_spectra *sa,
    const struct segment_spectra *sb, struct sync_diff *d)
{
	size_t m = sa->units;
	double *left = malloc(m * sizeof *left);
	double *other = malloc(m * sizeof *other);

	if (left == NULL || other == NULL) {
		free(left);
		free(other);
		return -1;
	}
	leave_one_out(j, sa, left);
	leave_one_out(j, sb, other);
	for (size_t i = 0; i < m; i++)
		left[i] -= other[i];
	d->se = jackknife_se(left, m);
	free(left);
	free(other);
	d->lo = d->diff - student_t975(m - 1) * d->se;
	d->hi = d->diff + student_t975(m - 1) * d->se;
	return 0;
}

/* Check the input and set up j for mouth against sound: the windows,
 * the FFT, the two spectra sums (free j with job_free, also on
 * failure). *minshift gets the null's least shift in frames. */
static int
job_start(struct job *j, const double *mouth, const double *sound,
    size_t n, const struct sync_span *spans, size_t nspans,
    const struct sync_opts *o, size_t *minshift, struct averr *err)
{
	size_t nseg = segment_frames(o);

	memset(j, 0, sizeof *j);
	*minshift = (size_t)ceil(o->min_shift_s * o->fps);
	if (check_input(mouth, sound, n, o, err) != 0)
		return -1;
	j->mouth = mouth;
	j->sound = sound;
	j->n = n;
	j->o = o;
	if (make_windows(j, spans, nspans, 2 * nseg, err) != 0 ||
	    welch_init(&j->w, nseg, o, err) != 0)
		return -1;
	if (spectra_init(&j->one, j->w.nb) != 0 ||
	    spectra_init(&j->all, j->w.nb) != 0)
		return averr_set(err, "out of memory");
	return 0;
}

int
sync_measure(const double *mouth, const double *sound, size_t n,
    const struct sync_span *spans, size_t nspans, const struct sync_opts *o,
    struct sync_result *r, struct averr *err)
{
	struct job j;
	struct segment_spectra ss;
	size_t minshift;
	int rc = -1;

	memset(r, 0, sizeof *r);
	memset(&ss, 0, sizeof ss);
	if (job_start(&j, mouth, sound, n, spans, nspans, o, &minshift,
	    err) != 0)
		goto out;
	j.cap = (size_t)o->shifts + (size_t)o->pairings;
	if ((j.shifted = malloc(n * sizeof *j.shifted)) == NULL ||
	    (j.null = malloc((j.nspan + 1) * j.cap * sizeof *j.null)) == NULL ||
	    (j.nnull = calloc(j.nspan + 1, sizeof *j.nnull)) == NULL ||
	    (j.still = calloc(j.nspan, sizeof *j.still)) == NULL ||
	    (j.coh = calloc(j.nspan + 1, sizeof *j.coh)) == NULL ||
	    (r->utt = calloc(j.nspan, sizeof *r->utt)) == NULL) {
		averr_set(err, "out of memory");
		goto out;
	}
	r->nutt = j.nspan;
	for (size_t i = 0; i < j.nspan; i++)
		j.still[i] = vec_constant(mouth + j.win[i].start, j.win[i].len);
	if (segment_spectra_init(&j, &ss) != 0) {
		averr_set(err, "out of memory");
		goto out;
	}
	score_windows(&j, sound, j.coh, &ss);
	for (size_t i = 0; i <= j.nspan; i++) {
		struct sync_score *sc = i < j.nspan ? &r->utt[i] : &r->overall;

		sc->coherence = j.coh[i];
		sc->lo = sc->hi = NAN;
		sc->frames = i < j.nspan ? j.win[i].len : 0;
		if (window_lag(&j, i, sc, err) != 0)
			goto out;
	}
	if (score_interval(&j, &ss, &r->overall) != 0) {
		averr_set(err, "out of memory");
		goto out;
	}
	/* the overall frames: those in any window, once */
	for (size_t t = 0, i = 0, end = 0; i < j.nspan; i++) {
		t = j.win[i].start > end ? j.win[i].start : end;
		end = j.win[i].start + j.win[i].len;
		if (end > t)
			r->overall.frames += end - t;
		else
			end = t;
	}
	null_shifts(&j, minshift);
	null_pairings(&j, minshift);
	for (size_t i = 0; i <= j.nspan; i++)
		null_stats(i < j.nspan ? &r->utt[i] : &r->overall,
		    j.null + i * j.cap, j.nnull[i]);
	rc = 0;
out:
	if (rc != 0)
		sync_result_free(r);
	segment_spectra_free(&ss);
	job_free(&j);
	return rc;
}

int
sync_diff(const double *a, const double *b, const double *sound,
    size_t n, const struct sync_span *spans, size_t nspans,
    const struct sync_opts *o, struct sync_diff *d, struct averr *err)
{
	struct job j;
	struct segment_spectra sa, sb;
	size_t minshift;
	int rc = -1;

	memset(d, 0, sizeof *d);
	d->lo = d->hi = d->se = NAN;
	memset(&sa, 0, sizeof sa);
	memset(&sb, 0, sizeof sb);
	if (job_start(&j, a, sound, n, spans, nspans, o, &minshift, err) != 0 ||
	    check_input(b, sound, n, o, err) != 0)
		goto out;
	if (segment_spectra(&j, a, &sa) != 0 ||
	    segment_spectra(&j, b, &sb) != 0) {
		averr_set(err, "out of memory");
		goto out;
	}
	d->diff = pooled(&sa, j.w.nb, &j.all) - pooled(&sb, j.w.nb, &j.all);
	d->units = sa.units;
	if (d->units >= SYNC_DIFF_MIN_SEGMENTS &&
	    diff_interval(&j, &sa, &sb, d) != 0) {
		averr_set(err, "out of memory");
		goto out;
	}
	rc = 0;
out:
	segment_spectra_free(&sa);
	segment_spectra_free(&sb);
	job_free(&j);
	return rc;
}

int
sync_diff_apart(const struct sync_diff *d)
{
	return isfinite(d->lo) && isfinite(d->hi) && (d->lo > 0 || d->hi < 0);
}

void
sync_shift(const double *sound, size_t n, double shift, double *out)
{
	for (size_t t = 0; t < n; t++) {
		double u = (double)t - shift, f;
		long i;

		if (u <= 0) {
			out[t] = sound[0];
			continue;
		}
		if (u >= (double)(n - 1)) {
			out[t] = sound[n - 1];
			continue;
		}
		i = (long)floor(u);
		f = u - (double)i;
		out[t] = sound[i] * (1 - f) + sound[i + 1] * f;
	}
}

int
sync_envelope(const struct featureset *fs, double *out, const char **what,
    struct averr *err)
{
	size_t n = fs->audio.rows;
	struct frontend fe;

	if (fs->energy.rows == n && n > 0 && fs->energy.cols == 1) {
		double top = -INFINITY;

		for (size_t t = 0; t < n; t++)
			if (MATRIX_AT(&fs->energy, t, 0) > top)
				top = MATRIX_AT(&fs->energy, t, 0);
		for (size_t t = 0; t < n; t++) {
			double e = MATRIX_AT(&fs->energy, t, 0);

			/* dBFS back to the RMS amplitude */
			out[t] = pow(10, (e > top - 60 ? e : top - 60) / 20);
		}
		*what = "energy";
		return 0;
	}
	featureset_frontend(fs, &fe);
	if (fe.own < 0 || (size_t)fe.own >= fs->audio.cols)
		return averr_set(err, "%s: no energy and no cepstral column to "
		    "take the sound's envelope from", fs->name);
	for (size_t t = 0; t < n; t++)
		out[t] = MATRIX_AT(&fs->audio, t, (size_t)fe.own);
	*what = "c0";
	return 0;
}

int
sync_inner_area(const struct matrix *track, double *out, struct averr *err)
{
	struct mesh m;
	struct rig rig;
	double *xy;
	int rc = -1;

	memset(&m, 0, sizeof m);
	rig_ece417(&rig);
	rig.scale = MOUTH_SCALE;
	if (track->cols != RIG_PARAMS)
		return averr_set(err, "a track has %d values a frame, not %d",
		    (int)track->cols, RIG_PARAMS);
	if (mouth_mesh(&m, err) != 0)
		goto out;
	if (rig_check_mesh(&rig, &m, "the drawn mouth", err) != 0)
		goto out;
	if ((xy = malloc((size_t)m.nverts * 2 * sizeof *xy)) == NULL) {
		averr_set(err, "out of memory");
		goto out;
	}
	for (size_t t = 0; t < track->rows; t++) {
		double a = 0;

		rig_deform(&rig, m.xy, m.nverts, &track->data[t * RIG_PARAMS],
		    xy);
		/* the shoelace formula round the contour; its sign is the
		 * contour's direction in image coordinates (y down) */
		for (int k = 0; k < rig.ninner; k++) {
			int u = rig.inner[k], v = rig.inner[(k + 1) % rig.ninner];

			a += xy[2 * u] * xy[2 * v + 1] - xy[2 * v] * xy[2 * u + 1];
		}
		out[t] = a;
	}
	/* orient so that opening is positive: the sign of a mouth open by
	 * 5 px (the neutral one may be closed, of no area) */
	{
		double open[RIG_PARAMS] = { 0, 0, 5 }, a0 = 0, sign;

		rig_deform(&rig, m.xy, m.nverts, open, xy);
		for (int k = 0; k < rig.ninner; k++) {
			int u = rig.inner[k], v = rig.inner[(k + 1) % rig.ninner];

			a0 += xy[2 * u] * xy[2 * v + 1] - xy[2 * v] * xy[2 * u + 1];
		}
		sign = a0 < 0 ? -1 : 1;
		for (size_t t = 0; t < track->rows; t++)
			out[t] = fmax(0, sign * out[t] / 2);
	}
	free(xy);
	rc = 0;
out:
	mesh_free(&m);
	rig_free(&rig);
	return rc;
}
