/* warp.h: piecewise-affine warping of a neutral image by a deformed mesh. */
#ifndef AVANIM_WARP_H
#define AVANIM_WARP_H

#include <stdint.h>

#include "error.h"
#include "image.h"
#include "mesh.h"

/* What the pixels no deformed triangle covers become. */
enum warp_outside {
	WARP_OUTSIDE_SOURCE,	/* the neutral pixel (the default) */
	WARP_OUTSIDE_BLACK	/* 0, as the course solutions do */
};

/* A deformed vertex farther than this from the origin (pixels) takes its
 * triangles out of the frame: such a triangle is not drawn. */
#define WARP_COORD_MAX 65536.0

/*
 * A warper for one neutral image and mesh, made once and used for every
 * frame. It borrows mesh (which must outlive it) and keeps its own
 * copies of the image: as it is, and for sampling, with the border
 * replicated (so bilinear sampling is clamped at the border): a gray
 * image as quad, for each pixel its four neighbours (x, y), (x+1, y),
 * (x, y+1), (x+1, y+1) in the bytes of one word from the lowest; an RGB
 * image as pad, one more replicated row and column.
 */
struct warp {
	const struct mesh *mesh;	/* the neutral mesh, borrowed */
	int width, height, channels;	/* of the neutral image */
	enum warp_outside outside;
	uint8_t *src;			/* the neutral image, a copy */
	uint32_t *quad;			/* gray: width x height */
	uint8_t *pad;			/* RGB: (width + 1) x (height + 1) */
};

/* Set up a warper for the neutral image src and mesh m (vertices in
 * 0-based pixels). */
int warp_init(struct warp *w, const struct image *src, const struct mesh *m,
    enum warp_outside outside, struct averr *err);

/*
 * Make one frame: out (already width x height x channels, owned by the
 * caller) is the neutral image warped so that each triangle of the
 * neutral mesh lands on the same triangle with the deformed vertices xy
 * (nverts x 2, 0-based pixels). Inverse mapping: every pixel centre
 * inside a deformed triangle (top-left fill rule, so a pixel on an edge
 * two triangles share is drawn once) takes the bilinear sample of the
 * neutral image at its affine preimage, rounded to the nearest level.
 * With xy equal to the neutral vertices the result is the neutral image
 * exactly. The same frame on every machine (with or without AVX2).
 */
void warp_frame(const struct warp *w, const double *xy, struct image *out);

/*
 * How many deformed triangles cover each pixel centre, by the same
 * rasteriser and fill rule as warp_frame: count (width x height, owned
 * by the caller) is zeroed first and saturates at 255.
 */
void warp_coverage(const struct mesh *m, const double *xy, int width,
    int height, uint8_t *count);

/* Free the copies; safe on a warper that was never set up. */
void warp_free(struct warp *w);

#endif
