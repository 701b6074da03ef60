/* cmd-render.c: avanim render: a visual track made into frames or a video. */
#include "config.h"

#include <signal.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "cmd.h"
#include "cue-opts.h"
#include "cues.h"
#include "json.h"
#include "look-opts.h"
#include "mp4.h"
#include "progress.h"
#include "render-job.h"

static int cmd_render_run(struct cmd_ctx *, void *, int, char **);

/* What render is asked: the app's request, and the format's word. */
struct render_cmd {
	struct render_request q;
	struct cue_format_choice format;
};

static const struct optdef render_options[] = {
	OPT_STRING(0, "track", "FILE", struct render_cmd, q.track, "the "
	    "visual track, a CSV of w,h1,h2 a frame (as predict writes)"),
	OPT_STRING(0, "on", "SET", struct render_cmd, q.on, "with RUN: the "
	    "set whose track the run predicts; alone: the set whose own track "
	    "to render"),
	OPT_STRING(0, "face", "FACE", struct render_cmd, q.face, "the face to "
	    "animate (default the demo's drawn mouth, as animate's)"),
	OPT_STRING('o', "output", "OUT", struct render_cmd, q.dir, "the "
	    "folder to write (made when missing), or the video file itself: "
	    "a name ending in .mp4 or .y4m that is not a folder, or one "
	    "file of cues (.dat, .tsv, .json, .csv)",
	    .flags = OPTDEF_REQUIRED),
	OPT_CALLBACK(0, "format", "F", struct render_cmd, format,
	    cue_format_option, 0, "png (frame_0000.png, ...), y4m "
	    "(video.y4m), mp4 (video.mp4, needs ffmpeg), or mouth cues as "
	    "animate writes them: " CUE_FORMAT_WORDS "; "
	    "default png, or the kind of -o's file (.mp4, .y4m, .dat, "
	    ".tsv, .json)"),
	OPT_NUMBER(0, "scale", "S", struct render_cmd, q.scale, 0, 100,
	    "multiply the track by S (fScale; default the face's own scale)"),
	LOOK_OPTIONS(struct render_cmd, q.look),
	CUE_OPTIONS(struct render_cmd, q.cue_timing),
	OPT_NUMBER_SEEN(0, "fps", "RATE", struct render_cmd, q.fps, q.has_fps,
	    0, 1000, "frames a second (default 30, or the set's; the cues "
	    "of --format moho without it: 24)"),
	OPT_STRING(0, "audio", "FILE", struct render_cmd, q.audio, "mp4: the "
	    "sound track (default: the sound the set was made from); cues: "
	    "the sound file named"),
	OPT_FLAG(0, "no-audio", struct render_cmd, q.no_audio, "mp4: no sound "
	    "track"),
	OPT_FLAG(0, "fit-audio", struct render_cmd, q.fit_audio, "mp4: trim "
	    "or pad a sound of another length to the video's"),
	OPT_FLAG(0, "sheet", struct render_cmd, q.sheet, "also write "
	    "sheet.png, a contact sheet: the neutral face and the most open "
	    "frame of each digit or utterance (cues: each mouth shape on the "
	    "face); only into a folder"),
	OPT_FLAG(0, "replace", struct render_cmd, q.replace, "remove the "
	    "output files already in the folder (an earlier export's, marked "
	    "replaced), or write over the video file -o names"),
	OPT_FLAG(0, "json", struct render_cmd, q.json, "print the export as "
	    "JSON"),
	OPT_END
};

static void
render_init(void *request)
{
	struct render_cmd *c = request;

	c->q.fps = 30;
	c->format.format = RENDER_PNG;
	look_args_init(&c->q.look);
}

const struct cmd_entry cmd_render_entry = {
	.name = "render",
	.operands = "[RUN]",
	.summary = "Animate a face with a visual track: numbered PNG frames, "
	    "a Y4M or an MP4 video, or mouth cues.",
	.options = render_options,
	.request_size = sizeof(struct render_cmd),
	.request_init = render_init,
	.run = cmd_render_run,
};

/* Whether the request goes together, the format and the operand into
 * it; -1 after a usage error. */
static int
check_request(struct render_cmd *c, int nargs, char **args)
{
	const struct cmd_entry *cmd = &cmd_render_entry;
	struct render_request *a = &c->q;
	struct averr err;

	a->to_file = cue_format_for_output(&c->format, a->dir, &err);
	if (a->to_file < 0) {
		cmd_usage(cmd, err.msg);
		return -1;
	}
	if (a->to_file && a->sheet) {
		cmd_usage(cmd, "--sheet writes sheet.png into an output "
		    "folder; -o names one file: give -o a folder");
		return -1;
	}
	a->format = c->format.cues != CUE_NONE ? RENDER_PNG : c->format.format;
	a->cues = c->format.cues;
	if (nargs > 1) {
		cmd_usage(cmd, "one RUN at most");
		return -1;
	}
	if (nargs == 1)
		a->run = args[0];
	/* --on SET alone: the set's own visual track */
	if ((a->on != NULL) == (a->track != NULL) ||
	    (a->run != NULL && a->on == NULL)) {
		cmd_usage(cmd, "give RUN --on SET, --on SET (its own track) or "
		    "--track FILE");
		return -1;
	}
	if (a->dir == NULL) {
		cmd_usage(cmd, "-o OUT is missing");
		return -1;
	}
	if (look_args_check(&a->look, &err) != 0) {
		cmd_usage(cmd, err.msg);
		return -1;
	}
	if (!a->cues && (a->cue_timing.min_hold > 0 ||
	    a->cue_timing.no_inbetweens)) {
		cmd_usage(cmd, "--min-hold and --no-inbetweens time mouth "
		    "cues: give --format cues, moho or blender");
		return -1;
	}
	if (cue_timing_check(a->cues, &a->cue_timing, &err) != 0) {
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
cmd_render_run(struct cmd_ctx *ctx, void *request, int nargs, char **args)
{
	struct render_cmd *c = request;
	struct render_request *a = &c->q;
	struct render_made made;
	struct progress_bar bar;
	struct cmd_stop stop;
	struct averr err;
	char ffmpeg[4096];
	int rc;

	if (check_request(c, nargs, args) != 0)
		return CMD_USAGE;
	if (a->format == RENDER_MP4 &&
	    mp4_find_ffmpeg(ffmpeg, sizeof ffmpeg, &err) != 0)
		return cmd_error(&cmd_render_entry, &err);
	/* A dead ffmpeg must make a write fail, not kill avanim. */
	signal(SIGPIPE, SIG_IGN);
	progress_bar_init(&bar, stderr);
	a->progress = cmd_progress;
	a->progress_ctx = &bar;
	cmd_stop_begin(&stop);
	rc = app_render(ctx->db_path, a, &made, &err);
	cmd_stop_end(&stop);
	progress_bar_end(&bar);
	run_note_print(cmd_render_entry.name, made.note);
	cmd_warn(&cmd_render_entry, made.out.res.warning);
	cmd_warn_bad_frames(&cmd_render_entry, made.out.bad, made.out.nbad);
	if (rc == 0)
		print_result(&made.out.e, &made.out.res, made.out.bad,
		    made.out.nbad, a->json);
	free(made.out.bad);
	return rc == 0 ? CMD_OK : cmd_error(&cmd_render_entry, &err);
}
