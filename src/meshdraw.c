/* meshdraw.c: a picture of a face's mesh, numbered, over its image. */
#include "config.h"

#include "meshdraw.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "font.h"
#include "resample.h"

/* The width the picture aims at, and the largest enlargement. */
#define MESHDRAW_WIDTH 720
#define MESHDRAW_MAX_ZOOM 8
#define MESHDRAW_MAX_CROP_ZOOM 32

static void
put(struct image *img, int x, int y, const uint8_t rgb[3])
{
	if (x < 0 || y < 0 || x >= img->width || y >= img->height)
		return;
	memcpy(img->px + ((size_t)y * img->width + x) * 3, rgb, 3);
}

static void
line(struct image *img, double x0, double y0, double x1, double y1,
    const uint8_t rgb[3])
{
	int n = (int)ceil(fmax(fabs(x1 - x0), fabs(y1 - y0))) + 1;

	for (int k = 0; k <= n; k++) {
		double t = (double)k / n;

		put(img, (int)lround(x0 + (x1 - x0) * t),
		    (int)lround(y0 + (y1 - y0) * t), rgb);
	}
}

/* The dot's colour for a vertex of this role. */
static const uint8_t *
role_colour(const char *role)
{
	static const uint8_t red[3] = { 235, 40, 40 };
	static const uint8_t orange[3] = { 255, 150, 0 };
	static const uint8_t cyan[3] = { 0, 210, 255 };
	static const uint8_t green[3] = { 60, 220, 60 };

	if (strstr(role, "corner") != NULL)
		return red;
	if (strstr(role, "inner") != NULL)
		return cyan;
	if (strstr(role, "fixed") != NULL)
		return green;
	return orange;
}

/* The part (x0, y0, w, h) of the image enlarged by zoom, dimmed a
 * little, as RGB. */
static int
backdrop(const struct image *img, const int crop[4], int zoom,
    struct image *out, struct averr *err)
{
	struct resampler rs;
	struct image part, big;
	int w = crop[2] * zoom, h = crop[3] * zoom, c = img->channels;

	if (image_init(&part, crop[2], crop[3], c, err) != 0)
		return -1;
	for (int y = 0; y < crop[3]; y++)
		memcpy(part.px + (size_t)y * crop[2] * c, img->px +
		    ((size_t)(y + crop[1]) * img->width + crop[0]) * c,
		    (size_t)crop[2] * c);
	if (resample_init(&rs, crop[2], crop[3], w, h, c, err) != 0) {
		image_free(&part);
		return -1;
	}
	if (image_init(&big, w, h, c, err) != 0 ||
	    image_init(out, w, h, 3, err) != 0) {
		image_free(&big);
		image_free(&part);
		resample_free(&rs);
		return -1;
	}
	resample_run(&rs, &part, &big);
	for (size_t i = 0; i < (size_t)w * h; i++)
		for (int k = 0; k < 3; k++)
			out->px[i * 3 + k] = (uint8_t)(big.px[i *
			    big.channels + (big.channels == 1 ? 0 : k)] * 4 / 5);
	image_free(&big);
	image_free(&part);
	resample_free(&rs);
	return 0;
}

/* The half side of a vertex's dot, in picture pixels. */
#define DOT 2

static int
boxes_meet(int ax, int ay, int aw, int ah, int bx, int by, int bw, int bh)
{
	return ax < bx + bw && bx < ax + aw && ay < by + bh && by < ay + ah;
}

/*
 * Where vertex v's number (w x h pixels) goes: beside its dot at (x, y)
 * on the side its role prefers (lower lips below, the rest above), or,
 * when that box would cover another number, a dot or the picture's
 * edge, the first free place on rings further out. placed holds the
 * boxes already given (n of them); dots the picture positions of all
 * the vertices.
 */
static void
place_label(const struct image *pic, int x, int y, int w, int h, int below,
    const struct meshdraw_label *placed, int n, const int *dots, int nverts,
    struct meshdraw_label *out)
{
	/* Candidate offsets of the box's top left from the dot, in units
	 * of the box: right-above, right-below, left-above, left-below,
	 * straight above, straight below, then the same further out. */
	static const double cand[][2] = {
		{ 0.2, -1.2 }, { 0.2, 0.3 }, { -1.2, -1.2 }, { -1.2, 0.3 },
		{ -0.5, -1.5 }, { -0.5, 0.7 }, { 1.0, -0.5 }, { -2.0, -0.5 },
	};
	int first = 1;

	for (int ring = 0; ring < 6; ring++)
		for (size_t k = 0; k < sizeof cand / sizeof cand[0]; k++) {
			int kk = below ? (int)(k ^ 1) : (int)k;
			double f = 1 + 1.2 * ring;
			int bx = x + (int)lround(cand[kk][0] * w * f +
			    (cand[kk][0] > 0 ? DOT + 1 : -(DOT + 1)));
			int by = y + (int)lround(cand[kk][1] * h * f);
			int ok = bx >= 0 && by >= 0 && bx + w <= pic->width &&
			    by + h <= pic->height;

			if (first) {
				out->x = bx;
				out->y = by;
				first = 0;
			}
			for (int i = 0; ok && i < n; i++)
				if (placed[i].w > 0 && boxes_meet(bx, by, w, h,
				    placed[i].x - 1, placed[i].y - 1,
				    placed[i].w + 2, placed[i].h + 2))
					ok = 0;
			for (int i = 0; ok && i < nverts; i++)
				if (boxes_meet(bx, by, w, h,
				    dots[2 * i] - DOT - 1,
				    dots[2 * i + 1] - DOT - 1,
				    2 * DOT + 3, 2 * DOT + 3))
					ok = 0;
			if (ok) {
				out->x = bx;
				out->y = by;
				return;
			}
		}
}

/* Draw the mesh over the picture pic of the part of the image from
 * (ox, oy) enlarged zoom times, its numbers placed apart. */
static void
draw_mesh(struct image *pic, const struct mesh *m, const struct rig *r,
    double ox, double oy, int zoom, struct meshdraw_label *labels,
    int *dots)
{
	static const uint8_t yellow[3] = { 250, 220, 40 };
	static const uint8_t grey[3] = { 200, 200, 200 };
	int fs = pic->width >= 600 ? 2 : 1;

	/* Pixel centres are at (x - ox + 0.5) * zoom - 0.5 in the
	 * picture. */
#define ZX(v) (((v) - ox + 0.5) * zoom - 0.5)
#define ZY(v) (((v) - oy + 0.5) * zoom - 0.5)
	for (int t = 0; t < m->ntris; t++)
		for (int k = 0; k < 3; k++) {
			const double *a = m->xy + 2 * m->tri[3 * t + k];
			const double *b = m->xy + 2 * m->tri[3 * t +
			    (k + 1) % 3];

			line(pic, ZX(a[0]), ZY(a[1]), ZX(b[0]), ZY(b[1]),
			    yellow);
		}
	for (int v = 0; v < m->nverts; v++) {
		dots[2 * v] = (int)lround(ZX(m->xy[2 * v]));
		dots[2 * v + 1] = (int)lround(ZY(m->xy[2 * v + 1]));
	}
	for (int v = 0; v < m->nverts; v++) {
		const char *role = rig_vertex_role(r, v);
		int x = dots[2 * v], y = dots[2 * v + 1];
		struct meshdraw_label *lb = &labels[v];
		char num[16];

		lb->vertex = v;
		lb->w = 0;
		if (x < 0 || y < 0 || x >= pic->width || y >= pic->height)
			continue;
		snprintf(num, sizeof num, "%d", v + 1);
		lb->w = font_text_width(num, fs) + 2;
		lb->h = FONT_H * fs + 2;
		place_label(pic, x, y, lb->w, lb->h,
		    strstr(role, "lower") != NULL, labels, v, dots, m->nverts,
		    lb);
		/* A number placed away from its dot gets a line to it. */
		if (abs(lb->x + lb->w / 2 - x) > lb->w + DOT + 2 ||
		    abs(lb->y + lb->h / 2 - y) > lb->h + DOT + 2)
			line(pic, x, y, lb->x + lb->w / 2, lb->y + lb->h / 2,
			    grey);
	}
	for (int v = 0; v < m->nverts; v++) {
		const uint8_t *c = role_colour(rig_vertex_role(r, v));
		const struct meshdraw_label *lb = &labels[v];
		char num[16];

		for (int dy = -DOT; dy <= DOT; dy++)
			for (int dx = -DOT; dx <= DOT; dx++)
				put(pic, dots[2 * v] + dx, dots[2 * v + 1] + dy,
				    c);
		if (lb->w == 0)
			continue;
		snprintf(num, sizeof num, "%d", v + 1);
		/* A dark outline, then the number in white. */
		for (int dy = -1; dy <= 1; dy++)
			for (int dx = -1; dx <= 1; dx++)
				font_draw(pic, lb->x + 1 + dx, lb->y + 1 + dy,
				    num, fs, 0);
		font_draw(pic, lb->x + 1, lb->y + 1, num, fs, 255);
	}
#undef ZX
#undef ZY
}

/* The enlargement that brings w x h to about MESHDRAW_WIDTH wide, from
 * 1 to most, within the largest image. */
static int
sheet_zoom(int w, int h, int most)
{
	int zoom = (MESHDRAW_WIDTH + w - 1) / w;

	zoom = zoom < 1 ? 1 : zoom > most ? most : zoom;
	while (zoom > 1 && (w * zoom > IMAGE_MAX_SIDE ||
	    h * zoom > IMAGE_MAX_SIDE))
		zoom--;
	return zoom;
}

static int
sheet_of(const struct image *img, const struct mesh *m, const struct rig *r,
    const int crop[4], int most, struct image *out,
    struct meshdraw_label *labels, struct averr *err)
{
	int zoom = sheet_zoom(crop[2], crop[3], most), rc;
	struct meshdraw_label *lb = labels;
	int *dots;

	if (lb == NULL)
		lb = malloc(sizeof *lb * (size_t)(m->nverts > 0 ? m->nverts : 1));
	dots = malloc(sizeof *dots * 2 * (size_t)(m->nverts > 0 ? m->nverts :
	    1));
	if (lb == NULL || dots == NULL) {
		if (lb != labels)
			free(lb);
		free(dots);
		return averr_set(err, "out of memory");
	}
	rc = backdrop(img, crop, zoom, out, err);
	if (rc == 0)
		draw_mesh(out, m, r, crop[0], crop[1], zoom, lb, dots);
	if (lb != labels)
		free(lb);
	free(dots);
	return rc;
}

int
meshdraw_sheet(const struct image *img, const struct mesh *m,
    const struct rig *r, struct image *out, struct averr *err)
{
	int whole[4] = { 0, 0, img->width, img->height };

	return sheet_of(img, m, r, whole, MESHDRAW_MAX_ZOOM, out, NULL, err);
}

int
meshdraw_sheet_crop(const struct image *img, const struct mesh *m,
    const struct rig *r, const int crop[4], struct image *out,
    struct meshdraw_label *labels, struct averr *err)
{
	int c[4];

	c[0] = crop[0] < 0 ? 0 : crop[0];
	c[1] = crop[1] < 0 ? 0 : crop[1];
	c[2] = (crop[0] + crop[2] > img->width ? img->width : crop[0] +
	    crop[2]) - c[0];
	c[3] = (crop[1] + crop[3] > img->height ? img->height : crop[1] +
	    crop[3]) - c[1];
	if (c[2] < 1 || c[3] < 1)
		return averr_set(err, "the crop %d,%d,%d,%d is outside the "
		    "%d x %d image", crop[0], crop[1], crop[2], crop[3],
		    img->width, img->height);
	return sheet_of(img, m, r, c, MESHDRAW_MAX_CROP_ZOOM, out, labels,
	    err);
}

void
meshdraw_mouth_box(const struct mesh *m, const struct rig *r, int width,
    int height, int box[4])
{
	double x0 = 1e30, y0 = 1e30, x1 = -1e30, y1 = -1e30, mx, my;
	int any = 0;

	for (int pass = 0; pass < 2 && !any; pass++)
		for (int v = 0; v < m->nverts; v++) {
			if (pass == 0 && strstr(rig_vertex_role(r, v),
			    "fixed") != NULL)
				continue;
			x0 = fmin(x0, m->xy[2 * v]);
			x1 = fmax(x1, m->xy[2 * v]);
			y0 = fmin(y0, m->xy[2 * v + 1]);
			y1 = fmax(y1, m->xy[2 * v + 1]);
			any = 1;
		}
	mx = (x1 - x0) / 4 + 2;
	my = fmax((y1 - y0) / 4, (x1 - x0) / 8) + 2;
	box[0] = (int)fmax(0, floor(x0 - mx));
	box[1] = (int)fmax(0, floor(y0 - my));
	box[2] = (int)fmin(width, ceil(x1 + mx) + 1) - box[0];
	box[3] = (int)fmin(height, ceil(y1 + my) + 1) - box[1];
}

int
meshdraw_parse_crop(const char *text, int box[4], int *is_mouth)
{
	const char *p = text;

	*is_mouth = strcmp(text, "mouth") == 0;
	if (*is_mouth)
		return 0;
	for (int k = 0; k < 4; k++) {
		char *end;
		long v = strtol(p, &end, 10);

		if (end == p || v < 0 || v > IMAGE_MAX_SIDE ||
		    (k >= 2 && v < 1) || *end != (k < 3 ? ',' : '\0'))
			return -1;
		box[k] = (int)v;
		p = end + 1;
	}
	return 0;
}
