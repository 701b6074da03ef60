/* store-check.c: checking the store: SQLite's integrity check and the
 * types and orphans it does not see. */
#include "config.h"

#include "store.h"
#include "store-internal.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "strlist.h"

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

/* What a row of a column's bad values is reported with. */
struct bad_value {
	const char *table, *column, *decl;
	store_report_fn report;
	void *arg;
};

/* Report one value of the wrong type (a store_each row function). */
static int
report_bad_value(sqlite3_stmt *stmt, void *arg, struct averr *err)
{
	const struct bad_value *b = arg;
	const unsigned char *name = sqlite3_column_text(stmt, 1);
	const unsigned char *type = sqlite3_column_text(stmt, 2);
	char msg[512];

	(void)err;
	snprintf(msg, sizeof msg, "%s %s%s%s (row %lld): column %s holds %s "
	    "where %s belongs", b->table, name ? "'" : "",
	    name ? (const char *)name : "", name ? "'" : "",
	    (long long)sqlite3_column_int64(stmt, 0), b->column,
	    type != NULL ? (const char *)type : "?", b->decl);
	b->report(b->arg, msg);
	return 0;
}

/* Report every value of table.column whose type its declaration does not
 * allow. */
static int
check_column(struct store *st, const char *table, const char *column,
    const char *decl, int has_name, store_report_fn report, void *arg,
    struct averr *err)
{
	const char *types = allowed_types(decl);
	struct bad_value b = { table, column, decl, report, arg };
	sqlite3_stmt *stmt;
	char sql[512];

	if (types == NULL)
		return 0;
	snprintf(sql, sizeof sql, "SELECT rowid, %s, typeof(\"%s\") FROM "
	    "\"%s\" WHERE typeof(\"%s\") NOT IN ('null', %s)",
	    has_name ? "name" : "NULL", column, table, column, types);
	if (store_prepare(st, &stmt, sql, err) != 0)
		return -1;
	return store_each(st, stmt, "cannot check the store", report_bad_value,
	    &b, err);
}

/* A table's columns: their names and declared types, side by side. */
struct table_columns {
	struct strlist names, decls;
};

/* One more column (a store_each row function). */
static int
add_column(sqlite3_stmt *stmt, void *arg, struct averr *err)
{
	struct table_columns *c = arg;

	if (strlist_add(&c->names, (const char *)sqlite3_column_text(stmt,
	    0)) != 0 || strlist_add(&c->decls,
	    (const char *)sqlite3_column_text(stmt, 1)) != 0)
		return averr_set(err, "out of memory");
	return 0;
}

static int
check_table_types(struct store *st, const char *table,
    store_report_fn report, void *arg, struct averr *err)
{
	struct table_columns c = { STRLIST_INIT, STRLIST_INIT };
	sqlite3_stmt *stmt;
	char sql[160];
	int has_name, rc;

	snprintf(sql, sizeof sql, "SELECT name, upper(type) FROM "
	    "pragma_table_info('%s')", table);
	if (store_prepare(st, &stmt, sql, err) != 0)
		return -1;
	rc = store_each(st, stmt, "cannot check the store", add_column, &c,
	    err);
	has_name = strlist_find(&c.names, "name") >= 0;
	/* names and decls grow together: a failed add leaves decls short */
	for (size_t k = 0; rc == 0 && k < c.decls.n; k++)
		if (c.names.v[k] != NULL && c.decls.v[k] != NULL)
			rc = check_column(st, table, c.names.v[k],
			    c.decls.v[k], has_name, report, arg, err);
	strlist_clear(&c.names);
	strlist_clear(&c.decls);
	return rc;
}

/* What an orphan BLOB is reported with. */
struct orphan {
	store_report_fn report;
	void *arg;
};

/* Report a BLOB that belongs to nothing (a store_each row function). */
static int
report_orphan(sqlite3_stmt *stmt, void *arg, struct averr *err)
{
	const struct orphan *o = arg;
	char msg[128];

	(void)err;
	snprintf(msg, sizeof msg, "blob %lld belongs to no set, face or run",
	    (long long)sqlite3_column_int64(stmt, 0));
	o->report(o->arg, msg);
	return 0;
}

int
store_check_storage(struct store *st, store_report_fn report, void *arg,
    struct averr *err)
{
	struct strlist tables = STRLIST_INIT;
	struct orphan o = { report, arg };
	sqlite3_stmt *stmt;
	int rc;

	rc = store_strings(st, "SELECT name FROM sqlite_schema WHERE type = "
	    "'table' AND name NOT LIKE 'sqlite_%' ORDER BY name", &tables, err);
	for (size_t k = 0; rc == 0 && k < tables.n; k++)
		if (tables.v[k] != NULL)
			rc = check_table_types(st, tables.v[k], report, arg,
			    err);
	strlist_clear(&tables);
	if (rc != 0)
		return -1;
	if (store_prepare(st, &stmt, "SELECT id FROM blob WHERE id NOT IN "
	    "(SELECT audio_blob FROM featureset UNION SELECT visual_blob FROM "
	    "featureset WHERE visual_blob IS NOT NULL UNION SELECT pixels_blob "
	    "FROM face UNION SELECT mesh_xy_blob FROM face UNION SELECT "
	    "mesh_tri_blob FROM face UNION SELECT weights_blob FROM run WHERE "
	    "weights_blob IS NOT NULL)", err) != 0)
		return -1;
	return store_each(st, stmt, "cannot check the store", report_orphan,
	    &o, err);
}
