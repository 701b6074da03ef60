/* meshdraw.c: a picture of a face's mesh, numbered, over its image. */
#include "config.h"

#include "meshdraw.h"

#include <math.h>
#include <stdio.h>
#include <string.h>

#include "font.h"
#include "resample.h"

/* The width the picture aims at, and the largest enlargement. */
#define MESHDRAW_WIDTH 720
#define MESHDRAW_MAX_ZOOM 8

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

/* The image enlarged by zoom, dimmed a little, as RGB. */
static int
backdrop(const struct image *img, int zoom, struct image *out,
    struct averr *err)
{
	struct resampler rs;
	struct image big;
	int w = img->width * zoom, h = img->height * zoom;

	if (resample_init(&rs, img->width, img->height, w, h, img->channels,
	    err) != 0)
		return -1;
	if (image_init(&big, w, h, img->channels, err) != 0 ||
	    image_init(out, w, h, 3, err) != 0) {
		image_free(&big);
		resample_free(&rs);
		return -1;
	}
	resample_run(&rs, img, &big);
	for (size_t i = 0; i < (size_t)w * h; i++)
		for (int k = 0; k < 3; k++)
			out->px[i * 3 + k] = (uint8_t)(big.px[i *
			    big.channels + (big.channels == 1 ? 0 : k)] * 4 / 5);
	image_free(&big);
	resample_free(&rs);
	return 0;
}

int
meshdraw_sheet(const struct image *img, const struct mesh *m,
    const struct rig *r, struct image *out, struct averr *err)
{
	static const uint8_t yellow[3] = { 250, 220, 40 };
	int zoom = (MESHDRAW_WIDTH + img->width - 1) / img->width;
	int fs;

	zoom = zoom < 1 ? 1 : zoom > MESHDRAW_MAX_ZOOM ? MESHDRAW_MAX_ZOOM :
	    zoom;
	while (zoom > 1 && (img->width * zoom > IMAGE_MAX_SIDE ||
	    img->height * zoom > IMAGE_MAX_SIDE))
		zoom--;
	if (backdrop(img, zoom, out, err) != 0)
		return -1;
	fs = out->width >= 600 ? 2 : 1;
	/* Pixel centres are at (x + 0.5) * zoom - 0.5 in the picture. */
#define Z(v) (((v) + 0.5) * zoom - 0.5)
	for (int t = 0; t < m->ntris; t++)
		for (int k = 0; k < 3; k++) {
			const double *a = m->xy + 2 * m->tri[3 * t + k];
			const double *b = m->xy + 2 * m->tri[3 * t +
			    (k + 1) % 3];

			line(out, Z(a[0]), Z(a[1]), Z(b[0]), Z(b[1]), yellow);
		}
	for (int v = 0; v < m->nverts; v++) {
		const char *role = rig_vertex_role(r, v);
		const uint8_t *c = role_colour(role);
		int x = (int)lround(Z(m->xy[2 * v]));
		int y = (int)lround(Z(m->xy[2 * v + 1]));
		/* Lower-lip numbers below their dot, the others above. */
		int ty = strstr(role, "lower") != NULL ? y + 4 :
		    y - 3 - FONT_H * fs;
		char num[16];

		for (int dy = -2; dy <= 2; dy++)
			for (int dx = -2; dx <= 2; dx++)
				put(out, x + dx, y + dy, c);
		snprintf(num, sizeof num, "%d", v + 1);
		/* A dark outline, then the number in white. */
		for (int dy = -1; dy <= 1; dy++)
			for (int dx = -1; dx <= 1; dx++)
				font_draw(out, x + 4 + dx, ty + dy, num, fs, 0);
		font_draw(out, x + 4, ty, num, fs, 255);
	}
#undef Z
	return 0;
}
