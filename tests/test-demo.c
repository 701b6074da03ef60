/* test-demo.c: the demo corpus: determinism, labels, lip tracks, the drawn mouth. */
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
#include "demo.h"
#include "fileio.h"
#include "model.h"
#include "mouth.h"
#include "predict.h"
#include "rig.h"
#include "synth.h"
#include "train.h"
#include "viseme.h"
#include "warp.h"

/* A small corpus, quick to build: 2 / 1 / 1 repetitions. */
static void
small_opts(struct demo_opts *o, uint64_t seed)
{
	demo_opts_default(o);
	o->seed = seed;
	o->reps[DEMO_TRAIN] = 2;
	o->reps[DEMO_VALIDATE] = 1;
	o->reps[DEMO_TEST] = 1;
}

static struct demo_corpus corpus;	/* seed 1, built once */

static int
build_corpus(void **state)
{
	struct demo_opts o;
	struct averr err;

	(void)state;
	small_opts(&o, 1);
	if (demo_build(&corpus, &o, "demo", NULL, NULL, &err) != 0) {
		fprintf(stderr, "demo_build: %s\n", err.msg);
		return -1;
	}
	return 0;
}

static int
free_corpus(void **state)
{
	(void)state;
	demo_free(&corpus);
	return 0;
}

static void
test_same_seed_same_corpus(void **state)
{
	struct demo_corpus again, other;
	struct demo_opts o;
	struct averr err;
	char d1[65], d2[65], d3[65];

	(void)state;
	small_opts(&o, 1);
	assert_int_equal(demo_build(&again, &o, "demo", NULL, NULL, &err), 0);
	small_opts(&o, 2);
	assert_int_equal(demo_build(&other, &o, "demo", NULL, NULL, &err), 0);
	assert_int_equal(demo_digest(&corpus, d1, &err), 0);
	assert_int_equal(demo_digest(&again, d2, &err), 0);
	assert_int_equal(demo_digest(&other, d3, &err), 0);
	assert_string_equal(d1, d2);
	assert_string_not_equal(d1, d3);
	/* Bit for bit, not only the digest. */
	for (int k = 0; k < DEMO_SETS; k++) {
		const struct featureset *a = &corpus.set[k].fs;
		const struct featureset *b = &again.set[k].fs;

		assert_int_equal(a->audio.rows, b->audio.rows);
		assert_memory_equal(a->audio.data, b->audio.data,
		    a->audio.rows * a->audio.cols * sizeof(double));
		assert_memory_equal(a->visual.data, b->visual.data,
		    a->visual.rows * 3 * sizeof(double));
	}
	demo_free(&again);
	demo_free(&other);
}

/* A breathy voice's speech does not depend on the caller's rand(): eSpeak
 * NG 1.51 draws that breath noise from it, in the child that speaks. */
static void
test_speech_ignores_the_callers_rand(void **state)
{
	struct synth_request req = { { "en+f2", 160, 50 }, "five" };
	struct synth_speech a, b;
	struct averr err;

	(void)state;
	assert_int_equal(synth_batch(&req, 1, &a, &err), 0);
	for (int i = 0; i < 1000; i++)
		(void)rand();
	assert_int_equal(synth_batch(&req, 1, &b, &err), 0);
	assert_true(a.n > 0);
	assert_int_equal(a.n, b.n);
	assert_memory_equal(a.x, b.x, a.n * sizeof *a.x);
	synth_speech_free(&a);
	synth_speech_free(&b);
}

static void
test_every_utterance_has_its_digit(void **state)
{
	(void)state;
	for (int k = 0; k < DEMO_SETS; k++) {
		const struct demo_set *s = &corpus.set[k];
		const struct featureset *fs = &s->fs;
		size_t frames = 0;

		assert_int_equal(fs->nsegs, 10 * s->nreps);
		for (int u = 0; u < fs->nsegs; u++) {
			/* The digits in the order spoken, each repetition. */
			assert_int_equal(fs->segs[u].label[0],
			    DEMO_DIGITS[u % 10]);
			assert_int_equal(fs->segs[u].label[1], '\0');
			if (u > 0)
				assert_true(fs->segs[u].first >
				    fs->segs[u - 1].last);
		}
		/* Each repetition is a whole number of frames, and the set's
		 * frames are theirs one after the other. */
		for (int r = 0; r < s->nreps; r++) {
			assert_int_equal(s->reps[r].n % 735, 0);
			frames += audio_frame_count(s->reps[r].n, s->reps[r].rate,
			    fs->fps);
		}
		assert_int_equal(fs->audio.rows, frames);
		assert_int_equal(fs->visual.rows, frames);
		assert_int_equal(fs->audio.cols, 60);
		assert_true(matrix_all_finite(&fs->audio, NULL, NULL));
		assert_true(matrix_all_finite(&fs->visual, NULL, NULL));
		assert_true(fs->has_silence);
	}
}

/* The largest value of column j over the frames of utterance u. */
static double
seg_max(const struct featureset *fs, int u, int j)
{
	double m = -1e9;

	for (int t = fs->segs[u].first; t <= fs->segs[u].last; t++)
		if (MATRIX_AT(&fs->visual, t, j) > m)
			m = MATRIX_AT(&fs->visual, t, j);
	return m;
}

static void
test_lip_tracks(void **state)
{
	const struct featureset *fs = &corpus.set[DEMO_TRAIN].fs;
	double open = 0, closed = 0;
	int nopen = 0, nclosed = 0;

	(void)state;
	/* Within the ECE417 ranges, scaled to the drawn mouth. */
	for (size_t t = 0; t < fs->visual.rows; t++) {
		double w = MATRIX_AT(&fs->visual, t, 0);
		double h1 = MATRIX_AT(&fs->visual, t, 1);
		double h2 = MATRIX_AT(&fs->visual, t, 2);

		assert_true(w >= -11 * MOUTH_SCALE && w <= 5 * MOUTH_SCALE);
		assert_true(h1 >= -10 * MOUTH_SCALE && h1 <= 3 * MOUTH_SCALE);
		assert_true(h2 >= -7 * MOUTH_SCALE && h2 <= 23 * MOUTH_SCALE);
	}
	/* The recording starts at rest. */
	for (int j = 0; j < 3; j++)
		assert_true(fabs(MATRIX_AT(&fs->visual, 0, j)) < 0.5);
	/* "five" and "nine" (aI) open the jaw far more than "two" (u:) and
	 * "three" (i:). */
	for (int u = 0; u < fs->nsegs; u++) {
		char d = fs->segs[u].label[0];

		if (d == '5' || d == '9') {
			open += seg_max(fs, u, 2);
			nopen++;
		} else if (d == '2' || d == '3') {
			closed += seg_max(fs, u, 2);
			nclosed++;
		}
	}
	assert_true(nopen > 0 && nclosed > 0);
	assert_true(open / nopen > 15 * MOUTH_SCALE);
	assert_true(closed / nclosed < 10 * MOUTH_SCALE);
	/* "two" rounds the lips: the width shrinks. */
	for (int u = 0; u < fs->nsegs; u++) {
		double wmin = 1e9;

		if (fs->segs[u].label[0] != '2')
			continue;
		for (int t = fs->segs[u].first; t <= fs->segs[u].last; t++)
			if (MATRIX_AT(&fs->visual, t, 0) < wmin)
				wmin = MATRIX_AT(&fs->visual, t, 0);
		assert_true(wmin < -5 * MOUTH_SCALE);
	}
}

/* Every phoneme eSpeak NG 1.51 says in a paragraph of German, Spanish,
 * French, Finnish, Russian, Greek, Arabic, Hindi, Mandarin and Japanese,
 * and every sound its phoneme tables of these languages and of base1,
 * base2 and consonants define (espeak-ng-data/phontab), has a shape of
 * its own: none falls to the neutral vowel, the shape of a name the
 * table does not know. */
static void
test_viseme_every_language(void **state)
{
	static const char *const phonemes[] = {
		"&", "&:", "&i", "&y", "*", "**", "0", "3", "8", ";", "?",
		"@", "@-", "@2", "@3", "@r", "A", "A:", "A@", "Au", "A~",
		"B", "C", "D", "E", "E#", "E%", "E-", "E2", "E3", "E:", "EI",
		"E~", "H", "I", "I#", "I2", "I3", "I:", "I^", "I~", "J",
		"J#", "J^", "L", "L/", "N", "N-", "N\\", "O", "O:", "OY",
		"O~", "Q", "Q\"", "Q^", "R", "R2", "R3", "R4", "S", "S;",
		"T", "U", "UR", "U~", "V", "V#", "V~", "W", "W2", "W~", "X",
		"Y", "Y:", "Yi", "Yy", "Z", "Z;", "_", "_!", "_:", "_j",
		"_|", "a", "a#", "a-", "a.", "a/", "a2", "a:", "aI", "aU",
		"ai", "au", "a~", "b", "b#", "c", "c#", "c2", "d", "d#",
		"d.", "d.#", "d;", "dH", "dZ", "dZ;", "d[", "d_z\\", "dz",
		"e", "e-", "e/", "e:", "eI", "eU", "ei", "eu", "ey", "e~",
		"f", "g", "g#", "gH", "h", "i", "i.", "i2", "i:", "iA",
		"iAu", "iE", "iR", "iU", "i[", "ie", "io", "iou", "iu", "iy",
		"i~", "j", "j.", "j/", "ja", "ja#", "ju", "k", "k#", "k-",
		"kh", "l", "l#", "l-", "l.", "l/", "l/2", "l/3", "l2", "l^",
		"m", "m-", "m;", "n", "n#", "n-", "n.", "n2", "n^", "n_",
		"o", "o-", "o/", "o:", "o@", "oI", "oU", "oi", "ong", "ou",
		"o~", "p", "p#", "p-", "p2", "pF", "p\\", "ph", "q", "r",
		"r\"", "r-", "r.", "r/", "r/2", "r2", "r`", "s", "s.", "s2",
		"s;", "s[", "s\\", "t", "t#", "t-", "t.", "t.#", "t2", "t3",
		"t;", "tS", "tS;", "tS;h", "t[", "t_s", "t_s\\", "th", "ts",
		"ts.", "ts.h", "tsh", "u", "u\"", "u#", "u.", "u1", "u:",
		"u@", "uA", "uI", "ua", "uai", "uei", "ui", "uo", "u~", "v",
		"v#", "w", "w/", "w2", "x", "y", "y&", "y-", "y:", "y@",
		"yE", "yY", "yi", "yu", "z", "z.", "z2", "z3", "z;"
	};
	const struct viseme *second;

	(void)state;
	for (size_t k = 0; k < sizeof phonemes / sizeof phonemes[0]; k++) {
		const char *v = viseme_of(phonemes[k], &second)->name;

		if (strcmp(v, "neutral-vowel") == 0)
			fail_msg("eSpeak NG's phoneme '%s' has no viseme",
			    phonemes[k]);
	}
	/* Pauses rest the lips, a nasal vowel is its oral one, a Hindi
	 * retroflex stop is the tongue-tip one, Russian's ja glides. */
	assert_string_equal(viseme_of("_!", &second)->name, "rest");
	assert_string_equal(viseme_of("E~", &second)->name, "open-mid-front");
	assert_string_equal(viseme_of("t.#", &second)->name, "alveolar");
	assert_string_equal(viseme_of("ja", &second)->name, "palatal-glide");
	assert_string_equal(second->name, "open");
}

static void
test_viseme_table_and_track(void **state)
{
	const struct viseme *v, *second;
	struct viseme_span spans[3] = {
		{ 0.0, 1.0, "_", 1.0 }, { 1.0, 1.6, "a", 1.0 },
		{ 1.6, 3.0, "_:", 1.0 },
	};
	struct matrix m;
	struct averr err;

	(void)state;
	v = viseme_of("aI2", &second);
	assert_string_equal(v->name, "open");
	assert_non_null(second);
	assert_string_equal(second->name, "close-front");
	v = viseme_of("t[", &second);
	assert_string_equal(v->name, "alveolar");
	assert_null(second);
	assert_string_equal(viseme_of("tS", &second)->name, "postalveolar");
	assert_string_equal(viseme_of("_:", &second)->name, "rest");
	assert_string_equal(viseme_of("@@@", &second)->name, "neutral-vowel");
	/* A long open vowel between pauses: the jaw reaches the target in
	 * the middle, the mouth rests far from it, and moves smoothly. */
	assert_int_equal(viseme_track(spans, 3, 90, 30, 2, &m, &err), 0);
	v = viseme_of("a", &second);
	/* Frame 39 is at 1.3 s, the vowel's middle: its weight is 1 against
	 * the pauses' exp(-0.15 / 0.035) and the rest's 0.02. */
	assert_true(fabs(MATRIX_AT(&m, 39, 2) - 2 * v->h2) < 0.04 * 2 * v->h2);
	assert_true(fabs(MATRIX_AT(&m, 10, 2)) < 1e-3);
	assert_true(fabs(MATRIX_AT(&m, 85, 2)) < 1e-3);
	for (size_t t = 1; t < m.rows; t++)
		assert_true(fabs(MATRIX_AT(&m, t, 2) - MATRIX_AT(&m, t - 1, 2)) <
		    0.5 * 2 * v->h2);
	matrix_free(&m);
}

/* One time at a time gives the whole track's frames to the bit, on
 * spans long and short, diphthongs among them. */
static void
test_viseme_at(void **state)
{
	static const char *const ph[] = { "_", "h", "aI", "t", "@", "m",
	    "oU", "s", "_:", "w", "E", "n" };
	struct viseme_span spans[40];
	struct matrix m;
	struct averr err;
	double at = 0, p[3];

	(void)state;
	for (size_t k = 0; k < 40; k++) {
		double len = 0.03 + 0.02 * (double)((k * 7) % 11);

		spans[k] = (struct viseme_span){ at, at + len, ph[k % 12],
		    k % 3 ? 1.0 : 0.7 };
		at += len;
	}
	assert_int_equal(viseme_track(spans, 40, 120, 30, 2, &m, &err), 0);
	for (size_t t = 0; t < 120; t++) {
		assert_int_equal(viseme_at(spans, 40, ((double)t + 0.5) / 30, 2,
		    p, &err), 0);
		for (int j = 0; j < 3; j++)
			assert_true(p[j] == MATRIX_AT(&m, t, j));
	}
	matrix_free(&m);
}

/* Vowels open by their loudness: a tone at full amplitude, at a quarter
 * (-12 dB) and at a half (-6 dB) under three vowels, with a consonant on
 * the quiet part and a pause in silence. */
static void
test_viseme_loudness(void **state)
{
	struct viseme_span spans[] = {
		{ 0.0, 0.4, "_", 1.0 }, { 0.4, 0.8, "a", 1.0 },
		{ 0.8, 1.0, "t", 1.0 }, { 1.0, 1.4, "a", 1.0 },
		{ 1.4, 1.8, "E", 1.0 }, { 1.8, 2.2, "_:", 1.0 },
	};
	const size_t n = sizeof spans / sizeof spans[0];
	struct audio_signal sig = { 8000, 17600, NULL };
	struct matrix full, weak;
	const struct viseme *second;
	struct averr err;

	(void)state;
	sig.x = calloc(sig.n, sizeof *sig.x);
	assert_non_null(sig.x);
	for (size_t i = 0; i < sig.n; i++) {
		double t = (double)i / sig.rate;
		double a = t < 0.4 ? 0 : t < 0.8 ? 1 : t < 1.4 ? 0.25 :
		    t < 1.8 ? 0.5 : 0;

		sig.x[i] = a * sin(2 * 3.14159265358979 * 200 * t);
	}
	assert_int_equal(viseme_track(spans, n, 66, 30, 1, &full, &err), 0);
	assert_int_equal(viseme_loudness(spans, n, &sig, &err), 0);
	assert_true(fabs(spans[1].effort - 1) < 1e-9);
	assert_true(fabs(spans[3].effort - 0.5) < 0.01);
	assert_true(fabs(spans[4].effort - sqrt(0.5)) < 0.01);
	assert_true(spans[0].effort == 1 && spans[2].effort == 1 &&
	    spans[5].effort == 1);
	/* The quiet vowel's opening at its middle (1.2 s, frame 35) is half
	 * the loud one's, the loud one (0.6 s, frame 17) as it was (but for
	 * the little its quieter neighbours pull). */
	assert_int_equal(viseme_track(spans, n, 66, 30, 1, &weak, &err), 0);
	assert_true(fabs(MATRIX_AT(&weak, 17, 2) - MATRIX_AT(&full, 17, 2)) <
	    0.01 * MATRIX_AT(&full, 17, 2));
	assert_true(fabs(MATRIX_AT(&weak, 35, 2) / MATRIX_AT(&full, 35, 2) -
	    0.5) < 0.05);
	assert_true(MATRIX_AT(&full, 35, 2) > 0.9 * viseme_of("a",
	    &second)->h2);
	matrix_free(&full);
	matrix_free(&weak);
	/* No vowel, or silence under all: every effort stays 1. */
	memset(sig.x, 0, sig.n * sizeof *sig.x);
	assert_int_equal(viseme_loudness(spans, n, &sig, &err), 0);
	for (size_t k = 0; k < n; k++)
		assert_true(spans[k].effort == 1);
	free(sig.x);
}

static void
test_mouth_image_and_mesh(void **state)
{
	const struct face *f = &corpus.face;
	struct averr err;
	int x0, y0, x1, y1, xc;
	const char *dir = getenv("ECE417_DIR");
	char path[4096];
	struct filebuf buf;
	struct mesh ref;

	(void)state;
	assert_int_equal(f->image.width, MOUTH_WIDTH);
	assert_int_equal(f->image.height, MOUTH_HEIGHT);
	assert_true(MOUTH_WIDTH >= 260 && MOUTH_HEIGHT >= 158);
	assert_int_equal(f->image.channels, 1);
	assert_string_equal(f->rig, "ece417");
	assert_int_equal(f->mesh.nverts, 33);
	assert_int_equal(f->mesh.ntris, 42);
	assert_int_equal(mesh_check_fits(&f->mesh, f->image.width,
	    f->image.height, "mouth", &err), 0);
	/* The line between the lips is dark, the lips darker than the
	 * skin. */
	mouth_inner_box(&x0, &y0, &x1, &y1);
	xc = (x0 + x1) / 2;
	{
		const uint8_t *px = f->image.px;
		int w = f->image.width;
		/* Halfway between vertices 4 and 26: the upper lip. */
		int lip_y = (int)((f->mesh.xy[2 * 3 + 1] +
		    f->mesh.xy[2 * 25 + 1]) / 2);
		int line = 255;

		for (int y = y0; y <= y0 + 4; y++)
			line = px[y * w + xc] < line ? px[y * w + xc] : line;
		assert_true(line < 70);
		assert_true(px[lip_y * w + xc] < px[5 * w + 5] - 30);
		assert_true(px[5 * w + 5] > 150);
	}
	/* Vertex roles of DATA.md: corners outermost, upper middle above
	 * the inner edges, the lower lip below them. */
	{
		const double *xy = f->mesh.xy;

		assert_true(xy[2 * 0] < xy[2 * 1] && xy[2 * 6] > xy[2 * 5]);
		assert_true(xy[2 * 3 + 1] < xy[2 * 25 + 1]);
		assert_true(xy[2 * 25 + 1] < xy[2 * 30 + 1]);
		assert_true(xy[2 * 30 + 1] < xy[2 * 8 + 1]);
		for (int v = 11; v < 23; v++)	/* the frame: on the border */
			assert_true(xy[2 * v] == 0 || xy[2 * v + 1] == 0 ||
			    xy[2 * v] == MOUTH_WIDTH - 1 ||
			    xy[2 * v + 1] == MOUTH_HEIGHT - 1);
	}
	/* The ECE417 mesh's topology, triangle for triangle, with the same
	 * orientation, when the real data is there. */
	if (dir == NULL)
		return;
	snprintf(path, sizeof path, "%s/mesh.txt", dir);
	if (filebuf_read(&buf, path, FILE_MAX_BYTES, &err) != 0)
		return;
	assert_int_equal(mesh_parse(&ref, buf.data, buf.size, path, &err), 0);
	filebuf_free(&buf);
	assert_int_equal(ref.ntris, f->mesh.ntris);
	assert_memory_equal(ref.tri, f->mesh.tri, 126 * sizeof(int));
	for (int t = 0; t < 42; t++)
		assert_true((mesh_triangle_area2(&ref, ref.xy, t) > 0) ==
		    (mesh_triangle_area2(&f->mesh, f->mesh.xy, t) > 0));
	mesh_free(&ref);
}

/*
 * The mean darkness (255 - gray) of the mouth opening in the frames of
 * track rendered over the drawn mouth, split by the true track of the
 * set: frames with the jaw open (h2 above 15 ECE417 pixels) and frames at
 * rest (every value within 0.5 px of neutral).
 */
static void
darkness(const struct featureset *fs, const struct matrix *track,
    double *open, double *rest)
{
	const struct face *f = &corpus.face;
	struct rig rig;
	struct warp w;
	struct image frame;
	struct averr err;
	double *xy = malloc(66 * sizeof *xy);
	int x0, y0, x1, y1, nopen = 0, nrest = 0;

	assert_non_null(xy);
	rig_ece417(&rig);
	assert_int_equal(rig_check_mesh(&rig, &f->mesh, "mouth", &err), 0);
	assert_int_equal(warp_init(&w, &f->image, &f->mesh, WARP_OUTSIDE_BLACK,
	    &err), 0);
	assert_int_equal(image_init(&frame, f->image.width, f->image.height, 1,
	    &err), 0);
	mouth_inner_box(&x0, &y0, &x1, &y1);
	*open = *rest = 0;
	for (size_t t = 0; t < fs->visual.rows; t++) {
		double h2 = MATRIX_AT(&fs->visual, t, 2), sum = 0;
		int is_open = h2 > 15 * MOUTH_SCALE;
		int is_rest = fabs(h2) < 0.5 &&
		    fabs(MATRIX_AT(&fs->visual, t, 0)) < 0.5 &&
		    fabs(MATRIX_AT(&fs->visual, t, 1)) < 0.5;

		if (!is_open && !is_rest)
			continue;
		rig_deform(&rig, f->mesh.xy, 33, &MATRIX_AT(track, t, 0), xy);
		warp_frame(&w, xy, &frame);
		for (int y = y0; y <= y1; y++)
			for (int x = x0; x <= x1; x++)
				sum += 255 - frame.px[y * frame.width + x];
		sum /= (double)((x1 - x0 + 1) * (y1 - y0 + 1));
		if (is_open) {
			*open += sum;
			nopen++;
		} else {
			*rest += sum;
			nrest++;
		}
	}
	assert_true(nopen > 5 && nrest > 5);
	*open /= nopen;
	*rest /= nrest;
	image_free(&frame);
	warp_free(&w);
	rig_free(&rig);
	free(xy);
}

static void
test_mouth_opens_on_vowels(void **state)
{
	const struct featureset *test = &corpus.set[DEMO_TEST].fs;
	struct train_opts o;
	struct train_result res;
	struct model model;
	struct matrix track;
	struct averr err;
	struct rig rig;
	int *bad;
	size_t nbad;
	double open, rest;

	(void)state;
	/* The true track: the rig never flips a triangle of the fitted
	 * mesh, and the opening darkens on the open vowels. */
	rig_ece417(&rig);
	for (int k = 0; k < DEMO_SETS; k++) {
		assert_int_equal(rig_check_track(&rig, &corpus.face.mesh,
		    &corpus.set[k].fs.visual, &bad, &nbad, &err), 0);
		assert_int_equal(nbad, 0);
		free(bad);
	}
	rig_free(&rig);
	darkness(test, &test->visual, &open, &rest);
	assert_true(open > rest + 40);
	/* The track a network trained on the corpus predicts from the
	 * speech alone: the mouth opens on the same frames. */
	train_opts_default(&o);
	o.committee = 1;
	model_init(&model);
	assert_int_equal(train_model(&model, &corpus.set[DEMO_TRAIN].fs,
	    &corpus.set[DEMO_VALIDATE].fs, &o, NULL, NULL, &res, &err), 0);
	assert_int_equal(predict_track(&model, test, &track, &err), 0);
	darkness(test, &track, &open, &rest);
	assert_true(open > rest + 25);
	matrix_free(&track);
	model_free(&model);
}

int
main(void)
{
	const struct CMUnitTest tests[] = {
		cmocka_unit_test(test_same_seed_same_corpus),
		cmocka_unit_test(test_speech_ignores_the_callers_rand),
		cmocka_unit_test(test_every_utterance_has_its_digit),
		cmocka_unit_test(test_lip_tracks),
		cmocka_unit_test(test_viseme_table_and_track),
		cmocka_unit_test(test_viseme_every_language),
		cmocka_unit_test(test_viseme_loudness),
		cmocka_unit_test(test_viseme_at),
		cmocka_unit_test(test_mouth_image_and_mesh),
		cmocka_unit_test(test_mouth_opens_on_vowels),
	};

	return cmocka_run_group_tests(tests, build_corpus, free_corpus);
}
