/* interior.c: what an open mouth shows inside its inner-lip contour. */
#include "config.h"

#include "interior.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

static const double PI = 3.14159265358979323846;

/* The mean opening, in pixels across the mouth's width, over which the
 * interior fades in. */
#define INTERIOR_FADE_PX 1.0

int
interior_kind_parse(const char *word, enum interior_kind *out)
{
	static const char *const names[] = { "drawn", "black", "source" };

	for (int k = 0; k < 3; k++)
		if (strcmp(word, names[k]) == 0) {
			*out = (enum interior_kind)k;
			return 0;
		}
	return -1;
}

/* The signed area of the polygon of n points xy (x, y pairs). */
static double
poly_area(const double *xy, int n)
{
	double a = 0;

	for (int k = 0; k < n; k++) {
		int j = (k + 1) % n;

		a += xy[2 * k] * xy[2 * j + 1] - xy[2 * j] * xy[2 * k + 1];
	}
	return a / 2;
}

static void
contour_of(const struct rig *r, const double *xy, double *poly)
{
	for (int k = 0; k < r->ninner; k++) {
		poly[2 * k] = xy[2 * r->inner[k]];
		poly[2 * k + 1] = xy[2 * r->inner[k] + 1];
	}
}

static int
on_contour(const struct rig *r, int v)
{
	for (int k = 0; k < r->ninner; k++)
		if (r->inner[k] == v)
			return 1;
	return 0;
}

/* Whether pixel centre (x, y) is inside triangle t of m (either
 * orientation). */
static int
in_triangle(const struct mesh *m, int t, double x, double y)
{
	const double *a = m->xy + 2 * m->tri[3 * t];
	const double *b = m->xy + 2 * m->tri[3 * t + 1];
	const double *c = m->xy + 2 * m->tri[3 * t + 2];
	double d1 = (b[0] - a[0]) * (y - a[1]) - (b[1] - a[1]) * (x - a[0]);
	double d2 = (c[0] - b[0]) * (y - b[1]) - (c[1] - b[1]) * (x - b[0]);
	double d3 = (a[0] - c[0]) * (y - c[1]) - (a[1] - c[1]) * (x - c[0]);

	return (d1 >= 0 && d2 >= 0 && d3 >= 0) ||
	    (d1 <= 0 && d2 <= 0 && d3 <= 0);
}

/* The mean colour of the lips: the neutral pixels of the triangles that
 * touch the inner-lip contour. */
static void
lip_colour(const struct image *img, const struct mesh *m, const struct rig *r,
    double out[3])
{
	double sum[3] = { 0, 0, 0 };
	size_t n = 0;
	int c = img->channels;

	for (int t = 0; t < m->ntris; t++) {
		double x0 = 1e9, y0 = 1e9, x1 = -1e9, y1 = -1e9;

		if (!on_contour(r, m->tri[3 * t]) &&
		    !on_contour(r, m->tri[3 * t + 1]) &&
		    !on_contour(r, m->tri[3 * t + 2]))
			continue;
		for (int k = 0; k < 3; k++) {
			const double *v = m->xy + 2 * m->tri[3 * t + k];

			x0 = fmin(x0, v[0]);
			x1 = fmax(x1, v[0]);
			y0 = fmin(y0, v[1]);
			y1 = fmax(y1, v[1]);
		}
		for (int y = (int)ceil(fmax(y0, 0)); y <= y1 &&
		    y < img->height; y++)
			for (int x = (int)ceil(fmax(x0, 0)); x <= x1 &&
			    x < img->width; x++) {
				const uint8_t *p;

				if (!in_triangle(m, t, x, y))
					continue;
				p = img->px + ((size_t)y * img->width + x) * c;
				for (int k = 0; k < 3; k++)
					sum[k] += p[c == 1 ? 0 : k];
				n++;
			}
	}
	for (int k = 0; k < 3; k++)
		out[k] = n > 0 ? sum[k] / (double)n : 110;
}

/* The cavity's colours from the lips' colour L: the back of the mouth
 * dark in the lips' hue, lighter toward the lips, the teeth an off-white
 * with a little of the face in it. */
static void
cavity_colours(struct interior *in, const double lip[3])
{
	static const double white[3] = { 232, 226, 212 };

	for (int k = 0; k < 3; k++) {
		in->back[k] = 0.16 * lip[k];
		in->edge[k] = 0.45 * lip[k];
		in->teeth[k] = 0.7 * white[k] + 0.3 * lip[k];
	}
	if (in->channels == 1) {
		in->back[1] = in->back[2] = in->back[0];
		in->edge[1] = in->edge[2] = in->edge[0];
		in->teeth[0] = in->teeth[1] = in->teeth[2] =
		    0.7 * 228 + 0.3 * lip[0];
	}
}

int
interior_init(struct interior *in, enum interior_kind kind,
    const char *picture, const struct image *img, const struct mesh *m,
    const struct rig *r, const char *name, struct averr *err)
{
	double lip[3], x0 = 1e9, x1 = -1e9;

	memset(in, 0, sizeof *in);
	in->kind = kind;
	in->rig = r;
	in->channels = img->channels;
	in->width = img->width;
	if (kind == INTERIOR_SOURCE)
		return 0;
	if (r->ninner < 3)
		return averr_set(err, "%s: the rig names no inner-lip contour, "
		    "so the mouth has no inside to draw (--interior source)",
		    name);
	in->poly = malloc((size_t)r->ninner * 2 * sizeof *in->poly);
	in->span = malloc((size_t)img->width * 2 * sizeof *in->span);
	if (in->poly == NULL || in->span == NULL) {
		interior_free(in);
		return averr_set(err, "out of memory");
	}
	contour_of(r, m->xy, in->poly);
	in->area0 = fabs(poly_area(in->poly, r->ninner));
	for (int k = 0; k < r->ninner; k++) {
		x0 = fmin(x0, in->poly[2 * k]);
		x1 = fmax(x1, in->poly[2 * k]);
	}
	in->width0 = x1 - x0;
	lip_colour(img, m, r, lip);
	cavity_colours(in, lip);
	if (kind == INTERIOR_IMAGE && image_load(&in->picture, picture,
	    err) != 0) {
		interior_free(in);
		return -1;
	}
	return 0;
}

/* For each column from x0 to x1, the top and bottom of the polygon
 * there (span[2x] > span[2x+1] when the column misses it). */
static void
column_spans(struct interior *in, int n, int x0, int x1)
{
	const double *p = in->poly;

	for (int x = x0; x <= x1; x++) {
		double top = 1e30, bottom = -1e30;

		for (int k = 0; k < n; k++) {
			const double *a = p + 2 * k, *b = p + 2 * ((k + 1) % n);
			double t, y;

			if ((a[0] > x) == (b[0] > x))
				continue;
			t = (x - a[0]) / (b[0] - a[0]);
			y = a[1] + t * (b[1] - a[1]);
			top = fmin(top, y);
			bottom = fmax(bottom, y);
		}
		in->span[2 * x] = top;
		in->span[2 * x + 1] = bottom;
	}
}

/* The drawn cavity at pixel row y of a column spanning top..bottom:
 * dark at the back, lighter toward the lips, the upper teeth a band of
 * height th under the upper lip, their gaps at the positions u across
 * the mouth. */
static void
drawn_colour(const struct interior *in, double y, double top, double bottom,
    double th, double u, double out[3])
{
	double half = fmax((bottom - top) / 2, 0.5);
	double d = fmin(y - top, bottom - y) / half, s;

	d = d < 0 ? 0 : d > 1 ? 1 : d;
	s = d * d * (3 - 2 * d);
	for (int k = 0; k < 3; k++)
		out[k] = in->edge[k] + (in->back[k] - in->edge[k]) * s;
	if (th > 0 && y - top < th) {
		double v = (y - top) / th;
		double shade = 0.72 + 0.28 * fmin(1, v * 2.5);

		if (v > 0.8)
			shade *= 0.9;
		if (fabs(sin(PI * u * 4.0)) < 0.1)
			shade *= 0.8;
		shade *= 0.8 + 0.2 * (1 - u * u);
		for (int k = 0; k < 3; k++)
			out[k] = in->teeth[k] * shade;
	}
}

/* The picture's colour at (fx, fy) in [0, 1] x [0, 1], bilinear, in the
 * frame's channels. */
static void
picture_colour(const struct interior *in, double fx, double fy,
    double out[3])
{
	const struct image *p = &in->picture;
	double x = fx * (p->width - 1), y = fy * (p->height - 1);
	int x0 = (int)floor(x), y0 = (int)floor(y);
	int x1 = x0 + 1 < p->width ? x0 + 1 : x0;
	int y1 = y0 + 1 < p->height ? y0 + 1 : y0;
	double tx = x - x0, ty = y - y0;
	int c = p->channels;

	for (int k = 0; k < 3; k++) {
		int kk = c == 1 ? 0 : k;
		const uint8_t *px = p->px;
		double a = px[((size_t)y0 * p->width + x0) * c + kk];
		double b = px[((size_t)y0 * p->width + x1) * c + kk];
		double e = px[((size_t)y1 * p->width + x0) * c + kk];
		double f = px[((size_t)y1 * p->width + x1) * c + kk];

		out[k] = (a * (1 - tx) + b * tx) * (1 - ty) +
		    (e * (1 - tx) + f * tx) * ty;
	}
	if (in->channels == 1 && c == 3)
		out[0] = 0.299 * out[0] + 0.587 * out[1] + 0.114 * out[2];
}

/* Blend colour col into pixel px by alpha. */
static void
blend(uint8_t *px, int channels, const double col[3], double alpha)
{
	for (int k = 0; k < channels; k++) {
		double v = px[k] + (col[k] - px[k]) * alpha;

		px[k] = (uint8_t)(v < 0 ? 0 : v > 255 ? 255 : lround(v));
	}
}

void
interior_draw(struct interior *in, const double *xy, const double *p,
    struct image *frame)
{
	const struct rig *r = in->rig;
	double alpha, bx0 = 1e30, bx1 = -1e30, by0 = 1e30, by1 = -1e30, th0;
	int n = r->ninner, x0, x1;

	if (in->kind == INTERIOR_SOURCE)
		return;
	contour_of(r, xy, in->poly);
	alpha = (fabs(poly_area(in->poly, n)) - in->area0) /
	    fmax(in->width0 * INTERIOR_FADE_PX, 1);
	if (!(alpha > 0))
		return;
	alpha = alpha > 1 ? 1 : alpha;
	for (int k = 0; k < n; k++) {
		bx0 = fmin(bx0, in->poly[2 * k]);
		bx1 = fmax(bx1, in->poly[2 * k]);
		by0 = fmin(by0, in->poly[2 * k + 1]);
		by1 = fmax(by1, in->poly[2 * k + 1]);
	}
	x0 = (int)ceil(fmax(bx0, 0));
	x1 = (int)floor(fmin(bx1, frame->width - 1));
	if (x0 > x1)
		return;
	column_spans(in, n, x0, x1);
	/* The teeth show more as the upper lip rises. */
	th0 = 0.06 * in->width0 + 0.6 * (p[1] - r->neutral[1]) * r->scale;
	for (int x = x0; x <= x1; x++) {
		double top = in->span[2 * x], bottom = in->span[2 * x + 1];
		double u = (x - (bx0 + bx1) / 2) / fmax((bx1 - bx0) / 2, 1);
		double arch = 1 - u * u / 0.49;
		double th = arch > 0 ? fmin(0.4 * (bottom - top), th0) *
		    sqrt(arch) : 0;
		/* A mouth barely open shows no teeth yet. */
		double show = fmin(1, (bottom - top) / fmax(0.1 * in->width0,
		    1));

		if (top > bottom)
			continue;
		th *= show * show;
		for (int y = (int)ceil(fmax(top, 0)); y <= bottom &&
		    y < frame->height; y++) {
			double col[3] = { 0, 0, 0 };

			/* A pixel centre inside the opening is one no lip
			 * triangle covers: the layer replaces it whole. */
			if (in->kind == INTERIOR_DRAWN)
				drawn_colour(in, y, top, bottom, th, u, col);
			else if (in->kind == INTERIOR_IMAGE)
				picture_colour(in, (x - bx0) / fmax(bx1 - bx0,
				    1), (y - by0) / fmax(by1 - by0, 1), col);
			blend(frame->px + ((size_t)y * frame->width + x) *
			    frame->channels, frame->channels, col, alpha);
		}
	}
}

void
interior_free(struct interior *in)
{
	image_free(&in->picture);
	free(in->poly);
	free(in->span);
	in->poly = in->span = NULL;
}
