/* store-dump.c: a text dump of the store's content, for tests. */
#include "config.h"

#include "store.h"
#include "store-internal.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "strbuf.h"
#include "strlist.h"

/* A short digest of a BLOB for the dump (FNV-1a, 64 bits): a change of
 * any byte changes it, which is all the dump is for. */
static unsigned long long
fnv1a(const unsigned char *p, int n)
{
	unsigned long long h = 1469598103934665603ULL;

	for (int i = 0; i < n; i++) {
		h ^= p[i];
		h *= 1099511628211ULL;
	}
	return h;
}

/* Add one row of a table to the dump (a store_each row function). */
static int
dump_row(sqlite3_stmt *stmt, void *arg, struct averr *err)
{
	struct strbuf *b = arg;
	int ncol = sqlite3_column_count(stmt);
	char cell[128];

	for (int c = 0; c < ncol; c++) {
		const char *txt;

		switch (sqlite3_column_type(stmt, c)) {
		case SQLITE_NULL:
			snprintf(cell, sizeof cell, "NULL");
			txt = cell;
			break;
		case SQLITE_BLOB:
			snprintf(cell, sizeof cell, "blob:%d:%016llx",
			    sqlite3_column_bytes(stmt, c),
			    fnv1a(sqlite3_column_blob(stmt, c),
			    sqlite3_column_bytes(stmt, c)));
			txt = cell;
			break;
		default:
			txt = (const char *)sqlite3_column_text(stmt, c);
			if (txt == NULL)
				return averr_set(err, "out of memory");
		}
		if ((c > 0 && strbuf_add(b, "|", 1) != 0) ||
		    strbuf_adds(b, txt) != 0)
			return averr_set(err, "out of memory");
	}
	if (strbuf_add(b, "\n", 1) != 0)
		return averr_set(err, "out of memory");
	return 0;
}

static int
dump_table(struct store *st, const char *table, struct strbuf *b,
    struct averr *err)
{
	sqlite3_stmt *stmt;
	char sql[128];
	int ncol;

	/* rows in the order of their first two columns, or of the only one */
	snprintf(sql, sizeof sql, "SELECT * FROM \"%s\"", table);
	if (store_prepare(st, &stmt, sql, err) != 0)
		return -1;
	ncol = sqlite3_column_count(stmt);
	sqlite3_finalize(stmt);
	snprintf(sql, sizeof sql, "SELECT * FROM \"%s\" ORDER BY %s", table,
	    ncol > 1 ? "1, 2" : "1");
	if (store_prepare(st, &stmt, sql, err) != 0)
		return -1;
	if (strbuf_addf(b, "table %s\n", table) != 0) {
		sqlite3_finalize(stmt);
		return averr_set(err, "out of memory");
	}
	return store_each(st, stmt, "cannot dump the store", dump_row, b, err);
}

int
store_dump(struct store *st, char **out, struct averr *err)
{
	struct strbuf b = STRBUF_INIT;
	struct strlist tables = STRLIST_INIT;
	int rc;

	*out = NULL;
	rc = store_strings(st, "SELECT name FROM sqlite_schema WHERE type = "
	    "'table' ORDER BY name", &tables, err);
	for (size_t k = 0; rc == 0 && k < tables.n; k++)
		if (tables.v[k] != NULL)
			rc = dump_table(st, tables.v[k], &b, err);
	strlist_clear(&tables);
	if (rc != 0) {
		strbuf_release(&b);
		return -1;
	}
	if ((*out = strbuf_detach(&b)) == NULL)
		return averr_set(err, "out of memory");
	return 0;
}
