/* store-fault.c: the store's calls into SQLite, wrapped at link time
 * (-Wl,--wrap=sqlite3_step ...) in a build with --enable-fault-injection,
 * so that AVANIM_FAULT=sqlite:N (busy:N) fails the N-th prepare, step or
 * exec with SQLITE_IOERR (SQLITE_BUSY), as a failing disk or a store
 * locked past the busy timeout would (src/fault.h). */
#include "config.h"

#include "fault.h"

#ifdef AVANIM_FAULT_INJECTION
#include <sqlite3.h>
#include <stddef.h>
#include <string.h>

int __real_sqlite3_prepare_v2(sqlite3 *db, const char *sql, int n,
    sqlite3_stmt **stmt, const char **tail);
int __real_sqlite3_step(sqlite3_stmt *stmt);
int __real_sqlite3_exec(sqlite3 *db, const char *sql,
    int (*callback)(void *, int, char **, char **), void *arg, char **msg);
const char *__real_sqlite3_errmsg(sqlite3 *db);
int __real_sqlite3_errcode(sqlite3 *db);
int __real_sqlite3_extended_errcode(sqlite3 *db);
int __wrap_sqlite3_prepare_v2(sqlite3 *db, const char *sql, int n,
    sqlite3_stmt **stmt, const char **tail);
int __wrap_sqlite3_step(sqlite3_stmt *stmt);
int __wrap_sqlite3_exec(sqlite3 *db, const char *sql,
    int (*callback)(void *, int, char **, char **), void *arg, char **msg);
const char *__wrap_sqlite3_errmsg(sqlite3 *db);
int __wrap_sqlite3_errcode(sqlite3 *db);
int __wrap_sqlite3_extended_errcode(sqlite3 *db);

/* The connection whose last call failed by injection, and how: its
 * error message and code are the injected one's until its next call. */
static sqlite3 *fault_db;
static int fault_rc;

/* Whether the call on db is to fail, and with what (0: make it). */
static int
injected(sqlite3 *db)
{
	enum fault_store f = fault_store_call();

	if (db == fault_db)
		fault_db = NULL;
	if (f == FAULT_STORE_GO)
		return 0;
	fault_db = db;
	fault_rc = f == FAULT_STORE_BUSY ? SQLITE_BUSY : SQLITE_IOERR;
	return fault_rc;
}

int
__wrap_sqlite3_prepare_v2(sqlite3 *db, const char *sql, int n,
    sqlite3_stmt **stmt, const char **tail)
{
	int rc = injected(db);

	if (rc != 0) {
		*stmt = NULL;
		return rc;
	}
	return __real_sqlite3_prepare_v2(db, sql, n, stmt, tail);
}

int
__wrap_sqlite3_step(sqlite3_stmt *stmt)
{
	int rc = injected(sqlite3_db_handle(stmt));

	return rc != 0 ? rc : __real_sqlite3_step(stmt);
}

int
__wrap_sqlite3_exec(sqlite3 *db, const char *sql,
    int (*callback)(void *, int, char **, char **), void *arg, char **msg)
{
	int rc;

	/* The end of a snapshot that wrote nothing (store_read_end) loses
	 * nothing when it fails: it is no point of failure. */
	if (strcmp(sql, "COMMIT") == 0 &&
	    sqlite3_txn_state(db, NULL) != SQLITE_TXN_WRITE)
		return __real_sqlite3_exec(db, sql, callback, arg, msg);
	rc = injected(db);

	if (rc != 0) {
		if (msg != NULL)
			*msg = NULL;
		return rc;
	}
	return __real_sqlite3_exec(db, sql, callback, arg, msg);
}

const char *
__wrap_sqlite3_errmsg(sqlite3 *db)
{
	if (db != NULL && db == fault_db)
		return sqlite3_errstr(fault_rc);
	return __real_sqlite3_errmsg(db);
}

int
__wrap_sqlite3_errcode(sqlite3 *db)
{
	if (db != NULL && db == fault_db)
		return fault_rc;
	return __real_sqlite3_errcode(db);
}

int
__wrap_sqlite3_extended_errcode(sqlite3 *db)
{
	if (db != NULL && db == fault_db)
		return fault_rc;
	return __real_sqlite3_extended_errcode(db);
}
#endif
