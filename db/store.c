/* store.c: opening the store, transactions, and what all objects share. */
#include "config.h"

#include "store.h"
#include "store-internal.h"
#include "store-run.h"
#include "fault.h"

#include "fileio.h"
#include "text.h"

#include <errno.h>
#include <signal.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

#include "suggest.h"
#include "vec.h"

int
store_fail(struct store *st, struct averr *err, const char *what)
{
	return averr_set(err, "%s: %s: %s", st->path, what,
	    sqlite3_errmsg(st->db));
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
		return averr_set(err, "%s: cannot store a matrix of %zu bytes: "
		    "out of memory", st->path, n);
	}
	if (store_step_done(st, stmt, "cannot store a matrix", err) != 0)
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
		return averr_set(err, "%s: cannot read %s: %s", st->path,
		    what, sqlite3_errmsg(st->db));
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

/* Refuse a second import of the same file under the same name, and a
 * different one without replace; delete the old one with replace. */
int
store_check_existing(struct store *st, const char *table, const char *name,
    const char *sha256, int replace, struct averr *err)
{
	sqlite3_stmt *stmt;
	char sql[128];
	int64_t id = 0;
	char *old_sha = NULL;

	if (name_check(name, strcmp(table, "face") == 0 ? "face name" :
	    "set name", err) != 0)
		return -1;
	snprintf(sql, sizeof sql, "SELECT id, sha256 FROM %s WHERE name = ?",
	    table);
	if (store_prepare(st, &stmt, sql, err) != 0)
		return -1;
	store_bind_text(stmt, 1, name);
	if (sqlite3_step(stmt) == SQLITE_ROW) {
		id = sqlite3_column_int64(stmt, 0);
		old_sha = store_column_strdup(stmt, 1);
	}
	sqlite3_finalize(stmt);
	if (id == 0)
		return 0;
	if (!replace) {
		int same = old_sha != NULL && sha256 != NULL &&
		    sha256[0] != '\0' && strcmp(old_sha, sha256) == 0;

		free(old_sha);
		if (same)
			return averr_set(err, "'%s' is already imported from "
			    "this file (same sha256); use --replace to import "
			    "it again", name);
		return averr_set(err, "a %s named '%s' exists already; choose "
		    "another name or use --replace", strcmp(table, "face") == 0
		    ? "face" : "set", name);
	}
	free(old_sha);
	snprintf(sql, sizeof sql, "DELETE FROM %s WHERE id = ?", table);
	if (store_prepare(st, &stmt, sql, err) != 0)
		return -1;
	sqlite3_bind_int64(stmt, 1, id);
	return store_step_done(st, stmt, "cannot replace", err);
}

static int
exec_sql(struct store *st, const char *sql, const char *what,
    struct averr *err)
{
	char *msg = NULL;

	if (sqlite3_exec(st->db, sql, NULL, NULL, &msg) != SQLITE_OK) {
		averr_set(err, "%s: %s: %s", st->path, what,
		    msg != NULL ? msg : sqlite3_errmsg(st->db));
		sqlite3_free(msg);
		return -1;
	}
	return 0;
}

int
store_begin(struct store *st, struct averr *err)
{
	if (exec_sql(st, "BEGIN IMMEDIATE", "cannot start a transaction",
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
	if (exec_sql(st, "COMMIT", "cannot commit", err) != 0) {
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
	if (exec_sql(st, "BEGIN DEFERRED", "cannot start reading", err) != 0)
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

static int
migrate(struct store *st, int64_t version, struct averr *err)
{
	/* Table rebuilds need foreign keys off (a DROP TABLE would cascade);
	 * they are checked before the commit instead. */
	if (version >= store_migration_count)
		return 0;
	if (exec_sql(st, "PRAGMA foreign_keys = OFF", "cannot migrate the "
	    "schema", err) != 0 || store_begin(st, err) != 0)
		return -1;
	/* Another process may have migrated the store between our reading
	 * of its version and our write lock: read it again under the lock. */
	if (store_query_int(st, "PRAGMA user_version", NULL, &version,
	    err) != 0)
		goto fail;
	for (int v = (int)version; v < store_migration_count; v++) {
		char pragma[96];

		if (exec_sql(st, store_migrations[v], "cannot migrate the "
		    "schema", err) != 0)
			goto fail;
		snprintf(pragma, sizeof pragma, "PRAGMA user_version = %d; "
		    "PRAGMA application_id = %d", v + 1, STORE_APPLICATION_ID);
		if (exec_sql(st, pragma, "cannot migrate the schema", err) != 0)
			goto fail;
	}
	{
		int64_t bad;

		if (store_query_int(st, "SELECT count(*) FROM "
		    "pragma_foreign_key_check", NULL, &bad, err) != 0)
			goto fail;
		if (bad != 0) {
			averr_set(err, "%s: cannot migrate the schema: %lld "
			    "rows refer to objects that do not exist",
			    st->path, (long long)bad);
			goto fail;
		}
	}
	if (store_commit(st, err) != 0)
		return -1;
	return exec_sql(st, "PRAGMA foreign_keys = ON", "cannot migrate the "
	    "schema", err);
fail:
	store_rollback(st);
	return -1;
}

/* Runs and exports whose process on this host is gone are not running:
 * mark them so, the first time anybody opens the store after (runs by
 * store_run_reap_dead, which tells a reused pid from the trainer). */
static int
reap_dead(struct store *st, struct averr *err)
{
	static const char *const tables[] = { "run", "export" };
	char host[256] = "";
	int64_t pids[64];
	int found = 0;

	if (store_run_reap_dead(st, err) != 0)
		return -1;
	gethostname(host, sizeof host - 1);
	for (int t = 1; t < 2; t++) {
		sqlite3_stmt *stmt;
		char sql[160];
		int n = 0;

		snprintf(sql, sizeof sql, "SELECT DISTINCT pid FROM %s WHERE "
		    "status = 'running' AND host = ?", tables[t]);
		if (store_prepare(st, &stmt, sql, err) != 0)
			return -1;
		store_bind_text(stmt, 1, host);
		while (sqlite3_step(stmt) == SQLITE_ROW && n < 64) {
			int64_t pid = sqlite3_column_int64(stmt, 0);

			if (pid > 0 && kill((pid_t)pid, 0) != 0 &&
			    errno == ESRCH)
				pids[n++] = pid;
		}
		sqlite3_finalize(stmt);
		for (int k = 0; k < n; k++) {
			if (!found && store_begin(st, err) != 0)
				return -1;
			found = 1;
			snprintf(sql, sizeof sql, t == 0 ?
			    "UPDATE run SET status = 'failed', stop_reason = "
			    "'process died', finished = datetime('now') "
			    "WHERE status = 'running' AND host = ? AND pid = ?" :
			    "UPDATE export SET status = 'incomplete', "
			    "finished = datetime('now') WHERE status = "
			    "'running' AND host = ? AND pid = ?");
			if (store_prepare(st, &stmt, sql, err) != 0)
				goto fail;
			store_bind_text(stmt, 1, host);
			sqlite3_bind_int64(stmt, 2, pids[k]);
			if (store_step_done(st, stmt, "cannot mark a dead run",
			    err) != 0)
				goto fail;
		}
	}
	return found ? store_commit(st, err) : 0;
fail:
	store_rollback(st);
	return -1;
}

/* SQL function avanim_sha256(X): the SHA-256 of a BLOB's or text's bytes
 * as 64 hex digits, NULL for NULL; the migrations use it. */
static void
sql_sha256(sqlite3_context *ctx, int argc, sqlite3_value **argv)
{
	char hex[65];
	const void *p;

	(void)argc;
	if (sqlite3_value_type(argv[0]) == SQLITE_NULL) {
		sqlite3_result_null(ctx);
		return;
	}
	p = sqlite3_value_blob(argv[0]);
	sha256_hex(p != NULL ? p : "", (size_t)sqlite3_value_bytes(argv[0]),
	    hex);
	sqlite3_result_text(ctx, hex, 64, SQLITE_TRANSIENT);
}

/* Whether the folder holding path is not writable by us. */
static int
store_dir_readonly(const char *path)
{
	const char *slash = strrchr(path, '/');
	char dir[4096];

	if (slash == NULL)
		return access(".", W_OK) != 0;
	snprintf(dir, sizeof dir, "%.*s", (int)(slash - path) + 1, path);
	return access(dir, W_OK) != 0;
}

/* Whether path has a write-ahead log with changes in it beside it. */
static int
wal_pending(const char *path)
{
	char wal[4096];
	struct stat sb;

	if ((size_t)snprintf(wal, sizeof wal, "%s-wal", path) >= sizeof wal)
		return 1;
	return stat(wal, &sb) == 0 && sb.st_size > 0;
}

/* What the file at the path is, read from its header without writing. */
struct store_header {
	int64_t app_id, version, objects, ours;
};

static int
read_header(struct store *st, struct store_header *h, struct averr *err)
{
	if (store_query_int(st, "PRAGMA application_id", NULL, &h->app_id,
	    err) != 0 ||
	    store_query_int(st, "PRAGMA user_version", NULL, &h->version,
	    err) != 0 ||
	    store_query_int(st, "SELECT count(*) FROM sqlite_schema", NULL,
	    &h->objects, err) != 0 ||
	    store_query_int(st, "SELECT count(*) FROM sqlite_schema WHERE "
	    "type = 'table' AND name IN ('featureset', 'face', 'run', "
	    "'evaluation', 'export')", NULL, &h->ours, err) != 0) {
		if (sqlite3_errcode(st->db) == SQLITE_NOTADB)
			return averr_set(err, "%s: not an avanim store (not "
			    "an SQLite file either); nothing was changed",
			    st->path);
		if (access(st->path, W_OK) != 0 || store_dir_readonly(st->path))
			return averr_set(err, "%s: cannot read the store: its "
			    "folder is not writable and SQLite needs to make "
			    "its -shm file there", st->path);
		return -1;
	}
	return 0;
}

/* Whether the header is avanim's: 0 when it is (or an empty database
 * that may become one), else -1 with the reason. */
static int
check_header(struct store *st, const struct store_header *h, int may_take,
    struct averr *err)
{
	int empty = h->app_id == 0 && h->version == 0 && h->objects == 0;
	int legacy = h->app_id == 0 && h->version >= 1 && h->ours == 5;

	if (h->app_id == STORE_APPLICATION_ID || legacy) {
		if (h->version > store_migration_count)
			return averr_set(err, "%s: store has schema version "
			    "%lld, newer than this avanim knows (%d): upgrade "
			    "avanim", st->path, (long long)h->version,
			    store_migration_count);
		if (h->version < 1)
			return averr_set(err, "%s: damaged store: schema "
			    "version %lld is not one avanim ever wrote",
			    st->path, (long long)h->version);
		return 0;
	}
	if (empty || may_take)
		return 0;
	return averr_set(err, "%s: not an avanim store (an SQLite database "
	    "of another program: application_id %lld, user_version %lld); "
	    "nothing was changed ('avanim init --force' adds a store's tables "
	    "to it)", st->path, (long long)h->app_id, (long long)h->version);
}

/* A store opened read-only is read as this build's schema: an older one
 * is refused rather than upgraded, which would write it. */
static int
check_current(struct store *st, const struct store_header *h,
    struct averr *err)
{
	if (h->version < store_migration_count)
		return averr_set(err, "%s: store has schema version %lld, "
		    "older than this avanim's (%d), and is only read here: "
		    "upgrade a copy (avanim -d COPY check) and use that",
		    st->path, (long long)h->version, store_migration_count);
	return 0;
}

/* An empty database becomes a store only through init. */
static int
check_empty(struct store *st, const struct store_header *h,
    enum store_open_mode mode, struct averr *err)
{
	if (h->version == 0 && mode == STORE_OPEN_EXISTING)
		return averr_set(err, "%s: an empty database, not a store "
		    "(make it one with 'avanim init')", st->path);
	return 0;
}

/* path as an SQLite URI that opens it immutable (read-only media: no
 * -shm file can be made, and nobody can change the file); 0, or -1 when
 * it does not fit in size bytes. */
static int
immutable_uri(const char *path, char *out, size_t size)
{
	size_t at = (size_t)snprintf(out, size, "file:");

	for (const unsigned char *p = (const unsigned char *)path; *p; p++) {
		if (at + 4 >= size)
			return -1;
		if (*p == '?' || *p == '#' || *p == '%' || *p < 0x21 ||
		    *p >= 0x7f)
			at += (size_t)snprintf(out + at, size - at, "%%%02X", *p);
		else
			out[at++] = (char)*p;
	}
	if ((size_t)snprintf(out + at, size - at, "?immutable=1") >= size - at)
		return -1;
	return 0;
}

/* Open the connection, with no write yet: read-write (readonly 0),
 * read-only (1), or immutable (2, for read-only media). */
static int
open_connection(struct store *st, int create, int readonly,
    struct averr *err)
{
	int flags = (readonly ? SQLITE_OPEN_READONLY : SQLITE_OPEN_READWRITE) |
	    SQLITE_OPEN_NOMUTEX | (create ? SQLITE_OPEN_CREATE : 0) |
	    (readonly == 2 ? SQLITE_OPEN_URI : 0);
	char uri[8192];

	if (readonly == 2 && immutable_uri(st->path, uri, sizeof uri) != 0)
		return averr_set(err, "%s: path too long", st->path);
	if (sqlite3_open_v2(readonly == 2 ? uri : st->path, &st->db, flags,
	    NULL) != SQLITE_OK)
		return averr_set(err, "%s: cannot open the store: %s",
		    st->path, st->db != NULL ? sqlite3_errmsg(st->db) :
		    "out of memory");
	sqlite3_busy_timeout(st->db, STORE_BUSY_TIMEOUT_MS);
	sqlite3_extended_result_codes(st->db, 1);
	if (sqlite3_create_function(st->db, "avanim_sha256", 1,
	    SQLITE_UTF8 | SQLITE_DETERMINISTIC, NULL, sql_sha256, NULL,
	    NULL) != SQLITE_OK)
		return store_fail(st, err, "cannot open the store");
	return 0;
}

/* WAL mode, set only when the file is not in it yet (a write). */
static int
set_wal(struct store *st, struct averr *err)
{
	sqlite3_stmt *stmt;
	int wal = 0;

	if (store_prepare(st, &stmt, "PRAGMA journal_mode", err) != 0)
		return -1;
	if (sqlite3_step(stmt) == SQLITE_ROW) {
		const unsigned char *m = sqlite3_column_text(stmt, 0);

		wal = m != NULL && strcmp((const char *)m, "wal") == 0;
	}
	sqlite3_finalize(stmt);
	if (wal)
		return 0;
	return exec_sql(st, "PRAGMA journal_mode = WAL", "cannot switch the "
	    "store to WAL mode", err);
}

int
store_open(struct store **out, const char *path, enum store_open_mode mode,
    struct averr *err)
{
	struct store *st;
	struct store_header h;
	struct stat sb;
	int create = 0;

	*out = NULL;
	if (stat(path, &sb) != 0) {
		if (mode == STORE_OPEN_EXISTING || mode == STORE_OPEN_READONLY)
			return averr_set(err, "%s: no store here (create one "
			    "with 'avanim init', or choose another with -d)",
			    path);
		create = 1;
	} else if (!S_ISREG(sb.st_mode)) {
		return averr_set(err, "%s: not a regular file", path);
	} else if (sb.st_size == 0 && (mode == STORE_OPEN_EXISTING ||
	    mode == STORE_OPEN_READONLY)) {
		return averr_set(err, "%s: an empty file, not a store (make "
		    "it one with 'avanim init')", path);
	}
	st = calloc(1, sizeof *st);
	if (st == NULL || (st->path = strdup(path)) == NULL) {
		free(st);
		return averr_set(err, "%s: out of memory", path);
	}
	if (mode == STORE_OPEN_READONLY) {
		if (open_connection(st, 0, 1, err) != 0 ||
		    read_header(st, &h, err) != 0) {
			/* read-only media: SQLite cannot make the -shm file,
			 * and nobody can write the file; with no log of
			 * changes beside it, it is read as it is */
			if (!store_dir_readonly(path) || wal_pending(path))
				goto fail_ro;
			sqlite3_close_v2(st->db);
			st->db = NULL;
			if (open_connection(st, 0, 2, err) != 0 ||
			    read_header(st, &h, err) != 0)
				goto fail_ro;
		}
		if (check_header(st, &h, 0, err) != 0 ||
		    check_empty(st, &h, STORE_OPEN_EXISTING, err) != 0 ||
		    check_current(st, &h, err) != 0)
			goto fail_ro;
		*out = st;
		return 0;
fail_ro:
		store_close(st);
		return -1;
	}
	if (open_connection(st, create, 0, err) != 0 ||
	    read_header(st, &h, err) != 0 ||
	    check_header(st, &h, mode == STORE_OPEN_TAKE, err) != 0 ||
	    check_empty(st, &h, mode, err) != 0 ||
	    exec_sql(st, "PRAGMA foreign_keys = ON", "cannot open the store",
	    err) != 0 ||
	    (h.version < store_migration_count && set_wal(st, err) != 0) ||
	    exec_sql(st, "PRAGMA synchronous = NORMAL", "cannot open the "
	    "store", err) != 0 ||
	    migrate(st, h.version, err) != 0 || reap_dead(st, err) != 0) {
		store_close(st);
		return -1;
	}
	if (h.version >= 1 && h.version < store_migration_count)
		st->migrated_from = (int)h.version;
	*out = st;
	return 0;
}

int
store_migrated_from(const struct store *st)
{
	return st->migrated_from;
}

int
store_schema_version(void)
{
	return store_migration_count;
}

void
store_close(struct store *st)
{
	if (st == NULL)
		return;
	store_rollback(st);
	sqlite3_close_v2(st->db);
	free(st->path);
	free(st);
}

const char *
store_path(const struct store *st)
{
	return st->path;
}

int
store_counts(struct store *st, struct store_counts *c, struct averr *err)
{
	int64_t v[5];
	static const char *const sql[5] = {
		"SELECT count(*) FROM featureset", "SELECT count(*) FROM face",
		"SELECT count(*) FROM run", "SELECT count(*) FROM evaluation",
		"SELECT count(*) FROM export"
	};

	for (int k = 0; k < 5; k++)
		if (store_query_int(st, sql[k], NULL, &v[k], err) != 0)
			return -1;
	c->sets = (int)v[0];
	c->faces = (int)v[1];
	c->runs = (int)v[2];
	c->evals = (int)v[3];
	c->exports = (int)v[4];
	return 0;
}

int
store_change_mark(struct store *st, int64_t *mark, struct averr *err)
{
	int64_t v;

	if (store_query_int(st, "PRAGMA data_version", NULL, &v, err) != 0)
		return -1;
	/* data_version is small; our own changes count in the high bits */
	*mark = v + ((int64_t)sqlite3_total_changes64(st->db) << 32);
	return 0;
}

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

/* --- dump ------------------------------------------------------------ */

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

/* --- names ----------------------------------------------------------- */

static const struct {
	enum store_kind kind;
	const char *word;
	const char *lookup;	/* id by name */
	const char *remove;
} kinds[] = {
	{ STORE_SET, "set", "SELECT id FROM featureset WHERE name = ?",
	  "DELETE FROM featureset WHERE id = ?" },
	{ STORE_FACE, "face", "SELECT id FROM face WHERE name = ?",
	  "DELETE FROM face WHERE id = ?" },
	{ STORE_RUN, "run", "SELECT id FROM run WHERE name = ?",
	  "DELETE FROM run WHERE id = ?" },
	{ STORE_EVAL, "eval", "SELECT id FROM evaluation WHERE name = ? OR "
	  "('eval-' || id) = ?1", "DELETE FROM evaluation WHERE id = ?" },
	{ STORE_EXPORT, "export", "SELECT id FROM export WHERE "
	  "('export-' || id) = ? OR path = ?1",
	  "DELETE FROM export WHERE id = ?" },
};
#define NKINDS ((int)(sizeof kinds / sizeof kinds[0]))

const char *
store_kind_name(enum store_kind kind)
{
	for (int k = 0; k < NKINDS; k++)
		if (kinds[k].kind == kind)
			return kinds[k].word;
	return "object";
}

/* The kind a "kind:" prefix of name names, or -1; *bare is the rest. */
static int
prefix_kind(const char *name, const char **bare)
{
	const char *colon = strchr(name, ':');

	*bare = name;
	if (colon == NULL)
		return -1;
	for (int k = 0; k < NKINDS; k++) {
		size_t wl = strlen(kinds[k].word);

		if ((size_t)(colon - name) == wl &&
		    strncmp(name, kinds[k].word, wl) == 0) {
			*bare = colon + 1;
			return k;
		}
	}
	return -1;	/* a name that merely has a colon */
}

int
store_rows(sqlite3_stmt *stmt, void *list, size_t *n, size_t elem,
    void (*read)(sqlite3_stmt *stmt, void *row), struct averr *err)
{
	size_t cap = 0;
	char *rows;

	*n = 0;
	memcpy(&rows, list, sizeof rows);
	while (sqlite3_step(stmt) == SQLITE_ROW) {
		if (vec_grow(&rows, &cap, *n + 1, elem, 16) != 0) {
			sqlite3_finalize(stmt);
			memcpy(list, &rows, sizeof rows);
			return averr_set(err, "out of memory");
		}
		read(stmt, rows + *n * elem);
		(*n)++;
	}
	sqlite3_finalize(stmt);
	memcpy(list, &rows, sizeof rows);
	return 0;
}

int
store_list(struct store *st, const char *sql, void *list, size_t *n,
    size_t elem, void (*read)(sqlite3_stmt *stmt, void *row),
    void (*free_row)(void *row), struct averr *err)
{
	sqlite3_stmt *stmt;
	char *rows = NULL;

	memcpy(list, &rows, sizeof rows);
	*n = 0;
	if (store_prepare(st, &stmt, sql, err) != 0)
		return -1;
	if (store_rows(stmt, list, n, elem, read, err) == 0)
		return 0;
	memcpy(&rows, list, sizeof rows);
	store_rows_free(rows, *n, elem, free_row);
	rows = NULL;
	memcpy(list, &rows, sizeof rows);
	*n = 0;
	return -1;
}

void
store_rows_free(void *rows, size_t n, size_t elem, void (*free_row)(void *row))
{
	for (size_t k = 0; rows != NULL && k < n; k++)
		free_row((char *)rows + k * elem);
	free(rows);
}

int
store_no_such(struct store *st, const char *what, const char *sql,
    const char *name, struct averr *err)
{
	sqlite3_stmt *stmt;
	struct suggest s;
	struct averr ignored;

	suggest_init(&s, name);
	if (store_prepare(st, &stmt, sql, &ignored) == 0) {
		while (sqlite3_step(stmt) == SQLITE_ROW) {
			const unsigned char *t = sqlite3_column_text(stmt, 0);

			if (t != NULL)
				suggest_offer(&s, (const char *)t);
		}
		sqlite3_finalize(stmt);
	}
	if (suggest_best(&s) != NULL)
		return averr_set(err, "no %s named '%s'; did you mean %s?",
		    what, name, suggest_best(&s));
	return averr_set(err, "no %s named '%s'", what, name);
}

int
store_resolve(struct store *st, const char *name, enum store_kind *kind,
    int64_t *id, struct averr *err)
{
	const char *bare;
	int only = prefix_kind(name, &bare), found = 0;

	*kind = STORE_NONE;
	*id = 0;
	for (int k = 0; k < NKINDS; k++) {
		int64_t got;

		if (only >= 0 && k != only)
			continue;
		if (store_query_int(st, kinds[k].lookup, bare, &got, err) != 0)
			return -1;
		if (got == 0)
			continue;
		if (found)
			return averr_set(err, "'%s' names both a %s and a %s: "
			    "say %s:%s or %s:%s", name, store_kind_name(*kind),
			    kinds[k].word, store_kind_name(*kind), name,
			    kinds[k].word, name);
		found = 1;
		*kind = kinds[k].kind;
		*id = got;
	}
	if (!found)
		return store_no_such(st, "set, face, run or evaluation",
		    "SELECT name FROM featureset UNION ALL SELECT name FROM "
		    "face UNION ALL SELECT name FROM run", name, err);
	return 0;
}

/* A run that is training is not deleted under its trainer's feet. */
static int
refuse_running(struct store *st, int64_t id, struct averr *err)
{
	sqlite3_stmt *stmt;
	int rc = 0;

	if (store_prepare(st, &stmt, "SELECT name, pid FROM run WHERE id = ? "
	    "AND status = 'running'", err) != 0)
		return -1;
	sqlite3_bind_int64(stmt, 1, id);
	if (sqlite3_step(stmt) == SQLITE_ROW)
		rc = averr_set(err, "run '%s' is training (pid %lld): stop it "
		    "first, or use delete --force, which stops it",
		    (const char *)sqlite3_column_text(stmt, 0),
		    (long long)sqlite3_column_int64(stmt, 1));
	sqlite3_finalize(stmt);
	return rc;
}

int
store_delete(struct store *st, enum store_kind kind, int64_t id,
    struct averr *err)
{
	sqlite3_stmt *stmt;

	if (kind == STORE_RUN && refuse_running(st, id, err) != 0)
		return -1;
	for (int k = 0; k < NKINDS; k++) {
		if (kinds[k].kind != kind)
			continue;
		if (store_prepare(st, &stmt, kinds[k].remove, err) != 0)
			return -1;
		sqlite3_bind_int64(stmt, 1, id);
		return store_step_done(st, stmt, "cannot delete", err);
	}
	return averr_set(err, "cannot delete an object of unknown kind");
}

/* --- check ----------------------------------------------------------- */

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
