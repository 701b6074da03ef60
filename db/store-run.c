/* store-run.c: training runs and their per-epoch curves in the store. */
#include "config.h"

#include "store-run.h"
#include "store-internal.h"
#include "text.h"
#include "child.h"
#include "vec.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

static int
bind_double_or_null(sqlite3_stmt *stmt, int idx, double v)
{
	if (!isfinite(v))
		return sqlite3_bind_null(stmt, idx);
	return sqlite3_bind_double(stmt, idx, v);
}

static double
column_double_or_nan(sqlite3_stmt *stmt, int col)
{
	if (sqlite3_column_type(stmt, col) == SQLITE_NULL)
		return NAN;
	return sqlite3_column_double(stmt, col);
}

static int
column_int_or(sqlite3_stmt *stmt, int col, int dflt)
{
	if (sqlite3_column_type(stmt, col) == SQLITE_NULL)
		return dflt;
	return sqlite3_column_int(stmt, col);
}

int
store_run_default_name(struct store *st, char *out, size_t size,
    struct averr *err)
{
	int64_t next, taken;

	if (store_query_int(st, "SELECT coalesce(max(id), 0) + 1 FROM run",
	    NULL, &next, err) != 0)
		return -1;
	for (;; next++) {
		snprintf(out, size, "run-%lld", (long long)next);
		if (store_query_int(st, "SELECT count(*) FROM run WHERE name = "
		    "?", out, &taken, err) != 0)
			return -1;
		if (taken == 0)
			return 0;
	}
}

int
store_run_begin(struct store *st, const struct run_new *r, int64_t *id,
    struct averr *err)
{
	sqlite3_stmt *stmt;
	char host[256] = "";
	int64_t taken;
	long long started;

	if (name_check(r->name, "run name", err) != 0)
		return -1;
	if (store_query_int(st, "SELECT count(*) FROM run WHERE name = ?",
	    r->name, &taken, err) != 0)
		return -1;
	if (taken != 0)
		return averr_set(err, "a run named '%s' exists already; choose "
		    "another name", r->name);
	gethostname(host, sizeof host - 1);
	if (store_prepare(st, &stmt, "INSERT INTO run (name, status, algo, "
	    "hidden, nets, config, train_set_id, valid_set_id, train_set, "
	    "valid_set, seed, pid, host, updated, max_epochs, frontend, "
	    "pid_start) VALUES "
	    "(?1, 'running', ?2, ?3, ?4, ?5, (SELECT id FROM featureset WHERE "
	    "name = ?6), (SELECT id FROM featureset WHERE name = ?7), ?6, ?7, "
	    "?8, ?9, ?10, datetime('now'), ?11, ?12, ?13)", err) != 0)
		return -1;
	store_bind_text(stmt, 1, r->name);
	store_bind_text(stmt, 2, r->algo);
	store_bind_text(stmt, 3, r->hidden);
	sqlite3_bind_int(stmt, 4, r->nets);
	store_bind_text(stmt, 5, r->config != NULL ? r->config : "{}");
	store_bind_text(stmt, 6, r->train_set);
	store_bind_text(stmt, 7, r->valid_set);
	sqlite3_bind_int64(stmt, 8, r->seed);
	sqlite3_bind_int64(stmt, 9, (int64_t)getpid());
	store_bind_text(stmt, 10, host);
	sqlite3_bind_int(stmt, 11, r->max_epochs);
	store_bind_text(stmt, 12, r->frontend);
	if (process_start_ticks(getpid(), &started) == 0)
		sqlite3_bind_int64(stmt, 13, started);
	if (store_step_done(st, stmt, "cannot record the run", err) != 0)
		return -1;
	*id = sqlite3_last_insert_rowid(st->db);
	return 0;
}

int
store_run_progress(struct store *st, int64_t id, const struct train_epoch *e,
    size_t n, int epochs, double elapsed_s, struct averr *err)
{
	sqlite3_stmt *stmt;

	if (n > 0) {
		if (store_prepare(st, &stmt, "INSERT OR REPLACE INTO run_epoch "
		    "(run_id, net, epoch, train_mse, valid_mse, mu, grad_norm, "
		    "elapsed_s) VALUES (?, ?, ?, ?, ?, ?, ?, ?)", err) != 0)
			return -1;
		for (size_t k = 0; k < n; k++) {
			sqlite3_reset(stmt);
			sqlite3_bind_int64(stmt, 1, id);
			sqlite3_bind_int(stmt, 2, e[k].net);
			sqlite3_bind_int(stmt, 3, e[k].epoch);
			bind_double_or_null(stmt, 4, e[k].train_mse);
			bind_double_or_null(stmt, 5, e[k].valid_mse);
			bind_double_or_null(stmt, 6, e[k].mu);
			bind_double_or_null(stmt, 7, e[k].grad_norm);
			bind_double_or_null(stmt, 8, e[k].elapsed_s);
			if (sqlite3_step(stmt) != SQLITE_DONE) {
				store_fail(st, err, "cannot record an epoch");
				sqlite3_finalize(stmt);
				return -1;
			}
		}
		sqlite3_finalize(stmt);
	}
	if (store_prepare(st, &stmt, "UPDATE run SET epochs = ?, elapsed_s = "
	    "?, updated = datetime('now') WHERE id = ?", err) != 0)
		return -1;
	sqlite3_bind_int(stmt, 1, epochs);
	bind_double_or_null(stmt, 2, elapsed_s);
	sqlite3_bind_int64(stmt, 3, id);
	return store_step_done(st, stmt, "cannot record progress", err);
}

int
store_run_finish(struct store *st, int64_t id, const char *status,
    const char *stop_reason, int best_epoch, double best_valid_mse,
    int epochs, double elapsed_s, const char *weights, struct averr *err)
{
	sqlite3_stmt *stmt;
	int64_t blob = 0;

	/* the text's bytes go to the blob table; the row names them (the
	 * weights it named before go with a trigger, schema.c) */
	if (weights != NULL && store_blob_put(st, weights, strlen(weights),
	    &blob, err) != 0)
		return -1;
	if (store_prepare(st, &stmt, "UPDATE run SET status = ?, stop_reason "
	    "= ?, best_epoch = ?, best_valid_mse = ?, epochs = ?, elapsed_s = "
	    "?, weights_blob = coalesce(?7, weights_blob), "
	    "finished = datetime('now'), updated = datetime('now') WHERE id = "
	    "?8", err) != 0)
		return -1;
	store_bind_text(stmt, 1, status);
	store_bind_text(stmt, 2, stop_reason);
	if (best_epoch >= 0)
		sqlite3_bind_int(stmt, 3, best_epoch);
	else
		sqlite3_bind_null(stmt, 3);
	bind_double_or_null(stmt, 4, best_valid_mse);
	sqlite3_bind_int(stmt, 5, epochs);
	bind_double_or_null(stmt, 6, elapsed_s);
	if (weights != NULL)
		sqlite3_bind_int64(stmt, 7, blob);
	else
		sqlite3_bind_null(stmt, 7);
	sqlite3_bind_int64(stmt, 8, id);
	return store_step_done(st, stmt, "cannot finish the run", err);
}

/* What a run's row says; its weights are in the blob table (schema.c),
 * so a listing reads rows of a few hundred bytes. */
#define RUN_COLUMNS "id, name, status, algo, hidden, nets, config, " \
	"train_set, valid_set, seed, pid, host, started, updated, finished, " \
	"epochs, max_epochs, elapsed_s, best_epoch, best_valid_mse, " \
	"stop_reason, weights_blob IS NOT NULL, frontend, pid_start, changed"

/* The columns of RUN_COLUMNS, in order. */
enum run_column {
	RUN_ID, RUN_NAME, RUN_STATUS, RUN_ALGO, RUN_HIDDEN, RUN_NETS,
	RUN_CONFIG, RUN_TRAIN_SET, RUN_VALID_SET, RUN_SEED, RUN_PID, RUN_HOST,
	RUN_STARTED, RUN_UPDATED, RUN_FINISHED, RUN_EPOCHS, RUN_MAX_EPOCHS,
	RUN_ELAPSED_S, RUN_BEST_EPOCH, RUN_BEST_VALID_MSE, RUN_STOP_REASON,
	RUN_HAS_WEIGHTS, RUN_FRONTEND, RUN_PID_START, RUN_CHANGED
};

/* Fill the struct run_info row from a row of RUN_COLUMNS; -1 when out
 * of memory. */
static int
read_run(sqlite3_stmt *stmt, void *row)
{
	struct run_info *r = row;

	memset(r, 0, sizeof *r);
	r->id = sqlite3_column_int64(stmt, RUN_ID);
	r->nets = sqlite3_column_int(stmt, RUN_NETS);
	r->seed = sqlite3_column_int64(stmt, RUN_SEED);
	r->pid = sqlite3_column_int64(stmt, RUN_PID);
	store_copy_created(stmt, RUN_STARTED, r->started);
	store_copy_created(stmt, RUN_UPDATED, r->updated);
	store_copy_created(stmt, RUN_FINISHED, r->finished);
	r->epochs = sqlite3_column_int(stmt, RUN_EPOCHS);
	r->max_epochs = column_int_or(stmt, RUN_MAX_EPOCHS, -1);
	r->elapsed_s = column_double_or_nan(stmt, RUN_ELAPSED_S);
	r->best_epoch = column_int_or(stmt, RUN_BEST_EPOCH, -1);
	r->best_valid_mse = column_double_or_nan(stmt, RUN_BEST_VALID_MSE);
	r->has_weights = sqlite3_column_int(stmt, RUN_HAS_WEIGHTS);
	r->pid_start = sqlite3_column_type(stmt, RUN_PID_START) == SQLITE_NULL ?
	    -1 : sqlite3_column_int64(stmt, RUN_PID_START);
	r->changed = sqlite3_column_int64(stmt, RUN_CHANGED);
	if (store_column_dup(stmt, RUN_NAME, &r->name) != 0 ||
	    store_column_dup(stmt, RUN_STATUS, &r->status) != 0 ||
	    store_column_dup(stmt, RUN_ALGO, &r->algo) != 0 ||
	    store_column_dup(stmt, RUN_HIDDEN, &r->hidden) != 0 ||
	    store_column_dup(stmt, RUN_CONFIG, &r->config) != 0 ||
	    store_column_dup(stmt, RUN_TRAIN_SET, &r->train_set) != 0 ||
	    store_column_dup(stmt, RUN_VALID_SET, &r->valid_set) != 0 ||
	    store_column_dup(stmt, RUN_HOST, &r->host) != 0 ||
	    store_column_dup(stmt, RUN_STOP_REASON, &r->stop_reason) != 0 ||
	    store_column_dup(stmt, RUN_FRONTEND, &r->frontend) != 0)
		return -1;
	return 0;
}

void
store_run_free(struct run_info *r)
{
	free(r->name);
	free(r->status);
	free(r->algo);
	free(r->hidden);
	free(r->config);
	free(r->train_set);
	free(r->valid_set);
	free(r->host);
	free(r->stop_reason);
	free(r->frontend);
	memset(r, 0, sizeof *r);
}

static int
get_one(struct store *st, const char *sql, const char *name, int64_t id,
    struct run_info *r, struct averr *err)
{
	sqlite3_stmt *stmt;
	int rc;

	memset(r, 0, sizeof *r);
	if (store_prepare(st, &stmt, sql, err) != 0)
		return -1;
	if (name != NULL)
		store_bind_text(stmt, 1, name);
	else
		sqlite3_bind_int64(stmt, 1, id);
	rc = sqlite3_step(stmt);
	if (rc == SQLITE_ROW && read_run(stmt, r) != 0) {
		sqlite3_finalize(stmt);
		store_run_free(r);
		return averr_set(err, "out of memory");
	}
	if (rc != SQLITE_ROW && rc != SQLITE_DONE)
		store_fail(st, err, "cannot read the run");
	sqlite3_finalize(stmt);
	if (rc == SQLITE_ROW)
		return 0;
	if (rc != SQLITE_DONE)
		return -1;
	if (name != NULL)
		return store_no_such(st, "run", "SELECT name FROM run", name,
		    err);
	return averr_set(err, "no run with id %lld", (long long)id);
}

int
store_run_get(struct store *st, const char *name, struct run_info *r,
    struct averr *err)
{
	if (strncmp(name, "run:", 4) == 0)
		name += 4;
	return get_one(st, "SELECT " RUN_COLUMNS " FROM run WHERE name = ?",
	    name, 0, r, err);
}

int
store_run_get_id(struct store *st, int64_t id, struct run_info *r,
    struct averr *err)
{
	return get_one(st, "SELECT " RUN_COLUMNS " FROM run WHERE id = ?",
	    NULL, id, r, err);
}

/* Free what the struct run_info row holds (a store_list row freer). */
static void
free_row(void *row)
{
	store_run_free(row);
}

int
store_run_list(struct store *st, struct run_info **out, size_t *n,
    struct averr *err)
{
	return store_list(st, "SELECT " RUN_COLUMNS " FROM run ORDER BY id",
	    out, n, sizeof **out, read_run, free_row, err);
}

int
store_run_change_count(struct store *st, int64_t *count, struct averr *err)
{
	return store_query_int(st, "SELECT n FROM change_counter WHERE name "
	    "= 'run'", NULL, count, err);
}

int
store_run_list_changed(struct store *st, int64_t since,
    struct run_info **out, size_t *n, struct averr *err)
{
	char sql[sizeof RUN_COLUMNS + 96];

	/* since is a number: the statement is built with it rather than
	 * bound, as store_list takes no bindings; the index finds the
	 * changed rows (without it, the order by id makes SQLite read
	 * every row) */
	snprintf(sql, sizeof sql, "SELECT " RUN_COLUMNS " FROM run INDEXED BY "
	    "run_changed WHERE changed > %lld ORDER BY id", (long long)since);
	return store_list(st, sql, out, n, sizeof **out, read_run, free_row,
	    err);
}

int
store_run_count(struct store *st, int64_t *n, struct averr *err)
{
	return store_query_int(st, "SELECT count(*) FROM run", NULL, n, err);
}

void
store_run_list_free(struct run_info *list, size_t n)
{
	store_rows_free(list, n, sizeof *list, free_row);
}

/* A run's curves, and their columns in order. */
#define CURVES_SQL "SELECT net, epoch, train_mse, valid_mse, mu, " \
	"grad_norm, elapsed_s FROM run_epoch WHERE run_id = ? ORDER BY net, " \
	"epoch"
enum curve_column {
	CURVE_NET, CURVE_EPOCH, CURVE_TRAIN_MSE, CURVE_VALID_MSE, CURVE_MU,
	CURVE_GRAD_NORM, CURVE_ELAPSED_S
};

/* Fill the struct train_epoch row from a row of the curves. */
static int
read_epoch(sqlite3_stmt *stmt, void *row)
{
	struct train_epoch *e = row;

	e->net = sqlite3_column_int(stmt, CURVE_NET);
	e->epoch = sqlite3_column_int(stmt, CURVE_EPOCH);
	e->train_mse = column_double_or_nan(stmt, CURVE_TRAIN_MSE);
	e->valid_mse = column_double_or_nan(stmt, CURVE_VALID_MSE);
	e->mu = column_double_or_nan(stmt, CURVE_MU);
	e->grad_norm = column_double_or_nan(stmt, CURVE_GRAD_NORM);
	e->elapsed_s = column_double_or_nan(stmt, CURVE_ELAPSED_S);
	return 0;
}

int
store_run_curves(struct store *st, int64_t id, struct train_epoch **out,
    size_t *n, struct averr *err)
{
	sqlite3_stmt *stmt;

	*out = NULL;
	*n = 0;
	if (store_prepare(st, &stmt, CURVES_SQL, err) != 0)
		return -1;
	sqlite3_bind_int64(stmt, 1, id);
	if (store_rows(st, stmt, out, n, sizeof **out, read_epoch,
	    err) != 0) {
		free(*out);
		*out = NULL;
		*n = 0;
		return -1;
	}
	return 0;
}

/* A row of (net, last epoch) as a struct train_epoch. */
static int
read_last_epoch(sqlite3_stmt *stmt, void *row)
{
	struct train_epoch *e = row;

	e->net = sqlite3_column_int(stmt, 0);
	e->epoch = sqlite3_column_int(stmt, 1);
	e->train_mse = e->valid_mse = e->mu = e->grad_norm = e->elapsed_s =
	    NAN;
	return 0;
}

int
store_run_last_epochs(struct store *st, int64_t id, struct train_epoch **out,
    size_t *n, struct averr *err)
{
	sqlite3_stmt *stmt;

	*out = NULL;
	*n = 0;
	/* the primary key's index covers the query: no curve row is read */
	if (store_prepare(st, &stmt, "SELECT net, max(epoch) FROM run_epoch "
	    "WHERE run_id = ? GROUP BY net ORDER BY net", err) != 0)
		return -1;
	sqlite3_bind_int64(stmt, 1, id);
	if (store_rows(st, stmt, out, n, sizeof **out, read_last_epoch,
	    err) != 0) {
		free(*out);
		*out = NULL;
		*n = 0;
		return -1;
	}
	return 0;
}

/* Copy the n bytes at data into a new string (*text, NUL-terminated). */
static int
copy_text(const void *data, size_t n, char **text, struct averr *err)
{
	*text = malloc(n + 1);
	if (*text == NULL)
		return averr_set(err, "out of memory");
	if (n > 0)
		memcpy(*text, data, n);
	(*text)[n] = '\0';
	return 0;
}

int
store_run_weights(struct store *st, const char *name, char **text,
    struct averr *err)
{
	sqlite3_stmt *stmt;
	int rc, found = 0;

	*text = NULL;
	if (strncmp(name, "run:", 4) == 0)
		name += 4;
	/* found: 0 no run, 1 no weights, 2 sound, -1 missing or damaged */
	if (store_prepare(st, &stmt, "SELECT CASE WHEN r.weights_blob IS NULL "
	    "THEN 1 WHEN b.sha256 = avanim_sha256(b.data) AND b.bytes = "
	    "length(b.data) AND typeof(b.data) = 'blob' THEN 2 ELSE -1 END, "
	    "b.data FROM run r LEFT JOIN blob b ON b.id = r.weights_blob "
	    "WHERE r.name = ?", err) != 0)
		return -1;
	store_bind_text(stmt, 1, name);
	rc = sqlite3_step(stmt);
	if (rc == SQLITE_ROW) {
		found = sqlite3_column_int(stmt, 0);
		if (found == 2 && copy_text(sqlite3_column_blob(stmt, 1),
		    (size_t)sqlite3_column_bytes(stmt, 1), text, err) != 0) {
			sqlite3_finalize(stmt);
			return -1;
		}
	}
	if (rc != SQLITE_ROW && rc != SQLITE_DONE)
		store_fail(st, err, "cannot read the run's weights");
	sqlite3_finalize(stmt);
	if (found == -1)
		return averr_set(err, "%s: run '%s': the weights are damaged "
		    "(their bytes do not match the SHA-256 stored beside them)",
		    st->path, name);
	if (rc != SQLITE_ROW && rc != SQLITE_DONE)
		return -1;
	if (!found)
		return store_no_such(st, "run", "SELECT name FROM run", name,
		    err);
	if (found == 1)
		return averr_set(err, "run '%s' has no weights yet", name);
	return 0;
}

int
store_run_model(struct store *st, const char *name, struct model *model,
    struct averr *err)
{
	char *text, label[300];
	int rc;

	model_init(model);
	if (store_run_weights(st, name, &text, err) != 0)
		return -1;
	snprintf(label, sizeof label, "run %s: weights", name);
	rc = model_parse(text, strlen(text), label, model, err);
	free(text);
	return rc;
}

/* The runs of store_run_reap_dead whose trainer is gone. */
struct gone_runs {
	int64_t *v;
	size_t n, cap;
};

/* A row of (id, pid, pid_start): its id kept when its process is not
 * the trainer that wrote it. */
static int
gone_run(sqlite3_stmt *stmt, void *arg, struct averr *err)
{
	struct gone_runs *g = arg;
	int64_t pid = sqlite3_column_int64(stmt, 1);
	long long start = sqlite3_column_type(stmt, 2) == SQLITE_NULL ? 0 :
	    sqlite3_column_int64(stmt, 2);

	if (pid > 0 && process_is((pid_t)pid, start))
		return 0;
	if (VEC_GROW(g->v, g->n + 1, g->cap) != 0)
		return averr_set(err, "out of memory");
	g->v[g->n++] = sqlite3_column_int64(stmt, 0);
	return 0;
}

int
store_run_reap_dead(struct store *st, struct averr *err)
{
	sqlite3_stmt *stmt;
	char host[256] = "";
	struct gone_runs g = { NULL, 0, 0 };
	int64_t *gone;
	size_t n;
	int rc = 0;

	gethostname(host, sizeof host - 1);
	if (store_prepare(st, &stmt, "SELECT id, pid, pid_start FROM run "
	    "WHERE status = 'running' AND host = ?", err) != 0)
		return -1;
	store_bind_text(stmt, 1, host);
	if (store_each(st, stmt, "cannot read the running runs", gone_run, &g,
	    err) != 0) {
		free(g.v);
		return -1;
	}
	gone = g.v;
	n = g.n;
	if (n == 0)
		return 0;
	if (store_begin(st, err) != 0) {
		free(gone);
		return -1;
	}
	for (size_t k = 0; k < n && rc == 0; k++) {
		if ((rc = store_prepare(st, &stmt, "UPDATE run SET status = "
		    "'failed', stop_reason = 'process died', finished = "
		    "datetime('now') WHERE id = ? AND status = 'running'",
		    err)) != 0)
			break;
		sqlite3_bind_int64(stmt, 1, gone[k]);
		rc = store_step_done(st, stmt, "cannot mark a dead run", err);
	}
	free(gone);
	if (rc != 0) {
		store_rollback(st);
		return -1;
	}
	return store_commit(st, err);
}
