/* viseme.h: lip-shape targets for phonemes, and a coarticulated track from them. */
#ifndef AVANIM_VISEME_H
#define AVANIM_VISEME_H

#include <stddef.h>

#include "error.h"
#include "matrix.h"

/*
 * One viseme: a lip-shape target as the change from the neutral mouth of
 * the width w, the upper-lip height h1 and the lower-lip height h2, in
 * pixels of the ECE417 mouth (130 x 79; scale for another mouth), and the
 * strength with which it holds the lips against its neighbours
 * (dominance: 1 for a vowel, more for sounds that must close or round
 * the lips, less for tongue sounds the lips hardly show).
 */
struct viseme {
	const char *name;	/* "open", "bilabial", ... */
	double w, h1, h2;
	double dominance;
};

/* The viseme table, in the order of the man page, and its size. */
extern const struct viseme viseme_table[];
extern const size_t viseme_count;

/*
 * The viseme of an eSpeak phoneme name ("aI", "T", "_:"), and for a
 * diphthong the one it glides to (*second, NULL when it does not glide).
 * Pauses ("_", "_:") are the "rest" viseme; a phoneme the table does not
 * know is "neutral-vowel".
 */
const struct viseme *viseme_of(const char *phoneme, const struct viseme **second);

/*
 * The eSpeak phoneme (a name viseme_of knows) for an ARPAbet phone as
 * PocketSphinx's dictionary spells it ("AH", "CH"), without stress
 * marks; silence "SIL" is the pause "_". NULL for a phone it does not
 * know. The strings are static.
 */
const char *viseme_arpabet(const char *phone);

/* A timed phoneme for the track: [start, end) in seconds. */
struct viseme_span {
	double start, end;
	const char *phoneme;
	double effort;	/* a vowel's opening against the table's (1) */
};

/*
 * The visual track (frames x 3: w, h1, h2) of a phoneme sequence, at fps
 * frames a second, frame t sampled at its middle, (t + 0.5) / fps, and
 * scaled by scale (pixels of the target mouth per ECE417 pixel).
 * Coarticulation follows Cohen and Massaro's dominance model: each
 * phoneme pulls the lips toward its target with a weight that is its
 * dominance over the middle half of its span and falls off as
 * exp(-(distance) / 0.035 s) outside it; the lips take the weighted mean
 * of the targets, with the neutral mouth as one more target of weight
 * 0.02 so that long silences rest at 0. A diphthong is two spans, 55 %
 * and 45 % of its length. out is owned by the caller.
 */
int viseme_track(const struct viseme_span *spans, size_t n, size_t frames,
    double fps, double scale, struct matrix *out, struct averr *err);

/*
 * The lips (w, h1, h2, scaled) at one time, seconds, from spans in time
 * order, as viseme_track gives them for a frame at that time: the same
 * arithmetic on the same spans, so that a track made a frame at a time
 * as phones come equals the whole one. Fails only when out of memory.
 */
int viseme_at(const struct viseme_span *spans, size_t n, double time,
    double scale, double p[3], struct averr *err);

/* The spans [*first, *last) of spans (in time order) that can move the
 * lips at time, seconds: the rest weigh less than 1e-5 of their
 * dominance there. */
void viseme_window(const struct viseme_span *spans, size_t n, double time,
    size_t *first, size_t *last);

/* Whether the phoneme (eSpeak's name) is a vowel of the table. */
int viseme_phoneme_is_vowel(const char *phoneme);

/* A vowel's effort from its RMS amplitude against the loud vowels'
 * (viseme_loudness): the square root of the ratio, within 0.5 and 1; 1
 * when loud is not above 0. */
double viseme_effort(double rms, double loud);

struct audio_signal;

/*
 * How far each vowel opens by how loud it is said (effort; the table's
 * targets are full effort): a vowel span's effort is the square root of
 * its RMS amplitude over that of the recording's loud vowels (the 90th
 * percentile of its vowel spans' RMS), within 0.5 and 1, so that a vowel
 * 12 dB under the loud ones opens half as far as the table has it and
 * none opens further. Other spans get 1. The spans' times are seconds
 * from sig's first sample; a recording without a vowel keeps 1 for all.
 * Fails only when out of memory.
 */
int viseme_loudness(struct viseme_span *spans, size_t n,
    const struct audio_signal *sig, struct averr *err);

#endif
