/* store-face.h: faces in the store. */
#ifndef AVANIM_STORE_FACE_H
#define AVANIM_STORE_FACE_H

#include "face.h"
#include "store.h"

struct face_summary {
	int64_t id;
	char *name;
	int width, height, channels;
	int vertices, triangles;
	char rig[16];		/* "ece417" or "file" */
	char *source;
	char created[32];
};

/* Store f under f->name (replace and duplicate rules as for sets); sets
 * f->id. Call inside a transaction. */
int store_face_put(struct store *st, struct face *f, int replace,
    struct averr *err);

/* Load the face named name whole. */
int store_face_get(struct store *st, const char *name, struct face *f,
    struct averr *err);

/* Load the face with this id. */
int store_face_get_id(struct store *st, int64_t id, struct face *f,
    struct averr *err);

/* All faces by name; *out owned by the caller. */
int store_face_list(struct store *st, struct face_summary **out, size_t *n,
    struct averr *err);
void store_face_summaries_free(struct face_summary *list, size_t n);

#endif
