/* meshfit.h: a template mouth mesh placed on a new image by its corners. */
#ifndef AVANIM_MESHFIT_H
#define AVANIM_MESHFIT_H

#include "error.h"
#include "mesh.h"
#include "rig.h"

/*
 * Where the mouth is in the new image, in 0-based pixels (x the column,
 * y the row): the two mouth corners, and optionally the y of the outer
 * edge of the upper and of the lower lip at the middle of the mouth.
 */
struct fit_target {
	double corner[4];	/* x1, y1, x2, y2 */
	int has_lips;
	double lips[2];		/* top, bottom */
	int has_inner;
	double inner[2];	/* the inner-lip edges at the middle (a mouth
				 * open at rest): top, bottom */
};

/*
 * Place the template mesh tmpl (with the ece417 topology: rig r must be
 * the ece417 rig) on an image of width x height: the similarity
 * transform that takes the template's corners (vertices 1 and 7) to the
 * target's, then, with lips, a stretch of the lips across the mouth
 * (above and below the corners' line apart; the fixed vertices 12-23
 * stay) that takes the outer upper middle (vertex 4) and the outer
 * lower middle (between 9 and 10) to the given heights. A fixed vertex
 * that falls outside the image is moved onto its nearest edge.
 * out is a new mesh (owned by the caller) and *ratio the mouth width of
 * the fit over the template's. Refused, with the vertex or triangle
 * named (1-based) in a message that begins with name, when a lip
 * vertex falls outside the image or a triangle flips or collapses.
 */
int meshfit_place(const struct mesh *tmpl, const struct rig *r,
    const struct fit_target *t, int width, int height, const char *name,
    struct mesh *out, double *ratio, struct averr *err);

/*
 * Check the vertex positions xy of mesh m against its reference
 * positions ref (the same triangles): the first triangle (0-based) that
 * xy flips against ref or makes degenerate (twice its area under 1e-6
 * square pixels), or -1 when none does.
 */
int meshfit_bad_triangle(const struct mesh *m, const double *ref,
    const double *xy);

/*
 * Parse "x1,y1,x2,y2" (n = 4) or "top,bottom" (n = 2): finite numbers
 * separated by commas. -1 when the text is not that.
 */
int meshfit_parse_numbers(const char *text, double *out, int n);

#endif
