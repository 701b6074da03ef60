/* sheet.c: a contact sheet: the neutral face and the most open frames of
 * a track, each labelled. */
#include "config.h"

#include "sheet.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "font.h"

/* Pixels around and between cells, and the grey behind them. */
#define SHEET_MARGIN 4
#define SHEET_BACKGROUND 24
#define SHEET_LABEL 255

/* A frame the sheet may show. */
struct pick {
	int frame;
	double open;
	char label[SHEET_LABEL_MAX];
};

/* How open the mouth is at frame f: the two lip heights together. */
static double
openness(const struct matrix *t, size_t f)
{
	return MATRIX_AT(t, f, 1) + MATRIX_AT(t, f, 2);
}

/* The most open frame of first .. last (clipped to the track) into p;
 * 0 when the range holds no frame of the track. */
static int
most_open(const struct matrix *t, int first, int last, struct pick *p)
{
	int found = 0;

	if (first < 0)
		first = 0;
	for (int f = first; f <= last && (size_t)f < t->rows; f++)
		if (!found || openness(t, (size_t)f) > p->open) {
			p->frame = f;
			p->open = openness(t, (size_t)f);
			found = 1;
		}
	return found;
}

/* Whether every utterance is labelled with one digit. */
static int
digit_labels(const struct segment *segs, int nsegs)
{
	for (int i = 0; i < nsegs; i++)
		if (segs[i].label[0] < '0' || segs[i].label[0] > '9' ||
		    segs[i].label[1] != '\0')
			return 0;
	return nsegs > 0;
}

/* The most open frame of each digit, "DIGIT:FRAME". */
static int
pick_digits(const struct matrix *t, const struct segment *segs, int nsegs,
    struct pick *out)
{
	int n = 0;

	for (char d = '0'; d <= '9'; d++) {
		struct pick best = { 0, 0, "" }, p;
		int found = 0;

		for (int i = 0; i < nsegs; i++)
			if (segs[i].label[0] == d && most_open(t, segs[i].first,
			    segs[i].last, &p) && (!found || p.open > best.open))
				best = p, found = 1;
		if (!found)
			continue;
		snprintf(best.label, sizeof best.label, "%c:%d", d, best.frame);
		out[n++] = best;
	}
	return n;
}

/* The most open frame of each utterance, "#UTTERANCE:FRAME". */
static int
pick_utterances(const struct matrix *t, const struct segment *segs,
    int nsegs, struct pick *out)
{
	int n = 0;

	for (int i = 0; i < nsegs; i++)
		if (most_open(t, segs[i].first, segs[i].last, &out[n])) {
			snprintf(out[n].label, sizeof out[n].label, "#%d:%d", i,
			    out[n].frame);
			n++;
		}
	return n;
}

/* The most open frame of each of k equal stretches, "FRAME". */
static int
pick_stretches(const struct matrix *t, int k, struct pick *out)
{
	int n = 0;

	for (int i = 0; i < k; i++) {
		int a = (int)(t->rows * (size_t)i / (size_t)k);
		int b = (int)(t->rows * (size_t)(i + 1) / (size_t)k) - 1;

		if (most_open(t, a, b, &out[n])) {
			snprintf(out[n].label, sizeof out[n].label, "%d",
			    out[n].frame);
			n++;
		}
	}
	return n;
}

static int
by_open_desc(const void *a, const void *b)
{
	const struct pick *x = a, *y = b;

	if (x->open != y->open)
		return x->open < y->open ? 1 : -1;
	return x->frame - y->frame;
}

static int
by_frame(const void *a, const void *b)
{
	return ((const struct pick *)a)->frame - ((const struct pick *)b)->frame;
}

/* The cells: neutral first, then the picks, at most SHEET_MAX_CELLS. */
static int
choose_cells(struct sheet *s, const struct matrix *track,
    const struct segment *segs, int nsegs, struct averr *err)
{
	int room = SHEET_MAX_CELLS - 1, n;
	struct pick *p = calloc((size_t)(nsegs > 10 ? nsegs : 10) +
	    SHEET_MAX_CELLS, sizeof *p);

	if (p == NULL)
		return averr_set(err, "out of memory for a contact sheet");
	if (digit_labels(segs, nsegs))
		n = pick_digits(track, segs, nsegs, p);
	else if (nsegs > 0)
		n = pick_utterances(track, segs, nsegs, p);
	else
		n = pick_stretches(track, (int)track->rows < room ?
		    (int)track->rows : room, p);
	if (n > room) {
		qsort(p, (size_t)n, sizeof *p, by_open_desc);
		n = room;
	}
	qsort(p, (size_t)n, sizeof *p, by_frame);
	s->frame[0] = SHEET_NEUTRAL;
	snprintf(s->label[0], sizeof s->label[0], "NEUTRAL");
	for (int k = 0; k < n; k++) {
		s->frame[k + 1] = p[k].frame;
		memcpy(s->label[k + 1], p[k].label, sizeof p[k].label);
	}
	s->ncells = n + 1;
	free(p);
	return 0;
}

int
sheet_init(struct sheet *s, const struct matrix *track,
    const struct segment *segs, int nsegs, int width, int height,
    int channels, struct averr *err)
{
	int cols, rows;

	memset(s, 0, sizeof *s);
	if (track->rows < 1 || track->cols < 3)
		return averr_set(err, "a contact sheet needs at least one "
		    "frame of w, h1, h2");
	if (choose_cells(s, track, segs, nsegs, err) != 0)
		return -1;
	s->factor = (width + SHEET_THUMB_MAX_W - 1) / SHEET_THUMB_MAX_W;
	s->tw = width / s->factor;
	s->th = height / s->factor;
	if (s->th < 1)
		s->th = 1;
	s->scale = s->tw >= 200 ? 2 : 1;
	s->cw = s->tw + SHEET_MARGIN;
	s->ch = s->th + FONT_H * s->scale + 2 * SHEET_MARGIN;
	cols = s->ncells < SHEET_COLS ? s->ncells : SHEET_COLS;
	rows = (s->ncells + cols - 1) / cols;
	if (image_init(&s->img, cols * s->cw + SHEET_MARGIN,
	    rows * s->ch + SHEET_MARGIN, channels, err) != 0)
		return averr_prefix(err, "contact sheet");
	memset(s->img.px, SHEET_BACKGROUND, (size_t)s->img.width *
	    s->img.height * channels);
	return 0;
}

int
sheet_cell(const struct sheet *s, int f)
{
	for (int k = 0; k < s->ncells; k++)
		if (s->frame[k] == f)
			return k;
	return -1;
}

void
sheet_put(struct sheet *s, int k, const struct image *img)
{
	int x0 = SHEET_MARGIN + (k % SHEET_COLS) * s->cw;
	int y0 = SHEET_MARGIN + (k / SHEET_COLS) * s->ch;
	int c = img->channels, f = s->factor;

	/* Each thumbnail pixel is the mean of its f x f block. */
	for (int y = 0; y < s->th; y++)
		for (int x = 0; x < s->tw; x++)
			for (int ch = 0; ch < c; ch++) {
				unsigned sum = 0;

				for (int dy = 0; dy < f; dy++)
					for (int dx = 0; dx < f; dx++) {
						size_t at = (size_t)(y * f +
						    dy) * img->width +
						    (size_t)(x * f + dx);

						sum += img->px[at * c + ch];
					}
				s->img.px[((size_t)(y0 + y) * s->img.width +
				    (size_t)(x0 + x)) * c + ch] = (uint8_t)
				    ((sum + (unsigned)(f * f) / 2) /
				    (unsigned)(f * f));
			}
	font_draw(&s->img, x0 + (s->tw - font_text_width(s->label[k],
	    s->scale)) / 2, y0 + s->th + SHEET_MARGIN, s->label[k], s->scale,
	    SHEET_LABEL);
}

void
sheet_free(struct sheet *s)
{
	image_free(&s->img);
}
