/* termview.c: a frame of the live view as text for a colour terminal. */
#include "config.h"

#include "termview.h"

#include <stdio.h>
#include <string.h>

/* Bytes a cell takes at most: two 24-bit colours and a half block. */
#define CELL_MAX 48
/* A status line's bytes at most, beyond its cells. */
#define LINE_MAX 256

size_t
termview_max(int cols, int rows)
{
	return (size_t)cols * (size_t)rows * CELL_MAX + 4 * LINE_MAX;
}

/* The pixel of img at (x, y) as RGB. */
static void
pixel(const struct image *img, int x, int y, unsigned char rgb[3])
{
	const unsigned char *p = img->px + ((size_t)y * (size_t)img->width +
	    (size_t)x) * (size_t)img->channels;

	if (img->channels >= 3)
		memcpy(rgb, p, 3);
	else
		rgb[0] = rgb[1] = rgb[2] = p[0];
}

size_t
termview_draw(const struct image *img, int cols, int rows,
    const struct termview_status *st, char *out)
{
	int prow = 2 * (rows - 2), w, h, x0, y0;
	size_t at = 0;
	char bar[41];
	int lev;

	if (cols < 10 || rows < 4)
		return 0;
	/* the largest size that keeps the picture's shape (a cell is about
	 * twice as high as it is wide: one pixel wide, two high) */
	w = cols;
	h = (int)((double)img->height * w / img->width);
	if (h > prow) {
		h = prow;
		w = (int)((double)img->width * h / img->height);
	}
	if (w < 1)
		w = 1;
	if (h < 2)
		h = 2;
	x0 = (cols - w) / 2;
	y0 = (prow - h) / 2;
	at += (size_t)sprintf(out + at, "\033[H");
	for (int r = 0; r < rows - 2; r++) {
		for (int c = 0; c < cols; c++) {
			unsigned char up[3] = { 0, 0, 0 }, lo[3] = { 0, 0, 0 };
			int x = c - x0, ya = 2 * r - y0, yb = ya + 1;

			if (x >= 0 && x < w) {
				int sx = (int)((double)x * img->width / w);

				if (ya >= 0 && ya < h)
					pixel(img, sx, (int)((double)ya *
					    img->height / h), up);
				if (yb >= 0 && yb < h)
					pixel(img, sx, (int)((double)yb *
					    img->height / h), lo);
			}
			at += (size_t)sprintf(out + at, "\033[38;2;%d;%d;%dm"
			    "\033[48;2;%d;%d;%dm\xe2\x96\x80", up[0], up[1],
			    up[2], lo[0], lo[1], lo[2]);
		}
		at += (size_t)sprintf(out + at, "\033[0m\r\n");
	}
	/* the level from -80 to 0 dBFS in 40 steps */
	lev = (int)((st->level_dbfs + 80) / 2);
	if (lev < 0)
		lev = 0;
	if (lev > 40)
		lev = 40;
	memset(bar, '#', (size_t)lev);
	memset(bar + lev, '.', (size_t)(40 - lev));
	bar[40] = '\0';
	at += (size_t)snprintf(out + at, LINE_MAX, "\rlevel %.*s %4.0f dB  "
	    "cue %c\033[K\r\n", cols > 30 ? (cols - 30 < 40 ? cols - 30 : 40) :
	    1, bar, st->level_dbfs < -99 ? -99 : st->level_dbfs, st->cue);
	at += (size_t)snprintf(out + at, LINE_MAX, "%7.2f s  latency %5.1f ms "
	    " dropped %zu  %.*s  q quits\033[K", st->time_s, st->latency_ms,
	    st->dropped, cols > 60 ? cols - 60 : 0, st->source);
	return at;
}
