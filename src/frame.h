/* frame.h: one frame of a face at (w, h1, h2): rig, warp, mouth
 * interior, resampling to the output size, as clean stages. */
#ifndef AVANIM_FRAME_H
#define AVANIM_FRAME_H

#include "error.h"
#include "image.h"
#include "interior.h"
#include "mesh.h"
#include "resample.h"
#include "rig.h"
#include "warp.h"

/* How the frames look and how large they are. */
struct frame_opts {
	enum warp_outside outside;
	enum interior_kind interior;
	const char *interior_file;	/* INTERIOR_IMAGE: the picture */
	int width, height;		/* the output size; 0: the face's (or
					 * the crop's) */
	int crop[4];			/* the part of the face each frame
					 * shows: x, y, width, height in the
					 * face's pixels, inside its image;
					 * width 0: the whole face */
};

/*
 * A frame maker for one neutral image, mesh and rig (all borrowed: they
 * must outlive it). Each frame goes through the stages in order: the
 * rig deforms the mesh (xy), the warp makes the face's image (warped),
 * the interior is laid in the mouth opening, and the result is scaled
 * to the output size (out; the same image as warped when the size is
 * the face's).
 */
struct frame_maker {
	const struct image *img;
	const struct mesh *mesh;
	const struct rig *rig;
	struct warp warp;
	struct interior interior;
	struct resampler rs;
	int scaled;			/* the output size is not the face's
					 * (or the crop's) */
	int cropped;			/* o->crop was given */
	int crop[4];
	int width, height;		/* of the frames made */
	double *xy;			/* the deformed vertices */
	struct image warped;
	struct image part;		/* the crop, when cropped and scaled */
	struct image out;		/* when scaled or cropped */
};

/* The default interior for a rig: drawn when it names the inner-lip
 * contour, the neutral image's (source) otherwise. */
enum interior_kind frame_default_interior(const struct rig *r);

/* Set up for img, m, r (rig_check_mesh must have passed); name is for
 * messages. */
int frame_init(struct frame_maker *fm, const struct image *img,
    const struct mesh *m, const struct rig *r, const struct frame_opts *o,
    const char *name, struct averr *err);

/* The frame for the parameters p (w, h1, h2): owned by fm, valid until
 * the next call. */
const struct image *frame_make(struct frame_maker *fm, const double *p);

/* The same into out (owned by the caller, already of the output size
 * and the face's channels), for a writer that owns the buffers. */
void frame_make_into(struct frame_maker *fm, const double *p,
    struct image *out);

/* The deformed vertices of the last frame made (nverts x 2). */
const double *frame_vertices(const struct frame_maker *fm);

void frame_free(struct frame_maker *fm);

#endif
