/*
 * fann-train.c: the training benchmark's FANN side: the same mapping
 * trained with FANN's RPROP, for comparison with avanim.
 *
 * fann-train TRAIN_A TRAIN_V VALID_A VALID_V TEST_A T1 T2 SEED OUT
 *
 * CSV files of audio (frames x dims) and visual (frames x 3) tracks;
 * frames are speech when audio column 1 > T1 and column 2 > T2. One
 * network per visual dimension, 20 tanh hidden units (symmetric sigmoid,
 * steepness 1) and a linear output, inputs and outputs scaled to
 * [-1, 1] from the training speech frames as avanim does, Nguyen-Widrow
 * initial weights (rand() seeded with SEED + dimension), full-batch RPROP
 * epochs with FANN's defaults, stopped
 * after 6 epochs without a better validation MSE (at most 1000) and kept
 * at the best. The test track (silent frames 0, smoothed over 3 frames
 * as avanim does) is written to OUT with the header w,h1,h2.
 */
#include "config.h"

#include <fann.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "csv.h"
#include "matrix.h"
#include "predict.h"

#define HIDDEN 20
#define MAX_EPOCHS 1000
#define MAX_FAIL 6

struct range {
	double lo, hi;
};

static double
scale(double x, struct range r)
{
	return r.hi > r.lo ? 2 * (x - r.lo) / (r.hi - r.lo) - 1 : 0;
}

static int
is_speech(const struct matrix *a, size_t t, double t1, double t2)
{
	return MATRIX_AT(a, t, 0) > t1 && MATRIX_AT(a, t, 1) > t2;
}

/* The speech frames of (a, v) as FANN data for visual dimension d. */
static struct fann_train_data *
make_data(const struct matrix *a, const struct matrix *v, int d, double t1,
    double t2, const struct range *in, struct range out)
{
	struct fann_train_data *data;
	unsigned int n = 0, k = 0;

	for (size_t t = 0; t < a->rows; t++)
		n += (unsigned int)is_speech(a, t, t1, t2);
	data = fann_create_train(n, (unsigned int)a->cols, 1);
	if (data == NULL)
		return NULL;
	for (size_t t = 0; t < a->rows; t++) {
		if (!is_speech(a, t, t1, t2))
			continue;
		for (size_t i = 0; i < a->cols; i++)
			data->input[k][i] = (fann_type)scale(MATRIX_AT(a, t, i),
			    in[i]);
		data->output[k][0] = (fann_type)scale(MATRIX_AT(v, t, d), out);
		k++;
	}
	return data;
}

static int
load(const char *path, struct matrix *m)
{
	struct averr err;

	if (csv_load(path, m, NULL, &err) != 0) {
		fprintf(stderr, "fann-train: %s\n", err.msg);
		return -1;
	}
	return 0;
}

int
main(int argc, char **argv)
{
	struct matrix ta, tv, va, vv, xa, track;
	struct range *in, out;
	struct averr err;
	double t1, t2;
	FILE *fp;

	if (argc != 10) {
		fprintf(stderr, "usage: fann-train TRAIN_A TRAIN_V VALID_A "
		    "VALID_V TEST_A T1 T2 SEED OUT\n");
		return 2;
	}
	if (load(argv[1], &ta) || load(argv[2], &tv) || load(argv[3], &va) ||
	    load(argv[4], &vv) || load(argv[5], &xa))
		return 1;
	t1 = strtod(argv[6], NULL);
	t2 = strtod(argv[7], NULL);
	in = calloc(ta.cols, sizeof *in);
	for (size_t i = 0; i < ta.cols; i++) {
		int first = 1;

		for (size_t t = 0; t < ta.rows; t++) {
			double x = MATRIX_AT(&ta, t, i);

			if (!is_speech(&ta, t, t1, t2))
				continue;
			if (first || x < in[i].lo)
				in[i].lo = x;
			if (first || x > in[i].hi)
				in[i].hi = x;
			first = 0;
		}
	}
	if (matrix_init(&track, xa.rows, 3, &err) != 0)
		return 1;
	for (int d = 0; d < 3; d++) {
		struct fann_train_data *tr, *vd;
		struct fann *ann, *best = NULL;
		float best_mse = 0;
		int fails = 0, first = 1;

		for (size_t t = 0; t < ta.rows; t++) {
			double y = MATRIX_AT(&tv, t, d);

			if (!is_speech(&ta, t, t1, t2))
				continue;
			if (first || y < out.lo)
				out.lo = y;
			if (first || y > out.hi)
				out.hi = y;
			first = 0;
		}
		tr = make_data(&ta, &tv, d, t1, t2, in, out);
		vd = make_data(&va, &vv, d, t1, t2, in, out);
		ann = fann_create_standard(3, (unsigned int)ta.cols, HIDDEN, 1);
		if (tr == NULL || vd == NULL || ann == NULL)
			return 1;
		fann_set_activation_function_hidden(ann,
		    FANN_SIGMOID_SYMMETRIC);
		fann_set_activation_function_output(ann, FANN_LINEAR);
		fann_set_activation_steepness_hidden(ann, 1);
		fann_set_activation_steepness_output(ann, 1);
		fann_set_training_algorithm(ann, FANN_TRAIN_RPROP);
		/* FANN seeds rand() from the clock when it creates a
		 * network: seed it again for repeatable weights */
		srand((unsigned int)strtoul(argv[8], NULL, 10) + (unsigned)d);
		fann_init_weights(ann, tr);
		for (int e = 0; e <= MAX_EPOCHS && fails < MAX_FAIL; e++) {
			float mse;

			if (e > 0)
				fann_train_epoch(ann, tr);
			mse = fann_test_data(ann, vd);
			if (best == NULL || mse < best_mse) {
				if (best != NULL)
					fann_destroy(best);
				best = fann_copy(ann);
				best_mse = mse;
				fails = 0;
			} else {
				fails++;
			}
		}
		for (size_t t = 0; t < xa.rows; t++) {
			fann_type x[4096], *y;

			if (!is_speech(&xa, t, t1, t2))
				continue;
			for (size_t i = 0; i < xa.cols && i < 4096; i++)
				x[i] = (fann_type)scale(MATRIX_AT(&xa, t, i),
				    in[i]);
			y = fann_run(best, x);
			MATRIX_AT(&track, t, d) = ((double)y[0] + 1) *
			    (out.hi - out.lo) / 2 + out.lo;
		}
		fann_destroy(best);
		fann_destroy(ann);
		fann_destroy_train(tr);
		fann_destroy_train(vd);
	}
	if (predict_smooth(&track, 3, &err) != 0)
		return 1;
	fp = fopen(argv[9], "w");
	if (fp == NULL || csv_write(fp, &track, "w,h1,h2") != 0 ||
	    fclose(fp) != 0) {
		fprintf(stderr, "fann-train: cannot write %s\n", argv[9]);
		return 1;
	}
	return 0;
}
