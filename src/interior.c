/* interior.c: what an open mouth shows inside its inner-lip contour. */
#include "config.h"

#include "interior.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

/* The mean opening, in pixels across the mouth's width, over which the
 * interior fades in. */
#define INTERIOR_FADE_PX 1.0

/* A neutral opening whose area is more than this share of the square of
 * the mouth's width is the photo's own (a mouth open at rest). */
#define INTERIOR_OPEN_AT_REST 0.04

/* The teeth: no band thinner than TEETH_MIN_PX, and none at all unless
 * it spans TEETH_MIN_COLUMNS pixel columns, so a small opening never
 * shows specks of white. */
#define TEETH_MIN_PX 2.0
#define TEETH_MIN_COLUMNS 4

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

/* The top and bottom of the contour poly (n points) at column x, in
 * *top and *bottom; 0 when the column misses it. */
static int
contour_span(const double *poly, int n, double x, double *top, double *bottom)
{
	double t0 = 1e30, b0 = -1e30;

	for (int k = 0; k < n; k++) {
		const double *a = poly + 2 * k, *b = poly + 2 * ((k + 1) % n);
		double y;

		if ((a[0] > x) == (b[0] > x))
			continue;
		y = a[1] + (x - a[0]) / (b[0] - a[0]) * (b[1] - a[1]);
		t0 = fmin(t0, y);
		b0 = fmax(b0, y);
	}
	*top = t0;
	*bottom = b0;
	return t0 <= b0;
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

/* Over the pixels inside the neutral opening poly0 of img: with hist,
 * count their brightness into it; else add the colours of those whose
 * brightness is from lo to hi into sum. The pixels counted. */
static int
opening_pixels(const struct interior *in, const struct image *img,
    int *hist, int lo, int hi, double sum[3])
{
	int n = in->rig->ninner, c = img->channels, count = 0;
	double x0 = 1e30, x1 = -1e30;

	for (int k = 0; k < n; k++) {
		x0 = fmin(x0, in->poly0[2 * k]);
		x1 = fmax(x1, in->poly0[2 * k]);
	}
	for (int x = (int)ceil(fmax(x0, 0)); x <= x1 && x < img->width; x++) {
		double top, bottom;

		if (!contour_span(in->poly0, n, x, &top, &bottom))
			continue;
		for (int y = (int)ceil(fmax(top, 0)); y <= bottom &&
		    y < img->height; y++) {
			const uint8_t *p = img->px + ((size_t)y * img->width +
			    x) * c;
			int luma = c == 1 ? p[0] : (299 * p[0] + 587 * p[1] +
			    114 * p[2]) / 1000;

			if (hist != NULL) {
				hist[luma]++;
			} else if (luma >= lo && luma <= hi) {
				for (int k = 0; k < 3; k++)
					sum[k] += p[c == 1 ? 0 : k];
			} else {
				continue;
			}
			count++;
		}
	}
	return count;
}

/* For a photo open at rest: the cavity's back the mean of the darkest
 * quarter of the pixels inside its own opening, its edge halfway to the
 * drawn edge, and the teeth the mean of the brightest quarter, so what
 * the animation opens matches the mouth's own inside. */
static void
own_cavity_colours(struct interior *in, const struct image *img)
{
	int hist[256] = { 0 }, count, cut, seen = 0, taken;
	double sum[3] = { 0, 0, 0 };

	count = opening_pixels(in, img, hist, 0, 0, NULL);
	if (count < 4)
		return;
	for (cut = 0; cut < 255 && (seen += hist[cut]) < count / 4; cut++)
		;
	taken = opening_pixels(in, img, NULL, 0, cut, sum);
	if (taken > 0)
		for (int k = 0; k < 3; k++) {
			in->back[k] = sum[k] / taken;
			in->edge[k] = 0.5 * in->back[k] + 0.5 * in->edge[k];
		}
	seen = 0;
	for (cut = 255; cut > 0 && (seen += hist[cut]) < count / 4; cut--)
		;
	memset(sum, 0, sizeof sum);
	taken = opening_pixels(in, img, NULL, cut, 255, sum);
	if (taken > 0)
		for (int k = 0; k < 3; k++)
			in->teeth[k] = sum[k] / taken;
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
	if (in->poly == NULL) {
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
	if (in->area0 > INTERIOR_OPEN_AT_REST * in->width0 * in->width0) {
		in->poly0 = malloc((size_t)r->ninner * 2 * sizeof *in->poly0);
		if (in->poly0 == NULL) {
			interior_free(in);
			return averr_set(err, "out of memory");
		}
		memcpy(in->poly0, in->poly, (size_t)r->ninner * 2 *
		    sizeof *in->poly0);
	}
	lip_colour(img, m, r, lip);
	cavity_colours(in, lip);
	if (in->poly0 != NULL)
		own_cavity_colours(in, img);
	if (kind == INTERIOR_IMAGE && image_load(&in->picture, picture,
	    in->warning, err) != 0) {
		interior_free(in);
		return -1;
	}
	return 0;
}

/* Columns are sampled this many times across each pixel, so the
 * opening's left and right ends and its sloping edges are antialiased
 * as well as its top and bottom (which are exact per sample). */
#define INTERIOR_SUBCOLUMNS 4

/* The length of [a0, a1] inside [b0, b1] (0 when they miss). */
static double
overlap(double a0, double a1, double b0, double b1)
{
	double d = fmin(a1, b1) - fmax(a0, b0);

	return d > 0 ? d : 0;
}

/* What the drawn cavity needs across the opening: its box, the height
 * of the teeth under the upper lip where the mouth opens most, and
 * whether teeth show at all. */
struct cavity {
	double bx0, bx1, by0, by1;	/* the opening's box, px */
	double th0;			/* the teeth's full height, px */
	double gap;			/* the gap lines' half width, px */
	double tx0, tx1;		/* the columns with teeth, px */
	int teeth;			/* 0: too small an opening for teeth */
};

/* The teeth band's height at sample column x whose opening spans
 * top..bottom: an arch across the mouth, growing as the mouth opens
 * (none while it is barely open). */
static double
teeth_height(const struct interior *in, const struct cavity *cv, double x,
    double top, double bottom)
{
	double u = (x - (cv->bx0 + cv->bx1) / 2) /
	    fmax((cv->bx1 - cv->bx0) / 2, 1);
	double arch = 1 - u * u / 0.49;
	double show = fmin(1, (bottom - top) / fmax(0.1 * in->width0, 1));
	double th;

	if (arch <= 0)
		return 0;
	th = fmin(0.4 * (bottom - top), cv->th0) * sqrt(arch) * show * show;
	/* A band thinner than this would be flecks of white, not teeth. */
	return th < TEETH_MIN_PX ? 0 : th;
}

/* Where the gaps between the teeth are, as shares of the opening's half
 * width from its middle: the incisors wide, the teeth beside them
 * narrower, as teeth are. */
static const double teeth_gaps[] = { 0, 0.22, 0.40, 0.55 };

/* The shade of the teeth at (x, v): v from 0 under the upper lip to 1
 * at their edge; the lip's shadow at their root, a darker edge, thin
 * gaps between the teeth, and less light toward the corners. A gap
 * closer than TEETH_MIN_COLUMNS to the end of the band is left out, so
 * the last tooth is never a sliver. */
static double
teeth_shade(const struct cavity *cv, double x, double v)
{
	double mid = (cv->bx0 + cv->bx1) / 2;
	double half = fmax((cv->bx1 - cv->bx0) / 2, 1);
	double u = (x - mid) / half;
	double shade = 0.85 + 0.15 * fmin(1, v * 2.5), d = 1e9;

	if (v > 0.8)
		shade *= 0.9 + 0.1 * (1 - v) / 0.2;
	for (size_t k = 0; k < sizeof teeth_gaps / sizeof teeth_gaps[0]; k++)
		for (int side = -1; side <= 1; side += 2) {
			double g = mid + side * teeth_gaps[k] * half;

			if (g - cv->tx0 < TEETH_MIN_COLUMNS ||
			    cv->tx1 - g < TEETH_MIN_COLUMNS)
				continue;
			d = fmin(d, fabs(x - g));
		}
	shade *= 1 - 0.3 * exp(-d * d / (2 * cv->gap * cv->gap));
	return shade * (0.8 + 0.2 * (1 - u * u));
}

/* The pixel columns from x0 to x1 that show teeth: their first and
 * last in cv->tx0 and cv->tx1; whether there are at least
 * TEETH_MIN_COLUMNS of them (fewer would be an isolated speck). */
static int
teeth_extent(const struct interior *in, struct cavity *cv, int x0, int x1)
{
	int n = 0;

	cv->tx0 = 1e30;
	cv->tx1 = -1e30;
	for (int x = x0; x <= x1; x++) {
		double top, bottom;

		if (!contour_span(in->poly, in->rig->ninner, x, &top, &bottom) ||
		    teeth_height(in, cv, x, top, bottom) <= 0)
			continue;
		cv->tx0 = fmin(cv->tx0, x);
		cv->tx1 = fmax(cv->tx1, x);
		n++;
	}
	return n >= TEETH_MIN_COLUMNS;
}

/* The colour of the cavity (not the teeth) at row y of a sample column
 * spanning top..bottom: dark at the back, lighter toward the lips. */
static void
cavity_colour(const struct interior *in, double y, double top, double bottom,
    double out[3])
{
	double half = fmax((bottom - top) / 2, 0.5);
	double d = fmin(y - top, bottom - y) / half, s;

	d = d < 0 ? 0 : d > 1 ? 1 : d;
	s = d * d * (3 - 2 * d);
	for (int k = 0; k < 3; k++)
		out[k] = in->edge[k] + (in->back[k] - in->edge[k]) * s;
}

/* The picture's colour at (fx, fy) in [0, 1] x [0, 1] (clamped there:
 * a pixel at the opening's edge lies partly outside its box), bilinear,
 * in the frame's channels. */
static void
picture_colour(const struct interior *in, double fx, double fy,
    double out[3])
{
	const struct image *p = &in->picture;
	double x = fmin(fmax(fx, 0), 1) * (p->width - 1);
	double y = fmin(fmax(fy, 0), 1) * (p->height - 1);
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

/* Add to sum the colour of the layer over [y - 0.5, y + 0.5] of one
 * sample column at x spanning top..bottom, weighted by how much of the
 * pixel it covers; return that coverage (0 to 1). */
static double
sample_colour(const struct interior *in, const struct cavity *cv, double x,
    int y, double top, double bottom, double sum[3])
{
	double cover = overlap(top, bottom, y - 0.5, y + 0.5), col[3];
	double th, tcover, t0, b0;

	/* A photo open at rest keeps its own opening: only the part of the
	 * pixel outside it is the layer's, the teeth where the upper lip
	 * rose above it, the cavity where the jaw dropped below. */
	if (in->poly0 != NULL && in->kind == INTERIOR_DRAWN &&
	    contour_span(in->poly0, in->rig->ninner, x, &t0, &b0)) {
		double above = overlap(top, fmin(bottom, t0), y - 0.5, y + 0.5);
		double below = overlap(fmax(top, b0), bottom, y - 0.5, y + 0.5);

		cavity_colour(in, y, top, bottom, col);
		for (int k = 0; k < 3; k++)
			sum[k] += in->teeth[k] * above + col[k] * below;
		return above + below;
	}
	if (in->poly0 != NULL && contour_span(in->poly0, in->rig->ninner, x,
	    &t0, &b0))
		cover -= overlap(fmax(top, t0), fmin(bottom, b0), y - 0.5,
		    y + 0.5);
	if (cover <= 1e-12)
		return 0;
	if (in->kind == INTERIOR_BLACK) {
		return cover;
	} else if (in->kind == INTERIOR_IMAGE) {
		picture_colour(in, (x - cv->bx0) / fmax(cv->bx1 - cv->bx0, 1),
		    (y - cv->by0) / fmax(cv->by1 - cv->by0, 1), col);
		for (int k = 0; k < 3; k++)
			sum[k] += col[k] * cover;
		return cover;
	}
	th = cv->teeth ? teeth_height(in, cv, x, top, bottom) : 0;
	tcover = th > 0 ? overlap(top, top + th, y - 0.5, y + 0.5) : 0;
	cavity_colour(in, y, top, bottom, col);
	for (int k = 0; k < 3; k++)
		sum[k] += col[k] * (cover - tcover);
	if (tcover > 0) {
		double v = fmin(fmax((y - top) / th, 0), 1);
		double shade = teeth_shade(cv, x, v);

		for (int k = 0; k < 3; k++)
			sum[k] += in->teeth[k] * shade * tcover;
	}
	return cover;
}

void
interior_draw(struct interior *in, const double *xy, const double *p,
    struct image *frame)
{
	const struct rig *r = in->rig;
	const int S = INTERIOR_SUBCOLUMNS;
	struct cavity cv = { 1e30, -1e30, 1e30, -1e30, 0, 0, 0, 0, 0 };
	double alpha;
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
		cv.bx0 = fmin(cv.bx0, in->poly[2 * k]);
		cv.bx1 = fmax(cv.bx1, in->poly[2 * k]);
		cv.by0 = fmin(cv.by0, in->poly[2 * k + 1]);
		cv.by1 = fmax(cv.by1, in->poly[2 * k + 1]);
	}
	/* Every pixel the opening touches, not only those whose centre it
	 * holds: the edge pixels take the share it covers. */
	x0 = (int)fmax(floor(cv.bx0 + 0.5), 0);
	x1 = (int)fmin(ceil(cv.bx1 - 0.5), frame->width - 1);
	if (x0 > x1)
		return;
	/* The teeth show more as the upper lip rises. */
	cv.th0 = 0.06 * in->width0 + 0.6 * (p[1] - r->neutral[1]) * r->scale;
	cv.gap = fmax(0.004 * in->width0, 0.35);
	/* A photo open at rest shows its own teeth; what opens beyond them
	 * is the cavity. */
	cv.teeth = in->kind == INTERIOR_DRAWN && in->poly0 == NULL &&
	    teeth_extent(in, &cv, x0, x1);
	for (int x = x0; x <= x1; x++) {
		double top[INTERIOR_SUBCOLUMNS], bottom[INTERIOR_SUBCOLUMNS];
		double ymin = 1e30, ymax = -1e30;
		int hit = 0;

		for (int s = 0; s < S; s++) {
			double xs = x - 0.5 + (s + 0.5) / S;

			if (!contour_span(in->poly, n, xs, &top[s], &bottom[s])) {
				top[s] = 1;
				bottom[s] = 0;
				continue;
			}
			ymin = fmin(ymin, top[s]);
			ymax = fmax(ymax, bottom[s]);
			hit = 1;
		}
		if (!hit)
			continue;
		for (int y = (int)fmax(floor(ymin + 0.5), 0);
		    y <= (int)ceil(ymax - 0.5) && y < frame->height; y++) {
			double sum[3] = { 0, 0, 0 }, cover = 0;

			for (int s = 0; s < S; s++)
				if (top[s] <= bottom[s])
					cover += sample_colour(in, &cv,
					    x - 0.5 + (s + 0.5) / S, y, top[s],
					    bottom[s], sum);
			if (cover <= 0)
				continue;
			for (int k = 0; k < 3; k++)
				sum[k] /= cover;
			blend(frame->px + ((size_t)y * frame->width + x) *
			    frame->channels, frame->channels, sum,
			    alpha * cover / S);
		}
	}
}

void
interior_free(struct interior *in)
{
	image_free(&in->picture);
	free(in->poly);
	free(in->poly0);
	in->poly = in->poly0 = NULL;
}
