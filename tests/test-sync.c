/* test-sync.c: the sync score on signals made here: a mouth that is a
 * known delayed, filtered copy of an envelope, and one that is not. */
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

#include "rng.h"
#include "sync.h"

#define FPS 30.0
#define N 1800		/* a minute */
#define NUTT 20

/* A speech-like envelope: noise smoothed to a few hertz, syllables. */
static void
make_envelope(double *e, size_t n, uint64_t seed)
{
	struct rng r;
	double a = 0, b = 0;

	rng_seed(&r, seed, 0);
	for (size_t t = 0; t < n; t++) {
		/* two one-pole low-passes: most power under 8 Hz */
		a += 0.5 * (rng_normal(&r) - a);
		b += 0.5 * (a - b);
		e[t] = b;
	}
}

/* The utterances: NUTT even stretches of 2 s, 1 s apart. */
static void
make_spans(struct sync_span *s)
{
	for (int i = 0; i < NUTT; i++) {
		s[i].start = (size_t)i * 90;
		s[i].len = 60;
	}
}

/* The mouth leading the envelope by lead frames, through a symmetric
 * (zero-phase) smoothing, plus a little noise of its own. */
static void
make_mouth(const double *e, double *m, size_t n, int lead, double noise)
{
	struct rng r;

	rng_seed(&r, 99, 1);
	for (size_t t = 0; t < n; t++) {
		double v = 0, w[3] = { 0.25, 0.5, 0.25 };

		for (int k = -1; k <= 1; k++) {
			long u = (long)t + lead + k;

			if (u < 0)
				u = 0;
			if (u >= (long)n)
				u = (long)n - 1;
			v += w[k + 1] * e[u];
		}
		m[t] = 3 * v + noise * rng_normal(&r);
	}
}

static void
test_copy_is_coherent_and_lag_found(void **state)
{
	static double e[N], m[N];
	struct sync_span s[NUTT];
	struct sync_opts o;
	struct sync_result r;
	struct averr err;

	(void)state;
	make_envelope(e, N, 1);
	make_spans(s);
	sync_opts_default(&o, FPS);
	for (int lead = -6; lead <= 6; lead += 3) {
		make_mouth(e, m, N, lead, 0.01);
		assert_int_equal(sync_measure(m, e, N, s, NUTT, &o, &r, &err),
		    0);
		/* a delay within the 2 s segments costs some coherence */
		assert_true(r.overall.coherence > (abs(lead) <= 3 ? 0.95 :
		    0.8));
		/* mouth leading by lead frames: lag +lead / FPS s */
		assert_true(fabs(r.overall.lag_ms - lead * 1000 / FPS) < 5);
		assert_true(r.overall.percentile > 99);
		assert_true(r.overall.p < 0.01);
		assert_true(r.overall.z > 5);
		assert_int_equal(r.nutt, NUTT);
		for (size_t i = 0; i < r.nutt; i++) {
			assert_true(r.utt[i].coherence > 0.7);
			assert_true(fabs(r.utt[i].lag_ms - lead * 1000 / FPS) <
			    1000 / FPS);
		}
		sync_result_free(&r);
	}
}

/* A mouth leading a slow envelope by more than the lag is searched
 * for: the correlation rises to the edge of the search, and that is no
 * peak, so no lag; within the search the lag is found. */
static void
test_lag_beyond_search_is_none(void **state)
{
	static double e[N], m[N];
	struct sync_span s[NUTT];
	struct sync_opts o;
	struct sync_result r;
	struct averr err;
	struct rng g;
	double a = 0, b = 0;

	(void)state;
	/* correlated over about a second, so the correlation at a lag of
	 * 0.5 s still grows towards the true one of 1 s */
	rng_seed(&g, 7, 0);
	for (size_t t = 0; t < N; t++) {
		a += 0.08 * (rng_normal(&g) - a);
		b += 0.08 * (a - b);
		e[t] = b;
	}
	make_spans(s);
	sync_opts_default(&o, FPS);
	for (int lead = 9; lead <= 30; lead += 21) {
		make_mouth(e, m, N, lead, 0.01);
		assert_int_equal(sync_measure(m, e, N, s, NUTT, &o, &r, &err),
		    0);
		if (lead * 1000 / FPS <= o.max_lag_ms) {
			assert_true(fabs(r.overall.lag_ms - lead * 1000 / FPS) <
			    1000 / FPS);
		} else {
			assert_true(isnan(r.overall.lag_ms));
			/* the edge's correlation is still given */
			assert_true(r.overall.peak_corr > 0.3);
		}
		sync_result_free(&r);
	}
}

static void
test_independent_is_at_null(void **state)
{
	static double e[N], m[N];
	struct sync_span s[NUTT];
	struct sync_opts o;
	struct sync_result r;
	struct averr err;
	int low = 0;

	(void)state;
	make_spans(s);
	sync_opts_default(&o, FPS);
	for (uint64_t seed = 10; seed < 15; seed++) {
		make_envelope(e, N, seed);
		make_envelope(m, N, seed + 100);
		assert_int_equal(sync_measure(m, e, N, s, NUTT, &o, &r, &err),
		    0);
		assert_true(r.overall.nnull >= 200);
		assert_true(fabs(r.overall.z) < 3);
		assert_true(r.overall.p > 0.01);
		assert_true(r.overall.coherence < 0.3);
		low += r.overall.percentile < 50;
		sync_result_free(&r);
	}
	/* not always on one side of the null */
	assert_true(low > 0 && low < 5);
}

static void
test_still_mouth_is_at_null(void **state)
{
	static double e[N], m[N];
	struct sync_span s[NUTT];
	struct sync_opts o;
	struct sync_result r;
	struct averr err;

	(void)state;
	make_envelope(e, N, 3);
	make_spans(s);
	sync_opts_default(&o, FPS);
	/* still at 0, and still at a value whose mean does not round to
	 * itself */
	for (int k = 0; k < 2; k++) {
		for (size_t t = 0; t < N; t++)
			m[t] = k == 0 ? 0 : 1234.5678;
		assert_int_equal(sync_measure(m, e, N, s, NUTT, &o, &r, &err),
		    0);
		assert_true(r.overall.coherence == 0);
		assert_true(r.overall.percentile == 50);
		assert_true(r.overall.p == 1);
		assert_true(r.overall.z == 0);
		assert_true(isnan(r.overall.lag_ms));
		sync_result_free(&r);
	}
}

/* Delaying the sound by 100, 200 and 300 ms moves the lag by as much,
 * within one frame. */
static void
test_shift_reported_back(void **state)
{
	static double e[N], m[N], sh[N];
	struct sync_span s[NUTT];
	struct sync_opts o;
	struct sync_result r;
	struct averr err;
	double base;

	(void)state;
	make_envelope(e, N, 5);
	make_spans(s);
	make_mouth(e, m, N, 2, 0.3);
	sync_opts_default(&o, FPS);
	o.shifts = 20;
	assert_int_equal(sync_measure(m, e, N, s, NUTT, &o, &r, &err), 0);
	base = r.overall.lag_ms;
	sync_result_free(&r);
	for (int ms = 100; ms <= 300; ms += 100) {
		sync_shift(e, N, ms * FPS / 1000, sh);
		assert_int_equal(sync_measure(m, sh, N, s, NUTT, &o, &r, &err),
		    0);
		assert_true(fabs(r.overall.lag_ms - base - ms) < 1000 / FPS);
		sync_result_free(&r);
	}
}

static void
test_refuses_short(void **state)
{
	double e[40] = { 0 }, m[40] = { 0 };
	struct sync_opts o;
	struct sync_result r;
	struct averr err;

	(void)state;
	sync_opts_default(&o, FPS);
	assert_int_equal(sync_measure(m, e, 40, NULL, 0, &o, &r, &err), -1);
	assert_non_null(strstr(err.msg, "too few"));
	assert_null(r.utt);
}

static void
test_shift_interpolates(void **state)
{
	double v[5] = { 0, 1, 2, 3, 4 }, out[5];

	(void)state;
	sync_shift(v, 5, 1.5, out);
	assert_true(out[0] == 0 && out[1] == 0);
	assert_true(fabs(out[2] - 0.5) < 1e-12);
	assert_true(fabs(out[4] - 2.5) < 1e-12);
	sync_shift(v, 5, -1, out);
	assert_true(out[0] == 1 && out[3] == 4 && out[4] == 4);
}

/* The inner-lip area grows with the jaw's opening and is never
 * negative. */
static void
test_inner_area(void **state)
{
	struct matrix t;
	struct averr err;
	double a[5];

	(void)state;
	assert_int_equal(matrix_init(&t, 5, 3, &err), 0);
	for (int i = 0; i < 5; i++)
		MATRIX_AT(&t, i, 2) = -4 + 4.0 * i;	/* h2 -4 .. 12 */
	assert_int_equal(sync_inner_area(&t, a, &err), 0);
	for (int i = 0; i < 5; i++)
		assert_true(a[i] >= 0);
	for (int i = 2; i < 5; i++)
		assert_true(a[i] > a[i - 1]);
	assert_true(a[4] > 100);	/* square pixels of the drawn mouth */
	matrix_free(&t);
}

/* A track that follows the sound and one that does not: told apart,
 * the difference the two overall coherences', mirrored when the two are
 * swapped, and its standard error (the jackknife over the 2 s segments)
 * of the size the utterances' own spread gives (each utterance left out
 * through sync_measure itself). */
static void
test_diff_tells_better_apart(void **state)
{
	static double e[N], good[N], bad[N];
	struct sync_span s[NUTT], rest[NUTT];
	struct sync_opts o;
	struct sync_result rg, rb;
	struct sync_diff d, back;
	struct averr err;
	double left[NUTT], mean = 0, ss = 0, se_utt;

	(void)state;
	make_envelope(e, N, 3);
	make_envelope(bad, N, 103);
	make_mouth(e, good, N, 0, 0.5);
	make_spans(s);
	sync_opts_default(&o, FPS);
	o.shifts = 1;
	o.pairings = 0;
	assert_int_equal(sync_measure(good, e, N, s, NUTT, &o, &rg, &err), 0);
	assert_int_equal(sync_measure(bad, e, N, s, NUTT, &o, &rb, &err), 0);
	assert_int_equal(sync_diff(good, bad, e, N, s, NUTT, &o, &d, &err), 0);
	assert_true(fabs(d.diff - (rg.overall.coherence -
	    rb.overall.coherence)) < 1e-12);
	/* each score's own interval: about it, inside 0 .. 1, the two
	 * apart; none per utterance */
	assert_true(0 <= rb.overall.lo && rb.overall.lo < rb.overall.coherence &&
	    rb.overall.coherence < rb.overall.hi &&
	    rb.overall.hi < rg.overall.lo &&
	    rg.overall.lo < rg.overall.coherence &&
	    rg.overall.coherence < rg.overall.hi && rg.overall.hi < 1);
	assert_true(isnan(rg.utt[0].lo) && isnan(rg.utt[0].hi));
	sync_result_free(&rg);
	sync_result_free(&rb);
	/* 2 s utterances widened to 4 s: three half-overlapping segments */
	assert_int_equal(d.units, 3 * NUTT);
	assert_true(d.lo > 0.1 && d.lo < d.diff && d.diff < d.hi);
	assert_true(sync_diff_apart(&d));
	for (int i = 0; i < NUTT; i++) {
		for (int k = 0, at = 0; k < NUTT; k++)
			if (k != i)
				rest[at++] = s[k];
		assert_int_equal(sync_measure(good, e, N, rest, NUTT - 1, &o,
		    &rg, &err), 0);
		assert_int_equal(sync_measure(bad, e, N, rest, NUTT - 1, &o,
		    &rb, &err), 0);
		left[i] = rg.overall.coherence - rb.overall.coherence;
		mean += left[i] / NUTT;
		sync_result_free(&rg);
		sync_result_free(&rb);
	}
	for (int i = 0; i < NUTT; i++)
		ss += (left[i] - mean) * (left[i] - mean);
	se_utt = sqrt((NUTT - 1.0) / NUTT * ss);
	assert_true(d.se > se_utt / 3 && d.se < se_utt * 3);
	assert_int_equal(sync_diff(bad, good, e, N, s, NUTT, &o, &back, &err),
	    0);
	assert_true(back.diff == -d.diff);
	assert_true(fabs(back.lo + d.hi) < 1e-12 &&
	    fabs(back.hi + d.lo) < 1e-12);
}

/* Two tracks equally in sync (the same mouth, each with noise of its
 * own): told apart only by chance, seldom. */
static void
test_diff_equal_tracks_seldom_apart(void **state)
{
	static double e[N], a[N], b[N], na[N], nb[N];
	struct sync_span s[NUTT];
	struct sync_opts o;
	struct sync_diff d;
	struct averr err;
	int apart = 0;

	(void)state;
	make_spans(s);
	sync_opts_default(&o, FPS);
	for (uint64_t seed = 20; seed < 30; seed++) {
		make_envelope(e, N, seed);
		make_envelope(na, N, seed + 200);
		make_envelope(nb, N, seed + 300);
		make_mouth(e, a, N, 0, 0);
		make_mouth(e, b, N, 0, 0);
		for (size_t t = 0; t < N; t++) {
			a[t] += 2 * na[t];
			b[t] += 2 * nb[t];
		}
		assert_int_equal(sync_diff(a, b, e, N, s, NUTT, &o, &d, &err),
		    0);
		assert_true(isfinite(d.lo) && d.lo < d.hi);
		apart += sync_diff_apart(&d);
	}
	assert_true(apart <= 2);
}

/* Two tracks each right on half the utterances, and a track against
 * itself: not told apart. Too few segments: no interval. */
static void
test_diff_ties_not_apart(void **state)
{
	static double e[N], m[N], noise[N], a[N], b[N];
	struct sync_span s[NUTT];
	struct sync_opts o;
	struct sync_diff d;
	struct averr err;

	(void)state;
	make_envelope(e, N, 4);
	make_envelope(noise, N, 104);
	make_mouth(e, m, N, 0, 0.01);
	for (size_t t = 0; t < N; t++) {
		int even = (t / 90) % 2 == 0;

		a[t] = even ? m[t] : noise[t];
		b[t] = even ? noise[t] : m[t];
	}
	make_spans(s);
	sync_opts_default(&o, FPS);
	assert_int_equal(sync_diff(a, b, e, N, s, NUTT, &o, &d, &err), 0);
	assert_true(fabs(d.diff) < d.hi - d.lo);
	assert_true(d.lo < 0 && d.hi > 0);
	assert_false(sync_diff_apart(&d));
	assert_int_equal(sync_diff(m, m, e, N, s, NUTT, &o, &d, &err), 0);
	assert_true(d.diff == 0 && d.lo == 0 && d.hi == 0);
	assert_false(sync_diff_apart(&d));
	/* 6 s, five segments: too few for an interval (one segment's
	 * coherence is 1 whatever the signals) */
	assert_int_equal(sync_diff(m, noise, e, 180, NULL, 0, &o, &d, &err),
	    0);
	assert_int_equal(d.units, 5);
	assert_true(d.diff > 0.3 && isnan(d.se) && isnan(d.lo) &&
	    isnan(d.hi));
	assert_false(sync_diff_apart(&d));
	o.shifts = 1;
	o.pairings = 0;
	{
		struct sync_result r;

		assert_int_equal(sync_measure(m, e, 180, NULL, 0, &o, &r, &err),
		    0);
		assert_true(isnan(r.overall.lo) && isnan(r.overall.hi));
		sync_result_free(&r);
		assert_int_equal(sync_measure(m, e, 210, NULL, 0, &o, &r, &err),
		    0);
		assert_true(r.overall.lo < r.overall.coherence &&
		    r.overall.coherence <= r.overall.hi);
		sync_result_free(&r);
	}
	/* 7 s, six: one */
	assert_int_equal(sync_diff(m, noise, e, 210, NULL, 0, &o, &d, &err),
	    0);
	assert_int_equal(d.units, SYNC_DIFF_MIN_SEGMENTS);
	assert_true(isfinite(d.lo) && d.lo < d.diff && d.diff < d.hi);
}

/* The pick for a take: a score in time with its sound (at or above the
 * 95th percentile of its null) over one that is not, whatever their
 * coherences; between two alike, the higher coherence, then z. */
static void
test_pick_prefers_in_time(void **state)
{
	struct sync_score in_time = { .coherence = 0.08, .z = 4,
	    .percentile = 99 };
	struct sync_score chance = { .coherence = 0.10, .z = 1,
	    .percentile = 60 };
	struct sync_score better = { .coherence = 0.09, .z = 2,
	    .percentile = 95 };
	struct sync_score tie = { .coherence = 0.08, .z = 5,
	    .percentile = 99.5 };

	(void)state;
	assert_true(sync_score_at_null(&chance));
	assert_false(sync_score_at_null(&better));
	assert_true(sync_score_better(&in_time, &chance));
	assert_false(sync_score_better(&chance, &in_time));
	assert_true(sync_score_better(&better, &in_time));
	assert_true(sync_score_better(&tie, &in_time));
	assert_false(sync_score_better(&in_time, &in_time));
}

int
main(void)
{
	const struct CMUnitTest tests[] = {
		cmocka_unit_test(test_copy_is_coherent_and_lag_found),
		cmocka_unit_test(test_lag_beyond_search_is_none),
		cmocka_unit_test(test_independent_is_at_null),
		cmocka_unit_test(test_still_mouth_is_at_null),
		cmocka_unit_test(test_shift_reported_back),
		cmocka_unit_test(test_refuses_short),
		cmocka_unit_test(test_shift_interpolates),
		cmocka_unit_test(test_inner_area),
		cmocka_unit_test(test_diff_tells_better_apart),
		cmocka_unit_test(test_diff_equal_tracks_seldom_apart),
		cmocka_unit_test(test_diff_ties_not_apart),
		cmocka_unit_test(test_pick_prefers_in_time),
	};

	return cmocka_run_group_tests(tests, NULL, NULL);
}
