/* mlp.h: multilayer perceptrons: tanh hidden layers, linear outputs. */
#ifndef AVANIM_MLP_H
#define AVANIM_MLP_H

#include <stddef.h>

#include "error.h"
#include "matrix.h"
#include "rng.h"

#define MLP_MAX_LAYERS 8	/* weight layers: hidden layers + 1 */
#define MLP_MAX_UNITS 4096	/* units in any one layer, inputs included */
#define MLP_MAX_PARAMS ((size_t)16 * 1024 * 1024)

/*
 * A network of nlayers weight layers: size[0] inputs, size[1] ..
 * size[nlayers-1] tanh hidden units, size[nlayers] linear outputs. A
 * network with no hidden layer (nlayers 1) is a linear model.
 *
 * Parameters are in w, layer by layer: layer l (1-based) has its
 * size[l] x size[l-1] weights row-major (row j holds the weights into
 * unit j), then its size[l] biases. mlp_layer_offset gives where.
 *
 * The network works on scaled values: inputs and outputs are mapped to
 * [-1, 1] from the training set's range (as MATLAB's mapminmax does):
 * x_s = 2 (x - min) / (max - min) - 1; a column whose max equals its
 * min scales to 0. The ranges are kept with the weights. All owned.
 */
struct mlp {
	int nlayers;
	int size[MLP_MAX_LAYERS + 1];
	size_t nparams;
	double *w;
	double *in_min, *in_max;	/* size[0] each */
	double *out_min, *out_max;	/* size[nlayers] each */
};

/* Allocate a network with nin inputs, nhidden hidden layers of the sizes
 * in hidden[], nout outputs; weights 0, ranges [-1, 1]. Sizes are
 * checked against the limits above. */
int mlp_init(struct mlp *m, int nin, const int *hidden, int nhidden,
    int nout, struct averr *err);

/* Free what m owns and leave it empty; safe on an empty network. */
void mlp_free(struct mlp *m);

/* Deep copy (dst is overwritten, not freed first). */
int mlp_copy(struct mlp *dst, const struct mlp *src, struct averr *err);

/* Where layer l's (1-based) weights start in w; its biases start
 * size[l] * size[l-1] later. */
size_t mlp_layer_offset(const struct mlp *m, int l);

/* Set the input and output ranges from training data: X is n x size[0],
 * Y is n x outputs (rows are frames). */
void mlp_set_ranges(struct mlp *m, const struct matrix *X,
    const struct matrix *Y);

/* Scale inputs (n x size[0]) into out (same shape, caller-owned). */
void mlp_scale_inputs(const struct mlp *m, const double *x, size_t n,
    double *out);

/* Scale targets (n x outputs) to the network's output space, and back. */
void mlp_scale_outputs(const struct mlp *m, const double *y, size_t n,
    double *out);
void mlp_unscale_outputs(const struct mlp *m, const double *ys, size_t n,
    double *out);

/* Half the range of output o, the factor from scaled to original units
 * (1 for a constant output). */
double mlp_output_gain(const struct mlp *m, int o);

/*
 * Nguyen-Widrow initialisation from r: each hidden layer's rows get
 * norm 0.7 H^(1/I) (H its units, I its inputs) and biases uniform in
 * +-that; the output layer's weights and biases are uniform in +-0.5.
 */
void mlp_init_weights(struct mlp *m, struct rng *r);

/* Whether the BLAS library can take its work buffer (OpenBLAS retries a
 * failed one forever): 0, or -1 with one line. mlp_work_init checks it;
 * a command may check it before it records anything. */
int mlp_blas_headroom(struct averr *err);

/*
 * Buffers for passes over n frames at once: the activations of every
 * layer (n x size[l], row-major) and the back-propagated deltas. act[0]
 * points at the caller's scaled inputs. Owned by the work.
 */
struct mlp_work {
	size_t n;
	int nlayers;
	const double *in;
	double *act[MLP_MAX_LAYERS + 1];
	double *delta[MLP_MAX_LAYERS + 1];
};

/* Allocate the buffers for passes over n frames of m; loads BLAS on
 * first use (linalg_load), so every pass after it may call BLAS. */
int mlp_work_init(struct mlp_work *wk, const struct mlp *m, size_t n,
    struct averr *err);
void mlp_work_free(struct mlp_work *wk);

/* Forward pass of the n scaled input rows xs (n x size[0], kept by
 * reference until the next call); the outputs are in
 * mlp_work_output(wk), n x outputs, in scaled units. */
void mlp_forward(const struct mlp *m, struct mlp_work *wk, const double *xs);
const double *mlp_work_output(const struct mlp_work *wk);

/*
 * After mlp_forward: the mean squared error of the outputs against the
 * scaled targets ys (n x outputs), in scaled units, averaged over frames
 * and outputs; and, when grad is not NULL, its gradient with respect to
 * every parameter (nparams doubles, caller-owned).
 */
double mlp_gradient(const struct mlp *m, struct mlp_work *wk,
    const double *ys, double *grad);

/*
 * The same for a part of the frames (the n of the last mlp_forward) of a
 * pass over more: adds the gradient of the whole pass's MSE (total =
 * the pass's frames x outputs) to grad; returns the part's sum of
 * squared errors (scaled units). With grad NULL, the sum alone.
 */
double mlp_gradient_add(const struct mlp *m, struct mlp_work *wk,
    const double *ys, size_t total, double *grad);

/*
 * After mlp_forward: the Jacobian of the outputs with respect to the
 * parameters into J, (n * outputs) x nparams row-major (caller-owned):
 * row t * outputs + o holds d output_o(frame t) / d w.
 */
void mlp_jacobian(const struct mlp *m, struct mlp_work *wk, double *J);

/*
 * tanh of the n values x in place, vectorised: within MLP_TANH_MAX_ERR
 * of libm's tanh (absolute, and relative to |tanh x|) at every double;
 * tanh(+-0) is +-0, NaN stays NaN, +-inf gives +-1.
 */
#define MLP_TANH_MAX_ERR 5e-16
void mlp_tanh(double *x, size_t n);

/* Predict the n raw input rows x (n x size[0]) into out (n x outputs),
 * in original units. Allocates its own buffers. */
int mlp_predict(const struct mlp *m, const double *x, size_t n, double *out,
    struct averr *err);

#endif
