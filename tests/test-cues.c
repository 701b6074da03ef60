/* test-cues.c: mouth shapes from lip tracks, and phones to lip tracks. */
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

#include "cues.h"
#include "cueread.h"
#include "font.h"
#include "image.h"
#include "phonetic.h"
#include "viseme.h"

/* Each shape's own lips, at any mouth size, are that shape. */
static void
test_shapes_are_their_own(void **state)
{
	(void)state;
	for (size_t k = 0; k < cue_shape_count; k++)
		for (double scale = 0.5; scale <= 4; scale *= 2) {
			double p[3] = { scale * cue_shapes[k].w,
			    scale * cue_shapes[k].h1, scale * cue_shapes[k].h2 };

			assert_int_equal(cues_shape(p, scale),
			    cue_shapes[k].letter);
		}
}

/* The rule's edges, in ECE417 pixels at scale 1. */
static void
test_shape_thresholds(void **state)
{
	static const struct {
		double p[3];
		char want;
	} cases[] = {
		{ { 0, 0, 1.49 }, 'X' }, { { 0, 0, 1.5 }, 'B' },
		{ { 0, 0, 6.99 }, 'B' }, { { 0, 0, 7 }, 'C' },
		{ { 0, 0, 14.99 }, 'C' }, { { 0, 0, 15 }, 'D' },
		{ { -3, 0, 20 }, 'E' }, { { -6.5, 0, 20 }, 'F' },
		{ { 0, -1.5, -1.5 }, 'A' }, { { 0, -1.4, -1.5 }, 'G' },
		{ { -9, -6, -1.5 }, 'A' }, { { 0, 0, -1.4 }, 'X' },
	};

	(void)state;
	for (size_t k = 0; k < sizeof cases / sizeof cases[0]; k++)
		assert_int_equal(cues_shape(cases[k].p, 1), cases[k].want);
}

/* Runs of one shape are one cue, end to end, covering the track. */
static void
test_cues_merge_runs(void **state)
{
	static const double h2[] = { 0, 0, 20, 20, 20, 3, 0, 0, 0, 12 };
	const size_t n = sizeof h2 / sizeof h2[0];
	struct matrix t;
	struct cue *c;
	size_t nc;

	(void)state;
	assert_int_equal(matrix_init(&t, n, 3, NULL), 0);
	for (size_t i = 0; i < n; i++)
		MATRIX_AT(&t, i, 2) = h2[i];
	assert_int_equal(cues_from_track(&t, 10, 1, &c, &nc, NULL), 0);
	assert_int_equal(nc, 5);
	assert_int_equal(c[0].shape, 'X');
	assert_int_equal(c[1].shape, 'D');
	assert_int_equal(c[2].shape, 'B');
	assert_int_equal(c[3].shape, 'X');
	assert_int_equal(c[4].shape, 'C');
	assert_true(fabs(c[0].start) < 1e-12);
	assert_true(fabs(c[1].start - 0.2) < 1e-12);
	assert_true(fabs(c[1].end - 0.5) < 1e-12);
	for (size_t k = 1; k < nc; k++)
		assert_true(fabs(c[k].start - c[k - 1].end) < 1e-12);
	assert_true(fabs(c[nc - 1].end - 1.0) < 1e-12);
	free(c);
	matrix_free(&t);
}

/* Every ARPAbet phone of cmudict has a viseme; stress marks are dropped;
 * a name that is not a phone has none. */
static void
test_arpabet(void **state)
{
	static const char *const phones[] = { "AA", "AE", "AH", "AO", "AW",
	    "AY", "B", "CH", "D", "DH", "EH", "ER", "EY", "F", "G", "HH", "IH",
	    "IY", "JH", "K", "L", "M", "N", "NG", "OW", "OY", "P", "R", "S",
	    "SH", "T", "TH", "UH", "UW", "V", "W", "Y", "Z", "ZH", "SIL" };
	const struct viseme *second;

	(void)state;
	for (size_t k = 0; k < sizeof phones / sizeof phones[0]; k++)
		assert_non_null(viseme_arpabet(phones[k]));
	assert_string_equal(viseme_arpabet("EY1"), "eI");
	assert_null(viseme_arpabet("QQ"));
	assert_null(viseme_arpabet("+NSN+"));
	/* The lips close for M and open for AA. */
	assert_true(viseme_of(viseme_arpabet("M"), &second)->h2 < 0);
	assert_true(viseme_of(viseme_arpabet("AA"), &second)->h2 > 15);
}

/* A track from phones: open on the vowel, the rest in silence, and the
 * schwa of a word's second vowel less open than a first AH. */
static void
test_phonetic_track(void **state)
{
	struct phonetic_phone ph[] = {
		{ 0.0, 0.5, "SIL", -1 }, { 0.5, 0.6, "S", 0 },
		{ 0.6, 0.8, "EH", 0 }, { 0.8, 0.9, "V", 0 },
		{ 0.9, 1.1, "AH", 0 }, { 1.1, 1.2, "N", 0 },
		{ 1.2, 2.0, "SIL", -1 },
	};
	struct phonetic_word w = { 0.5, 1.2, (char *)"seven" };
	struct phonetic_result r;
	struct matrix t;

	(void)state;
	memset(&r, 0, sizeof r);
	r.phones = ph;
	r.nphones = sizeof ph / sizeof ph[0];
	r.words = &w;
	r.nwords = 1;
	assert_int_equal(phonetic_track(&r, NULL, 60, 30, 2, &t, NULL), 0);
	assert_int_equal(t.rows, 60);
	assert_true(fabs(MATRIX_AT(&t, 3, 2)) < 0.01);		/* 0.12 s */
	assert_true(fabs(MATRIX_AT(&t, 57, 2)) < 0.01);		/* 1.92 s */
	assert_true(MATRIX_AT(&t, 21, 2) > 10);			/* EH */
	/* The AH at 1.0 s is the schwa (8 px at scale 1, 16 here). */
	assert_true(MATRIX_AT(&t, 30, 2) < 20);
	matrix_free(&t);
	strcpy(ph[1].name, "QQ");
	assert_int_not_equal(phonetic_track(&r, NULL, 60, 30, 2, &t, NULL), 0);
}

/* A function word's open vowel is its weak form's schwa: "was" W AA Z
 * opens as @, the same phones in a word that is not weak ("woz") as AA;
 * a close vowel of a weak word ("his" IH) stays. */
static void
test_phonetic_weak_forms(void **state)
{
	struct phonetic_phone ph[] = {
		{ 0.0, 0.5, "SIL", -1 }, { 0.5, 0.6, "W", 0 },
		{ 0.6, 1.0, "AA", 0 }, { 1.0, 1.1, "Z", 0 },
		{ 1.1, 1.6, "SIL", -1 }, { 1.6, 1.7, "HH", 1 },
		{ 1.7, 2.1, "IH", 1 }, { 2.1, 2.2, "Z", 1 },
		{ 2.2, 3.0, "SIL", -1 },
	};
	struct phonetic_word w[] = { { 0.5, 1.1, (char *)"Was" },
	    { 1.6, 2.2, (char *)"his" } };
	struct phonetic_result r;
	struct matrix weak, strong;
	const struct viseme *second;
	double schwa = 2 * viseme_of("@", &second)->h2;
	double open = 2 * viseme_of("A:", &second)->h2;
	double close = 2 * viseme_of("I", &second)->h2;

	(void)state;
	memset(&r, 0, sizeof r);
	r.phones = ph;
	r.nphones = sizeof ph / sizeof ph[0];
	r.words = w;
	r.nwords = 2;
	assert_int_equal(phonetic_track(&r, NULL, 90, 30, 2, &weak, NULL), 0);
	w[0].text = (char *)"woz";
	w[1].text = (char *)"hiz";
	assert_int_equal(phonetic_track(&r, NULL, 90, 30, 2, &strong, NULL), 0);
	/* 0.8 s (frame 24): the vowel's middle; 1.9 s (frame 57) IH's. */
	assert_true(fabs(MATRIX_AT(&weak, 24, 2) - schwa) < 0.1 * schwa);
	assert_true(fabs(MATRIX_AT(&strong, 24, 2) - open) < 0.1 * open);
	assert_true(fabs(MATRIX_AT(&weak, 57, 2) - MATRIX_AT(&strong, 57, 2)) <
	    1e-9);
	assert_true(fabs(MATRIX_AT(&weak, 57, 2) - close) < 0.2 * close);
	matrix_free(&weak);
	matrix_free(&strong);
}

/* An R after a vowel and before a pause is the vowel's centring glide
 * (the mouth stays open); before a vowel it is the consonant. */
static void
test_phonetic_rhotic_glide(void **state)
{
	struct phonetic_phone ph[] = {
		{ 0.0, 0.5, "SIL", -1 }, { 0.5, 0.6, "F", -1 },
		{ 0.6, 0.9, "AO", -1 }, { 0.9, 1.3, "R", -1 },
		{ 1.3, 1.8, "SIL", -1 }, { 1.8, 1.9, "F", -1 },
		{ 1.9, 2.2, "AO", -1 }, { 2.2, 2.6, "R", -1 },
		{ 2.6, 2.9, "AH", -1 }, { 2.9, 3.0, "V", -1 },
		{ 3.0, 4.0, "SIL", -1 },
	};
	struct phonetic_result r;
	struct matrix t;
	const struct viseme *second;
	double glide = 2 * viseme_of("@", &second)->h2;
	double rhotic = 2 * viseme_of("r", &second)->h2;

	(void)state;
	memset(&r, 0, sizeof r);
	r.phones = ph;
	r.nphones = sizeof ph / sizeof ph[0];
	assert_int_equal(phonetic_track(&r, NULL, 120, 30, 2, &t, NULL), 0);
	/* 1.1 s (frame 33): the middle of "four"'s R before the pause;
	 * 2.4 s (frame 72): the R of "four of", between vowels. */
	assert_true(fabs(MATRIX_AT(&t, 33, 2) - glide) < 0.15 * glide);
	assert_true(MATRIX_AT(&t, 72, 2) < 0.5 * (glide + rhotic));
	assert_true(MATRIX_AT(&t, 72, 2) < MATRIX_AT(&t, 33, 2) - 0.25 *
	    (glide - rhotic));
	matrix_free(&t);
}

/* The font draws the shapes' letters and leaves other letters blank. */
static void
test_font_letters(void **state)
{
	struct image img;
	size_t ink = 0;

	(void)state;
	assert_int_equal(image_init(&img, 60, 10, 1, NULL), 0);
	font_draw(&img, 0, 0, "ABCDEFGHX", 1, 255);
	for (size_t i = 0; i < 600; i++)
		ink += img.px[i] != 0;
	assert_true(ink > 9 * 8);
	memset(img.px, 0, 600);
	font_draw(&img, 0, 0, "QZ", 1, 255);
	for (size_t i = 0; i < 600; i++)
		assert_int_equal(img.px[i], 0);
	image_free(&img);
}

/* A track (at 10 fps) whose frames are the shapes of the letters. */
static void
track_of_letters(const char *letters, struct matrix *t)
{
	size_t n = strlen(letters);

	assert_int_equal(matrix_init(t, n, 3, NULL), 0);
	for (size_t i = 0; i < n; i++)
		for (size_t k = 0; k < cue_shape_count; k++)
			if (cue_shapes[k].letter == letters[i]) {
				MATRIX_AT(t, i, 0) = cue_shapes[k].w;
				MATRIX_AT(t, i, 1) = cue_shapes[k].h1;
				MATRIX_AT(t, i, 2) = cue_shapes[k].h2;
			}
}

/* The shapes of letters after timing t, as a string. */
static void
timed(const char *letters, const struct cue_timing *t, char *out)
{
	struct matrix m;
	char *s;
	size_t n;
	double fps, len;

	track_of_letters(letters, &m);
	assert_int_equal(cues_frames(&m, 10, 1, t, &s, &n, &fps, &len, NULL),
	    0);
	memcpy(out, s, n);
	out[n] = '\0';
	free(s);
	matrix_free(&m);
}

/* --min-hold: a short shape borrows from a neighbour that can spare the
 * frames, else becomes its longer neighbour; X may stay short. */
static void
test_min_hold(void **state)
{
	struct cue_timing t = { 0, 3, 0, 0 };
	char out[64];

	(void)state;
	/* One frame of A between long D and C runs: it takes two from C. */
	timed("DDDDDACCCCCX", &t, out);
	assert_string_equal(out, "DDDDDAAACCCX");
	/* Neither neighbour can spare a frame for B (two frames): it joins
	 * one (A, the later of two as long), and A is then long enough. */
	timed("XBBADDDDX", &t, out);
	assert_string_equal(out, "XAAADDDDX");
	/* X of one frame stays. */
	timed("DDDXCCC", &t, out);
	assert_string_equal(out, "DDDXCCC");
	/* No rule: as it was. */
	t.min_hold = 0;
	timed("DAC", &t, out);
	assert_string_equal(out, "DAC");
}

/* --no-inbetweens writes G as A; --fps counts in other frames. */
static void
test_no_inbetweens_and_fps(void **state)
{
	struct cue_timing t = { 0, 0, 1, 0 };
	char out[64];

	(void)state;
	timed("XGGDD", &t, out);
	assert_string_equal(out, "XAADD");
	t.no_inbetweens = 0;
	t.fps = 20;
	/* Twice the frames, each the track between its two nearest rows:
	 * going from G to D the lips pass B and C. */
	timed("XGGDD", &t, out);
	assert_string_equal(out, "XXGGGBCDDD");
	/* The sound's length ends the cues, not the last whole frame. */
	t.fps = 0;
	t.duration = 0.43;
	timed("XGGDD", &t, out);
	assert_string_equal(out, "XGGDD");
}

/* Switch data says no rate: without --fps it counts at 24, the others
 * at the track's. */
static void
test_format_fps(void **state)
{
	(void)state;
	assert_true(cue_format_fps(CUE_MOHO) == 24);
	assert_true(cue_format_fps(CUE_RHUBARB) == 0);
	assert_true(cue_format_fps(CUE_VISEMES) == 0);
	assert_true(cue_format_fps(CUE_LIVE2D) == 0);
	assert_true(cue_format_fps(CUE_BLENDER) == 0);
	assert_true(cue_format_fps(CUE_NONE) == 0);
}

/* The three layouts read back to the same cues and track. */
static void
test_cueread_layouts(void **state)
{
	static const char tsv[] = "0.00\tX\n0.20\tD\n0.50\tA\n0.60\tX\n0.80\tX\n";
	static const char json[] = "{ \"metadata\": { \"duration\": 0.8 }, "
	    "\"mouthCues\": [ { \"start\": 0, \"end\": 0.2, \"value\": \"X\" }, "
	    "{ \"start\": 0.2, \"end\": 0.5, \"value\": \"D\" }, "
	    "{ \"start\": 0.5, \"end\": 0.6, \"value\": \"A\" }, "
	    "{ \"start\": 0.6, \"end\": 0.8, \"value\": \"X\" } ] }";
	static const char dat[] = "MohoSwitch1\n1 rest\n3 AI\n6 MBP\n7 rest\n"
	    "9 rest\n";
	const char *texts[3] = { tsv, json, dat };
	const enum cueread_kind kinds[3] = { CUEREAD_TSV, CUEREAD_JSON,
	    CUEREAD_DAT };
	struct matrix first = { 0, 0, NULL };

	(void)state;
	for (int k = 0; k < 3; k++) {
		struct cue *c;
		size_t n;
		double end;
		enum cueread_kind kind;
		struct matrix m;
		double rate = -1;

		assert_int_equal(cueread_parse(texts[k], "t", 10, &c, &n, &end,
		    &kind, &rate, NULL), 0);
		assert_int_equal(kind, kinds[k]);
		/* none of the three records a rate */
		assert_true(rate == 0);
		assert_true(fabs(end - 0.8) < 1e-9);
		assert_int_equal(c[1].shape, 'D');
		assert_int_equal(c[2].shape, 'A');
		assert_int_equal(cueread_track(c, n, 10, 8, &m, NULL), 0);
		/* Frames 2-4 are D's lips, frame 5 A's. */
		assert_true(fabs(MATRIX_AT(&m, 3, 2) - 20) < 1e-12);
		assert_true(fabs(MATRIX_AT(&m, 5, 1) + 3) < 1e-12);
		if (k == 0) {
			first = m;
		} else {
			for (size_t i = 0; i < 8 * 3; i++)
				assert_true(m.data[i] == first.data[i]);
			matrix_free(&m);
		}
		free(c);
	}
	matrix_free(&first);
}

/* A UTF-8 byte order mark before any layout is skipped, the layout
 * still told from what follows it; lines of only blanks are skipped
 * as empty ones are. */
static void
test_cueread_bom(void **state)
{
	static const char *texts[3] = {
		"\xef\xbb\xbf" "0.00\tX\n0.20\tD\n  \n0.80\tX\n\t\n",
		"\xef\xbb\xbf" "{ \"mouthCues\": [ { \"start\": 0, \"end\": 0.8, "
		    "\"value\": \"D\" } ] }",
		"\xef\xbb\xbf" "MohoSwitch1\r\n1 AI\r\n9 rest\r\n \t\r\n",
	};
	const enum cueread_kind kinds[3] = { CUEREAD_TSV, CUEREAD_JSON,
	    CUEREAD_DAT };

	(void)state;
	for (int k = 0; k < 3; k++) {
		struct cue *c;
		size_t n;
		double end;
		enum cueread_kind kind;

		assert_int_equal(cueread_parse(texts[k], "t", 10, &c, &n, &end,
		    &kind, NULL, NULL), 0);
		assert_int_equal(kind, kinds[k]);
		assert_true(fabs(end - 0.8) < 1e-9);
		assert_int_equal(c[n - 1].shape, 'D');
		free(c);
	}
}

/* Switch data in Rhubarb's letters (its .dat without
 * --datUsePrestonBlair) reads E as E; with Preston Blair's names E is
 * C, O is E. */
static void
test_cueread_dat_names(void **state)
{
	static const char letters[] = "MohoSwitch1\n1 X\n3 E\n6 C\n9 X\n";
	static const char blair[] = "MohoSwitch1\n1 rest\n3 E\n6 O\n9 rest\n";
	struct cue *c;
	size_t n;
	double end;
	enum cueread_kind kind;

	(void)state;
	assert_int_equal(cueread_parse(letters, "t", 24, &c, &n, &end, &kind,
	    NULL, NULL), 0);
	assert_int_equal(n, 3);
	assert_int_equal(c[1].shape, 'E');
	assert_int_equal(c[2].shape, 'C');
	free(c);
	assert_int_equal(cueread_parse(blair, "t", 24, &c, &n, &end, &kind,
	    NULL, NULL), 0);
	assert_int_equal(n, 3);
	assert_int_equal(c[1].shape, 'C');
	assert_int_equal(c[2].shape, 'E');
	free(c);
}

/* Papagayo-NG's export names a frame twice where a rest follows a
 * shape (its "extra rest"): the later name is the frame's, as in Moho,
 * not a refusal. Its phrase starts on frame 3 (after "1 rest"), MBP,
 * AI, a rest phoneme on AI's frame, E; it ends on frame 10. */
static void
test_cueread_dat_papagayo(void **state)
{
	static const char dat[] = "MohoSwitch1\n1 rest\n3 MBP\n4 AI\n4 rest\n"
	    "5 rest\n8 E\n11 rest\n";
	struct cue *c;
	size_t n;
	double end;
	enum cueread_kind kind;

	(void)state;
	assert_int_equal(cueread_parse(dat, "t", 24, &c, &n, &end, &kind, NULL,
	    NULL), 0);
	assert_int_equal(n, 5);
	assert_int_equal(c[1].shape, 'A');
	assert_true(fabs(c[1].end - 3.0 / 24) < 1e-12);
	assert_int_equal(c[2].shape, 'X');
	assert_true(fabs(c[2].start - 3.0 / 24) < 1e-12);
	assert_int_equal(c[4].shape, 'C');
	assert_true(fabs(c[4].start - 7.0 / 24) < 1e-12);
	assert_true(fabs(end - 10.0 / 24) < 1e-12);
	free(c);
}

/* Switch data is keyed by frame whatever the order of its lines, as
 * Moho keys it; a frame named twice takes its last line's name. */
static void
test_cueread_dat_order(void **state)
{
	static const char dat[] = "MohoSwitch1\n13 AI\n1 rest\n7 MBP\n"
	    "19 rest\n7 etc\n";
	struct cue *c;
	size_t n;
	double end;
	enum cueread_kind kind;

	(void)state;
	assert_int_equal(cueread_parse(dat, "t", 24, &c, &n, &end, &kind, NULL,
	    NULL), 0);
	assert_int_equal(n, 3);
	assert_int_equal(c[0].shape, 'X');
	assert_int_equal(c[1].shape, 'B');
	assert_true(fabs(c[1].start - 6.0 / 24) < 1e-12);
	assert_int_equal(c[2].shape, 'D');
	assert_true(fabs(c[2].start - 12.0 / 24) < 1e-12);
	assert_true(fabs(end - 18.0 / 24) < 1e-12);
	free(c);
}

/* The cues end with the frame their end falls in: a last cue ending
 * 0.05 s into a frame of 0.1 s (before its middle) is that frame's. */
static void
test_cueread_track_last_frame(void **state)
{
	struct cue c[2] = { { 0, 0.1, 'X' }, { 0.1, 0.25, 'D' } };
	struct matrix m;

	(void)state;
	assert_int_equal(cueread_track(c, 2, 10, 4, &m, NULL), 0);
	assert_true(fabs(MATRIX_AT(&m, 1, 2) - 20) < 1e-12);
	assert_true(fabs(MATRIX_AT(&m, 2, 2) - 20) < 1e-12);
	assert_true(fabs(MATRIX_AT(&m, 3, 2)) < 1e-12);
	matrix_free(&m);
}

/* Blender's shape keys (render --format blender) read back as cues:
 * a cue a run of frames at the file's fps. */
static void
test_cueread_shapekeys(void **state)
{
	static const char js[] = "{ \"fps\": 10, \"frame_start\": 1, "
	    "\"keys\": [\"A\", \"D\", \"X\"], \"frames\": [ [0, 0, 1], "
	    "[0, 1, 0], [0, 1, 0], [1, 0, 0] ] }";
	static const char bad[] = "{ \"fps\": 10, \"keys\": [\"A\"], "
	    "\"frames\": [ [1], [0, 1] ] }";
	struct averr err;
	struct cue *c;
	size_t n;
	double end;
	enum cueread_kind kind;
	double rate = 0;

	(void)state;
	/* the file's own 10 fps, whatever the rate switch data counts at */
	assert_int_equal(cueread_parse(js, "k", 30, &c, &n, &end, &kind, &rate,
	    NULL), 0);
	assert_true(rate == 10);
	assert_int_equal(n, 3);
	assert_int_equal(c[0].shape, 'X');
	assert_int_equal(c[1].shape, 'D');
	assert_true(fabs(c[1].start - 0.1) < 1e-12);
	assert_true(fabs(c[1].end - 0.3) < 1e-12);
	assert_int_equal(c[2].shape, 'A');
	assert_true(fabs(end - 0.4) < 1e-12);
	free(c);
	assert_int_equal(cueread_parse(bad, "k", 30, &c, &n, &end, &kind, NULL,
	    &err), -1);
	assert_non_null(strstr(err.msg, "k: frame 2: not a value for each"));
}

/* Bad cue files are refused, naming the line or cue. */
static void
test_cueread_refuses(void **state)
{
	static const struct {
		const char *text, *want;
	} bad[] = {
		{ "0.00\tX\n0.20\tQ\n0.50\tX\n", "line 2" },
		{ "0.00\tX\n", "no cues" },
		{ "0.00\tX\n0.50\tB\n0.40\tX\n", "does not start before" },
		{ "MohoSwitch1\n1 rest\n5 MBP\nthree AI\n", "line 4" },
		{ "MohoSwitch1\n0 rest\n", "line 2" },
		{ "{ \"mouthCues\": [ { \"start\": 0, \"end\": 0.1, \"value\": "
		    "\"X\" }, { \"start\": 0.2, \"end\": 0.3, \"value\": \"B\" } "
		    "] }", "not where cue 1 ends" },
		{ "{ \"cues\": [] }", "no mouthCues" },
		/* Rhubarb's XML and Papagayo's project are named. */
		{ "<?xml version=\"1.0\" encoding=\"utf-8\"?>\n"
		    "<rhubarbResult>\n", "XML, which is not read" },
		{ "lipsync version 1\nme.wav\n24\n100\n1\n",
		    "a Papagayo project (.pgo)" },
		/* Times are decimal: strtod would read 0x10 as 16 s. */
		{ "0.00\tX\n0x10\tB\n20\tX\n", "line 2" },
	};

	(void)state;
	for (size_t k = 0; k < sizeof bad / sizeof bad[0]; k++) {
		struct averr err;
		struct cue *c = NULL;
		size_t n;
		double end;
		enum cueread_kind kind;

		assert_int_equal(cueread_parse(bad[k].text, "f", 30, &c, &n,
		    &end, &kind, NULL, &err), -1);
		assert_non_null(strstr(err.msg, bad[k].want));
		assert_non_null(strstr(err.msg, "f: "));
	}
}

int
main(void)
{
	const struct CMUnitTest tests[] = {
		cmocka_unit_test(test_shapes_are_their_own),
		cmocka_unit_test(test_shape_thresholds),
		cmocka_unit_test(test_cues_merge_runs),
		cmocka_unit_test(test_arpabet),
		cmocka_unit_test(test_phonetic_track),
		cmocka_unit_test(test_phonetic_weak_forms),
		cmocka_unit_test(test_phonetic_rhotic_glide),
		cmocka_unit_test(test_font_letters),
		cmocka_unit_test(test_min_hold),
		cmocka_unit_test(test_no_inbetweens_and_fps),
		cmocka_unit_test(test_format_fps),
		cmocka_unit_test(test_cueread_layouts),
		cmocka_unit_test(test_cueread_bom),
		cmocka_unit_test(test_cueread_dat_names),
		cmocka_unit_test(test_cueread_dat_papagayo),
		cmocka_unit_test(test_cueread_dat_order),
		cmocka_unit_test(test_cueread_track_last_frame),
		cmocka_unit_test(test_cueread_shapekeys),
		cmocka_unit_test(test_cueread_refuses),
	};

	return cmocka_run_group_tests(tests, NULL, NULL);
}
