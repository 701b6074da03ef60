/* face.h: a face: a neutral image, a mesh over it and a rig. */
#ifndef AVANIM_FACE_H
#define AVANIM_FACE_H

#include <stdint.h>

#include "error.h"
#include "image.h"
#include "mesh.h"
#include "rig.h"

/* The vertex count of the ECE417 mouth mesh, which the "ece417" rig
 * animates. */
#define FACE_ECE417_VERTICES 33

/*
 * A face. rig is "ece417" for the built-in rig, or the text of a rig file
 * (see avanim(5)). Strings are owned; free with face_free.
 */
struct face {
	int64_t id;		/* store id, 0 before it is stored */
	char *name;
	struct image image;	/* the neutral image */
	struct mesh mesh;	/* vertices in 0-based pixels */
	char *rig;
	double scale;		/* mouth width relative to the data's (fScale) */
	char *source;		/* the image file it came from */
	char sha256[65];	/* of the image file */
	char *mesh_source;	/* the mesh file it came from */
	char mesh_sha256[65];
	char created[32];
};

/* An empty face with scale 1. */
void face_init(struct face *f);
void face_free(struct face *f);

/* The name of the rig for display: "ece417" or "file". */
const char *face_rig_kind(const struct face *f);

/* The rig of f parsed into rig and checked against f's mesh, the errors
 * naming it what ("face 'mouth'"); rig's scale is 1. The caller frees
 * rig with rig_free, also on failure. */
int face_rig(const struct face *f, const char *what, struct rig *rig,
    struct averr *err);

#endif
