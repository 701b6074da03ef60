/* store-set.c: feature sets in the store. */
#include "config.h"

#include "store-set.h"
#include "store-internal.h"
#include "store-track.h"
#include "fileio.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "vec.h"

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

/* Bind a small per-frame matrix (the energies) in the row itself, as
 * little-endian doubles; NULL when empty. */
static int
bind_inline_matrix(sqlite3_stmt *stmt, int idx, const struct matrix *m,
    struct averr *err)
{
	size_t n = matrix_blob_size(m);
	unsigned char *blob;

	if (n == 0)
		return sqlite3_bind_null(stmt, idx) == SQLITE_OK ? 0 :
		    averr_set(err, "cannot store the set");
	blob = malloc(n);
	if (blob == NULL)
		return averr_set(err, "out of memory");
	matrix_to_blob(m, blob);
	if (sqlite3_bind_blob64(stmt, idx, blob, n, free) != SQLITE_OK)
		return averr_set(err, "cannot store the set");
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

/* What an evaluation of a set measured, as one text: the shapes and
 * bytes of its matrices and its front end. */
#define FRAMES_KEY_SQL "SELECT f.audio_rows || ' ' || f.audio_cols || ' ' " \
	"|| a.sha256 || ' ' || f.visual_rows || ' ' || f.visual_cols || ' ' " \
	"|| coalesce(v.sha256, '-') || ' ' || coalesce(f.frontend, '-') " \
	"FROM featureset f JOIN blob a ON a.id = f.audio_blob LEFT JOIN " \
	"blob v ON v.id = f.visual_blob WHERE f.id = ?"

/* The frames key of set id into *key (malloc'd; NULL when there is no
 * such set). */
static int
frames_key(struct store *st, int64_t id, char **key, struct averr *err)
{
	sqlite3_stmt *stmt;
	int rc;

	*key = NULL;
	if (store_prepare(st, &stmt, FRAMES_KEY_SQL, err) != 0)
		return -1;
	sqlite3_bind_int64(stmt, 1, id);
	rc = sqlite3_step(stmt);
	if (rc == SQLITE_ROW && store_column_dup(stmt, 0, key) != 0) {
		sqlite3_finalize(stmt);
		return averr_set(err, "out of memory");
	}
	sqlite3_finalize(stmt);
	if (rc != SQLITE_ROW && rc != SQLITE_DONE)
		return store_fail(st, err, "cannot read the set");
	return 0;
}

/* Before the set of name is replaced: its evaluations held apart (in
 * the temporary table replaced_eval, their set unlinked) so that its
 * deletion does not take them; *key (malloc'd) is its frames key, NULL
 * when there is no such set. */
static int
hold_evals(struct store *st, const char *name, char **key, struct averr *err)
{
	sqlite3_stmt *stmt;
	int64_t id;
	int rc;

	*key = NULL;
	if (store_query_int(st, "SELECT id FROM featureset WHERE name = ?",
	    name, &id, err) != 0)
		return -1;
	if (id == 0)
		return 0;
	if (frames_key(st, id, key, err) != 0 || store_exec(st, "CREATE TEMP "
	    "TABLE IF NOT EXISTS replaced_eval (id INTEGER PRIMARY KEY); "
	    "DELETE FROM replaced_eval", "cannot replace the set", err) != 0)
		return -1;
	if (store_prepare(st, &stmt, "INSERT INTO replaced_eval SELECT id FROM "
	    "evaluation WHERE set_id = ?1", err) != 0)
		return -1;
	sqlite3_bind_int64(stmt, 1, id);
	if (store_step_done(st, stmt, "cannot replace the set", err) != 0 ||
	    store_prepare(st, &stmt, "UPDATE evaluation SET set_id = NULL "
	    "WHERE set_id = ?1", err) != 0)
		return -1;
	sqlite3_bind_int64(stmt, 1, id);
	rc = store_step_done(st, stmt, "cannot replace the set", err);
	return rc;
}

/* After the replacement fs is stored: the evaluations held apart are
 * its own again when it holds the same frames as the set it replaced
 * (old_key), and go as the old set's did otherwise. */
static int
settle_evals(struct store *st, const struct featureset *fs,
    const char *old_key, struct averr *err)
{
	sqlite3_stmt *stmt;
	char *key;
	int same;

	if (frames_key(st, fs->id, &key, err) != 0)
		return -1;
	same = key != NULL && strcmp(key, old_key) == 0;
	free(key);
	if (store_prepare(st, &stmt, same ? "UPDATE evaluation SET set_id = ?1 "
	    "WHERE id IN (SELECT id FROM replaced_eval)" : "DELETE FROM "
	    "evaluation WHERE id IN (SELECT id FROM replaced_eval)",
	    err) != 0)
		return -1;
	if (same)
		sqlite3_bind_int64(stmt, 1, fs->id);
	if (store_step_done(st, stmt, "cannot replace the set", err) != 0)
		return -1;
	return store_exec(st, "DELETE FROM replaced_eval", "cannot replace "
	    "the set", err);
}

static int
set_put(struct store *st, struct featureset *fs, int replace,
    struct averr *err);

int
store_set_put(struct store *st, struct featureset *fs, int replace,
    struct averr *err)
{
	char *old_key = NULL;
	int rc;

	if (replace && hold_evals(st, fs->name, &old_key, err) != 0)
		return -1;
	rc = set_put(st, fs, replace, err);
	if (rc == 0 && old_key != NULL)
		rc = settle_evals(st, fs, old_key, err);
	free(old_key);
	return rc;
}

/* store_set_put, without the evaluations of the set it replaces. */
static int
set_put(struct store *st, struct featureset *fs, int replace,
    struct averr *err)
{
	sqlite3_stmt *stmt;
	int64_t parent_id = 0;

	if (fs->energy.rows != 0 && fs->energy.rows != fs->audio.rows)
		return averr_set(err, "%s: %zu energies for %zu frames",
		    fs->name, fs->energy.rows, fs->audio.rows);
	if (store_check_existing(st, "featureset", fs->name, fs->sha256, replace,
	    err) != 0)
		return -1;
	if (fs->parent != NULL && store_query_int(st, "SELECT id FROM "
	    "featureset WHERE name = ?", fs->parent, &parent_id, err) != 0)
		return -1;
	char fe[FRONTEND_TEXT_MAX];

	if (store_prepare(st, &stmt, "INSERT INTO featureset (name, frames, "
	    "audio_rows, audio_cols, audio_blob, visual_rows, visual_cols, "
	    "visual_blob, "
	    "fps, silence_t1, silence_t2, speech_frames, source, sha256, "
	    "parent_id, provenance, frontend, energy, sound_set_id, "
	    "sound_frame, energy_sha256) VALUES (?1, ?2, ?2, ?3, ?4, ?5, ?6, "
	    "?7, ?8, ?9, ?10, ?11, ?12, ?13, ?14, ?15, ?16, ?17, ?18, ?19, "
	    "avanim_sha256(?17))",
	    err) != 0)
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
	if (fs->fe.dims > 0)
		store_bind_text(stmt, 16, frontend_text(&fs->fe, fe));
	if (bind_inline_matrix(stmt, 17, &fs->energy, err) != 0) {
		sqlite3_finalize(stmt);
		return -1;
	}
	if (fs->sound_set != 0)
		sqlite3_bind_int64(stmt, 18, fs->sound_set);
	sqlite3_bind_int64(stmt, 19, fs->sound_frame);
	if (store_step_done(st, stmt, "cannot store the set", err) != 0)
		return -1;
	fs->id = sqlite3_last_insert_rowid(st->db);
	if (store_track_put(st, fs, err) != 0)
		return -1;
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

/* A set's segments, and their columns in order. */
#define SEGMENTS_SQL "SELECT first_frame, last_frame, label FROM segment " \
	"WHERE set_id = ? ORDER BY idx"
enum segment_column { SEGMENT_FIRST, SEGMENT_LAST, SEGMENT_LABEL };

/* Fill the struct segment row from a row of a set's segments. */
static int
read_segment(sqlite3_stmt *stmt, void *row)
{
	struct segment *g = row;
	const unsigned char *label = sqlite3_column_text(stmt, SEGMENT_LABEL);

	g->first = sqlite3_column_int(stmt, SEGMENT_FIRST);
	g->last = sqlite3_column_int(stmt, SEGMENT_LAST);
	if (label != NULL)
		snprintf(g->label, SEGMENT_LABEL_MAX, "%s",
		    (const char *)label);
	return 0;
}

static int
load_segments(struct store *st, struct featureset *fs, struct averr *err)
{
	sqlite3_stmt *stmt;
	size_t n;
	int rc;

	if (store_prepare(st, &stmt, SEGMENTS_SQL, err) != 0)
		return -1;
	sqlite3_bind_int64(stmt, 1, fs->id);
	free(fs->segs);
	fs->segs = NULL;
	rc = store_rows(st, stmt, &fs->segs, &n, sizeof *fs->segs,
	    read_segment, err);
	fs->nsegs = (int)n;
	return rc;
}

#define SET_COLUMNS "s.id, s.name, s.audio_rows, s.audio_cols, " \
	"s.audio_blob, s.visual_rows, s.visual_cols, s.visual_blob, s.fps, " \
	"s.silence_t1, s.silence_t2, s.source, s.sha256, p.name, " \
	"s.provenance, s.created, s.frontend, s.energy, s.sound_set_id, " \
	"s.sound_frame, s.speech_frames, s.energy_sha256 " \
	"FROM featureset s LEFT JOIN featureset p ON p.id = s.parent_id "

/* The columns of SET_COLUMNS, in order. */
enum set_column {
	SET_ID, SET_NAME, SET_AUDIO_ROWS, SET_AUDIO_COLS, SET_AUDIO_BLOB,
	SET_VISUAL_ROWS, SET_VISUAL_COLS, SET_VISUAL_BLOB, SET_FPS,
	SET_SILENCE_T1, SET_SILENCE_T2, SET_SOURCE, SET_SHA256, SET_PARENT,
	SET_PROVENANCE, SET_CREATED, SET_FRONTEND, SET_ENERGY, SET_SOUND_SET_ID,
	SET_SOUND_FRAME, SET_SPEECH_FRAMES, SET_ENERGY_SHA256
};

/* Whether the energies' n bytes at blob, of the row at stmt, differ
 * from the SHA-256 stored beside them. */
static int
energy_damaged(sqlite3_stmt *stmt, const void *blob, size_t n)
{
	const unsigned char *want = sqlite3_column_text(stmt,
	    SET_ENERGY_SHA256);
	char got[65];

	if (want == NULL)
		return 1;
	sha256_hex(blob, n, got);
	return strcmp(got, (const char *)want) != 0;
}

/* The front end, the energies and the sound of the row at stmt of the
 * set named name. */
static int
load_extras(struct store *st, sqlite3_stmt *stmt, const char *name,
    struct featureset *fs, struct averr *err)
{
	const unsigned char *fe = sqlite3_column_text(stmt, SET_FRONTEND);
	const void *blob = sqlite3_column_blob(stmt, SET_ENERGY);
	size_t n = (size_t)sqlite3_column_bytes(stmt, SET_ENERGY);

	if (fe != NULL && frontend_parse((const char *)fe, name, &fs->fe,
	    err) != 0)
		return -1;
	if (fe == NULL)
		frontend_external(&fs->fe, sqlite3_column_int(stmt,
		    SET_AUDIO_COLS));
	if (blob != NULL && energy_damaged(stmt, blob, n))
		return averr_set(err, "%s: set '%s': its energies are damaged "
		    "(their bytes do not match the SHA-256 stored beside them)",
		    st->path, name);
	if (blob != NULL && matrix_from_blob(&fs->energy,
	    (size_t)sqlite3_column_int64(stmt, SET_AUDIO_ROWS), 1, blob, n,
	    err) != 0)
		return averr_prefix(err, name);
	fs->sound_set = sqlite3_column_int64(stmt, SET_SOUND_SET_ID);
	fs->sound_frame = sqlite3_column_int64(stmt, SET_SOUND_FRAME);
	return 0;
}

/* The shapes of the row at stmt, whose matrices are not read. */
static void
load_shape(sqlite3_stmt *stmt, struct set_shape *shape)
{
	shape->frames = (size_t)sqlite3_column_int64(stmt, SET_AUDIO_ROWS);
	shape->audio_cols = (size_t)sqlite3_column_int64(stmt, SET_AUDIO_COLS);
	shape->visual_rows = (size_t)sqlite3_column_int64(stmt,
	    SET_VISUAL_ROWS);
	shape->visual_cols = (size_t)sqlite3_column_int64(stmt,
	    SET_VISUAL_COLS);
	shape->speech_frames = (size_t)sqlite3_column_int64(stmt,
	    SET_SPEECH_FRAMES);
}

/* The set at stmt into fs: whole, or with shape not NULL all but its
 * audio and visual matrices (their shapes go to shape). */
static int
load_set(struct store *st, sqlite3_stmt *stmt, const char *key,
    struct featureset *fs, struct set_shape *shape, struct averr *err)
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
	fs->id = sqlite3_column_int64(stmt, SET_ID);
	if (store_column_dup(stmt, SET_NAME, &fs->name) != 0 ||
	    store_column_dup(stmt, SET_SOURCE, &fs->source) != 0 ||
	    store_column_dup(stmt, SET_PARENT, &fs->parent) != 0 ||
	    store_column_dup(stmt, SET_PROVENANCE, &fs->provenance) != 0) {
		sqlite3_finalize(stmt);
		featureset_free(fs);
		return averr_set(err, "out of memory");
	}
	if (shape != NULL)
		load_shape(stmt, shape);
	else if (load_matrix(st, stmt, SET_AUDIO_ROWS, SET_AUDIO_COLS,
	    SET_AUDIO_BLOB, &fs->audio, "audio", fs->name != NULL ? fs->name :
	    key, err) != 0 ||
	    load_matrix(st, stmt, SET_VISUAL_ROWS, SET_VISUAL_COLS,
	    SET_VISUAL_BLOB, &fs->visual, "visual", fs->name != NULL ?
	    fs->name : key, err) != 0) {
		sqlite3_finalize(stmt);
		featureset_free(fs);
		return -1;
	}
	fs->fps = sqlite3_column_double(stmt, SET_FPS);
	fs->has_silence = sqlite3_column_type(stmt, SET_SILENCE_T1) !=
	    SQLITE_NULL;
	fs->silence[0] = sqlite3_column_double(stmt, SET_SILENCE_T1);
	fs->silence[1] = sqlite3_column_double(stmt, SET_SILENCE_T2);
	sha = sqlite3_column_text(stmt, SET_SHA256);
	snprintf(fs->sha256, sizeof fs->sha256, "%s",
	    sha != NULL ? (const char *)sha : "");
	store_copy_created(stmt, SET_CREATED, fs->created);
	if (load_extras(st, stmt, fs->name != NULL ? fs->name : key, fs,
	    err) != 0) {
		sqlite3_finalize(stmt);
		featureset_free(fs);
		return -1;
	}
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
	return load_set(st, stmt, name, fs, NULL, err);
}

/* The set of that id, whole or (shape not NULL) without its matrices. */
static int
get_by_id(struct store *st, int64_t id, struct featureset *fs,
    struct set_shape *shape, struct averr *err)
{
	sqlite3_stmt *stmt;
	char key[32];

	featureset_init(fs);
	snprintf(key, sizeof key, "set:%lld", (long long)id);
	if (store_prepare(st, &stmt, "SELECT " SET_COLUMNS "WHERE s.id = ?",
	    err) != 0)
		return -1;
	sqlite3_bind_int64(stmt, 1, id);
	return load_set(st, stmt, key, fs, shape, err);
}

int
store_set_get_id(struct store *st, int64_t id, struct featureset *fs,
    struct averr *err)
{
	return get_by_id(st, id, fs, NULL, err);
}

int
store_set_get_id_head(struct store *st, int64_t id, struct featureset *fs,
    struct set_shape *shape, struct averr *err)
{
	memset(shape, 0, sizeof *shape);
	return get_by_id(st, id, fs, shape, err);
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

/* The set list's query, and its columns in order. */
#define SET_LIST_SQL "SELECT s.id, s.name, s.frames, s.audio_cols, " \
	"s.visual_cols, s.speech_frames, s.fps, s.source, s.created, " \
	"(SELECT count(*) FROM segment g WHERE g.set_id = s.id), " \
	"(SELECT count(*) FROM segment g WHERE g.set_id = s.id AND " \
	"g.label IS NOT NULL), (SELECT p.name FROM featureset p WHERE " \
	"p.id = s.parent_id), (SELECT kind FROM visual_derivation d " \
	"WHERE d.set_id = s.id) FROM featureset s ORDER BY s.name"
enum set_list_column {
	SET_LIST_ID, SET_LIST_NAME, SET_LIST_FRAMES, SET_LIST_AUDIO_DIMS,
	SET_LIST_VISUAL_DIMS, SET_LIST_SPEECH_FRAMES, SET_LIST_FPS,
	SET_LIST_SOURCE, SET_LIST_CREATED, SET_LIST_UTTERANCES,
	SET_LIST_LABELLED, SET_LIST_PARENT, SET_LIST_TRACK_KIND
};

/* Fill the struct set_summary row from a row of the list; -1 when out
 * of memory. */
static int
read_summary(sqlite3_stmt *stmt, void *row)
{
	struct set_summary *s = row;

	s->id = sqlite3_column_int64(stmt, SET_LIST_ID);
	s->frames = (size_t)sqlite3_column_int64(stmt, SET_LIST_FRAMES);
	s->audio_dims = (size_t)sqlite3_column_int64(stmt,
	    SET_LIST_AUDIO_DIMS);
	s->visual_dims = (size_t)sqlite3_column_int64(stmt,
	    SET_LIST_VISUAL_DIMS);
	s->speech_frames = (size_t)sqlite3_column_int64(stmt,
	    SET_LIST_SPEECH_FRAMES);
	s->fps = sqlite3_column_double(stmt, SET_LIST_FPS);
	store_copy_created(stmt, SET_LIST_CREATED, s->created);
	s->utterances = sqlite3_column_int(stmt, SET_LIST_UTTERANCES);
	s->labelled = sqlite3_column_int(stmt, SET_LIST_LABELLED);
	if (store_column_dup(stmt, SET_LIST_NAME, &s->name) != 0 ||
	    store_column_dup(stmt, SET_LIST_SOURCE, &s->source) != 0 ||
	    store_column_dup(stmt, SET_LIST_PARENT, &s->parent) != 0 ||
	    store_column_dup(stmt, SET_LIST_TRACK_KIND, &s->track_kind) != 0)
		return -1;
	return 0;
}

/* Free what the struct set_summary row holds (a store_list row freer). */
static void
free_row(void *row)
{
	struct set_summary *s = row;

	free(s->name);
	free(s->source);
	free(s->parent);
	free(s->track_kind);
}

int
store_set_list(struct store *st, struct set_summary **out, size_t *n,
    struct averr *err)
{
	return store_list(st, SET_LIST_SQL, out, n, sizeof **out,
	    read_summary, free_row, err);
}

void
store_set_summaries_free(struct set_summary *list, size_t n)
{
	store_rows_free(list, n, sizeof *list, free_row);
}

int
store_set_put_sounds(struct store *st, int64_t set_id,
    const struct set_sound *s, int n, struct averr *err)
{
	sqlite3_stmt *stmt;

	if (store_prepare(st, &stmt, "INSERT INTO sound (set_id, idx, name, "
	    "sha256, frames, data) VALUES (?, ?, ?, ?, ?, ?)", err) != 0)
		return -1;
	for (int k = 0; k < n; k++) {
		sqlite3_reset(stmt);
		sqlite3_bind_int64(stmt, 1, set_id);
		sqlite3_bind_int(stmt, 2, k);
		store_bind_text(stmt, 3, s[k].name);
		store_bind_text(stmt, 4, s[k].sha256);
		sqlite3_bind_int64(stmt, 5, s[k].frames);
		sqlite3_bind_blob64(stmt, 6, s[k].data, s[k].size,
		    SQLITE_STATIC);
		if (sqlite3_step(stmt) != SQLITE_DONE) {
			store_fail(st, err, "cannot store the sound");
			sqlite3_finalize(stmt);
			return -1;
		}
	}
	sqlite3_finalize(stmt);
	if (store_prepare(st, &stmt, "UPDATE featureset SET sound_set_id = ?1, "
	    "sound_frame = 0 WHERE id = ?1", err) != 0)
		return -1;
	sqlite3_bind_int64(stmt, 1, set_id);
	return store_step_done(st, stmt, "cannot store the sound", err);
}

void
store_set_sounds_free(struct set_sound *s, int n)
{
	for (int k = 0; s != NULL && k < n; k++) {
		free(s[k].name);
		free(s[k].data);
	}
	free(s);
}

/* A set's sound files, and their columns in order. */
#define SOUNDS_SQL "SELECT name, sha256, frames, data FROM sound WHERE " \
	"set_id = ? ORDER BY idx"
enum sound_column { SOUND_NAME, SOUND_SHA256, SOUND_FRAMES, SOUND_DATA };

/* The sound files store_each gathers. */
struct sounds {
	struct set_sound *v;
	size_t n, cap;
};

/* One more sound file (a store_each row function). */
static int
add_sound(sqlite3_stmt *stmt, void *arg, struct averr *err)
{
	struct sounds *l = arg;
	const unsigned char *sha = sqlite3_column_text(stmt, SOUND_SHA256);
	const void *blob = sqlite3_column_blob(stmt, SOUND_DATA);
	size_t size = (size_t)sqlite3_column_bytes(stmt, SOUND_DATA);
	struct set_sound *g;

	if (VEC_GROW(l->v, l->n + 1, l->cap) != 0)
		return averr_set(err, "out of memory for the sound");
	g = &l->v[l->n++];
	memset(g, 0, sizeof *g);
	snprintf(g->sha256, sizeof g->sha256, "%s",
	    sha != NULL ? (const char *)sha : "");
	g->frames = sqlite3_column_int64(stmt, SOUND_FRAMES);
	g->size = size;
	if ((g->name = store_column_strdup(stmt, SOUND_NAME)) == NULL ||
	    (g->data = malloc(size > 0 ? size : 1)) == NULL)
		return averr_set(err, "out of memory for the sound");
	if (size > 0)
		memcpy(g->data, blob, size);
	return 0;
}

int
store_set_sounds(struct store *st, int64_t set_id, struct set_sound **out,
    int *n, struct averr *err)
{
	struct sounds l = { NULL, 0, 0 };
	sqlite3_stmt *stmt;

	*out = NULL;
	*n = 0;
	if (store_prepare(st, &stmt, SOUNDS_SQL, err) != 0)
		return -1;
	sqlite3_bind_int64(stmt, 1, set_id);
	if (store_each(st, stmt, "cannot read the sound", add_sound, &l,
	    err) != 0) {
		store_set_sounds_free(l.v, (int)l.n);
		return -1;
	}
	*out = l.v;
	*n = (int)l.n;
	return 0;
}

/* Append sig, brought to rate and made exactly frames / fps seconds
 * long, to out (which has room for cap samples). */
static int
append_sound(const struct audio_signal *sig, int64_t frames, double rate,
    double fps, struct audio_signal *out, size_t cap, struct averr *err)
{
	struct audio_signal at;
	size_t want = (size_t)llround((double)frames * rate / fps);

	if (audio_resample(sig, rate, &at, err) != 0)
		return -1;
	if (out->n + want > cap)
		want = cap - out->n;
	for (size_t i = 0; i < want; i++)
		out->x[out->n + i] = i < at.n ? at.x[i] : 0;
	out->n += want;
	audio_signal_free(&at);
	return 0;
}

/* The files of s decoded into sig (n of them, the caller's to free),
 * and the highest of their rates. */
static int
decode_sounds(const struct set_sound *s, int n, struct audio_signal *sig,
    double *rate, struct averr *err)
{
	*rate = 0;
	for (int k = 0; k < n; k++) {
		if (audio_decode(s[k].data, s[k].size, s[k].name, &sig[k],
		    err) != 0)
			return -1;
		if (sig[k].rate > *rate)
			*rate = sig[k].rate;
	}
	return 0;
}

int
store_set_sound_signal(struct store *st, const struct featureset *fs,
    size_t frames, struct audio_signal *out, struct averr *err)
{
	struct set_sound *s = NULL;
	struct audio_signal all = { 0, 0, NULL }, *sig = NULL;
	int n = 0, rc = -1;
	int64_t total = 0;
	size_t from, len;

	memset(out, 0, sizeof *out);
	if (fs->sound_set == 0)
		return 0;
	if (store_set_sounds(st, fs->sound_set, &s, &n, err) != 0)
		return -1;
	if (n == 0) {
		store_set_sounds_free(s, n);
		return 0;
	}
	for (int k = 0; k < n; k++)
		total += s[k].frames;
	sig = calloc((size_t)n, sizeof *sig);
	if (sig == NULL) {
		averr_set(err, "out of memory for the sound of %s", fs->name);
		goto out;
	}
	if (decode_sounds(s, n, sig, &all.rate, err) != 0)
		goto out;
	len = (size_t)llround((double)total * all.rate / fs->fps) + 1;
	all.x = malloc(len * sizeof *all.x);
	if (all.x == NULL) {
		averr_set(err, "out of memory for the sound of %s", fs->name);
		goto out;
	}
	for (int k = 0; k < n; k++)
		if (append_sound(&sig[k], s[k].frames, all.rate, fs->fps, &all,
		    len, err) != 0)
			goto out;
	from = (size_t)llround((double)fs->sound_frame * all.rate / fs->fps);
	len = (size_t)llround((double)frames * all.rate / fs->fps);
	out->x = calloc(len > 0 ? len : 1, sizeof *out->x);
	if (out->x == NULL) {
		averr_set(err, "out of memory for the sound of %s", fs->name);
		goto out;
	}
	for (size_t i = 0; i < len && from + i < all.n; i++)
		out->x[i] = all.x[from + i];
	out->n = len;
	out->rate = all.rate;
	rc = 0;
out:
	for (int k = 0; sig != NULL && k < n; k++)
		audio_signal_free(&sig[k]);
	free(sig);
	audio_signal_free(&all);
	store_set_sounds_free(s, n);
	return rc;
}
