/* test-meshdraw.c: the numbered mesh of a small mouth in a big photo,
 * cropped to the mouth: every number readable, none on another or on a
 * vertex's dot, each near its vertex. */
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

#include "image.h"
#include "mesh.h"
#include "meshdraw.h"
#include "mouth.h"
#include "rig.h"

/* The drawn mouth's mesh shrunk to a mouth about width px wide, its
 * middle at (cx, cy) of a 1024 x 768 photo. */
static void
small_mouth(struct mesh *m, double width, double cx, double cy)
{
	struct averr err;
	double x0 = 1e9, x1 = -1e9, mx, my;

	assert_int_equal(mouth_mesh(m, &err), 0);
	x0 = fmin(m->xy[0], m->xy[12]);
	x1 = fmax(m->xy[0], m->xy[12]);
	mx = (x0 + x1) / 2;
	my = (m->xy[1] + m->xy[13]) / 2;
	for (int v = 0; v < m->nverts; v++) {
		m->xy[2 * v] = cx + (m->xy[2 * v] - mx) * width / (x1 - x0);
		m->xy[2 * v + 1] = cy + (m->xy[2 * v + 1] - my) * width /
		    (x1 - x0);
	}
}

static int
meet(const struct meshdraw_label *a, const struct meshdraw_label *b)
{
	return a->x < b->x + b->w && b->x < a->x + a->w &&
	    a->y < b->y + b->h && b->y < a->y + a->h;
}

/* Whether no two numbers overlap, and none covers a dot (zoom times the
 * image from its origin). */
static void
check_apart(const struct mesh *m, const struct meshdraw_label *lb,
    const int box[4], int zoom, const char *what)
{
	for (int v = 0; v < m->nverts; v++) {
		if (lb[v].w == 0)
			continue;
		for (int u = 0; u < m->nverts; u++) {
			double ux = (m->xy[2 * u] - box[0] + 0.5) * zoom - 0.5;
			double uy = (m->xy[2 * u + 1] - box[1] + 0.5) * zoom -
			    0.5;

			if (ux > lb[v].x - 2 && ux < lb[v].x + lb[v].w + 2 &&
			    uy > lb[v].y - 2 && uy < lb[v].y + lb[v].h + 2)
				fail_msg("%s: vertex %d's number covers the "
				    "dot of %d", what, v + 1, u + 1);
			if (u < v && lb[u].w > 0 && meet(&lb[u], &lb[v]))
				fail_msg("%s: the numbers of %d and %d overlap",
				    what, u + 1, v + 1);
		}
	}
}

static void
check_crop(double width)
{
	struct image img, pic;
	struct mesh m;
	struct rig r;
	struct averr err;
	struct meshdraw_label lb[64];
	int box[4], zoom;

	assert_int_equal(image_init(&img, 1024, 768, 3, &err), 0);
	memset(img.px, 150, (size_t)1024 * 768 * 3);
	small_mouth(&m, width, 500, 400);
	rig_ece417(&r);
	meshdraw_mouth_box(&m, &r, img.width, img.height, box);
	/* The box holds every lip vertex, and is not the whole photo. */
	for (int v = 0; v < 11; v++) {
		assert_true(m.xy[2 * v] >= box[0] &&
		    m.xy[2 * v] <= box[0] + box[2]);
		assert_true(m.xy[2 * v + 1] >= box[1] &&
		    m.xy[2 * v + 1] <= box[1] + box[3]);
	}
	assert_true(box[2] < 4 * width);
	assert_int_equal(meshdraw_sheet_crop(&img, &m, &r, box, &pic, lb,
	    &err), 0);
	zoom = pic.width / box[2];
	assert_true(zoom >= 4);
	assert_int_equal(pic.width, box[2] * zoom);
	assert_int_equal(pic.height, box[3] * zoom);
	for (int v = 0; v < m.nverts; v++) {
		double x = (m.xy[2 * v] - box[0] + 0.5) * zoom - 0.5;
		double y = (m.xy[2 * v + 1] - box[1] + 0.5) * zoom - 0.5;
		int inside = x >= 0 && y >= 0 && x < pic.width &&
		    y < pic.height;

		if (!inside) {
			assert_int_equal(lb[v].w, 0);
			continue;
		}
		/* Every vertex in the picture has its number, in the
		 * picture, near it, on no dot. */
		assert_true(lb[v].w > 0);
		assert_true(lb[v].x >= 0 && lb[v].y >= 0 &&
		    lb[v].x + lb[v].w <= pic.width &&
		    lb[v].y + lb[v].h <= pic.height);
		if (fabs(lb[v].x + lb[v].w / 2.0 - x) > 8 * lb[v].w ||
		    fabs(lb[v].y + lb[v].h / 2.0 - y) > 8 * lb[v].h)
			fail_msg("width %g: vertex %d's number is far from "
			    "it", width, v + 1);
	}
	check_apart(&m, lb, box, zoom, "the mouth cropped");
	image_free(&pic);
	image_free(&img);
	mesh_free(&m);
	rig_free(&r);
}

static void
test_small_mouth_crop(void **state)
{
	(void)state;
	check_crop(40);
}

static void
test_tiny_mouth_crop(void **state)
{
	(void)state;
	check_crop(20);
}

static void
test_larger_mouth_crop(void **state)
{
	(void)state;
	check_crop(120);
}

/* The whole 1024 x 768 photo, not enlarged: the 40 px mouth's numbers
 * are still put apart (further out, with a line to their dots). */
static void
test_whole_photo_apart(void **state)
{
	struct image img, pic;
	struct mesh m;
	struct rig r;
	struct averr err;
	struct meshdraw_label lb[64];
	int whole[4] = { 0, 0, 1024, 768 };

	(void)state;
	assert_int_equal(image_init(&img, 1024, 768, 3, &err), 0);
	memset(img.px, 150, (size_t)1024 * 768 * 3);
	small_mouth(&m, 40, 500, 400);
	rig_ece417(&r);
	assert_int_equal(meshdraw_sheet_crop(&img, &m, &r, whole, &pic, lb,
	    &err), 0);
	assert_int_equal(pic.width, 1024);
	check_apart(&m, lb, whole, 1, "the whole photo");
	image_free(&pic);
	image_free(&img);
	mesh_free(&m);
	rig_free(&r);
}

static void
test_parse_crop(void **state)
{
	int box[4], mouth;

	(void)state;
	assert_int_equal(meshdraw_parse_crop("mouth", box, &mouth), 0);
	assert_int_equal(mouth, 1);
	assert_int_equal(meshdraw_parse_crop("10,20,30,40", box, &mouth), 0);
	assert_int_equal(mouth, 0);
	assert_int_equal(box[0], 10);
	assert_int_equal(box[3], 40);
	assert_int_equal(meshdraw_parse_crop("10,20,0,40", box, &mouth), -1);
	assert_int_equal(meshdraw_parse_crop("10,20,30", box, &mouth), -1);
	assert_int_equal(meshdraw_parse_crop("10,20,30,40,", box, &mouth), -1);
	assert_int_equal(meshdraw_parse_crop("-1,20,30,40", box, &mouth), -1);
	assert_int_equal(meshdraw_parse_crop("lips", box, &mouth), -1);
}

int
main(void)
{
	const struct CMUnitTest tests[] = {
		cmocka_unit_test(test_small_mouth_crop),
		cmocka_unit_test(test_tiny_mouth_crop),
		cmocka_unit_test(test_larger_mouth_crop),
		cmocka_unit_test(test_whole_photo_apart),
		cmocka_unit_test(test_parse_crop),
	};

	return cmocka_run_group_tests(tests, NULL, NULL);
}
