/* mesh.c: triangle meshes over an image, and their text format. */
#include "config.h"

#include "mesh.h"

#include <ctype.h>
#include <errno.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "text.h"

/* A cursor over white-space separated tokens that knows its line. */
struct tokens {
	const char *p;
	const char *end;
	int line;
	const char *name;
};

static int
next_token(struct tokens *t, char *out, size_t outsz, const char *what,
    struct averr *err)
{
	size_t n = 0;

	while (t->p < t->end && isspace((unsigned char)*t->p)) {
		if (*t->p == '\n')
			t->line++;
		t->p++;
	}
	if (t->p >= t->end)
		return averr_set(err, "%s: line %d: file ends before %s",
		    t->name, t->line, what);
	while (t->p < t->end && !isspace((unsigned char)*t->p)) {
		if (n + 1 >= outsz)
			return averr_set(err, "%s: line %d: %s is not a number",
			    t->name, t->line, what);
		out[n++] = *t->p++;
	}
	out[n] = '\0';
	return 0;
}

static int
next_double(struct tokens *t, double *v, const char *what, struct averr *err)
{
	char tok[64];
	char *endp;

	if (next_token(t, tok, sizeof tok, what, err) != 0)
		return -1;
	errno = 0;
	*v = strtod(tok, &endp);
	if (*endp != '\0' || endp == tok || errno == ERANGE)
		return averr_set(err, "%s: line %d: %s '%s' is not a number",
		    t->name, t->line, what, tok);
	if (!isfinite(*v))
		return averr_set(err, "%s: line %d: %s is %s", t->name,
		    t->line, what, tok);
	return 0;
}

static int
next_int(struct tokens *t, long lo, long hi, long *v, const char *what,
    struct averr *err)
{
	double d;

	if (next_double(t, &d, what, err) != 0)
		return -1;
	if (d != floor(d))
		return averr_set(err, "%s: line %d: %s %g is not a whole "
		    "number", t->name, t->line, what, d);
	if (d < (double)lo || d > (double)hi)
		return averr_set(err, "%s: line %d: %s %g is out of range "
		    "(%ld to %ld)", t->name, t->line, what, d, lo, hi);
	*v = (long)d;
	return 0;
}

double
mesh_triangle_area2(const struct mesh *m, const double *xy, int t)
{
	const int *v = &m->tri[3 * t];
	double ax = xy[2 * v[0]], ay = xy[2 * v[0] + 1];
	double bx = xy[2 * v[1]], by = xy[2 * v[1] + 1];
	double cx = xy[2 * v[2]], cy = xy[2 * v[2] + 1];

	return (bx - ax) * (cy - ay) - (by - ay) * (cx - ax);
}

int
mesh_parse(struct mesh *m, const char *text, size_t size, const char *name,
    struct averr *err)
{
	struct tokens t = { text, text + size, 1, name };
	char what[64];
	long n;

	/* an editor's byte order mark is no part of the vertex count */
	t.p += text_bom_len(text, size);
	memset(m, 0, sizeof *m);
	if (next_int(&t, 3, MESH_MAX_VERTICES, &n, "the vertex count",
	    err) != 0)
		return -1;
	m->nverts = (int)n;
	m->xy = calloc((size_t)m->nverts * 2, sizeof *m->xy);
	if (m->xy == NULL)
		return averr_set(err, "%s: out of memory", name);
	for (int v = 0; v < m->nverts; v++) {
		for (int c = 0; c < 2; c++) {
			snprintf(what, sizeof what, "%c of vertex %d",
			    c == 0 ? 'x' : 'y', v + 1);
			if (next_double(&t, &m->xy[2 * v + c], what, err) != 0)
				goto fail;
			m->xy[2 * v + c] -= 1.0;
		}
	}
	if (next_int(&t, 1, MESH_MAX_TRIANGLES, &n, "the triangle count",
	    err) != 0)
		goto fail;
	m->ntris = (int)n;
	m->tri = calloc((size_t)m->ntris * 3, sizeof *m->tri);
	if (m->tri == NULL) {
		averr_set(err, "%s: out of memory", name);
		goto fail;
	}
	for (int k = 0; k < m->ntris; k++) {
		for (int c = 0; c < 3; c++) {
			snprintf(what, sizeof what, "vertex %d of triangle %d",
			    c + 1, k + 1);
			if (next_int(&t, 1, m->nverts, &n, what, err) != 0)
				goto fail;
			m->tri[3 * k + c] = (int)n - 1;
		}
	}
	while (t.p < t.end && isspace((unsigned char)*t.p))
		t.p++;
	if (t.p < t.end) {
		averr_set(err, "%s: line %d: text after the last triangle",
		    name, t.line);
		goto fail;
	}
	for (int k = 0; k < m->ntris; k++) {
		if (fabs(mesh_triangle_area2(m, m->xy, k)) < 2e-6) {
			averr_set(err, "%s: triangle %d (vertices %d %d %d) is "
			    "degenerate", name, k + 1, m->tri[3 * k] + 1,
			    m->tri[3 * k + 1] + 1, m->tri[3 * k + 2] + 1);
			goto fail;
		}
	}
	return 0;
fail:
	mesh_free(m);
	return -1;
}

int
mesh_check_fits(const struct mesh *m, int width, int height, const char *name,
    struct averr *err)
{
	for (int v = 0; v < m->nverts; v++) {
		double x = m->xy[2 * v], y = m->xy[2 * v + 1];

		if (x < 0 || y < 0 || x > width - 1 || y > height - 1)
			return averr_set(err, "%s: vertex %d at (%g, %g) lies "
			    "outside the %d x %d image", name, v + 1, x + 1,
			    y + 1, width, height);
	}
	return 0;
}

int
mesh_copy(struct mesh *dst, const struct mesh *src, struct averr *err)
{
	memset(dst, 0, sizeof *dst);
	dst->xy = malloc((size_t)src->nverts * 2 * sizeof *dst->xy);
	dst->tri = malloc((size_t)src->ntris * 3 * sizeof *dst->tri);
	if (dst->xy == NULL || dst->tri == NULL) {
		mesh_free(dst);
		return averr_set(err, "out of memory for a mesh");
	}
	memcpy(dst->xy, src->xy, (size_t)src->nverts * 2 * sizeof *dst->xy);
	memcpy(dst->tri, src->tri, (size_t)src->ntris * 3 * sizeof *dst->tri);
	dst->nverts = src->nverts;
	dst->ntris = src->ntris;
	return 0;
}

void
mesh_free(struct mesh *m)
{
	free(m->xy);
	free(m->tri);
	memset(m, 0, sizeof *m);
}
