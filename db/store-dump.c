/* store-dump.c: a text dump of the store's content, for tests. */
#include "config.h"

#include "store.h"
#include "store-internal.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "vec.h"

struct strbuf {
	char *s;
	size_t n, cap;
};

static int
sb_add(struct strbuf *b, const char *s, size_t len)
{
	if (VEC_GROW_FROM(b->s, b->n + len + 1, b->cap, 4096) != 0)
		return -1;
	memcpy(b->s + b->n, s, len);
	b->n += len;
	b->s[b->n] = '\0';
	return 0;
}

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

static int
dump_table(struct store *st, const char *table, struct strbuf *b,
    struct averr *err)
{
	sqlite3_stmt *stmt;
	char sql[128], cell[128];

	snprintf(sql, sizeof sql, "SELECT * FROM \"%s\" ORDER BY 1, 2", table);
	if (store_prepare(st, &stmt, sql, err) != 0)
		return -1;
	sb_add(b, "table ", 6);
	sb_add(b, table, strlen(table));
	sb_add(b, "\n", 1);
	while (sqlite3_step(stmt) == SQLITE_ROW) {
		int ncol = sqlite3_column_count(stmt);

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
				txt = (const char *)sqlite3_column_text(stmt,
				    c);
			}
			if (c > 0)
				sb_add(b, "|", 1);
			sb_add(b, txt, strlen(txt));
		}
		sb_add(b, "\n", 1);
	}
	sqlite3_finalize(stmt);
	return 0;
}

int
store_dump(struct store *st, char **out, struct averr *err)
{
	struct strbuf b = { NULL, 0, 0 };
	sqlite3_stmt *stmt;
	char *names[64];
	int n = 0, rc = 0;

	*out = NULL;
	if (store_prepare(st, &stmt, "SELECT name FROM sqlite_schema WHERE "
	    "type = 'table' ORDER BY name", err) != 0)
		return -1;
	while (sqlite3_step(stmt) == SQLITE_ROW && n < 64)
		names[n++] = store_column_strdup(stmt, 0);
	sqlite3_finalize(stmt);
	for (int k = 0; k < n; k++) {
		if (rc == 0 && dump_table(st, names[k], &b, err) != 0)
			rc = -1;
		free(names[k]);
	}
	if (rc != 0) {
		free(b.s);
		return -1;
	}
	*out = b.s != NULL ? b.s : strdup("");
	return 0;
}
