/* store-export.c: exports (rendered frame sequences and videos) in the
 * store. */
#include "config.h"

#include "store-export.h"
#include "store-internal.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

static void
bind_id(sqlite3_stmt *stmt, int idx, int64_t id)
{
	if (id > 0)
		sqlite3_bind_int64(stmt, idx, id);
	else
		sqlite3_bind_null(stmt, idx);
}

int
store_export_begin(struct store *st, struct export_record *e,
    struct averr *err)
{
	sqlite3_stmt *stmt;
	char host[256] = "";

	gethostname(host, sizeof host - 1);
	if (store_prepare(st, &stmt, "INSERT INTO export (run_id, set_id, "
	    "face_id, track, face_name, path, format, frames, width, height, "
	    "fps, status, pid, host) VALUES (?, ?, ?, ?, ?, ?, ?, 0, ?, ?, ?, "
	    "'running', ?, ?)", err) != 0)
		return -1;
	bind_id(stmt, 1, e->run_id);
	bind_id(stmt, 2, e->set_id);
	bind_id(stmt, 3, e->face_id);
	store_bind_text(stmt, 4, e->track);
	store_bind_text(stmt, 5, e->face_name);
	store_bind_text(stmt, 6, e->path);
	store_bind_text(stmt, 7, e->format);
	sqlite3_bind_int(stmt, 8, e->width);
	sqlite3_bind_int(stmt, 9, e->height);
	sqlite3_bind_double(stmt, 10, e->fps);
	sqlite3_bind_int64(stmt, 11, (int64_t)getpid());
	store_bind_text(stmt, 12, host);
	if (store_step_done(st, stmt, "cannot record the export", err) != 0)
		return -1;
	e->id = sqlite3_last_insert_rowid(st->db);
	return 0;
}

static int
export_end(struct store *st, int64_t id, const char *status, int64_t frames,
    struct averr *err)
{
	sqlite3_stmt *stmt;

	if (store_prepare(st, &stmt, "UPDATE export SET status = ?, frames = "
	    "?, finished = datetime('now') WHERE id = ?", err) != 0)
		return -1;
	store_bind_text(stmt, 1, status);
	sqlite3_bind_int64(stmt, 2, frames);
	sqlite3_bind_int64(stmt, 3, id);
	if (store_step_done(st, stmt, "cannot update the export", err) != 0)
		return -1;
	if (sqlite3_changes(st->db) != 1)
		return averr_set(err, "%s: export-%lld is gone", st->path,
		    (long long)id);
	return 0;
}

int
store_export_finish(struct store *st, int64_t id, int64_t frames, int width,
    int height, double fps, struct averr *err)
{
	sqlite3_stmt *stmt;

	if (export_end(st, id, "done", frames, err) != 0 ||
	    store_prepare(st, &stmt, "UPDATE export SET width = ?, height = ?, "
	    "fps = ? WHERE id = ?", err) != 0)
		return -1;
	sqlite3_bind_int(stmt, 1, width);
	sqlite3_bind_int(stmt, 2, height);
	sqlite3_bind_double(stmt, 3, fps);
	sqlite3_bind_int64(stmt, 4, id);
	return store_step_done(st, stmt, "cannot update the export", err);
}

int
store_export_set_source(struct store *st, int64_t id, int64_t set_id,
    struct averr *err)
{
	sqlite3_stmt *stmt;

	if (store_prepare(st, &stmt, "UPDATE export SET set_id = ? WHERE id = "
	    "?", err) != 0)
		return -1;
	bind_id(stmt, 1, set_id);
	sqlite3_bind_int64(stmt, 2, id);
	return store_step_done(st, stmt, "cannot update the export", err);
}

int
store_export_abandon(struct store *st, int64_t id, int64_t frames,
    struct averr *err)
{
	return export_end(st, id, "incomplete", frames, err);
}

int
store_export_forget(struct store *st, int64_t id, struct averr *err)
{
	sqlite3_stmt *stmt;

	if (store_prepare(st, &stmt, "DELETE FROM export WHERE id = ?",
	    err) != 0)
		return -1;
	sqlite3_bind_int64(stmt, 1, id);
	return store_step_done(st, stmt, "cannot forget the export", err);
}

#define EXPORT_COLUMNS "id, run_id, set_id, face_id, track, face_name, " \
	"path, format, frames, width, height, fps, status, pid, host, " \
	"created, finished"

/* The columns of EXPORT_COLUMNS, in order. */
enum export_column {
	EXPORT_ID, EXPORT_RUN_ID, EXPORT_SET_ID, EXPORT_FACE_ID, EXPORT_TRACK,
	EXPORT_FACE_NAME, EXPORT_PATH, EXPORT_FORMAT, EXPORT_FRAMES,
	EXPORT_WIDTH, EXPORT_HEIGHT, EXPORT_FPS, EXPORT_STATUS, EXPORT_PID,
	EXPORT_HOST, EXPORT_CREATED, EXPORT_FINISHED
};

/* Fill the struct export_record row from a row of EXPORT_COLUMNS; -1
 * when out of memory. */
static int
read_row(sqlite3_stmt *stmt, void *row)
{
	struct export_record *e = row;
	const unsigned char *s;

	memset(e, 0, sizeof *e);
	e->id = sqlite3_column_int64(stmt, EXPORT_ID);
	e->run_id = sqlite3_column_int64(stmt, EXPORT_RUN_ID);
	e->set_id = sqlite3_column_int64(stmt, EXPORT_SET_ID);
	e->face_id = sqlite3_column_int64(stmt, EXPORT_FACE_ID);
	s = sqlite3_column_text(stmt, EXPORT_FORMAT);
	snprintf(e->format, sizeof e->format, "%s", s ? (const char *)s : "");
	e->frames = sqlite3_column_int64(stmt, EXPORT_FRAMES);
	e->width = sqlite3_column_int(stmt, EXPORT_WIDTH);
	e->height = sqlite3_column_int(stmt, EXPORT_HEIGHT);
	e->fps = sqlite3_column_double(stmt, EXPORT_FPS);
	s = sqlite3_column_text(stmt, EXPORT_STATUS);
	snprintf(e->status, sizeof e->status, "%s", s ? (const char *)s : "");
	e->pid = sqlite3_column_int64(stmt, EXPORT_PID);
	store_copy_created(stmt, EXPORT_CREATED, e->created);
	store_copy_created(stmt, EXPORT_FINISHED, e->finished);
	if (store_column_dup(stmt, EXPORT_TRACK, &e->track) != 0 ||
	    store_column_dup(stmt, EXPORT_FACE_NAME, &e->face_name) != 0 ||
	    store_column_dup(stmt, EXPORT_PATH, &e->path) != 0 ||
	    store_column_dup(stmt, EXPORT_HOST, &e->host) != 0)
		return -1;
	return 0;
}

int
store_export_get(struct store *st, int64_t id, struct export_record *e,
    struct averr *err)
{
	sqlite3_stmt *stmt;
	int rc;

	memset(e, 0, sizeof *e);
	if (store_prepare(st, &stmt, "SELECT " EXPORT_COLUMNS " FROM export "
	    "WHERE id = ?", err) != 0)
		return -1;
	sqlite3_bind_int64(stmt, 1, id);
	rc = sqlite3_step(stmt);
	if (rc == SQLITE_ROW && read_row(stmt, e) != 0) {
		sqlite3_finalize(stmt);
		store_export_free(e);
		return averr_set(err, "out of memory");
	}
	if (rc != SQLITE_ROW && rc != SQLITE_DONE)
		store_fail(st, err, "cannot read an export");
	sqlite3_finalize(stmt);
	if (rc == SQLITE_DONE)
		return averr_set(err, "no export-%lld", (long long)id);
	return rc == SQLITE_ROW ? 0 : -1;
}

/* Free what the struct export_record row holds (a store_list row freer). */
static void
free_row(void *row)
{
	store_export_free(row);
}

int
store_export_list(struct store *st, struct export_record **out, size_t *n,
    struct averr *err)
{
	return store_list(st, "SELECT " EXPORT_COLUMNS " FROM export ORDER "
	    "BY id DESC", out, n, sizeof **out, read_row, free_row, err);
}

void
store_export_free(struct export_record *e)
{
	free(e->track);
	free(e->face_name);
	free(e->path);
	free(e->host);
	memset(e, 0, sizeof *e);
}

void
store_export_list_free(struct export_record *list, size_t n)
{
	store_rows_free(list, n, sizeof *list, free_row);
}

/*
 * The exports of the folder ?1: its frames (the folder itself), the
 * files a render into it writes, and what lies in its subfolders; not a
 * video written as a file of its own in it (-o DIR/talk.mp4, format mp4
 * or y4m at a name other than the folder's video.mp4 or video.y4m),
 * which a render into the folder neither writes nor removes.
 */
#define IN_FOLDER \
	"(path = ?1 OR (substr(path, 1, length(?1) + 1) = ?1 || '/' AND " \
	"NOT (format IN ('mp4', 'y4m') AND " \
	"instr(substr(path, length(?1) + 2), '/') = 0 AND " \
	"substr(path, length(?1) + 2) <> 'video.' || format))) "

int
store_export_in_folder(struct store *st, const char *dir, int64_t *first,
    char *what, size_t n, struct averr *err)
{
	enum { FOLDER_ID, FOLDER_FORMAT, FOLDER_STATUS, FOLDER_FRAMES,
		FOLDER_COUNT };
	sqlite3_stmt *stmt;
	int count = 0, rc;

	*first = 0;
	if (n > 0)
		what[0] = '\0';
	/* the first export (by id) in the folder, and how many there are */
	if (store_prepare(st, &stmt, "SELECT id, format, status, frames, "
	    "count(*) OVER () FROM export WHERE status <> 'replaced' AND "
	    IN_FOLDER "ORDER BY id LIMIT 1", err) != 0)
		return -1;
	store_bind_text(stmt, 1, dir);
	rc = sqlite3_step(stmt);
	if (rc == SQLITE_ROW) {
		*first = sqlite3_column_int64(stmt, FOLDER_ID);
		snprintf(what, n, "%s, %s, %lld frames",
		    (const char *)sqlite3_column_text(stmt, FOLDER_FORMAT),
		    (const char *)sqlite3_column_text(stmt, FOLDER_STATUS),
		    (long long)sqlite3_column_int64(stmt, FOLDER_FRAMES));
		count = (int)sqlite3_column_int64(stmt, FOLDER_COUNT);
	}
	if (rc != SQLITE_ROW && rc != SQLITE_DONE)
		store_fail(st, err, "cannot read the exports");
	sqlite3_finalize(stmt);
	return rc == SQLITE_ROW || rc == SQLITE_DONE ? count : -1;
}

int
store_export_mark_replaced(struct store *st, const char *dir, int64_t by,
    struct averr *err)
{
	sqlite3_stmt *stmt;

	if (store_prepare(st, &stmt, "UPDATE export SET status = 'replaced', "
	    "replaced_by = ?2 WHERE id <> ?2 AND status <> 'replaced' AND "
	    IN_FOLDER, err) != 0)
		return -1;
	store_bind_text(stmt, 1, dir);
	sqlite3_bind_int64(stmt, 2, by);
	return store_step_done(st, stmt, "cannot mark the exports replaced",
	    err);
}

int
store_export_copy(struct store *st, const struct export_record *e,
    int *added, struct averr *err)
{
	sqlite3_stmt *stmt;
	int64_t have;

	*added = 0;
	if (store_prepare(st, &stmt, "SELECT count(*) FROM export WHERE path "
	    "= ? AND format = ? AND track = ? AND created = ?", err) != 0)
		return -1;
	store_bind_text(stmt, 1, e->path);
	store_bind_text(stmt, 2, e->format);
	store_bind_text(stmt, 3, e->track);
	store_bind_text(stmt, 4, e->created);
	have = sqlite3_step(stmt) == SQLITE_ROW ?
	    sqlite3_column_int64(stmt, 0) : -1;
	sqlite3_finalize(stmt);
	if (have < 0)
		return store_fail(st, err, "cannot read the exports");
	if (have > 0)
		return 0;
	if (store_prepare(st, &stmt, "INSERT INTO export (run_id, set_id, "
	    "face_id, track, face_name, path, format, frames, width, height, "
	    "fps, status, pid, host, created, finished) VALUES (?, ?, ?, ?, "
	    "?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, NULLIF(?, ''))", err) != 0)
		return -1;
	bind_id(stmt, 1, e->run_id);
	bind_id(stmt, 2, e->set_id);
	bind_id(stmt, 3, e->face_id);
	store_bind_text(stmt, 4, e->track);
	store_bind_text(stmt, 5, e->face_name);
	store_bind_text(stmt, 6, e->path);
	store_bind_text(stmt, 7, e->format);
	sqlite3_bind_int64(stmt, 8, e->frames);
	sqlite3_bind_int(stmt, 9, e->width);
	sqlite3_bind_int(stmt, 10, e->height);
	sqlite3_bind_double(stmt, 11, e->fps);
	/* a copy is nobody's work in progress */
	store_bind_text(stmt, 12, strcmp(e->status, "running") == 0 ?
	    "incomplete" : e->status);
	sqlite3_bind_int64(stmt, 13, e->pid);
	store_bind_text(stmt, 14, e->host);
	store_bind_text(stmt, 15, e->created);
	store_bind_text(stmt, 16, e->finished);
	if (store_step_done(st, stmt, "cannot record the export", err) != 0)
		return -1;
	*added = 1;
	return 0;
}
