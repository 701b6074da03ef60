/* render-job.c: a run's track or a track file rendered on a stored face. */
#include "config.h"

#include "render-job.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "audio.h"
#include "csv.h"
#include "cues.h"
#include "face-load.h"
#include "featureset.h"
#include "matrix.h"
#include "rig.h"
#include "store.h"
#include "store-set.h"

/* What a render is made from. */
struct render_from {
	struct store *st;
	struct matrix track;
	struct featureset fs;		/* RUN --on SET: the set */
	struct face face;
	struct rig rig;
	struct audio_signal sound;	/* n 0: none */
	const char *sound_what;
	double kept_end;		/* cues: where the set's kept sound
					 * ends, s from its frame 0; 0: none */
	char *kept_name;		/* cues.json: its one file, or NULL */
	int64_t run_id;
};

/* Read the track file: frames x 3, every value finite. */
static int
load_track(const char *path, struct matrix *track, struct averr *err)
{
	return csv_load_track(path, track, err);
}

/*
 * Cues of a set without --audio: where the sound the set keeps ends, in
 * seconds from the set's first frame, as animate ends them (its files
 * one after the other, each but the last to the frames it made, the
 * last to its own end), into f->kept_end (0 when the set keeps none),
 * and the file's name as it was given when the set is the whole of one
 * file (f->kept_name, for cues.json).
 */
static int
kept_sound_end(struct render_from *f, struct averr *err)
{
	struct set_sound *s = NULL;
	struct audio_signal last = { 0, 0, NULL };
	int64_t before = 0;
	int n = 0, rc = -1;

	if (f->fs.sound_set == 0)
		return 0;
	if (store_set_sounds(f->st, f->fs.sound_set, &s, &n, err) != 0)
		return -1;
	if (n == 0) {
		rc = 0;
		goto out;
	}
	for (int k = 0; k + 1 < n; k++)
		before += s[k].frames;
	if (audio_decode(s[n - 1].data, s[n - 1].size, s[n - 1].name, &last,
	    err) != 0)
		goto out;
	if (last.rate > 0)
		f->kept_end = (double)(before - f->fs.sound_frame) / f->fs.fps +
		    (double)last.n / last.rate;
	if (n == 1 && f->fs.sound_frame == 0 &&
	    (f->kept_name = strdup(s[0].name)) == NULL) {
		averr_set(err, "out of memory");
		goto out;
	}
	rc = 0;
out:
	audio_signal_free(&last);
	store_set_sounds_free(s, n);
	return rc;
}

/*
 * The track q->run predicts for q->on, as "avanim predict" writes it
 * (without a run, q->on's own visual track: imported cues, a phonetic
 * set, recorded lips), and the set (its utterances label the contact sheet; its frame rate
 * and sound are the video's unless the request says otherwise).
 */
static int
run_track(const struct render_request *q, struct render_from *f,
    char *note, size_t size, struct averr *err)
{
	if (store_set_get(f->st, q->on, &f->fs, err) != 0 ||
	    app_run_track(f->st, q->run, &f->fs, &f->track, &f->run_id, note,
	    size, err) != 0)
		return -1;
	if (q->format == RENDER_MP4 && !q->no_audio && q->audio == NULL) {
		if (store_set_sound_signal(f->st, &f->fs, f->track.rows,
		    &f->sound, err) != 0)
			return -1;
		f->sound_what = "the set's sound";
	}
	if (q->cues != CUE_NONE && q->audio == NULL &&
	    kept_sound_end(f, err) != 0)
		return -1;
	if (q->has_fps && q->fps != f->fs.fps && q->format == RENDER_MP4 &&
	    !q->no_audio && (f->sound.n > 0 || q->audio != NULL))
		return averr_set(err, "--fps %g is not the %g fps of set '%s': "
		    "its sound would run out of step with the mouth; leave "
		    "--fps out, or give --no-audio", q->fps, f->fs.fps,
		    f->fs.name);
	return 0;
}

static void
render_from_free(struct render_from *f)
{
	free(f->kept_name);
	matrix_free(&f->track);
	featureset_free(&f->fs);
	rig_free(&f->rig);
	face_free(&f->face);
	audio_signal_free(&f->sound);
	store_close(f->st);
}

/* The request to app_render_export, from q and what f holds. */
static int
export_request(const struct render_request *q, struct render_from *f,
    struct render_made *made, struct app_render *r, struct averr *err)
{
	memset(r, 0, sizeof *r);
	if (look_frame_opts(&q->look, &f->face, &f->rig, &r->look, err) != 0)
		return -1;
	if (q->run != NULL)
		snprintf(made->track, sizeof made->track, "%s on %s", q->run,
		    q->on);
	else if (q->on != NULL)
		snprintf(made->track, sizeof made->track, "%s (its own track)",
		    q->on);
	else
		snprintf(made->track, sizeof made->track, "%s", q->track);
	r->cmd = "render";
	r->face = &f->face;
	r->rig = &f->rig;
	r->track = &f->track;
	r->format = q->format;
	r->cues = q->cues;
	r->cue_timing = q->cue_timing;
	/* Without --fps switch data counts at the 24 fps Moho and
	 * Papagayo-NG open it at; --fps is the track's rate, and the
	 * cues count in it (a set's below). */
	if (!q->has_fps && r->cue_timing.fps == 0)
		r->cue_timing.fps = cue_format_fps(q->cues);
	if (f->sound.n > 0 && f->sound.rate > 0)
		r->cue_timing.duration = (double)f->sound.n / f->sound.rate;
	/* a set's cues end where its kept sound does, as animate's */
	if (q->audio == NULL && f->kept_end > 0)
		r->cue_timing.duration = f->kept_end;
	r->dir = q->dir;
	r->to_file = q->to_file;
	r->replace = q->replace;
	r->sheet = q->sheet;
	r->fps = q->on != NULL && !q->has_fps ? f->fs.fps : q->fps;
	/* A set says its own rate: --fps is then the cues', as animate's
	 * is, and the track stays at the set's, in step with its sound. */
	if (q->on != NULL && q->has_fps && q->cues != CUE_NONE) {
		r->fps = f->fs.fps;
		r->cue_timing.fps = q->fps;
	}
	r->sound = &f->sound;
	r->sound_what = f->sound_what;
	r->fit_sound = q->fit_audio;
	r->cues_sound = q->audio != NULL ? q->audio : f->kept_name;
	r->segs = f->fs.segs;
	r->nsegs = f->fs.nsegs;
	r->run_id = f->run_id;
	r->set_id = f->fs.id;
	r->track_what = made->track;
	r->progress = q->progress;
	r->progress_ctx = q->progress_ctx;
	return 0;
}

int
app_render(const char *db_path, const struct render_request *q,
    struct render_made *made, struct averr *err)
{
	struct render_from f;
	struct app_render r;
	int rc = -1;

	memset(made, 0, sizeof *made);
	memset(&f, 0, sizeof f);
	featureset_init(&f.fs);
	face_init(&f.face);
	f.sound_what = q->audio;
	if ((q->audio != NULL && audio_load(q->audio, &f.sound, err) != 0) ||
	    (q->track != NULL && load_track(q->track, &f.track, err) != 0) ||
	    store_open(&f.st, db_path, STORE_OPEN_EXISTING, err) != 0 ||
	    (q->on != NULL && run_track(q, &f, made->note, sizeof made->note,
	    err) != 0) ||
	    app_face_load(f.st, q->face, q->scale, &f.face, &f.rig, err) != 0 ||
	    export_request(q, &f, made, &r, err) != 0)
		goto out;
	rc = app_render_export(f.st, &r, &made->out, err);
	snprintf(made->face, sizeof made->face, "%s", f.face.name);
	made->out.e.face_name = made->face;
	made->out.e.track = made->track;
	made->out.e.path = made->out.path;
out:
	render_from_free(&f);
	return rc;
}
