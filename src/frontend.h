/* frontend.h: how a set's audio features were made, as one struct and one line. */
#ifndef AVANIM_FRONTEND_H
#define AVANIM_FRONTEND_H

#include <stddef.h>

#include "error.h"

/* Who made the features: avanim's own front end from sound, or someone
 * else (a MAT-file, a CSV, a weights file older than the front end). */
enum frontend_kind { FRONTEND_EXTERNAL = 0, FRONTEND_AVANIM = 1 };

/* Cepstral mean normalisation: none, or the mean of each coefficient
 * over a recording (one sound file), taken over its frames above the
 * energy floor, subtracted from its frames; or causal: a running mean of
 * the frames so far, those above the floor, each weighted by
 * exp(-age / tau) (tau seconds, cmn_tau), which a live stream can make
 * as its frames come (audio_cmn_frame). */
enum frontend_cmn { FRONTEND_CMN_NONE = 0, FRONTEND_CMN_RECORDING = 1,
	FRONTEND_CMN_CAUSAL = 2 };

/* The time constant of the causal mean, in seconds: long against a
 * phone (tens of ms), short against a change of room or microphone. */
#define FRONTEND_CMN_TAU 3.0

/* The version of avanim's front end this build makes. */
#define FRONTEND_VERSION 1
/* Every sound is resampled to this rate before framing, in Hz. */
#define FRONTEND_RATE 8000
/* Frames whose energy is at or under this are silence, in dBFS (the RMS
 * of the Hamming-weighted window against a full-scale square wave). */
#define FRONTEND_FLOOR_DBFS (-55.0)
/* Room for the text form, with its NUL. */
#define FRONTEND_TEXT_MAX 256

/*
 * The settings of the features of a set, a run or a weights file.
 * avanim: made from sound resampled to rate Hz, cut into frames of
 *   window seconds every hop seconds, coeffs real cepstral coefficients
 *   a frame, context frames stacked on each side, cmn as above, and an
 *   absolute energy floor (floor_dbfs) under which a frame is silence.
 * external: only the width is known; a 60-wide set is taken to be the
 *   course's 12 coefficients with 2 frames of context.
 * dims is the width of a row, coeffs * (2 context + 1); own is the
 * 0-based column where the frame's own coefficients begin (coeffs *
 * context: 24 for the course's 60). version, rate, window, hop, cmn and
 * floor_dbfs are 0 for external.
 */
struct frontend {
	enum frontend_kind kind;
	int version;
	double rate;
	double window;
	double hop;
	int coeffs;
	int context;
	int dims;
	int own;
	enum frontend_cmn cmn;
	double floor_dbfs;
	double cmn_tau;		/* causal cmn: seconds; 0 otherwise */
};

/* The external settings of features dims wide (see above). */
void frontend_external(struct frontend *fe, int dims);

/* avanim's own settings for the given framing (window 0 is twice the
 * hop, 1/fps s), with the default floor. */
void frontend_avanim(struct frontend *fe, double fps, double window,
    int coeffs, int context, enum frontend_cmn cmn);

/*
 * The canonical one-line text of fe into out (FRONTEND_TEXT_MAX bytes),
 * as messages, JSON, the store and weights files carry it:
 *   "avanim 1 rate=16000 window=0.0666667 hop=0.0333333 coeffs=12
 *    context=2 dims=60 own=24 cmn=none floor=-55"
 *   (with causal cmn "... cmn=causal floor=-55 tau=3")
 *   "external dims=60 coeffs=12 context=2 own=24"
 * Returns out.
 */
const char *frontend_text(const struct frontend *fe, char *out);

/* Parse the text form (strict: every field, nothing else); name is for
 * messages. */
int frontend_parse(const char *text, const char *name, struct frontend *fe,
    struct averr *err);

/* The word for a cmn setting ("none", "recording", "causal"), and back (-1 when
 * the word is unknown). */
const char *frontend_cmn_name(enum frontend_cmn cmn);
int frontend_cmn_parse(const char *word);

/*
 * Whether features made with a can be used where b's were: the same
 * kind, and for avanim the same version, rate, window, hop,
 * coefficients, context and normalisation, and with normalisation the
 * same floor (it picks the frames the mean is taken over; without it
 * the floor only decides which frames are silence); for external the
 * same width.
 */
int frontend_same(const struct frontend *a, const struct frontend *b);

#endif
