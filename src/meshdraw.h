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

/* A number's box in the picture, in its pixels (x, y the top left). */
struct meshdraw_label {
	int vertex;		/* 0-based */
	int x, y, w, h;
};

/*
 * The same for the part of img in the box crop (x, y, width, height,
 * 0-based image pixels; clipped to the image), enlarged to about 720
 * pixels wide (at most 32 times), so that a small mouth in a large
 * photo can be read. Each number is placed where it overlaps no other
 * number and no vertex's dot (beside its dot, or further out with a
 * line to it). labels, when not NULL, receives m->nverts boxes (the
 * vertices outside the crop get w = 0). The crop's origin and the zoom
 */
int meshdraw_sheet_crop(const struct image *img, const struct mesh *m,
    const struct rig *r, const int crop[4], struct image *out,
    struct meshdraw_label *labels, struct averr *err);

/*
 * The box around the mouth of mesh m for rig r: the vertices the rig
 * moves (all of them for a rig without fixed vertices) with a margin of
 * a quarter of their width on each side, clipped to width x height.
 */
void meshdraw_mouth_box(const struct mesh *m, const struct rig *r, int width,
    int height, int box[4]);

/*
 * Parse a crop: "mouth" (*is_mouth = 1) or "X,Y,W,H" in whole 0-based
 * pixels, W and H at least 1 (into box). -1 when the text is neither.
 */
int meshdraw_parse_crop(const char *text, int box[4], int *is_mouth);

#endif
