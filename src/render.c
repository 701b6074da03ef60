/* render.c: a visual track made into frames: PNG files, Y4M or MP4. */
#include "config.h"

#include "render.h"
#include "fault.h"

#include <errno.h>
#include <pthread.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

#include "mp4.h"
#include "sheet.h"
#include "y4m.h"

static const char *const format_names[] = { "png", "y4m", "mp4" };

int
render_format_parse(const char *word, enum render_format *out)
{
	for (int k = 0; k < 3; k++)
		if (strcmp(word, format_names[k]) == 0) {
			*out = (enum render_format)k;
			return 0;
		}
	return -1;
}

const char *
render_format_name(enum render_format f)
{
	return format_names[f];
}

int
render_make_dir(const char *dir, struct averr *err)
{
	struct stat sb;

	if (stat(dir, &sb) == 0) {
		if (!S_ISDIR(sb.st_mode))
			return averr_set(err, "%s: exists and is not a folder",
			    dir);
		return 0;
	}
	if (mkdir(dir, 0777) != 0)
		return averr_set(err, "%s: cannot make the folder: %s", dir,
		    strerror(errno));
	return 0;
}

/* Where the frames go while they are made. */
struct sink {
	const struct render_opts *o;
	FILE *fp;			/* Y4M */
	struct y4m_writer y4m;
	struct mp4_writer mp4;
	char path[4096];
};

static int
sink_open(struct sink *s, const struct render_opts *o, const struct image *img,
    struct averr *err)
{
	static const char *const file[] = { "frame_%04zu.png", "video.y4m",
	    "video.mp4" };
	char name[64];

	memset(s, 0, sizeof *s);
	s->o = o;
	s->mp4.pid = -1;
	snprintf(name, sizeof name, "%s", file[o->format]);
	if (snprintf(s->path, sizeof s->path, "%s/%s", o->dir, name) >=
	    (int)sizeof s->path)
		return averr_set(err, "%s: path too long", o->dir);
	if (o->format == RENDER_Y4M) {
		s->fp = fopen(s->path, "wb");
		if (s->fp == NULL)
			return averr_set(err, "%s: %s", s->path,
			    strerror(errno));
		if (y4m_open(&s->y4m, s->fp, s->path, img->width, img->height,
		    img->channels, o->fps, err) != 0) {
			fclose(s->fp);
			return -1;
		}
	} else if (o->format == RENDER_MP4) {
		return mp4_open(&s->mp4, s->path, img->width, img->height,
		    img->channels, o->fps, o->audio, err);
	}
	return 0;
}

static int
sink_put(struct sink *s, size_t f, const struct image *frame,
    struct averr *err)
{
	char path[4096 + 32];

	switch (s->o->format) {
	case RENDER_PNG:
		snprintf(path, sizeof path, "%s/frame_%04zu.png", s->o->dir, f);
		return image_save_png(frame, path, RENDER_PNG_LEVEL, err);
	case RENDER_Y4M:
		return y4m_write_frame(&s->y4m, frame, err);
	case RENDER_MP4:
		if (mp4_write_frame(&s->mp4, frame, err) != 0) {
			/* ffmpeg stopped reading: its message says why. */
			struct averr why;

			if (mp4_close(&s->mp4, 0, &why) != 0)
				*err = why;
			unlink(s->path);
			return -1;
		}
		return 0;
	}
	return 0;
}

/* Finish (ok) or abandon the output; returns -1 when finishing fails. */
static int
sink_close(struct sink *s, int ok, struct averr *err)
{
	int rc = 0;

	if (s->o->format == RENDER_Y4M && s->fp != NULL) {
		y4m_close(&s->y4m);
		if (fclose(s->fp) != 0 && ok)
			rc = averr_set(err, "%s: %s", s->path, strerror(errno));
		s->fp = NULL;
		if (!ok || rc != 0)
			unlink(s->path);
	} else if (s->o->format == RENDER_MP4) {
		rc = mp4_close(&s->mp4, !ok, err);
	}
	return rc;
}

/*
 * Frames handed from the warp to a thread that writes them, through two
 * buffers: frame f + 1 is warped while frame f is written. Without a
 * thread (pthread_create failed, say under a memory limit) each frame is
 * written in place, the same bytes.
 */
struct relay {
	struct sink *sink;
	struct image slot[2];
	size_t index[2];	/* the frame number a full slot holds */
	int full[2];
	int closing;		/* no more frames will come */
	int failed;		/* the writer stopped: err says why */
	int threaded;
	struct averr err;
	pthread_t tid;
	pthread_mutex_t lock;
	pthread_cond_t cond;
};

static void *
relay_run(void *arg)
{
	struct relay *q = arg;

	pthread_mutex_lock(&q->lock);
	for (int k = 0;; k ^= 1) {
		struct averr err;
		int rc;

		while (!q->full[k] && !q->closing)
			pthread_cond_wait(&q->cond, &q->lock);
		if (!q->full[k])
			break;
		pthread_mutex_unlock(&q->lock);
		rc = sink_put(q->sink, q->index[k], &q->slot[k], &err);
		if (rc == 0)
			fault_point("render-frame");
		pthread_mutex_lock(&q->lock);
		q->full[k] = 0;
		pthread_cond_broadcast(&q->cond);
		if (rc != 0) {
			q->failed = 1;
			q->err = err;
			break;
		}
	}
	pthread_mutex_unlock(&q->lock);
	return NULL;
}

static int
relay_open(struct relay *q, struct sink *sink, const struct image *img,
    struct averr *err)
{
	memset(q, 0, sizeof *q);
	q->sink = sink;
	for (int k = 0; k < 2; k++)
		if (image_init(&q->slot[k], img->width, img->height,
		    img->channels, err) != 0) {
			image_free(&q->slot[0]);
			return -1;
		}
	pthread_mutex_init(&q->lock, NULL);
	pthread_cond_init(&q->cond, NULL);
	q->threaded = pthread_create(&q->tid, NULL, relay_run, q) == 0;
	return 0;
}

/* The buffer to warp frame f into, once the writer is done with it;
 * NULL when the writer has failed. */
static struct image *
relay_buffer(struct relay *q, size_t f)
{
	int k = (int)(f % 2), failed;

	if (!q->threaded)
		return &q->slot[0];
	pthread_mutex_lock(&q->lock);
	while (q->full[k] && !q->failed)
		pthread_cond_wait(&q->cond, &q->lock);
	failed = q->failed;
	pthread_mutex_unlock(&q->lock);
	return failed ? NULL : &q->slot[k];
}

/* Frame f is in its buffer: write it (or have it written). */
static int
relay_put(struct relay *q, size_t f, struct averr *err)
{
	int k = (int)(f % 2);

	if (!q->threaded) {
		if (sink_put(q->sink, f, &q->slot[0], err) != 0)
			return -1;
		fault_point("render-frame");
		return 0;
	}
	pthread_mutex_lock(&q->lock);
	q->index[k] = f;
	q->full[k] = 1;
	pthread_cond_broadcast(&q->cond);
	pthread_mutex_unlock(&q->lock);
	return 0;
}

/* Wait for the frames handed over to be written and stop the thread;
 * -1 with the writer's message when it failed. */
static int
relay_close(struct relay *q, struct averr *err)
{
	int failed = 0;

	if (q->threaded) {
		pthread_mutex_lock(&q->lock);
		q->closing = 1;
		pthread_cond_broadcast(&q->cond);
		pthread_mutex_unlock(&q->lock);
		pthread_join(q->tid, NULL);
		q->threaded = 0;
		failed = q->failed;
		if (failed && err != NULL)
			*err = q->err;
	}
	pthread_mutex_destroy(&q->lock);
	pthread_cond_destroy(&q->cond);
	image_free(&q->slot[0]);
	image_free(&q->slot[1]);
	return failed ? -1 : 0;
}

/* The sheet's neutral cell: the face at rest, warped as every frame is
 * (xy is room for the mesh's vertices). */
static int
put_neutral(struct sheet *sh, struct warp *w, const struct image *img,
    const struct mesh *m, const struct rig *r, double *xy,
    struct averr *err)
{
	struct image at_rest;

	if (image_init(&at_rest, img->width, img->height, img->channels,
	    err) != 0)
		return -1;
	rig_deform(r, m->xy, m->nverts, r->neutral, xy);
	warp_frame(w, xy, &at_rest);
	sheet_put(sh, sheet_cell(sh, SHEET_NEUTRAL), &at_rest);
	image_free(&at_rest);
	return 0;
}

int
render_track(const struct image *img, const struct mesh *m,
    const struct rig *r, const struct matrix *track,
    const struct render_opts *o, struct render_result *res,
    struct averr *err)
{
	struct warp w;
	struct sheet sh;
	struct sink sink;
	struct relay relay;
	double *xy = NULL;
	int rc = -1, opened = 0, relayed = 0;

	memset(res, 0, sizeof *res);
	memset(&sh, 0, sizeof sh);
	if (track->rows == 0 || track->cols != RIG_PARAMS)
		return averr_set(err, "the track has %zu frames of %zu values; "
		    "expected frames of %d (w, h1, h2)", track->rows,
		    track->cols, RIG_PARAMS);
	if (warp_init(&w, img, m, o->outside, err) != 0)
		return -1;
	xy = malloc((size_t)m->nverts * 2 * sizeof *xy);
	if (xy == NULL) {
		averr_set(err, "out of memory for a mesh");
		goto out;
	}
	if (render_make_dir(o->dir, err) != 0 ||
	    (o->sheet && sheet_init(&sh, track, o->segs, o->nsegs,
	    img->width, img->height, img->channels, err) != 0) ||
	    sink_open(&sink, o, img, err) != 0)
		goto out;
	opened = 1;
	if (relay_open(&relay, &sink, img, err) != 0)
		goto out;
	relayed = 1;
	if (o->sheet && put_neutral(&sh, &w, img, m, r, xy, err) != 0)
		goto out;
	for (size_t f = 0; f < track->rows; f++) {
		struct image *frame = relay_buffer(&relay, f);
		int cell;

		if (frame == NULL)
			break;	/* the writer failed: relay_close says why */
		rig_deform(r, m->xy, m->nverts, &MATRIX_AT(track, f, 0), xy);
		warp_frame(&w, xy, frame);
		if (o->sheet && (cell = sheet_cell(&sh, (int)f)) >= 0)
			sheet_put(&sh, cell, frame);
		if (relay_put(&relay, f, err) != 0) {
			opened = o->format != RENDER_MP4;
			goto out;
		}
		res->frames = f + 1;
		if (o->progress != NULL && o->progress(o->progress_ctx,
		    (double)(f + 1), (double)track->rows, "render") != 0) {
			averr_set(err, "cancelled after %zu of %zu frames",
			    f + 1, track->rows);
			goto out;
		}
	}
	relayed = 0;
	if (relay_close(&relay, err) != 0) {
		opened = o->format != RENDER_MP4;
		goto out;
	}
	opened = 0;
	if (sink_close(&sink, 1, err) != 0)
		goto out;
	snprintf(res->path, sizeof res->path, "%s", o->format == RENDER_PNG ?
	    o->dir : sink.path);
	if (o->sheet) {
		snprintf(res->sheet, sizeof res->sheet, "%s/sheet.png", o->dir);
		if (image_save_png(&sh.img, res->sheet, 6, err) != 0)
			goto out;
		res->sheet_cells = sh.ncells;
		memcpy(res->sheet_frame, sh.frame, sizeof sh.frame);
		memcpy(res->sheet_label, sh.label, sizeof sh.label);
	}
	rc = 0;
out:
	if (relayed)
		relay_close(&relay, NULL);
	if (opened)
		sink_close(&sink, 0, NULL);
	sheet_free(&sh);
	free(xy);
	warp_free(&w);
	return rc;
}
