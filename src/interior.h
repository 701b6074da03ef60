/* interior.h: what an open mouth shows inside its inner-lip contour. */
#ifndef AVANIM_INTERIOR_H
#define AVANIM_INTERIOR_H

#include "error.h"
#include "image.h"
#include "mesh.h"
#include "rig.h"

enum interior_kind {
	INTERIOR_DRAWN,		/* a cavity with upper teeth, drawn */
	INTERIOR_BLACK,		/* black */
	INTERIOR_SOURCE,	/* what the warp left: the neutral image */
	INTERIOR_IMAGE		/* a picture, stretched over the opening */
};

/*
 * The mouth-interior layer of one face: the kind, the inner-lip
 * contour (from the rig, borrowed), the colours of the drawn cavity
 * taken from the face's neutral image (the back of the mouth, the
 * inside of the lips, the teeth), and the picture for INTERIOR_IMAGE
 * (owned). The layer shows in proportion to how far the opening's area
 * has grown past the neutral one, so a neutral frame is untouched.
 * A face whose mouth is open at rest (its neutral inner lips apart by
 * more than INTERIOR_OPEN_AT_REST of the width) keeps its own teeth and
 * cavity there: the layer covers only what the animation opens beyond
 * the neutral opening.
 */
struct interior {
	enum interior_kind kind;
	const struct rig *rig;		/* borrowed: inner, scale, neutral */
	int channels;
	double area0;			/* the neutral opening's area, px^2 */
	double *poly0;			/* the neutral opening, when the photo
					 * shows one (open at rest): kept */
	double width0;			/* the neutral mouth width, px */
	double back[3], edge[3], teeth[3];
	struct image picture;
	char warning[AVERR_MAX];	/* the picture's orientation not
					 * read (a damaged EXIF block), or "" */
	double *poly;			/* 2 x rig->ninner, scratch */
	int width;
};

/* The kind named "drawn", "black" or "source" (-1 for another word,
 * which the caller may take for an image file). */
int interior_kind_parse(const char *word, enum interior_kind *out);

/*
 * Set up the layer for the neutral image img and mesh m animated by
 * rig r (both borrowed, they must outlive it). picture is the file for
 * INTERIOR_IMAGE (NULL otherwise); an orientation it has that cannot be
 * read leaves the picture as stored and says so in in->warning, naming
 * the file ("" otherwise). A rig without an inner-lip contour takes only
 * INTERIOR_SOURCE. name is for messages.
 */
int interior_init(struct interior *in, enum interior_kind kind,
    const char *picture, const struct image *img, const struct mesh *m,
    const struct rig *r, const char *name, struct averr *err);

/*
 * Lay the interior over frame (the warped image, drawn in place) for
 * the deformed vertices xy and the parameters p (w, h1, h2) that made
 * them.
 */
void interior_draw(struct interior *in, const double *xy, const double *p,
    struct image *frame);

/* Free the picture and the scratch; safe on a layer never set up. */
void interior_free(struct interior *in);

#endif
