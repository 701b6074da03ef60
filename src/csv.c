/* csv.c: numeric CSV files, one row per frame. */
#include "config.h"

#include "csv.h"

#include <errno.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "fileio.h"
#include "vec.h"

/* A growing array of doubles. */
struct vec {
	double *v;
	size_t n, cap;
};

static int
vec_push(struct vec *a, double x)
{
	if (a->n + 1 > MATRIX_MAX_ELEMS ||
	    VEC_GROW_FROM(a->v, a->n + 1, a->cap, 1024) != 0)
		return -1;
	a->v[a->n++] = x;
	return 0;
}

static int
is_blank(const char *p, const char *end)
{
	for (; p < end; p++)
		if (*p != ' ' && *p != '\t' && *p != '\r')
			return 0;
	return 1;
}

/*
 * Parse one field [p, end) as a finite double into *out, its trimmed text
 * into tok. Returns 0, or 1 when it is not a number, 2 when it is NaN or
 * infinite, 3 when it is empty.
 */
static int
parse_field(const char *p, const char *end, double *out, char *tok,
    size_t toksz)
{
	size_t len;
	char *endp;

	while (p < end && (*p == ' ' || *p == '\t'))
		p++;
	while (end > p && (end[-1] == ' ' || end[-1] == '\t' ||
	    end[-1] == '\r'))
		end--;
	len = (size_t)(end - p);
	if (len >= toksz)
		len = toksz - 1;
	memcpy(tok, p, len);
	tok[len] = '\0';
	if (len == 0)
		return 3;
	if ((size_t)(end - p) >= toksz)
		return 1;
	errno = 0;
	*out = strtod(tok, &endp);
	if (*endp != '\0')
		return 1;
	if (!isfinite(*out))
		return 2;
	if (errno == ERANGE && fabs(*out) > 1)
		return 2;
	return 0;
}

int
csv_parse(const char *text, size_t size, const char *name,
    struct matrix *out, int *had_header, struct averr *err)
{
	const char *p = text, *end = text + size;
	struct vec vals = { NULL, 0, 0 };
	size_t cols = 0, rows = 0;
	int line = 0, header = 0, blank_at = 0;
	char tok[80];

	matrix_init(out, 0, 0, NULL);
	if (had_header != NULL)
		*had_header = 0;
	if (memchr(text, '\0', size) != NULL)
		return averr_set(err, "%s: binary data, not a CSV text", name);
	while (p < end) {
		const char *eol = memchr(p, '\n', (size_t)(end - p));
		const char *f;
		size_t ncols = 0;
		int bad = 0, badkind = 0, empty = 0;

		if (eol == NULL)
			eol = end;
		line++;
		if (is_blank(p, eol)) {
			if (blank_at == 0)
				blank_at = line;
			p = eol + 1;
			continue;
		}
		if (blank_at != 0 && rows > 0) {
			free(vals.v);
			return averr_set(err, "%s: line %d: blank line inside "
			    "the data", name, blank_at);
		}
		blank_at = 0;
		size_t start = vals.n;

		for (f = p;; ) {
			const char *comma = memchr(f, ',', (size_t)(eol - f));
			const char *fend = comma != NULL ? comma : eol;
			double x = 0;
			int rc = parse_field(f, fend, &x, tok, sizeof tok);

			ncols++;
			if (ncols > CSV_MAX_COLS) {
				free(vals.v);
				return averr_set(err, "%s: line %d: more than "
				    "%d fields", name, line, CSV_MAX_COLS);
			}
			empty |= rc == 3;
			if (rc != 0 && bad == 0) {
				bad = (int)ncols;
				badkind = rc;
			}
			if (rc == 0 && vec_push(&vals, x) != 0) {
				free(vals.v);
				return averr_set(err, "%s: line %d: more "
				    "values than the limit of %zu", name, line,
				    MATRIX_MAX_ELEMS);
			}
			if (comma == NULL)
				break;
			f = comma + 1;
		}
		if (bad != 0 && rows == 0 && !header && !empty) {
			/* The first line names its columns. */
			header = 1;
			vals.n = start;
			p = eol + 1;
			continue;
		}
		if (bad != 0) {
			/* Re-parse the bad field for the message. */
			const char *q = p;
			double x;

			for (int k = 1; k < bad; k++)
				q = (const char *)memchr(q, ',', (size_t)(eol - q)) + 1;
			const char *qe = memchr(q, ',', (size_t)(eol - q));

			parse_field(q, qe != NULL ? qe : eol, &x, tok,
			    sizeof tok);
			free(vals.v);
			if (badkind == 3)
				return averr_set(err, "%s: line %d, field %d: "
				    "empty field", name, line, bad);
			return averr_set(err, "%s: line %d, field %d: '%s' is "
			    "%s", name, line, bad, tok, badkind == 2 ?
			    "not a finite number" : "not a number");
		}
		if (rows == 0)
			cols = ncols;
		else if (ncols != cols) {
			free(vals.v);
			return averr_set(err, "%s: line %d: %zu fields, the "
			    "rows before have %zu", name, line, ncols, cols);
		}
		rows++;
		p = eol + 1;
	}
	if (rows == 0) {
		free(vals.v);
		return averr_set(err, "%s: no data rows", name);
	}
	out->rows = rows;
	out->cols = cols;
	out->data = vals.v;
	if (had_header != NULL)
		*had_header = header;
	return 0;
}

int
csv_load(const char *path, struct matrix *out, int *had_header,
    struct averr *err)
{
	struct filebuf buf;
	int rc;

	matrix_init(out, 0, 0, NULL);
	if (filebuf_read(&buf, path, FILE_MAX_BYTES, err) != 0)
		return -1;
	rc = csv_parse(buf.data, buf.size, path, out, had_header, err);
	filebuf_free(&buf);
	return rc;
}

int
csv_write(FILE *fp, const struct matrix *m, const char *header)
{
	if (header != NULL)
		fprintf(fp, "%s\n", header);
	for (size_t i = 0; i < m->rows; i++) {
		for (size_t j = 0; j < m->cols; j++)
			fprintf(fp, "%s%.17g", j > 0 ? "," : "",
			    MATRIX_AT(m, i, j));
		fputc('\n', fp);
	}
	return ferror(fp) ? -1 : 0;
}
