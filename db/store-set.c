/* store-set.c: feature sets in the store. */
#include "config.h"

#include "store-set.h"
#include "store-internal.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>

/* Store a matrix in the blob table and bind its id (NULL for an empty
 * matrix). */
static int
bind_matrix(struct store *st, sqlite3_stmt *stmt, int idx,
    const struct matrix *m, struct averr *err)
{
	size_t n = matrix_blob_size(m);
	unsigned char *blob;
	int64_t id;
	int rc;

	if (n == 0)
		return sqlite3_bind_null(stmt, idx) == SQLITE_OK ? 0 :
		    store_fail(st, err, "cannot store the set");
	blob = malloc(n);
	if (blob == NULL)
		return averr_set(err, "out of memory");
	matrix_to_blob(m, blob);
	rc = store_blob_put(st, blob, n, &id, err);
	free(blob);
	if (rc != 0)
		return -1;
	sqlite3_bind_int64(stmt, idx, id);
	return 0;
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
	    "audio_rows, audio_cols, audio_blob, visual_rows, visual_cols, "
	    "visual_blob, "
	    "fps, silence_t1, silence_t2, speech_frames, source, sha256, "
	    "parent_id, provenance) VALUES (?1, ?2, ?2, ?3, ?4, ?5, ?6, ?7, "
	    "?8, ?9, ?10, ?11, ?12, ?13, ?14, ?15)", err) != 0)
		return -1;
	store_bind_text(stmt, 1, fs->name);
	sqlite3_bind_int64(stmt, 2, (sqlite3_int64)fs->audio.rows);
	sqlite3_bind_int64(stmt, 3, (sqlite3_int64)fs->audio.cols);
	sqlite3_bind_int64(stmt, 5, (sqlite3_int64)fs->visual.rows);
	sqlite3_bind_int64(stmt, 6, (sqlite3_int64)fs->visual.cols);
	if (bind_matrix(st, stmt, 4, &fs->audio, err) != 0 ||
	    bind_matrix(st, stmt, 7, &fs->visual, err) != 0) {
		sqlite3_finalize(stmt);
		return -1;
	}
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
	return store_set_put_segments(st, fs->id, fs->segs, fs->nsegs, err);
}

static int
load_matrix(struct store *st, sqlite3_stmt *stmt, int rows_col, int cols_col,
    int blob_col, struct matrix *m, const char *what, const char *name,
    struct averr *err)
{
	size_t rows = (size_t)sqlite3_column_int64(stmt, rows_col);
	size_t cols = (size_t)sqlite3_column_int64(stmt, cols_col);
	struct store_blob b;
	char label[160];
	int rc;

	if (sqlite3_column_type(stmt, blob_col) == SQLITE_NULL) {
		if (rows * cols == 0)
			return matrix_init(m, 0, 0, err);
		return averr_set(err, "%s: %s: the %s matrix is missing",
		    st->path, name, what);
	}
	snprintf(label, sizeof label, "set '%s': the %s matrix", name, what);
	if (store_blob_open(st, sqlite3_column_int64(stmt, blob_col), label,
	    &b, err) != 0)
		return -1;
	rc = matrix_from_blob(m, rows, cols, b.data, b.n, err);
	store_blob_close(&b);
	if (rc != 0) {
		averr_prefix(err, what);
		return averr_prefix(err, name);
	}
	return 0;
}

/* Fill the struct segment row from a row of a set's segments. */
static void
read_segment(sqlite3_stmt *stmt, void *row)
{
	struct segment *g = row;
	const unsigned char *label = sqlite3_column_text(stmt, 2);

	memset(g, 0, sizeof *g);
	g->first = sqlite3_column_int(stmt, 0);
	g->last = sqlite3_column_int(stmt, 1);
	if (label != NULL)
		snprintf(g->label, SEGMENT_LABEL_MAX, "%s",
		    (const char *)label);
}

static int
load_segments(struct store *st, struct featureset *fs, struct averr *err)
{
	sqlite3_stmt *stmt;
	size_t n;
	int rc;

	if (store_prepare(st, &stmt, "SELECT first_frame, last_frame, label "
	    "FROM segment WHERE set_id = ? ORDER BY idx", err) != 0)
		return -1;
	sqlite3_bind_int64(stmt, 1, fs->id);
	free(fs->segs);
	fs->segs = NULL;
	rc = store_rows(stmt, &fs->segs, &n, sizeof *fs->segs, read_segment,
	    err);
	fs->nsegs = (int)n;
	return rc;
}

#define SET_COLUMNS "s.id, s.name, s.audio_rows, s.audio_cols, " \
	"s.audio_blob, s.visual_rows, s.visual_cols, s.visual_blob, s.fps, s.silence_t1, " \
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
	if (load_matrix(st, stmt, 2, 3, 4, &fs->audio, "audio", fs->name != NULL
	    ? fs->name : key, err) != 0 ||
	    load_matrix(st, stmt, 5, 6, 7, &fs->visual, "visual",
	    fs->name != NULL ? fs->name : key, err) != 0) {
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
	if (load_segments(st, fs, err) != 0) {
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

/* Fill the struct set_summary row from a row of the list. */
static void
read_summary(sqlite3_stmt *stmt, void *row)
{
	struct set_summary *s = row;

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
}

/* Free what the struct set_summary row holds (a store_list row freer). */
static void
free_row(void *row)
{
	struct set_summary *s = row;

	free(s->name);
	free(s->source);
	free(s->parent);
}

int
store_set_list(struct store *st, struct set_summary **out, size_t *n,
    struct averr *err)
{
	return store_list(st, "SELECT s.id, s.name, s.frames, "
	    "s.audio_cols, s.visual_cols, s.speech_frames, s.fps, s.source, "
	    "s.created, (SELECT count(*) FROM segment g WHERE g.set_id = s.id),"
	    " (SELECT count(*) FROM segment g WHERE g.set_id = s.id AND "
	    "g.label IS NOT NULL), (SELECT p.name FROM featureset p WHERE "
	    "p.id = s.parent_id) FROM featureset s ORDER BY s.name", out, n,
	    sizeof **out, read_summary, free_row, err);
}

void
store_set_summaries_free(struct set_summary *list, size_t n)
{
	store_rows_free(list, n, sizeof *list, free_row);
}
