/* test-interior.c: the mouth's inside: an antialiased edge (each pixel
 * takes the share of it the opening covers) and teeth that never break
 * into specks, on the drawn mouth at 1x and 4x. */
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
#include "interior.h"
#include "mesh.h"
#include "mouth.h"
#include "rig.h"

/* The share of pixel (x, y) (the square of side 1 around its centre)
 * inside the polygon poly of n points, by 64 x 64 samples. */
static double
true_cover(const double *poly, int n, int x, int y)
{
	int inside = 0;

	for (int j = 0; j < 64; j++)
		for (int i = 0; i < 64; i++) {
			double px = x - 0.5 + (i + 0.5) / 64;
			double py = y - 0.5 + (j + 0.5) / 64;
			int in = 0;

			for (int k = 0, l = n - 1; k < n; l = k++) {
				const double *a = poly + 2 * k, *b = poly + 2 * l;

				if ((a[1] > py) != (b[1] > py) &&
				    px < (b[0] - a[0]) * (py - a[1]) /
				    (b[1] - a[1]) + a[0])
					in = !in;
			}
			inside += in;
		}
	return inside / 4096.0;
}

/*
 * A black opening over a gray frame: a pixel the contour crosses takes
 * the gray in proportion to what the opening leaves of it, never all or
 * nothing. The contour is a six-sided lens with sloping edges and sharp
 * corners, neutral as a closed line (so the layer shows in full).
 */
static void
test_black_edge_is_antialiased(void **state)
{
	/* 0-based vertices: 0 and 3 the corners, 1-2 the upper lip, 4-5
	 * the lower. */
	static const double closed[6][2] = {
		{ 5, 20 }, { 20, 20 }, { 35, 20 }, { 50, 20 }, { 35, 20.5 },
		{ 20, 20.5 },
	};
	static const double open[6][2] = {
		{ 5.3, 20.2 }, { 19.6, 13.7 }, { 35.2, 14.45 }, { 50.1, 20.6 },
		{ 34.8, 29.35 }, { 20.4, 28.1 },
	};
	struct mesh m = { 6, (double *)closed, 0, NULL };
	struct rig r;
	struct interior in;
	struct image frame;
	struct averr err;
	double poly[12], p[3] = { 0, 0, 0 };
	int crossed = 0;

	(void)state;
	memset(&r, 0, sizeof r);
	r.kind = RIG_LINEAR;
	r.nverts = 6;
	r.scale = 1;
	r.ninner = 6;
	for (int k = 0; k < 6; k++)
		r.inner[k] = k;
	assert_int_equal(image_init(&frame, 60, 40, 1, &err), 0);
	memset(frame.px, 200, 60 * 40);
	assert_int_equal(interior_init(&in, INTERIOR_BLACK, NULL, &frame, &m,
	    &r, "lens", &err), 0);
	memcpy(poly, open, sizeof poly);
	interior_draw(&in, poly, p, &frame);
	for (int y = 0; y < 40; y++)
		for (int x = 0; x < 60; x++) {
			double c = true_cover(poly, 6, x, y);
			double want = 200 * (1 - c), got = frame.px[y * 60 + x];

			/* Four samples across a pixel: within a sixth of the
			 * step from lip to cavity, everywhere. */
			if (fabs(got - want) > 200 / 6.0)
				fail_msg("pixel (%d, %d): %g, its cover %.3f "
				    "wants %.1f", x, y, got, c, want);
			if (c > 0.1 && c < 0.9) {
				crossed++;
				/* Where the contour crosses a pixel it takes
				 * neither side whole: no jump by more than
				 * half the difference. */
				assert_true(got > 200 * 0.05 &&
				    got < 200 * 0.95);
			}
		}
	assert_true(crossed > 40);
	interior_free(&in);
	image_free(&frame);
}

/* The connected regions (8-neighbours) of pixels of frame brighter
 * than level inside box: the size of the smallest, or 0 for none; the
 * count in *regions. */
static int
smallest_bright_region(const struct image *f, int level, int x0, int y0,
    int x1, int y1, int *regions)
{
	int w = f->width, h = f->height, smallest = 0;
	int *stack = malloc(sizeof *stack * (size_t)w * h);
	char *seen = calloc((size_t)w * h, 1);

	assert_non_null(stack);
	assert_non_null(seen);
	*regions = 0;
	for (int y = y0; y <= y1; y++)
		for (int x = x0; x <= x1; x++) {
			int n = 0, size = 0;

			if (seen[y * w + x] || f->px[y * w + x] <= level)
				continue;
			seen[y * w + x] = 1;
			stack[n++] = y * w + x;
			while (n > 0) {
				int at = stack[--n], ax = at % w, ay = at / w;

				size++;
				for (int dy = -1; dy <= 1; dy++)
					for (int dx = -1; dx <= 1; dx++) {
						int bx = ax + dx, by = ay + dy;

						if (bx < x0 || bx > x1 ||
						    by < y0 || by > y1 ||
						    seen[by * w + bx] ||
						    f->px[by * w + bx] <= level)
							continue;
						seen[by * w + bx] = 1;
						stack[n++] = by * w + bx;
					}
			}
			(*regions)++;
			if (smallest == 0 || size < smallest)
				smallest = size;
		}
	free(stack);
	free(seen);
	return smallest;
}

/*
 * The drawn mouth, its mesh and the ece417 rig scaled to it, magnified
 * by zoom, opened from closed to the widest of the course data: the
 * teeth are one band or several teeth, never a speck of under 4
 * pixels, and some opening shows them.
 */
static void
teeth_at_zoom(int zoom)
{
	struct image face, frame;
	struct mesh m;
	struct rig r;
	struct interior in;
	struct averr err;
	double *xy;
	int seen_teeth = 0;

	assert_int_equal(mouth_draw(&face, &err), 0);
	assert_int_equal(mouth_mesh(&m, &err), 0);
	for (int k = 0; k < 2 * m.nverts; k++)
		m.xy[k] *= zoom;
	rig_ece417(&r);
	r.scale = MOUTH_SCALE * zoom;
	assert_int_equal(image_init(&frame, face.width * zoom,
	    face.height * zoom, 1, &err), 0);
	xy = malloc(sizeof *xy * 2 * (size_t)m.nverts);
	assert_non_null(xy);
	/* The lips' colour comes from the face at the mesh's own size. */
	{
		struct image big;

		assert_int_equal(image_init(&big, face.width * zoom,
		    face.height * zoom, 1, &err), 0);
		for (int y = 0; y < big.height; y++)
			for (int x = 0; x < big.width; x++)
				big.px[y * big.width + x] =
				    face.px[(y / zoom) * face.width + x / zoom];
		assert_int_equal(interior_init(&in, INTERIOR_DRAWN, NULL,
		    &big, &m, &r, "drawn", &err), 0);
		image_free(&big);
	}
	for (double h2 = 0; h2 <= 22.3; h2 += 0.25)
		for (double h1 = 0; h1 <= 3; h1 += 1.5) {
			double p[3] = { -2 * h2 / 22.3, h1, h2 };
			int regions, small;

			rig_deform(&r, m.xy, m.nverts, p, xy);
			memset(frame.px, 90, (size_t)frame.width * frame.height);
			interior_draw(&in, xy, p, &frame);
			small = smallest_bright_region(&frame,
			    (int)(0.6 * in.teeth[0]), 0, 0,
			    frame.width - 1, frame.height - 1, &regions);
			if (regions > 0 && small < 4)
				fail_msg("zoom %d, h1 %g, h2 %g: a tooth "
				    "region of %d pixels", zoom, h1, h2, small);
			seen_teeth += regions > 0;
		}
	assert_true(seen_teeth > 10);
	free(xy);
	interior_free(&in);
	image_free(&frame);
	image_free(&face);
	mesh_free(&m);
	rig_free(&r);
}

static void
test_teeth_no_specks_1x(void **state)
{
	(void)state;
	teeth_at_zoom(1);
}

static void
test_teeth_no_specks_4x(void **state)
{
	(void)state;
	teeth_at_zoom(4);
}

int
main(void)
{
	const struct CMUnitTest tests[] = {
		cmocka_unit_test(test_black_edge_is_antialiased),
		cmocka_unit_test(test_teeth_no_specks_1x),
		cmocka_unit_test(test_teeth_no_specks_4x),
	};

	return cmocka_run_group_tests(tests, NULL, NULL);
}
