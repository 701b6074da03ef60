/* export.c: a track made into frames, a video or mouth cues in an output
 * folder and recorded in the store as an export. */
#include "config.h"

#include "export.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "cue-opts.h"
#include "cues.h"
#include "face-load.h"
#include "mp4.h"
#include "outfile.h"
#include "y4m.h"

/*
 * A folder that holds output files (an earlier export's, or of no export
 * in this store) is refused, naming them, unless replace: then they are
 * replaced once the new ones are whole (outdir_publish). One that is
 * the store or one of its files is refused either way.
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
		return 0;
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

/* A video file -o names that is there already is refused unless replace
 * (it is renamed over once the new one is whole); an export recorded
 * at it goes replaced then. */
static int
check_file(const struct app_render *r, const struct outdir *out,
    struct averr *err)
{
	if (out->file_exists && !r->replace)
		return averr_set(err, "%s: exists; --replace writes over it",
		    r->dir);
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
	/* named as the folder's temporary files, so that one a killed
	 * avanim left is removed by the next that opens the folder */
	snprintf(tmp, n, "%s/.avanim-tmp-%ld-sound-XXXXXX", dir,
	    (long)getpid());
	fd = mkstemp(tmp);
	if (fd < 0) {
		tmp[0] = '\0';
		return averr_set(err, "%s: cannot write a temporary sound file "
		    "there", dir);
	}
	close(fd);
	return audio_save_wav(tmp, s, NULL, err);
}

enum export_step { EXPORT_BEGIN, EXPORT_FORGET };

/* The store's part: begin, or forget a render that failed and removed
 * its files; each in its own transaction. */
static int
export_step(struct store *st, struct export_record *e, enum export_step step,
    struct averr *err)
{
	int rc;

	if (store_begin(st, err) != 0)
		return -1;
	if (step == EXPORT_BEGIN)
		rc = store_export_begin(st, e, err);
	else
		rc = store_export_forget(st, e->id, err);
	if (rc != 0) {
		store_rollback(st);
		return -1;
	}
	return store_commit(st, err);
}

/*
 * The files are whole: in one transaction the exports whose files these
 * replace are marked so, the request's own part is done (r->finishing),
 * the export is finished, and the files are put in place over the old
 * ones before the commit. The old ones wait under hidden names until the
 * commit is done (outdir_keep); a failure puts them back (outdir_undo,
 * the caller's).
 */
static int
export_finish(struct store *st, const struct app_render *r,
    struct export_record *e, struct outdir *dir, struct averr *err)
{
	if (store_begin(st, err) != 0)
		return -1;
	if (store_export_mark_replaced(st, e->folder, e->id, err) != 0 ||
	    (r->finishing != NULL && r->finishing(r->finishing_ctx, st, e,
	    err) != 0) ||
	    store_export_finish(st, e->id, e->frames, e->width, e->height,
	    e->fps, err) != 0 ||
	    outdir_publish(dir, r->replace, err) != 0) {
		store_rollback(st);
		return -1;
	}
	if (store_commit(st, err) != 0)
		return -1;
	outdir_keep(dir);
	return 0;
}

/* The mouth cues of the track, and with a sheet each shape on the face;
 * res->frames and *fps get the cues' own frames and rate (animate
 * --fps, a sound shorter than the track). */
static int
make_cues(const struct app_render *r, struct outdir *dir,
    struct render_result *res, double *fps, struct averr *err)
{
	struct cues_export_opts co;
	double scale, seconds;
	char *shapes;

	if (cues_face_scale(&r->face->mesh, &scale, err) != 0)
		return -1;
	memset(&co, 0, sizeof co);
	co.out = dir;
	co.format = r->cues;
	co.timing = r->cue_timing;
	co.fps = r->fps;
	co.scale = scale / r->rig->scale;
	co.to_face = r->rig->scale;
	co.sound = r->cues_sound;
	co.sheet = r->sheet;
	co.img = &r->face->image;
	co.mesh = &r->face->mesh;
	co.rig = r->rig;
	co.look = &r->look;
	co.warning = res->warning;
	if (cues_export(r->track, &co, res->path, res->sheet, err) != 0 ||
	    cues_frames(r->track, co.fps, co.scale, &co.timing, &shapes,
	    &res->frames, fps, &seconds, err) != 0)
		return -1;
	free(shapes);
	res->width = r->look.width;
	res->height = r->look.height;
	return 0;
}

/* The files: frames or a video, or the cues (their rate into *fps). */
static int
make_files(const struct app_render *r, struct outdir *dir, const char *sound,
    struct render_result *res, double *fps, struct averr *err)
{
	struct render_opts o;

	memset(res, 0, sizeof *res);
	if (r->cues)
		return make_cues(r, dir, res, fps, err);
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
app_export_verify(const struct export_record *e, struct averr *err)
{
	if (strcmp(e->status, "done") != 0 || e->path == NULL)
		return 0;
	if (access(e->path, F_OK) != 0)
		return averr_set(err, "its files are gone (moved or deleted "
		    "since)");
	if (strcmp(e->format, "mp4") == 0)
		return mp4_verify(e->path, NULL, err);
	return 0;
}

/* What can be refused before anything is touched. */
static int
check_request(const struct app_render *r, struct averr *err)
{
	if (y4m_rate_check(r->fps, err) != 0)
		return averr_prefix(err, "--fps");
	return cue_output_check(r->dir, r->to_file, r->cues != CUE_NONE,
	    r->sheet, r->format, err);
}

int
app_render_export(struct store *st, const struct app_render *r,
    struct app_render_out *out, struct averr *err)
{
	struct export_record *e = &out->e;
	struct outguard guard;
	struct outdir dir;
	char sound[4096 + 64] = "";
	const char *sep;
	int rc = -1, begun = 0;

	memset(out, 0, sizeof *out);
	if (check_request(r, err) != 0 ||
	    app_face_bad_frames(r->face, r->rig, r->track, &out->bad,
	    &out->nbad, err) != 0)
		return -1;
	if (store_output_guard(st, &guard, err) != 0 ||
	    (r->to_file ? outdir_open_file(&dir, r->dir, &guard, err) :
	    outdir_open(&dir, r->dir, &guard, err)) != 0)
		return -1;
	if (r->to_file ? check_file(r, &dir, err) != 0 :
	    check_folder(st, &dir, r->replace, err) != 0)
		goto out;
	if (!r->cues && r->format == RENDER_MP4 && r->sound != NULL &&
	    r->sound->n > 0 && sound_prepare(r, r->track->rows, dir.path,
	    sound, sizeof sound, err) != 0)
		goto out;
	sep = strcmp(dir.path, "/") == 0 ? "" : "/";
	if (r->to_file)
		snprintf(out->path, sizeof out->path, "%s%s%s", dir.path, sep,
		    dir.file);
	else
		snprintf(out->path, sizeof out->path, "%s%s%s", dir.path,
		    r->cues ? "/" : "", r->cues ? cue_format_file(r->cues) :
		    r->format == RENDER_PNG ? "" :
		    r->format == RENDER_Y4M ? "/video.y4m" : "/video.mp4");
	e->run_id = r->run_id;
	e->set_id = r->set_id;
	e->face_id = r->face->id;
	e->face_name = r->face->name;
	e->track = (char *)r->track_what;
	e->path = out->path;
	/* a file is its own folder: an earlier export of it is the one
	 * replaced, not the others beside it */
	e->folder = r->to_file ? out->path : dir.path;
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
	begun = 1;
	if (make_files(r, &dir, sound, &out->res, &e->fps, err) != 0)
		goto out;
	e->frames = (int64_t)out->res.frames;
	e->width = out->res.width;
	e->height = out->res.height;
	rc = export_finish(st, r, e, &dir, err);
out:
	if (sound[0] != '\0')
		unlink(sound);
	if (rc != 0) {
		struct averr ignored;

		/* the new files go, the old ones are back under their
		 * names; and the folder, when it was made here */
		outdir_undo(&dir);
		if (begun)
			export_step(st, e, EXPORT_FORGET, &ignored);
	}
	e->folder = NULL;
	outdir_close(&dir);
	return rc;
}
