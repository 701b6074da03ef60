/* store-face.c: faces in the store. */
#include "config.h"

#include "store-face.h"
#include "store-internal.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "matrix.h"

/* The mesh as two BLOBs in the blob table: vertices as n x 2
 * little-endian doubles, triangles as n x 3 little-endian int32. */
static int
put_mesh(struct store *st, const struct mesh *m, int64_t *xy_id,
    int64_t *tri_id, struct averr *err)
{
	struct matrix xy = { (size_t)m->nverts, 2, m->xy };
	size_t nxy = matrix_blob_size(&xy);
	size_t ntri = (size_t)m->ntris * 12;
	unsigned char *bxy = malloc(nxy), *btri = malloc(ntri);
	int rc;

	if (bxy == NULL || btri == NULL) {
		free(bxy);
		free(btri);
		return averr_set(err, "out of memory");
	}
	matrix_to_blob(&xy, bxy);
	for (size_t k = 0; k < (size_t)m->ntris * 3; k++) {
		uint32_t v = (uint32_t)m->tri[k];

		for (int b = 0; b < 4; b++)
			btri[k * 4 + (size_t)b] = (unsigned char)(v >> (8 * b));
	}
	rc = store_blob_put(st, bxy, nxy, xy_id, err) != 0 ||
	    store_blob_put(st, btri, ntri, tri_id, err) != 0 ? -1 : 0;
	free(bxy);
	free(btri);
	return rc;
}

int
store_face_put(struct store *st, struct face *f, int replace,
    struct averr *err)
{
	sqlite3_stmt *stmt;
	size_t npx = (size_t)f->image.width * (size_t)f->image.height *
	    (size_t)f->image.channels;
	int64_t px_id, xy_id, tri_id;

	if (store_check_existing(st, "face", f->name, f->sha256, replace,
	    err) != 0)
		return -1;
	if (store_blob_put(st, f->image.px, npx, &px_id, err) != 0 ||
	    put_mesh(st, &f->mesh, &xy_id, &tri_id, err) != 0)
		return -1;
	if (store_prepare(st, &stmt, "INSERT INTO face (name, width, height, "
	    "channels, pixels_blob, vertices, triangles, mesh_xy_blob, "
	    "mesh_tri_blob, rig, source, sha256, mesh_source, mesh_sha256, "
	    "scale) VALUES (?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?)",
	    err) != 0)
		return -1;
	store_bind_text(stmt, 1, f->name);
	sqlite3_bind_int(stmt, 2, f->image.width);
	sqlite3_bind_int(stmt, 3, f->image.height);
	sqlite3_bind_int(stmt, 4, f->image.channels);
	sqlite3_bind_int64(stmt, 5, px_id);
	sqlite3_bind_int(stmt, 6, f->mesh.nverts);
	sqlite3_bind_int(stmt, 7, f->mesh.ntris);
	sqlite3_bind_int64(stmt, 8, xy_id);
	sqlite3_bind_int64(stmt, 9, tri_id);
	store_bind_text(stmt, 10, f->rig);
	store_bind_text(stmt, 11, f->source);
	store_bind_text(stmt, 12, f->sha256[0] ? f->sha256 : NULL);
	store_bind_text(stmt, 13, f->mesh_source);
	store_bind_text(stmt, 14, f->mesh_sha256[0] ? f->mesh_sha256 : NULL);
	sqlite3_bind_double(stmt, 15, f->scale > 0 ? f->scale : 1);
	if (store_step_done(st, stmt, "cannot store the face", err) != 0)
		return -1;
	f->id = sqlite3_last_insert_rowid(st->db);
	return 0;
}

/* Open the BLOB whose id is in column col, named "face 'NAME': WHAT". */
static int
open_face_blob(struct store *st, sqlite3_stmt *stmt, int col,
    const char *name, const char *what, struct store_blob *b,
    struct averr *err)
{
	char label[160];

	snprintf(label, sizeof label, "face '%s': %s", name, what);
	return store_blob_open(st, sqlite3_column_int64(stmt, col), label, b,
	    err);
}

#define FACE_COLUMNS "SELECT id, name, width, height, channels, " \
	"pixels_blob, vertices, triangles, mesh_xy_blob, mesh_tri_blob, rig, " \
	"source, sha256, mesh_source, mesh_sha256, created, scale FROM face "

/* The columns of FACE_COLUMNS, in order. */
enum face_column {
	FACE_ID, FACE_NAME, FACE_WIDTH, FACE_HEIGHT, FACE_CHANNELS,
	FACE_PIXELS_BLOB, FACE_VERTICES, FACE_TRIANGLES, FACE_MESH_XY_BLOB,
	FACE_MESH_TRI_BLOB, FACE_RIG, FACE_SOURCE, FACE_SHA256,
	FACE_MESH_SOURCE, FACE_MESH_SHA256, FACE_CREATED, FACE_SCALE
};

static int
load_mesh(struct store *st, sqlite3_stmt *stmt, struct mesh *m,
    const char *name, struct averr *err)
{
	int nv = sqlite3_column_int(stmt, FACE_VERTICES),
	    nt = sqlite3_column_int(stmt, FACE_TRIANGLES);
	struct store_blob bxy, btri;
	const unsigned char *tri;
	struct matrix xy;
	int rc = 0;

	memset(m, 0, sizeof *m);
	if (nv < 3 || nv > MESH_MAX_VERTICES || nt < 1 ||
	    nt > MESH_MAX_TRIANGLES)
		return averr_set(err, "face '%s': the stored mesh is damaged",
		    name);
	if (open_face_blob(st, stmt, FACE_MESH_XY_BLOB, name, "the mesh's vertices", &bxy,
	    err) != 0)
		return -1;
	rc = matrix_from_blob(&xy, (size_t)nv, 2, bxy.data, bxy.n, err);
	store_blob_close(&bxy);
	if (rc != 0)
		return averr_prefix(err, name);
	m->nverts = nv;
	m->xy = xy.data;
	m->ntris = nt;
	m->tri = malloc((size_t)nt * 3 * sizeof *m->tri);
	if (m->tri == NULL) {
		mesh_free(m);
		return averr_set(err, "out of memory");
	}
	if (open_face_blob(st, stmt, FACE_MESH_TRI_BLOB, name, "the mesh's triangles", &btri,
	    err) != 0) {
		mesh_free(m);
		return -1;
	}
	tri = btri.data;
	if (btri.n != (size_t)nt * 12)
		rc = averr_set(err, "face '%s': the stored mesh is damaged",
		    name);
	for (size_t k = 0; rc == 0 && k < (size_t)nt * 3; k++) {
		uint32_t v = 0;

		for (int b = 0; b < 4; b++)
			v |= (uint32_t)tri[k * 4 + (size_t)b] << (8 * b);
		if (v >= (uint32_t)nv)
			rc = averr_set(err, "face '%s': the stored mesh is "
			    "damaged", name);
		m->tri[k] = (int)v;
	}
	store_blob_close(&btri);
	if (rc != 0)
		mesh_free(m);
	return rc;
}

/* The pixels of column FACE_PIXELS_BLOB into f's image, whose size is set. */
static int
load_pixels(struct store *st, sqlite3_stmt *stmt, struct face *f,
    const char *name, struct averr *err)
{
	struct store_blob b;
	size_t n = (size_t)f->image.width * (size_t)f->image.height *
	    (size_t)f->image.channels;

	if (open_face_blob(st, stmt, FACE_PIXELS_BLOB, name, "the image", &b, err) != 0)
		return -1;
	if (b.n != n) {
		store_blob_close(&b);
		return averr_set(err, "face '%s': the stored image is damaged "
		    "(%zu bytes for %zu pixels)", name, b.n, n);
	}
	memcpy(f->image.px, b.data, n);
	store_blob_close(&b);
	return 0;
}

/* The face of the prepared, bound query stmt (finalized here); name is
 * how it was asked for, for messages. */
static int
load_face(struct store *st, sqlite3_stmt *stmt, const char *name,
    struct face *f, struct averr *err)
{
	const unsigned char *s;
	char label[128];
	int rc;

	rc = sqlite3_step(stmt);
	if (rc != SQLITE_ROW) {
		sqlite3_finalize(stmt);
		if (rc == SQLITE_DONE)
			return store_no_such(st, "face", "SELECT name FROM "
			    "face", name, err);
		return store_fail(st, err, "cannot read a face");
	}
	f->id = sqlite3_column_int64(stmt, FACE_ID);
	if (store_column_dup(stmt, FACE_NAME, &f->name) != 0) {
		sqlite3_finalize(stmt);
		return averr_set(err, "out of memory");
	}
	snprintf(label, sizeof label, "%s", f->name != NULL ? f->name : name);
	name = label;
	if (image_init(&f->image, sqlite3_column_int(stmt, FACE_WIDTH),
	    sqlite3_column_int(stmt, FACE_HEIGHT),
	    sqlite3_column_int(stmt, FACE_CHANNELS), err) != 0) {
		sqlite3_finalize(stmt);
		face_free(f);
		/* an image too big to hold is no damage of the store */
		if (strncmp(err->msg, "out of memory", 13) == 0)
			return -1;
		return averr_set(err, "face '%s': the stored face is damaged",
		    name);
	}
	if (load_pixels(st, stmt, f, name, err) != 0 ||
	    load_mesh(st, stmt, &f->mesh, name, err) != 0) {
		sqlite3_finalize(stmt);
		face_free(f);
		return -1;
	}
	s = sqlite3_column_text(stmt, FACE_SHA256);
	snprintf(f->sha256, sizeof f->sha256, "%s", s ? (const char *)s : "");
	s = sqlite3_column_text(stmt, FACE_MESH_SHA256);
	snprintf(f->mesh_sha256, sizeof f->mesh_sha256, "%s",
	    s ? (const char *)s : "");
	store_copy_created(stmt, FACE_CREATED, f->created);
	f->scale = sqlite3_column_double(stmt, FACE_SCALE);
	rc = store_column_dup(stmt, FACE_RIG, &f->rig) != 0 ||
	    store_column_dup(stmt, FACE_SOURCE, &f->source) != 0 ||
	    store_column_dup(stmt, FACE_MESH_SOURCE, &f->mesh_source) != 0;
	sqlite3_finalize(stmt);
	if (rc != 0) {
		face_free(f);
		return averr_set(err, "out of memory");
	}
	return 0;
}

int
store_face_get(struct store *st, const char *name, struct face *f,
    struct averr *err)
{
	sqlite3_stmt *stmt;

	face_init(f);
	if (store_prepare(st, &stmt, FACE_COLUMNS "WHERE name = ?", err) != 0)
		return -1;
	store_bind_text(stmt, 1, name);
	return load_face(st, stmt, name, f, err);
}

int
store_face_get_id(struct store *st, int64_t id, struct face *f,
    struct averr *err)
{
	sqlite3_stmt *stmt;
	char key[32];

	face_init(f);
	snprintf(key, sizeof key, "face:%lld", (long long)id);
	if (store_prepare(st, &stmt, FACE_COLUMNS "WHERE id = ?", err) != 0)
		return -1;
	sqlite3_bind_int64(stmt, 1, id);
	return load_face(st, stmt, key, f, err);
}

/* The face list's query, and its columns in order. */
#define FACE_LIST_SQL "SELECT id, name, width, height, channels, " \
	"vertices, triangles, rig = 'ece417', source, created FROM face " \
	"ORDER BY name"
enum face_list_column {
	FACE_LIST_ID, FACE_LIST_NAME, FACE_LIST_WIDTH, FACE_LIST_HEIGHT,
	FACE_LIST_CHANNELS, FACE_LIST_VERTICES, FACE_LIST_TRIANGLES,
	FACE_LIST_ECE417, FACE_LIST_SOURCE, FACE_LIST_CREATED
};

/* Fill the struct face_summary row from a row of the list; -1 when out
 * of memory. */
static int
read_summary(sqlite3_stmt *stmt, void *row)
{
	struct face_summary *s = row;

	s->id = sqlite3_column_int64(stmt, FACE_LIST_ID);
	s->width = sqlite3_column_int(stmt, FACE_LIST_WIDTH);
	s->height = sqlite3_column_int(stmt, FACE_LIST_HEIGHT);
	s->channels = sqlite3_column_int(stmt, FACE_LIST_CHANNELS);
	s->vertices = sqlite3_column_int(stmt, FACE_LIST_VERTICES);
	s->triangles = sqlite3_column_int(stmt, FACE_LIST_TRIANGLES);
	snprintf(s->rig, sizeof s->rig, "%s",
	    sqlite3_column_int(stmt, FACE_LIST_ECE417) ? "ece417" : "file");
	store_copy_created(stmt, FACE_LIST_CREATED, s->created);
	if (store_column_dup(stmt, FACE_LIST_NAME, &s->name) != 0 ||
	    store_column_dup(stmt, FACE_LIST_SOURCE, &s->source) != 0)
		return -1;
	return 0;
}

/* Free what the struct face_summary row holds (a store_list row freer). */
static void
free_row(void *row)
{
	struct face_summary *s = row;

	free(s->name);
	free(s->source);
}

int
store_face_list(struct store *st, struct face_summary **out, size_t *n,
    struct averr *err)
{
	return store_list(st, FACE_LIST_SQL, out, n, sizeof **out,
	    read_summary, free_row, err);
}

void
store_face_summaries_free(struct face_summary *list, size_t n)
{
	store_rows_free(list, n, sizeof *list, free_row);
}
