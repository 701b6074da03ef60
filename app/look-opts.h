/* look-opts.h: how frames look (--outside, --interior, --size, --zoom),
 * the options render and animate share. */
#ifndef AVANIM_APP_LOOK_OPTS_H
#define AVANIM_APP_LOOK_OPTS_H

#include "error.h"
#include "face.h"
#include "frame.h"
#include "optdef.h"
#include "rig.h"

/* Which look option a row of LOOK_OPTIONS is (its id). */
enum {
	LOOK_OPT_OUTSIDE = 1, LOOK_OPT_INTERIOR, LOOK_OPT_SIZE, LOOK_OPT_ZOOM,
	LOOK_OPT_CROP
};

/* The look options, declared once, for the option table of a command
 * whose request T holds a struct look_args as member M. */
#define LOOK_OPTIONS(T, M) \
	OPT_CALLBACK(0, "outside", "WHAT", T, M, look_option, \
	    LOOK_OPT_OUTSIDE, "pixels no triangle covers: source (the " \
	    "neutral image, default) or black"), \
	OPT_CALLBACK(0, "interior", "WHAT", T, M, look_option, \
	    LOOK_OPT_INTERIOR, "the open mouth's inside: drawn (a cavity " \
	    "with teeth, the default for rigs that name the inner-lip " \
	    "contour), black, source (the neutral image) or an image file"), \
	OPT_CALLBACK(0, "size", "WxH", T, M, look_option, LOOK_OPT_SIZE, \
	    "frames of W x H pixels (area when shrinking, bilinear when " \
	    "enlarging)"), \
	OPT_CALLBACK(0, "zoom", "N", T, M, look_option, LOOK_OPT_ZOOM, \
	    "frames N times the face's size"), \
	OPT_CALLBACK(0, "crop", "mouth|X,Y,W,H", T, M, look_option, \
	    LOOK_OPT_CROP, "frames of only that part of the face: the mouth " \
	    "with a margin, or the box given (0-based pixels of the face, " \
	    "before --zoom or --size); sides rounded up to even")

/* What the look options said. */
struct look_args {
	enum warp_outside outside;
	int has_interior;
	enum interior_kind interior;
	const char *interior_file;	/* INTERIOR_IMAGE */
	int width, height;		/* --size; 0 when not given */
	double zoom;			/* --zoom; 0 when not given */
	int crop_mouth;			/* --crop mouth */
	int crop[4];			/* --crop X,Y,W,H; W 0 when not
					 * given */
};

/* The defaults: the neutral image outside, the rig's interior, the
 * face's size. */
void look_args_init(struct look_args *a);

/*
 * Take option key with its value arg into a: 0 when taken, 1 when key is
 * not a look option, -1 with the reason in err (a usage error).
 */
int look_args_parse(struct look_args *a, int key, const char *arg,
    struct averr *err);

/* Whether the options go together (--size or --zoom); -1 with the reason
 * in err. */
int look_args_check(const struct look_args *a, struct averr *err);

/*
 * The frame options for face f under rig r: the interior the rig names
 * when not given, the crop (--crop mouth: the box around the neutral
 * mesh's mouth, meshdraw_mouth_box), its width and height rounded up to
 * even numbers of pixels where the image leaves room, the output size
 * from --size or --zoom (of the crop when there is one). Errors name the
 * face: a crop not inside its image, a zoom past the largest image, an
 * interior for a rig with no inner-lip contour, an interior image that
 * is not a file.
 */
int look_frame_opts(const struct look_args *a, const struct face *f,
    const struct rig *r, struct frame_opts *look, struct averr *err);

/* The parser of a LOOK_OPTIONS row: dest is the struct look_args. */
int look_option(void *dest, const struct optdef *o, const char *arg,
    struct averr *err);

#endif
