/* frame.c: one frame of a face at (w, h1, h2): rig, warp, mouth
 * interior, resampling to the output size, as clean stages. */
#include "config.h"

#include "frame.h"

#include <stdlib.h>
#include <string.h>

enum interior_kind
frame_default_interior(const struct rig *r)
{
	return r->ninner >= 3 ? INTERIOR_DRAWN : INTERIOR_SOURCE;
}

/* Whether box (x, y, width, height) lies in a width x height image. */
static int
crop_inside(const int box[4], int width, int height)
{
	return box[0] >= 0 && box[1] >= 0 && box[2] >= 1 && box[3] >= 1 &&
	    box[2] <= width - box[0] && box[3] <= height - box[1];
}

int
frame_init(struct frame_maker *fm, const struct image *img,
    const struct mesh *m, const struct rig *r, const struct frame_opts *o,
    const char *name, struct averr *err)
{
	int cropped = o->crop[2] > 0;
	int cw = cropped ? o->crop[2] : img->width;
	int ch = cropped ? o->crop[3] : img->height;
	int w = o->width > 0 ? o->width : cw;
	int h = o->height > 0 ? o->height : ch;

	memset(fm, 0, sizeof *fm);
	if (cropped && !crop_inside(o->crop, img->width, img->height))
		return averr_set(err, "%s: the crop %d,%d,%d,%d is not inside "
		    "the %d x %d face", name, o->crop[0], o->crop[1],
		    o->crop[2], o->crop[3], img->width, img->height);
	fm->img = img;
	fm->mesh = m;
	fm->rig = r;
	fm->cropped = cropped;
	memcpy(fm->crop, o->crop, sizeof fm->crop);
	fm->width = w;
	fm->height = h;
	fm->scaled = w != cw || h != ch;
	fm->xy = malloc((size_t)m->nverts * 2 * sizeof *fm->xy);
	if (fm->xy == NULL)
		return averr_set(err, "out of memory for a mesh");
	memcpy(fm->xy, m->xy, (size_t)m->nverts * 2 * sizeof *fm->xy);
	if (warp_init(&fm->warp, img, m, o->outside, err) != 0)
		goto fail_xy;
	if (interior_init(&fm->interior, o->interior, o->interior_file, img,
	    m, r, name, err) != 0)
		goto fail_warp;
	if (image_init(&fm->warped, img->width, img->height, img->channels,
	    err) != 0)
		goto fail_interior;
	if ((fm->scaled && resample_init(&fm->rs, cw, ch, w, h,
	    img->channels, err) != 0) ||
	    (fm->scaled && cropped && image_init(&fm->part, cw, ch,
	    img->channels, err) != 0) ||
	    ((fm->scaled || cropped) && image_init(&fm->out, w, h,
	    img->channels, err) != 0)) {
		resample_free(&fm->rs);
		image_free(&fm->part);
		image_free(&fm->warped);
		goto fail_interior;
	}
	return 0;
fail_interior:
	interior_free(&fm->interior);
fail_warp:
	warp_free(&fm->warp);
fail_xy:
	free(fm->xy);
	fm->xy = NULL;
	return -1;
}

/* Copy the crop of the whole face into out (of the crop's size). */
static void
cut_crop(const struct frame_maker *fm, struct image *out)
{
	int c = fm->warped.channels;
	size_t row = (size_t)fm->crop[2] * (size_t)c;

	for (int y = 0; y < fm->crop[3]; y++)
		memcpy(out->px + (size_t)y * row, fm->warped.px +
		    ((size_t)(y + fm->crop[1]) * (size_t)fm->warped.width +
		    (size_t)fm->crop[0]) * (size_t)c, row);
}

void
frame_make_into(struct frame_maker *fm, const double *p, struct image *out)
{
	struct image *face = fm->scaled || fm->cropped ? &fm->warped : out;

	rig_deform(fm->rig, fm->mesh->xy, fm->mesh->nverts, p, fm->xy);
	warp_frame(&fm->warp, fm->xy, face);
	interior_draw(&fm->interior, fm->xy, p, face);
	if (fm->cropped && !fm->scaled) {
		cut_crop(fm, out);
		return;
	}
	if (fm->cropped) {
		cut_crop(fm, &fm->part);
		resample_run(&fm->rs, &fm->part, out);
	} else if (fm->scaled) {
		resample_run(&fm->rs, &fm->warped, out);
	}
}

const struct image *
frame_make(struct frame_maker *fm, const double *p)
{
	struct image *out = fm->scaled || fm->cropped ? &fm->out :
	    &fm->warped;

	frame_make_into(fm, p, out);
	return out;
}

const double *
frame_vertices(const struct frame_maker *fm)
{
	return fm->xy;
}

void
frame_free(struct frame_maker *fm)
{
	resample_free(&fm->rs);
	image_free(&fm->part);
	image_free(&fm->out);
	image_free(&fm->warped);
	interior_free(&fm->interior);
	warp_free(&fm->warp);
	free(fm->xy);
	fm->xy = NULL;
}
