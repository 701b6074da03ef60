/* run.h: record a training run in the store as it trains: begin, an
 * epoch at a time, finish; and cancel a run that another process trains.
 * train, demo and the workbench record and stop runs through here. */
#ifndef AVANIM_APP_RUN_H
#define AVANIM_APP_RUN_H

#include <stddef.h>
#include <stdint.h>

#include "error.h"
#include "featureset.h"
#include "store.h"
#include "store-run.h"
#include "train.h"

/* What a recorded run is started with. Strings are borrowed. */
struct run_start {
	const char *name;	/* the run's name; NULL for a free one */
	const char *prefix;	/* with name NULL: "PREFIX", "PREFIX-2", ...;
				 * NULL for "run-N" */
	const struct train_opts *opts;
	const struct featureset *train, *valid;
	const char *by;		/* what made the run, in its config; or NULL */
};

/* A run being recorded. The epochs are buffered and written with the
 * progress in a short transaction of their own a few times a second. */
struct run_record {
	struct store *st;
	int64_t id;
	char name[256];
	int nnets;		/* networks the run trains */
	int epochs;		/* epochs so far, over all networks */
	struct train_epoch *buf;	/* epochs not yet written */
	size_t n, cap;
	double last_flush;	/* progress_now() of the last write */
	struct averr err;	/* why run_record_epoch failed */
};

/*
 * Record a new run as running, in a transaction of its own so that
 * others see it at once: named s->name, or the first free name (see
 * struct run_start), with the configuration of s->opts. r is set up here;
 * end it with run_record_finish, then free it with run_record_free.
 */
int run_record_begin(struct run_record *r, struct store *st,
    const struct run_start *s, struct averr *err);

/* Keep the epoch e (a train_epoch_fn's argument) and write what is kept
 * when the last write is 0.25 s old; -1 with r->err set when that fails
 * or memory runs out. */
int run_record_epoch(struct run_record *r, const struct train_epoch *e);

/*
 * End the run in one transaction with the epochs still kept: "failed"
 * with why when train_rc (what train_model returned) is not 0, else
 * "stopped" (a cancelled training) or "done", with res's stop reason, best epoch and validation MSE and
 * weights (the model's text; NULL for none).
 */
int run_record_finish(struct run_record *r, int train_rc,
    const struct train_result *res, const char *weights, const char *why,
    struct averr *err);

/* Free what r holds (not the store). */
void run_record_free(struct run_record *r);

/* Ask the process that trains the running run u, on this host, to stop
 * (SIGTERM: it ends after the current epoch, keeping its best weights);
 * -1 saying why when u is not running here. */
int run_cancel(const struct run_info *u, struct averr *err);

#endif
