/* mouth.h: the demo's neutral mouth, drawn by avanim, and its lip mesh. */
#ifndef AVANIM_MOUTH_H
#define AVANIM_MOUTH_H

#include <stdio.h>

#include "error.h"
#include "image.h"
#include "mesh.h"

/* The drawn mouth: MOUTH_WIDTH x MOUTH_HEIGHT gray pixels, the lips
 * MOUTH_SCALE times the size of the ECE417 mouth's, so a visual target
 * in ECE417 pixels is MOUTH_SCALE times as many pixels here. */
#define MOUTH_WIDTH  280
#define MOUTH_HEIGHT 180
#define MOUTH_SCALE  2.0

/*
 * Draw the neutral mouth (closed lips with a dark line between them,
 * shaded skin, a highlight on the lower lip, the shadow under it) into
 * img, a new gray image owned by the caller. The same pixels every time.
 */
int mouth_draw(struct image *img, struct averr *err);

/*
 * The mesh fitted to the drawn mouth, with the topology of the ECE417
 * mesh (33 vertices in the roles of DATA.md, its 42 triangles): the lip
 * vertices lie on the drawn lip contours, and the 12 fixed vertices on
 * the image border, so the mesh covers the whole image but the mouth
 * opening. m is owned by the caller.
 */
int mouth_mesh(struct mesh *m, struct averr *err);

/* Write a mesh in the text format of avanim(5) (1-based coordinates). */
int mouth_mesh_write(const struct mesh *m, FILE *fp);

/* The box (0-based, inclusive) around the mouth opening, where an open
 * mouth shows dark: for tests and the demo's check. */
void mouth_inner_box(int *x0, int *y0, int *x1, int *y1);

#endif
