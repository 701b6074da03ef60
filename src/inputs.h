/* inputs.h: what a network's inputs are made of: a frame's features as
 * they are, or the frame's own coefficients of neighbouring frames
 * (temporal context), their regression deltas, and each repetition's
 * mean taken away (cepstral mean normalisation). */
#ifndef AVANIM_INPUTS_H
#define AVANIM_INPUTS_H

#include "error.h"
#include "featureset.h"
#include "matrix.h"

/* The widest context, in frames on each side. */
#define INPUTS_MAX_CONTEXT 50

/* The most utterances whose mean input is taken away as one. */
#define INPUTS_MAX_CENTER 1000

/*
 * How a network's inputs are made from a set's audio frames of raw
 * columns. Columns own_first .. own_first + own_n - 1 of a frame are the
 * frame's own coefficients (a frame of the course's features stacks 5
 * frames of 12 cepstra; its own are columns 24-35, 0-based).
 *
 * context 0: the raw columns as they are. context K > 0: the frame's own
 * coefficients of frames t-K, t-K+step, ..., t+K (K a multiple of
 * step), clamped at the ends of the set, oldest first. deltas 1 adds the
 * regression deltas of the own coefficients over t-2 .. t+2 and the
 * same deltas of those (delta-deltas), clamped the same way.
 *
 * ahead A >= 0 bounds the future: the context keeps only the frames
 * t+off with off <= A (so it has fewer of them), and the deltas look at
 * most (A + 1) / 2 frames ahead and the delta-deltas A / 2 frames more,
 * so that no input of frame t rests on a frame after t + A; -1 sets no
 * bound (the future as the context says).
 *
 * center N > 0: before any of that, every raw column of a set loses its
 * mean over the speech frames of each repetition of N utterances (see
 * utterance_frame_reps; a set of fewer utterances is one repetition),
 * so that what a recording session or channel adds to every frame is
 * gone. It is a property of the input alone: a set's own frames are
 * centred by their own means, in training and in prediction alike.
 */
struct inputs {
	int raw;
	int own_first, own_n;
	int context, step;
	int deltas;
	int center;
	int ahead;
};

/* Which columns of a set of cols audio columns are a frame's own: for
 * the 60-wide course features 24 and 12, for any other width all of
 * them (0 and cols). */
void inputs_own(int cols, int *first, int *n);

/* The plain inputs of a set of cols columns: the raw columns, own
 * columns as inputs_own says. */
void inputs_plain(struct inputs *in, int cols);

/* The number of inputs in makes (the network's size[0]). */
int inputs_width(const struct inputs *in);

/* Whether in is sound for raw columns (own columns inside, context a
 * multiple of step and at most INPUTS_MAX_CONTEXT). */
int inputs_check(const struct inputs *in, struct averr *err);

/* Whether in is the raw columns untouched. */
int inputs_is_plain(const struct inputs *in);

/* The inputs of the frames of audio (frames x in->raw) into out,
 * initialised here (frames x inputs_width), the caller frees; centring
 * needs the set, so in->center is not done here (inputs_apply_set). */
int inputs_apply(const struct inputs *in, const struct matrix *audio,
    struct matrix *out, struct averr *err);

/* The inputs of every frame of fs, as inputs_apply makes them from
 * fs's audio after the centring of in->center, into out (initialised
 * here, the caller frees). */
int inputs_apply_set(const struct inputs *in, const struct featureset *fs,
    struct matrix *out, struct averr *err);

/* Take away from every raw column of audio (the audio of fs, or a copy
 * of it) its mean over the speech frames of each repetition of
 * rep_len utterances of fs, in place; a repetition without speech
 * frames keeps its values. */
int inputs_center(const struct featureset *fs, int rep_len,
    struct matrix *audio, struct averr *err);

/* The frames after t the inputs of frame t rest on (beyond what the
 * raw columns of frame t themselves hold). */
int inputs_future(const struct inputs *in);

/* Whether two input specifications are the same. */
int inputs_equal(const struct inputs *a, const struct inputs *b);

/* A short text of in, as runs and help show it: "raw", "context 10:2",
 * "raw+deltas", "context 10:2+deltas", with "+cmn" when each
 * repetition's mean is taken away ("context 10:2+cmn") and " ahead A"
 * when the future is bounded ("context 8 ahead 1+deltas"); buf of size
 * bytes. */
void inputs_text(const struct inputs *in, char *buf, size_t size);

/*
 * The inputs of a set made a block of frames at a time, the same values
 * inputs_apply_set gives for those rows (bit for bit), without a matrix
 * of all frames x all inputs: the centring means (a table of
 * repetitions x raw columns) are taken once, and a block needs only its
 * own frames and the context around them. Holds fs by reference (it
 * must outlive the maker); owns its scratch.
 */
struct inputs_maker {
	struct inputs in;
	const struct featureset *fs;
	size_t n, max_rows;
	int width, margin;
	int *rep;		/* n: each frame's repetition (centring) */
	double *mean;		/* nreps x raw, NULL when not centring */
	unsigned char *has;	/* nreps: whether the repetition has speech */
	double *win;		/* (max_rows + 2 margin) x raw, centred rows */
	double *dwin;		/* (max_rows + 2 DELTA_N) x own_n, deltas */
};

/* Ready mk to make the inputs of fs as in says, blocks of at most
 * max_rows frames (at least 1). */
int inputs_maker_init(struct inputs_maker *mk, const struct inputs *in,
    const struct featureset *fs, size_t max_rows, struct averr *err);

/* The inputs of frames t0 .. t1 - 1 (t1 - t0 <= max_rows) into out,
 * (t1 - t0) x inputs_width rows, caller-owned. */
void inputs_maker_rows(struct inputs_maker *mk, size_t t0, size_t t1,
    double *out);

void inputs_maker_free(struct inputs_maker *mk);

#endif
