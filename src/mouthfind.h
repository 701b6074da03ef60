/* mouthfind.h: the mouth in a photo, found without help: the face by
 * OpenCV's cascade detector, then the lips by their colour. */
#ifndef AVANIM_MOUTHFIND_H
#define AVANIM_MOUTHFIND_H

#include "error.h"
#include "image.h"
#include "mesh.h"
#include "meshfit.h"

/* What was found, in 0-based pixels of the image (x the column, y the
 * row). */
struct mouth_found {
	int face[4];		/* the face's box: x, y, width, height */
	double corner[4];	/* the mouth corners: x1, y1, x2, y2 */
	double lips[2];		/* the outer edges of the upper and the
				 * lower lip at the middle of the mouth (y) */
	int has_inner;		/* the mouth is open at rest */
	double inner[2];	/* then the inner-lip edges there (y) */
	double separation;	/* how far the lips' colour stands from the
				 * skin's: the difference of the means in
				 * pooled standard deviations */
	double confidence;	/* 0 to 1, from the separation */
};

/* Whether this build can find faces (it was built with OpenCV). */
int mouthfind_available(void);

/*
 * Find the face and the mouth in img (RGB; a gray image is refused, the
 * lips being found by colour). name is for messages. -1 with one line
 * in err (naming name) when the detector is missing from this build,
 * when no face is found, or when no mouth is found in the lower face.
 */
int mouthfind(const struct image *img, const char *name,
    struct mouth_found *out, struct averr *err);

/*
 * The same with the face's box given (x, y, width, height) instead of
 * detected: the lips by colour only. For tests and for callers that
 * found the face otherwise.
 */
int mouthfind_in_face(const struct image *img, const int face[4],
    const char *name, struct mouth_found *out, struct averr *err);

/*
 * The target for meshfit_place from what was found, for the template
 * tmpl (the ece417 topology): the corners, and the lips unless
 * keep_lips (the caller gave its own). A lip found thinner above or
 * below the corners' line than half the template's, scaled to the
 * mouth's width (a smile whose corners rise to the upper lip), is set
 * to that half, so the template's lips keep their shape: *thickened
 * says which (1 the upper, 2 the lower, 3 both, 0 none).
 */
void mouthfind_target(const struct mouth_found *m, const struct mesh *tmpl,
    int keep_lips, struct fit_target *t, int *thickened);

#endif
