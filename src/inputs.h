/* inputs.h: what a network's inputs are made of: a frame's features as
 * they are, or the frame's own coefficients of neighbouring frames
 * (temporal context), and their regression deltas. */
#ifndef AVANIM_INPUTS_H
#define AVANIM_INPUTS_H

#include "error.h"
#include "matrix.h"

/* The widest context, in frames on each side. */
#define INPUTS_MAX_CONTEXT 50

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
 */
struct inputs {
	int raw;
	int own_first, own_n;
	int context, step;
	int deltas;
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
 * initialised here (frames x inputs_width), the caller frees. */
int inputs_apply(const struct inputs *in, const struct matrix *audio,
    struct matrix *out, struct averr *err);

/* Whether two input specifications are the same. */
int inputs_equal(const struct inputs *a, const struct inputs *b);

/* A short text of in, as runs and help show it: "raw", "context 10:2",
 * "raw+deltas", "context 10:2+deltas"; buf of size bytes. */
void inputs_text(const struct inputs *in, char *buf, size_t size);

#endif
