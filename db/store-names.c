/* store-names.c: names (resolving, suggesting, deleting, refusing a
 * second import) and reading rows into lists. */
#include "config.h"

#include "store.h"
#include "store-internal.h"

#include "text.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "strlist.h"
#include "suggest.h"
#include "vec.h"

/* Refuse to remove set id while other sets (cut from it by split)
 * play its sound: removing it would take their sound with it. doing
 * says what the user may do instead. */
static int
refuse_sound_users(struct store *st, int64_t id, const char *doing,
    struct averr *err)
{
	sqlite3_stmt *stmt;
	int rc = 0, step;

	if (store_prepare(st, &stmt, "SELECT h.name, u.name, (SELECT count(*) "
	    "FROM featureset c WHERE c.sound_set_id = h.id AND c.id != h.id) "
	    "FROM featureset h JOIN featureset u ON u.sound_set_id = h.id "
	    "AND u.id != h.id WHERE h.id = ?1 ORDER BY u.id LIMIT 1",
	    err) != 0)
		return -1;
	sqlite3_bind_int64(stmt, 1, id);
	step = sqlite3_step(stmt);
	if (step == SQLITE_ROW) {
		long long more = sqlite3_column_int64(stmt, 2) - 1;
		char others[48] = "";

		if (more > 0)
			snprintf(others, sizeof others, " and %lld other "
			    "set%s", more, more == 1 ? "" : "s");
		rc = averr_set(err, "set '%s' holds the sound that set '%s'%s "
		    "cut from it play%s: %s",
		    (const char *)sqlite3_column_text(stmt, 0),
		    (const char *)sqlite3_column_text(stmt, 1), others,
		    more > 0 ? "" : "s", doing);
	} else if (step != SQLITE_DONE) {
		rc = store_fail(st, err, "cannot read the sets");
	}
	sqlite3_finalize(stmt);
	return rc;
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
	int rc;

	if (name_check(name, strcmp(table, "face") == 0 ? "face name" :
	    "set name", err) != 0)
		return -1;
	snprintf(sql, sizeof sql, "SELECT id, sha256 FROM %s WHERE name = ?",
	    table);
	if (store_prepare(st, &stmt, sql, err) != 0)
		return -1;
	store_bind_text(stmt, 1, name);
	rc = sqlite3_step(stmt);
	if (rc == SQLITE_ROW) {
		id = sqlite3_column_int64(stmt, 0);
		if (store_column_dup(stmt, 1, &old_sha) != 0) {
			sqlite3_finalize(stmt);
			return averr_set(err, "out of memory");
		}
	} else if (rc != SQLITE_DONE) {
		store_fail(st, err, "cannot look for the name");
	}
	sqlite3_finalize(stmt);
	if (rc != SQLITE_ROW && rc != SQLITE_DONE)
		return -1;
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
	if (strcmp(table, "featureset") == 0 && refuse_sound_users(st, id,
	    "delete what is cut from it first, or choose another name",
	    err) != 0)
		return -1;
	snprintf(sql, sizeof sql, "DELETE FROM %s WHERE id = ?", table);
	if (store_prepare(st, &stmt, sql, err) != 0)
		return -1;
	sqlite3_bind_int64(stmt, 1, id);
	return store_step_done(st, stmt, "cannot replace", err);
}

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
	/* a path names the newest export written there, the one whose
	 * files it holds; those it replaced keep only their export-N */
	{ STORE_EXPORT, "export", "SELECT id FROM export WHERE "
	  "('export-' || id) = ? OR path = ?1 ORDER BY ('export-' || id) = ?1 "
	  "DESC, id DESC LIMIT 1",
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
store_each(struct store *st, sqlite3_stmt *stmt, const char *what,
    int (*row)(sqlite3_stmt *stmt, void *arg, struct averr *err), void *arg,
    struct averr *err)
{
	int rc;

	while ((rc = sqlite3_step(stmt)) == SQLITE_ROW) {
		if (row(stmt, arg, err) != 0) {
			sqlite3_finalize(stmt);
			return -1;
		}
	}
	/* A busy or damaged store ends the steps early with an error,
	 * never with a shorter list. */
	if (rc != SQLITE_DONE) {
		store_fail(st, err, what);
		sqlite3_finalize(stmt);
		return -1;
	}
	sqlite3_finalize(stmt);
	return 0;
}

/* The array store_rows fills, as store_each's argument. */
struct rows_into {
	char *rows;
	size_t n, cap, elem;
	int (*read)(sqlite3_stmt *stmt, void *row);
};

/* One more row at the end of the array (a store_each row function). */
static int
add_row(sqlite3_stmt *stmt, void *arg, struct averr *err)
{
	struct rows_into *r = arg;
	char *row;

	if (vec_grow(&r->rows, &r->cap, r->n + 1, r->elem, 16) != 0)
		return averr_set(err, "out of memory");
	row = r->rows + r->n * r->elem;
	memset(row, 0, r->elem);
	/* counted before it is read, so that a half-read row is freed */
	r->n++;
	if (r->read(stmt, row) != 0)
		return averr_set(err, "out of memory");
	return 0;
}

int
store_rows(struct store *st, sqlite3_stmt *stmt, void *list, size_t *n,
    size_t elem, int (*read)(sqlite3_stmt *stmt, void *row),
    struct averr *err)
{
	struct rows_into r = { NULL, 0, 0, elem, read };
	int rc;

	rc = store_each(st, stmt, "cannot read a list", add_row, &r, err);
	memcpy(list, &r.rows, sizeof r.rows);
	*n = r.n;
	return rc;
}

int
store_list(struct store *st, const char *sql, void *list, size_t *n,
    size_t elem, int (*read)(sqlite3_stmt *stmt, void *row),
    void (*free_row)(void *row), struct averr *err)
{
	sqlite3_stmt *stmt;
	char *rows = NULL;

	memcpy(list, &rows, sizeof rows);
	*n = 0;
	if (store_prepare(st, &stmt, sql, err) != 0)
		return -1;
	if (store_rows(st, stmt, list, n, elem, read, err) == 0)
		return 0;
	memcpy(&rows, list, sizeof rows);
	store_rows_free(rows, *n, elem, free_row);
	rows = NULL;
	memcpy(list, &rows, sizeof rows);
	*n = 0;
	return -1;
}

/* One more string, the row's first column (a store_each row function). */
static int
add_string(sqlite3_stmt *stmt, void *arg, struct averr *err)
{
	if (strlist_add(arg, (const char *)sqlite3_column_text(stmt, 0)) != 0)
		return averr_set(err, "out of memory");
	return 0;
}

int
store_strings(struct store *st, const char *sql, struct strlist *out,
    struct averr *err)
{
	sqlite3_stmt *stmt;

	if (store_prepare(st, &stmt, sql, err) != 0)
		return -1;
	if (store_each(st, stmt, "cannot read a list", add_string, out,
	    err) == 0)
		return 0;
	strlist_clear(out);
	return -1;
}

void
store_rows_free(void *rows, size_t n, size_t elem, void (*free_row)(void *row))
{
	for (size_t k = 0; rows != NULL && k < n; k++)
		free_row((char *)rows + k * elem);
	free(rows);
}

/* Offer the row's name as a suggestion (a store_each row function). */
static int
offer_name(sqlite3_stmt *stmt, void *arg, struct averr *err)
{
	const unsigned char *t = sqlite3_column_text(stmt, 0);

	(void)err;
	if (t != NULL)
		suggest_offer(arg, (const char *)t);
	return 0;
}

int
store_no_such(struct store *st, const char *what, const char *sql,
    const char *name, struct averr *err)
{
	sqlite3_stmt *stmt;
	struct suggest s;

	suggest_init(&s, name);
	if (store_prepare(st, &stmt, sql, err) != 0 ||
	    store_each(st, stmt, "cannot read the names", offer_name, &s,
	    err) != 0)
		return -1;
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
	if (!found && only >= 0)
		return averr_set(err, "no %s named '%s'", kinds[only].word,
		    bare);
	if (!found)
		return store_no_such(st, "set, face, run, evaluation or export",
		    "SELECT name FROM featureset UNION ALL SELECT name FROM "
		    "face UNION ALL SELECT name FROM run", name, err);
	return 0;
}

/* A run that is training is not deleted under its trainer's feet. */
static int
refuse_running(struct store *st, int64_t id, struct averr *err)
{
	sqlite3_stmt *stmt;
	int rc = 0, step;

	if (store_prepare(st, &stmt, "SELECT name, pid, coalesce(host, '?') "
	    "FROM run WHERE id = ? AND status = 'running'", err) != 0)
		return -1;
	sqlite3_bind_int64(stmt, 1, id);
	step = sqlite3_step(stmt);
	if (step == SQLITE_ROW)
		rc = averr_set(err, "run '%s' is training (pid %lld on %s): "
		    "stop it first, or use delete --force, which stops it "
		    "when it trains on this host",
		    (const char *)sqlite3_column_text(stmt, 0),
		    (long long)sqlite3_column_int64(stmt, 1),
		    (const char *)sqlite3_column_text(stmt, 2));
	else if (step != SQLITE_DONE)
		rc = store_fail(st, err, "cannot read the run");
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
	if (kind == STORE_SET && refuse_sound_users(st, id, "delete what "
	    "is cut from it too (in the same delete) or first", err) != 0)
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
