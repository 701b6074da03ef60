/* test-stream.c: the streaming front end gives the offline features. */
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

#include "audio.h"
#include "stream.h"

static const double PI = 3.14159265358979323846;

/* A deterministic generator, uniform in [-1, 1). */
static double
noise(uint64_t *s)
{
	*s = *s * 6364136223846793005ULL + 1442695040888963407ULL;
	return (double)(*s >> 11) / 4503599627370496.0 - 1.0;
}

/* A speech-like signal of n samples at rate Hz: voiced bursts (a
 * 120 Hz pulse train through a resonance) between quiet noise, so that
 * frames fall both sides of the floor. */
static void
speechlike(double *x, size_t n, double rate, uint64_t seed)
{
	double y1 = 0, y2 = 0, f = 700, r = 0.97;
	double a1 = 2 * r * cos(2 * PI * f / rate), a2 = -r * r;

	for (size_t i = 0; i < n; i++) {
		double t = (double)i / rate;
		int voiced = fmod(t, 0.6) < 0.35;
		double e = voiced && fmod(t, 1 / 120.0) < 1 / rate ? 1 : 0;
		double y = e + a1 * y1 + a2 * y2;

		y2 = y1;
		y1 = y;
		x[i] = (voiced ? 0.05 * y : 0) + 0.0005 * noise(&seed);
	}
}

/* The rows the stream gives when fed x in pieces of the sizes pieces
 * cycles through, into out (rows x dims, made here). */
static void
stream_rows(const struct audio_opts *o, const double *x, size_t n,
    double rate, const size_t *pieces, size_t npieces, struct matrix *out,
    struct matrix *energy)
{
	struct stream_fe s;
	struct averr err;
	size_t at = 0, k = 0, rows = 0, t;
	size_t frames = audio_frame_count(n, rate, o->fps);
	double e;

	assert_int_equal(matrix_init(out, frames, audio_feature_dims(o),
	    &err), 0);
	assert_int_equal(matrix_init(energy, frames, 1, &err), 0);
	assert_int_equal(stream_fe_init(&s, o, rate, &err), 0);
	for (;;) {
		size_t len = pieces[k++ % npieces];

		if (at < n) {
			if (len > n - at)
				len = n - at;
			assert_int_equal(stream_fe_push(&s, x + at, len, &err),
			    0);
			at += len;
		} else {
			assert_int_equal(stream_fe_end(&s, &err), 0);
		}
		while (rows < frames && stream_fe_next(&s,
		    &MATRIX_AT(out, rows, 0), &e, &t)) {
			assert_int_equal(t, rows);
			/* a row comes once the samples it rests on have */
			if (!s.ended)
				assert_true((double)at / rate >=
				    ((double)t + 1 + o->context) / o->fps);
			energy->data[rows] = e;
			rows++;
		}
		if (s.ended)
			break;
	}
	assert_int_equal(rows, frames);
	assert_int_equal(stream_fe_next(&s, out->data, &e, &t), 0);
	stream_fe_free(&s);
}

/* The largest difference of two matrices of one shape. */
static double
max_diff(const struct matrix *a, const struct matrix *b)
{
	double d = 0;

	assert_int_equal(a->rows, b->rows);
	assert_int_equal(a->cols, b->cols);
	for (size_t i = 0; i < a->rows * a->cols; i++)
		d = fmax(d, fabs(a->data[i] - b->data[i]));
	return d;
}

/* Stream and offline agree at rate Hz under cmn, for several ways to
 * cut the samples. */
static void
check_rate(double rate, enum frontend_cmn cmn, int context)
{
	struct audio_opts o;
	struct audio_signal sig;
	struct matrix off, offe, on, one;
	struct averr err;
	static const size_t cuts[][3] = { { 1, 7, 333 }, { 160, 160, 160 },
	    { 4000, 1, 2047 } };
	size_t n = (size_t)(2.3 * rate) + 17;

	audio_opts_default(&o);
	o.cmn = cmn;
	o.context = context;
	sig.rate = rate;
	sig.n = n;
	sig.x = malloc(n * sizeof *sig.x);
	assert_non_null(sig.x);
	speechlike(sig.x, n, rate, 7);
	assert_int_equal(audio_analyse(&sig, &o, &off, &offe, &err), 0);
	{
		struct matrix stacked;

		assert_int_equal(audio_stack_context(&off, o.context, &stacked,
		    &err), 0);
		matrix_free(&off);
		off = stacked;
	}
	for (size_t c = 0; c < sizeof cuts / sizeof cuts[0]; c++) {
		stream_rows(&o, sig.x, n, rate, cuts[c], 3, &on, &one);
		assert_true(max_diff(&off, &on) <= 1e-8);
		assert_true(max_diff(&offe, &one) <= 1e-8);
		matrix_free(&on);
		matrix_free(&one);
	}
	matrix_free(&off);
	matrix_free(&offe);
	audio_signal_free(&sig);
}

static void
test_same_rate_causal(void **state)
{
	(void)state;
	check_rate(8000, FRONTEND_CMN_CAUSAL, 2);
	check_rate(8000, FRONTEND_CMN_CAUSAL, 0);
}

static void
test_resampled(void **state)
{
	(void)state;
	check_rate(16000, FRONTEND_CMN_CAUSAL, 2);
	check_rate(44100, FRONTEND_CMN_NONE, 1);
	check_rate(11025, FRONTEND_CMN_CAUSAL, 0);
}

/* The causal mean follows a step in the channel with its time constant:
 * a constant offset on every coefficient is gone after a few tau. */
static void
test_causal_mean(void **state)
{
	struct audio_opts o;
	struct audio_cmn c;
	double cep[12];

	(void)state;
	audio_opts_default(&o);
	o.cmn = FRONTEND_CMN_CAUSAL;
	audio_cmn_init(&c, &o);
	for (int t = 0; t < 30 * 30; t++) {
		for (int k = 0; k < 12; k++)
			cep[k] = (t < 300 ? 1.0 : 3.0) + k;
		audio_cmn_frame(&c, cep, -20);
		if (t == 0 || t == 299)
			assert_true(fabs(cep[5]) < 1e-12);
		if (t == 300)	/* just after the step: most of it shows */
			assert_true(cep[5] > 1.9);
		if (t == 300 + (int)(30 * FRONTEND_CMN_TAU))
			/* one tau on: 1/e of it left */
			assert_true(fabs(cep[5] - 2 * exp(-1)) < 0.05);
	}
	assert_true(fabs(cep[0]) < 0.01);
	/* a frame under the floor neither counts nor moves the mean */
	for (int k = 0; k < 12; k++)
		cep[k] = 100;
	audio_cmn_frame(&c, cep, -90);
	assert_true(cep[0] > 96);
}

/* A stream refuses the mean of a whole recording, and samples after its
 * end. */
static void
test_refusals(void **state)
{
	struct audio_opts o;
	struct stream_fe s;
	struct averr err;
	double x[8] = { 0 };

	(void)state;
	audio_opts_default(&o);
	assert_int_not_equal(stream_fe_init(&s, &o, 8000, &err), 0);
	assert_non_null(strstr(err.msg, "cmn none or causal"));
	o.cmn = FRONTEND_CMN_NONE;
	assert_int_equal(stream_fe_init(&s, &o, 8000, &err), 0);
	assert_int_not_equal(stream_fe_end(&s, &err), 0);
	assert_int_equal(stream_fe_push(&s, x, 8, &err), 0);
	assert_int_equal(stream_fe_end(&s, &err), 0);
	assert_int_not_equal(stream_fe_push(&s, x, 8, &err), 0);
	stream_fe_free(&s);
}

int
main(void)
{
	const struct CMUnitTest tests[] = {
		cmocka_unit_test(test_same_rate_causal),
		cmocka_unit_test(test_resampled),
		cmocka_unit_test(test_causal_mean),
		cmocka_unit_test(test_refusals),
	};

	return cmocka_run_group_tests(tests, NULL, NULL);
}
