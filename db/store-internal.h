/* store-internal.h: what the files of db/ share; never included outside. */
#ifndef AVANIM_STORE_INTERNAL_H
#define AVANIM_STORE_INTERNAL_H

#include <sqlite3.h>

#include "store.h"

struct store {
	sqlite3 *db;
	char *path;
	int in_tx;
	sqlite3_int64 changes_at_begin;	/* total_changes at store_begin */
	struct averr failure;		/* the first failed call to SQLite,
					 * or "" */
	int migrated_from;	/* the schema version store_open upgraded, or 0 */
	int (*cancelled)(void *);	/* store_set_cancel's, or NULL */
	void *cancel_arg;
	int wait_cut;		/* a wait ended by it (store_wait_cut) */
};

/* The migrations: migration[k] takes the schema from version k to k+1.
 * Defined in schema.c. */
extern const char *const store_migrations[];
extern const int store_migration_count;

/* Fill err with "PATH: store: WHAT: sqlite's message" and keep it as
 * the store's failure (store_failure), if the first; returns -1. */
int store_fail(struct store *st, struct averr *err, const char *what);

/* Prepare sql; on failure fill err. */
int store_prepare(struct store *st, sqlite3_stmt **stmt, const char *sql,
    struct averr *err);

/* Keep the message in err as the store's failure, if the first. */
void store_note_failure(struct store *st, const struct averr *err);

/* Run sql (one or more statements, no rows wanted); on failure fill err
 * with "PATH: WHAT: sqlite's message". */
int store_exec(struct store *st, const char *sql, const char *what,
    struct averr *err);

/* Step a statement that returns no rows, then finalize it. */
int store_step_done(struct store *st, sqlite3_stmt *stmt, const char *what,
    struct averr *err);

/* Copy a text column (NULL stays NULL); NULL on out of memory too. */
char *store_column_strdup(sqlite3_stmt *stmt, int col);

/* Copy a text column into *out (NULL for NULL); -1 when out of memory. */
int store_column_dup(sqlite3_stmt *stmt, int col, char **out);

/* Bind a text that may be NULL. */
int store_bind_text(sqlite3_stmt *stmt, int idx, const char *text);

/* Run a query returning one integer (e.g. a count); *out is 0 when no
 * row. The ? in sql, if any, is bound to the text arg. */
int store_query_int(struct store *st, const char *sql, const char *arg,
    int64_t *out, struct averr *err);

/* "no WHAT named 'NAME'" into err, with "; did you mean NEAR?" when one
 * of the names that sql selects is near name (a typing slip); -1. */
int store_no_such(struct store *st, const char *what, const char *sql,
    const char *name, struct averr *err);

/*
 * The row loop of every listing: step stmt, calling row(stmt, arg, err)
 * on each row, until SQLITE_DONE. Any other result (busy, an I/O error,
 * a damaged page) is an error "PATH: WHAT: SQLite's message", never a
 * shorter list; row returns -1 to stop with its own error in err.
 * Finalizes stmt.
 */
int store_each(struct store *st, sqlite3_stmt *stmt, const char *what,
    int (*row)(sqlite3_stmt *stmt, void *arg, struct averr *err), void *arg,
    struct averr *err);

/*
 * Step stmt through its rows (store_each) into the array *list (a T **)
 * of *n elements of elem bytes: one element a row, zeroed, then filled
 * by read(stmt, element), which returns -1 when out of memory. *list is
 * set whatever happens; on failure the rows read so far (the last
 * perhaps half) are left in *list and *n for the caller to free.
 * Finalizes stmt.
 */
int store_rows(struct store *st, sqlite3_stmt *stmt, void *list, size_t *n,
    size_t elem, int (*read)(sqlite3_stmt *stmt, void *row),
    struct averr *err);

/* The text of the first column of every row of sql, appended to out (a
 * NULL entry for NULL); on failure out is cleared. */
struct strlist;
int store_strings(struct store *st, const char *sql, struct strlist *out,
    struct averr *err);

/*
 * A whole list: prepare sql, step it through store_rows into *list and
 * *n. On failure the rows read so far are freed, each with free_row,
 * and *list is NULL and *n 0.
 */
int store_list(struct store *st, const char *sql, void *list, size_t *n,
    size_t elem, int (*read)(sqlite3_stmt *stmt, void *row),
    void (*free_row)(void *row), struct averr *err);

/* Free the n rows of elem bytes of the array rows, each with free_row
 * (what it holds), then the array. */
void store_rows_free(void *rows, size_t n, size_t elem,
    void (*free_row)(void *row));

/* Copy the created column text into a char[32]. */
void store_copy_created(sqlite3_stmt *stmt, int col, char out[32]);

/*
 * Matrices, images and meshes live in the blob table, each with the
 * SHA-256 of its bytes beside it. store_blob_put stores n bytes (copied
 * by SQLite) and gives the new row's id.
 */
int store_blob_put(struct store *st, const void *data, size_t n, int64_t *id,
    struct averr *err);

/* A stored BLOB being read: data and n are valid until store_blob_close. */
struct store_blob {
	sqlite3_stmt *stmt;
	const void *data;
	size_t n;
};

/*
 * Read the BLOB of id and check its bytes against their checksum; what
 * names it in messages ("set 'a': the audio matrix"). A missing or
 * damaged BLOB is an error of one line. Close b with store_blob_close.
 */
int store_blob_open(struct store *st, int64_t id, const char *what,
    struct store_blob *b, struct averr *err);
void store_blob_close(struct store_blob *b);

/*
 * Before storing an imported object named name in table ("featureset"
 * or "face"): refuse a name that breaks the name rule (text.h), refuse a second import of the same file (same sha256)
 * under the same name, and any other object of that name, unless
 * replace, in which case the old one is deleted.
 */
int store_check_existing(struct store *st, const char *table,
    const char *name, const char *sha256, int replace, struct averr *err);

#endif
