/* test-rig.c: the ece417 rig against values worked out by hand from
 * DATA.md's rule, and the rig file parser. */
#include "config.h"

#include <math.h>
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include <cmocka.h>

#include "fileio.h"
#include "matrix.h"
#include "mesh.h"
#include "rig.h"

/*
 * A 33-vertex mouth of our own with round numbers (0-based vertex i is
 * DATA.md's vertex i + 1). x: corners 1 and 7 at 10 and 50, the upper
 * middle 4 at 30, the lower-middle reference L between 9 (x 26) and 10
 * (x 34) at 30. y: outer upper lip 20, corners and inner upper lip 30,
 * inner lower lip 31, outer lower lip 40; the frame 12-23 around.
 */
static const double mouth_xy[33][2] = {
	{ 10, 30 }, { 16, 20 }, { 22, 20 }, { 30, 20 }, { 38, 20 },
	{ 44, 20 }, { 50, 30 }, { 18, 40 }, { 26, 40 }, { 34, 40 },
	{ 42, 40 },
	/* 12-23: the frame */
	{ 2, 2 }, { 0, 30 }, { 2, 58 }, { 20, 60 }, { 40, 60 }, { 58, 58 },
	{ 60, 30 }, { 58, 2 }, { 20, 0 }, { 30, 0 }, { 40, 0 }, { 30, 60 },
	/* 24-28: inner upper lip; 29-33: inner lower lip */
	{ 14, 30 }, { 22, 30 }, { 30, 30 }, { 38, 30 }, { 46, 30 },
	{ 14, 31 }, { 22, 31 }, { 30, 31 }, { 38, 31 }, { 46, 31 },
};

static void
make_mouth(struct mesh *m)
{
	m->nverts = 33;
	m->xy = malloc(sizeof mouth_xy);
	m->ntris = 1;
	m->tri = calloc(3, sizeof *m->tri);
	assert_non_null(m->xy);
	assert_non_null(m->tri);
	memcpy(m->xy, mouth_xy, sizeof mouth_xy);
	m->tri[1] = 1;
	m->tri[2] = 2;
}

/* Expected position of DATA.md's vertex v (1-based). */
struct expect {
	int v;
	double x, y;
};

static void
check_deform(const struct rig *r, const double p[3], const struct expect *e,
    int ne)
{
	struct mesh m;
	double out[66];
	int moved[34] = { 0 };

	make_mouth(&m);
	rig_deform(r, m.xy, 33, p, out);
	for (int k = 0; k < ne; k++) {
		int i = e[k].v - 1;

		moved[e[k].v] = 1;
		if (fabs(out[2 * i] - e[k].x) > 1e-12 ||
		    fabs(out[2 * i + 1] - e[k].y) > 1e-12)
			fail_msg("vertex %d at (%.15g, %.15g), expected (%g, "
			    "%g)", e[k].v, out[2 * i], out[2 * i + 1], e[k].x,
			    e[k].y);
	}
	/* Every vertex not listed is where it was. */
	for (int v = 1; v <= 33; v++)
		if (!moved[v]) {
			assert_true(out[2 * (v - 1)] == mouth_xy[v - 1][0]);
			assert_true(out[2 * (v - 1) + 1] == mouth_xy[v - 1][1]);
		}
	mesh_free(&m);
}

/* (w, h1, h2) = (4, 2, 6), s = 1: dw = 4, dh1 = 2, dh2 = 6. */
static void
test_ece417_open(void **state)
{
	static const struct expect e[] = {
		/* 1-3: x'1 = 10 - 4/2, x'7 = 50 + 4/2, y'4 = 20 - 2,
		 * y'26 = 30 - 2, y'31 = 31 + 6 */
		{ 1, 8, 30 }, { 7, 52, 30 }, { 4, 30, 18 }, { 26, 30, 28 },
		{ 31, 30, 37 },
		/* upper left, t = (x - 10) / (30 - 10), shifts (-2, -2) t:
		 * 2: t = 0.3 -> (16 - 0.6, 20 - 0.6);
		 * 3: t = 0.6 -> (22 - 1.2, 20 - 1.2);
		 * 24: t = 0.2 -> (14 - 0.4, 30 - 0.4);
		 * 25: t = 0.6 -> (22 - 1.2, 30 - 1.2) */
		{ 2, 15.4, 19.4 }, { 3, 20.8, 18.8 }, { 24, 13.6, 29.6 },
		{ 25, 20.8, 28.8 },
		/* upper right, t = (x - 50) / (30 - 50), shifts (+2, -2) t:
		 * 5: t = 0.6 -> (38 + 1.2, 20 - 1.2);
		 * 6: t = 0.3 -> (44 + 0.6, 20 - 0.6);
		 * 27: t = 0.6 -> (38 + 1.2, 30 - 1.2);
		 * 28: t = 0.2 -> (46 + 0.4, 30 - 0.4) */
		{ 5, 39.2, 18.8 }, { 6, 44.6, 19.4 }, { 27, 39.2, 28.8 },
		{ 28, 46.4, 29.6 },
		/* lower left, L_x = (26 + 34) / 2 = 30,
		 * t = (x - 10) / (30 - 10), shifts (-2, +6) t:
		 * 8: t = 0.4 -> (18 - 0.8, 40 + 2.4);
		 * 9: t = 0.8 -> (26 - 1.6, 40 + 4.8);
		 * 29: t = 0.2 -> (14 - 0.4, 31 + 1.2);
		 * 30: t = 0.6 -> (22 - 1.2, 31 + 3.6) */
		{ 8, 17.2, 42.4 }, { 9, 24.4, 44.8 }, { 29, 13.6, 32.2 },
		{ 30, 20.8, 34.6 },
		/* lower right, t = (x - 50) / (30 - 50), shifts (+2, +6) t:
		 * 10: t = 0.8 -> (34 + 1.6, 40 + 4.8);
		 * 11: t = 0.4 -> (42 + 0.8, 40 + 2.4);
		 * 32: t = 0.6 -> (38 + 1.2, 31 + 3.6);
		 * 33: t = 0.2 -> (46 + 0.4, 31 + 1.2) */
		{ 10, 35.6, 44.8 }, { 11, 42.8, 42.4 }, { 32, 39.2, 34.6 },
		{ 33, 46.4, 32.2 },
	};
	struct rig r;
	double p[3] = { 4, 2, 6 };

	(void)state;
	rig_ece417(&r);
	check_deform(&r, p, e, (int)(sizeof e / sizeof e[0]));
}

/* (w, h1, h2) = (-2, -1, -3), s = 1: dw = -2, dh1 = -1, dh2 = -3; both
 * h1 and h2 below neutral, so step 6 puts back the inner lips. */
static void
test_ece417_closed(void **state)
{
	static const struct expect e[] = {
		/* x'1 = 10 + 1, x'7 = 50 - 1, y'4 = 20 + 1; 26 and 31 are
		 * back at neutral (step 6) */
		{ 1, 11, 30 }, { 7, 49, 30 }, { 4, 30, 21 },
		/* upper left, shifts (+1, +1) t: 2: t = 0.3, 3: t = 0.6;
		 * 24 (t = 0.2) and 25 (t = 0.6) keep x' but get back y */
		{ 2, 16.3, 20.3 }, { 3, 22.6, 20.6 }, { 24, 14.2, 30 },
		{ 25, 22.6, 30 },
		/* upper right, shifts (-1, +1) t: 5: t = 0.6, 6: t = 0.3;
		 * 27: t = 0.6, 28: t = 0.2, y back */
		{ 5, 37.4, 20.6 }, { 6, 43.7, 20.3 }, { 27, 37.4, 30 },
		{ 28, 45.8, 30 },
		/* lower outer lip, shifts (-+1, -3) t: 8: t = 0.4,
		 * 9: t = 0.8, 10: t = 0.8, 11: t = 0.4; 29-33 all back */
		{ 8, 18.4, 38.8 }, { 9, 26.8, 37.6 }, { 10, 33.2, 37.6 },
		{ 11, 41.6, 38.8 },
	};
	struct rig r;
	double p[3] = { -2, -1, -3 };

	(void)state;
	rig_ece417(&r);
	check_deform(&r, p, e, (int)(sizeof e / sizeof e[0]));
}

/* Neutral (1, 1, 1), scale 2, (w, h1, h2) = (3, 0, 2): dw = (3 - 1) 2 =
 * 4, dh1 = (0 - 1) 2 = -2, dh2 = (2 - 1) 2 = 2; h1 - h10 = -1 < 0. */
static void
test_ece417_scale_neutral(void **state)
{
	static const struct expect e[] = {
		/* x'1 = 10 - 2, x'7 = 50 + 2, y'4 = 20 + 2, y'31 = 31 + 2;
		 * 26 back at neutral (step 6, h1 below neutral) */
		{ 1, 8, 30 }, { 7, 52, 30 }, { 4, 30, 22 }, { 31, 30, 33 },
		/* upper left, shifts (-2, +2) t: 2: t = 0.3, 3: t = 0.6,
		 * 24 (t = 0.2), 25 (t = 0.6) with y back */
		{ 2, 15.4, 20.6 }, { 3, 20.8, 21.2 }, { 24, 13.6, 30 },
		{ 25, 20.8, 30 },
		/* upper right, shifts (+2, +2) t: 5: 0.6, 6: 0.3, 27: 0.6,
		 * 28: 0.2 */
		{ 5, 39.2, 21.2 }, { 6, 44.6, 20.6 }, { 27, 39.2, 30 },
		{ 28, 46.4, 30 },
		/* lower left, shifts (-2, +2) t: 8: 0.4, 9: 0.8, 29: 0.2,
		 * 30: 0.6 */
		{ 8, 17.2, 40.8 }, { 9, 24.4, 41.6 }, { 29, 13.6, 31.4 },
		{ 30, 20.8, 32.2 },
		/* lower right, shifts (+2, +2) t: 10: 0.8, 11: 0.4,
		 * 32: 0.6, 33: 0.2 */
		{ 10, 35.6, 41.6 }, { 11, 42.8, 40.8 }, { 32, 39.2, 32.2 },
		{ 33, 46.4, 31.4 },
	};
	struct rig r;
	double p[3] = { 3, 0, 2 };

	(void)state;
	rig_ece417(&r);
	r.scale = 2;
	r.neutral[0] = r.neutral[1] = r.neutral[2] = 1;
	check_deform(&r, p, e, (int)(sizeof e / sizeof e[0]));
}

/* On the real mesh: neutral parameters leave it alone, and moving the
 * whole mesh moves the deformed one by as much (the rule only uses
 * differences of coordinates). */
static void
test_ece417_real_mesh(void **state)
{
	const char *dir = getenv("ECE417_DIR");
	char path[4096];
	struct filebuf buf;
	struct averr err;
	struct mesh m;
	struct rig r;
	double zero[3] = { 0, 0, 0 }, p[3] = { -4.5, 2.25, 12 };
	double a[66], b[66], moved[66];

	(void)state;
	snprintf(path, sizeof path, "%s/mesh.txt", dir ? dir : ".");
	if (dir == NULL || filebuf_read(&buf, path, FILE_MAX_BYTES,
	    &err) != 0) {
		print_message("  the ECE417 data is not there\n");
		skip();
	}
	assert_int_equal(mesh_parse(&m, buf.data, buf.size, path, &err), 0);
	filebuf_free(&buf);
	rig_ece417(&r);
	assert_int_equal(rig_check_mesh(&r, &m, path, &err), 0);
	rig_deform(&r, m.xy, 33, zero, a);
	assert_memory_equal(a, m.xy, sizeof a);
	rig_deform(&r, m.xy, 33, p, a);
	for (int k = 0; k < 66; k++)
		moved[k] = m.xy[k] + (k % 2 ? -1.0 : 1.0);
	rig_deform(&r, moved, 33, p, b);
	for (int k = 0; k < 66; k++)
		assert_true(fabs(b[k] - a[k] - (k % 2 ? -1.0 : 1.0)) < 1e-12);
	/* Vertices 12-23 never move. */
	for (int v = 11; v < 23; v++) {
		assert_true(a[2 * v] == m.xy[2 * v]);
		assert_true(a[2 * v + 1] == m.xy[2 * v + 1]);
	}
	mesh_free(&m);
}

/* --- rig files ----------------------------------------------------- */

static int
parse(struct rig *r, const char *text, struct averr *err)
{
	return rig_parse(r, text, strlen(text), "lips.rig", err);
}

static void
test_rig_file(void **state)
{
	static const char text[] =
	    "# a tiny rig\n"
	    "avanim-rig 1\n"
	    "vertices 4\n"
	    "neutral 1 0 0   # w of the neutral image\n"
	    "clamp h2 -2 5\n"
	    "param w\n"
	    "  1  -0.5 0\n"
	    "  2   0.5 0\n"
	    "param h2\n"
	    "  3   0 1\n"
	    "  4   0.25 0.5\n";
	struct rig r;
	struct averr err;
	double xy[8] = { 0, 0, 10, 0, 5, 5, 5, 9 }, out[8];
	double p[3] = { 3, 7, 9 };

	(void)state;
	assert_int_equal(parse(&r, text, &err), 0);
	assert_int_equal(r.kind, RIG_LINEAR);
	assert_int_equal(r.nverts, 4);
	r.scale = 2;
	rig_deform(&r, xy, 4, p, out);
	/* dw = (3 - 1) 2 = 4; h1 unused; h2 clamped to 5: dh2 = 10. */
	assert_true(out[0] == -2 && out[1] == 0);
	assert_true(out[2] == 12 && out[3] == 0);
	assert_true(out[4] == 5 && out[5] == 15);
	assert_true(out[6] == 7.5 && out[7] == 14);
	rig_free(&r);
}

static void
expect_error(const char *text, const char *msg)
{
	struct rig r;
	struct averr err;

	err.msg[0] = '\0';
	assert_int_equal(parse(&r, text, &err), -1);
	if (strstr(err.msg, msg) == NULL)
		fail_msg("error '%s', expected it to contain '%s'", err.msg,
		    msg);
	assert_null(r.disp);
}

static void
test_rig_file_errors(void **state)
{
	(void)state;
	expect_error("", "lips.rig: empty rig file");
	expect_error("vertices 3\n", "lips.rig: line 1: not a rig file");
	expect_error("avanim-rig 2\n", "line 1: rig format version 2");
	expect_error("avanim-rig 1\nvertices 3\n",
	    "file ends without a 'param' block");
	expect_error("avanim-rig 1\nparam w\n",
	    "line 2: 'param' before the 'vertices' line");
	expect_error("avanim-rig 1\nvertices 3\nparam z\n",
	    "line 3: unknown parameter 'z'");
	expect_error("avanim-rig 1\nvertices 3\nparam w\n4 1 1\n",
	    "line 4: the vertex number 4 is out of range (1 to 3)");
	expect_error("avanim-rig 1\nvertices 3\nparam w\n1 1 1\n1 0 0\n",
	    "line 5: vertex 1 is given twice for w");
	expect_error("avanim-rig 1\nvertices 3\nparam w\n1 1 x\n",
	    "line 4: dy 'x' is not a number");
	expect_error("avanim-rig 1\nvertices 3\nparam w\n1 1\n",
	    "line 4: 2 fields, expected 3");
	expect_error("avanim-rig 1\nvertices 3\nclamp w 2 1\nparam w\n",
	    "line 3: the lower clamp is above the upper one");
	expect_error("avanim-rig 1\nvertices 3\nwobble 1\n",
	    "line 3: unknown line 'wobble'");
	expect_error("avanim-rig 1\nvertices 3\nparam w\nneutral 0 0 0\n",
	    "line 4: 'neutral' after the first 'param' line");
	expect_error("avanim-rig 1\nvertices 3\nparam w\nparam w\n",
	    "line 4: a second block for w");
	expect_error("avanim-rig 1\nvertices 3\nparam w\n1 nan 0\n",
	    "line 4: dx 'nan' is not a number");
	expect_error("avanim-rig 1\n1 0 0\n",
	    "line 2: a vertex line before the first 'param' line");
}

static void
test_rig_check_mesh(void **state)
{
	struct mesh m;
	struct rig r;
	struct averr err;

	(void)state;
	make_mouth(&m);
	rig_ece417(&r);
	assert_int_equal(rig_check_mesh(&r, &m, "m", &err), 0);
	m.xy[2 * 3] = m.xy[0];	/* the upper middle above the corner */
	assert_int_equal(rig_check_mesh(&r, &m, "m", &err), -1);
	m.nverts = 32;
	assert_int_equal(rig_check_mesh(&r, &m, "m", &err), -1);
	assert_non_null(strstr(err.msg, "the rig moves 33 vertices, the mesh "
	    "has 32"));
	m.nverts = 33;
	mesh_free(&m);
}

static void
test_check_track(void **state)
{
	struct mesh m;
	struct rig r;
	struct averr err;
	struct matrix track;
	int *frames;
	size_t nbad;

	(void)state;
	m.nverts = 33;
	m.xy = malloc(sizeof mouth_xy);
	assert_non_null(m.xy);
	memcpy(m.xy, mouth_xy, sizeof mouth_xy);
	/* One triangle: the upper middle 4, the corner 1 and the inner
	 * middle 26; a big h1 lifts 4 ... and 26 with it, but a big
	 * negative w pushes corner 1 past the middle's x. */
	m.ntris = 1;
	m.tri = malloc(3 * sizeof *m.tri);
	assert_non_null(m.tri);
	m.tri[0] = 0;
	m.tri[1] = 3;
	m.tri[2] = 25;
	rig_ece417(&r);
	assert_int_equal(matrix_init(&track, 4, 3, &err), 0);
	MATRIX_AT(&track, 1, 0) = -50;	/* x'1 = 10 + 25 = 35, past 30 */
	MATRIX_AT(&track, 3, 0) = -40;	/* x'1 = 30: degenerate */
	MATRIX_AT(&track, 2, 2) = 5;	/* harmless */
	assert_int_equal(rig_check_track(&r, &m, &track, &frames, &nbad,
	    &err), 0);
	assert_int_equal(nbad, 2);
	assert_int_equal(frames[0], 1);
	assert_int_equal(frames[1], 3);
	free(frames);
	matrix_free(&track);
	mesh_free(&m);
}

int
main(void)
{
	const struct CMUnitTest tests[] = {
		cmocka_unit_test(test_ece417_open),
		cmocka_unit_test(test_ece417_closed),
		cmocka_unit_test(test_ece417_scale_neutral),
		cmocka_unit_test(test_ece417_real_mesh),
		cmocka_unit_test(test_rig_file),
		cmocka_unit_test(test_rig_file_errors),
		cmocka_unit_test(test_rig_check_mesh),
		cmocka_unit_test(test_check_track),
	};

	return cmocka_run_group_tests(tests, NULL, NULL);
}
