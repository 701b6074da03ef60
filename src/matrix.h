/* matrix.h: dense row-major matrices of doubles. */
#ifndef AVANIM_MATRIX_H
#define AVANIM_MATRIX_H

#include <stddef.h>
#include <stdint.h>

#include "error.h"

/*
 * The largest matrix avanim accepts anywhere (import, store, weights):
 * MATRIX_MAX_ELEMS doubles (512 MiB). Feature sets are frames x dims, so
 * this is 8.9 million frames of 60 audio values.
 */
#define MATRIX_MAX_ELEMS ((size_t)64 * 1024 * 1024)

/*
 * A rows x cols matrix, row-major: element (i, j) is data[i * cols + j].
 * Feature matrices are frames x dimensions. The struct owns data; an
 * empty matrix has rows == cols == 0 and data == NULL.
 */
struct matrix {
	size_t rows;
	size_t cols;
	double *data;
};

#define MATRIX_AT(m, i, j) ((m)->data[(size_t)(i) * (m)->cols + (size_t)(j)])

/* Allocate a zeroed rows x cols matrix. Fails (with a message) when the
 * size is over MATRIX_MAX_ELEMS or memory runs out. */
int matrix_init(struct matrix *m, size_t rows, size_t cols, struct averr *err);

/* The same for a matrix avanim makes itself (training's pooled inputs),
 * bounded by memory alone, not by MATRIX_MAX_ELEMS: fails with a message
 * naming the bytes when they cannot be had. */
int matrix_init_work(struct matrix *m, size_t rows, size_t cols,
    struct averr *err);

/* Free the data and leave m empty; safe on an empty matrix. */
void matrix_free(struct matrix *m);

/* Deep copy src into dst (dst is overwritten, not freed first). */
int matrix_copy(struct matrix *dst, const struct matrix *src, struct averr *err);

/* Whether every element is finite; on failure *bad_row and *bad_col (0-based)
 * name the first that is not. Either pointer may be NULL. */
int matrix_all_finite(const struct matrix *m, size_t *bad_row, size_t *bad_col);

/* The byte size of the BLOB encoding: rows * cols * 8. */
size_t matrix_blob_size(const struct matrix *m);

/* Encode the elements as little-endian IEEE-754 doubles, row-major, into
 * out (matrix_blob_size bytes, owned by the caller). */
void matrix_to_blob(const struct matrix *m, unsigned char *out);

/* Decode a BLOB of little-endian doubles into a new rows x cols matrix.
 * Fails when size is not rows * cols * 8. */
int matrix_from_blob(struct matrix *m, size_t rows, size_t cols,
    const void *blob, size_t size, struct averr *err);

#endif
