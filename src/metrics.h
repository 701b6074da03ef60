/* metrics.h: how close a predicted visual track is to the true one. */
#ifndef AVANIM_METRICS_H
#define AVANIM_METRICS_H

#include <stddef.h>

#include "error.h"
#include "featureset.h"
#include "matrix.h"
#include "segment.h"

/* Index of the figure over all three dimensions, after VIS_W, VIS_H1,
 * VIS_H2 in the arrays below. */
enum { METRIC_ALL = VIS_DIMS, METRIC_SLOTS = VIS_DIMS + 1 };

/*
 * Running sums for one group of frames (all of them, or one label's),
 * for each visual dimension: enough for RMSE and Pearson correlation of
 * the prediction and of the always-neutral (all-zero) predictor, and
 * mergeable across sets (cross-validation folds).
 */
struct metrics_sums {
	size_t frames;
	double n;			/* frames, as a double */
	double mean_t[VIS_DIMS];	/* running means of truth */
	double mean_p[VIS_DIMS];	/* and of prediction */
	double m2_t[VIS_DIMS];		/* sums of squared deviations */
	double m2_p[VIS_DIMS];
	double c_tp[VIS_DIMS];		/* sum of co-deviations */
	double sse[VIS_DIMS];		/* sum of (pred - truth)^2, px^2 */
	double ssn[VIS_DIMS];		/* sum of truth^2: the neutral SSE */
};

/* The figures of one group. Units of RMSE are those of the visual track
 * (pixels); a correlation that is undefined (a constant track, or no
 * frames) is NaN. [METRIC_ALL] is the RMSE over all three dimensions
 * (root of the mean of the three mean squared errors) and the mean of
 * the three correlations. The neutral predictor is constant, so only its
 * RMSE is kept. */
struct metrics_row {
	char label[SEGMENT_LABEL_MAX];	/* "" for the overall row */
	size_t frames;
	double rmse[METRIC_SLOTS];
	double corr[METRIC_SLOTS];
	double neutral_rmse[METRIC_SLOTS];
};

/*
 * The accumulator: overall sums and one group per label, in the order
 * the labels first appear. Start with metrics_init, feed sets with
 * metrics_add, read with metrics_finish, free with metrics_free.
 */
struct metrics {
	struct metrics_sums all;
	struct metrics_sums *by_label;
	char (*labels)[SEGMENT_LABEL_MAX];
	int nlabels;
	size_t cap, label_cap;	/* of by_label and labels */
};

/* The result: the overall row and one row per label. Owns rows. */
struct metrics_result {
	struct metrics_row overall;
	struct metrics_row *digits;
	int ndigits;
};

void metrics_init(struct metrics *m);
void metrics_free(struct metrics *m);

/*
 * Add the frames of one set: truth and pred are frames x 3 (w, h1, h2),
 * speech (frames bytes, nonzero for speech; NULL for all frames) picks
 * the frames that count. A speech frame counts towards the label of the
 * utterance whose span (utterance_span) holds it, where unlabelled
 * utterances go by "#i" (utterance_label); speech frames before the
 * first utterance count only overall.
 */
int metrics_add(struct metrics *m, const struct matrix *truth,
    const struct matrix *pred, const unsigned char *speech,
    const struct segment *segs, int nsegs, struct averr *err);

/* The figures so far; out->digits is malloc'd (free with
 * metrics_result_free). */
int metrics_finish(const struct metrics *m, struct metrics_result *out,
    struct averr *err);
void metrics_result_free(struct metrics_result *r);

#endif
