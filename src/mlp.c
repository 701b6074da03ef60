/* mlp.c: multilayer perceptrons: passes, gradients, Jacobians. */
#include "config.h"

#include "mlp.h"

#include <cblas.h>
#include <math.h>
#include <stdint.h>
#include <stdlib.h>
#include <string.h>

#include "linalg.h"

int
mlp_init(struct mlp *m, int nin, const int *hidden, int nhidden, int nout,
    struct averr *err)
{
	size_t np = 0;

	memset(m, 0, sizeof *m);
	if (nhidden < 0 || nhidden + 1 > MLP_MAX_LAYERS)
		return averr_set(err, "%d hidden layers: at most %d", nhidden,
		    MLP_MAX_LAYERS - 1);
	m->nlayers = nhidden + 1;
	m->size[0] = nin;
	for (int l = 0; l < nhidden; l++)
		m->size[l + 1] = hidden[l];
	m->size[m->nlayers] = nout;
	for (int l = 0; l <= m->nlayers; l++)
		if (m->size[l] < 1 || m->size[l] > MLP_MAX_UNITS)
			return averr_set(err, "layer %d has %d units: 1 to %d "
			    "allowed", l, m->size[l], MLP_MAX_UNITS);
	for (int l = 1; l <= m->nlayers; l++)
		np += (size_t)m->size[l] * (size_t)(m->size[l - 1] + 1);
	if (np > MLP_MAX_PARAMS)
		return averr_set(err, "%zu parameters: at most %zu", np,
		    MLP_MAX_PARAMS);
	m->nparams = np;
	m->w = calloc(np, sizeof *m->w);
	m->in_min = calloc((size_t)nin, sizeof(double));
	m->in_max = calloc((size_t)nin, sizeof(double));
	m->out_min = calloc((size_t)nout, sizeof(double));
	m->out_max = calloc((size_t)nout, sizeof(double));
	if (m->w == NULL || m->in_min == NULL || m->in_max == NULL ||
	    m->out_min == NULL || m->out_max == NULL) {
		mlp_free(m);
		return averr_set(err, "out of memory for a network");
	}
	for (int i = 0; i < nin; i++) {
		m->in_min[i] = -1;
		m->in_max[i] = 1;
	}
	for (int o = 0; o < nout; o++) {
		m->out_min[o] = -1;
		m->out_max[o] = 1;
	}
	return 0;
}

void
mlp_free(struct mlp *m)
{
	free(m->w);
	free(m->in_min);
	free(m->in_max);
	free(m->out_min);
	free(m->out_max);
	memset(m, 0, sizeof *m);
}

int
mlp_copy(struct mlp *dst, const struct mlp *src, struct averr *err)
{
	int nin = src->size[0], nout = src->size[src->nlayers];

	if (mlp_init(dst, nin, src->size + 1, src->nlayers - 1, nout,
	    err) != 0)
		return -1;
	memcpy(dst->w, src->w, src->nparams * sizeof *dst->w);
	memcpy(dst->in_min, src->in_min, (size_t)nin * sizeof(double));
	memcpy(dst->in_max, src->in_max, (size_t)nin * sizeof(double));
	memcpy(dst->out_min, src->out_min, (size_t)nout * sizeof(double));
	memcpy(dst->out_max, src->out_max, (size_t)nout * sizeof(double));
	return 0;
}

size_t
mlp_layer_offset(const struct mlp *m, int l)
{
	size_t off = 0;

	for (int k = 1; k < l; k++)
		off += (size_t)m->size[k] * (size_t)(m->size[k - 1] + 1);
	return off;
}

static void
column_range(const struct matrix *a, double *lo, double *hi)
{
	for (size_t j = 0; j < a->cols; j++) {
		lo[j] = a->rows ? MATRIX_AT(a, 0, j) : -1;
		hi[j] = a->rows ? MATRIX_AT(a, 0, j) : 1;
	}
	for (size_t i = 1; i < a->rows; i++)
		for (size_t j = 0; j < a->cols; j++) {
			double v = MATRIX_AT(a, i, j);

			if (v < lo[j])
				lo[j] = v;
			if (v > hi[j])
				hi[j] = v;
		}
}

void
mlp_set_ranges(struct mlp *m, const struct matrix *X, const struct matrix *Y)
{
	column_range(X, m->in_min, m->in_max);
	column_range(Y, m->out_min, m->out_max);
}

/* x_s = 2 (x - lo) / (hi - lo) - 1, or 0 for a constant column. */
static void
scale(const double *lo, const double *hi, int cols, const double *x,
    size_t n, double *out)
{
	for (size_t i = 0; i < n; i++)
		for (int j = 0; j < cols; j++) {
			double r = hi[j] - lo[j];
			size_t k = i * (size_t)cols + (size_t)j;

			out[k] = r > 0 ? 2 * (x[k] - lo[j]) / r - 1 : 0;
		}
}

void
mlp_scale_inputs(const struct mlp *m, const double *x, size_t n, double *out)
{
	scale(m->in_min, m->in_max, m->size[0], x, n, out);
}

void
mlp_scale_outputs(const struct mlp *m, const double *y, size_t n, double *out)
{
	scale(m->out_min, m->out_max, m->size[m->nlayers], y, n, out);
}

void
mlp_unscale_outputs(const struct mlp *m, const double *ys, size_t n,
    double *out)
{
	int nout = m->size[m->nlayers];

	for (size_t i = 0; i < n; i++)
		for (int o = 0; o < nout; o++) {
			size_t k = i * (size_t)nout + (size_t)o;
			double r = m->out_max[o] - m->out_min[o];

			out[k] = r > 0 ? (ys[k] + 1) * r / 2 + m->out_min[o] :
			    m->out_min[o];
		}
}

double
mlp_output_gain(const struct mlp *m, int o)
{
	double r = m->out_max[o] - m->out_min[o];

	return r > 0 ? r / 2 : 1;
}

void
mlp_init_weights(struct mlp *m, struct rng *r)
{
	for (int l = 1; l <= m->nlayers; l++) {
		int nu = m->size[l], ni = m->size[l - 1];
		double *w = m->w + mlp_layer_offset(m, l);
		double *b = w + (size_t)nu * (size_t)ni;

		if (l == m->nlayers) {
			for (size_t k = 0; k < (size_t)nu * (size_t)(ni + 1);
			    k++)
				w[k] = rng_range(r, -0.5, 0.5);
			continue;
		}
		double beta = 0.7 * pow((double)nu, 1.0 / ni);

		for (int j = 0; j < nu; j++) {
			double *row = w + (size_t)j * (size_t)ni, norm = 0;

			for (int i = 0; i < ni; i++) {
				row[i] = rng_range(r, -0.5, 0.5);
				norm += row[i] * row[i];
			}
			norm = sqrt(norm);
			for (int i = 0; i < ni; i++)
				row[i] = norm > 0 ? row[i] * beta / norm : 0;
			b[j] = rng_range(r, -beta, beta);
		}
	}
}

/*
 * OpenBLAS takes a work buffer of 128 MiB at its first product and, when
 * the allocation fails (an address-space limit), retries it forever. So
 * before any product: the buffer and some room beside it must be
 * available, or the command stops here with one line. The probe is not
 * touched, so it costs a mapping, not memory.
 */
#define MLP_BLAS_HEADROOM ((size_t)136 << 20)

int
mlp_blas_headroom(struct averr *err)
{
	void *p;

	/* The library itself first: loading it takes address space too. */
	if (linalg_load(err) != 0)
		return -1;
	p = malloc(MLP_BLAS_HEADROOM);

	if (p == NULL)
		return averr_set(err, "out of memory: the BLAS library needs "
		    "%zu MiB of address space for its work buffer, more than "
		    "the limit leaves", MLP_BLAS_HEADROOM >> 20);
	free(p);
	return 0;
}

int
mlp_work_init(struct mlp_work *wk, const struct mlp *m, size_t n,
    struct averr *err)
{
	memset(wk, 0, sizeof *wk);
	if (mlp_blas_headroom(err) != 0)
		return -1;
	wk->n = n;
	wk->nlayers = m->nlayers;
	for (int l = 1; l <= m->nlayers; l++) {
		size_t k = n * (size_t)m->size[l];

		if (n != 0 && k / n != (size_t)m->size[l]) {
			mlp_work_free(wk);
			return averr_set(err, "too many frames");
		}
		wk->act[l] = malloc((k ? k : 1) * sizeof(double));
		wk->delta[l] = malloc((k ? k : 1) * sizeof(double));
		if (wk->act[l] == NULL || wk->delta[l] == NULL) {
			mlp_work_free(wk);
			return averr_set(err, "out of memory for %zu frames",
			    n);
		}
	}
	return 0;
}

void
mlp_work_free(struct mlp_work *wk)
{
	for (int l = 1; l <= MLP_MAX_LAYERS; l++) {
		free(wk->act[l]);
		free(wk->delta[l]);
	}
	memset(wk, 0, sizeof *wk);
}

/*
 * tanh of four values at once in the vector extensions GCC and Clang
 * share (two SSE2 halves on any x86-64, one AVX2 register where the
 * processor has it; no fused multiply-add, so both give the same bits): tanh |x| = e / (e + 2) with e = expm1(2 |x|),
 * the sign put back. expm1(y) = 2^k (expm1(r) + 1) - 1 with
 * y = k ln 2 + r, |r| <= ln(2) / 2, expm1(r) by its Taylor series to
 * r^14 / 14! (the rest is below 3e-19 of it), so there is no
 * cancellation near 0. y is clamped at 40, where tanh is 1 in doubles;
 * NaN stays NaN.
 */
#define TANH_LANES 4
typedef double tanh_vd __attribute__((vector_size(8 * TANH_LANES)));
typedef int64_t tanh_vi __attribute__((vector_size(8 * TANH_LANES)));

static inline __attribute__((always_inline)) void
tanh_lanes(double *px)
{
	const double c = 0x1.fdf473de6af28p-22;
	const tanh_vi sign = { INT64_MIN, INT64_MIN, INT64_MIN, INT64_MIN };
	const tanh_vd ln2_hi = { 0x1.62e42p-1, 0x1.62e42p-1, 0x1.62e42p-1,
		0x1.62e42p-1 };
	const tanh_vd ln2_lo = { c, c, c, c };
	const tanh_vd shift = { 0x1.8p52, 0x1.8p52, 0x1.8p52, 0x1.8p52 };
	const tanh_vd forty = { 40, 40, 40, 40 };
	tanh_vd x;
	tanh_vd y, t, kf, r, p, scale, e;
	tanh_vi big, bits;

	memcpy(&x, px, sizeof x);
	y = (tanh_vd)((tanh_vi)x & ~sign) * 2;
	big = y > 40;
	y = (tanh_vd)(((tanh_vi)y & ~big) | ((tanh_vi)forty & big));
	t = y * 0x1.71547652b82fep+0 + shift;
	kf = t - shift;
	r = (y - kf * ln2_hi) - kf * ln2_lo;
	p = r * (1.0 / 87178291200) + 1.0 / 6227020800;	/* 1/14!, 1/13! */
	p = p * r + 1.0 / 479001600;
	p = p * r + 1.0 / 39916800;
	p = p * r + 1.0 / 3628800;
	p = p * r + 1.0 / 362880;
	p = p * r + 1.0 / 40320;
	p = p * r + 1.0 / 5040;
	p = p * r + 1.0 / 720;
	p = p * r + 1.0 / 120;
	p = p * r + 1.0 / 24;
	p = p * r + 1.0 / 6;
	p = p * r + 0.5;
	p = (p * r) * r + r;
	/* 2^k from the low bits of t, which hold k */
	bits = ((tanh_vi)t - 0x4338000000000000 + 1023) << 52;
	scale = (tanh_vd)bits;
	e = scale * p + (scale - 1);
	e = e / (e + 2);
	x = (tanh_vd)((tanh_vi)e | ((tanh_vi)x & sign));
	memcpy(px, &x, sizeof x);
}

/* The lanes of mlp_tanh, built for AVX2 and for the baseline, chosen
 * when the program loads. Static, and called through the plain function
 * below: clang 14 gives a target_clones function no symbol of its own
 * name for other files to link against. */
__attribute__((target_clones("avx2", "default"))) static void
tanh_all(double *x, size_t n)
{
	size_t k = 0;

	for (; k + TANH_LANES <= n; k += TANH_LANES)
		tanh_lanes(x + k);
	if (k < n) {
		double tail[TANH_LANES] = { 0 };

		memcpy(tail, x + k, (n - k) * sizeof *x);
		tanh_lanes(tail);
		memcpy(x + k, tail, (n - k) * sizeof *x);
	}
}

void
mlp_tanh(double *x, size_t n)
{
	tanh_all(x, n);
}

void
mlp_forward(const struct mlp *m, struct mlp_work *wk, const double *xs)
{
	size_t n = wk->n;

	wk->in = xs;
	for (int l = 1; l <= m->nlayers; l++) {
		int nu = m->size[l], ni = m->size[l - 1];
		const double *w = m->w + mlp_layer_offset(m, l);
		const double *b = w + (size_t)nu * (size_t)ni;
		const double *a = l == 1 ? xs : wk->act[l - 1];
		double *z = wk->act[l];

		for (size_t t = 0; t < n; t++)
			memcpy(z + t * (size_t)nu, b, (size_t)nu * sizeof *z);
		/* Z (n x nu) += A (n x ni) W' (ni x nu) */
		if (n > 0)
			cblas_dgemm(CblasRowMajor, CblasNoTrans, CblasTrans,
			    (int)n, nu, ni, 1.0, a, ni, w, ni, 1.0, z, nu);
		if (l < m->nlayers)
			mlp_tanh(z, n * (size_t)nu);
	}
}

const double *
mlp_work_output(const struct mlp_work *wk)
{
	return wk->act[wk->nlayers];
}

/* With delta[L] set, back-propagate to delta[1] (deltas of the layers'
 * pre-activations). */
static void
backprop(const struct mlp *m, struct mlp_work *wk)
{
	size_t n = wk->n;

	for (int l = m->nlayers; l > 1; l--) {
		int nu = m->size[l], ni = m->size[l - 1];
		const double *w = m->w + mlp_layer_offset(m, l);
		const double *a = wk->act[l - 1];
		double *d = wk->delta[l - 1];

		/* D(l-1) (n x ni) = D(l) (n x nu) W (nu x ni), times tanh' */
		cblas_dgemm(CblasRowMajor, CblasNoTrans, CblasNoTrans, (int)n,
		    ni, nu, 1.0, wk->delta[l], nu, w, ni, 0.0, d, ni);
		for (size_t k = 0; k < n * (size_t)ni; k++)
			d[k] *= 1 - a[k] * a[k];
	}
}

double
mlp_gradient(const struct mlp *m, struct mlp_work *wk, const double *ys,
    double *grad)
{
	size_t total = wk->n * (size_t)m->size[m->nlayers];

	if (grad != NULL)
		memset(grad, 0, m->nparams * sizeof *grad);
	return mlp_gradient_add(m, wk, ys, total, grad) /
	    (double)(total ? total : 1);
}

double
mlp_gradient_add(const struct mlp *m, struct mlp_work *wk, const double *ys,
    size_t total, double *grad)
{
	size_t n = wk->n;
	int nout = m->size[m->nlayers];
	const double *y = wk->act[m->nlayers];
	double *d = wk->delta[m->nlayers], sse = 0;
	size_t part = n * (size_t)nout;

	if (part == 0)
		return 0;
	for (size_t k = 0; k < part; k++) {
		double e = y[k] - ys[k];

		sse += e * e;
		d[k] = 2 * e / (double)total;
	}
	if (grad == NULL)
		return sse;
	backprop(m, wk);
	for (int l = 1; l <= m->nlayers; l++) {
		int nu = m->size[l], ni = m->size[l - 1];
		double *gw = grad + mlp_layer_offset(m, l);
		double *gb = gw + (size_t)nu * (size_t)ni;
		const double *a = l == 1 ? wk->in : wk->act[l - 1];
		const double *dl = wk->delta[l];

		/* G (nu x ni) += D' (nu x n) A (n x ni) */
		cblas_dgemm(CblasRowMajor, CblasTrans, CblasNoTrans, nu, ni,
		    (int)n, 1.0, dl, nu, a, ni, 1.0, gw, ni);
		for (size_t t = 0; t < n; t++)
			for (int j = 0; j < nu; j++)
				gb[j] += dl[t * (size_t)nu + (size_t)j];
	}
	return sse;
}

void
mlp_jacobian(const struct mlp *m, struct mlp_work *wk, double *J)
{
	size_t n = wk->n, np = m->nparams;
	int nout = m->size[m->nlayers];

	for (int o = 0; o < nout; o++) {
		double *d = wk->delta[m->nlayers];

		memset(d, 0, n * (size_t)nout * sizeof *d);
		for (size_t t = 0; t < n; t++)
			d[t * (size_t)nout + (size_t)o] = 1;
		backprop(m, wk);
		for (size_t t = 0; t < n; t++) {
			double *row = J + (t * (size_t)nout + (size_t)o) * np;

			for (int l = 1; l <= m->nlayers; l++) {
				int nu = m->size[l], ni = m->size[l - 1];
				double *jw = row + mlp_layer_offset(m, l);
				double *jb = jw + (size_t)nu * (size_t)ni;
				const double *a = (l == 1 ? wk->in :
				    wk->act[l - 1]) + t * (size_t)ni;
				const double *dl = wk->delta[l] +
				    t * (size_t)nu;

				for (int j = 0; j < nu; j++) {
					double dj = dl[j];
					double *r = jw + (size_t)j * (size_t)ni;

					for (int i = 0; i < ni; i++)
						r[i] = dj * a[i];
					jb[j] = dj;
				}
			}
		}
	}
}

int
mlp_predict(const struct mlp *m, const double *x, size_t n, double *out,
    struct averr *err)
{
	struct mlp_work wk;
	double *xs;
	size_t nin = (size_t)m->size[0];

	if (n == 0)
		return 0;
	xs = malloc(n * nin * sizeof *xs);
	if (xs == NULL)
		return averr_set(err, "out of memory for %zu frames", n);
	if (mlp_work_init(&wk, m, n, err) != 0) {
		free(xs);
		return -1;
	}
	mlp_scale_inputs(m, x, n, xs);
	mlp_forward(m, &wk, xs);
	mlp_unscale_outputs(m, mlp_work_output(&wk), n, out);
	mlp_work_free(&wk);
	free(xs);
	return 0;
}
