/* test-matrix.c: matrices and their BLOB encoding. */
#include "config.h"

#include <float.h>
#include <math.h>
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <string.h>

#include <cmocka.h>

#include "matrix.h"

static void
test_blob_round_trip(void **state)
{
	struct matrix m, back;
	struct averr err;
	unsigned char *blob;
	static const double special[] = { 0.0, -0.0, 1.0, -1.5, DBL_MIN,
	    DBL_MAX, 5e-324, 0.1, 1.0 / 3.0, -2.35628879 };

	(void)state;
	assert_int_equal(matrix_init(&m, 5, 2, &err), 0);
	memcpy(m.data, special, sizeof special);
	blob = test_malloc(matrix_blob_size(&m));
	matrix_to_blob(&m, blob);
	assert_int_equal(matrix_from_blob(&back, 5, 2, blob,
	    matrix_blob_size(&m), &err), 0);
	/* Bit for bit, including the sign of zero. */
	assert_memory_equal(back.data, m.data, sizeof special);
	assert_true(signbit(MATRIX_AT(&back, 0, 1)));
	test_free(blob);
	matrix_free(&m);
	matrix_free(&back);
}

static void
test_blob_is_little_endian(void **state)
{
	struct matrix m;
	struct averr err;
	unsigned char blob[8];
	/* 1.0 is 0x3ff0000000000000: little-endian puts 0xf0 0x3f last. */
	static const unsigned char one[8] = { 0, 0, 0, 0, 0, 0, 0xf0, 0x3f };

	(void)state;
	assert_int_equal(matrix_init(&m, 1, 1, &err), 0);
	m.data[0] = 1.0;
	matrix_to_blob(&m, blob);
	assert_memory_equal(blob, one, 8);
	matrix_free(&m);
}

static void
test_blob_wrong_size(void **state)
{
	struct matrix m;
	struct averr err;
	unsigned char blob[24] = { 0 };

	(void)state;
	assert_int_equal(matrix_from_blob(&m, 2, 2, blob, sizeof blob, &err),
	    -1);
	assert_non_null(strstr(err.msg, "needs 32 bytes"));
}

static void
test_limits(void **state)
{
	struct matrix m;
	struct averr err;

	(void)state;
	assert_int_equal(matrix_init(&m, SIZE_MAX / 2, 4, &err), -1);
	assert_non_null(strstr(err.msg, "limit"));
	assert_int_equal(matrix_init(&m, MATRIX_MAX_ELEMS, 2, &err), -1);
	assert_int_equal(matrix_init(&m, 0, 60, &err), 0);
	assert_null(m.data);
}

static void
test_finite(void **state)
{
	struct matrix m;
	struct averr err;
	size_t r, c;

	(void)state;
	assert_int_equal(matrix_init(&m, 3, 3, &err), 0);
	assert_true(matrix_all_finite(&m, &r, &c));
	MATRIX_AT(&m, 2, 1) = NAN;
	assert_false(matrix_all_finite(&m, &r, &c));
	assert_int_equal(r, 2);
	assert_int_equal(c, 1);
	matrix_free(&m);
}

int
main(void)
{
	const struct CMUnitTest tests[] = {
		cmocka_unit_test(test_blob_round_trip),
		cmocka_unit_test(test_blob_is_little_endian),
		cmocka_unit_test(test_blob_wrong_size),
		cmocka_unit_test(test_limits),
		cmocka_unit_test(test_finite),
	};

	return cmocka_run_group_tests(tests, NULL, NULL);
}
