/* render.c: a visual track made into frames: PNG files, Y4M or MP4. */
#include "config.h"

#include "render.h"
#include "fault.h"

#include <errno.h>
#include <pthread.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <strings.h>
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
render_output_file(const char *path, enum render_format *format)
{
	size_t n = strlen(path);
	struct stat sb;

	if (n < 5 || path[n - 5] == '/')
		return 0;
	if (strcasecmp(path + n - 4, ".mp4") == 0)
		*format = RENDER_MP4;
	else if (strcasecmp(path + n - 4, ".y4m") == 0)
		*format = RENDER_Y4M;
	else
		return 0;
	/* a folder of that name keeps its meaning */
	return stat(path, &sb) != 0 || !S_ISDIR(sb.st_mode);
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

void
render_coded_size(enum render_format f, int width, int height, int *cw,
    int *ch)
{
	*cw = width;
	*ch = height;
	if (f == RENDER_MP4)
		mp4_coded_size(width, height, cw, ch);
}

/* Where the frames go while they are made: every file under a temporary
 * name in the output folder, renamed into place when whole. */
struct sink {
	const struct render_opts *o;
	struct outdir *out;
	struct outfile file;		/* the video being written */
	int file_open;
	struct y4m_writer y4m;
	struct mp4_writer mp4;
	char path[4096 + OUTFILE_NAME_MAX + 2];	/* the video's path */
};

static int
sink_open(struct sink *s, const struct render_opts *o, struct outdir *out,
    int width, int height, int channels, struct averr *err)
{
	static const char *const file[] = { "frame_%04zu.png", "video.y4m",
	    "video.mp4" };
	/* an output that is one file: the video is it */
	const char *name = out->file[0] != '\0' ? out->file : file[o->format];

	memset(s, 0, sizeof *s);
	s->o = o;
	s->out = out;
	s->mp4.pid = -1;
	snprintf(s->path, sizeof s->path, "%s%s%s", out->path,
	    strcmp(out->path, "/") == 0 ? "" : "/", name);
	if (o->format == RENDER_PNG)
		return 0;
	if (outdir_file(out, name, &s->file, err) != 0)
		return -1;
	s->file_open = 1;
	if (o->format == RENDER_Y4M)
		return y4m_open(&s->y4m, s->file.fp, s->path, width,
		    height, channels, o->fps, err);
	/* ffmpeg writes the temporary file itself. */
	fclose(s->file.fp);
	s->file.fp = NULL;
	if (mp4_open(&s->mp4, s->file.tmp_path, width, height, channels,
	    o->fps, o->audio, err) != 0)
		return -1;
	snprintf(s->mp4.shown, sizeof s->mp4.shown, "%s", s->path);
	return 0;
}

static int
sink_put(struct sink *s, size_t f, const struct image *frame,
    struct averr *err)
{
	char name[64];

	switch (s->o->format) {
	case RENDER_PNG:
		snprintf(name, sizeof name, "frame_%04zu.png", f);
		return image_put_png(s->out, name, frame, RENDER_PNG_LEVEL, err);
	case RENDER_Y4M:
		return y4m_write_frame(&s->y4m, frame, err);
	case RENDER_MP4:
		if (mp4_write_frame(&s->mp4, frame, err) != 0) {
			/* ffmpeg stopped reading: its message says why. */
			struct averr why;

			if (mp4_close(&s->mp4, 0, &why) != 0)
				*err = why;
			outfile_abandon(&s->file);
			s->file_open = 0;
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

	if (!s->file_open)
		return 0;
	s->file_open = 0;
	if (s->o->format == RENDER_Y4M) {
		y4m_close(&s->y4m);
		if (ok)
			return outdir_commit(s->out, &s->file, err);
	} else if (s->o->format == RENDER_MP4) {
		rc = mp4_close(&s->mp4, !ok, err);
		if (ok && rc == 0)
			return outdir_commit_written(s->out, &s->file, err);
	}
	outfile_abandon(&s->file);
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

/* The sheet's neutral cell: the face at rest, made as every frame is. */
static void
put_neutral(struct sheet *sh, struct frame_maker *fm, const struct rig *r)
{
	sheet_put(sh, sheet_cell(sh, SHEET_NEUTRAL), frame_make(fm,
	    r->neutral));
}

int
render_track(const struct image *img, const struct mesh *m,
    const struct rig *r, const struct matrix *track,
    const struct render_opts *o, struct render_result *res,
    struct averr *err)
{
	struct frame_maker fm;
	struct sheet sh;
	struct sink sink;
	struct outdir own, *out = o->out;
	struct relay relay;
	int rc = -1, opened = 0, relayed = 0, w, h;

	memset(res, 0, sizeof *res);
	memset(&sh, 0, sizeof sh);
	if (track->rows == 0 || track->cols != RIG_PARAMS)
		return averr_set(err, "the track has %zu frames of %zu values; "
		    "expected frames of %d (w, h1, h2)", track->rows,
		    track->cols, RIG_PARAMS);
	if (frame_init(&fm, img, m, r, &o->look, o->dir, err) != 0)
		return -1;
	snprintf(res->warning, sizeof res->warning, "%s", fm.interior.warning);
	w = fm.width;
	h = fm.height;
	if (out == NULL) {
		if (outdir_open(&own, o->dir, o->guard, err) != 0)
			goto out;
		out = &own;
	}
	if ((o->sheet && sheet_init(&sh, track, o->segs, o->nsegs, w, h,
	    img->channels, err) != 0))
		goto out;
	opened = 1;
	if (sink_open(&sink, o, out, w, h, img->channels, err) != 0)
		goto out;
	render_coded_size(o->format, w, h, &res->width, &res->height);
	if (relay_open(&relay, &sink, fm.scaled || fm.cropped ?
	    &fm.out : img, err) != 0)
		goto out;
	relayed = 1;
	if (o->sheet)
		put_neutral(&sh, &fm, r);
	for (size_t f = 0; f < track->rows; f++) {
		struct image *frame = relay_buffer(&relay, f);
		int cell;

		if (frame == NULL)
			break;	/* the writer failed: relay_close says why */
		frame_make_into(&fm, &MATRIX_AT(track, f, 0), frame);
		if (o->sheet && (cell = sheet_cell(&sh, (int)f)) >= 0)
			sheet_put(&sh, cell, frame);
		if (relay_put(&relay, f, err) != 0)
			goto out;
		res->frames = f + 1;
		if (o->progress != NULL && o->progress(o->progress_ctx,
		    (double)(f + 1), (double)track->rows, "render") != 0) {
			averr_set(err, "cancelled after %zu of %zu frames",
			    f + 1, track->rows);
			goto out;
		}
	}
	relayed = 0;
	if (relay_close(&relay, err) != 0)
		goto out;
	opened = 0;
	if (sink_close(&sink, 1, err) != 0)
		goto out;
	if (snprintf(res->path, sizeof res->path, "%s", o->format ==
	    RENDER_PNG ? out->path : sink.path) >= (int)sizeof res->path) {
		averr_set(err, "%s: path too long", out->path);
		goto out;
	}
	if (o->sheet) {
		if (snprintf(res->sheet, sizeof res->sheet, "%s/sheet.png",
		    out->path) >= (int)sizeof res->sheet) {
			averr_set(err, "%s: path too long", out->path);
			goto out;
		}
		if (image_put_png(out, "sheet.png", &sh.img, 6, err) != 0)
			goto out;
		res->sheet_cells = sh.ncells;
		memcpy(res->sheet_frame, sh.frame, sizeof sh.frame);
		memcpy(res->sheet_label, sh.label, sizeof sh.label);
	}
	/* a folder of its own (the demo's): an earlier render's files in
	 * it are replaced, and go at once, there being no commit to wait
	 * for */
	if (out == &own) {
		if (outdir_publish(&own, 1, err) != 0)
			goto out;
		outdir_keep(&own);
	}
	rc = 0;
out:
	if (relayed)
		relay_close(&relay, NULL);
	if (opened)
		sink_close(&sink, 0, NULL);
	if (rc != 0 && out != NULL) {
		size_t n = outdir_undo(out);

		if (n > 0) {
			char what[64];

			snprintf(what, sizeof what, "; the %zu file%s it wrote "
			    "were removed", n, n == 1 ? "" : "s");
			if (strlen(err->msg) + strlen(what) < sizeof err->msg)
				strcat(err->msg, what);
		}
	}
	if (out == &own)
		outdir_close(&own);
	sheet_free(&sh);
	frame_free(&fm);
	return rc;
}
