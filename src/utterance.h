/* utterance.h: utterances as units of a set: frame spans and labels. */
#ifndef AVANIM_UTTERANCE_H
#define AVANIM_UTTERANCE_H

#include <stddef.h>

#include "error.h"
#include "featureset.h"
#include "segment.h"

/* Unlabelled utterances are named by their index within a repetition of
 * this many utterances (the ten digits): "#0" to "#9". */
#define UTTERANCE_REPETITION 10

/* The most labels a label string may give before it cycles. */
#define UTTERANCE_CYCLE_MAX 1000

/* The speech mask of fs under its silence model: a malloc'd array of
 * fs->audio.rows bytes, 1 for speech, owned by the caller. */
int utterance_speech_mask(const struct featureset *fs, unsigned char **mask,
    struct averr *err);

/* Find the utterances of fs as segment_find does, gap and min in frames;
 * *out (unlabelled) is malloc'd and owned by the caller. */
int utterance_find(const struct featureset *fs, int gap, int min,
    struct segment **out, int *nout, struct averr *err);

/*
 * The frames that belong to utterance k of segs (nsegs, in frame order)
 * in a set of nframes frames: from its first speech frame up to, not
 * including, the first frame of utterance k + 1; the last utterance runs
 * to the end of the set. *begin is inclusive and *end exclusive, so the
 * spans of a set never overlap. Frames before the first utterance
 * belong to none.
 */
void utterance_span(const struct segment *segs, int nsegs, int k,
    size_t nframes, size_t *begin, size_t *end);

/*
 * The repetition of every frame of fs into rep (fs->audio.rows ints,
 * the caller's): repetition r is utterances r * rep_len to
 * r * rep_len + rep_len - 1 with their spans; frames before the first
 * utterance are of repetition 0, and so is every frame of a set without
 * utterances. Returns the number of repetitions (at least 1).
 */
int utterance_frame_reps(const struct featureset *fs, int rep_len, int *rep);

/*
 * The label utterance k goes by: its own label, or "#i" (i = k modulo
 * UTTERANCE_REPETITION) when it has none. out holds SEGMENT_LABEL_MAX
 * bytes.
 */
void utterance_label(const struct segment *segs, int k,
    char out[SEGMENT_LABEL_MAX]);

/*
 * Label the nsegs utterances from a label string that cycles: one
 * character a label ("1234567890"), or, when the string has a comma,
 * comma-separated labels ("one,two,three"). Empty labels, labels longer
 * than SEGMENT_LABEL_MAX - 1 bytes and control characters are refused,
 * and so is a string whose label count does not divide nsegs. On
 * failure some labels may already have been changed.
 */
int utterance_label_cycle(struct segment *segs, int nsegs, const char *spec,
    struct averr *err);

/*
 * Label the nsegs utterances from the text of a labels file, one label a
 * line (spaces around it and a CR are dropped, blank lines at the end
 * ignored); there must be exactly nsegs labels. name is the file, for
 * messages ("labels.txt: line 3: empty label"). On failure some labels
 * may already have been changed.
 */
int utterance_label_text(struct segment *segs, int nsegs, const char *text,
    size_t size, const char *name, struct averr *err);

/*
 * A new set made of the frames of utterance ranges of parent: range r
 * is utterances lo[r] to hi[r] (inclusive, valid and in order, not
 * overlapping), and its frames run from the first frame of the span of
 * lo[r] to the last of the span of hi[r]; the ranges' frames are joined
 * in order. out gets the audio and visual frames, the frame rate,
 * silence model, source and sha256, and the utterances with their
 * labels re-based to its frames; name, parent and provenance are left
 * NULL for the caller. out is initialised here and freed on failure.
 */
int utterance_subset(const struct featureset *parent, const int *lo,
    const int *hi, int nranges, struct featureset *out, struct averr *err);

#endif
