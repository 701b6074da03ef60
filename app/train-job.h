/* train-job.h: a mapping trained on a stored set, recorded live in the
 * store: the whole of avanim train. */
#ifndef AVANIM_APP_TRAIN_JOB_H
#define AVANIM_APP_TRAIN_JOB_H

#include "error.h"
#include "model.h"
#include "progress.h"
#include "run.h"
#include "train.h"
#include "train-opts.h"

/* What to train. Strings are borrowed. */
struct train_request {
	const char *train;	/* the set to train on */
	const char *valid;	/* the set to stop early on */
	const char *name;	/* the run's name, or NULL for run-N */
	int json;		/* print as JSON (the command's) */
	struct train_args t;	/* the training options */
	/* After each epoch, with the networks as the unit and the stage
	 * ("net 2/3"); a non-zero return stops training after it, the run
	 * keeping its best weights (stopped). May be NULL. */
	progress_fn progress;
	void *progress_ctx;
};

/* What was trained. */
struct train_made {
	char name[256];		/* the run's */
	struct train_result res;
	struct model model;	/* free with model_free */
	int stopped;		/* by progress: the run is stopped */
	char stop_why[RUN_WHY_MAX];	/* then what show says of it */
};

/*
 * Train q in the store at db_path: both sets loaded and checked, the run
 * recorded as running in its own transaction before training starts,
 * each epoch written as it comes, and the end (done, stopped or
 * failed, with the weights) in one last transaction. made->model is
 * set up here (free it, also on failure).
 */
int app_train(const char *db_path, struct train_request *q,
    struct train_made *made, struct averr *err);

#endif
