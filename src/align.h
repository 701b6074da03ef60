/* align.h: a transcript in any language eSpeak NG speaks, aligned to a
 * recording by dynamic time warping of cepstra. */
#ifndef AVANIM_ALIGN_H
#define AVANIM_ALIGN_H

#include <stddef.h>

#include "audio.h"
#include "error.h"
#include "matrix.h"
#include "phonetic.h"

/* Frames a second of the cepstra that are warped. */
#define ALIGN_FPS 100
/* The most cells (recording frames x synthetic frames) warped at once;
 * a longer take is warped in a band around the path found at half the
 * frame rate (and so on, down to ALIGN_COARSE_CELLS), ALIGN_RADIUS
 * frames wide each side. */
#define ALIGN_MAX_CELLS ((size_t)16 * 1024 * 1024)
#define ALIGN_COARSE_CELLS ((size_t)4 * 1024 * 1024)
#define ALIGN_RADIUS 30
/* The highest warping cost a transcript may have: the mean distance of
 * the frames the path pairs over that of the path of a null, the same
 * synthetic speech reversed (which has the sounds but not their order):
 * 0.83 to 0.91 for five LibriVox sentences with their own transcripts,
 * 0.96 to 1.03 for 19 of the 20 pairs with another's (0.90 for one). */
#define ALIGN_MAX_COST 0.94
/* How far under the recording's loud frames (dB) it is heard. */
#define ALIGN_HEARD_DB (-30.0)
/* The most sound (s) heard where the transcript has no word, or in one
 * of its sounds beyond ALIGN_MAX_STRETCH times the median word's pace
 * (time heard on the recording over eSpeak NG's); a word may be
 * squeezed to no less than 1 / ALIGN_MAX_STRETCH of it. */
#define ALIGN_MAX_UNSAID 0.6
#define ALIGN_MAX_STRETCH 4.0
/* The most a word may be heard (s) beyond ALIGN_WORD_STRETCH times
 * that pace (on the right transcripts avanim-animate(1) measures, 0.08 s
 * at most, on halves of them 0.26 to 1.4 s), and half that beyond
 * ALIGN_MAX_STRETCH times it. */
#define ALIGN_WORD_STRETCH 2.0
#define ALIGN_WORD_EXCESS 0.5
/* What eSpeak NG does not say in the voice's own language, of the
 * transcript's words and of their parts in another script (align_dtw):
 * a part it spells as letter names (as its characters one at a time
 * say them, in another language's names or in more than
 * ALIGN_SPELL_SOUNDS sounds a character) or gives no sound is not said,
 * a word it reads in another language is foreign. More than
 * ALIGN_MAX_FOREIGN of the transcript's characters in foreign words or
 * parts not said, or more than ALIGN_MAX_UNSAID_CHARS in parts not
 * said, is refused; any part not said, or more than ALIGN_WARN_FOREIGN
 * in foreign words, is warned about. A few foreign names pass. */
#define ALIGN_SPELL_SOUNDS 6
#define ALIGN_MAX_FOREIGN 0.5
#define ALIGN_MAX_UNSAID_CHARS 0.25
#define ALIGN_WARN_FOREIGN 0.25
/* A pause, of the recording or the synthetic speech: ALIGN_PAUSE_MIN
 * frames or more in a row ALIGN_HEARD_DB under the loud frames and no
 * more than ALIGN_PAUSE_DB over the noise. It is warped as
 * ALIGN_PAUSE_FRAMES frames of it (the first and last half), whatever
 * its length, each the one frame of silence: ALIGN_SILENCE_C0 (in
 * standard deviations of the speech) on the first cepstral
 * coefficient, 0 on the others. */
#define ALIGN_PAUSE_MIN 10
#define ALIGN_PAUSE_DB 6.0
#define ALIGN_PAUSE_FRAMES 4
#define ALIGN_SILENCE_C0 (-3.0)
/* What each row of a pause costs the warp where eSpeak NG makes none,
 * between two words, paired with a pause of the recording (which alone
 * it may pair with): on a right transcript (French of eSpeak NG,
 * English of LibriVox) the frames of speech the path pairs are some
 * 3.6 to 3.8 apart, a frame of speech and one of a pause some 4.6. */
#define ALIGN_GAP_COST 1.0
/* Seconds of silence put before and after the synthetic speech. */
#define ALIGN_PAD_S 0.3
/* The rate eSpeak NG speaks the transcript at, words a minute. */
#define ALIGN_RATE_WPM 175

/*
 * How to align. lang: an eSpeak NG voice ("de", "fi", "en-us"); the
 * transcript is spoken with it at rate_wpm (0: ALIGN_RATE_WPM).
 * max_cost: refuse a path costlier than this (0: ALIGN_MAX_COST).
 */
struct align_opts {
	const char *lang;
	int rate_wpm;
	double max_cost;
};

/*
 * The phonemes (eSpeak NG's names, pauses "_") and words of text on the
 * recording sig: eSpeak NG speaks the text, the cepstra of its speech
 * and of sig (the front end's, at ALIGN_FPS, each recording's mean
 * taken away, each coefficient scaled to unit variance) are warped onto
 * each other (a take of more than ALIGN_MAX_CELLS in a band, in time and
 * memory that grow with its length), and each phoneme's and word's start
 * is carried along the path; between two words where eSpeak NG makes
 * no pause, the warp may make one (ALIGN_GAP_COST) for a pause of sig. The words are the text's as typed, split at the punctuation
 * and spaces of any script, a Han character each; the synthetic speech
 * has ALIGN_PAD_S of silence at each end that the path may skip. name
 * names sig in messages. Fails with one line naming a word eSpeak NG
 * does not say, kanji under Japanese, much of the text not in lang
 * or spelled as letter names (ALIGN_MAX_FOREIGN), the cost when the
 * text does not fit the sound, or where the sound has words the text lacks or the
 * text words the sound lacks (check_stretch); the cost's line says
 * too when the text reads as another language of the Latin script
 * (langguess_other). settings gets the aligner's JSON settings,
 * warnings a line for the caller to show for each of: eSpeak NG says
 * Han characters in another language; it spells a word or reads more
 * than ALIGN_WARN_FOREIGN in another language; the text reads as
 * another language of the Latin script. out is the caller's
 * (phonetic_result_free).
 */
int align_dtw(const struct audio_signal *sig, const char *text,
    const struct align_opts *o, const char *name,
    struct phonetic_result *out, struct averr *err);

/*
 * align_dtw for n signals one after the other, as import wav frames
 * them (signal k has counts[k] frames at fps), texts one a signal; all
 * gets every phone, and in all->warnings every signal's warnings,
 * each line "NAME: warning"; track the frames x 3 track through the
 * viseme table (viseme_track) scaled by scale.
 */
int align_signals(const struct audio_signal *sig, size_t n,
    const size_t *counts, const char *const *names, const char *const *texts,
    const struct align_opts *o, double fps, double scale,
    struct phonetic_result *all, struct matrix *track, struct averr *err);

#endif
