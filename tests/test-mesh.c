/* test-mesh.c: the mesh parser and checks. */
#include "config.h"

#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include <cmocka.h>

#include "fileio.h"
#include "mesh.h"

static const char square[] =
    "4\n1 1\n11 1\n11 11\n1 11\n2\n1 2 3\n1 3 4\n";

static void
test_parse_square(void **state)
{
	struct mesh m;
	struct averr err;

	(void)state;
	assert_int_equal(mesh_parse(&m, square, strlen(square), "sq", &err), 0);
	assert_int_equal(m.nverts, 4);
	assert_int_equal(m.ntris, 2);
	/* 1-based in the file, 0-based in memory. */
	assert_true(m.xy[0] == 0.0 && m.xy[1] == 0.0);
	assert_true(m.xy[4] == 10.0 && m.xy[5] == 10.0);
	assert_int_equal(m.tri[3], 0);
	assert_int_equal(m.tri[5], 3);
	assert_int_equal(mesh_check_fits(&m, 11, 11, "img", &err), 0);
	assert_int_equal(mesh_check_fits(&m, 10, 11, "img", &err), -1);
	assert_non_null(strstr(err.msg, "img: vertex 2"));
	mesh_free(&m);
}

static void
test_bad_meshes(void **state)
{
	static const struct {
		const char *text;
		const char *words;
	} bad[] = {
		{ "4\n1 1\n11 1\n11 11\n1 11\n1\n1 2 5\n",
		  "vertex 3 of triangle 1 5 is out of range (1 to 4)" },
		{ "4\n1 1\n11 1\n11 11\n1 11\n1\n0 2 3\n", "out of range" },
		{ "3\n1 1\n5 5\n9 9\n1\n1 2 3\n", "triangle 1 (vertices 1 2 3) "
		  "is degenerate" },
		{ "4\n1 1\n11 1\n11 11\n1 11\n1\n1 2 2\n", "degenerate" },
		{ "4\n1 1\n11 1\n11 11\n", "file ends before x of vertex 4" },
		{ "4\n1 1\n11 x\n11 11\n1 11\n1\n1 2 3\n",
		  "line 3: y of vertex 2 'x' is not a number" },
		{ "2.5\n", "the vertex count 2.5 is not a whole number" },
		{ "99999999\n", "out of range" },
		{ "4\n1 1\n11 1\n11 11\n1 11\n1\n1 2 3\n7\n",
		  "text after the last triangle" },
		{ "4\n1 1\n11 nan\n11 11\n1 11\n1\n1 2 3\n", "is nan" },
		{ "", "file ends before the vertex count" },
	};
	struct mesh m;
	struct averr err;

	(void)state;
	for (size_t k = 0; k < sizeof bad / sizeof bad[0]; k++) {
		assert_int_equal(mesh_parse(&m, bad[k].text,
		    strlen(bad[k].text), "m.txt", &err), -1);
		if (strstr(err.msg, bad[k].words) == NULL ||
		    strncmp(err.msg, "m.txt: ", 7) != 0)
			fail_msg("mesh %zu: message '%s' lacks '%s'", k,
			    err.msg, bad[k].words);
	}
}

/* The ECE417 mesh: 33 vertices, 42 triangles, all inside 130 x 79. */
static void
test_ece417_mesh(void **state)
{
	const char *dir = getenv("ECE417_DIR");
	char path[4096];
	struct filebuf buf;
	struct mesh m;
	struct averr err;

	(void)state;
	snprintf(path, sizeof path, "%s/mesh.txt", dir ? dir : "");
	if (dir == NULL || filebuf_read(&buf, path, 1 << 20, &err) != 0)
		skip();
	assert_int_equal(mesh_parse(&m, buf.data, buf.size, path, &err), 0);
	assert_int_equal(m.nverts, 33);
	assert_int_equal(m.ntris, 42);
	/* Vertex 1 (left corner) is at MATLAB (28, 40). */
	assert_true(m.xy[0] == 27.0 && m.xy[1] == 39.0);
	assert_int_equal(mesh_check_fits(&m, 130, 79, "mouth", &err), 0);
	mesh_free(&m);
	filebuf_free(&buf);
}

int
main(void)
{
	const struct CMUnitTest tests[] = {
		cmocka_unit_test(test_parse_square),
		cmocka_unit_test(test_bad_meshes),
		cmocka_unit_test(test_ece417_mesh),
	};

	return cmocka_run_group_tests(tests, NULL, NULL);
}
