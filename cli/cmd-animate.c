/* cmd-animate.c: avanim animate: sound files straight to a video or mouth cues. */
#include "config.h"

#include <signal.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "animate.h"
#include "cmd.h"
#include "cue-opts.h"
#include "import.h"
#include "json.h"
#include "look-opts.h"
#include "mp4.h"
#include "progress.h"

static int cmd_animate_exec(struct cmd_ctx *, int, char **);

enum { OPT_FACE = CUE_OPT_NEXT, OPT_MODEL, OPT_TEXT, OPT_TEXT_FILE,
    OPT_FORMAT, OPT_NAME, OPT_REPLACE, OPT_SHEET, OPT_PS_MODEL, OPT_JSON,
    OPT_LANG, OPT_ALIGN };

static const struct optdef animate_options[] = {
	{ "output", 'o', "DIR", "the folder to write (made when missing)" },
	{ "face", OPT_FACE, "FACE", "the face to animate (default the demo's "
	    "drawn mouth)" },
	{ "model", OPT_MODEL, "M", "phonetic (phones recognised by "
	    "PocketSphinx), a trained run, or auto (the one of them that best "
	    "fits the take's sound); default the newest run trained on a "
	    "phonetic set, else phonetic" },
	{ "text", OPT_TEXT, "WORDS", "phonetic: the words said (one sound "
	    "file), aligned to the sound" },
	{ "text-file", OPT_TEXT_FILE, "F", "the same from a file (several "
	    "sound files: a line each)" },
	{ "lang", OPT_LANG, "CODE", "with --text: the language (an eSpeak NG "
	    "voice: de, fi, ...), aligned by eSpeak NG and DTW" },
	{ "align", OPT_ALIGN, "HOW", "with --text: pocketsphinx (English's "
	    "default) or dtw" },
	{ "format", OPT_FORMAT, "F", "mp4 (video.mp4 with the sound, the "
	    "default), png, y4m, or mouth cues: cues (Rhubarb's cues.tsv, "
	    "cues.json, and track.json), moho (cues.dat), visemes "
	    "(visemes.csv, visemes.json), live2d (mouth.motion3.json) or "
	    "blender (shapekeys.json)" },
	{ "name", OPT_NAME, "SET", "keep the set made from the sound under "
	    "this name" },
	{ "replace", OPT_REPLACE, NULL, "remove the output files already in "
	    "the folder (an earlier export's), and let --name replace a set of "
	    "that name" },
	{ "sheet", OPT_SHEET, NULL, "also write sheet.png (cues: each mouth "
	    "shape on the face)" },
	LOOK_OPTIONS,
	{ "crop", LOOK_OPT_CROP, "mouth|X,Y,W,H", "frames of only that part "
	    "of the face: the mouth with a margin, or the box given (0-based "
	    "pixels of the face, before --zoom or --size); sides rounded up to "
	    "even" },
	CUE_OPTIONS,
	{ "fps", CUE_OPT_FPS, "RATE", "cues: their frames a second (default "
	    "the track's, 30)" },
	{ "ps-model", OPT_PS_MODEL, "DIR", "the PocketSphinx en-us model "
	    "(default the Debian package's)" },
	{ "json", OPT_JSON, NULL, "print what was made as JSON" },
	{ NULL, 0, NULL, NULL }
};

const struct cmd_entry cmd_animate_entry = {
	.name = "animate",
	.usage = "SOUND... -o DIR [--face FACE] [--model RUN|phonetic|auto] "
	    "[--text WORDS | --text-file F]\n"
	    "[--lang CODE] [--align pocketsphinx|dtw] "
	    "[--format mp4|png|y4m|cues|moho|visemes|live2d|blender] "
	    "[--name SET]\n[--replace] [--sheet] " LOOK_OPTIONS_USAGE
	    " [--crop mouth|X,Y,W,H]\n"
	    CUE_OPTIONS_USAGE " [--fps RATE] [--ps-model DIR] [--json]",
	.summary = "From sound files straight to a video with their sound, "
	    "or to mouth cues.",
	.options = animate_options,
	.exec = cmd_animate_exec,
};

struct animate_args {
	struct animate_opts o;
	const char *text, *text_file;
	int json;
};

/* The option's word as one of the formats; -1 after a usage error. */
static int
parse_format(const char *arg, struct animate_opts *o)
{
	struct averr err;

	if (cue_format_arg(arg, &o->cues, &o->format, &err) != 0) {
		cmd_usage(&cmd_animate_entry, err.msg);
		return -1;
	}
	return 0;
}

/* Whether the arguments go together; -1 after a usage error. */
static int
check_args(const struct animate_args *a)
{
	const char *why = NULL;
	struct averr err;

	if (a->o.nfiles < 1)
		why = "animate takes one or more sound files";
	else if (a->o.dir == NULL)
		why = "-o DIR is required";
	else if (a->text != NULL && a->text_file != NULL)
		why = "--text or --text-file, not both";
	else if ((a->o.lang || a->o.align) && !a->text && !a->text_file)
		why = "--lang and --align align the words said: give --text "
		    "or --text-file";
	else if (import_check_align(a->o.lang, a->o.align, &err) != 0)
		why = err.msg;
	else if (a->text != NULL && a->o.nfiles > 1)
		why = "--text is for one sound file; give several a "
		    "--text-file with a line each";
	else if (a->o.set_name != NULL && (a->o.set_name[0] == '\0' ||
	    strlen(a->o.set_name) > 200 ||
	    strpbrk(a->o.set_name, " \t\n:") != NULL))
		why = "--name must be 1 to 200 characters without spaces or "
		    "':'";
	if (why == NULL)
		return 0;
	cmd_usage(&cmd_animate_entry, why);
	return -1;
}

static int
parse_args(int argc, char **argv, struct animate_args *a)
{
	struct cmd_parse p;
	struct averr err;
	int c, rc = 0;

	memset(a, 0, sizeof *a);
	a->o.format = RENDER_MP4;
	look_args_init(&a->o.look);
	cmd_parse_init(&p, &cmd_animate_entry, argc, argv);
	while (rc == 0 && (c = cmd_getopt(&p)) != -1) {
		int taken = look_args_parse(&a->o.look, c, p.arg, &err);

		if (taken > 0)
			taken = cue_args_parse(&a->o.cue_timing, c, p.arg,
			    &err);

		if (taken < 0) {
			cmd_usage(&cmd_animate_entry, err.msg);
			return -1;
		}
		if (taken == 0)
			continue;
		switch (c) {
		case 'o': a->o.dir = p.arg; break;
		case OPT_FACE: a->o.face = p.arg; break;
		case OPT_MODEL: a->o.model = p.arg; break;
		case OPT_TEXT: a->text = p.arg; break;
		case OPT_TEXT_FILE: a->text_file = p.arg; break;
		case OPT_NAME: a->o.set_name = p.arg; break;
		case OPT_REPLACE: a->o.replace = 1; break;
		case OPT_SHEET: a->o.sheet = 1; break;
		case OPT_PS_MODEL: a->o.ps_model = p.arg; break;
		case OPT_LANG: a->o.lang = p.arg; break;
		case OPT_ALIGN: a->o.align = p.arg; break;
		case OPT_JSON: a->json = 1; break;
		case OPT_FORMAT: rc = parse_format(p.arg, &a->o); break;
		default: return -1;
		}
	}
	if (rc != 0)
		return -1;
	if (look_args_check(&a->o.look, &err) != 0) {
		cmd_usage(&cmd_animate_entry, err.msg);
		return -1;
	}
	a->o.nfiles = p.nargs;
	a->o.files = (const char *const *)p.args;
	return check_args(a);
}

static void
print_result(const struct animate_result *r, int as_json)
{
	struct json j;
	char name[40];

	snprintf(name, sizeof name, "export-%lld", (long long)r->export_id);
	if (!as_json) {
		printf("%-12s %zu frames  %d x %d  %s  %g fps  %.2f s of sound  "
		    "model %s  %s\n", name, r->frames, r->width, r->height,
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
cmd_animate_exec(struct cmd_ctx *ctx, int argc, char **argv)
{
	struct animate_args a;
	struct animate_result res;
	struct progress_bar bar;
	struct cmd_stop stop;
	struct averr err;
	char ffmpeg[4096];
	int rc;

	if (parse_args(argc, argv, &a) != 0)
		return CMD_USAGE;
	if (!a.o.cues && a.o.format == RENDER_MP4 &&
	    mp4_find_ffmpeg(ffmpeg, sizeof ffmpeg, &err) != 0)
		return cmd_error(&cmd_animate_entry, &err);
	a.o.text = a.text;
	a.o.text_file = a.text_file;
	/* A dead ffmpeg must make a write fail, not kill avanim. */
	signal(SIGPIPE, SIG_IGN);
	progress_bar_init(&bar, stderr);
	/* SIGINT or SIGTERM stop the render after the frame it is on; what
	 * it wrote is removed and its export forgotten. */
	a.o.progress = cmd_progress;
	a.o.progress_ctx = &bar;
	cmd_stop_begin(&stop);
	rc = app_animate(ctx->db_path, &a.o, &res, &err);
	cmd_stop_end(&stop);
	progress_bar_end(&bar);
	if (rc != 0)
		return cmd_error(&cmd_animate_entry, &err);
	print_result(&res, a.json);
	return CMD_OK;
}
