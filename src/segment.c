/* segment.c: utterances found in a speech mask. */
#include "config.h"

#include "segment.h"

#include <stdlib.h>
#include <string.h>

#include "vec.h"

int
segment_find(const unsigned char *speech, size_t n, int gap, int min,
    struct segment **out, int *nout, struct averr *err)
{
	struct segment *segs = NULL;
	size_t cap = 0;
	int count = 0;
	size_t t = 0;

	*out = NULL;
	*nout = 0;
	if (gap < 0 || min < 1)
		return averr_set(err, "gap must be 0 or more and min 1 or more");
	while (t < n) {
		size_t first, last;

		while (t < n && !speech[t])
			t++;
		if (t == n)
			break;
		first = last = t;
		/* Extend over runs of silence of at most gap frames. */
		for (;;) {
			size_t s = last + 1;

			while (s < n && speech[s])
				s++;
			last = s - 1;
			size_t next = s;

			while (next < n && !speech[next])
				next++;
			if (next == n || next - s > (size_t)gap)
				break;
			last = next;
		}
		t = last + 1;
		if (last - first + 1 < (size_t)min)
			continue;
		if (VEC_GROW_FROM(segs, (size_t)count + 1, cap, 64) != 0) {
			free(segs);
			return averr_set(err, "out of memory");
		}
		memset(&segs[count], 0, sizeof segs[count]);
		segs[count].first = (int)first;
		segs[count].last = (int)last;
		count++;
	}
	*out = segs;
	*nout = count;
	return 0;
}
