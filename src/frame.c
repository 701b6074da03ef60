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

int
frame_init(struct frame_maker *fm, const struct image *img,
    const struct mesh *m, const struct rig *r, const struct frame_opts *o,
    const char *name, struct averr *err)
{
	int w = o->width > 0 ? o->width : img->width;
	int h = o->height > 0 ? o->height : img->height;

	memset(fm, 0, sizeof *fm);
	fm->img = img;
	fm->mesh = m;
	fm->rig = r;
	fm->scaled = w != img->width || h != img->height;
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
	if (fm->scaled && (resample_init(&fm->rs, img->width, img->height, w,
	    h, img->channels, err) != 0 ||
	    image_init(&fm->out, w, h, img->channels, err) != 0)) {
		resample_free(&fm->rs);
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

void
frame_make_into(struct frame_maker *fm, const double *p, struct image *out)
{
	struct image *face = fm->scaled ? &fm->warped : out;

	rig_deform(fm->rig, fm->mesh->xy, fm->mesh->nverts, p, fm->xy);
	warp_frame(&fm->warp, fm->xy, face);
	interior_draw(&fm->interior, fm->xy, p, face);
	if (fm->scaled)
		resample_run(&fm->rs, &fm->warped, out);
}

const struct image *
frame_make(struct frame_maker *fm, const double *p)
{
	struct image *out = fm->scaled ? &fm->out : &fm->warped;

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
	image_free(&fm->out);
	image_free(&fm->warped);
	interior_free(&fm->interior);
	warp_free(&fm->warp);
	free(fm->xy);
	fm->xy = NULL;
}
