/* export.c: a track made into frames, a video or mouth cues in an output
 * folder and recorded in the store as an export. */
#include "config.h"

#include "export.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "cues.h"
#include "outfile.h"

/*
 * A folder that holds output files (an earlier export's, or of no export
 * in this store) is refused, naming them, unless replace: then they are
 * removed (and the exports marked replaced when this one begins).
 */
static int
check_folder(struct store *st, struct outdir *out, int replace,
    struct averr *err)
{
	char what[128], first[OUTFILE_NAME_MAX + 1];
	int64_t id;
	int nexp, nfiles;

	nexp = store_export_in_folder(st, out->path, &id, what, sizeof what,
	    err);
	if (nexp < 0 || (nfiles = outdir_find_outputs(out, first, sizeof first,
	    err)) < 0)
		return -1;
	if (replace)
		return nfiles > 0 ? outdir_remove_outputs(out, err) : 0;
	if (nexp > 0 && nfiles > 0)
		return averr_set(err, "%s: holds the files of export-%lld (%s)"
		    "%s; use --replace to remove them, or another folder",
		    out->path, (long long)id, what, nexp > 1 ? " and others" :
		    "");
	if (nfiles > 0)
		return averr_set(err, "%s: holds output files of no export "
		    "(%s, %d in all); use --replace to remove them, or another "
		    "folder", out->path, first, nfiles);
	return 0;
}

/*
 * Bring the sound to frames / fps seconds: a sound more than one frame
 * longer or shorter is refused, or with fit trimmed or padded with
 * silence, said on stderr; then write it to a temporary WAV in dir
 * (tmp, size n).
 */
static int
sound_prepare(const struct app_render *r, size_t frames, const char *dir,
    char *tmp, size_t n, struct averr *err)
{
	struct audio_signal *s = r->sound;
	double want_s = (double)frames / r->fps;
	double have_s = (double)s->n / s->rate;
	size_t want = (size_t)llround(want_s * s->rate);
	int fd;

	if (fabs(have_s - want_s) > 1 / r->fps) {
		if (!r->fit_sound)
			return averr_set(err, "%s: %.2f s of sound for %zu frames "
			    "(%.2f s at %g fps), more than a frame apart; "
			    "--fit-audio trims or pads it", r->sound_what,
			    have_s, frames, want_s, r->fps);
		fprintf(stderr, "avanim: %s: %s: %.2f s of sound %s to %.2f s "
		    "(%zu frames at %g fps)\n", r->cmd, r->sound_what, have_s,
		    have_s > want_s ? "trimmed" : "padded with silence",
		    want_s, frames, r->fps);
	}
	if (want != s->n) {
		double *x = realloc(s->x, (want > 0 ? want : 1) * sizeof *x);

		if (x == NULL)
			return averr_set(err, "out of memory for the sound");
		for (size_t i = s->n; i < want; i++)
			x[i] = 0;
		s->x = x;
		s->n = want;
	}
	snprintf(tmp, n, "%s/.sound-XXXXXX", dir);
	fd = mkstemp(tmp);
	if (fd < 0) {
		tmp[0] = '\0';
		return averr_set(err, "%s: cannot write a temporary sound file "
		    "there", dir);
	}
	close(fd);
	return audio_save_wav(tmp, s, err);
}

enum export_step { EXPORT_BEGIN, EXPORT_FINISH, EXPORT_FORGET };

/* The store's part: begin (marking the exports whose files --replace
 * removed), then finish, or forget a render that failed and removed its
 * files; each in its own transaction. */
static int
export_step(struct store *st, struct export_record *e, enum export_step step,
    struct averr *err)
{
	int rc;

	if (store_begin(st, err) != 0)
		return -1;
	if (step == EXPORT_BEGIN)
		rc = store_export_begin(st, e, err) != 0 ||
		    store_export_mark_replaced(st, e->folder, e->id,
		    err) != 0 ? -1 : 0;
	else if (step == EXPORT_FINISH)
		rc = store_export_finish(st, e->id, e->frames, e->width,
		    e->height, e->fps, err);
	else
		rc = store_export_forget(st, e->id, err);
	if (rc != 0) {
		store_rollback(st);
		return -1;
	}
	return store_commit(st, err);
}

/* The mouth cues of the track, and with a sheet each shape on the face. */
static int
make_cues(const struct app_render *r, struct outdir *dir,
    struct render_result *res, struct averr *err)
{
	struct cues_export_opts co;

	memset(&co, 0, sizeof co);
	co.out = dir;
	co.format = r->cues;
	co.timing = r->cue_timing;
	co.fps = r->fps;
	co.scale = cues_face_scale(&r->face->mesh) / r->rig->scale;
	co.sound = r->cues_sound;
	co.sheet = r->sheet;
	co.img = &r->face->image;
	co.mesh = &r->face->mesh;
	co.rig = r->rig;
	co.look = &r->look;
	if (cues_export(r->track, &co, res->path, res->sheet, err) != 0)
		return -1;
	res->frames = r->track->rows;
	res->width = r->look.width;
	res->height = r->look.height;
	return 0;
}

/* The files: frames or a video, or the cues. */
static int
make_files(const struct app_render *r, struct outdir *dir, const char *sound,
    struct render_result *res, struct averr *err)
{
	struct render_opts o;

	memset(res, 0, sizeof *res);
	if (r->cues)
		return make_cues(r, dir, res, err);
	memset(&o, 0, sizeof o);
	o.format = r->format;
	o.dir = dir->path;
	o.out = dir;
	o.fps = r->fps;
	o.look = r->look;
	o.audio = sound[0] != '\0' ? sound : NULL;
	o.sheet = r->sheet;
	o.segs = r->segs;
	o.nsegs = r->nsegs;
	o.progress = r->progress;
	o.progress_ctx = r->progress_ctx;
	return render_track(&r->face->image, &r->face->mesh, r->rig, r->track,
	    &o, res, err);
}

int
app_render_export(struct store *st, const struct app_render *r,
    struct app_render_out *out, struct averr *err)
{
	struct export_record *e = &out->e;
	struct outdir dir;
	char sound[4096 + 32] = "";
	int rc = -1;

	memset(out, 0, sizeof *out);
	if (outdir_open(&dir, r->dir, err) != 0)
		return -1;
	if (check_folder(st, &dir, r->replace, err) != 0)
		goto out;
	if (!r->cues && r->format == RENDER_MP4 && r->sound != NULL &&
	    r->sound->n > 0 && sound_prepare(r, r->track->rows, dir.path,
	    sound, sizeof sound, err) != 0)
		goto out;
	snprintf(out->path, sizeof out->path, "%s%s%s", dir.path, r->cues ?
	    "/" : "", r->cues ? cue_format_file(r->cues) :
	    r->format == RENDER_PNG ? "" :
	    r->format == RENDER_Y4M ? "/video.y4m" : "/video.mp4");
	e->run_id = r->run_id;
	e->set_id = r->set_id;
	e->face_id = r->face->id;
	e->face_name = r->face->name;
	e->track = (char *)r->track_what;
	e->path = out->path;
	e->folder = dir.path;
	e->fps = r->fps;
	snprintf(e->format, sizeof e->format, "%s", r->cues ?
	    cue_format_name(r->cues) :
	    render_format_name(r->format));
	if (r->cues) {
		e->width = r->look.width;
		e->height = r->look.height;
	} else {
		render_coded_size(r->format, r->look.width, r->look.height,
		    &e->width, &e->height);
	}
	if (export_step(st, e, EXPORT_BEGIN, err) != 0)
		goto out;
	rc = make_files(r, &dir, sound, &out->res, err);
	e->frames = (int64_t)out->res.frames;
	if (rc == 0) {
		e->width = out->res.width;
		e->height = out->res.height;
		rc = export_step(st, e, EXPORT_FINISH, err);
	} else {
		struct averr ignored;

		outdir_undo(&dir);
		export_step(st, e, EXPORT_FORGET, &ignored);
	}
out:
	if (sound[0] != '\0')
		unlink(sound);
	e->folder = NULL;
	outdir_close(&dir);
	return rc;
}
