/* sheet.c: a contact sheet: evenly spaced frames with their numbers. */
#include "config.h"

#include "sheet.h"

#include <stdio.h>
#include <string.h>

#include "font.h"

/* Pixels around and between cells, and the grey behind them. */
#define SHEET_MARGIN 4
#define SHEET_BACKGROUND 24
#define SHEET_LABEL 255

int
sheet_init(struct sheet *s, int nframes, int width, int height, int channels,
    struct averr *err)
{
	int cols, rows;

	memset(s, 0, sizeof *s);
	if (nframes < 1)
		return averr_set(err, "a contact sheet needs at least one "
		    "frame");
	s->ncells = nframes < SHEET_MAX_CELLS ? nframes : SHEET_MAX_CELLS;
	for (int k = 0; k < s->ncells; k++)
		s->frame[k] = s->ncells == 1 ? 0 : (int)(((long long)k *
		    (nframes - 1) * 2 + (s->ncells - 1)) / (2LL *
		    (s->ncells - 1)));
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
	char label[24];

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
	snprintf(label, sizeof label, "%d", s->frame[k]);
	font_draw(&s->img, x0 + (s->tw - font_text_width(label, s->scale)) / 2,
	    y0 + s->th + SHEET_MARGIN, label, s->scale, SHEET_LABEL);
}

void
sheet_free(struct sheet *s)
{
	image_free(&s->img);
}
