/* cmd-render.c: avanim render: a visual track made into frames or a video. */
#include "config.h"

#include <signal.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "audio.h"
#include "cmd.h"
#include "csv.h"
#include "cue-opts.h"
#include "export.h"
#include "face.h"
#include "featureset.h"
#include "json.h"
#include "look-opts.h"
#include "matrix.h"
#include "model.h"
#include "mp4.h"
#include "predict.h"
#include "progress.h"
#include "render.h"
#include "rig.h"
#include "run.h"
#include "store.h"
#include "store-face.h"
#include "store-run.h"
#include "store-set.h"

static int cmd_render_exec(struct cmd_ctx *, int, char **);

enum { OPT_TRACK = CUE_OPT_NEXT, OPT_ON, OPT_FACE, OPT_FORMAT, OPT_SCALE,
    OPT_FPS, OPT_AUDIO, OPT_SHEET, OPT_JSON, OPT_REPLACE, OPT_NO_AUDIO,
    OPT_FIT_AUDIO };

static const struct optdef render_options[] = {
	{ "track", OPT_TRACK, "FILE", "the visual track, a CSV of w,h1,h2 a "
	    "frame (as predict writes)" },
	{ "on", OPT_ON, "SET", "with RUN: the set whose track the run "
	    "predicts" },
	{ "face", OPT_FACE, "FACE", "the face to animate" },
	{ "output", 'o', "DIR", "the folder to write (made when missing)" },
	{ "format", OPT_FORMAT, "F", "png (frame_0000.png, ...), y4m "
	    "(video.y4m), mp4 (video.mp4, needs ffmpeg), or mouth cues as "
	    "animate writes them: cues, moho, visemes, live2d or blender; "
	    "default png" },
	{ "scale", OPT_SCALE, "S", "multiply the track by S (fScale; default "
	    "the face's own scale)" },
	LOOK_OPTIONS,
	{ "crop", LOOK_OPT_CROP, "mouth|X,Y,W,H", "frames of only that part "
	    "of the face: the mouth with a margin, or the box given (0-based "
	    "pixels of the face, before --zoom or --size); sides rounded up to "
	    "even" },
	CUE_OPTIONS,
	{ "fps", OPT_FPS, "RATE", "frames a second (default 30, or the set's)" },
	{ "audio", OPT_AUDIO, "FILE", "mp4: the sound track (default: the "
	    "sound the set was made from); cues: the sound file named" },
	{ "no-audio", OPT_NO_AUDIO, NULL, "mp4: no sound track" },
	{ "fit-audio", OPT_FIT_AUDIO, NULL, "mp4: trim or pad a sound of "
	    "another length to the video's" },
	{ "sheet", OPT_SHEET, NULL, "also write sheet.png, a contact sheet: "
	    "the neutral face and the most open frame of each digit or "
	    "utterance (cues: each mouth shape on the face)" },
	{ "replace", OPT_REPLACE, NULL, "remove the output files already in "
	    "the folder (an earlier export's, marked replaced)" },
	{ "json", OPT_JSON, NULL, "print the export as JSON" },
	{ NULL, 0, NULL, NULL }
};

const struct cmd_entry cmd_render_entry = {
	.name = "render",
	.usage = "(RUN --on SET | --track TRACK.csv) --face FACE -o DIR "
	    "[--format png|y4m|mp4|cues|moho|visemes|live2d|blender]\n"
	    "[--scale S] " LOOK_OPTIONS_USAGE " [--crop mouth|X,Y,W,H]\n"
	    CUE_OPTIONS_USAGE "\n"
	    "[--fps RATE] [--audio FILE | --no-audio] "
	    "[--fit-audio]\n"
	    "[--sheet] [--replace] [--json]",
	.summary = "Animate a face with a visual track: numbered PNG frames, "
	    "a Y4M or an MP4 video, or mouth cues.",
	.options = render_options,
	.exec = cmd_render_exec,
};

/* The most runs of bad frames the warning lists one by one. */
#define RENDER_WARN_RUNS 12

struct render_args {
	const char *run;
	const char *on;
	const char *track;
	const char *face;
	const char *dir;
	enum render_format format;
	enum cue_format cues;		/* --format cues, moho, ... */
	struct cue_timing cue_timing;
	double scale;
	struct look_args look;
	double fps;
	int has_fps;
	const char *audio;
	int no_audio;
	int fit_audio;
	int sheet;
	int json;
	int replace;
};

/* The sound of a video: a file of the user's or the set's own. */
struct render_sound {
	struct audio_signal sig;	/* n 0: none */
	const char *what;		/* for messages */
};

/* A number above 0 and at most max for option opt; -1 after a usage
 * message. */
static int
parse_positive(const char *opt, const char *arg, double max, double *out)
{
	char why[96];

	if (cmd_parse_double(&cmd_render_entry, opt, arg, out) != 0)
		return -1;
	if (*out <= 0 || *out > max) {
		snprintf(why, sizeof why, "%s must be above 0 and at most %g",
		    opt, max);
		cmd_usage(&cmd_render_entry, why);
		return -1;
	}
	return 0;
}

static int
parse_args(int argc, char **argv, struct render_args *a)
{
	struct cmd_parse p;
	const struct cmd_entry *cmd = &cmd_render_entry;
	struct averr err;
	int c;

	memset(a, 0, sizeof *a);
	a->format = RENDER_PNG;
	a->fps = 30;
	look_args_init(&a->look);
	cmd_parse_init(&p, cmd, argc, argv);
	while ((c = cmd_getopt(&p)) != -1) {
		int taken = look_args_parse(&a->look, c, p.arg, &err);

		if (taken > 0)
			taken = cue_args_parse(&a->cue_timing, c, p.arg, &err);
		if (taken < 0) {
			cmd_usage(cmd, err.msg);
			return -1;
		}
		if (taken == 0)
			continue;
		switch (c) {
		case OPT_TRACK: a->track = p.arg; break;
		case OPT_ON: a->on = p.arg; break;
		case OPT_FACE: a->face = p.arg; break;
		case 'o': a->dir = p.arg; break;
		case OPT_AUDIO: a->audio = p.arg; break;
		case OPT_NO_AUDIO: a->no_audio = 1; break;
		case OPT_FIT_AUDIO: a->fit_audio = 1; break;
		case OPT_SHEET: a->sheet = 1; break;
		case OPT_JSON: a->json = 1; break;
		case OPT_REPLACE: a->replace = 1; break;
		case OPT_FORMAT:
			if (cue_format_arg(p.arg, &a->cues, &a->format,
			    &err) != 0) {
				cmd_usage(cmd, err.msg);
				return -1;
			}
			break;
		case OPT_SCALE:
			if (parse_positive("--scale", p.arg, 100,
			    &a->scale) != 0)
				return -1;
			break;
		case OPT_FPS:
			if (parse_positive("--fps", p.arg, 1000, &a->fps) != 0)
				return -1;
			a->has_fps = 1;
			break;
		default:
			return -1;
		}
	}
	if (p.nargs > 1) {
		cmd_usage(cmd, "one RUN at most");
		return -1;
	}
	if (p.nargs == 1)
		a->run = p.args[0];
	if ((a->run != NULL) == (a->track != NULL) ||
	    (a->run != NULL) != (a->on != NULL)) {
		cmd_usage(cmd, "give either RUN --on SET or --track FILE");
		return -1;
	}
	if (a->face == NULL || a->dir == NULL) {
		cmd_usage(cmd, a->dir != NULL ? "--face FACE is missing" :
		    a->face != NULL ? "-o DIR is missing" :
		    "--face FACE and -o DIR are missing");
		return -1;
	}
	if (look_args_check(&a->look, &err) != 0) {
		cmd_usage(cmd, err.msg);
		return -1;
	}
	if (a->cues && (a->no_audio || a->fit_audio)) {
		cmd_usage(cmd, "--no-audio and --fit-audio are for --format "
		    "mp4 (cues only name a sound, with --audio)");
		return -1;
	}
	if ((a->audio != NULL || a->no_audio || a->fit_audio) &&
	    a->format != RENDER_MP4 && !a->cues) {
		cmd_usage(cmd, "--audio, --no-audio and --fit-audio need "
		    "--format mp4 (--audio also goes with cues)");
		return -1;
	}
	if (a->audio != NULL && a->no_audio) {
		cmd_usage(cmd, "--audio and --no-audio together");
		return -1;
	}
	return 0;
}

/* Read the track file: frames x 3, every value finite. */
static int
load_track(const char *path, struct matrix *track, struct averr *err)
{
	if (csv_load(path, track, NULL, err) != 0)
		return -1;
	if (track->cols != RIG_PARAMS) {
		averr_set(err, "%s: %zu values a row, expected %d (w, h1, h2)",
		    path, track->cols, RIG_PARAMS);
		matrix_free(track);
		return -1;
	}
	return 0;
}

/* "12-14, 40, 52-60" for the sorted frames, at most RENDER_WARN_RUNS
 * runs and then "...". */
static void
print_frame_runs(FILE *fp, const int *frames, size_t n)
{
	int runs = 0;

	for (size_t k = 0; k < n;) {
		size_t e = k;

		while (e + 1 < n && frames[e + 1] == frames[e] + 1)
			e++;
		if (runs == RENDER_WARN_RUNS) {
			fputs(", ...", fp);
			return;
		}
		fprintf(fp, "%s%d", runs ? ", " : "", frames[k]);
		if (e > k)
			fprintf(fp, "-%d", frames[e]);
		runs++;
		k = e + 1;
	}
}

/*
 * The track RUN predicts for SET, as "avanim predict" writes it, and the
 * set into fs (its utterances label the contact sheet); the run's and
 * set's ids and the set's frame rate go to the record.
 */
static int
load_run_track(struct store *st, const struct render_args *a,
    struct matrix *track, struct featureset *fs, struct export_record *e,
    struct render_sound *snd, struct averr *err)
{
	struct model model;
	struct run_info run;
	char note[RUN_WHY_MAX + 256];
	int rc = -1;

	model_init(&model);
	memset(&run, 0, sizeof run);
	if (store_run_get(st, a->run, &run, err) != 0 ||
	    run_load_model(st, a->run, &model, note, sizeof note, err) != 0) {
		store_run_free(&run);
		model_free(&model);
		return -1;
	}
	run_note_print(cmd_render_entry.name, note);
	if (store_set_get(st, a->on, fs, err) == 0 &&
	    predict_track(&model, fs, track, err) == 0) {
		e->run_id = run.id;
		e->set_id = fs->id;
		if (!a->has_fps)
			e->fps = fs->fps;
		rc = 0;
		if (a->format == RENDER_MP4 && !a->no_audio &&
		    a->audio == NULL) {
			rc = store_set_sound_signal(st, fs, track->rows,
			    &snd->sig, err);
			snd->what = "the set's sound";
		}
		if (rc == 0 && a->has_fps && a->fps != fs->fps &&
		    a->format == RENDER_MP4 && !a->no_audio &&
		    (snd->sig.n > 0 || a->audio != NULL))
			rc = averr_set(err, "--fps %g is not the %g fps of set "
			    "'%s': its sound would run out of step with the "
			    "mouth; leave --fps out, or give --no-audio", a->fps,
			    fs->fps, fs->name);
	}
	store_run_free(&run);
	model_free(&model);
	return rc;
}

static void
print_result(const struct export_record *e, const struct render_result *res,
    const int *bad, size_t nbad, int as_json)
{
	struct json j;
	char name[40];

	snprintf(name, sizeof name, "export-%lld", (long long)e->id);
	if (!as_json) {
		printf("%-12s %lld frames  %d x %d  %s  %g fps  %s\n", name,
		    (long long)e->frames, e->width, e->height, e->format,
		    e->fps, res->path);
		if (res->sheet[0] != '\0')
			printf("%-12s %s\n", "sheet", res->sheet);
		return;
	}
	json_init(&j, stdout);
	json_object_begin(&j);
	json_kv_string(&j, "export", name);
	json_kv_int(&j, "id", e->id);
	json_kv_string(&j, "format", e->format);
	json_kv_int(&j, "frames", e->frames);
	json_kv_int(&j, "width", e->width);
	json_kv_int(&j, "height", e->height);
	json_kv_double(&j, "fps", e->fps);
	json_kv_string(&j, "path", res->path);
	json_kv_string(&j, "sheet", res->sheet[0] ? res->sheet : NULL);
	json_key(&j, "sheet_cells");
	json_array_begin(&j);
	for (int k = 0; k < res->sheet_cells; k++) {
		json_object_begin(&j);
		json_key(&j, "frame");
		if (res->sheet_frame[k] == SHEET_NEUTRAL)
			json_null(&j);
		else
			json_int(&j, res->sheet_frame[k]);
		json_kv_string(&j, "label", res->sheet_label[k]);
		json_object_end(&j);
	}
	json_array_end(&j);
	json_kv_string(&j, "face", e->face_name);
	json_kv_string(&j, "track", e->track);
	json_key(&j, "bad_frames");
	json_array_begin(&j);
	for (size_t k = 0; k < nbad; k++)
		json_int(&j, bad[k]);
	json_array_end(&j);
	json_object_end(&j);
	json_finish(&j);
}

static int
render_from(struct cmd_ctx *ctx, const struct render_args *a,
    struct matrix *track, struct render_sound *snd, struct averr *err)
{
	struct store *st = NULL;
	struct face f;
	struct featureset fs;
	struct rig rig;
	struct app_render r;
	struct app_render_out made;
	struct export_record ids;
	struct progress_bar bar;
	char what[512];
	struct cmd_stop stop;
	int *bad = NULL;
	size_t nbad = 0;
	int rc = -1;

	face_init(&f);
	featureset_init(&fs);
	memset(&rig, 0, sizeof rig);
	memset(&ids, 0, sizeof ids);
	memset(&r, 0, sizeof r);
	ids.fps = a->fps;
	if (store_open(&st, ctx->db_path, STORE_OPEN_EXISTING, err) != 0 ||
	    (a->run != NULL && load_run_track(st, a, track, &fs, &ids, snd,
	    err) != 0) ||
	    store_face_get(st, a->face, &f, err) != 0)
		goto out;
	snprintf(what, sizeof what, "face '%s'", f.name);
	if (face_rig(&f, what, &rig, err) != 0)
		goto out;
	rig.scale = a->scale > 0 ? a->scale : f.scale;
	if (rig_check_track(&rig, &f.mesh, track, &bad, &nbad, err) != 0)
		goto out;
	if (nbad > 0) {
		fprintf(stderr, "avanim: render: warning: flipped or "
		    "degenerate triangles in %zu frame%s: ", nbad,
		    nbad == 1 ? "" : "s");
		print_frame_runs(stderr, bad, nbad);
		fputc('\n', stderr);
	}
	if (look_frame_opts(&a->look, &f, &rig, &r.look, err) != 0)
		goto out;
	if (a->run != NULL)
		snprintf(what, sizeof what, "%s on %s", a->run, a->on);
	r.cmd = cmd_render_entry.name;
	r.face = &f;
	r.rig = &rig;
	r.track = track;
	r.format = a->format;
	r.cues = a->cues;
	r.cue_timing = a->cue_timing;
	if (snd->sig.n > 0 && snd->sig.rate > 0)
		r.cue_timing.duration = (double)snd->sig.n / snd->sig.rate;
	r.dir = a->dir;
	r.replace = a->replace;
	r.sheet = a->sheet;
	r.fps = ids.fps;
	r.sound = &snd->sig;
	r.sound_what = snd->what;
	r.fit_sound = a->fit_audio;
	r.cues_sound = a->audio;
	r.segs = fs.segs;
	r.nsegs = fs.nsegs;
	r.run_id = ids.run_id;
	r.set_id = ids.set_id;
	r.track_what = a->run != NULL ? what : a->track;
	progress_bar_init(&bar, stderr);
	r.progress = cmd_progress;
	r.progress_ctx = &bar;
	cmd_stop_begin(&stop);
	rc = app_render_export(st, &r, &made, err);
	cmd_stop_end(&stop);
	progress_bar_end(&bar);
	if (rc == 0)
		print_result(&made.e, &made.res, bad, nbad, a->json);
out:
	free(bad);
	rig_free(&rig);
	featureset_free(&fs);
	face_free(&f);
	store_close(st);
	return rc;
}

static int
cmd_render_exec(struct cmd_ctx *ctx, int argc, char **argv)
{
	struct render_args a;
	struct matrix track = { 0, 0, NULL };
	struct render_sound snd;
	struct averr err;
	char ffmpeg[4096];
	int rc;

	if (parse_args(argc, argv, &a) != 0)
		return CMD_USAGE;
	if (a.format == RENDER_MP4 &&
	    mp4_find_ffmpeg(ffmpeg, sizeof ffmpeg, &err) != 0)
		return cmd_error(&cmd_render_entry, &err);
	memset(&snd, 0, sizeof snd);
	snd.what = a.audio;
	if (a.audio != NULL && audio_load(a.audio, &snd.sig, &err) != 0)
		return cmd_error(&cmd_render_entry, &err);
	if (a.track != NULL && load_track(a.track, &track, &err) != 0) {
		audio_signal_free(&snd.sig);
		return cmd_error(&cmd_render_entry, &err);
	}
	/* A dead ffmpeg must make a write fail, not kill avanim. */
	signal(SIGPIPE, SIG_IGN);
	rc = render_from(ctx, &a, &track, &snd, &err);
	audio_signal_free(&snd.sig);
	matrix_free(&track);
	return rc == 0 ? CMD_OK : cmd_error(&cmd_render_entry, &err);
}
