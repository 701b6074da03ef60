/* predict.c: the visual track of a feature set under a trained mapping. */
#include "config.h"

#include "predict.h"

#include <cblas.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "inputs.h"

int
predict_smooth(struct matrix *track, int window, struct averr *err)
{
	size_t n = track->rows, c = track->cols;
	int h;
	double *col;

	if (window < 1 || window % 2 == 0)
		return averr_set(err, "smoothing window %d: it must be odd and "
		    "at least 1", window);
	h = (window - 1) / 2;
	if (h == 0 || n < 3)
		return 0;
	col = malloc(n * sizeof *col);
	if (col == NULL)
		return averr_set(err, "out of memory for %zu frames", n);
	for (size_t j = 0; j < c; j++) {
		for (size_t t = 0; t < n; t++)
			col[t] = MATRIX_AT(track, t, j);
		for (size_t t = 0; t < n; t++) {
			size_t r = (size_t)h, lo, hi;
			double s = 0;

			if (t < r)
				r = t;
			if (n - 1 - t < r)
				r = n - 1 - t;
			lo = t - r;
			hi = t + r;
			for (size_t k = lo; k <= hi; k++)
				s += col[k];
			MATRIX_AT(track, t, j) = s / (double)(hi - lo + 1);
		}
	}
	free(col);
	return 0;
}

/* Frames a block: the inputs, activations and outputs of a block stay
 * in the caches, whatever the set's length. */
#define PREDICT_BLOCK 512

/*
 * The networks of a model that take the same inputs, their first layers
 * stacked into one: htot units, rows off[i] .. off[i] + size[1] - 1 for
 * net[i]. The input scaling is folded into those weights and biases
 * (x_s = a x + c makes W x_s + b = (W a) x + (b + W c)), so the raw
 * inputs go into one product for all of them.
 */
struct predict_group {
	struct inputs in;
	int nnets, net[MODEL_MAX_NETS], off[MODEL_MAX_NETS];
	int width, htot, maxu;
	int all_hidden;		/* every net has a hidden layer */
	double *w1;		/* htot x width */
	double *b1;		/* htot */
	struct inputs_maker mk;
};

static void
group_free(struct predict_group *g)
{
	free(g->w1);
	free(g->b1);
	inputs_maker_free(&g->mk);
}

/* Fold net's input scaling into its first layer: rows into w1 (stride
 * width) and b1. */
static void
fold_first_layer(const struct mlp *net, double *w1, double *b1, int width)
{
	int nu = net->size[1], ni = net->size[0];
	const double *w = net->w + mlp_layer_offset(net, 1);
	const double *b = w + (size_t)nu * (size_t)ni;

	for (int j = 0; j < nu; j++) {
		double bias = b[j];

		for (int i = 0; i < ni; i++) {
			double r = net->in_max[i] - net->in_min[i];
			double a = r > 0 ? 2 / r : 0,
			    c = r > 0 ? -2 * net->in_min[i] / r - 1 : 0;

			w1[(size_t)j * (size_t)width + (size_t)i] =
			    w[(size_t)j * (size_t)ni + (size_t)i] * a;
			bias += w[(size_t)j * (size_t)ni + (size_t)i] * c;
		}
		b1[j] = bias;
	}
}

/* The groups of m's networks by inputs, with their stacked first
 * layers and input makers for fs; *ngroups of them into g. */
static int
make_groups(const struct model *m, const struct featureset *fs,
    struct predict_group *g, int *ngroups, struct averr *err)
{
	int ng = 0;

	for (int k = 0; k < m->nnets; k++) {
		int i;

		for (i = 0; i < ng && !inputs_equal(&g[i].in, &m->in[k]); i++)
			;
		if (i == ng) {
			memset(&g[ng], 0, sizeof g[ng]);
			g[ng].in = m->in[k];
			g[ng].width = inputs_width(&m->in[k]);
			g[ng].all_hidden = 1;
			ng++;
		}
		g[i].off[g[i].nnets] = g[i].htot;
		g[i].net[g[i].nnets++] = k;
		g[i].htot += m->net[k].size[1];
		if (m->net[k].nlayers < 2)
			g[i].all_hidden = 0;
		for (int l = 2; l <= m->net[k].nlayers; l++)
			if (m->net[k].size[l] > g[i].maxu)
				g[i].maxu = m->net[k].size[l];
	}
	*ngroups = ng;
	for (int i = 0; i < ng; i++) {
		size_t cells = (size_t)g[i].htot * (size_t)g[i].width;

		g[i].w1 = malloc(cells * sizeof *g[i].w1);
		g[i].b1 = malloc((size_t)g[i].htot * sizeof *g[i].b1);
		if (g[i].w1 == NULL || g[i].b1 == NULL)
			return averr_set(err, "out of memory for %zu weights",
			    cells);
		for (int j = 0; j < g[i].nnets; j++)
			fold_first_layer(&m->net[g[i].net[j]], g[i].w1 +
			    (size_t)g[i].off[j] * (size_t)g[i].width,
			    g[i].b1 + g[i].off[j], g[i].width);
		if (inputs_maker_init(&g[i].mk, &g[i].in, fs, PREDICT_BLOCK,
		    err) != 0)
			return -1;
	}
	return 0;
}

/* The rest of net (layers 2 and on) over bn frames whose first layer's
 * activations are z (stride ldz), the scaled outputs into out (bn x
 * outputs); a and b are scratch of bn x the widest later layer. */
static void
net_rest(const struct mlp *net, const double *z, int ldz, size_t bn,
    double *a, double *b, double *out)
{
	const double *in = z;
	int ld = ldz;

	for (int l = 2; l <= net->nlayers; l++) {
		int nu = net->size[l], ni = net->size[l - 1];
		const double *w = net->w + mlp_layer_offset(net, l);
		const double *bias = w + (size_t)nu * (size_t)ni;
		double *o = l == net->nlayers ? out : (in == a ? b : a);

		for (size_t t = 0; t < bn; t++)
			memcpy(o + t * (size_t)nu, bias, (size_t)nu * sizeof *o);
		cblas_dgemm(CblasRowMajor, CblasNoTrans, CblasTrans, (int)bn,
		    nu, ni, 1.0, in, ld, w, ni, 1.0, o, nu);
		if (l < net->nlayers)
			mlp_tanh(o, bn * (size_t)nu);
		in = o;
		ld = nu;
	}
}

/* What every network of m says of frames t0 .. t0 + bn - 1, in original
 * units, into outs[k] (bn x its outputs). */
static void
block_predict(const struct model *m, struct predict_group *g, int ng,
    size_t t0, size_t bn, double *x, double *z, double *a, double *b,
    double *outs[])
{
	for (int i = 0; i < ng; i++) {
		inputs_maker_rows(&g[i].mk, t0, t0 + bn, x);
		for (size_t t = 0; t < bn; t++)
			memcpy(z + t * (size_t)g[i].htot, g[i].b1,
			    (size_t)g[i].htot * sizeof *z);
		/* Z (bn x htot) += X (bn x width) W1' (width x htot) */
		cblas_dgemm(CblasRowMajor, CblasNoTrans, CblasTrans, (int)bn,
		    g[i].htot, g[i].width, 1.0, x, g[i].width, g[i].w1,
		    g[i].width, 1.0, z, g[i].htot);
		if (g[i].all_hidden)
			mlp_tanh(z, bn * (size_t)g[i].htot);
		for (int j = 0; j < g[i].nnets; j++) {
			const struct mlp *net = &m->net[g[i].net[j]];
			double *o = outs[g[i].net[j]];
			const double *zj = z + g[i].off[j];
			int nu = net->size[1];

			if (net->nlayers == 1) {
				for (size_t t = 0; t < bn; t++)
					memcpy(o + t * (size_t)nu, zj + t *
					    (size_t)g[i].htot, (size_t)nu *
					    sizeof *o);
			} else {
				if (!g[i].all_hidden)
					for (size_t t = 0; t < bn; t++)
						mlp_tanh(z + t * (size_t)g[i].htot +
						    g[i].off[j], (size_t)nu);
				net_rest(net, zj, g[i].htot, bn, a, b, o);
			}
			mlp_unscale_outputs(net, o, bn, o);
		}
	}
}

/* Add every network's prediction of fs's frames to the dimensions it
 * speaks for in track, a block of frames at a time. */
static int
nets_add(const struct model *m, const struct featureset *fs,
    struct matrix *track, struct averr *err)
{
	struct predict_group *g;
	double *x = NULL, *z = NULL, *a = NULL, *b = NULL,
	    *outs[MODEL_MAX_NETS] = { 0 };
	size_t n = fs->audio.rows, maxw = 1, maxh = 1, maxu = 1;
	int ng = 0, rc = -1;

	if (mlp_blas_headroom(err) != 0)
		return -1;
	g = calloc(MODEL_MAX_NETS, sizeof *g);
	if (g == NULL)
		return averr_set(err, "out of memory for %d networks",
		    m->nnets);
	if (make_groups(m, fs, g, &ng, err) != 0)
		goto done;
	for (int i = 0; i < ng; i++) {
		if ((size_t)g[i].width > maxw)
			maxw = (size_t)g[i].width;
		if ((size_t)g[i].htot > maxh)
			maxh = (size_t)g[i].htot;
		if ((size_t)g[i].maxu > maxu)
			maxu = (size_t)g[i].maxu;
	}
	x = malloc(PREDICT_BLOCK * maxw * sizeof *x);
	z = malloc(PREDICT_BLOCK * maxh * sizeof *z);
	a = malloc(PREDICT_BLOCK * maxu * sizeof *a);
	b = malloc(PREDICT_BLOCK * maxu * sizeof *b);
	if (x == NULL || z == NULL || a == NULL || b == NULL) {
		averr_set(err, "out of memory for a block of frames");
		goto done;
	}
	for (int k = 0; k < m->nnets; k++) {
		outs[k] = malloc(PREDICT_BLOCK * (size_t)m->net[k].size[
		    m->net[k].nlayers] * sizeof *outs[k]);
		if (outs[k] == NULL) {
			averr_set(err, "out of memory for a block of frames");
			goto done;
		}
	}
	for (size_t t0 = 0; t0 < n; t0 += PREDICT_BLOCK) {
		size_t bn = n - t0 < PREDICT_BLOCK ? n - t0 : PREDICT_BLOCK;

		block_predict(m, g, ng, t0, bn, x, z, a, b, outs);
		/* the mean of the committee's networks, in their order */
		for (int k = 0; k < m->nnets; k++) {
			int nout = m->net[k].size[m->net[k].nlayers];

			for (int o = 0; o < nout; o++) {
				int d = m->first_dim[k] + o;

				if (!model_uses(m, k, d))
					continue;
				for (size_t t = 0; t < bn; t++)
					MATRIX_AT(track, t0 + t, d) +=
					    outs[k][t * (size_t)nout +
					    (size_t)o];
			}
		}
	}
	rc = 0;
done:
	for (int i = 0; i < ng; i++)
		group_free(&g[i]);
	free(g);
	for (int k = 0; k < m->nnets; k++)
		free(outs[k]);
	free(x);
	free(z);
	free(a);
	free(b);
	return rc;
}

int
predict_accepts(const struct model *m, const struct featureset *fs,
    struct averr *err)
{
	size_t nin = (size_t)model_inputs(m);

	if (m->fe.dims > 0) {
		struct frontend sfe;
		char a[FRONTEND_TEXT_MAX], b[FRONTEND_TEXT_MAX];

		featureset_frontend(fs, &sfe);
		if (!frontend_same(&m->fe, &sfe)) {
			averr_set(err, "set '%s' was made by '%s', the run's "
			    "features by '%s'", fs->name != NULL ? fs->name :
			    "set", frontend_text(&sfe, b),
			    frontend_text(&m->fe, a));
			return 0;
		}
	}
	if (fs->audio.cols != nin) {
		averr_set(err, "%s: %zu audio dimensions, the model takes %zu",
		    fs->name != NULL ? fs->name : "set", fs->audio.cols, nin);
		return 0;
	}
	return 1;
}

int
predict_track(const struct model *m, const struct featureset *fs,
    struct matrix *track, struct averr *err)
{
	size_t n = fs->audio.rows;
	int nets[VIS_DIMS], rc = -1;

	track->rows = track->cols = 0;
	track->data = NULL;
	if (model_check(m, err) != 0 || predict_accepts(m, fs, err) != 1)
		return -1;
	if (matrix_init(track, n, VIS_DIMS, err) != 0)
		return -1;
	if (n == 0)
		return 0;
	if (nets_add(m, fs, track, err) != 0)
		goto done;
	for (int d = 0; d < VIS_DIMS; d++)
		nets[d] = model_dim_nets(m, d);
	for (size_t t = 0; t < n; t++)
		for (int d = 0; d < VIS_DIMS; d++)
			MATRIX_AT(track, t, d) = featureset_is_speech(fs, t) ?
			    MATRIX_AT(track, t, d) / nets[d] : 0;
	rc = predict_smooth(track, m->smooth, err);
	for (size_t t = 0; rc == 0 && t < n; t++)
		for (int d = 0; d < VIS_DIMS; d++)
			if (!isfinite(MATRIX_AT(track, t, d))) {
				rc = averr_set(err, "the predicted track is not "
				    "finite at frame %zu (dimension %d): the "
				    "weights do not fit this set", t, d);
				break;
			}
done:
	if (rc != 0)
		matrix_free(track);
	return rc;
}
