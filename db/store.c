/* store.c: opening the store and migrating its schema. */
#include "config.h"

#include "store.h"
#include "store-internal.h"
#include "store-run.h"

#include "fileio.h"
#include "outfile.h"

#include <errno.h>
#include <signal.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

#include "vec.h"

static int
migrate(struct store *st, int64_t version, struct averr *err)
{
	/* Table rebuilds need foreign keys off (a DROP TABLE would cascade);
	 * they are checked before the commit instead. */
	if (version >= store_migration_count)
		return 0;
	if (store_exec(st, "PRAGMA foreign_keys = OFF", "cannot migrate the "
	    "schema", err) != 0 || store_begin(st, err) != 0)
		return -1;
	/* Another process may have migrated the store between our reading
	 * of its version and our write lock: read it again under the lock. */
	if (store_query_int(st, "PRAGMA user_version", NULL, &version,
	    err) != 0)
		goto fail;
	for (int v = (int)version; v < store_migration_count; v++) {
		char pragma[96];

		if (store_exec(st, store_migrations[v], "cannot migrate the "
		    "schema", err) != 0)
			goto fail;
		snprintf(pragma, sizeof pragma, "PRAGMA user_version = %d; "
		    "PRAGMA application_id = %d", v + 1, STORE_APPLICATION_ID);
		if (store_exec(st, pragma, "cannot migrate the schema",
		    err) != 0)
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
	return store_exec(st, "PRAGMA foreign_keys = ON", "cannot migrate the "
	    "schema", err);
fail:
	store_rollback(st);
	return -1;
}

/* The pids of the rows still running on this host, gathered by
 * store_each. */
struct pids {
	int64_t *v;
	size_t n, cap;
};

/* Keep the row's pid when its process is gone (a store_each row
 * function). */
static int
add_dead_pid(sqlite3_stmt *stmt, void *arg, struct averr *err)
{
	struct pids *p = arg;
	int64_t pid = sqlite3_column_int64(stmt, 0);

	if (pid <= 0 || kill((pid_t)pid, 0) == 0 || errno != ESRCH)
		return 0;
	if (VEC_GROW(p->v, p->n + 1, p->cap) != 0)
		return averr_set(err, "out of memory");
	p->v[p->n++] = pid;
	return 0;
}

/* The pids of table's rows running on host whose process is gone. */
static int
dead_pids(struct store *st, const char *table, const char *host,
    struct pids *out, struct averr *err)
{
	sqlite3_stmt *stmt;
	char sql[160];

	out->n = 0;
	snprintf(sql, sizeof sql, "SELECT DISTINCT pid FROM %s WHERE status = "
	    "'running' AND host = ?", table);
	if (store_prepare(st, &stmt, sql, err) != 0)
		return -1;
	store_bind_text(stmt, 1, host);
	return store_each(st, stmt, "cannot look for dead runs", add_dead_pid,
	    out, err);
}

/* Mark the rows of the dead pids so, in the open transaction. */
static int
mark_dead(struct store *st, const char *sql, const char *host,
    const struct pids *dead, struct averr *err)
{
	sqlite3_stmt *stmt;

	for (size_t k = 0; k < dead->n; k++) {
		if (store_prepare(st, &stmt, sql, err) != 0)
			return -1;
		store_bind_text(stmt, 1, host);
		sqlite3_bind_int64(stmt, 2, dead->v[k]);
		if (store_step_done(st, stmt, "cannot mark a dead run",
		    err) != 0)
			return -1;
	}
	return 0;
}

/* Runs and exports whose process on this host is gone are not running:
 * mark them so, the first time anybody opens the store after (runs by
 * store_run_reap_dead, which tells a reused pid from the trainer). */
static int
reap_dead(struct store *st, struct averr *err)
{
	static const char *const tables[] = { "run", "export" };
	static const char *const marks[] = {
		"UPDATE run SET status = 'failed', stop_reason = 'process "
		"died', finished = datetime('now') WHERE status = 'running' AND "
		"host = ? AND pid = ?",
		"UPDATE export SET status = 'incomplete', finished = "
		"datetime('now') WHERE status = 'running' AND host = ? AND pid = ?"
	};
	struct pids dead = { NULL, 0, 0 };
	char host[256] = "";
	int found = 0;

	if (store_run_reap_dead(st, err) != 0)
		return -1;
	gethostname(host, sizeof host - 1);
	/* Runs were reaped above, by their trainers. */
	for (int t = 1; t < 2; t++) {
		if (dead_pids(st, tables[t], host, &dead, err) != 0)
			goto fail;
		if (dead.n == 0)
			continue;
		if (!found && store_begin(st, err) != 0)
			goto fail;
		found = 1;
		if (mark_dead(st, marks[t], host, &dead, err) != 0)
			goto fail;
	}
	free(dead.v);
	return found ? store_commit(st, err) : 0;
fail:
	free(dead.v);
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

/* Whether path has no -wal, -shm or -journal file beside it: no
 * connection has it open, and nothing waits to be checkpointed or
 * rolled back. */
static int
wal_files_absent(const char *path)
{
	static const char *const ext[] = { "-wal", "-shm", "-journal" };
	char name[4096];
	struct stat sb;

	for (size_t k = 0; k < sizeof ext / sizeof *ext; k++)
		if ((size_t)snprintf(name, sizeof name, "%s%s", path,
		    ext[k]) >= sizeof name || stat(name, &sb) == 0)
			return 0;
	return 1;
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
	    NULL) != SQLITE_OK) {
		char dir[4096];
		const char *slash = strrchr(st->path, '/');
		struct stat sb;

		/* SQLite says "unable to open database file" alone: name
		 * the folder that is not there */
		snprintf(dir, sizeof dir, "%.*s", slash == NULL ? 1 :
		    slash == st->path ? 1 : (int)(slash - st->path),
		    slash == NULL ? "." : st->path);
		if (stat(dir, &sb) != 0 && errno == ENOENT)
			return averr_set(err, "%s: cannot open the store: "
			    "there is no folder %s", st->path, dir);
		if (stat(dir, &sb) == 0 && !S_ISDIR(sb.st_mode))
			return averr_set(err, "%s: cannot open the store: "
			    "%s is not a folder", st->path, dir);
		return averr_set(err, "%s: cannot open the store: %s",
		    st->path, st->db != NULL ? sqlite3_errmsg(st->db) :
		    "out of memory");
	}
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
	int wal = 0, rc;

	if (store_prepare(st, &stmt, "PRAGMA journal_mode", err) != 0)
		return -1;
	rc = sqlite3_step(stmt);
	if (rc == SQLITE_ROW) {
		const unsigned char *m = sqlite3_column_text(stmt, 0);

		wal = m != NULL && strcmp((const char *)m, "wal") == 0;
	} else {
		store_fail(st, err, "cannot read the journal mode");
	}
	sqlite3_finalize(stmt);
	if (rc != SQLITE_ROW)
		return -1;
	if (wal)
		return 0;
	return store_exec(st, "PRAGMA journal_mode = WAL", "cannot switch the "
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
	/* SQLite would make "DIR/" a file DIR, which no later command
	 * finds by that name */
	if (path[0] == '\0' || path[strlen(path) - 1] == '/')
		return averr_set(err, "%s: not a file name (the store is a "
		    "file: name it, as DIR/avanim.db)", path);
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
		/* A store nobody has open is read on a connection that may
		 * write but is told never to (query_only): its close, the
		 * last, removes the -wal and -shm files SQLite makes for
		 * reading, so the folder is left as it was. A store open
		 * elsewhere is read on a read-only connection. */
		int rw = wal_files_absent(path) && access(path, W_OK) == 0 &&
		    !store_dir_readonly(path);

		if (open_connection(st, 0, !rw, err) != 0 ||
		    (rw && store_exec(st, "PRAGMA query_only = 1", "cannot "
		    "open the store", err) != 0) ||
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
	    store_exec(st, "PRAGMA foreign_keys = ON", "cannot open the store",
	    err) != 0 ||
	    (h.version < store_migration_count && set_wal(st, err) != 0) ||
	    store_exec(st, "PRAGMA synchronous = NORMAL", "cannot open the "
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

/* As SQLite's own busy timeout, with the store's cancel asked before
 * and after each sleep: the delays, ms, then 100 ms a time. */
static int
busy_wait(void *arg, int count)
{
	static const int delays[] = { 1, 2, 5, 10, 15, 20, 25, 25, 25, 50,
	    50, 100 };
	const int n = (int)(sizeof delays / sizeof *delays);
	struct store *st = arg;
	int waited = 0, delay;

	for (int k = 0; k < count && k < n; k++)
		waited += delays[k];
	if (count >= n)
		waited += (count - n) * 100;
	delay = count < n ? delays[count] : 100;
	if (waited + delay > STORE_BUSY_TIMEOUT_MS)
		delay = STORE_BUSY_TIMEOUT_MS - waited;
	if (delay <= 0)
		return 0;
	if (!st->cancelled(st->cancel_arg)) {
		sqlite3_sleep(delay);
		if (!st->cancelled(st->cancel_arg))
			return 1;
	}
	st->wait_cut = 1;
	return 0;
}

void
store_set_cancel(struct store *st, int (*cancelled)(void *arg), void *arg)
{
	st->cancelled = cancelled;
	st->cancel_arg = arg;
	if (cancelled != NULL)
		sqlite3_busy_handler(st->db, busy_wait, st);
	else
		sqlite3_busy_timeout(st->db, STORE_BUSY_TIMEOUT_MS);
}

int
store_wait_cut(struct store *st)
{
	int cut = st->wait_cut;

	st->wait_cut = 0;
	return cut;
}

const char *
store_path(const struct store *st)
{
	return st->path;
}

const char *
store_failure(const struct store *st)
{
	return st->failure.msg[0] != '\0' ? st->failure.msg : NULL;
}

int
store_output_guard(struct store *st, struct outguard *g, struct averr *err)
{
	static const char *const suffix[] = { "", "-wal", "-shm", "-journal" };
	const char *real = sqlite3_db_filename(st->db, "main");
	char path[4096 + 16];

	outguard_init(g, "the store");
	if (outguard_add(g, st->path) != 0)
		return averr_set(err, "%s: path too long", st->path);
	for (int k = 0; real != NULL && real[0] != '\0' && k < 4; k++)
		if (snprintf(path, sizeof path, "%s%s", real, suffix[k]) >=
		    (int)sizeof path || outguard_add(g, path) != 0)
			return averr_set(err, "%s: path too long", real);
	return 0;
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
