/* termview.h: a frame of the live view as text for a colour terminal:
 * the mouth in cells of two pixels (upper and lower half blocks), and a
 * status line under it. */
#ifndef AVANIM_TERMVIEW_H
#define AVANIM_TERMVIEW_H

#include <stddef.h>

#include "image.h"

/* What the status lines say. */
struct termview_status {
	double time_s;		/* the frame's time */
	double level_dbfs;	/* its energy */
	char cue;		/* its mouth shape, A to X */
	double latency_ms;
	size_t dropped;		/* frames not drawn: the terminal was slow */
	const char *source;	/* where the sound comes from */
};

/* The most bytes termview_draw writes for a terminal of cols x rows. */
size_t termview_max(int cols, int rows);

/*
 * img drawn to fit cols x (rows - 2) cells (each cell the upper and the
 * lower of two pixel rows, in 24-bit colour, the picture centred and
 * scaled to keep its shape), then two status lines, from the top left
 * of the screen: escape sequences and UTF-8 into out (termview_max
 * bytes); returns the bytes written.
 */
size_t termview_draw(const struct image *img, int cols, int rows,
    const struct termview_status *st, char *out);

#endif
