/* cmd-render.c: avanim render: a visual track made into frames or a video. */
#include "config.h"

#include <signal.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "cmd.h"
#include "json.h"
#include "look-opts.h"
#include "mp4.h"
#include "progress.h"
#include "render-job.h"

static int cmd_render_exec(struct cmd_ctx *, int, char **);

enum { OPT_TRACK = LOOK_OPT_NEXT, OPT_ON, OPT_FACE, OPT_FORMAT, OPT_SCALE,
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
	    "(video.y4m), mp4 (video.mp4, needs ffmpeg) or cues (cues.tsv, "
	    "cues.json, track.json: mouth shapes A-G and X); default png" },
	{ "scale", OPT_SCALE, "S", "multiply the track by S (fScale; default "
	    "the face's own scale)" },
	LOOK_OPTIONS,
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
	    "[--format png|y4m|mp4|cues]\n"
	    "[--scale S] " LOOK_OPTIONS_USAGE "\n"
	    "[--fps RATE] [--audio FILE | --no-audio] "
	    "[--fit-audio]\n"
	    "[--sheet] [--replace] [--json]",
	.summary = "Animate a face with a visual track: numbered PNG frames, "
	    "a Y4M or an MP4 video, or mouth cues.",
	.options = render_options,
	.exec = cmd_render_exec,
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
parse_args(int argc, char **argv, struct render_request *a)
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
			a->cues = strcmp(p.arg, "cues") == 0;
			if (!a->cues && render_format_parse(p.arg,
			    &a->format) != 0) {
				cmd_usage(cmd, "--format is png, y4m, mp4 or "
				    "cues");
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
cmd_render_exec(struct cmd_ctx *ctx, int argc, char **argv)
{
	struct render_request a;
	struct render_made made;
	struct progress_bar bar;
	struct cmd_stop stop;
	struct averr err;
	char ffmpeg[4096];
	int rc;

	if (parse_args(argc, argv, &a) != 0)
		return CMD_USAGE;
	if (a.format == RENDER_MP4 &&
	    mp4_find_ffmpeg(ffmpeg, sizeof ffmpeg, &err) != 0)
		return cmd_error(&cmd_render_entry, &err);
	/* A dead ffmpeg must make a write fail, not kill avanim. */
	signal(SIGPIPE, SIG_IGN);
	progress_bar_init(&bar, stderr);
	a.progress = cmd_progress;
	a.progress_ctx = &bar;
	cmd_stop_begin(&stop);
	rc = app_render(ctx->db_path, &a, &made, &err);
	cmd_stop_end(&stop);
	progress_bar_end(&bar);
	run_note_print(cmd_render_entry.name, made.note);
	cmd_warn_bad_frames(&cmd_render_entry, made.out.bad, made.out.nbad);
	if (rc == 0)
		print_result(&made.out.e, &made.out.res, made.out.bad,
		    made.out.nbad, a.json);
	free(made.out.bad);
	return rc == 0 ? CMD_OK : cmd_error(&cmd_render_entry, &err);
}
