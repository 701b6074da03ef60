/* test-livephones.c: the lips of phones heard so far, each vowel opening
 * by its loudness against the loud vowels before it. */
#include "config.h"

#include <math.h>
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <stdlib.h>
#include <string.h>

#include <cmocka.h>

#include "livephones.h"
#include "viseme.h"

/* A pause, a loud open vowel, a consonant, a vowel at a quarter of its
 * amplitude, a pause: the first vowel has none before it to be measured
 * against (as the table), the second is measured against the first. */
static void
test_lips_by_loudness(void **state)
{
	struct viseme_span spans[] = {
		{ 0.0, 0.5, "_", 1.0 }, { 0.5, 0.8, "a", 1.0 },
		{ 0.8, 0.9, "t", 1.0 }, { 0.9, 1.2, "a", 1.0 },
		{ 1.2, 2.0, "_", 1.0 },
	};
	double amp[] = { 0.001, 0.4, 0.05, 0.1, 0.001 };
	struct viseme_span want[5];
	struct live_phones lp;
	struct averr err;
	double p[3], q[3];

	(void)state;
	memset(&lp, 0, sizeof lp);
	lp.to_fd = lp.from_fd = -1;
	lp.pid = -1;
	lp.spans = malloc(sizeof spans);
	lp.amp = malloc(sizeof amp);
	assert_non_null(lp.spans);
	assert_non_null(lp.amp);
	memcpy(lp.spans, spans, sizeof spans);
	memcpy(lp.amp, amp, sizeof amp);
	lp.nspans = lp.spans_cap = lp.amp_cap = 5;
	memcpy(want, spans, sizeof spans);

	/* 0.65 s: no vowel has ended yet, the table's opening */
	assert_int_equal(live_phones_lips(&lp, 0.65, 2, p, &err), 0);
	assert_int_equal(viseme_at(want, 5, 0.65, 2, q, &err), 0);
	for (int j = 0; j < 3; j++)
		assert_true(p[j] == q[j]);
	/* 1.05 s: the quiet vowel at half the opening (the square root of
	 * a quarter), the loud one before it as the table has it */
	want[3].effort = 0.5;
	assert_int_equal(live_phones_lips(&lp, 1.05, 2, p, &err), 0);
	assert_int_equal(viseme_at(want, 5, 1.05, 2, q, &err), 0);
	for (int j = 0; j < 3; j++)
		assert_true(fabs(p[j] - q[j]) < 1e-12);
	{
		const struct viseme *second;

		assert_true(q[2] < 0.6 * 2 * viseme_of("a", &second)->h2);
	}
	/* long after: both vowels have ended, the loud one still 1 */
	assert_int_equal(live_phones_lips(&lp, 1.9, 2, p, &err), 0);
	assert_true(fabs(p[2]) < 0.5);
	live_phones_close(&lp);
}

int
main(void)
{
	const struct CMUnitTest tests[] = {
		cmocka_unit_test(test_lips_by_loudness),
	};

	return cmocka_run_group_tests(tests, NULL, NULL);
}
