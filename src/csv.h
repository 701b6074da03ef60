/* csv.h: numeric CSV files, one row per frame. */
#ifndef AVANIM_CSV_H
#define AVANIM_CSV_H

#include <stddef.h>
#include <stdio.h>

#include "matrix.h"

/* The most columns a CSV row may have. */
#define CSV_MAX_COLS 4096

/*
 * Parse comma-separated numbers, one row per line, into a new matrix.
 * A first line with a field that is not a number is a header and is
 * skipped (*had_header, if not NULL, says so). Fields may have spaces
 * around them; lines may end in CRLF; blank lines at the end are
 * ignored. Refused, with the line and column: ragged rows, empty
 * fields, non-numbers, NaN and infinities, blank lines inside the data,
 * no data rows. name is for messages.
 */
int csv_parse(const char *text, size_t size, const char *name,
    struct matrix *out, int *had_header, struct averr *err);

/* Read and parse a CSV file (see csv_parse); errors name path. */
int csv_load(const char *path, struct matrix *out, int *had_header,
    struct averr *err);

/*
 * Read a visual track (csv_load): rows of w, h1 and h2, in pixels.
 * Refused, naming path: another number of values a row, or a header that
 * names those three in another order ("h2,h1,w"), whose columns would be
 * read by their place and so as the wrong ones.
 */
int csv_load_track(const char *path, struct matrix *out, struct averr *err);

/* Write m as CSV with an optional header line ("w,h1,h2"), each value
 * with 17 significant digits so it reads back exactly. */
int csv_write(FILE *fp, const struct matrix *m, const char *header);

#endif
