/* view.h: the part of a face's image a screen shows, zoomed and panned,
 * so that a small mouth in a large photo fills the cells. */
#ifndef AVANIM_TUI_VIEW_H
#define AVANIM_TUI_VIEW_H

#include "image.h"
#include "mesh.h"
#include "rig.h"

/* The most a view enlarges the image (its pixels per view pixel). */
#define VIEW_ZOOM_MAX 64

/* A view of an image of w x h pixels: zoom 1 shows it all; box is the
 * part shown (x, y, width, height, whole pixels inside the image). */
struct tui_view {
	int w, h;
	double zoom;
	double cx, cy;		/* the middle, image pixels */
	int box[4];
	int panning;		/* the screen's keys move the view */
};

/* The whole image of w x h. */
void view_fit(struct tui_view *v, int w, int h);

/*
 * The mouth of mesh m for rig r (the box of the vertices the rig moves,
 * with a margin) filling the view, for an image of w x h. When that
 * would enlarge less than least times, the whole image instead (a face
 * whose mouth is most of it).
 */
void view_mouth(struct tui_view *v, const struct mesh *m, const struct rig *r,
    int w, int h, double least);

/* Zoom by factor (2 in, 0.5 out) about image point (x, y). */
void view_zoom(struct tui_view *v, double factor, double x, double y);

/* Move the view by fx, fy of its own width and height. */
void view_pan(struct tui_view *v, double fx, double fy);

/* Centre the view on (x, y) when that point is out of it. */
void view_follow(struct tui_view *v, double x, double y);

/* Whether the view shows less than the whole image. */
int view_zoomed(const struct tui_view *v);

/* "WxH at X,Y  xZOOM" (with "PAN " first in pan mode) into buf. */
void view_describe(const struct tui_view *v, char *buf, size_t size);

/*
 * Draw the part of img the view shows into cols x rows cells at (y, x),
 * with mesh's edges at xy (image pixels) when mesh is not NULL, as
 * draw_image does for a whole image. -1 when memory runs out.
 */
int view_draw(const struct tui_view *v, int y, int x, int cols, int rows,
    const struct image *img, const struct mesh *mesh, const double *xy);

/* The cell (row, col) where image pixel (px, py) shows, for the view
 * drawn into cols x rows cells at (y, x). */
void view_cell(const struct tui_view *v, int y, int x, int cols, int rows,
    double px, double py, int *row, int *col);

#endif
