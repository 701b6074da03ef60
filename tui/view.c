/* view.c: the part of a face's image a screen shows, zoomed and panned. */
#include "config.h"

#include "view.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "draw.h"
#include "meshdraw.h"

/* The box from the zoom and the middle, kept inside the image. */
static void
view_box(struct tui_view *v)
{
	int vw = (int)ceil(v->w / v->zoom), vh = (int)ceil(v->h / v->zoom);

	vw = vw < 2 ? 2 : vw > v->w ? v->w : vw;
	vh = vh < 2 ? 2 : vh > v->h ? v->h : vh;
	v->box[0] = (int)lround(v->cx - vw / 2.0);
	v->box[1] = (int)lround(v->cy - vh / 2.0);
	v->box[0] = v->box[0] < 0 ? 0 : v->box[0] + vw > v->w ? v->w - vw :
	    v->box[0];
	v->box[1] = v->box[1] < 0 ? 0 : v->box[1] + vh > v->h ? v->h - vh :
	    v->box[1];
	v->box[2] = vw;
	v->box[3] = vh;
}

static double
clamp_zoom(double z)
{
	return z < 1 ? 1 : z > VIEW_ZOOM_MAX ? VIEW_ZOOM_MAX : z;
}

void
view_fit(struct tui_view *v, int w, int h)
{
	v->w = w;
	v->h = h;
	v->zoom = 1;
	v->cx = w / 2.0;
	v->cy = h / 2.0;
	view_box(v);
}

void
view_mouth(struct tui_view *v, const struct mesh *m, const struct rig *r,
    int w, int h, double least)
{
	int box[4];
	double z;

	meshdraw_mouth_box(m, r, w, h, box);
	z = fmin((double)w / box[2], (double)h / box[3]);
	if (z < least) {
		view_fit(v, w, h);
		return;
	}
	v->w = w;
	v->h = h;
	v->zoom = clamp_zoom(z);
	v->cx = box[0] + box[2] / 2.0;
	v->cy = box[1] + box[3] / 2.0;
	view_box(v);
}

void
view_zoom(struct tui_view *v, double factor, double x, double y)
{
	v->zoom = clamp_zoom(v->zoom * factor);
	v->cx = x;
	v->cy = y;
	view_box(v);
}

void
view_pan(struct tui_view *v, double fx, double fy)
{
	v->cx = v->box[0] + v->box[2] / 2.0 + fx * v->box[2];
	v->cy = v->box[1] + v->box[3] / 2.0 + fy * v->box[3];
	view_box(v);
}

void
view_follow(struct tui_view *v, double x, double y)
{
	if (x >= v->box[0] && x < v->box[0] + v->box[2] && y >= v->box[1] &&
	    y < v->box[1] + v->box[3])
		return;
	v->cx = x;
	v->cy = y;
	view_box(v);
}

int
view_zoomed(const struct tui_view *v)
{
	return v->box[2] < v->w || v->box[3] < v->h;
}

void
view_describe(const struct tui_view *v, char *buf, size_t size)
{
	snprintf(buf, size, "%s%dx%d at %d,%d  x%.3g", v->panning ? "PAN " :
	    "", v->box[2], v->box[3], v->box[0], v->box[1], v->zoom);
}

int
view_draw(const struct tui_view *v, int y, int x, int cols, int rows,
    const struct image *img, const struct mesh *mesh, const double *xy)
{
	struct image part;
	struct averr err;
	double *shifted = NULL;
	const int *b = v->box;
	int c = img->channels;

	if (!view_zoomed(v)) {
		draw_image(y, x, cols, rows, img, mesh, xy);
		return 0;
	}
	if (mesh != NULL) {
		shifted = malloc(sizeof *shifted * 2 * (size_t)mesh->nverts);
		if (shifted == NULL)
			return -1;
		if (xy == NULL)
			xy = mesh->xy;
		for (int k = 0; k < mesh->nverts; k++) {
			shifted[2 * k] = xy[2 * k] - b[0];
			shifted[2 * k + 1] = xy[2 * k + 1] - b[1];
		}
	}
	if (image_init(&part, b[2], b[3], c, &err) != 0) {
		free(shifted);
		return -1;
	}
	for (int r = 0; r < b[3]; r++)
		memcpy(part.px + (size_t)r * b[2] * c, img->px +
		    ((size_t)(r + b[1]) * img->width + b[0]) * c,
		    (size_t)b[2] * c);
	draw_image(y, x, cols, rows, &part, mesh, shifted);
	image_free(&part);
	free(shifted);
	return 0;
}

void
view_cell(const struct tui_view *v, int y, int x, int cols, int rows,
    double px, double py, int *row, int *col)
{
	*col = x + (int)floor((px - v->box[0] + 0.5) * cols / v->box[2]);
	*row = y + (int)floor((py - v->box[1] + 0.5) * rows / v->box[3]);
}
