/* face-load.h: a face with its mesh, rig and scale, ready to animate:
 * the one way render, animate and the workbench load a face. */
#ifndef AVANIM_APP_FACE_LOAD_H
#define AVANIM_APP_FACE_LOAD_H

#include "error.h"
#include "face.h"
#include "rig.h"
#include "store.h"

/*
 * Load the face named name from st (name NULL: the demo's drawn mouth,
 * st may then be NULL) into f, and its rig, checked against its mesh,
 * into rig with rig->scale set: scale when it is above 0 (a --scale),
 * else the face's own (f->scale). f and rig are the caller's to free
 * (face_free, rig_free), also on failure, when both are left empty.
 */
int app_face_load(struct store *st, const char *name, double scale,
    struct face *f, struct rig *rig, struct averr *err);

/*
 * The frames of track (frames x 3, pixels of the data) that flip or
 * collapse a triangle of f's mesh under rig: *frames malloc'd (the
 * caller's, NULL when none), *n their count.
 */
int app_face_bad_frames(const struct face *f, const struct rig *rig,
    const struct matrix *track, int **frames, size_t *n, struct averr *err);

#endif
