/* termview.c: a frame of the live view: the picture's cells and the
 * status lines, and the two as text for a colour terminal. */
#include "config.h"

#include "termview.h"

#include <stdio.h>
#include <string.h>

/* Bytes a cell takes at most: two 24-bit colours and a half block. */
#define CELL_MAX 48

/* Where the picture goes in cols x prow pixels: w x h of them from
 * (x0, y0). */
struct place {
	int w, h, x0, y0;
};

size_t
termview_max(int cols, int rows)
{
	return (size_t)cols * (size_t)rows * CELL_MAX + 4 * TERMVIEW_LINE_MAX;
}

/* The largest size of img in cols x prow pixels that keeps its shape,
 * centred. */
static struct place
place_picture(const struct image *img, int cols, int prow)
{
	struct place p;

	p.w = cols;
	p.h = (int)((double)img->height * p.w / img->width);
	if (p.h > prow) {
		p.h = prow;
		p.w = (int)((double)img->width * p.h / img->height);
	}
	if (p.w < 1)
		p.w = 1;
	if (p.h < 2)
		p.h = 2;
	p.x0 = (cols - p.w) / 2;
	p.y0 = (prow - p.h) / 2;
	return p;
}

/* The view's pixel (x, y) as RGB: img's nearest pixel, black outside
 * the picture. */
static void
view_pixel(const struct image *img, const struct place *p, int x, int y,
    unsigned char rgb[3])
{
	const unsigned char *px;
	int sx, sy;

	x -= p->x0;
	y -= p->y0;
	if (x < 0 || x >= p->w || y < 0 || y >= p->h) {
		rgb[0] = rgb[1] = rgb[2] = 0;
		return;
	}
	sx = (int)((double)x * img->width / p->w);
	sy = (int)((double)y * img->height / p->h);
	px = img->px + ((size_t)sy * (size_t)img->width + (size_t)sx) *
	    (size_t)img->channels;
	if (img->channels >= 3)
		memcpy(rgb, px, 3);
	else
		rgb[0] = rgb[1] = rgb[2] = px[0];
}

void
termview_pixels(const struct image *img, int cols, int prow,
    unsigned char *rgb)
{
	struct place p = place_picture(img, cols, prow);

	for (int y = 0; y < prow; y++)
		for (int x = 0; x < cols; x++)
			view_pixel(img, &p, x, y, rgb + ((size_t)y *
			    (size_t)cols + (size_t)x) * 3);
}

/* Cut the line s to at most cols bytes (so at most cols columns: a
 * character of several bytes takes one or two), never inside a UTF-8
 * character, so that it never wraps and scrolls the view. */
static void
fit_line(char *s, int cols)
{
	size_t n = strlen(s), max = cols > 0 ? (size_t)cols : 0;

	if (n <= max)
		return;
	while (max > 0 && ((unsigned char)s[max] & 0xC0) == 0x80)
		max--;
	s[max] = '\0';
}

void
termview_lines(const struct termview_status *st, int cols, char *level,
    char *info)
{
	char bar[41];
	int lev, barw = cols > 30 ? (cols - 30 < 40 ? cols - 30 : 40) : 1;

	/* the level from -80 to 0 dBFS in 40 steps */
	lev = (int)((st->level_dbfs + 80) / 2);
	if (lev < 0)
		lev = 0;
	if (lev > 40)
		lev = 40;
	memset(bar, '#', (size_t)lev);
	memset(bar + lev, '.', (size_t)(40 - lev));
	bar[40] = '\0';
	snprintf(level, TERMVIEW_LINE_MAX, "level %.*s %4.0f dB  cue %c", barw,
	    bar, st->level_dbfs < -99 ? -99 : st->level_dbfs, st->cue);
	snprintf(info, TERMVIEW_LINE_MAX, "%7.2f s  latency %5.1f ms  "
	    "dropped %zu  %.*s  %s", st->time_s, st->latency_ms, st->dropped,
	    cols > 60 ? cols - 60 : 0, st->source, st->keys != NULL ?
	    st->keys : "q quits");
	fit_line(level, cols);
	fit_line(info, cols);
}

size_t
termview_draw(const struct image *img, int cols, int rows,
    const struct termview_status *st, char *out)
{
	int prow = 2 * (rows - 2);
	char level[TERMVIEW_LINE_MAX], info[TERMVIEW_LINE_MAX];
	struct place p;
	size_t at = 0;

	if (cols < 10 || rows < 4)
		return 0;
	p = place_picture(img, cols, prow);
	at += (size_t)sprintf(out + at, "\033[H");
	for (int r = 0; r < rows - 2; r++) {
		for (int c = 0; c < cols; c++) {
			unsigned char up[3], lo[3];

			view_pixel(img, &p, c, 2 * r, up);
			view_pixel(img, &p, c, 2 * r + 1, lo);
			at += (size_t)sprintf(out + at, "\033[38;2;%d;%d;%dm"
			    "\033[48;2;%d;%d;%dm\xe2\x96\x80", up[0], up[1],
			    up[2], lo[0], lo[1], lo[2]);
		}
		at += (size_t)sprintf(out + at, "\033[0m\r\n");
	}
	termview_lines(st, cols, level, info);
	at += (size_t)sprintf(out + at, "\r%s\033[K\r\n%s\033[K", level, info);
	return at;
}
