/* train.h: training audio-to-visual mappings, full batch. */
#ifndef AVANIM_TRAIN_H
#define AVANIM_TRAIN_H

#include <stdint.h>

#include "error.h"
#include "featureset.h"
#include "matrix.h"
#include "mlp.h"
#include "model.h"

enum train_algo {
	TRAIN_LM,	/* Levenberg-Marquardt, as MATLAB's trainlm */
	TRAIN_RPROP,	/* resilient backpropagation, iRPROP- */
	TRAIN_ADAM,	/* Adam with decoupled weight decay */
	TRAIN_RIDGE	/* closed-form ridge regression, no hidden layer */
};

/* Why a network stopped training. */
enum train_stop {
	TRAIN_STOP_NONE = 0,
	TRAIN_STOP_GOAL,	/* training MSE at or below the goal */
	TRAIN_STOP_VALID,	/* max_fail epochs without a better valid MSE */
	TRAIN_STOP_MU,		/* LM's mu above mu_max */
	TRAIN_STOP_GRAD,	/* gradient norm below min_grad */
	TRAIN_STOP_EPOCHS,	/* the epoch limit */
	TRAIN_STOP_CANCEL,	/* the callback asked to stop */
	TRAIN_STOP_SOLVED	/* ridge: solved in closed form */
};

/* The word for a stop reason, as stored: "goal", "validation", "mu",
 * "gradient", "epochs", "signal" (cancel), "solved", or "none". */
const char *train_stop_word(enum train_stop s);

/* The name of an algorithm ("lm", ...), and its parse; -1 if unknown. */
const char *train_algo_name(enum train_algo a);
int train_algo_parse(const char *s, enum train_algo *out);

/* Every training option. train_opts_default fills the defaults. */
struct train_opts {
	enum train_algo algo;
	int hidden[MLP_MAX_LAYERS - 1];	/* hidden layer sizes */
	int nhidden;
	int joint;		/* one network with 3 outputs, else 3 */
	int committee;		/* networks per output, averaged: 3 */
	int max_epochs;		/* 1000 */
	double goal;		/* training MSE to stop at, pixels^2; 0 */
	int max_fail;		/* validation checks: 6 */
	double min_grad;	/* 1e-7, on the scaled MSE's gradient */
	uint64_t seed;		/* 1 */
	int smooth;		/* moving-average window of the track: 3 */
	/* LM */
	double mu, mu_dec, mu_inc, mu_max;	/* 1e-3, 0.1, 10, 1e10 */
	/* RPROP */
	double rp_delta0, rp_inc, rp_dec, rp_max;	/* .001, 1.2, .5, 50 */
	/* Adam */
	double lr, beta1, beta2, weight_decay;	/* .01, .9, .999, 1e-4 */
	/* ridge */
	double lambda;		/* 1e-3, on scaled inputs and outputs */
};

void train_opts_default(struct train_opts *o);

/* Make o say what training will do: a deterministic algorithm (ridge)
 * gives the same model whatever the seed, so its committee is one. */
void train_opts_settle(struct train_opts *o);

/*
 * One epoch of one network, as reported to the callback and stored.
 * Errors are mean squared errors in the visual units (pixels^2),
 * averaged over the network's outputs; mu is LM's damping (NaN for the
 * other algorithms), grad_norm the norm of the gradient of the scaled
 * training MSE, elapsed_s seconds since training of the model began.
 * Epoch 0 is the initial network.
 */
struct train_epoch {
	int net;		/* 0-based */
	int epoch;
	double train_mse;
	double valid_mse;	/* NaN when there is no validation data */
	double mu;
	double grad_norm;
	double elapsed_s;
};

/* Called after every epoch; a nonzero return cancels training (the
 * network keeps its best weights so far, stop reason cancel). */
typedef int (*train_epoch_fn)(void *ctx, const struct train_epoch *e);

/* What training of one network ended with. */
struct train_net_result {
	enum train_stop stop;
	int epochs;		/* the last epoch done */
	int best_epoch;		/* the epoch whose weights were kept */
	double best_valid_mse;	/* pixels^2; NaN without validation data */
	double best_train_mse;	/* at best_epoch, pixels^2 */
};

/*
 * Train one network m (allocated, its ranges and initial weights set by
 * the caller) on the n x size[0] inputs X and targets Y in original
 * units, stopping early on Xv, Yv (NULL or 0 rows for none: then the
 * last weights are kept). Full batch. On return m holds the weights of
 * the epoch with the best validation MSE. net is passed to the callback.
 */
int train_net(struct mlp *m, const struct matrix *X, const struct matrix *Y,
    const struct matrix *Xv, const struct matrix *Yv,
    const struct train_opts *o, int net, train_epoch_fn cb, void *ctx,
    double t0, struct train_net_result *res, struct averr *err);

/* Check, before any work, that networks of nin inputs can be trained as
 * o says on frames speech frames: the sizes of the networks, and for LM
 * of its Jacobian and normal equations. */
int train_check(const struct train_opts *o, int nin, size_t frames,
    struct averr *err);

/* What training a whole model ended with. */
struct train_result {
	int nnets;
	struct train_net_result net[MODEL_MAX_NETS];
	enum train_stop stop;	/* the first net's that was cancelled, else
				 * the last net's */
	int epochs;		/* epochs over all networks */
	int best_epoch;		/* the largest of the networks' best epochs */
	double best_valid_mse;	/* mean over the networks and visual dims,
				 * pixels^2 */
	double elapsed_s;
};

/*
 * Train a mapping from the speech frames of train (silent frames under
 * its silence model are left out) with early stopping on the speech
 * frames of valid (which may be NULL): one network per visual dimension,
 * or one joint network, as o says, or a committee of o->committee of
 * them, each with its own random stream of o->seed. Networks are in
 * committee order: member c's networks are c * per .. c * per + per - 1,
 * per 3 (per-dim, network d predicting dimension d) or 1 (joint). Both sets need a visual track and the same audio dims. The
 * model is initialised here; the caller frees it, also on failure. When
 * the callback cancels, networks not yet trained keep their initial
 * weights.
 */
int train_model(struct model *model, const struct featureset *train,
    const struct featureset *valid, const struct train_opts *o,
    train_epoch_fn cb, void *ctx, struct train_result *res,
    struct averr *err);

/*
 * How far training has come, from its epochs so far (in network then
 * epoch order, as a run's curves are), as a fraction 0 .. 1 of nets
 * networks: the networks done, and of the current one its epochs over
 * what a network takes under the stopping rule (the mean of those done;
 * max_epochs before the first is done). Under 1 while training, and it
 * grows as epochs come within a network.
 */
double train_progress(const struct train_epoch *e, size_t n, int nets,
    int max_epochs);

#endif
