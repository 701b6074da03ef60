/* csv.c: numeric CSV files, one row per frame. */
#include "config.h"

#include "csv.h"

#include <errno.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>
#include <strings.h>

#include "fileio.h"
#include "text.h"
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

/* The state of a parse, line after line: the values so far (owned) and
 * what the lines before said. */
struct reader {
	const char *name;
	struct vec vals;
	size_t cols, rows;
	int line, header, blank_at;
	char names[128];	/* the header line's start, when header */
};

/* One line [p, eol) (no newline); -1 with err when it is refused. */
static int
read_line(struct reader *r, const char *p, const char *eol, struct averr *err)
{
	const char *name = r->name;
	const char *f;
	size_t ncols = 0, start;
	int bad = 0, badkind = 0, empty = 0, line = ++r->line;
	char tok[80];

	/* A byte order mark (a spreadsheet's "CSV UTF-8") is no part of
	 * the first field: kept, it would make the first row of numbers a
	 * header, and hide a header's names. */
	if (line == 1)
		p += text_bom_len(p, (size_t)(eol - p));
	if (is_blank(p, eol)) {
		if (r->blank_at == 0)
			r->blank_at = line;
		return 0;
	}
	if (r->blank_at != 0 && r->rows > 0)
		return averr_set(err, "%s: line %d: blank line inside the data",
		    name, r->blank_at);
	r->blank_at = 0;
	start = r->vals.n;
	for (f = p;; ) {
		const char *comma = memchr(f, ',', (size_t)(eol - f));
		const char *fend = comma != NULL ? comma : eol;
		double x = 0;
		int rc = parse_field(f, fend, &x, tok, sizeof tok);

		ncols++;
		if (ncols > CSV_MAX_COLS)
			return averr_set(err, "%s: line %d: more than %d fields",
			    name, line, CSV_MAX_COLS);
		empty |= rc == 3;
		if (rc != 0 && bad == 0) {
			bad = (int)ncols;
			badkind = rc;
		}
		if (rc == 0 && vec_push(&r->vals, x) != 0)
			return averr_set(err, "%s: line %d: more values than the "
			    "limit of %zu", name, line, MATRIX_MAX_ELEMS);
		if (comma == NULL)
			break;
		f = comma + 1;
	}
	if (bad != 0 && badkind == 1 && r->rows == 0 && !r->header &&
	    !empty) {
		/* The first line names its columns; NaN or infinity in it is
		 * a row of data refused, never a header dropped. */
		r->header = 1;
		r->vals.n = start;
		snprintf(r->names, sizeof r->names, "%.*s", (int)(eol - p), p);
		return 0;
	}
	if (bad != 0) {
		/* Re-parse the bad field for the message. */
		const char *q = p, *qe;
		double x;

		for (int k = 1; k < bad; k++)
			q = (const char *)memchr(q, ',', (size_t)(eol - q)) + 1;
		qe = memchr(q, ',', (size_t)(eol - q));
		parse_field(q, qe != NULL ? qe : eol, &x, tok, sizeof tok);
		if (badkind == 3)
			return averr_set(err, "%s: line %d, field %d: empty "
			    "field", name, line, bad);
		return averr_set(err, "%s: line %d, field %d: '%s' is %s", name,
		    line, bad, tok, badkind == 2 ? "not a finite number" :
		    "not a number");
	}
	if (r->rows == 0)
		r->cols = ncols;
	else if (ncols != r->cols)
		return averr_set(err, "%s: line %d: %zu fields, the rows before "
		    "have %zu", name, line, ncols, r->cols);
	r->rows++;
	return 0;
}

/* After the last line: the matrix, its values trimmed to their size. */
static int
read_finish(struct reader *r, struct matrix *out, int *had_header,
    struct averr *err)
{
	double *fit;

	if (r->rows == 0)
		return averr_set(err, "%s: no data rows", r->name);
	fit = r->vals.n > 0 ? realloc(r->vals.v, r->vals.n * sizeof *fit) :
	    NULL;
	if (fit != NULL)
		r->vals.v = fit;
	out->rows = r->rows;
	out->cols = r->cols;
	out->data = r->vals.v;
	r->vals.v = NULL;
	if (had_header != NULL)
		*had_header = r->header;
	return 0;
}

int
csv_parse(const char *text, size_t size, const char *name,
    struct matrix *out, int *had_header, struct averr *err)
{
	const char *p = text, *end = text + size;
	struct reader r = { .name = name };
	int rc = 0;

	matrix_init(out, 0, 0, NULL);
	if (had_header != NULL)
		*had_header = 0;
	if (memchr(text, '\0', size) != NULL)
		return averr_set(err, "%s: binary data, not a CSV text", name);
	while (rc == 0 && p < end) {
		const char *eol = memchr(p, '\n', (size_t)(end - p));

		if (eol == NULL)
			eol = end;
		rc = read_line(&r, p, eol, err);
		p = eol + 1;
	}
	if (rc == 0)
		rc = read_finish(&r, out, had_header, err);
	free(r.vals.v);
	return rc;
}

/* csv_load, the header line's start into names (size bytes; "" when
 * there is none) when names is not NULL. */
static int
load_file(const char *path, struct matrix *out, int *had_header,
    char *names, size_t size, struct averr *err)
{
	struct reader r = { .name = path };
	char *line = NULL;
	size_t cap = 0;
	ssize_t len;
	int rc = 0;
	FILE *fp;

	matrix_init(out, 0, 0, NULL);
	if (had_header != NULL)
		*had_header = 0;
	fp = file_open_stream(path, FILE_MAX_BYTES, err);
	if (fp == NULL)
		return -1;
	/* Line by line: the text is never held whole, only the values. */
	for (;;) {
		const char *eol;

		errno = 0;
		if (rc != 0 || (len = getline(&line, &cap, fp)) <= 0)
			break;
		eol = line + len;

		if (memchr(line, '\0', (size_t)len) != NULL) {
			rc = averr_set(err, "%s: binary data, not a CSV text",
			    path);
			break;
		}
		if (eol[-1] == '\n')
			eol--;
		rc = read_line(&r, line, eol, err);
	}
	if (rc == 0 && !feof(fp))	/* a read error, or getline's ENOMEM */
		rc = averr_set(err, "%s: %s", path, errno != 0 ?
		    strerror(errno) : "read failed");
	if (rc == 0)
		rc = read_finish(&r, out, had_header, err);
	if (rc == 0 && names != NULL)
		snprintf(names, size, "%s", r.header ? r.names : "");
	free(line);
	free(r.vals.v);
	fclose(fp);
	return rc;
}

int
csv_load(const char *path, struct matrix *out, int *had_header,
    struct averr *err)
{
	return load_file(path, out, had_header, NULL, 0, err);
}

/* Which of w, h1, h2 the header field [f, e) names (0, 1, 2; spaces,
 * quotes and case aside), -1 for none of them. */
static int
track_column(const char *f, const char *e)
{
	static const char *const dims[] = { "w", "h1", "h2" };

	while (f < e && strchr(" \t\r\"'", *f) != NULL)
		f++;
	while (e > f && strchr(" \t\r\"'", e[-1]) != NULL)
		e--;
	for (int d = 0; d < 3; d++)
		if ((size_t)(e - f) == strlen(dims[d]) &&
		    strncasecmp(f, dims[d], (size_t)(e - f)) == 0)
			return d;
	return -1;
}

/* Whether the header names w, h1 and h2, each once, in another order. */
static int
track_header_reordered(const char *names)
{
	const char *f = names;
	int seen = 0, inorder = 1, n = 0;

	for (;;) {
		const char *comma = strchr(f, ',');
		const char *e = comma != NULL ? comma : f + strlen(f);
		int d = track_column(f, e);

		if (d < 0 || (seen & (1 << d)) || n >= 3)
			return 0;
		seen |= 1 << d;
		inorder &= d == n;
		n++;
		if (comma == NULL)
			break;
		f = comma + 1;
	}
	return n == 3 && !inorder;
}

/* Whether the file at path begins as mouth cues do (Rhubarb's TSV or
 * JSON, Moho switch data): what import cues reads, not a track. */
static int
looks_like_cues(const char *path)
{
	char head[4096];
	size_t n, k = 0;
	FILE *fp = fopen(path, "rb");

	if (fp == NULL)
		return 0;
	n = fread(head, 1, sizeof head - 1, fp);
	fclose(fp);
	head[n] = '\0';
	k = text_bom_len(head, n);
	if (strncmp(head + k, "MohoSwitch1", 11) == 0 ||
	    (head[k] == '{' && strstr(head, "\"mouthCues\"") != NULL))
		return 1;
	/* START<TAB>SHAPE */
	while (head[k] >= '0' && head[k] <= '9')
		k++;
	if (k > 0 && head[k] == '.')
		for (k++; head[k] >= '0' && head[k] <= '9'; k++)
			;
	return k > 0 && head[k] == '\t' && strchr("ABCDEFGHX",
	    head[k + 1]) != NULL && head[k + 1] != '\0' &&
	    (head[k + 2] == '\n' || head[k + 2] == '\r');
}

int
csv_load_track(const char *path, struct matrix *out, struct averr *err)
{
	char names[128];

	if (load_file(path, out, NULL, names, sizeof names, err) != 0) {
		if (looks_like_cues(path))
			averr_set(err, "%s: mouth cues, not a track (a CSV of "
			    "w,h1,h2 a frame): 'avanim import cues' makes a "
			    "set of them", path);
		return -1;
	}
	if (out->cols != 3) {
		averr_set(err, "%s: %zu values a row, expected 3 (w, h1, h2)",
		    path, out->cols);
		matrix_free(out);
		return -1;
	}
	if (track_header_reordered(names)) {
		averr_set(err, "%s: its header names the columns %s; a track's "
		    "are w,h1,h2, in that order", path, names);
		matrix_free(out);
		return -1;
	}
	return 0;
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
