/* store-check.c: checking the store: SQLite's integrity check and the
 * types and orphans it does not see. */
#include "config.h"

#include "store.h"
#include "store-internal.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>

int
store_integrity_check(struct store *st, struct averr *err)
{
	sqlite3_stmt *stmt;
	int rc = -1;

	if (store_prepare(st, &stmt, "PRAGMA integrity_check", err) != 0)
		return -1;
	if (sqlite3_step(stmt) == SQLITE_ROW) {
		const char *s = (const char *)sqlite3_column_text(stmt, 0);

		if (s != NULL && strcmp(s, "ok") == 0)
			rc = 0;
		else
			averr_set(err, "%s: integrity check: %s", st->path,
			    s != NULL ? s : "no answer");
	} else {
		store_fail(st, err, "integrity check failed");
	}
	sqlite3_finalize(stmt);
	return rc;
}

/* The types a declared column type allows (NULL is always allowed: NOT
 * NULL is SQLite's own check). */
static const char *
allowed_types(const char *decl)
{
	if (strcmp(decl, "INTEGER") == 0)
		return "'integer'";
	if (strcmp(decl, "REAL") == 0)
		return "'real', 'integer'";
	if (strcmp(decl, "TEXT") == 0)
		return "'text'";
	if (strcmp(decl, "BLOB") == 0)
		return "'blob'";
	return NULL;
}

/* Report every value of table.column whose type its declaration does not
 * allow. */
static int
check_column(struct store *st, const char *table, const char *column,
    const char *decl, int has_name, store_report_fn report, void *arg,
    struct averr *err)
{
	const char *types = allowed_types(decl);
	sqlite3_stmt *stmt;
	char sql[512];

	if (types == NULL)
		return 0;
	snprintf(sql, sizeof sql, "SELECT rowid, %s, typeof(\"%s\") FROM "
	    "\"%s\" WHERE typeof(\"%s\") NOT IN ('null', %s)",
	    has_name ? "name" : "NULL", column, table, column, types);
	if (store_prepare(st, &stmt, sql, err) != 0)
		return -1;
	while (sqlite3_step(stmt) == SQLITE_ROW) {
		const unsigned char *name = sqlite3_column_text(stmt, 1);
		char msg[512];

		snprintf(msg, sizeof msg, "%s %s%s%s (row %lld): column %s "
		    "holds %s where %s belongs", table, name ? "'" : "",
		    name ? (const char *)name : "", name ? "'" : "",
		    (long long)sqlite3_column_int64(stmt, 0), column,
		    (const char *)sqlite3_column_text(stmt, 2), decl);
		report(arg, msg);
	}
	sqlite3_finalize(stmt);
	return 0;
}

static int
check_table_types(struct store *st, const char *table,
    store_report_fn report, void *arg, struct averr *err)
{
	sqlite3_stmt *stmt;
	char sql[160];
	char *cols[64], *decls[64];
	int n = 0, has_name = 0, rc = 0;

	snprintf(sql, sizeof sql, "SELECT name, upper(type) FROM "
	    "pragma_table_info('%s')", table);
	if (store_prepare(st, &stmt, sql, err) != 0)
		return -1;
	while (sqlite3_step(stmt) == SQLITE_ROW && n < 64) {
		cols[n] = store_column_strdup(stmt, 0);
		decls[n] = store_column_strdup(stmt, 1);
		if (cols[n] != NULL && strcmp(cols[n], "name") == 0)
			has_name = 1;
		n++;
	}
	sqlite3_finalize(stmt);
	for (int k = 0; k < n; k++) {
		if (rc == 0 && cols[k] != NULL && decls[k] != NULL)
			rc = check_column(st, table, cols[k], decls[k],
			    has_name, report, arg, err);
		free(cols[k]);
		free(decls[k]);
	}
	return rc;
}

int
store_check_storage(struct store *st, store_report_fn report, void *arg,
    struct averr *err)
{
	sqlite3_stmt *stmt;
	char *names[64];
	int n = 0, rc = 0;

	if (store_prepare(st, &stmt, "SELECT name FROM sqlite_schema WHERE "
	    "type = 'table' AND name NOT LIKE 'sqlite_%' ORDER BY name",
	    err) != 0)
		return -1;
	while (sqlite3_step(stmt) == SQLITE_ROW && n < 64)
		names[n++] = store_column_strdup(stmt, 0);
	sqlite3_finalize(stmt);
	for (int k = 0; k < n; k++) {
		if (rc == 0 && names[k] != NULL)
			rc = check_table_types(st, names[k], report, arg, err);
		free(names[k]);
	}
	if (rc != 0)
		return -1;
	if (store_prepare(st, &stmt, "SELECT id FROM blob WHERE id NOT IN "
	    "(SELECT audio_blob FROM featureset UNION SELECT visual_blob FROM "
	    "featureset WHERE visual_blob IS NOT NULL UNION SELECT pixels_blob "
	    "FROM face UNION SELECT mesh_xy_blob FROM face UNION SELECT "
	    "mesh_tri_blob FROM face)", err) != 0)
		return -1;
	while (sqlite3_step(stmt) == SQLITE_ROW) {
		char msg[128];

		snprintf(msg, sizeof msg, "blob %lld belongs to no set or face",
		    (long long)sqlite3_column_int64(stmt, 0));
		report(arg, msg);
	}
	sqlite3_finalize(stmt);
	return 0;
}
