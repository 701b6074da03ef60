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
	sqlite3_stmt *stmt;
	int64_t id;

	*replaced = 0;
	if (same_eval(st, ev, &id, err) != 0)
		return -1;
	if (id == 0)
		return store_eval_put(st, ev, err);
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
	ev->id = id;
	*replaced = 1;
	return 0;
}

#define EVAL_COLUMNS "id, kind, run_name, set_name, frames, rmse_w, " \
	"rmse_h1, rmse_h2, rmse, created"

/* Fill ev from a row of EVAL_COLUMNS (and result as column 10, if any). */
static void
read_row(sqlite3_stmt *stmt, struct eval_record *ev, int with_result)
{
	const unsigned char *kind = sqlite3_column_text(stmt, 1);

	memset(ev, 0, sizeof *ev);
	ev->id = sqlite3_column_int64(stmt, 0);
	snprintf(ev->kind, sizeof ev->kind, "%s",
	    kind != NULL ? (const char *)kind : "");
	ev->run_name = store_column_strdup(stmt, 2);
	ev->set_name = store_column_strdup(stmt, 3);
	ev->frames = sqlite3_column_int64(stmt, 4);
	for (int d = 0; d < 4; d++)
		ev->rmse[d] = sqlite3_column_double(stmt, 5 + d);
	store_copy_created(stmt, 9, ev->created);
	if (with_result)
		ev->result = store_column_strdup(stmt, 10);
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
	if (rc == SQLITE_ROW)
		read_row(stmt, ev, 1);
	sqlite3_finalize(stmt);
	if (rc == SQLITE_DONE)
		return averr_set(err, "no evaluation eval-%lld", (long long)id);
	if (rc != SQLITE_ROW)
		return store_fail(st, err, "cannot read an evaluation");
	if (ev->result == NULL) {
		store_eval_free(ev);
		return averr_set(err, "out of memory");
	}
	return 0;
}

int
store_eval_list(struct store *st, struct eval_record **out, size_t *n,
    struct averr *err)
{
	sqlite3_stmt *stmt;
	struct eval_record *list = NULL;
	size_t count = 0;

	*out = NULL;
	*n = 0;
	if (store_prepare(st, &stmt, "SELECT " EVAL_COLUMNS " FROM evaluation "
	    "ORDER BY id", err) != 0)
		return -1;
	while (sqlite3_step(stmt) == SQLITE_ROW) {
		struct eval_record *g = realloc(list, (count + 1) * sizeof *g);

		if (g == NULL) {
			sqlite3_finalize(stmt);
			store_eval_list_free(list, count);
			return averr_set(err, "out of memory");
		}
		list = g;
		read_row(stmt, &list[count++], 0);
	}
	sqlite3_finalize(stmt);
	*out = list;
	*n = count;
	return 0;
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
	for (size_t k = 0; k < n; k++)
		store_eval_free(&list[k]);
	free(list);
}
