/* test-metrics.c: metrics against a second, two-pass computation. */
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

#include "evalreport.h"
#include "featureset.h"
#include "json.h"
#include "jsonread.h"
#include "metrics.h"
#include "utterance.h"

#define N 60

/* A deterministic track: truth and a noisy prediction. */
static void
make_track(struct matrix *t, struct matrix *p, unsigned seed)
{
	assert_int_equal(matrix_init(t, N, 3, NULL), 0);
	assert_int_equal(matrix_init(p, N, 3, NULL), 0);
	for (int i = 0; i < N; i++)
		for (int d = 0; d < 3; d++) {
			double x = sin(0.3 * i + d + seed) * (d + 1) * 2;

			MATRIX_AT(t, i, d) = x;
			MATRIX_AT(p, i, d) = 0.7 * x + cos(1.7 * i * (d + 1) +
			    seed) - 0.2;
		}
}

/* Two-pass RMSE and Pearson of the frames with sel[i] set. */
static void
reference(const struct matrix *t, const struct matrix *p,
    const int *sel, double rmse[4], double corr[4], double nrmse[3],
    size_t *frames)
{
	double n = 0, all = 0, csum = 0;

	for (int i = 0; i < N; i++)
		n += sel[i];
	*frames = (size_t)n;
	for (int d = 0; d < 3; d++) {
		double mt = 0, mp = 0, sse = 0, ssn = 0, c = 0, vt = 0, vp = 0;

		for (int i = 0; i < N; i++)
			if (sel[i]) {
				mt += MATRIX_AT(t, i, d) / n;
				mp += MATRIX_AT(p, i, d) / n;
			}
		for (int i = 0; i < N; i++) {
			double a = MATRIX_AT(t, i, d), b = MATRIX_AT(p, i, d);

			if (!sel[i])
				continue;
			sse += (a - b) * (a - b);
			ssn += a * a;
			c += (a - mt) * (b - mp);
			vt += (a - mt) * (a - mt);
			vp += (b - mp) * (b - mp);
		}
		rmse[d] = sqrt(sse / n);
		nrmse[d] = sqrt(ssn / n);
		corr[d] = c / sqrt(vt * vp);
		all += sse;
		csum += corr[d];
	}
	rmse[3] = sqrt(all / (3 * n));
	corr[3] = csum / 3;
}

static void
check_row(const struct metrics_row *r, const struct matrix *t,
    const struct matrix *p, const int *sel)
{
	double rmse[4], corr[4], nrmse[3];
	size_t frames;

	reference(t, p, sel, rmse, corr, nrmse, &frames);
	assert_int_equal(r->frames, frames);
	for (int d = 0; d < 4; d++) {
		assert_float_equal(r->rmse[d], rmse[d], 1e-12);
		assert_float_equal(r->corr[d], corr[d], 1e-12);
	}
	for (int d = 0; d < 3; d++)
		assert_float_equal(r->neutral_rmse[d], nrmse[d], 1e-12);
}

/* Utterances at 5-9, 20-24, 40-44, labelled a, b, a: spans 5-19,
 * 20-39, 40-59; frames 0-4 are in none. */
static const struct segment segs[3] = {
	{ 5, 9, "a" }, { 20, 24, "b" }, { 40, 44, "a" }
};

static void
speech_mask(unsigned char *speech)
{
	for (int i = 0; i < N; i++)
		speech[i] = (unsigned char)(i % 7 != 3);
}

static void
test_overall_and_labels(void **state)
{
	struct matrix t, p;
	struct metrics m;
	struct metrics_result r;
	unsigned char speech[N];
	int sel[N];

	(void)state;
	make_track(&t, &p, 1);
	speech_mask(speech);
	metrics_init(&m);
	assert_int_equal(metrics_add(&m, &t, &p, speech, segs, 3, NULL), 0);
	assert_int_equal(metrics_finish(&m, &r, NULL), 0);
	for (int i = 0; i < N; i++)
		sel[i] = speech[i];
	check_row(&r.overall, &t, &p, sel);
	assert_int_equal(r.ndigits, 2);
	assert_string_equal(r.digits[0].label, "a");
	assert_string_equal(r.digits[1].label, "b");
	for (int i = 0; i < N; i++)
		sel[i] = speech[i] && ((i >= 5 && i < 20) || i >= 40);
	check_row(&r.digits[0], &t, &p, sel);
	for (int i = 0; i < N; i++)
		sel[i] = speech[i] && i >= 20 && i < 40;
	check_row(&r.digits[1], &t, &p, sel);
	metrics_result_free(&r);
	metrics_free(&m);
	matrix_free(&t);
	matrix_free(&p);
}

/* Two sets added one after the other pool like one. */
static void
test_pooled(void **state)
{
	struct matrix t1, p1, t2, p2, t, p;
	struct metrics m, whole;
	struct metrics_result r, rw;
	struct segment one[1] = { { 0, 3, "" } };
	struct segment two[2] = { { 0, 3, "" }, { N, N + 3, "" } };

	(void)state;
	make_track(&t1, &p1, 2);
	make_track(&t2, &p2, 3);
	assert_int_equal(matrix_init(&t, 2 * N, 3, NULL), 0);
	assert_int_equal(matrix_init(&p, 2 * N, 3, NULL), 0);
	memcpy(t.data, t1.data, N * 3 * sizeof(double));
	memcpy(t.data + N * 3, t2.data, N * 3 * sizeof(double));
	memcpy(p.data, p1.data, N * 3 * sizeof(double));
	memcpy(p.data + N * 3, p2.data, N * 3 * sizeof(double));
	metrics_init(&m);
	metrics_init(&whole);
	assert_int_equal(metrics_add(&m, &t1, &p1, NULL, one, 1, NULL), 0);
	assert_int_equal(metrics_add(&m, &t2, &p2, NULL, one, 1, NULL), 0);
	/* In the whole set the second utterance is index 1: "#1", so
	 * relabel it "#0" to pool like the two sets. */
	snprintf(two[1].label, sizeof two[1].label, "#0");
	assert_int_equal(metrics_add(&whole, &t, &p, NULL, two, 2, NULL), 0);
	assert_int_equal(metrics_finish(&m, &r, NULL), 0);
	assert_int_equal(metrics_finish(&whole, &rw, NULL), 0);
	assert_int_equal(r.ndigits, 1);
	assert_string_equal(r.digits[0].label, "#0");
	assert_int_equal(r.overall.frames, 2 * N);
	for (int d = 0; d < 4; d++) {
		assert_float_equal(r.overall.rmse[d], rw.overall.rmse[d],
		    1e-12);
		assert_float_equal(r.overall.corr[d], rw.overall.corr[d],
		    1e-12);
		assert_float_equal(r.digits[0].rmse[d], rw.digits[0].rmse[d],
		    1e-12);
	}
	metrics_result_free(&r);
	metrics_result_free(&rw);
	metrics_free(&m);
	metrics_free(&whole);
	matrix_free(&t1);
	matrix_free(&p1);
	matrix_free(&t2);
	matrix_free(&p2);
	matrix_free(&t);
	matrix_free(&p);
}

/* The neutral predictor: RMSE is the root mean square of the truth, and
 * a constant prediction has no correlation. */
static void
test_neutral_and_shapes(void **state)
{
	struct matrix t, p, z, bad;
	struct metrics m;
	struct metrics_result r;
	struct averr err;

	(void)state;
	make_track(&t, &p, 4);
	assert_int_equal(matrix_init(&z, N, 3, NULL), 0);
	metrics_init(&m);
	assert_int_equal(metrics_add(&m, &t, &z, NULL, NULL, 0, NULL), 0);
	assert_int_equal(metrics_finish(&m, &r, NULL), 0);
	assert_int_equal(r.ndigits, 0);
	for (int d = 0; d < 4; d++)
		assert_float_equal(r.overall.rmse[d],
		    r.overall.neutral_rmse[d], 1e-15);
	assert_true(isnan(r.overall.corr[0]));
	metrics_result_free(&r);
	assert_int_equal(matrix_init(&bad, N - 1, 3, NULL), 0);
	assert_int_equal(metrics_add(&m, &t, &bad, NULL, NULL, 0, &err), -1);
	assert_non_null(strstr(err.msg, "59 predicted frames but 60"));
	metrics_free(&m);
	matrix_free(&t);
	matrix_free(&p);
	matrix_free(&z);
	matrix_free(&bad);
}

/* Spans and labels of utterances. */
static void
test_spans(void **state)
{
	size_t b, e;
	char label[SEGMENT_LABEL_MAX];
	struct segment s[20];
	struct averr err;
	static const char text[] = "one\r\n  two \nthree\n\n\n";

	(void)state;
	utterance_span(segs, 3, 0, N, &b, &e);
	assert_int_equal(b, 5);
	assert_int_equal(e, 20);
	utterance_span(segs, 3, 2, N, &b, &e);
	assert_int_equal(b, 40);
	assert_int_equal(e, N);
	memset(s, 0, sizeof s);
	utterance_label(s, 11, label);
	assert_string_equal(label, "#1");
	/* ten labels cycle over twenty utterances, not over twelve */
	assert_int_equal(utterance_label_cycle(s, 12, "1234567890", &err), -1);
	assert_int_equal(utterance_label_cycle(s, 20, "1234567890", NULL), 0);
	assert_string_equal(s[9].label, "0");
	assert_string_equal(s[10].label, "1");
	assert_int_equal(utterance_label_cycle(s, 12, "oh,one", NULL), 0);
	assert_string_equal(s[11].label, "one");
	assert_int_equal(utterance_label_cycle(s, 12, "a,,b", &err), -1);
	assert_non_null(strstr(err.msg, "label 2: empty label"));
	assert_int_equal(utterance_label_text(s, 3, text, sizeof text - 1,
	    "l.txt", NULL), 0);
	assert_string_equal(s[1].label, "two");
	assert_int_equal(utterance_label_text(s, 4, text, sizeof text - 1,
	    "l.txt", &err), -1);
	assert_string_equal(err.msg, "l.txt: 3 labels, but the set has 4 "
	    "utterances");
	assert_int_equal(utterance_label_text(s, 3, "a\n\nb\nc\n", 7,
	    "l.txt", &err), -1);
	assert_string_equal(err.msg, "l.txt: line 2: empty label");
}

/* A set of utterance ranges: frames joined, segments re-based. */
static void
test_subset(void **state)
{
	struct featureset fs, out;
	struct segment s[3] = { { 5, 9, "a" }, { 20, 24, "b" },
	    { 40, 44, "c" } };
	int lo[2] = { 0, 2 }, hi[2] = { 0, 2 };
	struct averr err;

	(void)state;
	featureset_init(&fs);
	fs.name = strdup("p");
	assert_int_equal(matrix_init(&fs.audio, N, 2, NULL), 0);
	assert_int_equal(matrix_init(&fs.visual, N, 3, NULL), 0);
	for (int i = 0; i < N; i++) {
		MATRIX_AT(&fs.audio, i, 0) = i;
		MATRIX_AT(&fs.visual, i, 2) = -i;
	}
	fs.segs = s;
	fs.nsegs = 3;
	fs.fps = 30;
	assert_int_equal(utterance_subset(&fs, lo, hi, 2, &out, NULL), 0);
	/* 5-19 and 40-59: 15 + 20 frames. */
	assert_int_equal(out.audio.rows, 35);
	assert_int_equal(out.visual.rows, 35);
	assert_float_equal(MATRIX_AT(&out.audio, 0, 0), 5, 0);
	assert_float_equal(MATRIX_AT(&out.audio, 15, 0), 40, 0);
	assert_float_equal(MATRIX_AT(&out.visual, 34, 2), -59, 0);
	assert_int_equal(out.nsegs, 2);
	assert_int_equal(out.segs[0].first, 0);
	assert_int_equal(out.segs[1].first, 15);
	assert_int_equal(out.segs[1].last, 19);
	assert_string_equal(out.segs[1].label, "c");
	assert_float_equal(out.fps, 30, 0);
	featureset_free(&out);
	hi[1] = 3;
	assert_int_equal(utterance_subset(&fs, lo, hi, 2, &out, &err), -1);
	assert_string_equal(err.msg, "utterances 2-3: not in p");
	fs.segs = NULL;
	featureset_free(&fs);
}

/* The report's JSON reads back to the same figures. */
static void
test_report_roundtrip(void **state)
{
	struct matrix t, p;
	struct metrics m;
	struct metrics_result r, back;
	struct json j;
	char *text = NULL;
	size_t len;
	FILE *fp;
	struct averr err;
	struct jsonread v;

	(void)state;
	make_track(&t, &p, 5);
	metrics_init(&m);
	assert_int_equal(metrics_add(&m, &t, &p, NULL, segs, 3, NULL), 0);
	assert_int_equal(metrics_finish(&m, &r, NULL), 0);
	fp = open_memstream(&text, &len);
	assert_non_null(fp);
	json_init(&j, fp);
	json_object_begin(&j);
	json_kv_string(&j, "note", "tab\t \"quoted\" \u00e9");
	evalreport_json(&j, &r);
	json_object_end(&j);
	fclose(fp);
	assert_int_equal(evalreport_parse(text, "t", &back, NULL), 0);
	assert_int_equal(back.ndigits, 2);
	assert_string_equal(back.digits[1].label, "b");
	assert_int_equal(back.overall.frames, r.overall.frames);
	for (int d = 0; d < 4; d++) {
		assert_true(back.overall.rmse[d] == r.overall.rmse[d]);
		assert_true(back.digits[1].corr[d] == r.digits[1].corr[d]);
		assert_true(back.overall.neutral_rmse[d] ==
		    r.overall.neutral_rmse[d]);
	}
	assert_int_equal(jsonread_parse(text, "t", &v, NULL), 0);
	assert_string_equal(jsonread_get(&v, "note")->string,
	    "tab\t \"quoted\" \u00e9");
	jsonread_free(&v);
	assert_int_equal(jsonread_parse("{\"a\": [1, 2,]}", "x.json", &v,
	    &err), -1);
	assert_string_equal(err.msg, "x.json: offset 12: expected a value");
	assert_int_equal(jsonread_parse("[1] 2", "x.json", &v, &err), -1);
	assert_string_equal(err.msg, "x.json: offset 4: text after the value");
	free(text);
	metrics_result_free(&r);
	metrics_result_free(&back);
	metrics_free(&m);
	matrix_free(&t);
	matrix_free(&p);
}

int
main(void)
{
	const struct CMUnitTest tests[] = {
		cmocka_unit_test(test_overall_and_labels),
		cmocka_unit_test(test_pooled),
		cmocka_unit_test(test_neutral_and_shapes),
		cmocka_unit_test(test_spans),
		cmocka_unit_test(test_subset),
		cmocka_unit_test(test_report_roundtrip),
	};

	return cmocka_run_group_tests(tests, NULL, NULL);
}
