/* run.c: record a training run in the store as it trains. */
#include "config.h"

#include "run.h"

#include <math.h>
#include <signal.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "progress.h"
#include "train-opts.h"

/* How often the run's progress is written, in seconds. */
#define FLUSH_EVERY_S 0.25

/* The first of "PREFIX", "PREFIX-2", "PREFIX-3", ... that no run has. */
static int
free_name(struct store *st, const char *prefix, char *out, size_t size,
    struct averr *err)
{
	for (int k = 1; k < 10000; k++) {
		struct run_info info;
		struct averr ignored;

		if (k == 1)
			snprintf(out, size, "%s", prefix);
		else
			snprintf(out, size, "%s-%d", prefix, k);
		memset(&info, 0, sizeof info);
		if (store_run_get(st, out, &info, &ignored) != 0)
			return 0;
		store_run_free(&info);
	}
	return averr_set(err, "no free run name starting %s", prefix);
}

/* The run's name into r->name; in the transaction. */
static int
choose_name(struct run_record *r, const struct run_start *s,
    struct averr *err)
{
	if (s->name != NULL) {
		snprintf(r->name, sizeof r->name, "%s", s->name);
		return 0;
	}
	if (s->prefix != NULL)
		return free_name(r->st, s->prefix, r->name, sizeof r->name, err);
	return store_run_default_name(r->st, r->name, sizeof r->name, err);
}

int
run_record_begin(struct run_record *r, struct store *st,
    const struct run_start *s, struct averr *err)
{
	struct train_opts settled = *s->opts;
	const struct train_opts *o = &settled;
	struct run_new rn;
	char hidden[128], *config;

	/* The run records what training will do (one ridge model). */
	train_opts_settle(&settled);
	memset(r, 0, sizeof *r);
	r->st = st;
	r->nnets = (o->joint ? 1 : VIS_DIMS) * o->committee;
	config = train_config_json(o, s->train->name, s->valid->name, s->by);
	if (config == NULL)
		return averr_set(err, "out of memory");
	train_opt_hidden_text(o, hidden, sizeof hidden);
	if (store_begin(st, err) != 0)
		goto fail;
	if (choose_name(r, s, err) != 0)
		goto rollback;
	memset(&rn, 0, sizeof rn);
	rn.name = r->name;
	rn.algo = train_algo_name(o->algo);
	rn.hidden = o->algo == TRAIN_RIDGE ? NULL : hidden;
	rn.nets = r->nnets;
	rn.config = config;
	rn.train_set = s->train->name;
	rn.valid_set = s->valid->name;
	rn.seed = (int64_t)o->seed;
	rn.max_epochs = o->max_epochs;
	if (store_run_begin(st, &rn, &r->id, err) != 0)
		goto rollback;
	if (store_commit(st, err) != 0)
		goto fail;
	free(config);
	r->last_flush = progress_now();
	return 0;
rollback:
	store_rollback(st);
fail:
	free(config);
	return -1;
}

/* Write the kept epochs and the progress, in one short transaction. */
static int
flush(struct run_record *r, double elapsed_s)
{
	if (store_begin(r->st, &r->err) != 0)
		return -1;
	if (store_run_progress(r->st, r->id, r->buf, r->n, r->epochs,
	    elapsed_s, &r->err) != 0) {
		store_rollback(r->st);
		return -1;
	}
	if (store_commit(r->st, &r->err) != 0)
		return -1;
	r->n = 0;
	r->last_flush = progress_now();
	return 0;
}

int
run_record_epoch(struct run_record *r, const struct train_epoch *e)
{
	if (r->n == r->cap) {
		size_t ncap = r->cap ? r->cap * 2 : 256;
		struct train_epoch *g = realloc(r->buf, ncap * sizeof *g);

		if (g == NULL)
			return averr_set(&r->err, "out of memory for the "
			    "training curves");
		r->buf = g;
		r->cap = ncap;
	}
	r->buf[r->n++] = *e;
	if (e->epoch > 0)
		r->epochs++;
	if (progress_now() - r->last_flush >= FLUSH_EVERY_S)
		return flush(r, e->elapsed_s);
	return 0;
}

int
run_record_finish(struct run_record *r, int train_rc,
    const struct train_result *res, const char *weights, const char *why,
    struct averr *err)
{
	char reason[AVERR_MAX + 16];
	const char *status;

	status = train_rc != 0 ? "failed" : res->stop == TRAIN_STOP_CANCEL ?
	    "stopped" : "done";
	snprintf(reason, sizeof reason, "error: %s", why != NULL ? why : "");
	if (store_begin(r->st, err) != 0)
		return -1;
	if (store_run_progress(r->st, r->id, r->buf, r->n, r->epochs,
	    res->elapsed_s, err) != 0 ||
	    store_run_finish(r->st, r->id, status, train_rc != 0 ? reason :
	    train_stop_word(res->stop), train_rc != 0 ? -1 : res->best_epoch,
	    train_rc != 0 ? NAN : res->best_valid_mse, r->epochs,
	    res->elapsed_s, weights, err) != 0) {
		store_rollback(r->st);
		return -1;
	}
	if (store_commit(r->st, err) != 0)
		return -1;
	r->n = 0;
	return 0;
}

void
run_record_free(struct run_record *r)
{
	free(r->buf);
	r->buf = NULL;
	r->n = r->cap = 0;
}

int
run_cancel(const struct run_info *u, struct averr *err)
{
	char host[256] = "";

	gethostname(host, sizeof host - 1);
	if (strcmp(u->status, "running") != 0)
		return averr_set(err, "%s is %s, not running", u->name,
		    u->status);
	if (u->pid <= 0 || u->host == NULL || strcmp(u->host, host) != 0)
		return averr_set(err, "%s runs on %s: cancel it there", u->name,
		    u->host ? u->host : "another host");
	if (kill((pid_t)u->pid, SIGTERM) != 0)
		return averr_set(err, "cannot stop process %lld of %s",
		    (long long)u->pid, u->name);
	return 0;
}
