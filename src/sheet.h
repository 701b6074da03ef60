/* sheet.h: a contact sheet: the neutral face and the most open frames of
 * a track, each labelled. */
#ifndef AVANIM_SHEET_H
#define AVANIM_SHEET_H

#include "error.h"
#include "image.h"
#include "matrix.h"
#include "segment.h"

#define SHEET_MAX_CELLS 12
#define SHEET_COLS 4
/* Thumbnails are shrunk by a whole factor to at most this wide. */
#define SHEET_THUMB_MAX_W 320
#define SHEET_LABEL_MAX 24
/* The frame of the neutral cell, which shows the face at rest. */
#define SHEET_NEUTRAL (-1)

/*
 * A sheet for a track of frames x 3 (w, h1, h2): cell 0 is the neutral
 * face (frame SHEET_NEUTRAL, labelled "NEUTRAL"), the others the frames
 * that show the range of the mouth, in frame order: the most open
 * (largest h1 + h2) frame of each digit when the utterances are
 * labelled with digits (labelled "DIGIT:FRAME"), else of each utterance
 * ("#UTTERANCE:FRAME"), else of equal stretches of the track ("FRAME").
 * When there are more digits or utterances than cells, those whose
 * most open frame is the most open win. The struct owns img.
 */
struct sheet {
	int ncells;
	int frame[SHEET_MAX_CELLS];	/* the frame of each cell */
	char label[SHEET_MAX_CELLS][SHEET_LABEL_MAX];
	int factor;			/* thumbnail = frame / factor */
	int tw, th;			/* thumbnail size */
	int cw, ch;			/* cell size, label included */
	int scale;			/* of the labels */
	struct image img;
};

/*
 * Choose the cells for track (segs: its nsegs utterances, may be NULL)
 * and lay out the sheet for frames of width x height x channels.
 */
int sheet_init(struct sheet *s, const struct matrix *track,
    const struct segment *segs, int nsegs, int width, int height,
    int channels, struct averr *err);

/* The cell that shows frame f (SHEET_NEUTRAL: the neutral cell), or -1
 * when none does. */
int sheet_cell(const struct sheet *s, int f);

/* Put frame img (the size given to sheet_init) into cell k. */
void sheet_put(struct sheet *s, int k, const struct image *img);

void sheet_free(struct sheet *s);

#endif
