/* meshdraw.h: a picture of a face's mesh, numbered, over its image. */
#ifndef AVANIM_MESHDRAW_H
#define AVANIM_MESHDRAW_H

#include "error.h"
#include "image.h"
#include "mesh.h"
#include "rig.h"

/*
 * Draw the mesh m over img enlarged (bilinear) to about 720 pixels
 * wide (at most 8 times): the triangles' edges in yellow, each vertex a
 * dot coloured by its role for rig r (corners red, outer lips orange,
 * inner lips cyan, fixed points green) with its 1-based number beside
 * it. out is a new RGB image owned by the caller.
 */
int meshdraw_sheet(const struct image *img, const struct mesh *m,
    const struct rig *r, struct image *out, struct averr *err);

#endif
