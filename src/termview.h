/* termview.h: a frame of the live view: the mouth in cells of two pixels
 * (upper and lower half blocks), and two status lines under it. The
 * picture's placement and the lines' text are shared by the view as
 * escape sequences for a colour terminal (live's) and the workbench's
 * Live screen, which draws the same cells with curses. */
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
	const char *keys;	/* the keys' hint (NULL: "q quits") */
};

/* The bytes a status line's text takes at most, with its '\0'. */
#define TERMVIEW_LINE_MAX 256

/* The most bytes termview_draw writes for a terminal of cols x rows. */
size_t termview_max(int cols, int rows);

/*
 * img scaled to fit cols x prow pixels, keeping its shape (a cell is one
 * pixel wide and two high), centred on black: RGB into rgb (cols x prow
 * x 3 bytes, row by row).
 */
void termview_pixels(const struct image *img, int cols, int prow,
    unsigned char *rgb);

/*
 * The two status lines for cols columns, as plain text (at most
 * TERMVIEW_LINE_MAX bytes each, with '\0'): the level meter and the cue
 * into level, the time, latency, dropped frames, source and keys into
 * info; each cut to cols bytes, so that neither wraps.
 */
void termview_lines(const struct termview_status *st, int cols, char *level,
    char *info);

/*
 * img drawn to fit cols x (rows - 2) cells (termview_pixels with 2 (rows
 * - 2) pixel rows, in 24-bit colour), then the two status lines, from
 * the top left of the screen: escape sequences and UTF-8 into out
 * (termview_max bytes); returns the bytes written (0 below 10 x 4).
 */
size_t termview_draw(const struct image *img, int cols, int rows,
    const struct termview_status *st, char *out);

#endif
