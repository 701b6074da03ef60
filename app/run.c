/* run.c: record a training run in the store as it trains. */
#include "config.h"

#include "run.h"

#include <fcntl.h>
#include <math.h>
#include <signal.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "child.h"
#include "frontend.h"
#include "outfile.h"
#include "predict.h"
#include "progress.h"
#include "store-set.h"
#include "train-opts.h"
#include "vec.h"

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

/* The room a failed run needs to say why on a full disk: a few pages of
 * the store's write-ahead log. */
#define RUN_RESERVE_BYTES (256 * 1024)

/*
 * Disk space held beside the store at path: a file of RUN_RESERVE_BYTES
 * allocated in its folder and unlinked at once, so that nothing is left
 * behind however the trainer ends; closing it frees the space. -1 when
 * it cannot be had (the run goes on without).
 */
static int
reserve_space(const char *path)
{
	const char *slash = strrchr(path, '/');
	char tmpl[4096];
	int fd, n;

	if (slash == NULL)
		n = snprintf(tmpl, sizeof tmpl, ".avanim-reserve-XXXXXX");
	else
		n = snprintf(tmpl, sizeof tmpl, "%.*s/.avanim-reserve-XXXXXX",
		    (int)(slash - path), path);
	if (n < 0 || (size_t)n >= sizeof tmpl || (fd = mkstemp(tmpl)) < 0)
		return -1;
	unlink(tmpl);
	if (posix_fallocate(fd, 0, RUN_RESERVE_BYTES) != 0) {
		close(fd);
		return -1;
	}
	return fd;
}

/* Give the reserved space back (for the last word of a failed run). */
static void
release_space(struct run_record *r)
{
	if (r->reserve > 0)
		close(r->reserve - 1);
	r->reserve = 0;
}

int
run_record_begin(struct run_record *r, struct store *st,
    const struct run_start *s, struct averr *err)
{
	struct train_opts settled = *s->opts;
	const struct train_opts *o = &settled;
	struct run_new rn;
	struct frontend fe;
	char hidden[128], algo[64], *config, fet[FRONTEND_TEXT_MAX];

	/* The run records what training will do (one ridge model). */
	train_opts_settle(&settled);
	memset(r, 0, sizeof *r);
	r->st = st;
	r->nnets = train_opts_nets(o);
	train_opts_algo_text(o, algo, sizeof algo);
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
	rn.algo = algo;
	rn.hidden = train_opts_has_hidden(o) ? hidden : NULL;
	rn.nets = r->nnets;
	rn.config = config;
	rn.train_set = s->train->name;
	rn.valid_set = s->valid->name;
	rn.seed = (int64_t)o->seed;
	rn.max_epochs = o->max_epochs;
	featureset_frontend(s->train, &fe);
	rn.frontend = frontend_text(&fe, fet);
	if (store_run_begin(st, &rn, &r->id, err) != 0)
		goto rollback;
	if (store_commit(st, err) != 0)
		goto fail;
	free(config);
	r->last_flush = progress_now();
	r->reserve = reserve_space(store_path(st)) + 1;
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
	if (VEC_GROW_FROM(r->buf, r->n + 1, r->cap, 256) != 0)
		return averr_set(&r->err, "out of memory for the training "
		    "curves");
	r->buf[r->n++] = *e;
	/* validation is checked every few epochs: count the epochs, not
	 * the reports */
	if (e->net != r->net) {
		r->net = e->net;
		r->last_epoch = 0;
	}
	r->epochs += e->epoch - r->last_epoch;
	r->last_epoch = e->epoch;
	if (progress_now() - r->last_flush >= FLUSH_EVERY_S)
		return flush(r, e->elapsed_s);
	return 0;
}

/* The run failed and even its last epochs could not be written (a full
 * disk): with the reserved space given back, only its status and reason
 * in the smallest transaction there is. */
static int
record_failure(struct run_record *r, const char *reason, struct averr *err)
{
	release_space(r);
	if (store_begin(r->st, err) != 0)
		return -1;
	if (store_run_finish(r->st, r->id, "failed", reason, -1, NAN,
	    r->epochs, NAN, NULL, err) != 0) {
		store_rollback(r->st);
		return -1;
	}
	return store_commit(r->st, err);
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
		return train_rc != 0 ? record_failure(r, reason, err) : -1;
	}
	if (store_commit(r->st, err) != 0)
		return train_rc != 0 ? record_failure(r, reason, err) : -1;
	r->n = 0;
	return 0;
}

void
run_record_free(struct run_record *r)
{
	free(r->buf);
	r->buf = NULL;
	r->n = r->cap = 0;
	release_space(r);
}

int
run_cancel(struct store *st, const struct run_info *u, struct averr *err)
{
	char host[256] = "";

	gethostname(host, sizeof host - 1);
	if (strcmp(u->status, "running") != 0)
		return averr_set(err, "%s is %s, not running", u->name,
		    u->status);
	if (u->pid <= 0 || u->host == NULL || strcmp(u->host, host) != 0)
		return averr_set(err, "%s runs on %s: cancel it there", u->name,
		    u->host ? u->host : "another host");
	/* Only the trainer that wrote the pid is signalled: the pid may
	 * have been reused, or the store copied from a host of that name. */
	if (!process_is((pid_t)u->pid, u->pid_start)) {
		if (store_run_reap_dead(st, err) != 0)
			return -1;
		return 1;
	}
	if (u->pid_start <= 0)
		return averr_set(err, "cannot tell whether process %lld is the "
		    "trainer of %s (an older avanim recorded it): stop it "
		    "yourself", (long long)u->pid, u->name);
	if (kill((pid_t)u->pid, SIGTERM) != 0)
		return averr_set(err, "cannot stop process %lld of %s",
		    (long long)u->pid, u->name);
	return 0;
}

/* The first network of r that has no trained epoch in e[0..n), or -1;
 * a ridge network's one report (epoch 0, no gradient) is its solution. */
static int
untrained_net(const struct run_info *r, const struct train_epoch *e,
    size_t n)
{
	for (int net = 0; net < r->nets; net++) {
		int trained = 0;

		for (size_t k = 0; k < n && !trained; k++)
			trained = e[k].net == net && (e[k].epoch > 0 ||
			    isnan(e[k].grad_norm));
		if (!trained)
			return net;
	}
	return -1;
}

int
run_usable(const struct run_info *r, const struct train_epoch *e,
    size_t n, char *why, size_t size)
{
	int net;

	if (strcmp(r->status, "running") == 0) {
		snprintf(why, size, "is still training");
		return 0;
	}
	if (strcmp(r->status, "failed") == 0) {
		snprintf(why, size, "failed (%s) and has no usable weights",
		    r->stop_reason != NULL ? r->stop_reason : "no reason");
		return 0;
	}
	if (!r->has_weights) {
		snprintf(why, size, "has no weights");
		return 0;
	}
	if (strcmp(r->status, "done") == 0) {
		snprintf(why, size, "%s", "");
		return 1;
	}
	/* stopped: usable only when every network trained */
	if ((net = untrained_net(r, e, n)) >= 0) {
		snprintf(why, size, "was %s before network %d of %d trained; "
		    "it has no usable weights", r->status, net + 1, r->nets);
		return 0;
	}
	snprintf(why, size, "was %s at epoch %d; using its best weights",
	    r->status, r->epochs);
	return 1;
}

int
run_usable_named(struct store *st, const char *run, char *why, size_t size,
    struct averr *err)
{
	struct run_info r;
	struct train_epoch *e = NULL;
	size_t n = 0;
	int ok;

	if (store_run_get(st, run, &r, err) != 0)
		return -1;
	if (store_run_curves(st, r.id, &e, &n, err) != 0) {
		store_run_free(&r);
		return -1;
	}
	ok = run_usable(&r, e, n, why, size);
	free(e);
	store_run_free(&r);
	return ok;
}

/* run_load_model, with the run's id into *id. */
static int
load_model(struct store *st, const char *run, struct model *model,
    int64_t *id, char *note, size_t size, struct averr *err)
{
	struct run_info r;
	struct train_epoch *e = NULL;
	size_t n = 0;
	char why[RUN_WHY_MAX];
	int ok;

	model_init(model);
	if (note != NULL && size > 0)
		note[0] = '\0';
	if (store_run_get(st, run, &r, err) != 0)
		return -1;
	if (store_run_curves(st, r.id, &e, &n, err) != 0) {
		store_run_free(&r);
		return -1;
	}
	ok = run_usable(&r, e, n, why, sizeof why);
	free(e);
	if (!ok) {
		averr_set(err, "run %s %s", r.name, why);
		store_run_free(&r);
		return -1;
	}
	if (why[0] != '\0' && note != NULL)
		snprintf(note, size, "run %s %s", r.name, why);
	*id = r.id;
	store_run_free(&r);
	return store_run_model(st, run, model, err);
}

int
run_load_model(struct store *st, const char *run, struct model *model,
    char *note, size_t size, struct averr *err)
{
	int64_t id;

	return load_model(st, run, model, &id, note, size, err);
}

int
app_run_track(struct store *st, const char *run,
    const struct featureset *fs, struct matrix *track, int64_t *run_id,
    char *note, size_t size, struct averr *err)
{
	struct model m;
	int64_t id = 0;
	int rc;

	memset(track, 0, sizeof *track);
	if (run_id != NULL)
		*run_id = 0;
	if (note != NULL && size > 0)
		note[0] = '\0';
	if (run == NULL || run[0] == '\0') {
		if (fs->visual.rows == 0)
			return averr_set(err, "%s has no visual track of its "
			    "own: choose a run's prediction", fs->name);
		return matrix_copy(track, &fs->visual, err);
	}
	/* A run that failed or was stopped before its networks trained is
	 * refused; one that was stopped later says so in note. */
	if (load_model(st, run, &m, &id, note, size, err) != 0) {
		model_free(&m);
		return -1;
	}
	/* the run named, for compare's several and render's one alike */
	if ((rc = predict_track(&m, fs, track, err)) != 0) {
		char what[128];

		snprintf(what, sizeof what, "run %s", run);
		averr_prefix(err, what);
	}
	model_free(&m);
	if (rc == 0 && run_id != NULL)
		*run_id = id;
	return rc;
}

int
app_predict(const char *db_path, const char *run, const char *on,
    struct matrix *track, struct outguard *guard, char *note, size_t size,
    struct averr *err)
{
	struct store *st;
	struct featureset fs;
	int rc = -1;

	memset(track, 0, sizeof *track);
	if (note != NULL && size > 0)
		note[0] = '\0';
	if (store_open(&st, db_path, STORE_OPEN_EXISTING, err) != 0)
		return -1;
	featureset_init(&fs);
	if ((guard == NULL || store_output_guard(st, guard, err) == 0) &&
	    store_set_get(st, on, &fs, err) == 0)
		rc = app_run_track(st, run, &fs, track, NULL, note, size, err);
	featureset_free(&fs);
	store_close(st);
	return rc;
}

void
run_note_print(const char *cmd, const char *note)
{
	if (note != NULL && note[0] != '\0')
		fprintf(stderr, "avanim: %s: warning: %s\n", cmd, note);
}
