/* store-set.c: feature sets in the store. */
#include "config.h"

#include "store-set.h"
#include "store-internal.h"
#include "store-track.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>

/* Bind a matrix as a BLOB (NULL for an empty matrix). */
static int
bind_matrix(sqlite3_stmt *stmt, int idx, const struct matrix *m)
{
	size_t n = matrix_blob_size(m);
	unsigned char *blob;

	if (n == 0)
		return sqlite3_bind_null(stmt, idx);
	blob = malloc(n);
	if (blob == NULL)
		return SQLITE_NOMEM;
	matrix_to_blob(m, blob);
	return sqlite3_bind_blob64(stmt, idx, blob, n, free);
}

int
store_set_put_segments(struct store *st, int64_t set_id,
    const struct segment *segs, int nsegs, struct averr *err)
{
	sqlite3_stmt *stmt;

	if (store_prepare(st, &stmt, "DELETE FROM segment WHERE set_id = ?",
	    err) != 0)
		return -1;
	sqlite3_bind_int64(stmt, 1, set_id);
	if (store_step_done(st, stmt, "cannot store segments", err) != 0)
		return -1;
	if (store_prepare(st, &stmt, "INSERT INTO segment (set_id, idx, "
	    "first_frame, last_frame, label) VALUES (?, ?, ?, ?, ?)",
	    err) != 0)
		return -1;
	for (int k = 0; k < nsegs; k++) {
		sqlite3_reset(stmt);
		sqlite3_bind_int64(stmt, 1, set_id);
		sqlite3_bind_int(stmt, 2, k);
		sqlite3_bind_int(stmt, 3, segs[k].first);
		sqlite3_bind_int(stmt, 4, segs[k].last);
		store_bind_text(stmt, 5, segs[k].label[0] != '\0' ?
		    segs[k].label : NULL);
		if (sqlite3_step(stmt) != SQLITE_DONE) {
			store_fail(st, err, "cannot store segments");
			sqlite3_finalize(stmt);
			return -1;
		}
	}
	sqlite3_finalize(stmt);
	return 0;
}

int
store_set_put(struct store *st, struct featureset *fs, int replace,
    struct averr *err)
{
	sqlite3_stmt *stmt;
	int64_t parent_id = 0;

	if (store_check_existing(st, "featureset", fs->name, fs->sha256, replace,
	    err) != 0)
		return -1;
	if (fs->parent != NULL && store_query_int(st, "SELECT id FROM "
	    "featureset WHERE name = ?", fs->parent, &parent_id, err) != 0)
		return -1;
	if (store_prepare(st, &stmt, "INSERT INTO featureset (name, frames, "
	    "audio_rows, audio_cols, audio, visual_rows, visual_cols, visual, "
	    "fps, silence_t1, silence_t2, speech_frames, source, sha256, "
	    "parent_id, provenance) VALUES (?1, ?2, ?2, ?3, ?4, ?5, ?6, ?7, "
	    "?8, ?9, ?10, ?11, ?12, ?13, ?14, ?15)", err) != 0)
		return -1;
	store_bind_text(stmt, 1, fs->name);
	sqlite3_bind_int64(stmt, 2, (sqlite3_int64)fs->audio.rows);
	sqlite3_bind_int64(stmt, 3, (sqlite3_int64)fs->audio.cols);
	bind_matrix(stmt, 4, &fs->audio);
	sqlite3_bind_int64(stmt, 5, (sqlite3_int64)fs->visual.rows);
	sqlite3_bind_int64(stmt, 6, (sqlite3_int64)fs->visual.cols);
	bind_matrix(stmt, 7, &fs->visual);
	sqlite3_bind_double(stmt, 8, fs->fps);
	if (fs->has_silence) {
		sqlite3_bind_double(stmt, 9, fs->silence[0]);
		sqlite3_bind_double(stmt, 10, fs->silence[1]);
	}
	sqlite3_bind_int64(stmt, 11,
	    (sqlite3_int64)featureset_speech_frames(fs));
	store_bind_text(stmt, 12, fs->source);
	store_bind_text(stmt, 13, fs->sha256[0] != '\0' ? fs->sha256 : NULL);
	if (parent_id != 0)
		sqlite3_bind_int64(stmt, 14, parent_id);
	store_bind_text(stmt, 15, fs->provenance);
	if (store_step_done(st, stmt, "cannot store the set", err) != 0)
		return -1;
	fs->id = sqlite3_last_insert_rowid(st->db);
	if (store_track_put(st, fs, err) != 0)
		return -1;
	return store_set_put_segments(st, fs->id, fs->segs, fs->nsegs, err);
}

static int
load_matrix(sqlite3_stmt *stmt, int rows_col, int cols_col, int blob_col,
    struct matrix *m, const char *what, const char *name, struct averr *err)
{
	size_t rows = (size_t)sqlite3_column_int64(stmt, rows_col);
	size_t cols = (size_t)sqlite3_column_int64(stmt, cols_col);
	const void *blob = sqlite3_column_blob(stmt, blob_col);
	size_t n = (size_t)sqlite3_column_bytes(stmt, blob_col);

	if (rows * cols == 0 && blob == NULL)
		return matrix_init(m, 0, 0, err);
	if (matrix_from_blob(m, rows, cols, blob, n, err) != 0) {
		averr_prefix(err, what);
		return averr_prefix(err, name);
	}
	return 0;
}

static int
load_segments(struct store *st, struct featureset *fs, struct averr *err)
{
	sqlite3_stmt *stmt;

	if (store_prepare(st, &stmt, "SELECT first_frame, last_frame, label "
	    "FROM segment WHERE set_id = ? ORDER BY idx", err) != 0)
		return -1;
	sqlite3_bind_int64(stmt, 1, fs->id);
	fs->nsegs = 0;
	while (sqlite3_step(stmt) == SQLITE_ROW) {
		struct segment *g = realloc(fs->segs,
		    (size_t)(fs->nsegs + 1) * sizeof *g);
		const unsigned char *label;

		if (g == NULL) {
			sqlite3_finalize(stmt);
			return averr_set(err, "out of memory");
		}
		fs->segs = g;
		memset(&g[fs->nsegs], 0, sizeof *g);
		g[fs->nsegs].first = sqlite3_column_int(stmt, 0);
		g[fs->nsegs].last = sqlite3_column_int(stmt, 1);
		label = sqlite3_column_text(stmt, 2);
		if (label != NULL)
			snprintf(g[fs->nsegs].label, SEGMENT_LABEL_MAX, "%s",
			    (const char *)label);
		fs->nsegs++;
	}
	sqlite3_finalize(stmt);
	return 0;
}

#define SET_COLUMNS "s.id, s.name, s.audio_rows, s.audio_cols, s.audio, " \
	"s.visual_rows, s.visual_cols, s.visual, s.fps, s.silence_t1, " \
	"s.silence_t2, s.source, s.sha256, p.name, s.provenance, s.created " \
	"FROM featureset s LEFT JOIN featureset p ON p.id = s.parent_id "

static int
load_set(struct store *st, sqlite3_stmt *stmt, const char *key,
    struct featureset *fs, struct averr *err)
{
	const unsigned char *sha;
	int rc = sqlite3_step(stmt);

	featureset_init(fs);
	if (rc != SQLITE_ROW) {
		sqlite3_finalize(stmt);
		if (rc == SQLITE_DONE)
			return store_no_such(st, "set", "SELECT name FROM "
			    "featureset", key, err);
		return store_fail(st, err, "cannot read a set");
	}
	fs->id = sqlite3_column_int64(stmt, 0);
	fs->name = store_column_strdup(stmt, 1);
	if (load_matrix(stmt, 2, 3, 4, &fs->audio, "audio", key, err) != 0 ||
	    load_matrix(stmt, 5, 6, 7, &fs->visual, "visual", key, err) != 0) {
		sqlite3_finalize(stmt);
		featureset_free(fs);
		return -1;
	}
	fs->fps = sqlite3_column_double(stmt, 8);
	fs->has_silence = sqlite3_column_type(stmt, 9) != SQLITE_NULL;
	fs->silence[0] = sqlite3_column_double(stmt, 9);
	fs->silence[1] = sqlite3_column_double(stmt, 10);
	fs->source = store_column_strdup(stmt, 11);
	sha = sqlite3_column_text(stmt, 12);
	snprintf(fs->sha256, sizeof fs->sha256, "%s",
	    sha != NULL ? (const char *)sha : "");
	fs->parent = store_column_strdup(stmt, 13);
	fs->provenance = store_column_strdup(stmt, 14);
	store_copy_created(stmt, 15, fs->created);
	sqlite3_finalize(stmt);
	if (load_segments(st, fs, err) != 0 ||
	    store_track_get(st, fs, err) != 0) {
		featureset_free(fs);
		return -1;
	}
	return 0;
}

int
store_set_get(struct store *st, const char *name, struct featureset *fs,
    struct averr *err)
{
	sqlite3_stmt *stmt;

	featureset_init(fs);
	if (store_prepare(st, &stmt, "SELECT " SET_COLUMNS
	    "WHERE s.name = ?", err) != 0)
		return -1;
	store_bind_text(stmt, 1, name);
	return load_set(st, stmt, name, fs, err);
}

int
store_set_get_id(struct store *st, int64_t id, struct featureset *fs,
    struct averr *err)
{
	sqlite3_stmt *stmt;
	char key[32];

	featureset_init(fs);
	snprintf(key, sizeof key, "set:%lld", (long long)id);
	if (store_prepare(st, &stmt, "SELECT " SET_COLUMNS "WHERE s.id = ?",
	    err) != 0)
		return -1;
	sqlite3_bind_int64(stmt, 1, id);
	return load_set(st, stmt, key, fs, err);
}

int
store_set_exists(struct store *st, const char *name, struct averr *err)
{
	int64_t n;

	if (store_query_int(st, "SELECT count(*) FROM featureset WHERE name = "
	    "?", name, &n, err) != 0)
		return -1;
	return n > 0;
}

int
store_set_list(struct store *st, struct set_summary **out, size_t *n,
    struct averr *err)
{
	sqlite3_stmt *stmt;
	struct set_summary *list = NULL;
	size_t count = 0;

	*out = NULL;
	*n = 0;
	if (store_prepare(st, &stmt, "SELECT s.id, s.name, s.frames, "
	    "s.audio_cols, s.visual_cols, s.speech_frames, s.fps, s.source, "
	    "s.created, (SELECT count(*) FROM segment g WHERE g.set_id = s.id),"
	    " (SELECT count(*) FROM segment g WHERE g.set_id = s.id AND "
	    "g.label IS NOT NULL), (SELECT p.name FROM featureset p WHERE "
	    "p.id = s.parent_id), (SELECT kind FROM visual_derivation d "
	    "WHERE d.set_id = s.id) FROM featureset s ORDER BY s.name",
	    err) != 0)
		return -1;
	while (sqlite3_step(stmt) == SQLITE_ROW) {
		struct set_summary *g = realloc(list, (count + 1) * sizeof *g);
		struct set_summary *s;

		if (g == NULL) {
			sqlite3_finalize(stmt);
			store_set_summaries_free(list, count);
			return averr_set(err, "out of memory");
		}
		list = g;
		s = &list[count++];
		memset(s, 0, sizeof *s);
		s->id = sqlite3_column_int64(stmt, 0);
		s->name = store_column_strdup(stmt, 1);
		s->frames = (size_t)sqlite3_column_int64(stmt, 2);
		s->audio_dims = (size_t)sqlite3_column_int64(stmt, 3);
		s->visual_dims = (size_t)sqlite3_column_int64(stmt, 4);
		s->speech_frames = (size_t)sqlite3_column_int64(stmt, 5);
		s->fps = sqlite3_column_double(stmt, 6);
		s->source = store_column_strdup(stmt, 7);
		store_copy_created(stmt, 8, s->created);
		s->utterances = sqlite3_column_int(stmt, 9);
		s->labelled = sqlite3_column_int(stmt, 10);
		s->parent = store_column_strdup(stmt, 11);
		s->track_kind = store_column_strdup(stmt, 12);
	}
	sqlite3_finalize(stmt);
	*out = list;
	*n = count;
	return 0;
}

void
store_set_summaries_free(struct set_summary *list, size_t n)
{
	for (size_t k = 0; k < n; k++) {
		free(list[k].name);
		free(list[k].source);
		free(list[k].parent);
		free(list[k].track_kind);
	}
	free(list);
}
