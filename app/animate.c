/* animate.c: sound files straight to a video or mouth cues, recorded in the store. */
#include "config.h"

#include "animate.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "audio.h"
#include "cues.h"
#include "export.h"
#include "face.h"
#include "face-load.h"
#include "featureset.h"
#include "import.h"
#include "look-opts.h"
#include "model.h"
#include "predict.h"
#include "rig.h"
#include "run.h"
#include "store.h"
#include "store-export.h"
#include "store-run.h"
#include "store-set.h"
#include "synceval.h"

/* The sound, its features and what is made from them. */
struct animate_job {
	struct featureset fs;
	struct matrix track;
	struct face face;
	struct rig rig;
	struct store *st;
	int64_t run_id;
	struct audio_signal sound;	/* the video's, or n 0 */
	double seconds;			/* the files' length (cue_duration) */
	struct set_sound *sounds;	/* the files' bytes, for --name */
	int nsounds;
	const struct animate_opts *o;
};

/* The newest finished run trained on a set with a phonetic track, or
 * "" when there is none. */
static int
default_run(struct store *st, char *out, size_t size, struct averr *err)
{
	struct run_info *runs;
	struct set_summary *sets;
	size_t nr, ns;

	out[0] = '\0';
	if (store_run_list(st, &runs, &nr, err) != 0)
		return -1;
	if (store_set_list(st, &sets, &ns, err) != 0) {
		store_run_list_free(runs, nr);
		return -1;
	}
	for (size_t k = nr; k-- > 0 && out[0] == '\0';) {
		if (strcmp(runs[k].status, "done") != 0 ||
		    runs[k].train_set == NULL || !runs[k].has_weights)
			continue;
		for (size_t s = 0; s < ns; s++)
			if (strcmp(sets[s].name, runs[k].train_set) == 0 &&
			    sets[s].track_kind != NULL &&
			    strcmp(sets[s].track_kind, "phonetic") == 0)
				snprintf(out, size, "%s", runs[k].name);
	}
	store_set_summaries_free(sets, ns);
	store_run_list_free(runs, nr);
	return 0;
}

/*
 * The files' sounds one[0..n) (as the import decoded them, which this
 * takes and frees) one after the other, each to its whole frames at
 * fps, in out, at the highest of their rates (the others resampled to
 * it, as a set's sound is joined from its files). A file at that rate
 * is copied, not resampled, and the first one's samples become out's.
 */
static int
joined_sound(struct audio_signal *one, int n, double fps,
    struct audio_signal *out, struct averr *err)
{
	size_t at = 0;
	double rate = 0;
	int rc = 0, k;

	memset(out, 0, sizeof *out);
	for (k = 0; k < n; k++)
		if (one[k].rate > rate)
			rate = one[k].rate;
	for (k = 0; k < n && rc == 0; k++) {
		struct audio_signal r = { 0, 0, NULL };
		const struct audio_signal *from = &one[k];
		size_t len;
		double *x;

		/* the file's whole frames, counted at its own rate as its
		 * features are, in samples at the joined rate */
		len = (size_t)((double)audio_frame_count(one[k].n,
		    one[k].rate, fps) * rate / fps + 0.5);
		if (one[k].rate != rate) {
			if ((rc = audio_resample(&one[k], rate, &r, err)) != 0)
				break;
			from = &r;
		}
		if (out->x == NULL && from == &one[k]) {
			/* its own samples, cut or padded to its frames */
			x = realloc(one[k].x, (len > 0 ? len : 1) * sizeof *x);
			if (x != NULL) {
				one[k].x = NULL;
				if (len > one[k].n)
					memset(x + one[k].n, 0, (len -
					    one[k].n) * sizeof *x);
			}
		} else {
			x = realloc(out->x, (at + len > 0 ? at + len : 1) *
			    sizeof *x);
			if (x != NULL) {
				memset(x + at, 0, len * sizeof *x);
				memcpy(x + at, from->x, (from->n < len ?
				    from->n : len) * sizeof *x);
			}
		}
		if (x == NULL) {
			rc = averr_set(err, "out of memory for the sound");
		} else {
			out->x = x;
			out->rate = rate;
			at += len;
			out->n = at;
		}
		audio_signal_free(&r);
		audio_signal_free(&one[k]);
	}
	for (; k < n; k++)
		audio_signal_free(&one[k]);
	if (rc != 0)
		audio_signal_free(out);
	return rc;
}

/* The length in seconds of the files' sounds one[0..n) one after the
 * other, as the track frames them: each but the last to its whole
 * frames at fps, the last to its own end, where its cues end. The
 * seconds of sound animate reports, whatever it makes (a video's sound,
 * padded to whole frames, is not what the user gave). */
static double
cue_duration(const struct audio_signal *one, int n, double fps)
{
	double seconds = 0;

	for (int k = 0; k < n; k++)
		seconds += k + 1 < n ?
		    (double)audio_frame_count(one[k].n, one[k].rate, fps) /
		    fps : (double)one[k].n / one[k].rate;
	return seconds;
}

/* The set made from the sound as import wav makes it with its defaults,
 * with the phonetic track as its derived visual track when phonetic;
 * from the same decoded files, j->seconds and (for a video) j->sound. */
static int
sound_set(const struct animate_opts *o, struct animate_job *j, int phonetic,
    struct averr *err)
{
	struct import_opts io;
	struct audio_signal *sig;
	int rc = 0;

	import_opts_default(&io);
	io.name = o->set_name ? o->set_name : "animate";
	io.cmd = "animate";
	io.nfiles = o->nfiles;
	io.files = (char **)o->files;
	if (o->raw != NULL) {
		io.has_raw = 1;
		io.raw = *o->raw;
	}
	/* a stop is heard while the features are made, as while the
	 * recogniser listens and while frames are drawn */
	io.progress = o->progress;
	io.progress_ctx = o->progress_ctx;
	if (phonetic) {
		io.track = ANIMATE_PHONETIC;
		io.text = o->text;
		io.text_file = o->text_file;
		io.ps_model = o->ps_model;
		io.lang = o->lang;
		io.align = o->align;
	}
	if (phonetic && o->progress != NULL)
		o->progress(o->progress_ctx, 0, 1, "phones");
	if (import_wav_set_signals(&io, &j->fs, o->set_name != NULL ?
	    &j->sounds : NULL, &sig, err) != 0)
		return -1;
	/* the files are read once: their length, and a video's sound,
	 * come from what the import decoded */
	j->seconds = cue_duration(sig, o->nfiles, j->fs.fps);
	if (!o->cues && o->format == RENDER_MP4)
		rc = joined_sound(sig, o->nfiles, j->fs.fps, &j->sound, err);
	else
		for (int k = 0; k < o->nfiles; k++)
			audio_signal_free(&sig[k]);
	free(sig);
	return rc;
}

/* The face named, or the demo's drawn mouth, with its rig and scale. */
static int
load_face(const struct animate_opts *o, struct animate_job *j,
    struct averr *err)
{
	return app_face_load(j->st, o->face, o->scale, &j->face, &j->rig,
	    err);
}

/* Refuse, before anything is made, a set that could not be kept: a name
 * taken without --replace, or features that do not hold together. */
static int
check_the_set(const struct animate_opts *o, struct animate_job *j,
    struct averr *err)
{
	int exists = store_set_exists(j->st, o->set_name, err);

	if (exists < 0)
		return -1;
	if (exists && !o->replace)
		return averr_set(err, "a set named '%s' exists already; choose "
		    "another name or use --replace", o->set_name);
	return featureset_validate(&j->fs, j->fs.source, err);
}

/* In the transaction that finishes the export: keep the set and its
 * sound (replacing one so named with --replace) and name it as the
 * export's source, so that a render that fails keeps neither. */
static int
store_the_set(void *ctx, struct store *st, struct export_record *e,
    struct averr *err)
{
	struct animate_job *j = ctx;

	if (store_set_put(st, &j->fs, j->o->replace, err) != 0 ||
	    store_set_put_sounds(st, j->fs.id, j->sounds, j->o->nfiles,
	    err) != 0)
		return -1;
	e->set_id = j->fs.id;
	return store_export_set_source(st, e->id, j->fs.id, err);
}

static void
job_free(struct animate_job *j)
{
	featureset_free(&j->fs);
	matrix_free(&j->track);
	face_free(&j->face);
	rig_free(&j->rig);
	audio_signal_free(&j->sound);
	import_sounds_free(j->sounds, j->nsounds);
	store_close(j->st);
}

/* Whether a score is no better than chance: under the 95th percentile
 * of its null. */
static int
at_null(const struct sync_eval *e)
{
	return sync_score_at_null(&e->r.overall);
}

/* Append to res->why. */
static void
why_add(struct animate_result *res, const char *sep, const char *name,
    const struct sync_eval *e)
{
	size_t used = strlen(res->why);

	snprintf(res->why + used, sizeof res->why - used, "%s%.200s %.3f, "
	    "%.1f%s", sep, name, e->r.overall.coherence, e->r.overall.z,
	    at_null(e) ? " (at its null)" : "");
}

/* Whether a is the better pick than b (sync_score_better: in time with
 * the take over at its null, then the coherence). */
static int
auto_better(const struct sync_eval *a, const struct sync_eval *b)
{
	return sync_score_better(&a->r.overall, &b->r.overall);
}

/* The runner-up of --model auto: the track that scored best of those
 * that could be taken but were not. */
struct runner_up {
	struct matrix track;
	char name[256];		/* as animate_result's model */
	double coherence;
	int have;
};

/* Offer t (named name, scored e) as the runner-up; it is kept (and t
 * taken over) when it scores above the one held, freed otherwise. */
static void
runner_up_offer(struct runner_up *ru, struct matrix *t, const char *name,
    const struct sync_eval *e)
{
	if (ru->have && !(e->r.overall.coherence > ru->coherence)) {
		matrix_free(t);
		return;
	}
	if (ru->have)
		matrix_free(&ru->track);
	ru->track = *t;
	memset(t, 0, sizeof *t);
	snprintf(ru->name, sizeof ru->name, "%s", name);
	ru->coherence = e->r.overall.coherence;
	ru->have = 1;
}

/* Append to res->why how the pick stands against the runner-up: the
 * difference and its interval (sync_eval_diff). Fails only when that
 * cannot be computed (out of memory). */
static int
why_margin(struct animate_result *res, const struct featureset *fs,
    const struct matrix *picked, const struct runner_up *ru,
    struct averr *err)
{
	struct sync_diff d;
	size_t used = strlen(res->why);

	if (!ru->have)
		return 0;
	if (sync_eval_diff(fs, picked, &ru->track, &d, err) != 0)
		return -1;
	if (!isfinite(d.lo))
		snprintf(res->why + used, sizeof res->why - used, ", %+.3f over "
		    "%.100s (%zu segments: too few for an interval)", d.diff,
		    ru->name, d.units);
	else
		snprintf(res->why + used, sizeof res->why - used, ", %+.3f over "
		    "%.100s (95%% interval %+.3f to %+.3f over %zu segments: "
		    "%s)", d.diff, ru->name, d.lo, d.hi, d.units,
		    sync_diff_apart(&d) ? "apart" : "not told apart");
	return 0;
}

/* res->track of the track res->model names on the take o gives. */
static void
track_text(const struct animate_opts *o, struct animate_result *res)
{
	if (strcmp(res->model, ANIMATE_PHONETIC) == 0)
		snprintf(res->track, sizeof res->track, "phonetic track of "
		    "%s%s", o->files[0], o->nfiles > 1 ? " and the rest" : "");
	else
		snprintf(res->track, sizeof res->track, "%s on %s%s",
		    res->model, o->files[0], o->nfiles > 1 ? " and the rest" :
		    "");
}

/* --model auto: the phonetic track of the take, then each finished run
 * whose front end is the sound's, scored by its sync with the take's
 * own sound; the best is kept, and res->why says what each scored and
 * how far the pick is ahead of the runner-up. A run must score above
 * the 95th percentile of its null to be taken. A take with no speech,
 * too short to score, or silent keeps the phonetic track and says so;
 * any other
 * failure (a run that cannot be read, out of memory) is an error. */
static int
auto_track(const struct animate_opts *o, struct animate_job *j,
    struct animate_result *res, struct averr *err)
{
	struct sync_eval best, e;
	struct run_info *runs = NULL;
	struct runner_up ru;
	struct sync_opts so;
	struct averr why;
	size_t nr = 0;

	memset(&ru, 0, sizeof ru);
	if (sound_set(o, j, 1, err) != 0 ||
	    matrix_copy(&j->track, &j->fs.visual, err) != 0)
		return -1;
	snprintf(res->model, sizeof res->model, "%s", ANIMATE_PHONETIC);
	track_text(o, res);
	sync_opts_default(&so, j->fs.fps);
	if (featureset_speech_frames(&j->fs) == 0) {
		/* room tone, silence: nothing a score could tell apart */
		snprintf(res->why, sizeof res->why, "auto: phonetic, the "
		    "mouth at rest, as the take has no speech to score (no "
		    "frame above the silence floor)");
		return 0;
	}
	if (j->fs.audio.rows < sync_min_frames(&so)) {
		snprintf(res->why, sizeof res->why, "auto: phonetic, as the "
		    "take is too short to score (%.2f s; %.2f s needed)",
		    (double)j->fs.audio.rows / j->fs.fps,
		    (double)sync_min_frames(&so) / j->fs.fps);
		return 0;
	}
	switch (sync_eval_silent(&j->fs, err)) {
	case 1:
		snprintf(res->why, sizeof res->why, "auto: phonetic, as the "
		    "take is silent (nothing moves in time with it)");
		return 0;
	case 0:
		break;
	default:
		return -1;
	}
	/* past that, a failure (out of memory) would change the pick
	 * unseen: it is one */
	if (sync_eval_track(&j->fs, &j->fs.visual, "phonetic", 0, &best,
	    err) != 0)
		return -1;
	snprintf(res->why, sizeof res->why, "auto: by sync with the take "
	    "(coherence, z): ");
	why_add(res, "", ANIMATE_PHONETIC, &best);
	if (j->st != NULL && store_run_list(j->st, &runs, &nr, err) != 0)
		goto fail;
	for (size_t k = 0; k < nr; k++) {
		struct matrix t;
		struct model m;

		if (strcmp(runs[k].status, "done") != 0 || !runs[k].has_weights)
			continue;
		model_init(&m);
		memset(&t, 0, sizeof t);
		if (store_run_model(j->st, runs[k].name, &m, err) != 0)
			goto fail_runs;
		/* a run of another front end cannot hear this sound; any
		 * other failure would change the pick unseen, so it is one */
		if (predict_accepts(&m, &j->fs, &why) != 1) {
			model_free(&m);
			continue;
		}
		if (predict_track(&m, &j->fs, &t, err) != 0 ||
		    sync_eval_track(&j->fs, &t, runs[k].name, 0, &e,
		    err) != 0) {
			model_free(&m);
			matrix_free(&t);
			goto fail_runs;
		}
		model_free(&m);
		why_add(res, "; ", runs[k].name, &e);
		/* a run in no better sync than chance is not taken over the
		 * phonetic track, whatever its coherence */
		if (!at_null(&e) && auto_better(&e, &best)) {
			runner_up_offer(&ru, &j->track, res->model, &best);
			sync_eval_free(&best);
			best = e;
			j->track = t;
			j->run_id = runs[k].id;
			snprintf(res->model, sizeof res->model, "%s",
			    runs[k].name);
		} else {
			/* a run at its null could not have been taken */
			if (!at_null(&e))
				runner_up_offer(&ru, &t, runs[k].name, &e);
			sync_eval_free(&e);
			matrix_free(&t);
		}
	}
	store_run_list_free(runs, nr);
	{
		size_t used = strlen(res->why);

		snprintf(res->why + used, sizeof res->why - used, at_null(&best) ?
		    "; %.200s kept: nothing scores above its null" :
		    "; %.200s scores best", res->model);
	}
	if (!at_null(&best) && why_margin(res, &j->fs, &j->track, &ru,
	    err) != 0)
		goto fail;
	if (ru.have)
		matrix_free(&ru.track);
	sync_eval_free(&best);
	track_text(o, res);
	return 0;
fail_runs:
	store_run_list_free(runs, nr);
fail:
	if (ru.have)
		matrix_free(&ru.track);
	sync_eval_free(&best);
	return -1;
}

/* The track: phonetic, or predicted by the run named or chosen. */
static int
make_track(const struct animate_opts *o, struct animate_job *j,
    struct animate_result *res, struct averr *err)
{
	if (o->model != NULL && strcmp(o->model, ANIMATE_AUTO) == 0)
		return auto_track(o, j, res, err);
	if (o->model == NULL && j->st != NULL) {
		if (default_run(j->st, res->model, sizeof res->model,
		    err) != 0)
			return -1;
		if (res->model[0] == '\0')
			snprintf(res->model, sizeof res->model, "%s",
			    ANIMATE_PHONETIC);
	} else {
		snprintf(res->model, sizeof res->model, "%s", o->model ?
		    o->model : ANIMATE_PHONETIC);
	}
	if (strcmp(res->model, ANIMATE_PHONETIC) == 0) {
		if (sound_set(o, j, 1, err) != 0 ||
		    matrix_copy(&j->track, &j->fs.visual, err) != 0)
			return -1;
		track_text(o, res);
		return 0;
	}
	if ((o->text != NULL || o->text_file != NULL) && o->model == NULL)
		return averr_set(err, "a transcript is for the phonetic "
		    "model, and without --model the run '%s' (the newest "
		    "trained on a phonetic track) is used, which predicts "
		    "from the sound alone: give --model phonetic",
		    res->model);
	if (o->text != NULL || o->text_file != NULL)
		return averr_set(err, "a transcript is for --model phonetic; "
		    "the run '%s' predicts from the sound alone", res->model);
	if (sound_set(o, j, 0, err) != 0 || app_run_track(j->st, res->model,
	    &j->fs, &j->track, &j->run_id, res->note, sizeof res->note,
	    err) != 0)
		return -1;
	track_text(o, res);
	return 0;
}

/* The frames or cues into o->dir and their export record. */
static int
make_output(const struct animate_opts *o, struct animate_job *j,
    struct animate_result *res, struct averr *err)
{
	struct app_render r;
	struct app_render_out made;
	double seconds;

	memset(&r, 0, sizeof r);
	if (look_frame_opts(&o->look, &j->face, &j->rig, &r.look, err) != 0)
		return -1;
	r.cmd = "animate";
	r.face = &j->face;
	r.rig = &j->rig;
	r.track = &j->track;
	r.format = o->format;
	r.cues = o->cues;
	r.cue_timing = o->cue_timing;
	/* --fps not given: switch data at the 24 fps Moho and Papagayo-NG
	 * open it at, the other cues at the track's rate. */
	if (r.cue_timing.fps == 0)
		r.cue_timing.fps = cue_format_fps(o->cues);
	seconds = j->seconds;
	if (o->cues)
		r.cue_timing.duration = seconds;
	r.dir = o->dir;
	r.to_file = o->to_file;
	r.replace = o->replace;
	r.sheet = o->sheet;
	r.fps = j->fs.fps;
	r.sound = &j->sound;
	r.sound_what = o->files[0];
	r.cues_sound = o->nfiles == 1 ? o->files[0] : NULL;
	r.segs = j->fs.segs;
	r.nsegs = j->fs.nsegs;
	r.progress = o->progress;
	r.progress_ctx = o->progress_ctx;
	r.run_id = j->run_id;
	r.set_id = j->fs.id;
	r.track_what = res->track;
	if (o->set_name != NULL) {
		r.finishing = store_the_set;
		r.finishing_ctx = j;
	}
	if (app_render_export(j->st, &r, &made, err) != 0) {
		free(made.bad);
		return -1;
	}
	res->export_id = made.e.id;
	res->frames = made.res.frames;
	/* Cues count in their own frames (--fps) and end where the
	 * sound does. */
	res->fps = made.e.fps;
	res->seconds = seconds;
	res->width = made.res.width;
	res->height = made.res.height;
	snprintf(res->format, sizeof res->format, "%s", made.e.format);
	snprintf(res->path, sizeof res->path, "%s", made.res.path);
	snprintf(res->sheet, sizeof res->sheet, "%s", made.res.sheet);
	snprintf(res->warning, sizeof res->warning, "%s", made.res.warning);
	res->bad = made.bad;
	res->nbad = made.nbad;
	return 0;
}

int
app_animate(const char *db_path, const struct animate_opts *o,
    struct animate_result *res, struct averr *err)
{
	struct animate_job j;
	int rc = -1;

	memset(&j, 0, sizeof j);
	memset(res, 0, sizeof *res);
	featureset_init(&j.fs);
	face_init(&j.face);
	j.nsounds = o->nfiles;
	/* A store that is not there yet is made only once the sound has
	 * given a track: bad input leaves no store behind. A run or a face
	 * from the store needs one that exists. */
	if (((access(db_path, F_OK) == 0 || o->face != NULL ||
	    (o->model != NULL && strcmp(o->model, ANIMATE_PHONETIC) != 0 &&
	    strcmp(o->model, ANIMATE_AUTO) != 0)) &&
	    store_open(&j.st, db_path, STORE_OPEN_EXISTING, err) != 0) ||
	    make_track(o, &j, res, err) != 0 || load_face(o, &j, err) != 0 ||
	    (j.st == NULL && store_open(&j.st, db_path, STORE_OPEN_CREATE,
	    err) != 0))
		goto out;
	j.o = o;
	if (o->set_name != NULL && check_the_set(o, &j, err) != 0)
		goto out;
	snprintf(res->face, sizeof res->face, "%s", j.face.name);
	res->fps = j.fs.fps;
	rc = make_output(o, &j, res, err);
out:
	job_free(&j);
	return rc;
}
