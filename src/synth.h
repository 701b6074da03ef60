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

/* A word as eSpeak reports it: where it is in the text (characters
 * from 1, as eSpeak counts them), how many characters, and where it
 * starts in the samples. */
struct synth_word {
	size_t text_pos, length;
	size_t start;
};

/* A spoken text: its samples at rate Hz (full scale +-1), the phonemes
 * and the words in order. The struct owns the arrays. */
struct synth_speech {
	double rate;
	size_t n;
	double *x;
	size_t nph;
	struct synth_phoneme *ph;
	size_t nwords;
	struct synth_word *words;
	size_t switches;	/* times eSpeak NG went over to another
				 * language ("(en)"), which has no phoneme */
	char switch_lang[8];	/* the language of the first switch ("en"),
				 * "" when there is none */
	size_t switch_sounds;	/* sounds (phonemes but pauses) said before
				 * the first switch: 0 when the text starts
				 * in another language */
};

/* How to speak: an eSpeak voice name with an optional variant
 * ("en-us+f2"), the rate in words a minute (80 to 450) and the pitch
 * (0 to 99, eSpeak's 50 is its default). */
struct synth_voice {
	const char *name;
	int rate_wpm;
	int pitch;
};

/* One text to speak with one voice. */
struct synth_request {
	struct synth_voice voice;
	const char *text;
};

/*
 * Speak n texts, in order, into out[0..n-1] (each owned by the caller,
 * free with synth_speech_free). eSpeak NG keeps state from one text to
 * the next (the phase of the voice source, and so on), and cannot be
 * started twice in a process, so each batch is spoken by a child
 * process of its own that starts the synthesizer afresh (synchronous
 * output, phoneme events on, rand() for its breath noise seeded as a new
 * process has it) and sends the samples back through a pipe:
 * the same requests give the same samples and phonemes, bit for bit,
 * however often and in whatever order batches are made. Each line of a
 * text ends a clause, as a point does: eSpeak NG pauses there. Fails
 * with a message when the eSpeak NG data or a voice is missing.
 */
int synth_batch(const struct synth_request *req, size_t n,
    struct synth_speech *out, struct averr *err);

void synth_speech_free(struct synth_speech *s);

#endif
