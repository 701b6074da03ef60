/* draw.c: text, plots, charts and images on the curses screen. */
#include "config.h"

#include "draw.h"

#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <wchar.h>

#include "image.h"
#include "mesh.h"

/* Eighths of a cell, bottom up and left to right. */
static const wchar_t vblocks[9] = L" \u2581\u2582\u2583\u2584\u2585\u2586"
    "\u2587\u2588";
static const wchar_t hblocks[9] = L" \u258f\u258e\u258d\u258c\u258b\u258a"
    "\u2589\u2588";

static void
put_wch(int y, int x, wchar_t wc, attr_t attr, int pair)
{
	cchar_t cc;
	wchar_t s[2] = { wc, 0 };

	setcchar(&cc, s, attr, 0, &pair);
	mvadd_wch(y, x, &cc);
}

/* The character that ends a text cut short: an ellipsis, or '~' where
 * the locale has no such character. */
static wchar_t
ellipsis(void)
{
	return MB_CUR_MAX > 1 ? L'\u2026' : L'~';
}

/* text as wide characters in wbuf (n of them at most); bytes that are not
 * valid in this locale become '?'. */
static void
widen(const char *text, wchar_t *wbuf, size_t n)
{
	size_t k = mbstowcs(wbuf, text, n - 1);

	if (k == (size_t)-1) {
		for (k = 0; text[k] != '\0' && k < n - 1; k++)
			wbuf[k] = (unsigned char)text[k] < 128 ?
			    (wchar_t)text[k] : L'?';
	}
	wbuf[k] = 0;
}

/* How many characters of wbuf fit in w columns (all when they do); *cols
 * gets their width. Unprintable characters become '?'. */
static int
fit(wchar_t *wbuf, int w, int *cols)
{
	int k = 0;

	*cols = 0;
	while (wbuf[k] != 0) {
		int cw = wcwidth(wbuf[k]);

		if (cw < 0)
			wbuf[k] = L'?', cw = 1;
		if (*cols + cw > w)
			break;
		*cols += cw;
		k++;
	}
	return k;
}

/* A cut goes back at most this many characters to end at a space. */
#define CUT_BACK_MAX 10

/* Cut wbuf, which does not fit in w columns, to what fits with an
 * ellipsis after it: at the last space when a word would be cut and the
 * space is near, else within the word (a long name). */
static void
cut_words(wchar_t *wbuf, int w)
{
	int cols, k = fit(wbuf, w - 1, &cols), sp = k;

	if (w < 2) {
		wbuf[fit(wbuf, w, &cols)] = 0;
		return;
	}
	if (wbuf[k] != L' ' && k > 0 && wbuf[k - 1] != L' ') {
		while (sp > 0 && wbuf[sp - 1] != L' ')
			sp--;
		if (sp > 0 && k - sp <= CUT_BACK_MAX)
			k = sp;
	}
	while (k > 0 && wbuf[k - 1] == L' ')
		k--;
	wbuf[k] = ellipsis();
	wbuf[k + 1] = 0;
}

void
draw_text(int y, int x, int w, enum colour_role role, const char *fmt, ...)
{
	char buf[1024];
	wchar_t wbuf[1024];
	va_list ap;
	int cols;

	if (w <= 0)
		return;
	va_start(ap, fmt);
	vsnprintf(buf, sizeof buf, fmt, ap);
	va_end(ap);
	widen(buf, wbuf, sizeof wbuf / sizeof wbuf[0]);
	if (wbuf[fit(wbuf, w, &cols)] != 0)
		cut_words(wbuf, w);
	attrset(colour_attr(role));
	mvaddwstr(y, x, wbuf);
	attrset(A_NORMAL);
}

/* The length of the line that starts at p (no leading space) in w
 * columns: up to its last space when the next word does not fit, or
 * cut within a word longer than the line. */
static int
line_end(wchar_t *p, int w)
{
	int cols, k = fit(p, w, &cols), end = k;

	if (p[k] == 0 || p[k] == L' ')
		return k;
	while (end > 0 && p[end - 1] != L' ')
		end--;
	return end > 0 ? end : k;
}

/* Lay text out in w columns over at most maxrows rows, drawing it at
 * (y, x) when draw, and putting row only (when >= 0) into out (size n)
 * as text; returns the rows used. */
static int
wrap(int y, int x, int w, int maxrows, enum colour_role role,
    const char *text, int draw, int only, char *out, size_t n)
{
	wchar_t wbuf[1024];
	wchar_t *p = wbuf;
	int rows = 0;

	if (w <= 0 || maxrows <= 0)
		return 0;
	widen(text, wbuf, sizeof wbuf / sizeof wbuf[0]);
	while (*p == L' ')
		p++;
	while (*p != 0 && rows < maxrows) {
		int end = line_end(p, w);
		wchar_t keep;

		if (rows == maxrows - 1 && p[end] != 0) {
			cut_words(p, w);
			end = (int)wcslen(p);
		}
		keep = p[end];
		p[end] = 0;
		if (draw) {
			attrset(colour_attr(role));
			mvaddwstr(y + rows, x, p);
			attrset(A_NORMAL);
		}
		if (rows == only && wcstombs(out, p, n) == (size_t)-1)
			out[0] = '\0';
		p[end] = keep;
		p += end;
		rows++;
		while (*p == L' ')
			p++;
	}
	return rows;
}

int
draw_wrap(int y, int x, int w, int maxrows, enum colour_role role,
    const char *text)
{
	return wrap(y, x, w, maxrows, role, text, 1, -1, NULL, 0);
}

int
draw_wrap_rows(int w, const char *text)
{
	return wrap(0, 0, w, 1 << 20, COLOR_NORMAL, text, 0, -1, NULL, 0);
}

int
draw_wrap_line(int w, const char *text, int row, char *out, size_t n)
{
	if (n == 0)
		return 0;
	out[0] = '\0';
	out[n - 1] = '\0';
	return row >= 0 && row < wrap(0, 0, w, 1 << 20, COLOR_NORMAL, text, 0,
	    row, out, n - 1);
}

void
draw_fill(int y, int x, int w, enum colour_role role)
{
	attrset(colour_attr(role));
	for (int i = 0; i < w; i++)
		mvaddch(y, x + i, ' ');
	attrset(A_NORMAL);
}

void
draw_range(const double *v, size_t stride, size_t n, double *lo, double *hi)
{
	*lo = 0;
	*hi = 1;
	for (size_t i = 0; i < n; i++) {
		double a = v[i * stride];

		if (i == 0 || a < *lo)
			*lo = a;
		if (i == 0 || a > *hi)
			*hi = a;
	}
	if (*hi <= *lo)
		*hi = *lo + 1;
}

void
draw_track(int y, int x, int w, int h, const double *v, size_t stride,
    size_t first, size_t count, double lo, double hi, enum colour_role role)
{
	attr_t attr = colour_attr(role);

	if (w <= 0 || h <= 0 || count == 0)
		return;
	for (int c = 0; c < w; c++) {
		size_t a = first + count * (size_t)c / (size_t)w;
		size_t b = first + count * (size_t)(c + 1) / (size_t)w;
		double sum = 0;
		int eighths;

		if (b <= a)
			b = a + 1;
		for (size_t i = a; i < b; i++)
			sum += v[i * stride];
		sum /= (double)(b - a);
		eighths = (int)lround((sum - lo) / (hi - lo) * h * 8);
		if (eighths < 1)
			eighths = 1;
		for (int r = 0; r < h; r++) {
			int e = eighths - r * 8;

			e = e < 0 ? 0 : e > 8 ? 8 : e;
			put_wch(y + h - 1 - r, x + c, vblocks[e], attr, 0);
		}
	}
}

void
draw_bar(int y, int x, int w, double frac, enum colour_role role)
{
	attr_t attr = colour_attr(role);
	int e;

	if (!(frac > 0))
		frac = 0;
	if (frac > 1)
		frac = 1;
	e = (int)lround(frac * w * 8);
	for (int c = 0; c < w; c++) {
		int k = e - c * 8;

		k = k < 0 ? 0 : k > 8 ? 8 : k;
		put_wch(y, x + c, hblocks[k], attr, 0);
	}
}

static double
chart_y(double v, int logscale)
{
	if (logscale)
		return v > 0 ? log10(v) : NAN;
	return v;
}

void
draw_chart(int y, int x, int w, int h, const struct chart_series *s, int ns,
    int logscale, double *lo, double *hi)
{
	static const unsigned char bit[4][2] = {
		{ 0x01, 0x08 }, { 0x02, 0x10 }, { 0x04, 0x20 }, { 0x40, 0x80 }
	};
	unsigned char *dots;
	unsigned char *owner;
	size_t nx = 0;
	double ylo = INFINITY, yhi = -INFINITY;
	int dw = 2 * w, dh = 4 * h;

	*lo = 0;
	*hi = 1;
	if (w <= 0 || h <= 0)
		return;
	for (int k = 0; k < ns; k++) {
		if (s[k].n > nx)
			nx = s[k].n;
		for (size_t i = 0; i < s[k].n; i++) {
			double v = chart_y(s[k].v[i], logscale);

			if (isfinite(v)) {
				ylo = fmin(ylo, v);
				yhi = fmax(yhi, v);
			}
		}
	}
	if (nx == 0 || !isfinite(ylo))
		return;
	if (yhi - ylo < 1e-12)
		yhi = ylo + (logscale ? 0.1 : fabs(ylo) * 0.1 + 1e-6);
	dots = calloc((size_t)w * (size_t)h, 1);
	owner = calloc((size_t)w * (size_t)h, 1);
	if (dots == NULL || owner == NULL) {
		free(dots);
		free(owner);
		return;
	}
	for (int k = 0; k < ns; k++) {
		int px = -1, py = -1;

		for (size_t i = 0; i < s[k].n; i++) {
			double v = chart_y(s[k].v[i], logscale);
			int cx, cy, steps;

			if (!isfinite(v)) {
				px = -1;
				continue;
			}
			cx = nx > 1 ? (int)lround((double)i * (dw - 1) /
			    (double)(nx - 1)) : 0;
			cy = dh - 1 - (int)lround((v - ylo) / (yhi - ylo) *
			    (dh - 1));
			if (px < 0)
				px = cx, py = cy;
			steps = abs(cx - px) > abs(cy - py) ? abs(cx - px) :
			    abs(cy - py);
			for (int t = 0; t <= steps; t++) {
				int dx = steps ? px + (cx - px) * t / steps : cx;
				int dy = steps ? py + (cy - py) * t / steps : cy;
				size_t cell = (size_t)(dy / 4) * (size_t)w +
				    (size_t)(dx / 2);

				dots[cell] |= bit[dy % 4][dx % 2];
				owner[cell] = (unsigned char)(k + 1);
			}
			px = cx;
			py = cy;
		}
	}
	for (int r = 0; r < h; r++)
		for (int c = 0; c < w; c++) {
			size_t cell = (size_t)r * (size_t)w + (size_t)c;

			if (dots[cell] == 0)
				continue;
			put_wch(y + r, x + c, (wchar_t)(0x2800 + dots[cell]),
			    colour_attr(s[owner[cell] - 1].role), 0);
		}
	free(dots);
	free(owner);
	*lo = logscale ? pow(10, ylo) : ylo;
	*hi = logscale ? pow(10, yhi) : yhi;
}

void
draw_fit(int pw, int ph, int maxw, int maxh, int *cols, int *rows)
{
	double s;

	*cols = *rows = 0;
	if (pw <= 0 || ph <= 0 || maxw <= 0 || maxh <= 0)
		return;
	/* A cell is one pixel wide and two tall. */
	s = fmin((double)maxw / pw, 2.0 * maxh / ph);
	*cols = (int)(pw * s);
	*rows = (int)(ph * s / 2);
	if (*cols < 1)
		*cols = 1;
	if (*rows < 1)
		*rows = 1;
}

/* Box-sample img down (or nearest up) to pw x ph samples of RGB. */
static void
sample_rgb(const struct image *img, int pw, int ph, uint8_t *rgb)
{
	int c = img->channels;

	for (int j = 0; j < ph; j++) {
		int y0 = j * img->height / ph;
		int y1 = (j + 1) * img->height / ph;

		if (y1 <= y0)
			y1 = y0 + 1;
		for (int i = 0; i < pw; i++) {
			int x0 = i * img->width / pw;
			int x1 = (i + 1) * img->width / pw;
			long sum[3] = { 0, 0, 0 }, n = 0;

			if (x1 <= x0)
				x1 = x0 + 1;
			for (int v = y0; v < y1; v++)
				for (int u = x0; u < x1; u++, n++) {
					const uint8_t *p = img->px + ((size_t)v *
					    (size_t)img->width + (size_t)u) *
					    (size_t)c;

					for (int k = 0; k < 3; k++)
						sum[k] += p[c == 1 ? 0 : k];
				}
			for (int k = 0; k < 3; k++)
				rgb[((size_t)j * (size_t)pw + (size_t)i) * 3 +
				    (size_t)k] = (uint8_t)(sum[k] / n);
		}
	}
}

/* A white line from (x0, y0) to (x1, y1) in a w x h RGB buffer. */
static void
plot_line(uint8_t *rgb, int w, int h, double x0, double y0, double x1,
    double y1)
{
	int steps = (int)ceil(fmax(fabs(x1 - x0), fabs(y1 - y0))) + 1;

	for (int t = 0; t <= steps; t++) {
		int x = (int)lround(x0 + (x1 - x0) * t / steps);
		int y = (int)lround(y0 + (y1 - y0) * t / steps);

		if (x >= 0 && x < w && y >= 0 && y < h)
			memset(rgb + ((size_t)y * (size_t)w + (size_t)x) * 3,
			    255, 3);
	}
}

static void
plot_mesh(uint8_t *rgb, int pw, int ph, const struct image *img,
    const struct mesh *mesh, const double *xy)
{
	const double *p = xy != NULL ? xy : mesh->xy;
	double sx = (double)pw / img->width;
	double sy = (double)ph / img->height;

	for (int t = 0; t < mesh->ntris; t++)
		for (int e = 0; e < 3; e++) {
			int a = mesh->tri[3 * t + e];
			int b = mesh->tri[3 * t + (e + 1) % 3];

			plot_line(rgb, pw, ph, (p[2 * a] + 0.5) * sx - 0.5,
			    (p[2 * a + 1] + 0.5) * sy - 0.5,
			    (p[2 * b] + 0.5) * sx - 0.5,
			    (p[2 * b + 1] + 0.5) * sy - 0.5);
		}
}

/* The cells of a colour image: the upper half block in the colour cube,
 * its foreground the upper pixel, its background the lower. */
static void
draw_rgb_cells(int y, int x, int cols, int rows, const uint8_t *rgb)
{
	for (int r = 0; r < rows; r++)
		for (int c = 0; c < cols; c++) {
			const uint8_t *top = rgb + ((size_t)(2 * r) *
			    (size_t)cols + (size_t)c) * 3;
			const uint8_t *bot = top + (size_t)cols * 3;

			put_wch(y + r, x + c, L'\u2580', A_NORMAL,
			    colour_rgb_pair(colour_rgb_index(top),
			    colour_rgb_index(bot)));
		}
}

void
draw_cells(int y, int x, int cols, int rows, const uint8_t *rgb, int colour)
{
	static const char shades[] = " .:-=+*#%@";
	size_t n = (size_t)cols * (size_t)rows * 2;
	enum image_mode mode = colour_image_mode();
	int levels = colour_gray_levels();
	uint8_t *buf;

	if (cols <= 0 || rows <= 0)
		return;
	if (colour && mode != IMAGE_ASCII && colour_rgb_enabled()) {
		draw_rgb_cells(y, x, cols, rows, rgb);
		return;
	}
	if ((buf = malloc(n)) == NULL)
		return;
	for (size_t i = 0; i < n; i++)
		buf[i] = (uint8_t)((299 * rgb[3 * i] + 587 * rgb[3 * i + 1] +
		    114 * rgb[3 * i + 2]) / 1000);
	if (mode == IMAGE_ASCII || levels < 2) {
		/* Ten shades are few: stretch the image's range over them. */
		int lo = 255, hi = 0;

		for (size_t i = 0; i < n; i++) {
			lo = buf[i] < lo ? buf[i] : lo;
			hi = buf[i] > hi ? buf[i] : hi;
		}
		for (size_t i = 0; hi > lo && i < n; i++)
			buf[i] = (uint8_t)((buf[i] - lo) * 255 / (hi - lo));
	}
	for (int r = 0; r < rows; r++)
		for (int c = 0; c < cols; c++) {
			int top = buf[(size_t)(2 * r) * (size_t)cols + (size_t)c];
			int bot = buf[(size_t)(2 * r + 1) * (size_t)cols +
			    (size_t)c];

			if (mode == IMAGE_ASCII || levels < 2) {
				int k = (top + bot) * 9 / 510;

				attrset(A_NORMAL);
				mvaddch(y + r, x + c, (chtype)shades[k]);
				continue;
			}
			put_wch(y + r, x + c, L'\u2580', A_NORMAL,
			    colour_gray_pair(top * (levels - 1) / 255,
			    bot * (levels - 1) / 255));
		}
	free(buf);
}

void
draw_image(int y, int x, int cols, int rows, const struct image *img,
    const struct mesh *mesh, const double *xy)
{
	int pw = cols, ph = rows * 2;
	uint8_t *rgb;

	if (cols <= 0 || rows <= 0 || img->px == NULL)
		return;
	rgb = malloc((size_t)pw * (size_t)ph * 3);
	if (rgb == NULL)
		return;
	sample_rgb(img, pw, ph, rgb);
	if (mesh != NULL)
		plot_mesh(rgb, pw, ph, img, mesh, xy);
	draw_cells(y, x, cols, rows, rgb, img->channels == 3);
	free(rgb);
}
