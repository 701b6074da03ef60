/* segment.h: utterances found in a speech mask. */
#ifndef AVANIM_SEGMENT_H
#define AVANIM_SEGMENT_H

#include <stddef.h>

#include "error.h"

#define SEGMENT_LABEL_MAX 32
#define SEGMENT_DEFAULT_GAP 10	/* frames of silence merged into a run */
#define SEGMENT_DEFAULT_MIN 5	/* shortest run kept, in frames */

/*
 * One utterance: its first and last speech frame (0-based, inclusive)
 * and its label ("" when the user has not labelled it).
 */
struct segment {
	int first;
	int last;
	char label[SEGMENT_LABEL_MAX];
};

/*
 * Find the utterances of a speech mask of n frames (speech[t] nonzero
 * for speech): runs of speech frames are merged across gaps of at most
 * gap silent frames, then runs shorter than min frames are dropped.
 * *out is malloc'd and owned by the caller (NULL when there are none).
 */
int segment_find(const unsigned char *speech, size_t n, int gap, int min,
    struct segment **out, int *nout, struct averr *err);

#endif
