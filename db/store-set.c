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

int
store_set_put(struct store *st, struct featureset *fs, int replace,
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
	"s.silence_t2, s.source, s.sha256, p.name, s.provenance, s.created, " \
	"s.frontend, s.energy, s.sound_set_id, s.sound_frame, s.speech_frames, " \
	"s.energy_sha256 " \
	"FROM featureset s LEFT JOIN featureset p ON p.id = s.parent_id "

/* Whether the energies' n bytes at blob, of the row at stmt, differ
 * from the SHA-256 stored beside them (column 21 of SET_COLUMNS). */
static int
energy_damaged(sqlite3_stmt *stmt, const void *blob, size_t n)
{
	const unsigned char *want = sqlite3_column_text(stmt, 21);
	char got[65];

	if (want == NULL)
		return 1;
	sha256_hex(blob, n, got);
	return strcmp(got, (const char *)want) != 0;
}

/* The front end, the energies and the sound of the row at stmt (columns
 * 16 to 19 and 21 of SET_COLUMNS) of the set named name. */
static int
load_extras(struct store *st, sqlite3_stmt *stmt, const char *name,
    struct featureset *fs, struct averr *err)
{
	const unsigned char *fe = sqlite3_column_text(stmt, 16);
	const void *blob = sqlite3_column_blob(stmt, 17);
	size_t n = (size_t)sqlite3_column_bytes(stmt, 17);

	if (fe != NULL && frontend_parse((const char *)fe, name, &fs->fe,
	    err) != 0)
		return -1;
	if (fe == NULL)
		frontend_external(&fs->fe, sqlite3_column_int(stmt, 3));
	if (blob != NULL && energy_damaged(stmt, blob, n))
		return averr_set(err, "%s: set '%s': its energies are damaged "
		    "(their bytes do not match the SHA-256 stored beside them)",
		    st->path, name);
	if (blob != NULL && matrix_from_blob(&fs->energy,
	    (size_t)sqlite3_column_int64(stmt, 2), 1, blob, n, err) != 0)
		return averr_prefix(err, name);
	fs->sound_set = sqlite3_column_int64(stmt, 18);
	fs->sound_frame = sqlite3_column_int64(stmt, 19);
	return 0;
}

/* The shapes of the row at stmt, whose matrices are not read. */
static void
load_shape(sqlite3_stmt *stmt, struct set_shape *shape)
{
	shape->frames = (size_t)sqlite3_column_int64(stmt, 2);
	shape->audio_cols = (size_t)sqlite3_column_int64(stmt, 3);
	shape->visual_rows = (size_t)sqlite3_column_int64(stmt, 5);
	shape->visual_cols = (size_t)sqlite3_column_int64(stmt, 6);
	shape->speech_frames = (size_t)sqlite3_column_int64(stmt, 20);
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
	fs->id = sqlite3_column_int64(stmt, 0);
	fs->name = store_column_strdup(stmt, 1);
	if (shape != NULL)
		load_shape(stmt, shape);
	else if (load_matrix(st, stmt, 2, 3, 4, &fs->audio, "audio",
	    fs->name != NULL ? fs->name : key, err) != 0 ||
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
	s->track_kind = store_column_strdup(stmt, 12);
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
	return store_list(st, "SELECT s.id, s.name, s.frames, "
	    "s.audio_cols, s.visual_cols, s.speech_frames, s.fps, s.source, "
	    "s.created, (SELECT count(*) FROM segment g WHERE g.set_id = s.id),"
	    " (SELECT count(*) FROM segment g WHERE g.set_id = s.id AND "
	    "g.label IS NOT NULL), (SELECT p.name FROM featureset p WHERE "
	    "p.id = s.parent_id), (SELECT kind FROM visual_derivation d "
	    "WHERE d.set_id = s.id) FROM featureset s ORDER BY s.name", out, n,
	    sizeof **out, read_summary, free_row, err);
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

int
store_set_sounds(struct store *st, int64_t set_id, struct set_sound **out,
    int *n, struct averr *err)
{
	sqlite3_stmt *stmt;
	struct set_sound *list = NULL;
	int count = 0, rc;

	*out = NULL;
	*n = 0;
	if (store_prepare(st, &stmt, "SELECT name, sha256, frames, data FROM "
	    "sound WHERE set_id = ? ORDER BY idx", err) != 0)
		return -1;
	sqlite3_bind_int64(stmt, 1, set_id);
	while ((rc = sqlite3_step(stmt)) == SQLITE_ROW) {
		struct set_sound *g = realloc(list, (size_t)(count + 1) *
		    sizeof *g);
		const unsigned char *sha = sqlite3_column_text(stmt, 1);
		const void *blob = sqlite3_column_blob(stmt, 3);
		size_t size = (size_t)sqlite3_column_bytes(stmt, 3);

		if (g == NULL)
			goto oom;
		list = g;
		memset(&list[count], 0, sizeof *list);
		list[count].name = store_column_strdup(stmt, 0);
		snprintf(list[count].sha256, sizeof list[count].sha256, "%s",
		    sha != NULL ? (const char *)sha : "");
		list[count].frames = sqlite3_column_int64(stmt, 2);
		list[count].size = size;
		list[count].data = malloc(size > 0 ? size : 1);
		count++;
		if (list[count - 1].name == NULL ||
		    list[count - 1].data == NULL)
			goto oom;
		if (size > 0)
			memcpy(list[count - 1].data, blob, size);
	}
	sqlite3_finalize(stmt);
	if (rc != SQLITE_DONE) {
		store_set_sounds_free(list, count);
		return store_fail(st, err, "cannot read the sound");
	}
	*out = list;
	*n = count;
	return 0;
oom:
	sqlite3_finalize(stmt);
	store_set_sounds_free(list, count);
	return averr_set(err, "out of memory for the sound");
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
