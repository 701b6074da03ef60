/* store-run.h: training runs and their per-epoch curves in the store. */
#ifndef AVANIM_STORE_RUN_H
#define AVANIM_STORE_RUN_H

#include <stddef.h>
#include <stdint.h>

#include "model.h"
#include "store.h"
#include "train.h"

/* What a new run is started with. Strings are borrowed. */
struct run_new {
	const char *name;
	const char *algo;	/* "lm", "rprop", "adam", "ridge", "imported" */
	const char *hidden;	/* "20" or "20,10"; NULL for none */
	int nets;
	const char *config;	/* JSON of every option */
	const char *train_set;	/* names; NULL when none */
	const char *valid_set;
	int64_t seed;
	int max_epochs;
	const char *frontend;	/* the training set's (frontend_text) */
};

/* One run as stored. Strings are owned (free with store_run_free);
 * numbers that are NULL in the store are NaN (doubles) or -1 (ints). */
struct run_info {
	int64_t id;
	char *name;
	char *status;		/* running, done, stopped, failed */
	char *algo;
	char *hidden;
	int nets;
	char *config;
	char *train_set;
	char *valid_set;
	int64_t seed;
	int64_t pid;
	int64_t pid_start;	/* process_start_ticks of pid; -1: unknown */
	char *host;
	char started[32];
	char updated[32];
	char finished[32];
	int epochs;
	int max_epochs;
	double elapsed_s;
	int best_epoch;
	double best_valid_mse;
	char *stop_reason;
	int has_weights;
	char *frontend;		/* its features' front end; NULL: unknown */
	int64_t changed;	/* the run change count when it last changed */
};

/* A name "run-N" that no run has yet (N the next id). */
int store_run_default_name(struct store *st, char *out, size_t size,
    struct averr *err);

/*
 * Record a new run as running, owned by this process (its pid and
 * gethostname), started now; *id is its id. Fails when a run of that
 * name exists. Call inside a transaction.
 */
int store_run_begin(struct store *st, const struct run_new *r, int64_t *id,
    struct averr *err);

/* Append n epochs to the run's curves, and set its epoch count and
 * elapsed seconds and its updated time to now. In a transaction. */
int store_run_progress(struct store *st, int64_t id,
    const struct train_epoch *e, size_t n, int epochs, double elapsed_s,
    struct averr *err);

/*
 * End a run: status "done", "stopped" or "failed", why (a stop word),
 * its best epoch and validation MSE (NaN for none), epoch count, elapsed
 * seconds and weights text (NULL for none). In a transaction.
 */
int store_run_finish(struct store *st, int64_t id, const char *status,
    const char *stop_reason, int best_epoch, double best_valid_mse,
    int epochs, double elapsed_s, const char *weights, struct averr *err);

/* Load the run named name, or with this id. */
int store_run_get(struct store *st, const char *name, struct run_info *r,
    struct averr *err);
int store_run_get_id(struct store *st, int64_t id, struct run_info *r,
    struct averr *err);
void store_run_free(struct run_info *r);

/* All runs by id; *out owned by the caller. */
int store_run_list(struct store *st, struct run_info **out, size_t *n,
    struct averr *err);
void store_run_list_free(struct run_info *list, size_t n);

/* The run's curves, ordered by network then epoch; *out is malloc'd,
 * owned by the caller (NULL when there are none). */
int store_run_curves(struct store *st, int64_t id, struct train_epoch **out,
    size_t *n, struct averr *err);

/*
 * The run change count: it moves on every insert, update and delete of
 * a run (triggers, schema.c), and a run's changed field holds its value
 * as of the run's last change. Reading it reads one row.
 */
int store_run_change_count(struct store *st, int64_t *count,
    struct averr *err);

/* The runs whose changed field is above since, in id order (an array
 * of *n, owned by the caller: store_run_list_free). */
int store_run_list_changed(struct store *st, int64_t since,
    struct run_info **out, size_t *n, struct averr *err);

/* The number of runs, read from an index. */
int store_run_count(struct store *st, int64_t *n, struct averr *err);

/* Each network's last epoch of the run, one row per network in net
 * order (only net and epoch are set; the other fields are NaN): what
 * train_progress needs, without reading the curves. *out is owned by
 * the caller. */
int store_run_last_epochs(struct store *st, int64_t id,
    struct train_epoch **out, size_t *n, struct averr *err);

/* The run's weights text (malloc'd, owned by the caller); fails saying
 * so when the run has none yet. */
int store_run_weights(struct store *st, const char *name, char **text,
    struct averr *err);

/* The run's trained mapping, parsed from its weights text (model is
 * initialised here; free with model_free). */
int store_run_model(struct store *st, const char *name, struct model *model,
    struct averr *err);

/*
 * Runs left "running" on this host by a trainer that is gone are
 * failed ("process died"), in one transaction of their own. Gone: no
 * process has the recorded pid, or the one that has it did not start
 * when the trainer did (pid_start), so a reused pid keeps no run alive.
 */
int store_run_reap_dead(struct store *st, struct averr *err);

#endif
