/* table.h: plain-text tables for the human-readable output. */
#ifndef AVANIM_TABLE_H
#define AVANIM_TABLE_H

#include <stdio.h>

#define TABLE_MAX_COLS 16

/*
 * A table collected row by row, then printed with each column as wide as
 * its widest cell, two spaces apart; columns marked right-aligned (for
 * numbers) are padded on the left. Cells are copied.
 */
struct table {
	int ncols;
	int right[TABLE_MAX_COLS];
	char **cells;		/* nrows x ncols, row 0 is the header */
	int nrows;
	size_t cap;		/* cells */
	int failed;		/* a row could not be added (out of memory) */
	size_t fit;		/* columns a line may take, 0 for any */
	int cut;		/* the column cut to fit: 0 the last, else
				 * 1 + the one cut in its middle */
	int fold;		/* the column table_fold folds, -1 none */
	size_t fold_width;	/* columns its lines may take */
};

/* Start a table with the header cells (ncols of them); a header that
 * begins with '>' is right-aligned (the '>' is not printed). A row that
 * cannot be added (out of memory) marks the table failed: table_init and
 * table_addf return -1, and table_print prints nothing and returns -1. */
int table_init(struct table *t, int ncols, const char *const *header);

/* Add a row of printf-formatted cells: fmt has one "%s"-like directive
 * per cell separated by '\t', e.g. table_addf(t, "%s\t%d\t%.3f", ...). */
int table_addf(struct table *t, const char *fmt, ...)
    __attribute__((format(printf, 2, 3)));

/* The columns s takes on a terminal: its UTF-8 code points (the bytes
 * that start one), as the tables' columns are measured. */
size_t table_display_width(const char *s);

/* Print s to fp, then spaces up to width columns (table_display_width):
 * a name padded as a table's column is; nothing added when s is wider. */
void table_put_padded(FILE *fp, const char *s, size_t width);

/* Print lines of at most width columns: a cell of the last column, when
 * it is left-aligned, is cut to what is left of them and ends in "...".
 * For a column whose whole value is elsewhere (show), never a path a user
 * needs to copy. */
void table_fit(struct table *t, size_t width);

/* Print lines of at most width columns by cutting the cells of column
 * col (not the last: the last stays whole, a path to copy) in their
 * middle, "..." where they are cut, to no fewer than 40 columns; a line
 * whose other columns leave less goes past width. */
void table_fit_middle(struct table *t, size_t width, int col);

/* Print lines of at most width columns by folding column col: a cell of
 * it wider than what the other columns leave is broken at its spaces
 * onto lines of its own under the column (a word wider than that stays
 * whole). For a column whose every word matters (a sweep's
 * configuration), where table_fit would cut. */
void table_fold(struct table *t, int col, size_t width);

/* Print text, one paragraph, to fp in lines of at most width columns
 * (UTF-8 characters), the first from column col (what is already
 * printed on it), broken at its spaces (a run of them printed as one);
 * the lines after the first begin with indent spaces. A word wider
 * than a line stays whole. Ends with a newline. */
void table_print_wrapped(FILE *fp, const char *text, size_t width,
    size_t col, size_t indent);

/* Print and free; -1 (nothing printed) when a row was lost. */
int table_print(struct table *t, FILE *fp);
void table_free(struct table *t);

#endif
