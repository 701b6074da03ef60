/* cmd-render.c: avanim render: a visual track made into frames or a video. */
#include "config.h"

#include <errno.h>
#include <math.h>
#include <signal.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "audio.h"
#include "cmd.h"
#include "csv.h"
#include "face.h"
#include "featureset.h"
#include "fileio.h"
#include "interior.h"
#include "json.h"
#include "matrix.h"
#include "model.h"
#include "mp4.h"
#include "predict.h"
#include "progress.h"
#include "render.h"
#include "rig.h"
#include "run.h"
#include "store.h"
#include "store-export.h"
#include "store-face.h"
#include "store-run.h"
#include "store-set.h"

static int cmd_render_exec(struct cmd_ctx *, int, char **);

enum { OPT_TRACK = OPTDEF_LONG_ONLY, OPT_ON, OPT_FACE, OPT_FORMAT, OPT_SCALE,
    OPT_OUTSIDE, OPT_FPS, OPT_AUDIO, OPT_SHEET, OPT_JSON, OPT_REPLACE,
    OPT_INTERIOR, OPT_SIZE, OPT_ZOOM, OPT_NO_AUDIO, OPT_FIT_AUDIO };

static const struct optdef render_options[] = {
	{ "track", OPT_TRACK, "FILE", "the visual track, a CSV of w,h1,h2 a "
	    "frame (as predict writes)" },
	{ "on", OPT_ON, "SET", "with RUN: the set whose track the run "
	    "predicts" },
	{ "face", OPT_FACE, "FACE", "the face to animate" },
	{ "output", 'o', "DIR", "the folder to write (made when missing)" },
	{ "format", OPT_FORMAT, "F", "png (frame_0000.png, ...), y4m "
	    "(video.y4m) or mp4 (video.mp4, needs ffmpeg); default png" },
	{ "scale", OPT_SCALE, "S", "multiply the track by S (fScale; default "
	    "the face's own scale)" },
	{ "outside", OPT_OUTSIDE, "WHAT", "pixels no triangle covers: source "
	    "(the neutral image, default) or black" },
	{ "interior", OPT_INTERIOR, "WHAT", "the open mouth's inside: drawn (a "
	    "cavity with teeth, the default for rigs that name the inner-lip "
	    "contour), black, source (the neutral image) or an image file" },
	{ "size", OPT_SIZE, "WxH", "frames of W x H pixels (area when "
	    "shrinking, bilinear when enlarging)" },
	{ "zoom", OPT_ZOOM, "N", "frames N times the face's size" },
	{ "fps", OPT_FPS, "RATE", "frames a second (default 30, or the set's)" },
	{ "audio", OPT_AUDIO, "FILE", "mp4: the sound track (default: the "
	    "sound the set was made from)" },
	{ "no-audio", OPT_NO_AUDIO, NULL, "mp4: no sound track" },
	{ "fit-audio", OPT_FIT_AUDIO, NULL, "mp4: trim or pad a sound of "
	    "another length to the video's" },
	{ "sheet", OPT_SHEET, NULL, "also write sheet.png, a contact sheet: "
	    "the neutral face and the most open frame of each digit or "
	    "utterance" },
	{ "replace", OPT_REPLACE, NULL, "remove the output files already in "
	    "the folder (an earlier export's, marked replaced)" },
	{ "json", OPT_JSON, NULL, "print the export as JSON" },
	{ NULL, 0, NULL, NULL }
};

const struct cmd_entry cmd_render_entry = {
	.name = "render",
	.usage = "(RUN --on SET | --track TRACK.csv) --face FACE -o DIR "
	    "[--format png|y4m|mp4]\n"
	    "[--scale S] [--outside source|black] "
	    "[--interior drawn|black|source|IMG]\n"
	    "[--size WxH | --zoom N] [--fps RATE] [--audio FILE | --no-audio] "
	    "[--fit-audio]\n"
	    "[--sheet] [--replace] [--json]",
	.summary = "Animate a face with a visual track: numbered PNG frames, "
	    "a Y4M or an MP4 video.",
	.options = render_options,
	.exec = cmd_render_exec,
};

/* Set by SIGINT and SIGTERM during a render: it stops after the frame
 * it is on, removes what it wrote and forgets its export. */
static volatile sig_atomic_t render_stop;

static void
on_stop_signal(int sig)
{
	(void)sig;
	render_stop = 1;
}

/* The progress bar, and a stop when a signal came. */
static int
render_progress(void *bar, double done, double total, const char *what)
{
	if (render_stop)
		return 1;
	return progress_bar_update(bar, done, total, what);
}

/* The most runs of bad frames the warning lists one by one. */
#define RENDER_WARN_RUNS 12

struct render_args {
	const char *run;
	const char *on;
	const char *track;
	const char *face;
	const char *dir;
	enum render_format format;
	double scale;
	enum warp_outside outside;
	int has_interior;
	enum interior_kind interior;
	const char *interior_file;
	int width, height;		/* --size; 0 when not given */
	double zoom;			/* --zoom; 0 when not given */
	double fps;
	int has_fps;
	const char *audio;
	int no_audio;
	int fit_audio;
	int sheet;
	int json;
	int replace;
};

/* The sound of a video: a file of the user's or the set's own, and the
 * temporary WAV made of it for ffmpeg. */
struct render_sound {
	struct audio_signal sig;	/* n 0: none */
	const char *what;		/* for messages */
	char tmp[4096 + 32];		/* "" until written */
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

/* "WxH": each side 1 to IMAGE_MAX_SIDE pixels; -1 after a usage
 * message. */
static int
parse_size(const char *arg, int *w, int *h)
{
	char *end;
	long a, b;

	errno = 0;
	a = strtol(arg, &end, 10);
	if (end != arg && (*end == 'x' || *end == 'X')) {
		const char *p = end + 1;

		b = strtol(p, &end, 10);
		if (end != p && *end == '\0' && errno == 0 && a >= 1 &&
		    b >= 1 && a <= IMAGE_MAX_SIDE && b <= IMAGE_MAX_SIDE) {
			*w = (int)a;
			*h = (int)b;
			return 0;
		}
	}
	cmd_usage(&cmd_render_entry, "--size takes WxH, each side 1 to 16384 "
	    "pixels");
	return -1;
}

static int
parse_args(int argc, char **argv, struct render_args *a)
{
	struct cmd_parse p;
	const struct cmd_entry *cmd = &cmd_render_entry;
	int c;

	memset(a, 0, sizeof *a);
	a->format = RENDER_PNG;
	a->fps = 30;
	a->outside = WARP_OUTSIDE_SOURCE;
	cmd_parse_init(&p, cmd, argc, argv);
	while ((c = cmd_getopt(&p)) != -1) {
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
			if (render_format_parse(p.arg, &a->format) != 0) {
				cmd_usage(cmd, "--format is png, y4m or mp4");
				return -1;
			}
			break;
		case OPT_OUTSIDE:
			if (strcmp(p.arg, "source") == 0)
				a->outside = WARP_OUTSIDE_SOURCE;
			else if (strcmp(p.arg, "black") == 0)
				a->outside = WARP_OUTSIDE_BLACK;
			else {
				cmd_usage(cmd, "--outside is source or black");
				return -1;
			}
			break;
		case OPT_INTERIOR:
			a->has_interior = 1;
			if (interior_kind_parse(p.arg, &a->interior) != 0) {
				a->interior = INTERIOR_IMAGE;
				a->interior_file = p.arg;
			}
			break;
		case OPT_SIZE:
			if (parse_size(p.arg, &a->width, &a->height) != 0)
				return -1;
			break;
		case OPT_ZOOM:
			if (parse_positive("--zoom", p.arg, 64, &a->zoom) != 0)
				return -1;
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
	if (a->width > 0 && a->zoom > 0) {
		cmd_usage(cmd, "give --size or --zoom, not both");
		return -1;
	}
	if ((a->audio != NULL || a->no_audio || a->fit_audio) &&
	    a->format != RENDER_MP4) {
		cmd_usage(cmd, "--audio, --no-audio and --fit-audio need "
		    "--format mp4");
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
 * Bring snd to frames / fps seconds: a sound more than one frame longer
 * or shorter is refused, or with fit trimmed or padded with silence,
 * said on stderr; then write it to a temporary WAV in dir.
 */
static int
sound_prepare(struct render_sound *snd, size_t frames, double fps, int fit,
    const char *dir, struct averr *err)
{
	double want_s = (double)frames / fps;
	double have_s = (double)snd->sig.n / snd->sig.rate;
	size_t want = (size_t)llround(want_s * snd->sig.rate);
	int fd;

	if (fabs(have_s - want_s) > 1 / fps) {
		if (!fit)
			return averr_set(err, "%s: %.2f s of sound for %zu frames "
			    "(%.2f s at %g fps), more than a frame apart; "
			    "--fit-audio trims or pads it", snd->what, have_s,
			    frames, want_s, fps);
		fprintf(stderr, "avanim: render: %s: %.2f s of sound %s to "
		    "%.2f s (%zu frames at %g fps)\n", snd->what, have_s,
		    have_s > want_s ? "trimmed" : "padded with silence",
		    want_s, frames, fps);
	}
	if (want != snd->sig.n) {
		double *x = realloc(snd->sig.x, (want > 0 ? want : 1) *
		    sizeof *x);

		if (x == NULL)
			return averr_set(err, "out of memory for the sound");
		for (size_t i = snd->sig.n; i < want; i++)
			x[i] = 0;
		snd->sig.x = x;
		snd->sig.n = want;
	}
	snprintf(snd->tmp, sizeof snd->tmp, "%s/.sound-XXXXXX", dir);
	fd = mkstemp(snd->tmp);
	if (fd < 0) {
		snd->tmp[0] = '\0';
		return averr_set(err, "%s: cannot write a temporary sound file "
		    "there", dir);
	}
	close(fd);
	return audio_save_wav(snd->tmp, &snd->sig, err);
}

/* The store's part: begin (marking the exports whose files --replace
 * removed), then finish, or forget a render that failed and removed its
 * files; each in its own transaction. */
static int
export_step(struct store *st, struct export_record *e, int step,
    struct averr *err)
{
	int rc;

	if (store_begin(st, err) != 0)
		return -1;
	if (step == 0)
		rc = store_export_begin(st, e, err) != 0 ||
		    store_export_mark_replaced(st, e->folder, e->id,
		    err) != 0 ? -1 : 0;
	else if (step == 1)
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

/* How the frames look: --outside, --interior (the rig's default when
 * not given), the output size from --size or --zoom (the face's when
 * neither is given). */
static int
frame_look(const struct render_args *a, const struct face *f,
    const struct rig *rig, struct frame_opts *look, struct averr *err)
{
	look->outside = a->outside;
	look->interior = a->has_interior ? a->interior :
	    frame_default_interior(rig);
	look->interior_file = a->interior_file;
	look->width = f->image.width;
	look->height = f->image.height;
	if (a->width > 0) {
		look->width = a->width;
		look->height = a->height;
	} else if (a->zoom > 0) {
		double w = round(f->image.width * a->zoom);
		double h = round(f->image.height * a->zoom);

		if (w < 1 || h < 1 || w > IMAGE_MAX_SIDE || h > IMAGE_MAX_SIDE)
			return averr_set(err, "face '%s': --zoom %g makes %.0f "
			    "x %.0f frames (each side 1 to %d pixels)", f->name,
			    a->zoom, w, h, IMAGE_MAX_SIDE);
		look->width = (int)w;
		look->height = (int)h;
	}
	if (look->interior != INTERIOR_SOURCE && rig->ninner < 3)
		return averr_set(err, "face '%s': its rig names no inner-lip "
		    "contour, so the mouth has no inside to draw (--interior "
		    "source)", f->name);
	if (look->interior == INTERIOR_IMAGE &&
	    file_check_regular(look->interior_file, err) != 0)
		return -1;
	return 0;
}

static int
render_from(struct cmd_ctx *ctx, const struct render_args *a,
    struct matrix *track, struct render_sound *snd, struct averr *err)
{
	struct store *st = NULL;
	struct face f;
	struct featureset fs;
	struct rig rig;
	struct render_opts o;
	struct render_result res;
	struct export_record e;
	struct progress_bar bar;
	char path[4096 + 16], what[512];
	struct outdir out;
	struct sigaction sa, old_int, old_term;
	int *bad = NULL;
	size_t nbad = 0;
	int rc = -1, opened = 0;

	face_init(&f);
	featureset_init(&fs);
	memset(&rig, 0, sizeof rig);
	memset(&e, 0, sizeof e);
	e.fps = a->fps;
	if (store_open(&st, ctx->db_path, STORE_OPEN_EXISTING, err) != 0 ||
	    (a->run != NULL && load_run_track(st, a, track, &fs, &e, snd,
	    err) != 0) ||
	    store_face_get(st, a->face, &f, err) != 0)
		goto out;
	snprintf(path, sizeof path, "face '%s'", f.name);
	if (rig_from_text(&rig, f.rig, path, err) != 0 ||
	    rig_check_mesh(&rig, &f.mesh, path, err) != 0)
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
	if (outdir_open(&out, a->dir, err) != 0)
		goto out;
	opened = 1;
	if (check_folder(st, &out, a->replace, err) != 0)
		goto out;
	e.folder = out.path;
	if (snd->sig.n > 0 && sound_prepare(snd, track->rows, e.fps,
	    a->fit_audio, out.path, err) != 0)
		goto out;
	snprintf(path, sizeof path, "%s%s", out.path, a->format == RENDER_PNG ?
	    "" : a->format == RENDER_Y4M ? "/video.y4m" : "/video.mp4");
	e.face_id = f.id;
	e.face_name = f.name;
	if (a->run != NULL)
		snprintf(what, sizeof what, "%s on %s", a->run, a->on);
	e.track = a->run != NULL ? what : (char *)a->track;
	e.path = path;
	snprintf(e.format, sizeof e.format, "%s",
	    render_format_name(a->format));
	memset(&o, 0, sizeof o);
	if (frame_look(a, &f, &rig, &o.look, err) != 0)
		goto out;
	render_coded_size(a->format, o.look.width, o.look.height, &e.width,
	    &e.height);
	if (export_step(st, &e, 0, err) != 0)
		goto out;
	o.format = a->format;
	o.dir = a->dir;
	o.out = &out;
	o.fps = e.fps;
	o.audio = snd->tmp[0] != '\0' ? snd->tmp : NULL;
	o.sheet = a->sheet;
	o.segs = fs.segs;
	o.nsegs = fs.nsegs;
	progress_bar_init(&bar, stderr);
	o.progress = render_progress;
	o.progress_ctx = &bar;
	render_stop = 0;
	memset(&sa, 0, sizeof sa);
	sa.sa_handler = on_stop_signal;
	sigemptyset(&sa.sa_mask);
	sigaction(SIGINT, &sa, &old_int);
	sigaction(SIGTERM, &sa, &old_term);
	rc = render_track(&f.image, &f.mesh, &rig, track, &o, &res, err);
	sigaction(SIGINT, &old_int, NULL);
	sigaction(SIGTERM, &old_term, NULL);
	progress_bar_end(&bar);
	e.frames = (int64_t)res.frames;
	if (rc == 0) {
		e.width = res.width;
		e.height = res.height;
		rc = export_step(st, &e, 1, err);
		if (rc == 0)
			print_result(&e, &res, bad, nbad, a->json);
	} else {
		struct averr ignored;

		export_step(st, &e, 2, &ignored);
	}
out:
	if (opened)
		outdir_close(&out);
	e.face_name = NULL;
	e.track = NULL;
	e.path = NULL;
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
	if (snd.tmp[0] != '\0')
		unlink(snd.tmp);
	audio_signal_free(&snd.sig);
	matrix_free(&track);
	return rc == 0 ? CMD_OK : cmd_error(&cmd_render_entry, &err);
}
