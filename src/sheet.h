/* sheet.h: a contact sheet: evenly spaced frames with their numbers. */
#ifndef AVANIM_SHEET_H
#define AVANIM_SHEET_H

#include "error.h"
#include "image.h"

#define SHEET_MAX_CELLS 12
#define SHEET_COLS 4
/* Thumbnails are shrunk by a whole factor to at most this wide. */
#define SHEET_THUMB_MAX_W 320

/*
 * A sheet for a sequence of nframes frames: up to SHEET_MAX_CELLS cells,
 * SHEET_COLS a row, cell k showing frame round(k (nframes - 1) /
 * (cells - 1)) with its 0-based number under it in the digit font. The
 * struct owns img.
 */
struct sheet {
	int ncells;
	int frame[SHEET_MAX_CELLS];	/* the frame of each cell */
	int factor;			/* thumbnail = frame / factor */
	int tw, th;			/* thumbnail size */
	int cw, ch;			/* cell size, label included */
	int scale;			/* of the digits */
	struct image img;
};

/* Lay out the sheet for nframes frames of width x height x channels. */
int sheet_init(struct sheet *s, int nframes, int width, int height,
    int channels, struct averr *err);

/* The cell that shows frame f, or -1 when none does. */
int sheet_cell(const struct sheet *s, int f);

/* Put frame img (the size given to sheet_init) into cell k. */
void sheet_put(struct sheet *s, int k, const struct image *img);

void sheet_free(struct sheet *s);

#endif
