/* cmd-animate.c: avanim animate: sound files straight to a video or mouth cues. */
#include "config.h"

#include <signal.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "animate.h"
#include "cmd.h"
#include "cue-opts.h"
#include "cues.h"
#include "import.h"
#include "json.h"
#include "look-opts.h"
#include "mp4.h"
#include "progress.h"
#include "text.h"

static int cmd_animate_run(struct cmd_ctx *, void *, int, char **);

/* What animate is asked: the app's request, and the format's word. */
struct animate_cmd {
	struct animate_opts o;
	struct cue_format_choice format;
	struct audio_raw raw;
	int raw_given;
	int json;
};

/* --raw RATE,FORMAT,CHANNELS into the struct audio_raw. */
static int
raw_option(void *dest, const struct optdef *row, const char *arg,
    struct averr *err)
{
	(void)row;
	return audio_raw_parse(arg, dest, err);
}

static const struct optdef animate_options[] = {
	OPT_STRING('o', "output", "OUT", struct animate_cmd, o.dir, "the "
	    "folder to write (made when missing), or the video file itself: "
	    "a name ending in .mp4 or .y4m that is not a folder, or one "
	    "file of cues (.dat, .tsv, .json, .csv)",
	    .flags = OPTDEF_REQUIRED),
	OPT_STRING(0, "face", "FACE", struct animate_cmd, o.face, "the face "
	    "to animate (default the demo's drawn mouth)"),
	OPT_STRING(0, "model", "M", struct animate_cmd, o.model, "phonetic "
	    "(phones recognised by PocketSphinx), a trained run, or auto (the "
	    "one of them that best fits the take's sound); default the newest "
	    "run trained on a phonetic set, else phonetic"),
	OPT_STRING(0, "text", "WORDS", struct animate_cmd, o.text,
	    "phonetic: the words said (one sound file), aligned to the sound"),
	OPT_STRING(0, "text-file", "F", struct animate_cmd, o.text_file,
	    "the same from a file (several sound files: a line each)"),
	OPT_STRING(0, "lang", "CODE", struct animate_cmd, o.lang, "with "
	    "--text: the language (an eSpeak NG voice: de, fi, ...), aligned "
	    "by eSpeak NG and DTW"),
	OPT_STRING(0, "align", "HOW", struct animate_cmd, o.align, "with "
	    "--text: pocketsphinx (English's default) or dtw"),
	OPT_CALLBACK(0, "format", "F", struct animate_cmd, format,
	    cue_format_option, 0, "mp4 (video.mp4 with the sound, the "
	    "default), png, y4m, or mouth cues: cues (Rhubarb's cues.tsv, "
	    "cues.json, and track.json), moho (cues.dat), visemes "
	    "(visemes.csv, visemes.json), live2d (mouth.motion3.json), "
	    "blender (shapekeys.json) or arkit (arkit.csv)"),
	OPT_CALLBACK(0, "raw", "RATE,FORMAT,CHANNELS", struct animate_cmd, raw,
	    raw_option, 0, "the sound files are raw PCM without a header, "
	    "little-endian: FORMAT u8, s16, s24, s32, f32 or f64",
	    .seen = 1 + offsetof(struct animate_cmd, raw_given)),
	OPT_NAME(0, "name", "SET", struct animate_cmd, o.set_name, "keep the "
	    "set made from the sound under this name"),
	OPT_FLAG(0, "replace", struct animate_cmd, o.replace, "remove the "
	    "output files already in the folder (an earlier export's), or "
	    "write over the video file -o names, and let --name replace a "
	    "set of that name"),
	OPT_FLAG(0, "sheet", struct animate_cmd, o.sheet, "also write "
	    "sheet.png (cues: each mouth shape on the face); only into a "
	    "folder"),
	OPT_NUMBER(0, "scale", "S", struct animate_cmd, o.scale, 0, 100,
	    "multiply the track by S (fScale; default the face's own scale)"),
	LOOK_OPTIONS(struct animate_cmd, o.look),
	CUE_OPTIONS(struct animate_cmd, o.cue_timing),
	CUE_FPS_OPTION(struct animate_cmd, o.cue_timing),
	OPT_STRING(0, "ps-model", "DIR", struct animate_cmd, o.ps_model, "the "
	    "PocketSphinx en-us model (default the Debian package's)"),
	OPT_FLAG(0, "json", struct animate_cmd, json, "print what was made as "
	    "JSON"),
	OPT_END
};

static void
animate_init(void *request)
{
	struct animate_cmd *c = request;

	look_args_init(&c->o.look);
	c->format.format = RENDER_MP4;
}

const struct cmd_entry cmd_animate_entry = {
	.name = "animate",
	.operands = "SOUND...",
	.summary = "From sound files straight to a video with their sound, "
	    "or to mouth cues.",
	.options = animate_options,
	.request_size = sizeof(struct animate_cmd),
	.request_init = animate_init,
	.run = cmd_animate_run,
};

/* Whether the request goes together, the format and the sound files
 * into it; -1 after a usage error. */
static int
check_request(struct animate_cmd *c, int nargs, char **args)
{
	struct animate_opts *o = &c->o;
	struct averr err;
	const char *why = NULL;

	o->to_file = cue_format_for_output(&c->format, o->dir, &err);
	if (o->to_file < 0) {
		cmd_usage(&cmd_animate_entry, err.msg);
		return -1;
	}
	o->format = c->format.cues != CUE_NONE ? RENDER_MP4 :
	    c->format.format;
	o->cues = c->format.cues;
	o->nfiles = nargs;
	o->files = (const char *const *)args;
	o->raw = c->raw_given ? &c->raw : NULL;
	if (look_args_check(&o->look, &err) != 0)
		why = err.msg;
	else if (o->nfiles < 1)
		why = "animate takes one or more sound files";
	else if (o->dir == NULL)
		why = "-o OUT is required";
	else if (o->to_file && o->sheet)
		why = "--sheet writes sheet.png into an output folder; -o "
		    "names one file: give -o a folder";
	else if (o->text != NULL && o->text_file != NULL)
		why = "--text or --text-file, not both";
	else if ((o->lang || o->align) && !o->text && !o->text_file)
		why = "--lang and --align align the words said: give --text "
		    "or --text-file";
	else if (import_check_align(o->lang, o->align, &err) != 0)
		why = err.msg;
	else if (o->text != NULL && o->nfiles > 1)
		why = "--text is for one sound file; give several a "
		    "--text-file with a line each";
	else if (!o->cues && (o->cue_timing.min_hold > 0 ||
	    o->cue_timing.no_inbetweens || o->cue_timing.fps > 0))
		why = "--min-hold, --no-inbetweens and --fps time mouth cues: "
		    "give --format " CUE_FORMAT_WORDS " "
		    "(a video is at the sound's 30 frames a second)";
	else if (cue_timing_check(o->cues, &o->cue_timing, &err) != 0)
		why = err.msg;
	if (why == NULL)
		return 0;
	cmd_usage(&cmd_animate_entry, why);
	return -1;
}

static void
print_result(const struct animate_result *r, int as_json)
{
	struct json j;
	char name[40];

	snprintf(name, sizeof name, "export-%lld", (long long)r->export_id);
	if (!as_json) {
		printf("%-12s %zu frame%s  %d x %d  %s  %g fps  %.2f s of sound  "
		    "model %s  %s\n", name, r->frames, text_plural(r->frames),
		    r->width, r->height,
		    r->format, r->fps, r->seconds, r->model, r->path);
		if (r->sheet[0] != '\0')
			printf("%-12s %s\n", "sheet", r->sheet);
		if (r->why[0] != '\0')
			printf("%-12s %s\n", "model", r->why);
		return;
	}
	json_init(&j, stdout);
	json_object_begin(&j);
	json_kv_string(&j, "export", name);
	json_kv_int(&j, "id", r->export_id);
	json_kv_string(&j, "format", r->format);
	json_kv_int(&j, "frames", (int64_t)r->frames);
	json_kv_int(&j, "width", r->width);
	json_kv_int(&j, "height", r->height);
	json_kv_double(&j, "fps", r->fps);
	json_kv_double(&j, "seconds", r->seconds);
	json_kv_string(&j, "model", r->model);
	json_kv_string(&j, "model_why", r->why[0] ? r->why : NULL);
	json_kv_string(&j, "track", r->track);
	json_kv_string(&j, "face", r->face);
	json_kv_string(&j, "path", r->path);
	json_kv_string(&j, "sheet", r->sheet[0] ? r->sheet : NULL);
	json_object_end(&j);
	json_finish(&j);
}

static int
cmd_animate_run(struct cmd_ctx *ctx, void *request, int nargs, char **args)
{
	struct animate_cmd *c = request;
	struct animate_result res;
	struct progress_bar bar;
	struct cmd_stop stop;
	struct averr err;
	char ffmpeg[4096];
	int rc;

	if (check_request(c, nargs, args) != 0)
		return CMD_USAGE;
	if (!c->o.cues && c->o.format == RENDER_MP4 &&
	    mp4_find_ffmpeg(ffmpeg, sizeof ffmpeg, &err) != 0)
		return cmd_error(&cmd_animate_entry, &err);
	/* A dead ffmpeg must make a write fail, not kill avanim. */
	signal(SIGPIPE, SIG_IGN);
	progress_bar_init(&bar, stderr);
	/* SIGINT or SIGTERM stop the render after the frame it is on; what
	 * it wrote is removed and its export forgotten. */
	c->o.progress = cmd_progress;
	c->o.progress_ctx = &bar;
	cmd_stop_begin(&stop);
	rc = app_animate(ctx->db_path, &c->o, &res, &err);
	cmd_stop_end(&stop);
	progress_bar_end(&bar);
	run_note_print(cmd_animate_entry.name, res.note);
	cmd_warn(&cmd_animate_entry, res.warning);
	cmd_warn_bad_frames(&cmd_animate_entry, res.bad, res.nbad);
	free(res.bad);
	if (rc != 0)
		return cmd_error(&cmd_animate_entry, &err);
	print_result(&res, c->json);
	return CMD_OK;
}
