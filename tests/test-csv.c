/* test-csv.c: the CSV parser. */
#include "config.h"

#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include <cmocka.h>

#include "csv.h"

static int
parse(const char *text, struct matrix *m, int *header, struct averr *err)
{
	return csv_parse(text, strlen(text), "t.csv", m, header, err);
}

static void
test_plain_and_header(void **state)
{
	struct matrix m;
	struct averr err;
	int header;

	(void)state;
	assert_int_equal(parse("w,h1,h2\r\n1,2,3\r\n -4.5 , 5e-1,6\n\n\n", &m,
	    &header, &err), 0);
	assert_int_equal(header, 1);
	assert_int_equal(m.rows, 2);
	assert_int_equal(m.cols, 3);
	assert_true(MATRIX_AT(&m, 1, 0) == -4.5);
	assert_true(MATRIX_AT(&m, 1, 1) == 0.5);
	matrix_free(&m);
	assert_int_equal(parse("7\n8", &m, &header, &err), 0);
	assert_int_equal(header, 0);
	assert_int_equal(m.rows, 2);
	assert_int_equal(m.cols, 1);
	matrix_free(&m);
}

/* Each bad input and the words its message must have. */
static void
test_bad_inputs(void **state)
{
	static const struct {
		const char *text;
		const char *words;
	} bad[] = {
		{ "1,2,3\n4,5\n", "line 2: 2 fields, the rows before have 3" },
		{ "1,2\n3,x\n", "line 2, field 2: 'x' is not a number" },
		{ "1,2\n3,nan\n", "'nan' is not a finite number" },
		{ "1,2\n3,inf\n", "'inf' is not a finite number" },
		{ "1,2\n3,1e999\n", "not a finite number" },
		{ "1,,2\n", "line 1, field 2: empty field" },
		{ "1,2\n\n3,4\n", "line 2: blank line inside the data" },
		{ "", "no data rows" },
		{ "a,b,c\n", "no data rows" },
		{ "1,2\n3,4\n", NULL },
	};
	struct matrix m;
	struct averr err;

	(void)state;
	for (size_t k = 0; k < sizeof bad / sizeof bad[0]; k++) {
		int rc = parse(bad[k].text, &m, NULL, &err);

		if (bad[k].words == NULL) {
			assert_int_equal(rc, 0);
			matrix_free(&m);
			continue;
		}
		assert_int_equal(rc, -1);
		assert_non_null(strstr(err.msg, "t.csv"));
		if (strstr(err.msg, bad[k].words) == NULL)
			fail_msg("input %zu: message '%s' lacks '%s'", k,
			    err.msg, bad[k].words);
		assert_null(strchr(err.msg, '\n'));
	}
}

static void
test_binary_refused(void **state)
{
	struct matrix m;
	struct averr err;
	const char text[] = "1,2\n\0\x01\x02";

	(void)state;
	assert_int_equal(csv_parse(text, sizeof text - 1, "t.csv", &m, NULL,
	    &err), -1);
	assert_non_null(strstr(err.msg, "binary"));
}

static void
test_write_reads_back_exactly(void **state)
{
	struct matrix m, back;
	struct averr err;
	char *buf = NULL;
	size_t len = 0;
	FILE *fp;

	(void)state;
	assert_int_equal(matrix_init(&m, 2, 3, &err), 0);
	for (int k = 0; k < 6; k++)
		m.data[k] = 1.0 / (k + 3) - 0.3;
	fp = open_memstream(&buf, &len);
	assert_int_equal(csv_write(fp, &m, "w,h1,h2"), 0);
	fclose(fp);
	assert_int_equal(csv_parse(buf, len, "m", &back, NULL, &err), 0);
	assert_memory_equal(back.data, m.data, 6 * sizeof(double));
	free(buf);
	matrix_free(&m);
	matrix_free(&back);
}

/* Reading a file line by line (csv_load streams it) gives what parsing
 * its text whole gives: the same matrix, or the same message. */
static void
test_load_streams_as_parse(void **state)
{
	static const struct {
		const char *text;
		size_t len;
	} in[] = {
#define IN(s) { s, sizeof s - 1 }
		IN("w,h1,h2\r\n1,2,3\r\n -4.5 , 5e-1,6\n\n\n"),
		IN("7\n8"),
		IN("1,2,3\n4,5\n"),
		IN("1,2\n3,x\n"),
		IN("1,2\n\n3,4\n"),
		IN(""),
		IN("a,b,c\n"),
		IN("\n\n1,2\n3,4"),
		IN("1,2\n\0\x01\x02"),
#undef IN
	};
	char dir[] = "/tmp/avanim-csv.XXXXXX", path[64];

	(void)state;
	assert_non_null(mkdtemp(dir));
	snprintf(path, sizeof path, "%s/t.csv", dir);
	for (size_t k = 0; k < sizeof in / sizeof in[0]; k++) {
		struct matrix a, b;
		struct averr ea = { "" }, eb = { "" };
		int ha = -1, hb = -1, ra, rb;
		FILE *fp = fopen(path, "wb");

		assert_non_null(fp);
		assert_int_equal(fwrite(in[k].text, 1, in[k].len, fp), in[k].len);
		assert_int_equal(fclose(fp), 0);
		ra = csv_parse(in[k].text, in[k].len, path, &a, &ha, &ea);
		rb = csv_load(path, &b, &hb, &eb);
		assert_int_equal(ra, rb);
		assert_string_equal(ea.msg, eb.msg);
		if (ra == 0) {
			assert_int_equal(ha, hb);
			assert_int_equal(a.rows, b.rows);
			assert_int_equal(a.cols, b.cols);
			assert_memory_equal(a.data, b.data,
			    a.rows * a.cols * sizeof(double));
			matrix_free(&a);
			matrix_free(&b);
		}
	}
	unlink(path);
	rmdir(dir);
}

int
main(void)
{
	const struct CMUnitTest tests[] = {
		cmocka_unit_test(test_plain_and_header),
		cmocka_unit_test(test_bad_inputs),
		cmocka_unit_test(test_binary_refused),
		cmocka_unit_test(test_write_reads_back_exactly),
		cmocka_unit_test(test_load_streams_as_parse),
	};

	return cmocka_run_group_tests(tests, NULL, NULL);
}
