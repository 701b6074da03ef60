/* cv.h: cross-validation by repetition on a stored set, the pooled
 * errors stored as an evaluation: the whole of avanim cv. */
#ifndef AVANIM_APP_CV_H
#define AVANIM_APP_CV_H

#include <stddef.h>
#include <stdint.h>

#include "error.h"
#include "metrics.h"
#include "progress.h"
#include "train-opts.h"

/* The most folds (repetitions). */
#define CV_MAX_REPS 100

/* What to cross-validate. Strings are borrowed. */
struct cv_request {
	const char *on;		/* the set */
	const char *shard;	/* store set and evaluation there, or NULL */
	const char *label;	/* the configuration's name, or NULL: kept in
				 * the evaluation ("label") */
	int reps;		/* the set's utterances are this many
				 * repetitions, one fold each; 0: those
				 * of o.rep_len utterances (app_cv sets
				 * it) */
	int json;		/* print as JSON (the command's) */
	struct train_args t;	/* the training options */
	progress_fn progress;	/* before each fold ("fold"); may be NULL */
	void *progress_ctx;
};

/* One fold's figures, for the report. */
struct cv_fold {
	int test_rep, valid_rep;	/* 0-based */
	size_t train_frames;		/* speech frames trained on */
	struct metrics_row test;	/* on the held-out repetition */
	int epochs;
	double elapsed_s;
};

/* What was measured and stored. */
struct cv_made {
	int64_t id;			/* the evaluation's */
	struct metrics_result r;	/* pooled over the held-out frames */
	struct cv_fold folds[CV_MAX_REPS];
	double elapsed_s;
	char *json;			/* the stored document, malloc'd */
};

/*
 * Cross-validate q in the store at db_path: each repetition held out in
 * turn, trained on the rest, stopped early on the next one (or on
 * training repetitions for a committee by repetition), measured on the
 * held-out one; the pooled errors stored as a "cv" evaluation (in
 * q->shard when given, with the set). Free made with cv_made_free,
 * also on failure.
 */
int app_cv(const char *db_path, struct cv_request *q, struct cv_made *made,
    struct averr *err);
void cv_made_free(struct cv_made *made);

/* Whether the set on in the store at db_path can be cross-validated as
 * app_cv would, before any fold trains: it exists, has a visual track,
 * and its utterances make *reps repetitions (0: those of 10 utterances,
 * whose number *reps becomes); 0, or -1 with the reason in err. */
int app_cv_check(const char *db_path, const char *on, int *reps,
    struct averr *err);

#endif
