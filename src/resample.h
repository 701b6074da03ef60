/* resample.h: images scaled to another size, area or bilinear. */
#ifndef AVANIM_RESAMPLE_H
#define AVANIM_RESAMPLE_H

#include <stdint.h>

#include "error.h"
#include "image.h"

/* The taps of one output coordinate along one axis: the first source
 * index and the weights (summing to 1 << 14) of the following ones. */
struct resample_axis {
	int n;			/* output pixels */
	int *first;		/* n: the first source index */
	int *count;		/* n: taps */
	int *offset;		/* n: where its weights start in weight */
	int16_t *weight;
};

/*
 * A resampler from sw x sh to dw x dh images of channels channels,
 * made once and used for every frame. Along each axis: area (each
 * output pixel the mean of the source pixels it covers, fractions
 * weighed) when shrinking, bilinear between pixel centres (edges
 * clamped) when enlarging, a copy when the size stays. Integer
 * arithmetic: the same pixels on every machine.
 */
struct resampler {
	int sw, sh, dw, dh, channels;
	struct resample_axis x, y;
	uint16_t *tmp;		/* dw x sh x channels, times 128 */
};

/* Set up for sw x sh to dw x dh (each side 1 to IMAGE_MAX_SIDE). */
int resample_init(struct resampler *r, int sw, int sh, int dw, int dh,
    int channels, struct averr *err);

/* Scale src (sw x sh) into dst (already dw x dh, same channels, owned
 * by the caller). */
void resample_run(struct resampler *r, const struct image *src,
    struct image *dst);

/* Free the tables; safe on a resampler that was never set up. */
void resample_free(struct resampler *r);

#endif
