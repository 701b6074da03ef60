/* test-train.c: the training algorithms on small known functions, early
 * stopping, ridge regression, cancelling, and determinism. */
#define _GNU_SOURCE	/* sched_setaffinity, for one processor */
#include "config.h"

#include <math.h>
#include <sched.h>
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include <cmocka.h>

#include "featureset.h"
#include "inputs.h"
#include "matrix.h"
#include "mlp.h"
#include "model.h"
#include "predict.h"
#include "rng.h"
#include "train.h"

/* y = sin(x) + noise (sd 0.05) on x in [-3, 3]: the noise alone has MSE
 * 0.0025. */
static void
noisy_sine(struct matrix *X, struct matrix *Y, size_t n, uint64_t seed)
{
	struct averr err;
	struct rng r;

	rng_seed(&r, seed, 9);
	assert_int_equal(matrix_init(X, n, 1, &err), 0);
	assert_int_equal(matrix_init(Y, n, 1, &err), 0);
	for (size_t t = 0; t < n; t++) {
		double x = -3 + 6 * (double)t / (double)(n - 1);
		/* a sum of uniforms: near-normal noise of sd 0.05 */
		double e = (rng_uniform(&r) + rng_uniform(&r) +
		    rng_uniform(&r) - 1.5) * 0.1;

		X->data[t] = x;
		Y->data[t] = sin(x) + e;
	}
}

/* An XOR-like surface: y = x1 x2 on a grid of [-1, 1]^2 (positive in two
 * opposite quadrants, negative in the others). Its variance is 1/9. */
static void
xor_surface(struct matrix *X, struct matrix *Y, int side)
{
	struct averr err;
	size_t n = (size_t)side * (size_t)side;

	assert_int_equal(matrix_init(X, n, 2, &err), 0);
	assert_int_equal(matrix_init(Y, n, 1, &err), 0);
	for (int i = 0; i < side; i++)
		for (int j = 0; j < side; j++) {
			size_t t = (size_t)i * (size_t)side + (size_t)j;
			double a = -1 + 2.0 * i / (side - 1);
			double b = -1 + 2.0 * j / (side - 1);

			MATRIX_AT(X, t, 0) = a;
			MATRIX_AT(X, t, 1) = b;
			Y->data[t] = a * b;
		}
}

/* The course's settings, of the mechanics these tests look at: one
 * algorithm, a network per dimension on the set's features as they
 * are, no input noise nor centring, early stopping on the validation
 * set checked every epoch, 6 failures. */
static void
course_opts(struct train_opts *o, enum train_algo a)
{
	train_opts_default(o);
	train_opts_set_algo(o, a);
	o->joint = 0;
	for (int d = 0; d < VIS_DIMS; d++) {
		o->in[d].context = 0;
		o->in[d].step = 1;
		o->in[d].deltas = 0;
	}
	o->noise = 0;
	o->center = 0;
	o->stop_on = TRAIN_STOP_ON_VALID;
	o->valid_every = 1;
	o->max_fail = 6;
	o->max_epochs = 1000;
	o->lr = 0.01;
	o->weight_decay = 1e-4;
	o->lambda = 1e-3;
}

/* A network of one hidden layer for X -> Y, its ranges from them and
 * Nguyen-Widrow weights from seed. */
static void
new_net(struct mlp *m, const struct matrix *X, const struct matrix *Y,
    int hidden, uint64_t seed)
{
	struct averr err;
	struct rng r;

	assert_int_equal(mlp_init(m, (int)X->cols, &hidden, 1, (int)Y->cols,
	    &err), 0);
	mlp_set_ranges(m, X, Y);
	rng_seed(&r, seed, 0);
	mlp_init_weights(m, &r);
}

/* Train one network with hidden units on X, Y (no validation) and return
 * its final training MSE, recomputed from its predictions. */
static double
fit(enum train_algo algo, const struct matrix *X, const struct matrix *Y,
    int hidden, int epochs, struct train_net_result *res)
{
	struct train_opts o;
	struct mlp m;
	struct averr err;
	double *pred, mse = 0;

	course_opts(&o, algo);
	o.max_epochs = epochs;
	new_net(&m, X, Y, hidden, 3);
	if (train_net(&m, X, Y, NULL, NULL, &o, 0, NULL, NULL, 0, res,
	    &err) != 0)
		fail_msg("%s", err.msg);
	pred = malloc(X->rows * sizeof *pred);
	assert_int_equal(mlp_predict(&m, X->data, X->rows, pred, &err), 0);
	for (size_t t = 0; t < X->rows; t++)
		mse += (pred[t] - Y->data[t]) * (pred[t] - Y->data[t]);
	mse /= (double)X->rows;
	/* the reported error is the same quantity */
	assert_true(fabs(mse - res->best_train_mse) < 1e-9 * (1 + mse));
	free(pred);
	mlp_free(&m);
	return mse;
}

/* Each algorithm fits the noisy sine to within 4 times the noise's MSE
 * (0.01) and the XOR-like surface to 0.005 (its variance is 0.111). */
static void
test_fit_known_functions(void **state)
{
	static const struct {
		enum train_algo algo;
		int epochs;
	} algos[] = {
		{ TRAIN_LM, 200 }, { TRAIN_RPROP, 3000 }, { TRAIN_ADAM, 3000 }
	};
	struct matrix X, Y;
	struct train_net_result res;

	(void)state;
	for (size_t k = 0; k < 3; k++) {
		double sine, xr;

		noisy_sine(&X, &Y, 200, 1);
		sine = fit(algos[k].algo, &X, &Y, 10, algos[k].epochs, &res);
		matrix_free(&X);
		matrix_free(&Y);
		xor_surface(&X, &Y, 15);
		xr = fit(algos[k].algo, &X, &Y, 8, algos[k].epochs, &res);
		matrix_free(&X);
		matrix_free(&Y);
		print_message("%s: sine MSE %.5f, xor MSE %.5f\n",
		    train_algo_name(algos[k].algo), sine, xr);
		assert_true(sine < 0.01);
		assert_true(xr < 0.005);
	}
}

/* With fewer frames than weights, LM solves the smaller system J J' and
 * must still interpolate: 12 noisy points, 31 weights. */
static void
test_lm_few_frames(void **state)
{
	struct matrix X, Y;
	struct train_net_result res;
	double mse;

	(void)state;
	noisy_sine(&X, &Y, 12, 5);
	mse = fit(TRAIN_LM, &X, &Y, 10, 200, &res);
	print_message("lm, 12 frames: MSE %.3g after %d epochs\n", mse,
	    res.epochs);
	assert_true(mse < 1e-6);
	matrix_free(&X);
	matrix_free(&Y);
}

/* The same with two outputs, where LM forms the Jacobian: 24 residuals,
 * 42 weights. */
static void
test_lm_few_frames_two_outputs(void **state)
{
	struct matrix X, Y, Y2;
	struct train_opts o;
	struct train_net_result res;
	struct mlp m;
	struct averr err;
	int hidden = 10;

	(void)state;
	noisy_sine(&X, &Y, 12, 6);
	assert_int_equal(matrix_init(&Y2, 12, 2, &err), 0);
	for (size_t t = 0; t < 12; t++) {
		MATRIX_AT(&Y2, t, 0) = Y.data[t];
		MATRIX_AT(&Y2, t, 1) = cos(X.data[t]);
	}
	course_opts(&o, TRAIN_LM);
	o.max_epochs = 200;
	new_net(&m, &X, &Y2, hidden, 3);
	assert_int_equal(train_net(&m, &X, &Y2, NULL, NULL, &o, 0, NULL, NULL,
	    0, &res, &err), 0);
	print_message("lm, 12 frames, 2 outputs: MSE %.3g after %d epochs\n",
	    res.best_train_mse, res.epochs);
	assert_true(res.best_train_mse < 1e-6);
	mlp_free(&m);
	matrix_free(&X);
	matrix_free(&Y);
	matrix_free(&Y2);
}

/* What the callback saw. */
struct seen {
	double valid[100000];
	int n;
	int cancel_at;
};

static int
record(void *ctx, const struct train_epoch *e)
{
	struct seen *s = ctx;

	assert_int_equal(e->epoch, s->n);
	s->valid[s->n++] = e->valid_mse;
	return s->cancel_at > 0 && e->epoch >= s->cancel_at;
}

/* Early stopping: training a big network on few points of the sine,
 * validated on the true sine elsewhere, overfits; it stops 6 epochs
 * after the best validation epoch and keeps that epoch's weights, whose
 * validation MSE (recomputed) is the lowest seen. */
static void
test_early_stopping(void **state)
{
	struct matrix X, Y, Xv, Yv;
	struct train_opts o;
	struct train_net_result res;
	struct mlp m;
	struct averr err;
	struct seen *s = calloc(1, sizeof *s);
	int hidden = 30, best = 0;
	double *pred, mse = 0;

	(void)state;
	noisy_sine(&X, &Y, 12, 2);
	for (size_t t = 0; t < 12; t++)
		Y.data[t] += (t % 2 ? 0.3 : -0.3);	/* noise to overfit */
	noisy_sine(&Xv, &Yv, 101, 3);
	course_opts(&o, TRAIN_RPROP);
	o.max_epochs = 20000;
	new_net(&m, &X, &Y, hidden, 1);
	assert_int_equal(train_net(&m, &X, &Y, &Xv, &Yv, &o, 0, record, s, 0,
	    &res, &err), 0);
	assert_int_equal(res.stop, TRAIN_STOP_VALID);
	for (int k = 1; k < s->n; k++)
		if (s->valid[k] < s->valid[best])
			best = k;
	assert_int_equal(res.best_epoch, best);
	assert_int_equal(res.epochs, best + 6);
	assert_int_equal(s->n, best + 7);
	pred = malloc(Xv.rows * sizeof *pred);
	assert_int_equal(mlp_predict(&m, Xv.data, Xv.rows, pred, &err), 0);
	for (size_t t = 0; t < Xv.rows; t++)
		mse += (pred[t] - Yv.data[t]) * (pred[t] - Yv.data[t]);
	mse /= (double)Xv.rows;
	assert_true(fabs(mse - s->valid[best]) < 1e-9);
	assert_true(fabs(res.best_valid_mse - s->valid[best]) < 1e-12);
	free(pred);
	free(s);
	mlp_free(&m);
	matrix_free(&X);
	matrix_free(&Y);
	matrix_free(&Xv);
	matrix_free(&Yv);
}

/* A cancel from the callback stops at once with reason cancel. */
static void
test_cancel(void **state)
{
	struct matrix X, Y;
	struct train_opts o;
	struct train_net_result res;
	struct mlp m;
	struct averr err;
	struct seen *s = calloc(1, sizeof *s);
	int hidden = 5;

	(void)state;
	noisy_sine(&X, &Y, 50, 1);
	course_opts(&o, TRAIN_RPROP);
	o.max_epochs = 1000;
	s->cancel_at = 5;
	new_net(&m, &X, &Y, hidden, 1);
	assert_int_equal(train_net(&m, &X, &Y, NULL, NULL, &o, 0, record, s, 0,
	    &res, &err), 0);
	assert_int_equal(res.stop, TRAIN_STOP_CANCEL);
	assert_int_equal(res.epochs, 5);
	free(s);
	mlp_free(&m);
	matrix_free(&X);
	matrix_free(&Y);
}

/* Ridge with lambda 0 recovers an exact linear function, and a large
 * lambda shrinks the weights toward 0. */
static void
test_ridge(void **state)
{
	struct matrix X, Y;
	struct train_opts o;
	struct train_net_result res;
	struct mlp m;
	struct averr err;
	struct rng r;
	double pred[40];

	(void)state;
	assert_int_equal(matrix_init(&X, 40, 3, &err), 0);
	assert_int_equal(matrix_init(&Y, 40, 1, &err), 0);
	rng_seed(&r, 4, 0);
	for (size_t t = 0; t < 40; t++) {
		for (int i = 0; i < 3; i++)
			MATRIX_AT(&X, t, i) = rng_range(&r, -5, 5);
		Y.data[t] = 2 * MATRIX_AT(&X, t, 0) - 3 * MATRIX_AT(&X, t, 1) +
		    0.5 * MATRIX_AT(&X, t, 2) + 1;
	}
	course_opts(&o, TRAIN_RIDGE);
	o.lambda = 0;
	assert_int_equal(mlp_init(&m, 3, NULL, 0, 1, &err), 0);
	mlp_set_ranges(&m, &X, &Y);
	assert_int_equal(train_net(&m, &X, &Y, NULL, NULL, &o, 0, NULL, NULL,
	    0, &res, &err), 0);
	assert_int_equal(res.stop, TRAIN_STOP_SOLVED);
	assert_int_equal(mlp_predict(&m, X.data, 40, pred, &err), 0);
	for (size_t t = 0; t < 40; t++)
		assert_true(fabs(pred[t] - Y.data[t]) < 1e-9);
	o.lambda = 1e6;
	assert_int_equal(train_net(&m, &X, &Y, NULL, NULL, &o, 0, NULL, NULL,
	    0, &res, &err), 0);
	for (int i = 0; i < 3; i++)
		assert_true(fabs(m.w[i]) < 1e-5);
	mlp_free(&m);
	matrix_free(&X);
	matrix_free(&Y);
}

/* A small feature set: 6 audio dims, a visual track that depends on
 * them, every 5th frame silent. */
static void
make_set_n(struct featureset *fs, const char *name, uint64_t seed, size_t n)
{
	struct averr err;
	struct rng r;

	featureset_init(fs);
	fs->name = strdup(name);
	fs->fps = 30;
	fs->has_silence = 1;
	fs->silence[0] = -0.9;
	fs->silence[1] = -2;
	rng_seed(&r, seed, 0);
	assert_int_equal(matrix_init(&fs->audio, n, 6, &err), 0);
	assert_int_equal(matrix_init(&fs->visual, n, 3, &err), 0);
	for (size_t t = 0; t < n; t++) {
		double *a = fs->audio.data + t * 6;

		for (int i = 0; i < 6; i++)
			a[i] = rng_range(&r, -0.8, 1);
		if (t % 5 == 0)
			a[0] = -1;
		MATRIX_AT(&fs->visual, t, 0) = 3 * sin(a[2]) + a[3];
		MATRIX_AT(&fs->visual, t, 1) = a[4] * a[5];
		MATRIX_AT(&fs->visual, t, 2) = 5 * tanh(a[1] + a[2]);
	}
}

/* The same, 120 frames. */
static void
make_set(struct featureset *fs, const char *name, uint64_t seed)
{
	make_set_n(fs, name, seed, 120);
}

/* Two trainings with the same seed give the same weights text; another
 * seed gives another. */
static void
test_same_seed_same_weights(void **state)
{
	struct featureset tr, va;
	struct train_opts o;
	struct train_result res;
	struct model m1, m2, m3;
	struct averr err;
	char *t1, *t2, *t3;

	(void)state;
	make_set(&tr, "tr", 1);
	make_set(&va, "va", 2);
	for (int algo = TRAIN_LM; algo <= TRAIN_GD; algo++) {
		if (algo == TRAIN_RIDGE)
			continue;	/* no random start */
		course_opts(&o, (enum train_algo)algo);
		o.hidden[0] = 6;
		o.max_epochs = 50;
		assert_int_equal(train_model(&m1, &tr, &va, &o, NULL, NULL,
		    &res, &err), 0);
		assert_int_equal(train_model(&m2, &tr, &va, &o, NULL, NULL,
		    &res, &err), 0);
		o.seed = 2;
		assert_int_equal(train_model(&m3, &tr, &va, &o, NULL, NULL,
		    &res, &err), 0);
		assert_int_equal(model_format(&m1, &t1, &err), 0);
		assert_int_equal(model_format(&m2, &t2, &err), 0);
		assert_int_equal(model_format(&m3, &t3, &err), 0);
		assert_string_equal(t1, t2);
		assert_true(strcmp(t1, t3) != 0);
		free(t1);
		free(t2);
		free(t3);
		model_free(&m1);
		model_free(&m2);
		model_free(&m3);
	}
	featureset_free(&tr);
	featureset_free(&va);
}

/* Cancels once network 0 has had its last epoch. */
static int
cancel_after_net0(void *ctx, const struct train_epoch *e)
{
	const int *last = ctx;

	return e->net == 0 && e->epoch >= *last;
}

/* A cancel that comes with the last epoch of a network (which stops on
 * its own then) leaves the networks after it untrained: the run is
 * cancelled, not done. On one processor, so that no other network is
 * training at that moment to take the cancel itself. */
static void
test_cancel_between_networks(void **state)
{
	struct featureset tr, va;
	struct train_opts o;
	struct train_result res;
	struct model m;
	struct averr err;
	cpu_set_t all, one;
	int last = 5;

	(void)state;
	assert_int_equal(sched_getaffinity(0, sizeof all, &all), 0);
	CPU_ZERO(&one);
	for (int c = 0; c < CPU_SETSIZE; c++)
		if (CPU_ISSET(c, &all)) {
			CPU_SET(c, &one);
			break;
		}
	assert_int_equal(sched_setaffinity(0, sizeof one, &one), 0);
	make_set(&tr, "tr", 1);
	make_set(&va, "va", 2);
	course_opts(&o, TRAIN_RPROP);
	o.hidden[0] = 4;
	o.max_epochs = last;
	assert_int_equal(train_model(&m, &tr, &va, &o, cancel_after_net0,
	    &last, &res, &err), 0);
	assert_int_equal(sched_setaffinity(0, sizeof all, &all), 0);
	assert_true(res.nnets > 1);
	assert_int_equal(res.net[0].stop, TRAIN_STOP_EPOCHS);
	assert_int_equal(res.net[1].stop, TRAIN_STOP_NONE);
	assert_int_equal(res.stop, TRAIN_STOP_CANCEL);
	assert_int_equal(res.epochs, last);
	model_free(&m);
	featureset_free(&tr);
	featureset_free(&va);
}

/* Silent frames are left out: changing the visual track on them changes
 * nothing. */
static void
test_silence_left_out(void **state)
{
	struct featureset tr, va;
	struct train_opts o;
	struct train_result res;
	struct model m1, m2;
	struct averr err;
	char *t1, *t2;

	(void)state;
	make_set(&tr, "tr", 1);
	make_set(&va, "va", 2);
	course_opts(&o, TRAIN_RPROP);
	o.hidden[0] = 4;
	o.max_epochs = 20;
	assert_int_equal(train_model(&m1, &tr, &va, &o, NULL, NULL, &res,
	    &err), 0);
	for (size_t t = 0; t < tr.audio.rows; t += 5) {
		MATRIX_AT(&tr.visual, t, 2) = 1000;
		MATRIX_AT(&va.visual, t, 0) = -1000;
	}
	assert_int_equal(train_model(&m2, &tr, &va, &o, NULL, NULL, &res,
	    &err), 0);
	assert_int_equal(model_format(&m1, &t1, &err), 0);
	assert_int_equal(model_format(&m2, &t2, &err), 0);
	assert_string_equal(t1, t2);
	free(t1);
	free(t2);
	model_free(&m1);
	model_free(&m2);
	featureset_free(&tr);
	featureset_free(&va);
}

/* Context and deltas against a direct computation on a ramp: frame t,
 * column c holds 100 t + c. */
static void
test_inputs(void **state)
{
	struct inputs in;
	struct matrix a, x;
	struct averr err;

	(void)state;
	assert_int_equal(matrix_init(&a, 5, 60, &err), 0);
	for (size_t t = 0; t < 5; t++)
		for (size_t c = 0; c < 60; c++)
			MATRIX_AT(&a, t, c) = 100.0 * (double)t + (double)c;
	inputs_plain(&in, 60);
	assert_int_equal(in.own_first, 24);
	assert_int_equal(in.own_n, 12);
	assert_true(inputs_is_plain(&in));
	in.context = 4;
	in.step = 2;
	in.deltas = 1;
	assert_int_equal(inputs_width(&in), 5 * 12 + 24);
	assert_int_equal(inputs_apply(&in, &a, &x, &err), 0);
	for (size_t t = 0; t < 5; t++) {
		for (int j = 0; j < 5; j++) {
			long src = (long)t - 4 + 2 * j;

			src = src < 0 ? 0 : src > 4 ? 4 : src;
			for (int i = 0; i < 12; i++)
				assert_true(MATRIX_AT(&x, t, j * 12 + i) ==
				    100.0 * (double)src + 24 + i);
		}
	}
	/* regression deltas over +-2 frames, clamped: 50 80 100 80 50 */
	assert_true(fabs(MATRIX_AT(&x, 0, 60) - 50) < 1e-12);
	assert_true(fabs(MATRIX_AT(&x, 1, 61) - 80) < 1e-12);
	assert_true(fabs(MATRIX_AT(&x, 2, 71) - 100) < 1e-12);
	/* and their deltas: 0 in the middle, where the deltas are even */
	assert_true(fabs(MATRIX_AT(&x, 2, 72)) < 1e-12);
	matrix_free(&x);
	in.context = 3;
	assert_int_not_equal(inputs_apply(&in, &a, &x, &err), 0);
	matrix_free(&a);
}

/* Give fs 20 utterances of 6 frames: 2 repetitions of 10. */
static void
add_utterances(struct featureset *fs)
{
	fs->nsegs = 20;
	fs->segs = calloc(20, sizeof *fs->segs);
	assert_non_null(fs->segs);
	for (int k = 0; k < 20; k++) {
		fs->segs[k].first = 6 * k;
		fs->segs[k].last = 6 * k + 5;
	}
}

/* The default recipe: in each member a network for w on close temporal
 * context, ridge regression of h1 on the features and their deltas, a
 * network for h2 on wider context, and a second network for w on the
 * same context centred per repetition; each network learns all three
 * dimensions and speaks for its own, and w is the mean of both kinds;
 * with --per-dim a network per dimension of one output. The networks'
 * inputs and dimensions are kept in the model, and predict applies
 * them. Without w's centred networks the others are the same bits. */
static void
test_recipe(void **state)
{
	struct featureset tr, va;
	struct train_opts o;
	struct train_result res;
	struct model m;
	struct matrix track;
	struct averr err;

	(void)state;
	make_set(&tr, "tr", 1);
	make_set(&va, "va", 2);
	add_utterances(&tr);
	train_opts_default(&o);
	o.committee = 2;
	o.max_epochs = 20;
	if (train_model(&m, &tr, &va, &o, NULL, NULL, &res, &err) != 0)
		fail_msg("%s", err.msg);
	assert_int_equal(m.nnets, 8);
	assert_int_equal(train_opts_nets(&o), 8);
	assert_int_equal(model_dim_nets(&m, VIS_W), 4);
	assert_int_equal(model_dim_nets(&m, VIS_H1), 2);
	assert_int_equal(model_dim_nets(&m, VIS_H2), 2);
	for (int c = 0; c < 2; c++) {
		const struct model *mm = &m;
		const struct mlp *w = &mm->net[4 * c], *h2 = &mm->net[4 * c + 2];
		const struct mlp *wr = &mm->net[4 * c + 3];

		for (int d = 0; d < VIS_DIMS; d++) {
			assert_int_equal(model_uses(mm, 4 * c, d), d == VIS_W);
			assert_int_equal(model_uses(mm, 4 * c + 1, d),
			    d == VIS_H1);
			assert_int_equal(model_uses(mm, 4 * c + 2, d),
			    d == VIS_H2);
			assert_int_equal(model_uses(mm, 4 * c + 3, d),
			    d == VIS_W);
		}
		/* the context, then the deltas and delta-deltas */
		assert_int_equal(w->size[0], 17 * 6 + 12);
		assert_int_equal(w->size[w->nlayers], 3);
		assert_int_equal(mm->in[4 * c].context, 8);
		assert_int_equal(mm->in[4 * c].step, 1);
		assert_int_equal(mm->in[4 * c].center, 0);
		assert_int_equal(wr->size[0], 17 * 6 + 12);
		assert_int_equal(mm->in[4 * c + 3].context, 8);
		assert_int_equal(mm->in[4 * c + 3].center, 10);
		assert_int_equal(mm->net[4 * c + 1].size[0], 6 + 12);
		assert_int_equal(mm->net[4 * c + 1].nlayers, 1);
		assert_int_equal(mm->net[4 * c + 1].size[1], 1);
		assert_int_equal(mm->in[4 * c + 1].center, 0);
		assert_int_equal(h2->size[0], 13 * 6 + 12);
		assert_int_equal(h2->size[h2->nlayers], 3);
		assert_int_equal(mm->in[4 * c + 2].context, 12);
		assert_int_equal(mm->in[4 * c + 2].center, 0);
	}
	/* ridge gives every member the same model */
	assert_memory_equal(m.net[1].w, m.net[5].w,
	    m.net[1].nparams * sizeof(double));
	assert_false(memcmp(m.net[0].w, m.net[4].w,
	    m.net[0].nparams * sizeof(double)) == 0);
	assert_false(memcmp(m.net[0].w, m.net[3].w,
	    m.net[0].nparams * sizeof(double)) == 0);
	assert_int_equal(predict_track(&m, &va, &track, &err), 0);
	assert_int_equal(track.rows, va.audio.rows);
	matrix_free(&track);
	{
		struct model plain;

		o.in[VIS_W].center = TRAIN_CENTER_NONE;
		if (train_model(&plain, &tr, &va, &o, NULL, NULL, &res,
		    &err) != 0)
			fail_msg("%s", err.msg);
		assert_int_equal(plain.nnets, 6);
		for (int k = 0; k < 6; k++) {
			const struct mlp *a = &plain.net[k];
			const struct mlp *b = &m.net[k / 3 * 4 + k % 3];

			assert_int_equal(a->nparams, b->nparams);
			assert_memory_equal(a->w, b->w,
			    a->nparams * sizeof(double));
		}
		model_free(&plain);
		o.in[VIS_W].center = TRAIN_CENTER_BOTH;
	}
	model_free(&m);

	o.joint = 0;
	if (train_model(&m, &tr, &va, &o, NULL, NULL, &res, &err) != 0)
		fail_msg("%s", err.msg);
	assert_int_equal(m.nnets, 8);
	for (int k = 0; k < 8; k++) {
		assert_true(model_uses(&m, k, k % 4 == 3 ? VIS_W : k % 4));
		assert_int_equal(m.net[k].size[m.net[k].nlayers], 1);
	}
	model_free(&m);

	/* without centring both ways, three networks a member */
	o.joint = 1;
	o.in[VIS_W].center = TRAIN_CENTER_NONE;
	assert_int_equal(train_opts_nets(&o), 6);
	o.in[VIS_H2].center = TRAIN_CENTER_BOTH;
	o.in[VIS_H1].center = TRAIN_CENTER_BOTH;
	assert_int_equal(train_opts_nets(&o), 10);
	o.in[VIS_W].center = TRAIN_CENTER_BOTH;
	assert_int_equal(train_opts_nets(&o), 12);
	o.in[VIS_W].center = TRAIN_CENTER_NONE;
	o.in[VIS_H1].center = TRAIN_CENTER_NONE;
	o.in[VIS_H2].center = TRAIN_CENTER_NONE;

	/* with one repetition the members stop on the validation set */
	tr.nsegs = 10;
	if (train_model(&m, &tr, &va, &o, NULL, NULL, &res, &err) != 0)
		fail_msg("%s", err.msg);
	assert_false(isnan(res.net[0].best_valid_mse));
	model_free(&m);
	featureset_free(&tr);
	featureset_free(&va);
}

/* The sum of column c of a over the speech frames of utterances
 * lo .. hi - 1 of fs, and their number into *n. */
static double
speech_sum(const struct featureset *fs, const struct matrix *a, int lo,
    int hi, size_t c, size_t *n)
{
	double s = 0;

	*n = 0;
	for (size_t t = (size_t)fs->segs[lo].first;
	    t < (hi < fs->nsegs ? (size_t)fs->segs[hi].first : a->rows); t++)
		if (featureset_is_speech(fs, t)) {
			s += MATRIX_AT(a, t, c);
			(*n)++;
		}
	return s;
}

/* Centred inputs: each repetition's speech frames average 0 in every
 * column, and a constant added to a repetition's frames (columns the
 * silence model does not read) changes nothing a centred model
 * predicts, while it changes what an uncentred one does. */
static void
test_center_inputs(void **state)
{
	struct featureset tr, va;
	struct train_opts o;
	struct train_result res;
	struct model m;
	struct matrix a, t1, t2;
	struct averr err;
	size_t n;
	double most;

	(void)state;
	make_set(&tr, "tr", 1);
	make_set(&va, "va", 2);
	add_utterances(&tr);
	add_utterances(&va);
	assert_int_equal(matrix_copy(&a, &va.audio, &err), 0);
	assert_int_equal(inputs_center(&va, 10, &a, &err), 0);
	for (int r = 0; r < 2; r++)
		for (size_t c = 0; c < 6; c++) {
			double s = speech_sum(&va, &a, 10 * r, 10 * r + 10, c,
			    &n);

			assert_true(n > 20);
			assert_true(fabs(s / (double)n) < 1e-12);
		}
	matrix_free(&a);
	for (int centred = 1; centred >= 0; centred--) {
		train_opts_default(&o);
		o.committee = 2;
		o.max_epochs = 20;
		for (int d = 0; d < VIS_DIMS; d++)
			o.in[d].center = centred ? TRAIN_CENTER_CMN :
			    TRAIN_CENTER_NONE;
		if (train_model(&m, &tr, &va, &o, NULL, NULL, &res,
		    &err) != 0)
			fail_msg("%s", err.msg);
		assert_int_equal(m.in[0].center, centred ? 10 : 0);
		assert_int_equal(predict_track(&m, &va, &t1, &err), 0);
		for (size_t t = 0; t < va.audio.rows; t++)
			for (size_t c = 2; c < 6; c++)
				MATRIX_AT(&va.audio, t, c) +=
				    t < (size_t)va.segs[10].first ? 0.7 : -0.3;
		assert_int_equal(predict_track(&m, &va, &t2, &err), 0);
		for (size_t t = 0; t < va.audio.rows; t++)
			for (size_t c = 2; c < 6; c++)
				MATRIX_AT(&va.audio, t, c) -=
				    t < (size_t)va.segs[10].first ? 0.7 : -0.3;
		most = 0;
		for (size_t i = 0; i < t1.rows * t1.cols; i++)
			if (fabs(t1.data[i] - t2.data[i]) > most)
				most = fabs(t1.data[i] - t2.data[i]);
		if (centred)
			assert_true(most < 1e-9);
		else
			assert_true(most > 1e-3);
		matrix_free(&t1);
		matrix_free(&t2);
		model_free(&m);
	}
	featureset_free(&tr);
	featureset_free(&va);
}

/* The inputs made a block at a time are those of the whole set, bit for
 * bit, whatever the block, with context, deltas and centring. */
static void
test_inputs_maker(void **state)
{
	static const int recipe[][4] = {	/* context, step, deltas, center */
		{ 0, 1, 0, 0 }, { 0, 1, 1, 0 }, { 0, 1, 1, 10 }, { 1, 1, 0, 5 },
		{ 4, 2, 1, 10 }, { 6, 3, 1, 0 }, { 2, 1, 1, 3 },
	};
	static const size_t block[] = { 1, 3, 7, 50, 200 };
	struct featureset fs;
	struct averr err;

	(void)state;
	make_set(&fs, "fs", 3);
	add_utterances(&fs);
	for (size_t r = 0; r < sizeof recipe / sizeof recipe[0]; r++) {
		struct inputs in;
		struct matrix whole;

		inputs_plain(&in, 6);
		in.context = recipe[r][0];
		in.step = recipe[r][1];
		in.deltas = recipe[r][2];
		in.center = recipe[r][3];
		assert_int_equal(inputs_apply_set(&in, &fs, &whole, &err), 0);
		for (size_t b = 0; b < sizeof block / sizeof block[0]; b++) {
			struct inputs_maker mk;
			double *rows = malloc(block[b] * whole.cols *
			    sizeof *rows);

			assert_non_null(rows);
			assert_int_equal(inputs_maker_init(&mk, &in, &fs,
			    block[b], &err), 0);
			for (size_t t0 = 0; t0 < whole.rows; t0 += block[b]) {
				size_t t1 = t0 + block[b] < whole.rows ?
				    t0 + block[b] : whole.rows;

				inputs_maker_rows(&mk, t0, t1, rows);
				assert_memory_equal(rows, whole.data + t0 *
				    whole.cols, (t1 - t0) * whole.cols *
				    sizeof *rows);
			}
			inputs_maker_free(&mk);
			free(rows);
		}
		matrix_free(&whole);
	}
	featureset_free(&fs);
}

/* The track of a committee as it was made before blocks and shared
 * inputs: each network on its own copy of the whole set's inputs,
 * scaled by mlp_predict, the mean of them, silence neutral, smoothed. */
static void
old_track(const struct model *m, const struct featureset *fs,
    struct matrix *track)
{
	struct averr err;
	size_t n = fs->audio.rows;
	double *out = malloc(n * VIS_DIMS * sizeof *out);

	assert_non_null(out);
	assert_int_equal(matrix_init(track, n, VIS_DIMS, &err), 0);
	for (int k = 0; k < m->nnets; k++) {
		struct matrix x;
		int nout = m->net[k].size[m->net[k].nlayers];

		assert_int_equal(inputs_apply_set(&m->in[k], fs, &x, &err), 0);
		assert_int_equal(mlp_predict(&m->net[k], x.data, n, out, &err),
		    0);
		for (int o = 0; o < nout; o++)
			if (model_uses(m, k, m->first_dim[k] + o))
				for (size_t t = 0; t < n; t++)
					MATRIX_AT(track, t, m->first_dim[k] +
					    o) += out[t * (size_t)nout +
					    (size_t)o];
		matrix_free(&x);
	}
	for (size_t t = 0; t < n; t++)
		for (int d = 0; d < VIS_DIMS; d++)
			MATRIX_AT(track, t, d) = featureset_is_speech(fs, t) ?
			    MATRIX_AT(track, t, d) / model_dim_nets(m, d) : 0;
	assert_int_equal(predict_smooth(track, m->smooth, &err), 0);
	free(out);
}

/* predict_track (inputs shared by the networks that take them, the
 * scaling folded into the first layers, blocks of frames) gives the
 * track of the old way to 1e-9 px, on a set of several blocks. */
static void
test_predict_blocks(void **state)
{
	struct featureset tr, va, lng;
	struct train_opts o;
	struct train_result res;
	struct model m;
	struct matrix t1, t2;
	struct averr err;
	double most = 0, size = 0;

	(void)state;
	make_set(&tr, "tr", 1);
	make_set(&va, "va", 2);
	make_set_n(&lng, "long", 4, 1500);
	add_utterances(&tr);
	add_utterances(&va);
	train_opts_default(&o);
	o.committee = 2;
	o.max_epochs = 20;
	o.in[0].center = TRAIN_CENTER_BOTH;
	if (train_model(&m, &tr, &va, &o, NULL, NULL, &res, &err) != 0)
		fail_msg("%s", err.msg);
	assert_true(m.nnets >= 4);
	assert_int_equal(predict_track(&m, &lng, &t1, &err), 0);
	old_track(&m, &lng, &t2);
	for (size_t i = 0; i < t1.rows * t1.cols; i++) {
		if (fabs(t1.data[i] - t2.data[i]) > most)
			most = fabs(t1.data[i] - t2.data[i]);
		size += fabs(t2.data[i]);
	}
	assert_true(size > 1);	/* a track, not all neutral */
	assert_true(most < 1e-9);
	matrix_free(&t1);
	matrix_free(&t2);
	model_free(&m);
	featureset_free(&tr);
	featureset_free(&va);
	featureset_free(&lng);
}

/* Training that would not fit in memory is refused before it starts,
 * in one line naming the memory; a set that fits is not. */
static void
test_memory_refusal(void **state)
{
	struct train_opts o;
	struct averr err;

	(void)state;
	train_opts_default(&o);
	train_opts_settle(&o);
	assert_int_equal(train_check(&o, 60, 4000, &err), 0);
	/* a billion speech frames: terabytes of inputs */
	assert_int_not_equal(train_check(&o, 60, 1000000000, &err), 0);
	assert_non_null(strstr(err.msg, "needs about"));
	assert_non_null(strstr(err.msg, "GB of memory"));
	assert_null(strchr(err.msg, '\n'));
}

/* The Euclidean norm of n values. */
static double
vec_norm(const double *v, size_t n)
{
	double s = 0;

	for (size_t k = 0; k < n; k++)
		s += v[k] * v[k];
	return sqrt(s);
}

/* The gradient of a pass taken in parts (mlp_gradient_add, as training
 * passes go a block at a time) is the whole pass's, and so is its sum
 * of squared errors. */
static void
test_gradient_parts(void **state)
{
	struct matrix X, Y;
	struct mlp m;
	struct mlp_work wk;
	struct averr err;
	double *xs, *ys, *whole, *parts, sse = 0, mse, most = 0;
	size_t n = 1000, part = 300;

	(void)state;
	xor_surface(&X, &Y, 32);
	X.rows = Y.rows = n;
	new_net(&m, &X, &Y, 7, 5);
	xs = malloc(n * 2 * sizeof *xs);
	ys = malloc(n * sizeof *ys);
	whole = malloc(m.nparams * sizeof *whole);
	parts = calloc(m.nparams, sizeof *parts);
	assert_true(xs && ys && whole && parts);
	mlp_scale_inputs(&m, X.data, n, xs);
	mlp_scale_outputs(&m, Y.data, n, ys);
	assert_int_equal(mlp_work_init(&wk, &m, n, &err), 0);
	mlp_forward(&m, &wk, xs);
	mse = mlp_gradient(&m, &wk, ys, whole);
	for (size_t r0 = 0; r0 < n; r0 += part) {
		wk.n = n - r0 < part ? n - r0 : part;
		mlp_forward(&m, &wk, xs + r0 * 2);
		sse += mlp_gradient_add(&m, &wk, ys + r0, n, parts);
	}
	for (size_t k = 0; k < m.nparams; k++)
		if (fabs(whole[k] - parts[k]) > most)
			most = fabs(whole[k] - parts[k]);
	assert_true(vec_norm(whole, m.nparams) > 1e-3);
	assert_true(most < 1e-14);
	assert_true(fabs(sse / (double)n - mse) < 1e-14);
	wk.n = n;
	mlp_work_free(&wk);
	mlp_free(&m);
	free(xs);
	free(ys);
	free(whole);
	free(parts);
	matrix_free(&X);
	matrix_free(&Y);
}

int
main(void)
{
	const struct CMUnitTest tests[] = {
		cmocka_unit_test(test_fit_known_functions),
		cmocka_unit_test(test_lm_few_frames),
		cmocka_unit_test(test_lm_few_frames_two_outputs),
		cmocka_unit_test(test_early_stopping),
		cmocka_unit_test(test_cancel),
		cmocka_unit_test(test_cancel_between_networks),
		cmocka_unit_test(test_ridge),
		cmocka_unit_test(test_same_seed_same_weights),
		cmocka_unit_test(test_silence_left_out),
		cmocka_unit_test(test_inputs),
		cmocka_unit_test(test_recipe),
		cmocka_unit_test(test_center_inputs),
		cmocka_unit_test(test_inputs_maker),
		cmocka_unit_test(test_predict_blocks),
		cmocka_unit_test(test_memory_refusal),
		cmocka_unit_test(test_gradient_parts),
	};

	return cmocka_run_group_tests(tests, NULL, NULL);
}
