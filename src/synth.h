/* synth.h: speech synthesis with libespeak-ng, with the phonemes it reports. */
#ifndef AVANIM_SYNTH_H
#define AVANIM_SYNTH_H

#include <stddef.h>

#include "error.h"

/* A phoneme as eSpeak names it ("aI", "T", "_:" for a pause), and where
 * it starts in the synthesized samples. */
struct synth_phoneme {
	char name[8];
	size_t start;		/* sample index from the start of the text */
};

/* A spoken text: its samples at rate Hz (full scale +-1) and the
 * phonemes in order. The struct owns both arrays. */
struct synth_speech {
	double rate;
	size_t n;
	double *x;
	size_t nph;
	struct synth_phoneme *ph;
};

/* How to speak: an eSpeak voice name with an optional variant
 * ("en-us+f2"), the rate in words a minute (80 to 450) and the pitch
 * (0 to 99, eSpeak's 50 is its default). */
struct synth_voice {
	const char *name;
	int rate_wpm;
	int pitch;
};

/*
 * Start the synthesizer (once per process, synchronous output, phoneme
 * events on). *rate is its sample rate in Hz (22050 for eSpeak NG).
 * Fails with a message when the eSpeak NG data is missing.
 */
int synth_open(double *rate, struct averr *err);

/* Stop the synthesizer; safe when it was not started. */
void synth_close(void);

/*
 * Speak text with voice into out (owned by the caller, free with
 * synth_speech_free). Deterministic: the same text and voice give the
 * same samples and phonemes.
 */
int synth_speak(const struct synth_voice *voice, const char *text,
    struct synth_speech *out, struct averr *err);

void synth_speech_free(struct synth_speech *s);

#endif
