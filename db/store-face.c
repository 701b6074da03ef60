/* store-face.c: faces in the store. */
#include "config.h"

#include "store-face.h"
#include "store-internal.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "matrix.h"

/* The mesh as two BLOBs: vertices as n x 2 little-endian doubles,
 * triangles as n x 3 little-endian int32. */
static int
bind_mesh(sqlite3_stmt *stmt, int xy_idx, int tri_idx, const struct mesh *m)
{
	struct matrix xy = { (size_t)m->nverts, 2, m->xy };
	size_t nxy = matrix_blob_size(&xy);
	size_t ntri = (size_t)m->ntris * 12;
	unsigned char *bxy = malloc(nxy), *btri = malloc(ntri);

	if (bxy == NULL || btri == NULL) {
		free(bxy);
		free(btri);
		return SQLITE_NOMEM;
	}
	matrix_to_blob(&xy, bxy);
	for (size_t k = 0; k < (size_t)m->ntris * 3; k++) {
		uint32_t v = (uint32_t)m->tri[k];

		for (int b = 0; b < 4; b++)
			btri[k * 4 + (size_t)b] = (unsigned char)(v >> (8 * b));
	}
	sqlite3_bind_blob64(stmt, xy_idx, bxy, nxy, free);
	sqlite3_bind_blob64(stmt, tri_idx, btri, ntri, free);
	return SQLITE_OK;
}

int
store_face_put(struct store *st, struct face *f, int replace,
    struct averr *err)
{
	sqlite3_stmt *stmt;
	size_t npx = (size_t)f->image.width * (size_t)f->image.height *
	    (size_t)f->image.channels;

	if (store_check_existing(st, "face", f->name, f->sha256, replace,
	    err) != 0)
		return -1;
	if (store_prepare(st, &stmt, "INSERT INTO face (name, width, height, "
	    "channels, pixels, vertices, triangles, mesh_xy, mesh_tri, rig, "
	    "source, sha256, mesh_source, mesh_sha256) VALUES (?, ?, ?, ?, ?, "
	    "?, ?, ?, ?, ?, ?, ?, ?, ?)", err) != 0)
		return -1;
	store_bind_text(stmt, 1, f->name);
	sqlite3_bind_int(stmt, 2, f->image.width);
	sqlite3_bind_int(stmt, 3, f->image.height);
	sqlite3_bind_int(stmt, 4, f->image.channels);
	sqlite3_bind_blob64(stmt, 5, f->image.px, npx, SQLITE_TRANSIENT);
	sqlite3_bind_int(stmt, 6, f->mesh.nverts);
	sqlite3_bind_int(stmt, 7, f->mesh.ntris);
	if (bind_mesh(stmt, 8, 9, &f->mesh) != SQLITE_OK) {
		sqlite3_finalize(stmt);
		return averr_set(err, "out of memory");
	}
	store_bind_text(stmt, 10, f->rig);
	store_bind_text(stmt, 11, f->source);
	store_bind_text(stmt, 12, f->sha256[0] ? f->sha256 : NULL);
	store_bind_text(stmt, 13, f->mesh_source);
	store_bind_text(stmt, 14, f->mesh_sha256[0] ? f->mesh_sha256 : NULL);
	if (store_step_done(st, stmt, "cannot store the face", err) != 0)
		return -1;
	f->id = sqlite3_last_insert_rowid(st->db);
	return 0;
}

static int
load_mesh(sqlite3_stmt *stmt, struct mesh *m, const char *name,
    struct averr *err)
{
	int nv = sqlite3_column_int(stmt, 6), nt = sqlite3_column_int(stmt, 7);
	const unsigned char *btri = sqlite3_column_blob(stmt, 9);
	struct matrix xy;

	memset(m, 0, sizeof *m);
	if (nv < 3 || nv > MESH_MAX_VERTICES || nt < 1 ||
	    nt > MESH_MAX_TRIANGLES ||
	    sqlite3_column_bytes(stmt, 9) != nt * 12)
		return averr_set(err, "face '%s': the stored mesh is damaged",
		    name);
	if (matrix_from_blob(&xy, (size_t)nv, 2, sqlite3_column_blob(stmt, 8),
	    (size_t)sqlite3_column_bytes(stmt, 8), err) != 0)
		return averr_prefix(err, name);
	m->nverts = nv;
	m->xy = xy.data;
	m->ntris = nt;
	m->tri = malloc((size_t)nt * 3 * sizeof *m->tri);
	if (m->tri == NULL) {
		mesh_free(m);
		return averr_set(err, "out of memory");
	}
	for (size_t k = 0; k < (size_t)nt * 3; k++) {
		uint32_t v = 0;

		for (int b = 0; b < 4; b++)
			v |= (uint32_t)btri[k * 4 + (size_t)b] << (8 * b);
		if (v >= (uint32_t)nv) {
			mesh_free(m);
			return averr_set(err, "face '%s': the stored mesh is "
			    "damaged", name);
		}
		m->tri[k] = (int)v;
	}
	return 0;
}

#define FACE_COLUMNS "SELECT id, name, width, height, channels, pixels, " \
	"vertices, triangles, mesh_xy, mesh_tri, rig, source, sha256, " \
	"mesh_source, mesh_sha256, created FROM face "

/* The face of the prepared, bound query stmt (finalized here); name is
 * how it was asked for, for messages. */
static int
load_face(struct store *st, sqlite3_stmt *stmt, const char *name,
    struct face *f, struct averr *err)
{
	const unsigned char *s;
	int rc;

	rc = sqlite3_step(stmt);
	if (rc != SQLITE_ROW) {
		sqlite3_finalize(stmt);
		if (rc == SQLITE_DONE)
			return store_no_such(st, "face", "SELECT name FROM "
			    "face", name, err);
		return store_fail(st, err, "cannot read a face");
	}
	f->id = sqlite3_column_int64(stmt, 0);
	f->name = store_column_strdup(stmt, 1);
	if (image_init(&f->image, sqlite3_column_int(stmt, 2),
	    sqlite3_column_int(stmt, 3), sqlite3_column_int(stmt, 4),
	    err) != 0 ||
	    (size_t)sqlite3_column_bytes(stmt, 5) != (size_t)f->image.width *
	    (size_t)f->image.height * (size_t)f->image.channels ||
	    load_mesh(stmt, &f->mesh, name, err) != 0) {
		sqlite3_finalize(stmt);
		face_free(f);
		return averr_set(err, "face '%s': the stored face is damaged",
		    name);
	}
	memcpy(f->image.px, sqlite3_column_blob(stmt, 5),
	    (size_t)sqlite3_column_bytes(stmt, 5));
	f->rig = store_column_strdup(stmt, 10);
	f->source = store_column_strdup(stmt, 11);
	s = sqlite3_column_text(stmt, 12);
	snprintf(f->sha256, sizeof f->sha256, "%s", s ? (const char *)s : "");
	f->mesh_source = store_column_strdup(stmt, 13);
	s = sqlite3_column_text(stmt, 14);
	snprintf(f->mesh_sha256, sizeof f->mesh_sha256, "%s",
	    s ? (const char *)s : "");
	store_copy_created(stmt, 15, f->created);
	sqlite3_finalize(stmt);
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

int
store_face_list(struct store *st, struct face_summary **out, size_t *n,
    struct averr *err)
{
	sqlite3_stmt *stmt;
	struct face_summary *list = NULL;
	size_t count = 0;

	*out = NULL;
	*n = 0;
	if (store_prepare(st, &stmt, "SELECT id, name, width, height, "
	    "channels, vertices, triangles, rig = 'ece417', source, created "
	    "FROM face ORDER BY name", err) != 0)
		return -1;
	while (sqlite3_step(stmt) == SQLITE_ROW) {
		struct face_summary *g = realloc(list, (count + 1) * sizeof *g);
		struct face_summary *s;

		if (g == NULL) {
			sqlite3_finalize(stmt);
			store_face_summaries_free(list, count);
			return averr_set(err, "out of memory");
		}
		list = g;
		s = &list[count++];
		memset(s, 0, sizeof *s);
		s->id = sqlite3_column_int64(stmt, 0);
		s->name = store_column_strdup(stmt, 1);
		s->width = sqlite3_column_int(stmt, 2);
		s->height = sqlite3_column_int(stmt, 3);
		s->channels = sqlite3_column_int(stmt, 4);
		s->vertices = sqlite3_column_int(stmt, 5);
		s->triangles = sqlite3_column_int(stmt, 6);
		snprintf(s->rig, sizeof s->rig, "%s",
		    sqlite3_column_int(stmt, 7) ? "ece417" : "file");
		s->source = store_column_strdup(stmt, 8);
		store_copy_created(stmt, 9, s->created);
	}
	sqlite3_finalize(stmt);
	*out = list;
	*n = count;
	return 0;
}

void
store_face_summaries_free(struct face_summary *list, size_t n)
{
	for (size_t k = 0; k < n; k++) {
		free(list[k].name);
		free(list[k].source);
	}
	free(list);
}
