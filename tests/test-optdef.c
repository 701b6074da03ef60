/* test-optdef.c: option rows parse their values into their destinations. */
#include "config.h"

#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <string.h>

#include <cmocka.h>

#include "optdef.h"

/* A request of every kind of destination. */
struct req {
	int flag;
	const char *text;
	const char *name;
	int count;
	double rate;
	int rate_given;
	double level;
	int word;
	struct optdef_ranges ranges;
	int twice;
};

static const char *const words[] = { "png", "y4m", "mp4", NULL };

/* A callback: the value's length, twice. */
static int
twice_len(void *dest, const struct optdef *o, const char *arg,
    struct averr *err)
{
	if (arg[0] == '\0')
		return averr_set(err, "--%s needs a value", o->name);
	*(int *)dest = 2 * (int)strlen(arg) + o->id;
	return 0;
}

static const struct optdef rows[] = {
	OPT_FLAG('f', "flag", struct req, flag, "a flag"),
	OPT_STRING(0, "text", "T", struct req, text, "text"),
	OPT_NAME(0, "name", "N", struct req, name, "a name"),
	OPT_INT(0, "count", "N", struct req, count, 1, 10, "1 to 10"),
	OPT_NUMBER_SEEN(0, "rate", "R", struct req, rate, rate_given, 0, 100,
	    "above 0, at most 100"),
	OPT_NUMBER(0, "level", "L", struct req, level, -200, 0, "-200 to 0",
	    .flags = OPTDEF_FROM_LO),
	OPT_WORDS(0, "format", "F", struct req, word, words, "a format"),
	OPT_RANGES(0, "reps", "LIST", struct req, ranges, 0, 99, "ranges"),
	OPT_CALLBACK(0, "twice", "S", struct req, twice, twice_len, 1,
	    "a callback"),
	OPT_END
};

/* The row named name. */
static const struct optdef *
row(const char *name)
{
	for (const struct optdef *o = rows; o->name != NULL; o++)
		if (strcmp(o->name, name) == 0)
			return o;
	fail_msg("no row %s", name);
	return NULL;
}

static void
test_values_reach_their_members(void **state)
{
	struct req q;
	struct averr err;

	(void)state;
	memset(&q, 0, sizeof q);
	assert_int_equal(optdef_apply(row("flag"), &q, NULL, &err), 0);
	assert_int_equal(optdef_apply(row("text"), &q, "a b", &err), 0);
	assert_int_equal(optdef_apply(row("name"), &q, "set-1", &err), 0);
	assert_int_equal(optdef_apply(row("count"), &q, "10", &err), 0);
	assert_int_equal(optdef_apply(row("rate"), &q, "29.97", &err), 0);
	assert_int_equal(optdef_apply(row("level"), &q, "-200", &err), 0);
	assert_int_equal(optdef_apply(row("format"), &q, "mp4", &err), 0);
	assert_int_equal(optdef_apply(row("reps"), &q, "1-3,7", &err), 0);
	assert_int_equal(optdef_apply(row("twice"), &q, "abc", &err), 0);
	assert_int_equal(q.flag, 1);
	assert_string_equal(q.text, "a b");
	assert_string_equal(q.name, "set-1");
	assert_int_equal(q.count, 10);
	assert_true(q.rate == 29.97);
	assert_int_equal(q.rate_given, 1);
	assert_true(q.level == -200);
	assert_int_equal(q.word, 2);
	assert_int_equal(q.ranges.n, 2);
	assert_int_equal(q.ranges.from[0], 1);
	assert_int_equal(q.ranges.to[0], 3);
	assert_int_equal(q.ranges.from[1], 7);
	assert_int_equal(q.ranges.to[1], 7);
	assert_int_equal(q.twice, 7);
}

/* apply ROW VALUE: refused with a message naming the option; the
 * destination is left as it was. */
static void
refused(const char *name, const char *value, const char *says)
{
	struct req q;
	struct averr err;

	memset(&q, 0, sizeof q);
	assert_int_equal(optdef_apply(row(name), &q, value, &err), -1);
	if (strstr(err.msg, says) == NULL)
		fail_msg("--%s %s: \"%s\" does not say \"%s\"", name, value,
		    err.msg, says);
	assert_int_equal(q.count, 0);
	assert_int_equal(q.rate_given, 0);
	assert_int_equal(q.word, 0);
	assert_int_equal(q.ranges.n, 0);
}

static void
test_bad_values_are_refused(void **state)
{
	(void)state;
	refused("name", "a b", "--name must be 1 to 200 characters");
	refused("name", "", "--name must be 1 to 200 characters");
	refused("count", "0", "--count: '0' is not a whole number from 1 to 10");
	refused("count", "3x", "is not a whole number");
	refused("rate", "0", "--rate must be above 0 and at most 100");
	refused("rate", "100.5", "--rate must be above 0 and at most 100");
	refused("rate", "nan", "--rate: 'nan' is not a number");
	/* strtod would read it as 16 */
	refused("rate", "0x10", "--rate: '0x10' is not a number");
	refused("level", "0.5", "--level must be from -200 to 0");
	refused("format", "gif", "--format is png, y4m or mp4");
	refused("reps", "3-1", "--reps: '3-1' is not a list");
	refused("reps", "1,,2", "is not a list");
	refused("reps", "100", "from 0 to 99");
	refused("twice", "", "--twice needs a value");
}

int
main(void)
{
	const struct CMUnitTest tests[] = {
		cmocka_unit_test(test_values_reach_their_members),
		cmocka_unit_test(test_bad_values_are_refused),
	};

	return cmocka_run_group_tests(tests, NULL, NULL);
}
