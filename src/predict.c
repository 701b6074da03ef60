/* predict.c: the visual track of a feature set under a trained mapping. */
#include "config.h"

#include "predict.h"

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

/* Add what network k of m says of fs's frames to the dimensions it
 * speaks for in track; out is scratch of frames x 3. */
static int
net_add(const struct model *m, int k, const struct featureset *fs,
    double *out, struct matrix *track, struct averr *err)
{
	const struct mlp *net = &m->net[k];
	int nout = net->size[net->nlayers], d;
	size_t n = fs->audio.rows;
	struct matrix x = { 0 };
	const double *in = fs->audio.data;

	if (!inputs_is_plain(&m->in[k])) {
		if (inputs_apply_set(&m->in[k], fs, &x, err) != 0)
			return -1;
		in = x.data;
	}
	if (mlp_predict(net, in, n, out, err) != 0) {
		matrix_free(&x);
		return -1;
	}
	for (int o = 0; o < nout; o++) {
		d = m->first_dim[k] + o;
		if (!model_uses(m, k, d))
			continue;
		for (size_t t = 0; t < n; t++)
			MATRIX_AT(track, t, d) += out[t * (size_t)nout +
			    (size_t)o];
	}
	matrix_free(&x);
	return 0;
}

int
predict_track(const struct model *m, const struct featureset *fs,
    struct matrix *track, struct averr *err)
{
	size_t n = fs->audio.rows, nin;
	double *out = NULL;
	int nets[VIS_DIMS], rc = -1;

	track->rows = track->cols = 0;
	track->data = NULL;
	if (model_check(m, err) != 0)
		return -1;
	nin = (size_t)model_inputs(m);
	if (m->fe.dims > 0) {
		struct frontend sfe;
		char a[FRONTEND_TEXT_MAX], b[FRONTEND_TEXT_MAX];

		featureset_frontend(fs, &sfe);
		if (!frontend_same(&m->fe, &sfe))
			return averr_set(err, "set '%s' was made by '%s', the "
			    "run's features by '%s'", fs->name != NULL ?
			    fs->name : "set", frontend_text(&sfe, b),
			    frontend_text(&m->fe, a));
	}
	if (fs->audio.cols != nin)
		return averr_set(err, "%s: %zu audio dimensions, the model "
		    "takes %zu", fs->name != NULL ? fs->name : "set",
		    fs->audio.cols, nin);
	if (matrix_init(track, n, VIS_DIMS, err) != 0)
		return -1;
	if (n == 0)
		return 0;
	out = malloc(n * VIS_DIMS * sizeof *out);
	if (out == NULL) {
		averr_set(err, "out of memory for %zu frames", n);
		goto done;
	}
	/* the mean of the committee's networks, in their order */
	for (int k = 0; k < m->nnets; k++)
		if (net_add(m, k, fs, out, track, err) != 0)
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
	free(out);
	if (rc != 0)
		matrix_free(track);
	return rc;
}
