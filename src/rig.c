/* rig.c: how the visual parameters (w, h1, h2) move the vertices of a mesh. */
#include "config.h"

#include "rig.h"

#include <ctype.h>
#include <errno.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "face.h"
#include "text.h"
#include "vec.h"

const char *const rig_param_names[RIG_PARAMS] = { "w", "h1", "h2" };

/* Twice the area under which a deformed triangle counts as degenerate,
 * as mesh_parse does for the neutral mesh. */
#define RIG_DEGENERATE_AREA2 2e-6

/* The longest line of a rig file. */
#define RIG_LINE_MAX 512

/*
 * The ece417 rule's vertices, 0-based (DATA.md numbers them from 1):
 * corners 1 and 7, the upper middles 4 and 26, the inner lower middle
 * 31, the lower-middle reference between 9 and 10.
 */
enum {
	V_LCORNER = 0, V_RCORNER = 6, V_UMID = 3, V_UMID_IN = 25,
	V_LMID_IN = 30, V_LREF_A = 8, V_LREF_B = 9,
	V_UPPER_IN_FIRST = 23, V_UPPER_IN_LAST = 27,
	V_LOWER_IN_FIRST = 28, V_LOWER_IN_LAST = 32
};

/* The four groups of step 5: their vertices, 0-based. */
static const int upper_left[4] = { 1, 2, 23, 24 };
static const int upper_right[4] = { 4, 5, 26, 27 };
static const int lower_left[4] = { 7, 8, 28, 29 };
static const int lower_right[4] = { 9, 10, 31, 32 };

static void
rig_defaults(struct rig *r)
{
	memset(r, 0, sizeof *r);
	r->scale = 1.0;
}

/* The inner-lip contour of the ece417 mesh, 0-based: the left corner,
 * the inner upper lip left to right, the right corner, the inner lower
 * lip right to left. */
static const int ece417_inner[] = { 0, 23, 24, 25, 26, 27, 6, 32, 31, 30,
    29, 28 };

void
rig_ece417(struct rig *r)
{
	rig_defaults(r);
	r->kind = RIG_ECE417;
	r->nverts = FACE_ECE417_VERTICES;
	r->ninner = (int)(sizeof ece417_inner / sizeof ece417_inner[0]);
	memcpy(r->inner, ece417_inner, sizeof ece417_inner);
}

/* The role of vertex v (0-based) in the ece417 mesh (DATA.md). */
static const char *
ece417_role(int v)
{
	if (v == V_LCORNER)
		return "left mouth corner";
	if (v == V_RCORNER)
		return "right mouth corner";
	if (v == V_UMID)
		return "outer upper lip, middle";
	if (v < V_RCORNER)
		return "outer upper lip";
	if (v <= 10)
		return "outer lower lip";
	if (v <= 22)
		return "fixed outer point";
	if (v == V_UMID_IN)
		return "inner upper lip, middle";
	if (v <= V_UPPER_IN_LAST)
		return "inner upper lip";
	if (v == V_LMID_IN)
		return "inner lower lip, middle";
	return "inner lower lip";
}

const char *
rig_vertex_role(const struct rig *r, int v)
{
	if (v < 0 || v >= r->nverts)
		return "no such vertex";
	if (r->kind == RIG_ECE417)
		return ece417_role(v);
	for (int k = 0; k < r->ninner; k++)
		if (r->inner[k] == v)
			return "inner lip";
	for (int k = 0; k < RIG_PARAMS; k++) {
		const double *d = r->disp + ((size_t)k * (size_t)r->nverts +
		    (size_t)v) * 2;

		if (d[0] != 0 || d[1] != 0)
			return "moved by the rig";
	}
	return "fixed";
}

void
rig_free(struct rig *r)
{
	free(r->disp);
	r->disp = NULL;
}

/* --- parsing -------------------------------------------------------- */

struct rig_line {
	char *tok[RIG_INNER_MAX + 1];
	int ntok;
	int num;		/* 1-based line number */
};

/* Split one line into tokens in place (a comment from '#' dropped). */
static int
split_line(char *s, struct rig_line *ln, const char *name, struct averr *err)
{
	char *hash = strchr(s, '#');

	if (hash != NULL)
		*hash = '\0';
	ln->ntok = 0;
	while (*s != '\0') {
		while (isspace((unsigned char)*s))
			*s++ = '\0';
		if (*s == '\0')
			break;
		if (ln->ntok == RIG_INNER_MAX + 1)
			return averr_set(err, "%s: line %d: too many fields",
			    name, ln->num);
		ln->tok[ln->ntok++] = s;
		while (*s != '\0' && !isspace((unsigned char)*s))
			s++;
	}
	return 0;
}

static int
parse_number(const struct rig_line *ln, int k, const char *what, double *v,
    const char *name, struct averr *err)
{
	char *end;

	errno = 0;
	*v = strtod(ln->tok[k], &end);
	if (end == ln->tok[k] || *end != '\0' || errno == ERANGE ||
	    !isfinite(*v))
		return averr_set(err, "%s: line %d: %s '%s' is not a number",
		    name, ln->num, what, ln->tok[k]);
	return 0;
}

static int
parse_whole(const struct rig_line *ln, int k, const char *what, long lo,
    long hi, long *v, const char *name, struct averr *err)
{
	char *end;

	errno = 0;
	*v = strtol(ln->tok[k], &end, 10);
	if (end == ln->tok[k] || *end != '\0' || errno == ERANGE)
		return averr_set(err, "%s: line %d: %s '%s' is not a whole "
		    "number", name, ln->num, what, ln->tok[k]);
	if (*v < lo || *v > hi)
		return averr_set(err, "%s: line %d: %s %ld is out of range "
		    "(%ld to %ld)", name, ln->num, what, *v, lo, hi);
	return 0;
}

static int
param_index(const char *word)
{
	for (int k = 0; k < RIG_PARAMS; k++)
		if (strcmp(word, rig_param_names[k]) == 0)
			return k;
	return -1;
}

static int
expect_fields(const struct rig_line *ln, int n, const char *form,
    const char *name, struct averr *err)
{
	if (ln->ntok != n)
		return averr_set(err, "%s: line %d: %d fields, expected %d "
		    "(%s)", name, ln->num, ln->ntok, n, form);
	return 0;
}

/* The parser's state between lines. */
struct rig_parser {
	struct rig *r;
	const char *name;
	int seen_magic;
	int seen_neutral;
	int param;		/* the current "param" block, -1 before one */
	int seen_param[RIG_PARAMS];
	unsigned char *listed;	/* RIG_PARAMS x nverts: vertex given */
};

/* "inner V V V ...": the inner-lip contour, 1-based, no vertex twice. */
static int
parse_inner(struct rig_parser *p, const struct rig_line *ln,
    struct averr *err)
{
	struct rig *r = p->r;
	long v;

	if (r->nverts == 0)
		return averr_set(err, "%s: line %d: 'inner' before the "
		    "'vertices' line", p->name, ln->num);
	if (r->ninner != 0)
		return averr_set(err, "%s: line %d: a second 'inner' line",
		    p->name, ln->num);
	if (ln->ntok < 4)
		return averr_set(err, "%s: line %d: 'inner' needs at least 3 "
		    "vertices", p->name, ln->num);
	for (int k = 1; k < ln->ntok; k++) {
		if (parse_whole(ln, k, "the vertex number", 1, r->nverts, &v,
		    p->name, err) != 0)
			return -1;
		for (int j = 0; j < r->ninner; j++)
			if (r->inner[j] == (int)v - 1)
				return averr_set(err, "%s: line %d: vertex %ld "
				    "is twice on the inner contour", p->name,
				    ln->num, v);
		r->inner[r->ninner++] = (int)v - 1;
	}
	return 0;
}

static int
parse_header_line(struct rig_parser *p, const struct rig_line *ln,
    struct averr *err)
{
	struct rig *r = p->r;
	const char *w = ln->tok[0];
	long n;
	int k;

	if (strcmp(w, "vertices") == 0) {
		if (r->nverts != 0)
			return averr_set(err, "%s: line %d: a second "
			    "'vertices' line", p->name, ln->num);
		if (expect_fields(ln, 2, "vertices N", p->name, err) != 0 ||
		    parse_whole(ln, 1, "the vertex count", 3,
		    MESH_MAX_VERTICES, &n, p->name, err) != 0)
			return -1;
		r->nverts = (int)n;
		r->disp = calloc((size_t)RIG_PARAMS * (size_t)n * 2,
		    sizeof *r->disp);
		p->listed = calloc((size_t)RIG_PARAMS * (size_t)n, 1);
		if (r->disp == NULL || p->listed == NULL)
			return averr_set(err, "%s: out of memory", p->name);
		return 0;
	}
	if (strcmp(w, "neutral") == 0) {
		if (p->seen_neutral++)
			return averr_set(err, "%s: line %d: a second 'neutral' "
			    "line", p->name, ln->num);
		if (expect_fields(ln, 1 + RIG_PARAMS, "neutral W H1 H2",
		    p->name, err) != 0)
			return -1;
		for (k = 0; k < RIG_PARAMS; k++)
			if (parse_number(ln, 1 + k, "the neutral value",
			    &r->neutral[k], p->name, err) != 0)
				return -1;
		return 0;
	}
	if (strcmp(w, "inner") == 0)
		return parse_inner(p, ln, err);
	if (strcmp(w, "clamp") == 0) {
		if (expect_fields(ln, 4, "clamp NAME LO HI", p->name, err) != 0)
			return -1;
		if ((k = param_index(ln->tok[1])) < 0)
			return averr_set(err, "%s: line %d: unknown parameter "
			    "'%s' (w, h1 or h2)", p->name, ln->num, ln->tok[1]);
		if (r->has_clamp[k])
			return averr_set(err, "%s: line %d: a second clamp for "
			    "%s", p->name, ln->num, ln->tok[1]);
		if (parse_number(ln, 2, "the lower clamp", &r->clamp_lo[k],
		    p->name, err) != 0 ||
		    parse_number(ln, 3, "the upper clamp", &r->clamp_hi[k],
		    p->name, err) != 0)
			return -1;
		if (r->clamp_lo[k] > r->clamp_hi[k])
			return averr_set(err, "%s: line %d: the lower clamp is "
			    "above the upper one", p->name, ln->num);
		r->has_clamp[k] = 1;
		return 0;
	}
	return averr_set(err, "%s: line %d: unknown line '%s' (vertices, "
	    "neutral, clamp, inner, param or a vertex line)", p->name,
	    ln->num, w);
}

static int
parse_rig_line(struct rig_parser *p, struct rig_line *ln, struct averr *err)
{
	struct rig *r = p->r;
	double d[2];
	long v;
	int k;

	if (!p->seen_magic) {
		if (ln->ntok != 2 || strcmp(ln->tok[0], "avanim-rig") != 0)
			return averr_set(err, "%s: line %d: not a rig file "
			    "(the first line must be 'avanim-rig 1')",
			    p->name, ln->num);
		if (strcmp(ln->tok[1], "1") != 0)
			return averr_set(err, "%s: line %d: rig format version "
			    "%s, this avanim reads version 1", p->name,
			    ln->num, ln->tok[1]);
		p->seen_magic = 1;
		return 0;
	}
	if (strcmp(ln->tok[0], "param") == 0) {
		if (r->nverts == 0)
			return averr_set(err, "%s: line %d: 'param' before the "
			    "'vertices' line", p->name, ln->num);
		if (expect_fields(ln, 2, "param NAME", p->name, err) != 0)
			return -1;
		if ((k = param_index(ln->tok[1])) < 0)
			return averr_set(err, "%s: line %d: unknown parameter "
			    "'%s' (w, h1 or h2)", p->name, ln->num, ln->tok[1]);
		if (p->seen_param[k]++)
			return averr_set(err, "%s: line %d: a second block for "
			    "%s", p->name, ln->num, ln->tok[1]);
		p->param = k;
		return 0;
	}
	if (!isdigit((unsigned char)ln->tok[0][0])) {
		if (p->param >= 0)
			return averr_set(err, "%s: line %d: '%s' after the "
			    "first 'param' line (only vertex lines and 'param' "
			    "may follow)", p->name, ln->num, ln->tok[0]);
		return parse_header_line(p, ln, err);
	}
	if (p->param < 0)
		return averr_set(err, "%s: line %d: a vertex line before the "
		    "first 'param' line", p->name, ln->num);
	if (expect_fields(ln, 3, "VERTEX DX DY", p->name, err) != 0 ||
	    parse_whole(ln, 0, "the vertex number", 1, r->nverts, &v,
	    p->name, err) != 0 ||
	    parse_number(ln, 1, "dx", &d[0], p->name, err) != 0 ||
	    parse_number(ln, 2, "dy", &d[1], p->name, err) != 0)
		return -1;
	k = p->param;
	if (p->listed[(size_t)k * (size_t)r->nverts + (size_t)(v - 1)]++)
		return averr_set(err, "%s: line %d: vertex %ld is given twice "
		    "for %s", p->name, ln->num, v, rig_param_names[k]);
	r->disp[((size_t)k * (size_t)r->nverts + (size_t)(v - 1)) * 2] = d[0];
	r->disp[((size_t)k * (size_t)r->nverts + (size_t)(v - 1)) * 2 + 1] =
	    d[1];
	return 0;
}

int
rig_parse(struct rig *r, const char *text, size_t size, const char *name,
    struct averr *err)
{
	struct rig_parser p;
	struct rig_line ln;
	char buf[RIG_LINE_MAX + 1];
	/* an editor's byte order mark is no part of the first line */
	size_t pos = text_bom_len(text, size);
	int rc = 0, any = 0;

	rig_defaults(r);
	r->kind = RIG_LINEAR;
	memset(&p, 0, sizeof p);
	p.r = r;
	p.name = name;
	p.param = -1;
	ln.num = 0;
	while (rc == 0 && pos < size) {
		size_t n = 0;

		ln.num++;
		while (pos < size && text[pos] != '\n') {
			if (text[pos] == '\0') {
				rc = averr_set(err, "%s: line %d: a NUL byte "
				    "(not a text file)", name, ln.num);
				break;
			}
			if (n == RIG_LINE_MAX) {
				rc = averr_set(err, "%s: line %d: longer than "
				    "%d characters", name, ln.num,
				    RIG_LINE_MAX);
				break;
			}
			buf[n++] = text[pos++];
		}
		if (rc != 0)
			break;
		pos++;		/* the newline */
		buf[n] = '\0';
		if ((rc = split_line(buf, &ln, name, err)) != 0 ||
		    ln.ntok == 0)
			continue;
		rc = parse_rig_line(&p, &ln, err);
		any = 1;
	}
	if (rc == 0 && !any)
		rc = averr_set(err, "%s: empty rig file (the first line must "
		    "be 'avanim-rig 1')", name);
	else if (rc == 0 && r->nverts == 0)
		rc = averr_set(err, "%s: line %d: file ends without a "
		    "'vertices' line", name, ln.num);
	else if (rc == 0 && p.param < 0)
		rc = averr_set(err, "%s: line %d: file ends without a 'param' "
		    "block (nothing would move)", name, ln.num);
	free(p.listed);
	if (rc != 0)
		rig_free(r);
	return rc;
}

int
rig_from_text(struct rig *r, const char *text, const char *name,
    struct averr *err)
{
	if (text == NULL)
		return averr_set(err, "%s: the face has no rig", name);
	if (strcmp(text, "ece417") == 0) {
		rig_ece417(r);
		return 0;
	}
	return rig_parse(r, text, strlen(text), name, err);
}

int
rig_check_mesh(const struct rig *r, const struct mesh *m, const char *name,
    struct averr *err)
{
	const double *xy = m->xy;
	double lx;

	if (r->nverts != m->nverts)
		return averr_set(err, "%s: the rig moves %d vertices, the mesh "
		    "has %d", name, r->nverts, m->nverts);
	if (r->kind != RIG_ECE417)
		return 0;
	lx = (xy[2 * V_LREF_A] + xy[2 * V_LREF_B]) / 2;
	if (xy[2 * V_UMID] == xy[2 * V_LCORNER] ||
	    xy[2 * V_UMID] == xy[2 * V_RCORNER] ||
	    lx == xy[2 * V_LCORNER] || lx == xy[2 * V_RCORNER])
		return averr_set(err, "%s: the ece417 rig needs the mouth "
		    "corners (vertices 1 and 7) at another x than the middles "
		    "(vertex 4, and between 9 and 10)", name);
	return 0;
}

/* Move the group's vertices by the corner's x shift dx and the middle's
 * y shift dy, each times t = (x_v - x_corner) / (x_ref - x_corner). */
static void
move_group(const int group[4], const double *xy, double *out, double corner_x,
    double ref_x, double dx, double dy)
{
	for (int k = 0; k < 4; k++) {
		int v = group[k];
		double t = (xy[2 * v] - corner_x) / (ref_x - corner_x);

		out[2 * v] += dx * t;
		out[2 * v + 1] += dy * t;
	}
}

static void
deform_ece417(const double *xy, const double *d, const double *rel,
    double *out)
{
	double dw = d[0], dh1 = d[1], dh2 = d[2];
	double x1 = xy[2 * V_LCORNER], x7 = xy[2 * V_RCORNER];
	double x4 = xy[2 * V_UMID];
	double lx = (xy[2 * V_LREF_A] + xy[2 * V_LREF_B]) / 2;
	double sx1, sx7, sy4;

	/* Steps 1-3: the middles and the corners. */
	out[2 * V_UMID + 1] = xy[2 * V_UMID + 1] - dh1;
	out[2 * V_UMID_IN + 1] = xy[2 * V_UMID_IN + 1] - dh1;
	out[2 * V_LMID_IN + 1] = xy[2 * V_LMID_IN + 1] + dh2;
	out[2 * V_LCORNER] = x1 - dw / 2;
	out[2 * V_RCORNER] = x7 + dw / 2;
	sx1 = out[2 * V_LCORNER] - x1;
	sx7 = out[2 * V_RCORNER] - x7;
	sy4 = out[2 * V_UMID + 1] - xy[2 * V_UMID + 1];
	/* Steps 4-5: the rest of the lips follow by their ratios; the
	 * lower-middle reference L moves down by dh2, its x stays. */
	move_group(upper_left, xy, out, x1, x4, sx1, sy4);
	move_group(upper_right, xy, out, x7, x4, sx7, sy4);
	move_group(lower_left, xy, out, x1, lx, sx1, dh2);
	move_group(lower_right, xy, out, x7, lx, sx7, dh2);
	/* Step 6: a lip that closes past neutral keeps its inner edge. */
	if (rel[1] < 0)
		for (int v = V_UPPER_IN_FIRST; v <= V_UPPER_IN_LAST; v++)
			out[2 * v + 1] = xy[2 * v + 1];
	if (rel[2] < 0)
		for (int v = V_LOWER_IN_FIRST; v <= V_LOWER_IN_LAST; v++) {
			out[2 * v] = xy[2 * v];
			out[2 * v + 1] = xy[2 * v + 1];
		}
}

void
rig_deform(const struct rig *r, const double *xy, int nverts,
    const double *p, double *out)
{
	double rel[RIG_PARAMS], d[RIG_PARAMS];

	for (int k = 0; k < RIG_PARAMS; k++) {
		double v = p[k];

		if (r->has_clamp[k])
			v = v < r->clamp_lo[k] ? r->clamp_lo[k] :
			    v > r->clamp_hi[k] ? r->clamp_hi[k] : v;
		rel[k] = v - r->neutral[k];
		d[k] = rel[k] * r->scale;
	}
	memcpy(out, xy, (size_t)nverts * 2 * sizeof *out);
	if (r->kind == RIG_ECE417) {
		deform_ece417(xy, d, rel, out);
		return;
	}
	for (int k = 0; k < RIG_PARAMS; k++) {
		const double *dk = r->disp + (size_t)k * (size_t)nverts * 2;

		if (d[k] == 0)
			continue;
		for (int i = 0; i < 2 * nverts; i++)
			out[i] += d[k] * dk[i];
	}
}

int
rig_bad_triangles(const struct mesh *m, const double *xy)
{
	int bad = 0;

	for (int t = 0; t < m->ntris; t++) {
		double a0 = mesh_triangle_area2(m, m->xy, t);
		double a1 = mesh_triangle_area2(m, xy, t);

		if (fabs(a1) < RIG_DEGENERATE_AREA2 || (a0 > 0) != (a1 > 0))
			bad++;
	}
	return bad;
}

int
rig_check_track(const struct rig *r, const struct mesh *m,
    const struct matrix *track, int **frames, size_t *nbad,
    struct averr *err)
{
	double *xy = malloc((size_t)m->nverts * 2 * sizeof *xy);
	size_t cap = 0;

	*frames = NULL;
	*nbad = 0;
	if (xy == NULL)
		return averr_set(err, "out of memory for a mesh");
	for (size_t f = 0; f < track->rows; f++) {
		rig_deform(r, m->xy, m->nverts, &MATRIX_AT(track, f, 0), xy);
		if (rig_bad_triangles(m, xy) == 0)
			continue;
		if (VEC_GROW_FROM(*frames, *nbad + 1, cap, 64) != 0) {
				free(xy);
				free(*frames);
				*frames = NULL;
				*nbad = 0;
				return averr_set(err, "out of memory");
		}
		(*frames)[(*nbad)++] = (int)f;
	}
	free(xy);
	return 0;
}
