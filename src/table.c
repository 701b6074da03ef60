/* table.c: plain-text tables for the human-readable output. */
#include "config.h"

#include "table.h"

#include <stdarg.h>
#include <stdlib.h>
#include <string.h>

#include "text.h"
#include "vec.h"

/* Add the row of cells (malloc'd, NULL where one could not be made),
 * which the table owns from now: freed here when it cannot be added. */
static int
add_row(struct table *t, char **cells)
{
	int missing = 0;

	/* Cells often hold names from the store: no control character
	 * reaches the terminal. */
	for (int c = 0; c < t->ncols; c++) {
		char *safe = cells[c] != NULL ? text_escape(cells[c]) : NULL;

		free(cells[c]);
		cells[c] = safe;
		missing |= safe == NULL;
	}
	if (missing || VEC_GROW_FROM(t->cells, (size_t)(t->nrows + 1) *
	    (size_t)t->ncols, t->cap, 16 * (size_t)t->ncols) != 0) {
		for (int c = 0; c < t->ncols; c++)
			free(cells[c]);
		t->failed = 1;
		return -1;
	}
	memcpy(&t->cells[(size_t)t->nrows * (size_t)t->ncols], cells,
	    (size_t)t->ncols * sizeof *cells);
	t->nrows++;
	return 0;
}

int
table_init(struct table *t, int ncols, const char *const *header)
{
	char *cells[TABLE_MAX_COLS];

	memset(t, 0, sizeof *t);
	t->fold = -1;
	if (ncols < 1 || ncols > TABLE_MAX_COLS)
		return -1;
	t->ncols = ncols;
	for (int c = 0; c < ncols; c++) {
		const char *h = header[c];

		t->right[c] = h[0] == '>';
		cells[c] = strdup(t->right[c] ? h + 1 : h);
	}
	return add_row(t, cells);
}

int
table_addf(struct table *t, const char *fmt, ...)
{
	char *cells[TABLE_MAX_COLS];
	char *line, *p;
	va_list ap;
	int n, c = 0;

	va_start(ap, fmt);
	n = vsnprintf(NULL, 0, fmt, ap);
	va_end(ap);
	if (n < 0 || (line = malloc((size_t)n + 1)) == NULL) {
		t->failed = 1;
		return -1;
	}
	va_start(ap, fmt);
	vsnprintf(line, (size_t)n + 1, fmt, ap);
	va_end(ap);
	p = line;
	for (c = 0; c < t->ncols; c++) {
		size_t len = strcspn(p, "\t");

		cells[c] = strndup(p, len);
		p += len;
		if (*p == '\t')
			p++;
	}
	free(line);
	return add_row(t, cells);
}

/* Count the bytes that start a code point (cells hold block characters
 * for bars, and names may be in any script). */
size_t
table_display_width(const char *s)
{
	size_t w = 0;

	for (; *s; s++)
		if (((unsigned char)*s & 0xc0) != 0x80)
			w++;
	return w;
}

void
table_put_padded(FILE *fp, const char *s, size_t width)
{
	size_t w = table_display_width(s);

	fprintf(fp, "%s%*s", s, w < width ? (int)(width - w) : 0, "");
}

void
table_fit(struct table *t, size_t width)
{
	t->fit = width;
	t->cut = 0;
}

void
table_fit_middle(struct table *t, size_t width, int col)
{
	t->fit = width;
	t->cut = col >= 0 && col < t->ncols - 1 ? col + 1 : 0;
}

/* The byte offset in s where its code point k starts (its end when it
 * has fewer). */
static size_t
code_point_at(const char *s, size_t k)
{
	size_t at = 0, w = 0;

	for (; s[at] != '\0'; at++)
		if (((unsigned char)s[at] & 0xc0) != 0x80 && w++ == k)
			break;
	return at;
}

/* The fewest columns a column cut in its middle keeps. */
#define TABLE_MIDDLE_MIN 40

/* Cut the cells of column t->cut - 1 in their middle to what t->fit
 * leaves after the other columns (at least TABLE_MIDDLE_MIN); width[]
 * of that column follows. */
static void
fit_middle(struct table *t, size_t *width)
{
	int col = t->cut - 1;
	size_t used = 0, room;

	for (int c = 0; c < t->ncols; c++)
		if (c != col)
			used += width[c] + 2;
	if (used + width[col] <= t->fit)
		return;
	room = t->fit > used + TABLE_MIDDLE_MIN ? t->fit - used :
	    TABLE_MIDDLE_MIN;
	if (room >= width[col])
		return;
	for (int r = 0; r < t->nrows; r++) {
		char *s = t->cells[(size_t)r * (size_t)t->ncols + (size_t)col];
		size_t w = table_display_width(s), head, tail;

		if (w <= room)
			continue;
		/* the first and the last code points, the dots between */
		head = code_point_at(s, (room - 3) / 2);
		tail = code_point_at(s, w - (room - 3 - (room - 3) / 2));
		memcpy(s + head, "...", 3);
		memmove(s + head + 3, s + tail, strlen(s + tail) + 1);
	}
	width[col] = room;
}

void
table_fold(struct table *t, int col, size_t width)
{
	if (col >= 0 && col < t->ncols) {
		t->fold = col;
		t->fold_width = width;
	}
}

/* The bytes of s that make the next line of at most room columns,
 * broken at a space (the whole of s when it fits; a first word wider
 * than room whole); *next is where the line after it begins. */
static size_t
piece(const char *s, size_t room, const char **next)
{
	size_t cols = 0, at = 0, brk = 0;
	int have_brk = 0;

	for (; s[at] != '\0'; at++) {
		if (s[at] == ' ') {
			brk = at;
			have_brk = 1;
		}
		if (((unsigned char)s[at] & 0xc0) != 0x80 && ++cols > room)
			break;
	}
	if (s[at] == '\0') {
		*next = s + at;
		return at;
	}
	if (!have_brk) {
		/* the first word whole */
		at += strcspn(s + at, " ");
		*next = s + at + (s[at] == ' ');
		return at;
	}
	*next = s + brk + 1;
	return brk;
}

/* The columns the folded column takes: room when it has cells to fold
 * (the widest of their lines), else its width as it is; 0 when nothing
 * is folded. */
static size_t
fold_room(const struct table *t, const size_t *width)
{
	size_t used = 0, room, widest = 0;

	if (t->fold < 0 || t->fold_width == 0)
		return 0;
	for (int c = 0; c < t->ncols; c++)
		used += width[c] + (c + 1 < t->ncols ? 2 : 0);
	if (used <= t->fold_width)
		return 0;
	used -= width[t->fold];
	/* too little left to fold into: print it as it is */
	if (used + 8 > t->fold_width)
		return 0;
	room = t->fold_width - used;
	for (int r = 0; r < t->nrows; r++) {
		const char *s = t->cells[(size_t)r * (size_t)t->ncols +
		    (size_t)t->fold], *next;

		while (*s != '\0') {
			size_t len = piece(s, room, &next), w = 0;

			for (size_t k = 0; k < len; k++)
				if (((unsigned char)s[k] & 0xc0) != 0x80)
					w++;
			if (w > widest)
				widest = w;
			s = next;
		}
	}
	return widest;
}

void
table_print_wrapped(FILE *fp, const char *text, size_t width, size_t col,
    size_t indent)
{
	const char *p = text + strspn(text, " ");
	int empty = 1;	/* no word on this line yet */

	while (*p != '\0') {
		size_t n = strcspn(p, " "), w = 0;

		for (size_t k = 0; k < n; k++)
			w += ((unsigned char)p[k] & 0xc0) != 0x80;
		if (!empty && col + 1 + w > width) {
			fprintf(fp, "\n%*s", (int)indent, "");
			col = indent;
			empty = 1;
		}
		if (!empty) {
			fputc(' ', fp);
			col++;
		}
		fwrite(p, 1, n, fp);
		col += w;
		empty = 0;
		p += n;
		p += strspn(p, " ");
	}
	fputc('\n', fp);
}

/* Cut the cells of the last column of t to the columns t->fit leaves
 * them after the others (width[] the columns' widths), each cut one
 * ending in "..."; width[] of the last column follows. */
static void
fit_last(struct table *t, size_t *width)
{
	size_t used = 0, room;
	int last = t->ncols - 1;

	if (t->fit == 0 || last < 1 || t->right[last])
		return;
	if (t->cut > 0) {
		fit_middle(t, width);
		return;
	}
	for (int c = 0; c < last; c++)
		used += width[c] + 2;
	if (used + width[last] <= t->fit || used + 4 > t->fit)
		return;
	room = t->fit - used;
	for (int r = 0; r < t->nrows; r++) {
		char *s = t->cells[(size_t)r * (size_t)t->ncols + (size_t)last];
		size_t w = 0, at = 0;

		if (table_display_width(s) <= room)
			continue;
		/* room - 3 code points, then the dots */
		for (; s[at] != '\0'; at++)
			if (((unsigned char)s[at] & 0xc0) != 0x80 &&
			    w++ == room - 3)
				break;
		memcpy(s + at, "...", 4);
	}
	width[last] = room;
}

int
table_print(struct table *t, FILE *fp)
{
	size_t width[TABLE_MAX_COLS] = { 0 }, room;

	if (t->failed || t->ncols == 0) {
		table_free(t);
		return -1;
	}

	for (int r = 0; r < t->nrows; r++)
		for (int c = 0; c < t->ncols; c++) {
			size_t w = table_display_width(
			    t->cells[(size_t)r * (size_t)t->ncols + (size_t)c]);

			if (w > width[c])
				width[c] = w;
		}
	fit_last(t, width);
	room = fold_room(t, width);
	if (room > 0)
		width[t->fold] = room;
	for (int r = 0; r < t->nrows; r++) {
		const char *const *row = (const char *const *)
		    &t->cells[(size_t)r * (size_t)t->ncols];
		const char *rest = NULL;
		int end = t->ncols - 1;

		/* Empty cells at the end of a row print nothing, so no line
		 * ends in spaces. */
		while (end > 0 && row[end][0] == '\0')
			end--;
		for (int c = 0; c <= end; c++) {
			const char *s = row[c];
			char *cut = NULL;
			size_t pad;
			int last = c == end;

			if (room > 0 && c == t->fold) {
				size_t len = piece(s, room, &rest);

				if ((cut = strndup(s, len)) == NULL) {
					rest = NULL;
					cut = NULL;
				} else
					s = cut;
			}
			pad = width[c] > table_display_width(s) ?
			    width[c] - table_display_width(s) : 0;
			if (t->right[c])
				fprintf(fp, "%*s%s", (int)pad, "", s);
			else if (last)
				fputs(s, fp);
			else
				fprintf(fp, "%s%*s", s, (int)pad, "");
			if (!last)
				fputs("  ", fp);
			free(cut);
		}
		fputc('\n', fp);
		/* the rest of a folded cell, under its column */
		while (rest != NULL && *rest != '\0') {
			size_t at = 0, len;
			const char *next;

			for (int c = 0; c < t->fold; c++)
				at += width[c] + 2;
			len = piece(rest, room, &next);
			fprintf(fp, "%*s%.*s\n", (int)at, "", (int)len, rest);
			rest = next;
		}
	}
	table_free(t);
	return 0;
}

void
table_free(struct table *t)
{
	for (int k = 0; k < t->nrows * t->ncols; k++)
		free(t->cells[k]);
	free(t->cells);
	memset(t, 0, sizeof *t);
}
