/* matrix.c: dense row-major matrices of doubles. */
#include "config.h"

#include "matrix.h"

#include <math.h>
#include <stdint.h>
#include <stdlib.h>
#include <string.h>

#include "memory.h"

int
matrix_init(struct matrix *m, size_t rows, size_t cols, struct averr *err)
{
	m->rows = m->cols = 0;
	m->data = NULL;
	if (rows != 0 && cols > MATRIX_MAX_ELEMS / rows)
		return averr_set(err, "matrix of %zu x %zu is larger than the "
		    "limit of %zu elements", rows, cols, MATRIX_MAX_ELEMS);
	if (rows * cols == 0) {
		m->rows = rows;
		m->cols = cols;
		return 0;
	}
	m->data = calloc(rows * cols, sizeof *m->data);
	if (m->data == NULL)
		return averr_set(err, "out of memory for a %zu x %zu matrix",
		    rows, cols);
	m->rows = rows;
	m->cols = cols;
	return 0;
}

int
matrix_init_work(struct matrix *m, size_t rows, size_t cols,
    struct averr *err)
{
	m->rows = m->cols = 0;
	m->data = NULL;
	if (rows != 0 && cols > SIZE_MAX / sizeof(double) / rows)
		return averr_set(err, "matrix of %zu x %zu: too many elements",
		    rows, cols);
	if (rows * cols != 0) {
		m->data = calloc(rows * cols, sizeof *m->data);
		if (m->data == NULL)
			return averr_set(err, "out of memory for a %zu x %zu "
			    "matrix (%.1f GB)", rows, cols, (double)(rows *
			    cols * sizeof(double)) / 1e9);
		/* a large calloc is fresh pages, not yet touched */
		memory_advise_huge(m->data, rows * cols * sizeof *m->data);
	}
	m->rows = rows;
	m->cols = cols;
	return 0;
}

void
matrix_free(struct matrix *m)
{
	free(m->data);
	m->data = NULL;
	m->rows = m->cols = 0;
}

int
matrix_copy(struct matrix *dst, const struct matrix *src, struct averr *err)
{
	if (matrix_init(dst, src->rows, src->cols, err) != 0)
		return -1;
	if (src->rows * src->cols > 0)
		memcpy(dst->data, src->data,
		    src->rows * src->cols * sizeof *src->data);
	return 0;
}

int
matrix_all_finite(const struct matrix *m, size_t *bad_row, size_t *bad_col)
{
	size_t n = m->rows * m->cols;

	for (size_t k = 0; k < n; k++) {
		if (!isfinite(m->data[k])) {
			if (bad_row != NULL)
				*bad_row = k / m->cols;
			if (bad_col != NULL)
				*bad_col = k % m->cols;
			return 0;
		}
	}
	return 1;
}

size_t
matrix_blob_size(const struct matrix *m)
{
	return m->rows * m->cols * 8;
}

void
matrix_to_blob(const struct matrix *m, unsigned char *out)
{
	size_t n = m->rows * m->cols;

	for (size_t k = 0; k < n; k++) {
		uint64_t bits;

		memcpy(&bits, &m->data[k], 8);
		for (int b = 0; b < 8; b++)
			out[k * 8 + (size_t)b] = (unsigned char)(bits >> (8 * b));
	}
}

int
matrix_from_blob(struct matrix *m, size_t rows, size_t cols,
    const void *blob, size_t size, struct averr *err)
{
	const unsigned char *in = blob;

	if (rows != 0 && cols > MATRIX_MAX_ELEMS / rows)
		return averr_set(err, "matrix of %zu x %zu is larger than the "
		    "limit", rows, cols);
	if (size != rows * cols * 8)
		return averr_set(err, "matrix of %zu x %zu needs %zu bytes, "
		    "blob has %zu", rows, cols, rows * cols * 8, size);
	if (matrix_init(m, rows, cols, err) != 0)
		return -1;
	for (size_t k = 0; k < rows * cols; k++) {
		uint64_t bits = 0;

		for (int b = 0; b < 8; b++)
			bits |= (uint64_t)in[k * 8 + (size_t)b] << (8 * b);
		memcpy(&m->data[k], &bits, 8);
	}
	return 0;
}
