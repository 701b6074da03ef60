/* store-eval.c: evaluations (eval and cv results) in the store. */
#include "config.h"

#include "store-eval.h"
#include "store-internal.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>

int
store_eval_put(struct store *st, struct eval_record *ev, struct averr *err)
{
	sqlite3_stmt *stmt;

	if (store_prepare(st, &stmt, "INSERT INTO evaluation (kind, run_id, "
	    "set_id, run_name, set_name, frames, rmse_w, rmse_h1, rmse_h2, "
	    "rmse, result) VALUES (?1, (SELECT id FROM run WHERE name = ?2), "
	    "(SELECT id FROM featureset WHERE name = ?3), ?2, ?3, ?4, ?5, ?6, "
	    "?7, ?8, ?9)", err) != 0)
		return -1;
	store_bind_text(stmt, 1, ev->kind);
	store_bind_text(stmt, 2, ev->run_name);
	store_bind_text(stmt, 3, ev->set_name);
	sqlite3_bind_int64(stmt, 4, ev->frames);
	for (int d = 0; d < 4; d++)
		sqlite3_bind_double(stmt, 5 + d, ev->rmse[d]);
	store_bind_text(stmt, 9, ev->result);
	if (store_step_done(st, stmt, "cannot store the evaluation",
	    err) != 0)
		return -1;
	ev->id = sqlite3_last_insert_rowid(st->db);
	return 0;
}

/* The newest evaluation of ev's kind of its run on its set into *id (0
 * when there is none). */
static int
same_eval(struct store *st, const struct eval_record *ev, int64_t *id,
    struct averr *err)
{
	sqlite3_stmt *stmt;
	int rc;

	*id = 0;
	if (store_prepare(st, &stmt, "SELECT max(id) FROM evaluation WHERE "
	    "kind = ?1 AND run_id = (SELECT id FROM run WHERE name = ?2) AND "
	    "set_id = (SELECT id FROM featureset WHERE name = ?3)", err) != 0)
		return -1;
	store_bind_text(stmt, 1, ev->kind);
	store_bind_text(stmt, 2, ev->run_name);
	store_bind_text(stmt, 3, ev->set_name);
	rc = sqlite3_step(stmt);
	if (rc == SQLITE_ROW)
		*id = sqlite3_column_int64(stmt, 0);
	sqlite3_finalize(stmt);
	if (rc != SQLITE_ROW && rc != SQLITE_DONE)
		return store_fail(st, err, "cannot look for an evaluation");
	return 0;
}

int
store_eval_replace(struct store *st, struct eval_record *ev, int *replaced,
    struct averr *err)
{
	int64_t id;

	*replaced = 0;
	if (same_eval(st, ev, &id, err) != 0)
		return -1;
	if (id == 0)
		return store_eval_put(st, ev, err);
	if (store_eval_update(st, id, ev, err) != 0)
		return -1;
	*replaced = 1;
	return 0;
}

int
store_eval_update(struct store *st, int64_t id, struct eval_record *ev,
    struct averr *err)
{
	sqlite3_stmt *stmt;

	if (store_prepare(st, &stmt, "UPDATE evaluation SET frames = ?2, "
	    "rmse_w = ?3, rmse_h1 = ?4, rmse_h2 = ?5, rmse = ?6, result = ?7, "
	    "created = datetime('now') WHERE id = ?1", err) != 0)
		return -1;
	sqlite3_bind_int64(stmt, 1, id);
	sqlite3_bind_int64(stmt, 2, ev->frames);
	for (int d = 0; d < 4; d++)
		sqlite3_bind_double(stmt, 3 + d, ev->rmse[d]);
	store_bind_text(stmt, 7, ev->result);
	if (store_step_done(st, stmt, "cannot replace the evaluation",
	    err) != 0)
		return -1;
	if (sqlite3_changes(st->db) != 1)
		return averr_set(err, "no evaluation eval-%lld to replace",
		    (long long)id);
	ev->id = id;
	return 0;
}

#define EVAL_COLUMNS "id, kind, run_name, set_name, frames, rmse_w, " \
	"rmse_h1, rmse_h2, rmse, created"

/* The columns of EVAL_COLUMNS, in order (and the result after them). */
enum eval_column {
	EVAL_ID, EVAL_KIND, EVAL_RUN_NAME, EVAL_SET_NAME, EVAL_FRAMES,
	EVAL_RMSE_W, EVAL_RMSE_H1, EVAL_RMSE_H2, EVAL_RMSE, EVAL_CREATED,
	EVAL_RESULT
};

/* Fill ev from a row of EVAL_COLUMNS (and the result, if with_result);
 * -1 when out of memory. */
static int
read_row(sqlite3_stmt *stmt, struct eval_record *ev, int with_result)
{
	const unsigned char *kind = sqlite3_column_text(stmt, EVAL_KIND);

	memset(ev, 0, sizeof *ev);
	ev->id = sqlite3_column_int64(stmt, EVAL_ID);
	snprintf(ev->kind, sizeof ev->kind, "%s",
	    kind != NULL ? (const char *)kind : "");
	ev->frames = sqlite3_column_int64(stmt, EVAL_FRAMES);
	for (int d = 0; d < 4; d++)
		ev->rmse[d] = sqlite3_column_double(stmt, EVAL_RMSE_W + d);
	store_copy_created(stmt, EVAL_CREATED, ev->created);
	if (store_column_dup(stmt, EVAL_RUN_NAME, &ev->run_name) != 0 ||
	    store_column_dup(stmt, EVAL_SET_NAME, &ev->set_name) != 0)
		return -1;
	if (with_result && (ev->result = store_column_strdup(stmt,
	    EVAL_RESULT)) == NULL)
		return -1;
	return 0;
}

int
store_eval_get(struct store *st, int64_t id, struct eval_record *ev,
    struct averr *err)
{
	sqlite3_stmt *stmt;
	int rc;

	memset(ev, 0, sizeof *ev);
	if (store_prepare(st, &stmt, "SELECT " EVAL_COLUMNS ", result FROM "
	    "evaluation WHERE id = ?", err) != 0)
		return -1;
	sqlite3_bind_int64(stmt, 1, id);
	rc = sqlite3_step(stmt);
	if (rc == SQLITE_ROW && read_row(stmt, ev, 1) != 0) {
		sqlite3_finalize(stmt);
		store_eval_free(ev);
		return averr_set(err, "out of memory");
	}
	if (rc != SQLITE_ROW && rc != SQLITE_DONE)
		store_fail(st, err, "cannot read an evaluation");
	sqlite3_finalize(stmt);
	if (rc == SQLITE_DONE)
		return averr_set(err, "no evaluation eval-%lld", (long long)id);
	return rc == SQLITE_ROW ? 0 : -1;
}

/* A row of the list, without the result (a store_rows reader). */
static int
read_list_row(sqlite3_stmt *stmt, void *row)
{
	return read_row(stmt, row, 0);
}

/* Free what the struct eval_record row holds (a store_list row freer). */
static void
free_row(void *row)
{
	store_eval_free(row);
}

int
store_eval_list(struct store *st, struct eval_record **out, size_t *n,
    struct averr *err)
{
	return store_list(st, "SELECT " EVAL_COLUMNS " FROM evaluation ORDER "
	    "BY id", out, n, sizeof **out, read_list_row, free_row, err);
}

void
store_eval_free(struct eval_record *ev)
{
	free(ev->run_name);
	free(ev->set_name);
	free(ev->result);
	memset(ev, 0, sizeof *ev);
}

void
store_eval_list_free(struct eval_record *list, size_t n)
{
	store_rows_free(list, n, sizeof *list, free_row);
}
