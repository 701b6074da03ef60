/* store-tx.c: statements, transactions and blobs: the calls every file
 * of db/ speaks to SQLite through. */
#include "config.h"

#include "store.h"
#include "store-internal.h"
#include "fault.h"

#include "fileio.h"

#include <errno.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

int
store_fail(struct store *st, struct averr *err, const char *what)
{
	int sys = sqlite3_system_errno(st->db);
	int code = sqlite3_extended_errcode(st->db) & 0xff;

	/* SQLite says only "disk I/O error" when its -shm or -wal file
	 * cannot grow on a full disk, even to read: say why */
	if (code == SQLITE_IOERR && (sys == ENOSPC || sys == EDQUOT))
		averr_set(err, "%s: %s: %s (the disk is full: %s)", st->path,
		    what, sqlite3_errmsg(st->db), strerror(sys));
	else if (code == SQLITE_BUSY)
		averr_set(err, "%s: %s: %s (another process is writing to "
		    "it: try again when it is done)", st->path, what,
		    sqlite3_errmsg(st->db));
	else
		averr_set(err, "%s: %s: %s", st->path, what,
		    sqlite3_errmsg(st->db));
	store_note_failure(st, err);
	return -1;
}

void
store_note_failure(struct store *st, const struct averr *err)
{
	if (st->failure.msg[0] == '\0' && err != NULL)
		snprintf(st->failure.msg, sizeof st->failure.msg, "%s",
		    err->msg[0] != '\0' ? err->msg : "the store failed");
}

int
store_prepare(struct store *st, sqlite3_stmt **stmt, const char *sql,
    struct averr *err)
{
	if (sqlite3_prepare_v2(st->db, sql, -1, stmt, NULL) != SQLITE_OK) {
		*stmt = NULL;
		return store_fail(st, err, "cannot prepare a query");
	}
	return 0;
}

int
store_step_done(struct store *st, sqlite3_stmt *stmt, const char *what,
    struct averr *err)
{
	int rc = sqlite3_step(stmt);

	sqlite3_finalize(stmt);
	if (rc != SQLITE_DONE && rc != SQLITE_ROW)
		return store_fail(st, err, what);
	return 0;
}

char *
store_column_strdup(sqlite3_stmt *stmt, int col)
{
	const unsigned char *s = sqlite3_column_text(stmt, col);

	return s != NULL ? strdup((const char *)s) : NULL;
}

int
store_column_dup(sqlite3_stmt *stmt, int col, char **out)
{
	*out = store_column_strdup(stmt, col);
	return *out == NULL && sqlite3_column_type(stmt, col) != SQLITE_NULL ?
	    -1 : 0;
}

int
store_bind_text(sqlite3_stmt *stmt, int idx, const char *text)
{
	if (text == NULL)
		return sqlite3_bind_null(stmt, idx);
	return sqlite3_bind_text(stmt, idx, text, -1, SQLITE_TRANSIENT);
}

void
store_copy_created(sqlite3_stmt *stmt, int col, char out[32])
{
	const unsigned char *s = sqlite3_column_text(stmt, col);

	snprintf(out, 32, "%s", s != NULL ? (const char *)s : "");
}

int
store_query_int(struct store *st, const char *sql, const char *arg,
    int64_t *out, struct averr *err)
{
	sqlite3_stmt *stmt;
	int rc;

	*out = 0;
	if (store_prepare(st, &stmt, sql, err) != 0)
		return -1;
	if (arg != NULL)
		store_bind_text(stmt, 1, arg);
	rc = sqlite3_step(stmt);
	if (rc == SQLITE_ROW)
		*out = sqlite3_column_int64(stmt, 0);
	sqlite3_finalize(stmt);
	if (rc != SQLITE_ROW && rc != SQLITE_DONE)
		return store_fail(st, err, "query failed");
	return 0;
}

int
store_blob_put(struct store *st, const void *data, size_t n, int64_t *id,
    struct averr *err)
{
	sqlite3_stmt *stmt;
	char sha[65];

	*id = 0;
	sha256_hex(data != NULL ? data : "", n, sha);
	if (store_prepare(st, &stmt, "INSERT INTO blob (bytes, sha256, data) "
	    "VALUES (?, ?, ?)", err) != 0)
		return -1;
	sqlite3_bind_int64(stmt, 1, (sqlite3_int64)n);
	sqlite3_bind_text(stmt, 2, sha, 64, SQLITE_TRANSIENT);
	if ((n == 0 ? sqlite3_bind_zeroblob(stmt, 3, 0) :
	    sqlite3_bind_blob64(stmt, 3, data, n, SQLITE_STATIC)) != SQLITE_OK) {
		sqlite3_finalize(stmt);
		return averr_set(err, "%s: cannot store %zu bytes: "
		    "out of memory", st->path, n);
	}
	if (store_step_done(st, stmt, "cannot store the data", err) != 0)
		return -1;
	*id = sqlite3_last_insert_rowid(st->db);
	return 0;
}

int
store_blob_open(struct store *st, int64_t id, const char *what,
    struct store_blob *b, struct averr *err)
{
	const unsigned char *sha;
	char got[65];
	int rc;

	memset(b, 0, sizeof *b);
	if (store_prepare(st, &b->stmt, "SELECT data, sha256, bytes FROM blob "
	    "WHERE id = ?", err) != 0)
		return -1;
	sqlite3_bind_int64(b->stmt, 1, id);
	rc = sqlite3_step(b->stmt);
	if (rc != SQLITE_ROW) {
		store_blob_close(b);
		if (rc == SQLITE_DONE)
			return averr_set(err, "%s: %s is missing from the "
			    "store (damaged)", st->path, what);
		averr_set(err, "%s: cannot read %s: %s", st->path, what,
		    sqlite3_errmsg(st->db));
		store_note_failure(st, err);
		return -1;
	}
	b->data = sqlite3_column_blob(b->stmt, 0);
	b->n = (size_t)sqlite3_column_bytes(b->stmt, 0);
	if (b->data == NULL && sqlite3_errcode(st->db) == SQLITE_NOMEM) {
		store_blob_close(b);
		return averr_set(err, "%s: %s: out of memory", st->path, what);
	}
	sha256_hex(b->data != NULL ? b->data : "", b->n, got);
	sha = sqlite3_column_text(b->stmt, 1);
	if (sqlite3_column_type(b->stmt, 0) != SQLITE_BLOB || sha == NULL ||
	    strcmp((const char *)sha, got) != 0 ||
	    sqlite3_column_int64(b->stmt, 2) != (sqlite3_int64)b->n) {
		store_blob_close(b);
		return averr_set(err, "%s: %s is damaged (its bytes do not "
		    "match the SHA-256 stored beside them)", st->path, what);
	}
	return 0;
}

void
store_blob_close(struct store_blob *b)
{
	sqlite3_finalize(b->stmt);
	memset(b, 0, sizeof *b);
}

int
store_exec(struct store *st, const char *sql, const char *what,
    struct averr *err)
{
	char *msg = NULL;

	if (sqlite3_exec(st->db, sql, NULL, NULL, &msg) != SQLITE_OK) {
		averr_set(err, "%s: %s: %s", st->path, what,
		    msg != NULL ? msg : sqlite3_errmsg(st->db));
		store_note_failure(st, err);
		sqlite3_free(msg);
		return -1;
	}
	return 0;
}

int
store_begin(struct store *st, struct averr *err)
{
	if (store_exec(st, "BEGIN IMMEDIATE", "cannot start a transaction",
	    err) != 0)
		return -1;
	st->in_tx = 1;
	st->changes_at_begin = sqlite3_total_changes64(st->db);
	return 0;
}

int
store_commit(struct store *st, struct averr *err)
{
	/* The fault points count the transactions that write, so that a
	 * test's "commit:N" does not depend on housekeeping that found
	 * nothing to do. */
	int wrote = sqlite3_total_changes64(st->db) != st->changes_at_begin;

	if (wrote)
		fault_point("commit");
	if (wrote && fault_fails("commit-fails")) {
		averr_set(err, "%s: cannot commit: disk I/O error (injected)",
		    st->path);
		store_note_failure(st, err);
		store_rollback(st);
		return -1;
	}
	if (store_exec(st, "COMMIT", "cannot commit", err) != 0) {
		store_rollback(st);
		return -1;
	}
	st->in_tx = 0;
	if (wrote)
		fault_point("committed");
	return 0;
}

void
store_rollback(struct store *st)
{
	if (st != NULL && st->in_tx) {
		sqlite3_exec(st->db, "ROLLBACK", NULL, NULL, NULL);
		st->in_tx = 0;
	}
}

int
store_read_begin(struct store *st, struct averr *err)
{
	if (store_exec(st, "BEGIN DEFERRED", "cannot start reading", err) != 0)
		return -1;
	st->in_tx = 1;
	return 0;
}

void
store_read_end(struct store *st)
{
	if (st->in_tx) {
		sqlite3_exec(st->db, "COMMIT", NULL, NULL, NULL);
		st->in_tx = 0;
	}
}
