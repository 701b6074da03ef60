/* run.h: record a training run in the store as it trains: begin, an
 * epoch at a time, finish; and cancel a run that another process trains.
 * train, demo and the workbench record and stop runs through here. */
#ifndef AVANIM_APP_RUN_H
#define AVANIM_APP_RUN_H

#include <stddef.h>
#include <stdint.h>

#include "error.h"
#include "model.h"
#include "featureset.h"
#include "matrix.h"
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
	int net, last_epoch;	/* the network reporting, its last epoch */
	struct train_epoch *buf;	/* epochs not yet written */
	size_t n, cap;
	double last_flush;	/* progress_now() of the last write */
	struct averr err;	/* why run_record_epoch failed */
	int reserve;		/* disk space held beside the store, so that
				 * a failure can still be recorded on a full
				 * disk: its descriptor + 1; 0 for none */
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

/* Free what r holds (not the store), its reserve of disk space too. */
void run_record_free(struct run_record *r);

/* Ask the process that trains the running run u, on this host, to stop
 * (SIGTERM: it ends after the current epoch, keeping its best weights):
 * 0 when asked; 1 when its trainer is gone (no process has the pid it
 * recorded, or another one that started later has): nothing is
 * signalled and the run is failed in st ("process died"); -1 saying
 * why when u is not running here or its process cannot be told apart
 * (no start time recorded). */
int run_cancel(struct store *st, const struct run_info *u,
    struct averr *err);

/* The most run_usable writes, with the terminating NUL. */
#define RUN_WHY_MAX 320

/*
 * Whether the stored run r, with its curves e[0..n) (store_run_curves),
 * has weights that can be used: 1 when it has, 0 when it has not. why
 * (size bytes) says, after the run's name, why not ("has no weights",
 * "is still training", "failed: ...", "was stopped before network 2
 * trained"), or for a usable run that did not finish, what is used
 * ("was stopped at epoch 12; using its best weights"); "" for a run
 * that is done.
 */
int run_usable(const struct run_info *r, const struct train_epoch *e,
    size_t n, char *why, size_t size);

/*
 * run_usable for the stored run named run: 1 or 0 and why, as show says
 * it, or -1 with err.
 */
int run_usable_named(struct store *st, const char *run, char *why,
    size_t size, struct averr *err);

/*
 * Load the trained mapping of the stored run named run into model
 * (initialised here; free with model_free), refusing (-1, err naming the
 * run and why) a run without usable weights (run_usable). note (size
 * bytes, may be NULL) is set to "" or, for a run that was stopped, the
 * warning its users print ("run r4 was stopped at epoch 12; using its
 * best weights").
 */
int run_load_model(struct store *st, const char *run, struct model *model,
    char *note, size_t size, struct averr *err);

/*
 * The track (frames x 3: w, h1, h2, pixels of the data) of fs: the
 * prediction of the stored run named run, refused as run_load_model
 * refuses a run without usable weights, or fs's own visual track when
 * run is NULL or "" (refused when fs has none). track is new, the
 * caller's (matrix_free). run_id (may be NULL) gets the run's id, 0 for
 * none; note (size bytes) "" or what a stopped run's users say
 * (run_load_model). What predict, render, eval, animate and the
 * workbench all use.
 */
int app_run_track(struct store *st, const char *run,
    const struct featureset *fs, struct matrix *track, int64_t *run_id,
    char *note, size_t size, struct averr *err);

/* The track the stored run named run predicts for the stored set on
 * (app_run_track), from the store at db_path: what avanim predict
 * writes. track is new, the caller's; note as app_run_track's. guard
 * (may be NULL) gets the store's files, which the track must not be
 * written over (store_output_guard). */
int app_predict(const char *db_path, const char *run, const char *on,
    struct matrix *track, struct outguard *guard, char *note, size_t size,
    struct averr *err);

/* Print note, when it is not "", as "avanim: CMD: warning: NOTE" on
 * stderr: how the commands say they use a stopped run. */
void run_note_print(const char *cmd, const char *note);

#endif
