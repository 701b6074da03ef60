/* look-opts.c: how frames look, the options render and animate share. */
#include "config.h"

#include "look-opts.h"

#include <errno.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "fileio.h"
#include "image.h"
#include "meshdraw.h"

void
look_args_init(struct look_args *a)
{
	memset(a, 0, sizeof *a);
	a->outside = WARP_OUTSIDE_SOURCE;
}

/* "WxH": each side 1 to IMAGE_MAX_SIDE pixels, IMAGE_MAX_PIXELS in
 * all. */
static int
parse_size(const char *arg, int *w, int *h, struct averr *err)
{
	char *end;
	long a, b;

	errno = 0;
	a = strtol(arg, &end, 10);
	if (end != arg && (*end == 'x' || *end == 'X')) {
		const char *p = end + 1;

		b = strtol(p, &end, 10);
		if (end != p && *end == '\0' && errno == 0 && a >= 1 &&
		    b >= 1 && a <= IMAGE_MAX_SIDE && b <= IMAGE_MAX_SIDE &&
		    (size_t)a * (size_t)b <= IMAGE_MAX_PIXELS) {
			*w = (int)a;
			*h = (int)b;
			return 0;
		}
	}
	return averr_set(err, "--size %s: takes WxH, each side 1 to %d pixels "
	    "and %zu pixels in all", arg, IMAGE_MAX_SIDE, IMAGE_MAX_PIXELS);
}

int
look_args_parse(struct look_args *a, int key, const char *arg,
    struct averr *err)
{
	switch (key) {
	case LOOK_OPT_OUTSIDE:
		if (strcmp(arg, "source") == 0)
			a->outside = WARP_OUTSIDE_SOURCE;
		else if (strcmp(arg, "black") == 0)
			a->outside = WARP_OUTSIDE_BLACK;
		else
			return averr_set(err, "--outside is source or black");
		return 0;
	case LOOK_OPT_INTERIOR:
		a->has_interior = 1;
		a->interior_file = NULL;
		if (interior_kind_parse(arg, &a->interior) != 0) {
			a->interior = INTERIOR_IMAGE;
			a->interior_file = arg;
		}
		return 0;
	case LOOK_OPT_SIZE:
		return parse_size(arg, &a->width, &a->height, err);
	case LOOK_OPT_ZOOM:
		if (optdef_parse_double("--zoom", arg, &a->zoom, err) != 0)
			return -1;
		if (a->zoom <= 0 || a->zoom > 64)
			return averr_set(err, "--zoom must be above 0 and at "
			    "most 64");
		return 0;
	case LOOK_OPT_CROP:
		if (meshdraw_parse_crop(arg, a->crop, &a->crop_mouth) != 0)
			return averr_set(err, "--crop takes mouth or X,Y,W,H "
			    "(whole pixels, W and H at least 1), not '%s'",
			    arg);
		if (a->crop_mouth)
			memset(a->crop, 0, sizeof a->crop);
		return 0;
	default:
		return 1;
	}
}

/* Grow side (*at, *len) by a pixel to an even length: at the far end
 * when the image (size pixels) leaves room, else at the near end; left
 * odd when the side is the whole image's odd one. */
static void
even_side(int *at, int *len, int size)
{
	if (*len % 2 == 0)
		return;
	if (*at + *len < size)
		(*len)++;
	else if (*at > 0) {
		(*at)--;
		(*len)++;
	}
}

/* The crop of face f under rig r into box (width 0: none). */
static int
look_crop(const struct look_args *a, const struct face *f,
    const struct rig *r, int box[4], struct averr *err)
{
	int iw = f->image.width, ih = f->image.height;

	memcpy(box, a->crop, 4 * sizeof *box);
	if (a->crop_mouth)
		meshdraw_mouth_box(&f->mesh, r, iw, ih, box);
	else if (box[2] == 0)
		return 0;
	if (box[0] < 0 || box[1] < 0 || box[2] < 1 || box[3] < 1 ||
	    box[2] > iw - box[0] || box[3] > ih - box[1])
		return averr_set(err, "face '%s': --crop %d,%d,%d,%d is not "
		    "inside its %d x %d image", f->name, box[0], box[1],
		    box[2], box[3], iw, ih);
	even_side(&box[0], &box[2], iw);
	even_side(&box[1], &box[3], ih);
	return 0;
}

int
look_option(void *dest, const struct optdef *o, const char *arg,
    struct averr *err)
{
	int rc = look_args_parse(dest, o->id, arg, err);

	if (rc > 0)
		return averr_set(err, "--%s is not a look option", o->name);
	return rc;
}

int
look_args_check(const struct look_args *a, struct averr *err)
{
	if (a->width > 0 && a->zoom > 0)
		return averr_set(err, "give --size or --zoom, not both");
	return 0;
}

int
look_frame_opts(const struct look_args *a, const struct face *f,
    const struct rig *r, struct frame_opts *look, struct averr *err)
{
	memset(look, 0, sizeof *look);
	look->outside = a->outside;
	look->interior = a->has_interior ? a->interior :
	    frame_default_interior(r);
	look->interior_file = a->interior_file;
	if (look_crop(a, f, r, look->crop, err) != 0)
		return -1;
	look->width = look->crop[2] > 0 ? look->crop[2] : f->image.width;
	look->height = look->crop[2] > 0 ? look->crop[3] : f->image.height;
	if (a->width > 0) {
		look->width = a->width;
		look->height = a->height;
	} else if (a->zoom > 0) {
		double w = round(look->width * a->zoom);
		double h = round(look->height * a->zoom);

		if (w < 1 || h < 1 || w > IMAGE_MAX_SIDE ||
		    h > IMAGE_MAX_SIDE || w * h > (double)IMAGE_MAX_PIXELS)
			return averr_set(err, "face '%s': --zoom %g makes %.0f "
			    "x %.0f frames (each side 1 to %d pixels, %zu "
			    "pixels in all)", f->name, a->zoom, w, h,
			    IMAGE_MAX_SIDE, IMAGE_MAX_PIXELS);
		look->width = (int)w;
		look->height = (int)h;
	}
	if (look->interior != INTERIOR_SOURCE && r->ninner < 3)
		return averr_set(err, "face '%s': its rig names no inner-lip "
		    "contour, so the mouth has no inside to draw (--interior "
		    "source)", f->name);
	if (look->interior == INTERIOR_IMAGE &&
	    file_check_regular(look->interior_file, err) != 0)
		return -1;
	return 0;
}
