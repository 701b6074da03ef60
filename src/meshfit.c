/* meshfit.c: a template mouth mesh placed on a new image by its corners. */
#include "config.h"

#include "meshfit.h"

#include <errno.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

/* Twice the area under which a triangle counts as degenerate. */
#define FIT_DEGENERATE_AREA2 2e-6

/* The ece417 vertices the fit uses, 0-based: the corners, the outer
 * upper middle, the two outer lower vertices around the middle. */
enum { FIT_LCORNER = 0, FIT_RCORNER = 6, FIT_UMID = 3, FIT_LMID_A = 8,
    FIT_LMID_B = 9, FIT_FIXED_FIRST = 11, FIT_FIXED_LAST = 22,
    FIT_INNER_UP_FIRST = 23, FIT_INNER_UP_MID = 25, FIT_INNER_UP_LAST = 27,
    FIT_INNER_LOW_FIRST = 28, FIT_INNER_LOW_MID = 30,
    FIT_INNER_LOW_LAST = 32 };

int
meshfit_parse_numbers(const char *text, double *out, int n)
{
	const char *p = text;

	for (int k = 0; k < n; k++) {
		char *end;

		errno = 0;
		out[k] = strtod(p, &end);
		if (end == p || errno == ERANGE || !isfinite(out[k]))
			return -1;
		if (k + 1 < n && *end != ',')
			return -1;
		p = end + (k + 1 < n);
		if (k + 1 == n && *end != '\0')
			return -1;
	}
	return 0;
}

int
meshfit_bad_triangle(const struct mesh *m, const double *ref,
    const double *xy)
{
	for (int t = 0; t < m->ntris; t++) {
		double a0 = mesh_triangle_area2(m, ref, t);
		double a1 = mesh_triangle_area2(m, xy, t);

		if (fabs(a1) < FIT_DEGENERATE_AREA2 || (a0 > 0) != (a1 > 0))
			return t;
	}
	return -1;
}

/* A frame on the mouth: its centre, the unit vector from the left
 * corner to the right one, and the normal (down on screen). */
struct frame {
	double cx, cy, ex, ey, nx, ny, len;
};

static void
frame_of(double x1, double y1, double x2, double y2, struct frame *f)
{
	f->cx = (x1 + x2) / 2;
	f->cy = (y1 + y2) / 2;
	f->len = hypot(x2 - x1, y2 - y1);
	f->ex = (x2 - x1) / f->len;
	f->ey = (y2 - y1) / f->len;
	f->nx = -f->ey;
	f->ny = f->ex;
}

/* The stretches across the mouth above and below the corners' line
 * that put the lips' middles at the target's heights. */
static void
lip_stretch(const double *xy, const struct frame *a, const struct frame *b,
    double ratio, const struct fit_target *t, double stretch[2])
{
	double lx = (xy[2 * FIT_LMID_A] + xy[2 * FIT_LMID_B]) / 2;
	double ly = (xy[2 * FIT_LMID_A + 1] + xy[2 * FIT_LMID_B + 1]) / 2;
	double vu = (xy[2 * FIT_UMID] - a->cx) * a->nx +
	    (xy[2 * FIT_UMID + 1] - a->cy) * a->ny;
	double vl = (lx - a->cx) * a->nx + (ly - a->cy) * a->ny;

	stretch[0] = stretch[1] = 1;
	if (!t->has_lips)
		return;
	/* The lips' middles lie on the normal through the target's centre:
	 * the point of it at height y is t = (y - cy) / ny along it. */
	stretch[0] = (t->lips[0] - b->cy) / b->ny / (ratio * vu);
	stretch[1] = (t->lips[1] - b->cy) / b->ny / (ratio * vl);
}

/* Open the inner lips of the fitted xy (on the frame b) so that their
 * middles are at the target's inner heights; each inner vertex moves
 * along the normal by its middle's move times a share that is 1 at the
 * middle of the mouth and 0 at the corners. */
static void
open_inner(double *xy, const struct frame *b, const struct fit_target *t)
{
	static const int first[2] = { FIT_INNER_UP_FIRST, FIT_INNER_LOW_FIRST };
	static const int mid[2] = { FIT_INNER_UP_MID, FIT_INNER_LOW_MID };
	static const int last[2] = { FIT_INNER_UP_LAST, FIT_INNER_LOW_LAST };

	for (int side = 0; side < 2; side++) {
		const double *m = xy + 2 * mid[side];
		double w_now = (m[0] - b->cx) * b->nx + (m[1] - b->cy) * b->ny;
		double u_mid = (m[0] - b->cx) * b->ex + (m[1] - b->cy) * b->ey;
		/* The point of the normal through the middle vertex at
		 * height y. */
		double w_want = (t->inner[side] - m[1]) / b->ny + w_now;
		double move = w_want - w_now;

		for (int v = first[side]; v <= last[side]; v++) {
			double u = (xy[2 * v] - b->cx) * b->ex +
			    (xy[2 * v + 1] - b->cy) * b->ey - u_mid;
			double share = 1 - 4 * u * u / (b->len * b->len);

			share = share < 0 ? 0 : share;
			xy[2 * v] += move * share * b->nx;
			xy[2 * v + 1] += move * share * b->ny;
		}
	}
}

/* Of triangle tri's vertices, the one farthest from the corners' line
 * of the fitted mesh (the one the stretch moved most). */
static int
farthest_vertex(const struct mesh *m, int tri, const double *xy,
    const struct frame *b)
{
	int best = m->tri[3 * tri];
	double far = -1;

	for (int k = 0; k < 3; k++) {
		int v = m->tri[3 * tri + k];
		double d = fabs((xy[2 * v] - b->cx) * b->nx +
		    (xy[2 * v + 1] - b->cy) * b->ny);

		if (d > far) {
			far = d;
			best = v;
		}
	}
	return best;
}

/* Pull the fixed outer points (which no track moves) that the fit put
 * outside the image onto its edge, so that a close-up of a mouth, framed
 * tighter than the template, still fits. */
static void
clamp_fixed(double *xy, int width, int height)
{
	for (int v = FIT_FIXED_FIRST; v <= FIT_FIXED_LAST; v++) {
		double *p = xy + 2 * v;

		p[0] = p[0] < 0 ? 0 : p[0] > width - 1 ? width - 1 : p[0];
		p[1] = p[1] < 0 ? 0 : p[1] > height - 1 ? height - 1 : p[1];
	}
}

/* Refuse a fit that leaves the image or flips or collapses a triangle. */
static int
check_fit(const struct mesh *tmpl, const struct rig *r, const struct mesh *m,
    const struct frame *b, int width, int height, const char *name,
    struct averr *err)
{
	int t;

	for (int v = 0; v < m->nverts; v++) {
		double x = m->xy[2 * v], y = m->xy[2 * v + 1];

		if (x < 0 || y < 0 || x > width - 1 || y > height - 1)
			return averr_set(err, "%s: the fitted mesh puts vertex "
			    "%d (%s) at x %.1f, y %.1f, outside the %d x %d "
			    "image", name, v + 1, rig_vertex_role(r, v), x, y,
			    width, height);
	}
	if ((t = meshfit_bad_triangle(m, tmpl->xy, m->xy)) >= 0) {
		int v = farthest_vertex(m, t, m->xy, b);

		return averr_set(err, "%s: the fitted mesh %s triangle %d "
		    "(vertices %d, %d, %d) at vertex %d (%s)", name,
		    fabs(mesh_triangle_area2(m, m->xy, t)) <
		    FIT_DEGENERATE_AREA2 ? "collapses" : "flips", t + 1,
		    m->tri[3 * t] + 1, m->tri[3 * t + 1] + 1,
		    m->tri[3 * t + 2] + 1, v + 1, rig_vertex_role(r, v));
	}
	return 0;
}

int
meshfit_place(const struct mesh *tmpl, const struct rig *r,
    const struct fit_target *t, int width, int height, const char *name,
    struct mesh *out, double *ratio, struct averr *err)
{
	const double *xy = tmpl->xy;
	const double *c = t->corner;
	struct frame a, b;
	double stretch[2];

	memset(out, 0, sizeof *out);
	if (r->kind != RIG_ECE417 || tmpl->nverts != r->nverts)
		return averr_set(err, "%s: fitting needs the vertex roles of "
		    "the ece417 rig (33 vertices)", name);
	if (c[2] <= c[0])
		return averr_set(err, "%s: the first corner must be the left "
		    "one (x1 below x2)", name);
	frame_of(xy[2 * FIT_LCORNER], xy[2 * FIT_LCORNER + 1],
	    xy[2 * FIT_RCORNER], xy[2 * FIT_RCORNER + 1], &a);
	frame_of(c[0], c[1], c[2], c[3], &b);
	if (a.len < 1 || b.len < 1)
		return averr_set(err, "%s: the mouth corners are less than a "
		    "pixel apart", name);
	*ratio = b.len / a.len;
	lip_stretch(xy, &a, &b, *ratio, t, stretch);
	if (mesh_copy(out, tmpl, err) != 0)
		return -1;
	for (int v = 0; v < tmpl->nverts; v++) {
		double dx = xy[2 * v] - a.cx, dy = xy[2 * v + 1] - a.cy;
		double u = (dx * a.ex + dy * a.ey) * *ratio;
		double w = (dx * a.nx + dy * a.ny) * *ratio;

		/* The stretch moves the lips; the frame around stays. */
		if (v < FIT_FIXED_FIRST || v > FIT_FIXED_LAST)
			w *= w < 0 ? stretch[0] : stretch[1];
		out->xy[2 * v] = b.cx + u * b.ex + w * b.nx;
		out->xy[2 * v + 1] = b.cy + u * b.ey + w * b.ny;
	}
	if (t->has_inner) {
		if (!(t->inner[0] < t->inner[1])) {
			mesh_free(out);
			return averr_set(err, "%s: the inner upper lip (%g) "
			    "must be above the inner lower lip (%g)", name,
			    t->inner[0], t->inner[1]);
		}
		open_inner(out->xy, &b, t);
	}
	clamp_fixed(out->xy, width, height);
	if (check_fit(tmpl, r, out, &b, width, height, name, err) != 0) {
		mesh_free(out);
		return -1;
	}
	return 0;
}
