/* livetrack.c: the visual track of a stream of feature rows, frame by frame. */
#include "config.h"

#include "livetrack.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "inputs.h"
#include "vec.h"

/* The regression deltas' half window (inputs.c), twice over for the
 * delta-deltas: how far back the deltas reach. */
#define DELTAS_REACH 4

int
live_model_opts(const struct model *m, struct audio_opts *o,
    struct averr *err)
{
	const struct frontend *fe = &m->fe;

	if (model_check(m, err) != 0)
		return -1;
	if (fe->kind != FRONTEND_AVANIM)
		return averr_set(err, "its features were not made by avanim's "
		    "front end from sound, so live cannot make them");
	if (fe->cmn == FRONTEND_CMN_RECORDING)
		return averr_set(err, "its features lose the mean of each whole "
		    "recording, which live cannot wait for: train it on a set "
		    "imported with --cmn causal");
	for (int k = 0; k < m->nnets; k++)
		if (m->in[k].center > 0)
			return averr_set(err, "its inputs are centred on each "
			    "whole repetition, which live cannot wait for: "
			    "train it with --lookahead");
	audio_opts_default(o);
	o->fps = 1 / fe->hop;
	/* the frame rate the text form rounds: the whole number it was */
	if (fabs(o->fps - nearbyint(o->fps)) < 1e-3)
		o->fps = nearbyint(o->fps);
	o->window = fe->window;
	o->coeffs = fe->coeffs;
	o->context = fe->context;
	o->rate = fe->rate;
	o->cmn = fe->cmn;
	o->floor = fe->floor_dbfs;
	if (fe->cmn == FRONTEND_CMN_CAUSAL)
		o->cmn_tau = fe->cmn_tau;
	return 0;
}

int
live_track_init(struct live_track *lt, const struct model *m,
    struct averr *err)
{
	struct audio_opts o;

	memset(lt, 0, sizeof *lt);
	if (live_model_opts(m, &o, err) != 0)
		return -1;
	lt->m = m;
	lt->dims = model_inputs(m);
	lt->half = (m->smooth - 1) / 2;
	lt->floor = m->fe.floor_dbfs;
	for (int k = 0; k < m->nnets; k++) {
		const struct inputs *in = &m->in[k];
		int past = in->context + (in->deltas ? DELTAS_REACH : 0);
		int ahead = inputs_future(in);

		if (past > lt->past)
			lt->past = past;
		if (ahead > lt->ahead)
			lt->ahead = ahead;
	}
	for (int d = 0; d < 3; d++)
		lt->nets[d] = model_dim_nets(m, d);
	/* the networks' buffers once: a frame at a time they are small,
	 * and making them is not (mlp_work_init checks the BLAS's room) */
	lt->work = calloc((size_t)m->nnets, sizeof *lt->work);
	lt->xs = malloc((size_t)MLP_MAX_UNITS * sizeof *lt->xs);
	if (lt->work == NULL || lt->xs == NULL) {
		live_track_free(lt);
		return averr_set(err, "out of memory");
	}
	for (int k = 0; k < m->nnets; k++)
		if (mlp_work_init(&lt->work[k], &m->net[k], 1, err) != 0) {
			live_track_free(lt);
			return -1;
		}
	return 0;
}

void
live_track_free(struct live_track *lt)
{
	free(lt->rows);
	free(lt->energy);
	free(lt->raw);
	for (int k = 0; lt->work != NULL && k < lt->m->nnets; k++)
		mlp_work_free(&lt->work[k]);
	free(lt->work);
	free(lt->xs);
	memset(lt, 0, sizeof *lt);
}

int
live_track_wait(const struct live_track *lt)
{
	return lt->ahead + lt->half;
}

/* Row t (held). */
static const double *
row_at(const struct live_track *lt, size_t t)
{
	return lt->rows + (t - lt->row_first) * (size_t)lt->dims;
}

/* What network k says of frame t, added to sum (3 values). */
static int
net_add(struct live_track *lt, int k, size_t t, size_t n, double *sum,
    struct averr *err)
{
	const struct model *m = lt->m;
	const struct mlp *net = &m->net[k];
	const struct inputs *in = &m->in[k];
	int nout = net->size[net->nlayers];
	double out[3];
	size_t lo, hi, dims = (size_t)lt->dims;
	struct matrix win, x = { 0, 0, NULL };
	const double *row;

	if (inputs_is_plain(in)) {
		row = row_at(lt, t);
	} else {
		/* the rows the inputs of t reach, clamped at the stream's
		 * ends as the set's ends clamp them */
		lo = t > (size_t)lt->past ? t - (size_t)lt->past : 0;
		if (lo < lt->row_first)
			lo = lt->row_first;
		hi = t + (size_t)inputs_future(in);
		if (hi > n - 1)
			hi = n - 1;
		win.rows = hi - lo + 1;
		win.cols = dims;
		win.data = (double *)row_at(lt, lo);
		if (inputs_apply(in, &win, &x, err) != 0)
			return -1;
		row = x.data + (t - lo) * x.cols;
	}
	/* mlp_predict's steps on the network's own buffers */
	mlp_scale_inputs(net, row, 1, lt->xs);
	mlp_forward(net, &lt->work[k], lt->xs);
	mlp_unscale_outputs(net, mlp_work_output(&lt->work[k]), 1, out);
	matrix_free(&x);
	for (int o = 0; o < nout; o++) {
		int d = m->first_dim[k] + o;

		if (model_uses(m, k, d))
			sum[d] += out[o];
	}
	return 0;
}

/* Make the unsmoothed frame lt->made; n the rows there will be as far as
 * known (all of them once ended). */
static int
make_frame(struct live_track *lt, size_t n, struct averr *err)
{
	size_t t = lt->made;
	double sum[3] = { 0, 0, 0 }, *p;
	int speech = lt->energy[t - lt->row_first] > lt->floor;
	size_t need = lt->given > (size_t)lt->half ? lt->given -
	    (size_t)lt->half : 0;

	if (need >= lt->raw_first + 4096) {
		/* keep what the smoothing of the frames to give needs */
		size_t drop = need - lt->raw_first;

		memmove(lt->raw, lt->raw + drop * 3, (lt->raw_n - drop) * 3 *
		    sizeof *lt->raw);
		lt->raw_first += drop;
		lt->raw_n -= drop;
	}
	if (VEC_GROW(lt->raw, (lt->raw_n + 1) * 3, lt->raw_cap) != 0)
		return averr_set(err, "out of memory");
	for (int k = 0; speech && k < lt->m->nnets; k++)
		if (net_add(lt, k, t, n, sum, err) != 0)
			return -1;
	p = lt->raw + lt->raw_n * 3;
	for (int d = 0; d < 3; d++) {
		p[d] = speech ? sum[d] / lt->nets[d] : 0;
		if (!isfinite(p[d]))
			return averr_set(err, "the predicted track is not "
			    "finite at frame %zu (dimension %d): the weights do "
			    "not fit these features", t, d);
	}
	lt->raw_n++;
	lt->made++;
	return 0;
}

/* Drop the rows no frame to come reaches back to. */
static void
trim_rows(struct live_track *lt)
{
	size_t need = lt->made > (size_t)lt->past ? lt->made -
	    (size_t)lt->past : 0, drop, dims = (size_t)lt->dims;

	if (need <= lt->row_first || need - lt->row_first < 1024)
		return;
	drop = need - lt->row_first;
	memmove(lt->rows, lt->rows + drop * dims, (lt->row_n - drop) * dims *
	    sizeof *lt->rows);
	memmove(lt->energy, lt->energy + drop, (lt->row_n - drop) *
	    sizeof *lt->energy);
	lt->row_first += drop;
	lt->row_n -= drop;
}

int
live_track_push(struct live_track *lt, const double *row, double energy,
    struct averr *err)
{
	size_t dims = (size_t)lt->dims, n;

	if (lt->ended)
		return averr_set(err, "a row after the end");
	trim_rows(lt);
	if (VEC_GROW(lt->rows, (lt->row_n + 1) * dims, lt->row_cap) != 0 ||
	    VEC_GROW(lt->energy, lt->row_n + 1, lt->energy_cap) != 0)
		return averr_set(err, "out of memory");
	memcpy(lt->rows + lt->row_n * dims, row, dims * sizeof *row);
	lt->energy[lt->row_n] = energy;
	lt->row_n++;
	n = lt->row_first + lt->row_n;
	while (lt->made + (size_t)lt->ahead < n)
		if (make_frame(lt, SIZE_MAX, err) != 0)
			return -1;
	return 0;
}

int
live_track_end(struct live_track *lt, struct averr *err)
{
	size_t n = lt->row_first + lt->row_n;

	if (lt->ended)
		return 0;
	lt->ended = 1;
	while (lt->made < n)
		if (make_frame(lt, n, err) != 0)
			return -1;
	return 0;
}

int
live_track_next(struct live_track *lt, double p[3], size_t *t)
{
	size_t e = lt->given, r = (size_t)lt->half, n = lt->made;

	if (e >= n || (!lt->ended && e + r >= n))
		return 0;
	/* predict_smooth: the widest centred window that fits, none for a
	 * track of under 3 frames */
	if (e < r)
		r = e;
	if (lt->ended && n - 1 - e < r)
		r = n - 1 - e;
	if (lt->ended && n < 3)
		r = 0;
	for (int d = 0; d < 3; d++) {
		double s = 0;

		for (size_t k = e - r; k <= e + r; k++)
			s += lt->raw[(k - lt->raw_first) * 3 + (size_t)d];
		p[d] = r == 0 ? s : s / (double)(2 * r + 1);
	}
	*t = e;
	lt->given++;
	return 1;
}
