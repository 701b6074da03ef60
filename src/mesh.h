/* mesh.h: triangle meshes over an image, and their text format. */
#ifndef AVANIM_MESH_H
#define AVANIM_MESH_H

#include <stddef.h>

#include "error.h"

/* The largest mesh avanim accepts. */
#define MESH_MAX_VERTICES  100000
#define MESH_MAX_TRIANGLES 200000

/*
 * A triangle mesh. Vertex v is at (xy[2v], xy[2v+1]) in 0-based pixel
 * coordinates: x is the column, y the row, pixel centres at integers.
 * (The mesh text format is 1-based, as MATLAB is; parsing subtracts 1.)
 * Triangle t has the 0-based vertex numbers tri[3t], tri[3t+1], tri[3t+2].
 * The struct owns both arrays.
 */
struct mesh {
	int nverts;
	double *xy;
	int ntris;
	int *tri;
};

/*
 * Parse the mesh text format: the vertex count, an "x y" pair per vertex
 * (1-based pixel coordinates), the triangle count, three 1-based vertex
 * numbers per triangle, all separated by white space. Checks the counts,
 * the vertex numbers and that no triangle is degenerate (area under 1e-6
 * square pixels). name is for messages ("mesh.txt: line 36: ...").
 */
int mesh_parse(struct mesh *m, const char *text, size_t size, const char *name,
    struct averr *err);

/* Check that every vertex lies inside a width x height image. */
int mesh_check_fits(const struct mesh *m, int width, int height,
    const char *name, struct averr *err);

/* Twice the signed area of triangle t for the vertex positions xy
 * (positive when its vertices run clockwise on screen, y down). */
double mesh_triangle_area2(const struct mesh *m, const double *xy, int t);

/* Deep copy; dst is overwritten. */
int mesh_copy(struct mesh *dst, const struct mesh *src, struct averr *err);

/* Free the arrays; safe on an empty mesh. */
void mesh_free(struct mesh *m);

#endif
