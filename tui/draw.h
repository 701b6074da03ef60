/* draw.h: what the screens draw with: clipped text, strip plots, bars,
 * braille charts, images in half blocks. Coordinates are screen rows and
 * columns; nothing is drawn outside the box given. */
#ifndef AVANIM_TUI_DRAW_H
#define AVANIM_TUI_DRAW_H

#include <curses.h>
#include <stddef.h>
#include <stdint.h>

#include "colour.h"

struct image;
struct mesh;

/* printf text at (y, x) in w columns with role's attributes; text that
 * does not fit ends with an ellipsis ('~' without Unicode), after its
 * last whole word when that is near the cut. */
void draw_text(int y, int x, int w, enum colour_role role, const char *fmt,
    ...) __attribute__((format(printf, 5, 6)));

/* text at (y, x) wrapped at spaces to w columns over at most maxrows
 * rows (the last ends with an ellipsis when the text goes on); returns
 * the rows used. */
int draw_wrap(int y, int x, int w, int maxrows, enum colour_role role,
    const char *text);

/* The rows draw_wrap would use for text in w columns, without drawing. */
int draw_wrap_rows(int w, const char *text);

/* Row row (from 0) of text wrapped to w columns, into out (size n);
 * 0 when the text has no such row. */
int draw_wrap_line(int w, const char *text, int row, char *out, size_t n);

/* Fill w columns of row y with blanks in role's attributes. */
void draw_fill(int y, int x, int w, enum colour_role role);

/*
 * A strip plot of v[first .. first + count - 1] (stride apart in memory:
 * v[i * stride]) over w columns and h rows, with block characters: each
 * column shows the mean of its frames as a bar from lo (bottom) to hi.
 */
void draw_track(int y, int x, int w, int h, const double *v, size_t stride,
    size_t first, size_t count, double lo, double hi, enum colour_role role);

/* The smallest and largest of v[i * stride], i < n (0, 1 when n is 0). */
void draw_range(const double *v, size_t stride, size_t n, double *lo,
    double *hi);

/* A horizontal bar of w columns, frac (0..1) of it filled, in eighths. */
void draw_bar(int y, int x, int w, double frac, enum colour_role role);

/* A line of a chart: n values, NAN where there is none. */
struct chart_series {
	const double *v;
	size_t n;
	enum colour_role role;
};

/*
 * A braille line chart of the series over w x h cells (2 x 4 dots each):
 * x is the index (all series share it), y the value, log10 of it when
 * logscale (values <= 0 are left out). *lo and *hi get the y range used
 * (in the values' units, not logs).
 */
void draw_chart(int y, int x, int w, int h, const struct chart_series *s,
    int ns, int logscale, double *lo, double *hi);

/* The cell size (cols x rows, 2 pixels a row) at which an image of
 * pw x ph pixels fits in maxw x maxh cells, keeping its aspect. */
void draw_fit(int pw, int ph, int maxw, int maxh, int *cols, int *rows);

/*
 * Draw cols x rows cells at (y, x) from rgb, cols x 2 rows pixels of RGB
 * (row by row; a cell is its upper and lower pixel): in the colour cube
 * when colour and the terminal has the pairs for it, else in the gray
 * ramp, or shading characters in ASCII mode.
 */
void draw_cells(int y, int x, int cols, int rows, const uint8_t *rgb,
    int colour);

/*
 * Draw img scaled to cols x rows cells at (y, x): two pixels a cell with
 * the upper half block in the gray ramp (RGB images in the colour cube
 * where the terminal has the pairs for it), or shading characters in
 * ASCII mode (RGB images as their luminance). When mesh is not NULL
 * its edges are drawn over the image, at the vertex positions xy (in
 * img's pixels; mesh->xy when xy is NULL).
 */
void draw_image(int y, int x, int cols, int rows, const struct image *img,
    const struct mesh *mesh, const double *xy);

#endif
