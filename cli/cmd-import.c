/* cmd-import.c: avanim import mat|csv|wav|cues|face: bring data into the store. */
#include "config.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "cmd.h"
#include "face.h"
#include "featureset.h"
#include "frontend.h"
#include "import.h"
#include "meshfit.h"
#include "mouthfind.h"
#include "progress.h"
#include "table.h"
#include "text.h"

static int cmd_import_run(struct cmd_ctx *, void *, int, char **);

/* A wav option: given, it says so in wav_opts. */
#define WAV_OPT .seen = 1 + offsetof(struct import_opts, wav_opts)

/* --silence T1,T2. */
static int
silence_option(void *dest, const struct optdef *o, const char *arg,
    struct averr *err)
{
	double *out = dest;
	char *end;

	(void)o;
	out[0] = strtod(arg, &end);
	if (end != arg && *end == ',') {
		const char *b = end + 1;

		out[1] = strtod(b, &end);
		if (end != b && *end == '\0')
			return 0;
	}
	return averr_set(err, "--silence takes two numbers, T1,T2");
}

/* --track phonetic, the only kind. */
static int
track_option(void *dest, const struct optdef *o, const char *arg,
    struct averr *err)
{
	(void)o;
	if (strcmp(arg, "phonetic") != 0)
		return averr_set(err, "--track is phonetic");
	*(const char **)dest = arg;
	return 0;
}

/* --window SECONDS: above 0, at most 1. */
static int
window_option(void *dest, const struct optdef *o, const char *arg,
    struct averr *err)
{
	double *w = dest;

	if (optdef_parse_double("--window", arg, w, err) != 0)
		return -1;
	if (*w <= 0 || *w > 1)
		return averr_set(err, "--window must be above 0 and at most 1 "
		    "second");
	(void)o;
	return 0;
}

/* --cmn none|recording|causal. */
static int
cmn_option(void *dest, const struct optdef *o, const char *arg,
    struct averr *err)
{
	int *cmn = dest;

	(void)o;
	*cmn = frontend_cmn_parse(arg);
	if (*cmn < 0)
		return averr_set(err, "--cmn is none, recording or causal");
	return 0;
}

/* --floor DBFS, from -200 to 0; the request's has_floor set too. */
static int
floor_option(void *dest, const struct optdef *o, const char *arg,
    struct averr *err)
{
	struct import_opts *io = dest;

	(void)o;
	if (optdef_parse_double("--floor", arg, &io->floor, err) != 0)
		return -1;
	if (io->floor < -200 || io->floor > 0)
		return averr_set(err, "--floor is from -200 to 0 dBFS");
	io->has_floor = 1;
	return 0;
}

/* --raw RATE,FORMAT,CHANNELS; the request's has_raw set too. */
static int
raw_option(void *dest, const struct optdef *o, const char *arg,
    struct averr *err)
{
	struct import_opts *io = dest;

	(void)o;
	if (audio_raw_parse(arg, &io->raw, err) != 0)
		return -1;
	io->has_raw = 1;
	return 0;
}

static const struct optdef import_options[] = {
	OPT_STRING(0, "name", "NAME", struct import_opts, name, "the name (for "
	    "mat, the prefix of NAME/train, NAME/validate, NAME/test)",
	    .flags = OPTDEF_REQUIRED),
	OPT_STRING(0, "audio", "FILE", struct import_opts, audio, "csv: audio "
	    "features, one row per frame; cues: the sound the cues are for"),
	OPT_STRING(0, "visual", "FILE", struct import_opts, visual, "csv, wav: "
	    "visual features (w,h1,h2), one row per frame"),
	OPT_CALLBACK(0, "silence", "T1,T2", struct import_opts, silence,
	    silence_option, 0, "csv, wav: the silence model thresholds (wav: "
	    "estimated when not given)",
	    .seen = 1 + offsetof(struct import_opts, has_silence)),
	OPT_STRING(0, "labels", "STRING", struct import_opts, labels, "wav: "
	    "utterance labels, one character each, cycling (1234567890)",
	    WAV_OPT),
	OPT_INT(0, "coeffs", "N", struct import_opts, coeffs, 2, 64, "wav: "
	    "cepstral coefficients a frame (default 12)", WAV_OPT),
	OPT_INT(0, "context", "N", struct import_opts, context, 0, 10, "wav: "
	    "frames of context on each side (default 2)", WAV_OPT),
	OPT_CALLBACK(0, "window", "SECONDS", struct import_opts, window,
	    window_option, 0, "wav: the analysis window (default twice the "
	    "hop, 1/15 s at 30 fps)", WAV_OPT),
	OPT_CALLBACK(0, "cmn", "HOW", struct import_opts, cmn, cmn_option, 0,
	    "wav: cepstral mean normalisation, recording (default), none, or "
	    "causal (a running mean over 3 s, as live makes it)",
	    WAV_OPT),
	/* name is the first member: floor_option gets the whole request */
	OPT_CALLBACK(0, "floor", "DBFS", struct import_opts, name,
	    floor_option, 0, "wav: frames whose energy is at or under DBFS "
	    "are silence (default -55)", WAV_OPT),
	OPT_CALLBACK(0, "raw", "RATE,FORMAT,CHANNELS", struct import_opts, name,
	    raw_option, 0, "wav: the files are raw PCM without a header, "
	    "little-endian: FORMAT u8, s16, s24, s32, f32 or f64", WAV_OPT),
	OPT_CALLBACK(0, "track", "phonetic", struct import_opts, track,
	    track_option, 0, "wav: make the visual track from the phones "
	    "PocketSphinx recognises", WAV_OPT),
	OPT_STRING(0, "text", "WORDS", struct import_opts, text, "wav, with "
	    "--track phonetic: the words said, aligned to the sound", WAV_OPT),
	OPT_STRING(0, "text-file", "F", struct import_opts, text_file, "the "
	    "same from a file (several sound files: a line each)", WAV_OPT),
	OPT_STRING(0, "ps-model", "DIR", struct import_opts, ps_model, "the "
	    "PocketSphinx en-us model (default the Debian package's)",
	    WAV_OPT),
	OPT_STRING(0, "lang", "CODE", struct import_opts, lang, "wav, with "
	    "--text: the language (an eSpeak NG voice: de, fi, ...), aligned "
	    "by eSpeak NG and DTW", WAV_OPT),
	OPT_STRING(0, "align", "HOW", struct import_opts, align, "wav, with "
	    "--text: pocketsphinx (English's default) or dtw", WAV_OPT),
	OPT_NUMBER_SEEN(0, "fps", "RATE", struct import_opts, fps, has_fps,
	    0, 1000, "frames a second (default 30; cues: also the rate a "
	    ".dat counts in, there 24 by default, as Rhubarb and Papagayo-NG "
	    "write it; shape keys are at their own)"),
	OPT_STRING(0, "image", "FILE", struct import_opts, image, "face: the "
	    "neutral image, PNG or JPEG, turned upright by its EXIF "
	    "orientation"),
	OPT_STRING(0, "mesh", "FILE", struct import_opts, mesh, "face: the "
	    "triangle mesh (with --fit: the template to place)"),
	OPT_STRING(0, "fit", "X1,Y1,X2,Y2|auto", struct import_opts, fit,
	    "face: place the template mesh (default the demo's drawn mouth) "
	    "by the mouth corners, 0-based pixels, or by the mouth found in "
	    "the image (auto)"),
	OPT_STRING(0, "inner", "TOP,BOTTOM", struct import_opts, inner, "face, "
	    "with --fit: the y of the inner edges of the lips at the middle, "
	    "for a mouth open at rest"),
	OPT_STRING(0, "lips", "TOP,BOTTOM", struct import_opts, lips, "face, "
	    "with --fit: the y of the outer edge of the upper and lower lip "
	    "at the middle"),
	OPT_STRING(0, "rig", "FILE", struct import_opts, rig, "face: a rig "
	    "file (default: the ece417 rig for a 33-vertex mesh)"),
	OPT_FLAG(0, "replace", struct import_opts, replace, "replace an "
	    "object of the same name"),
	OPT_END
};

static void
import_init(void *request)
{
	import_opts_default(request);
}

const struct cmd_entry cmd_import_entry = {
	.name = "import",
	.operands = "mat FILE | csv | wav FILE... | cues FILE | face",
	.summary = "Import feature sets from a MAT-file, CSV files, speech "
	    "recordings or another tool's mouth cues, or a face from an image "
	    "and a mesh.",
	.options = import_options,
	.request_size = sizeof(struct import_opts),
	.request_init = import_init,
	.run = cmd_import_run,
};

/* avanim import wav: audio features from speech recordings. */
static int
import_wav(struct cmd_ctx *ctx, const struct import_opts *o)
{
	struct import_opts wo;
	struct featureset fs;
	struct progress_bar bar;
	struct cmd_stop stop;
	struct averr err;
	int rc;

	if (o->nfiles < 1)
		return cmd_usage(&cmd_import_entry, "import wav takes one or "
		    "more sound files");
	if (o->audio || o->image || o->mesh || o->rig || o->fit || o->lips ||
	    o->inner)
		return cmd_usage(&cmd_import_entry, "--audio, --image, --mesh "
		    "and --rig are not for import wav");
	if (o->labels != NULL && (o->labels[0] == '\0' ||
	    strlen(o->labels) > 1000))
		return cmd_usage(&cmd_import_entry, "--labels takes 1 to 1000 "
		    "characters");
	if (o->track != NULL && o->visual != NULL)
		return cmd_usage(&cmd_import_entry, "--visual and --track "
		    "phonetic both give the visual track: choose one");
	if (o->track == NULL && (o->text || o->text_file || o->ps_model ||
	    o->lang || o->align))
		return cmd_usage(&cmd_import_entry, "--text, --text-file, "
		    "--ps-model, --lang and --align go with --track phonetic");
	if (import_check_align(o->lang, o->align, &err) != 0)
		return cmd_usage(&cmd_import_entry, err.msg);
	if ((o->lang || o->align) && !o->text && !o->text_file)
		return cmd_usage(&cmd_import_entry, "--lang and --align align "
		    "the words said: give --text or --text-file");
	if (o->text != NULL && o->text_file != NULL)
		return cmd_usage(&cmd_import_entry, "--text or --text-file, "
		    "not both");
	if (o->text != NULL && o->nfiles > 1)
		return cmd_usage(&cmd_import_entry, "--text is for one sound "
		    "file; give several a --text-file with a line each");
	/* a bar while the sound is analysed and its phones placed (minutes
	 * for a long take); SIGINT or SIGTERM stop it, storing nothing */
	wo = *o;
	progress_bar_init(&bar, stderr);
	wo.progress = cmd_progress;
	wo.progress_ctx = &bar;
	cmd_stop_begin(&stop);
	rc = app_import_wav(ctx->db_path, &wo, &fs, &err);
	cmd_stop_end(&stop);
	progress_bar_end(&bar);
	if (rc != 0)
		return cmd_error(&cmd_import_entry, &err);
	table_put_padded(stdout, fs.name, 24);
	printf(" %6zu frame%s  audio %zu x %zu  visual %zu x %zu  "
	    "%d utterance%s  silence %.6g,%.6g  %zu speech frame%s, %zu "
	    "under %g dBFS\n", fs.audio.rows, text_plural(fs.audio.rows),
	    fs.audio.rows, fs.audio.cols, fs.visual.rows, fs.visual.cols,
	    fs.nsegs, text_plural(fs.nsegs), fs.silence[0], fs.silence[1],
	    featureset_speech_frames(&fs),
	    text_plural(featureset_speech_frames(&fs)),
	    featureset_quiet_frames(&fs), fs.fe.floor_dbfs);
	featureset_free(&fs);
	return CMD_OK;
}

/* avanim import cues: another tool's mouth cues as a visual track. */
static int
import_cues(struct cmd_ctx *ctx, const struct import_opts *o)
{
	struct featureset fs;
	struct averr err;

	if (o->nfiles != 1)
		return cmd_usage(&cmd_import_entry, "import cues takes one cue "
		    "file");
	if (o->visual || o->image || o->mesh || o->rig || o->fit || o->lips ||
	    o->has_silence)
		return cmd_usage(&cmd_import_entry, "import cues takes --name, "
		    "--audio, --fps and --replace");
	if (app_import_cues(ctx->db_path, o, &fs, &err) != 0)
		return cmd_error(&cmd_import_entry, &err);
	table_put_padded(stdout, fs.name, 24);
	printf(" %6zu frame%s  visual %zu x %zu  %s  %g fps\n",
	    fs.visual.rows, text_plural(fs.visual.rows), fs.visual.rows,
	    fs.visual.cols, o->audio != NULL ?
	    "with its sound" : "no sound", fs.fps);
	featureset_free(&fs);
	return CMD_OK;
}

static void
print_set_line(const struct featureset *fs)
{
	table_put_padded(stdout, fs->name, 24);
	printf(" %6zu frame%s  audio %zu x %zu  visual %zu x %zu  "
	    "%d utterance%s\n", fs->audio.rows, text_plural(fs->audio.rows),
	    fs->audio.rows, fs->audio.cols, fs->visual.rows, fs->visual.cols,
	    fs->nsegs, text_plural(fs->nsegs));
}

static int
import_mat(struct cmd_ctx *ctx, const struct import_opts *o)
{
	struct featureset fs[3];
	struct averr err;

	if (o->nfiles != 1)
		return cmd_usage(&cmd_import_entry, "import mat takes one "
		    "MAT-file");
	if (o->audio || o->visual || o->image || o->mesh || o->rig || o->fit ||
	    o->lips || o->inner || o->has_silence)
		return cmd_usage(&cmd_import_entry, "import mat takes only "
		    "--name, --fps and --replace");
	if (app_import_mat(ctx->db_path, o, fs, &err) != 0)
		return cmd_error(&cmd_import_entry, &err);
	for (int k = 0; k < 3; k++) {
		print_set_line(&fs[k]);
		featureset_free(&fs[k]);
	}
	return CMD_OK;
}

static int
import_csv(struct cmd_ctx *ctx, const struct import_opts *o)
{
	struct featureset fs;
	struct averr err;

	if (o->audio == NULL)
		return cmd_usage(&cmd_import_entry, "import csv: --audio FILE "
		    "is missing");
	if (o->nfiles != 0)
		return cmd_usage(&cmd_import_entry, "import csv takes no file "
		    "arguments: give the files with --audio and --visual");
	if (o->image || o->mesh || o->rig || o->fit || o->lips || o->inner)
		return cmd_usage(&cmd_import_entry, "--image, --mesh and --rig "
		    "are for import face");
	if (app_import_csv(ctx->db_path, o, &fs, &err) != 0)
		return cmd_error(&cmd_import_entry, &err);
	print_set_line(&fs);
	featureset_free(&fs);
	return CMD_OK;
}

/* --fit auto: the corners and lips found in the image, said on
 * standard output with how to correct them. */
static void
print_found(const struct import_found *fd)
{
	const struct mouth_found *m = &fd->m;
	const struct fit_target *t = &fd->target;

	printf("found: face %d,%d %dx%d  corners %.0f,%.0f %.0f,%.0f  lips "
	    "%.0f,%.0f", m->face[0], m->face[1], m->face[2], m->face[3],
	    m->corner[0], m->corner[1], m->corner[2], m->corner[3],
	    m->lips[0], m->lips[1]);
	if (m->has_inner)
		printf("  open %.0f,%.0f", m->inner[0], m->inner[1]);
	printf("  confidence %.2f\n", m->confidence);
	if (fd->thickened)
		printf("(the %s lip%s, thinner than the template's lips can "
		    "take, placed at %.0f,%.0f)\n", fd->thickened == 3 ?
		    "upper and lower" : fd->thickened == 1 ? "upper" : "lower",
		    fd->thickened == 3 ? "s" : "", t->lips[0], t->lips[1]);
	printf("(if it is off: --fit %.0f,%.0f,%.0f,%.0f --lips %.0f,%.0f",
	    m->corner[0], m->corner[1], m->corner[2], m->corner[3],
	    t->lips[0], t->lips[1]);
	if (t->has_inner)
		printf(" --inner %.0f,%.0f", t->inner[0], t->inner[1]);
	printf(" with the right pixels)\n");
}

static int
import_face(struct cmd_ctx *ctx, const struct import_opts *o)
{
	struct fit_target target;
	struct import_found found;
	struct face f;
	struct averr err;
	int rc;

	if (o->nfiles != 0 || o->image == NULL ||
	    (o->mesh == NULL && o->fit == NULL))
		return cmd_usage(&cmd_import_entry, "import face takes --image "
		    "IMG and --mesh MESH or --fit X1,Y1,X2,Y2");
	if (o->audio || o->visual || o->has_silence)
		return cmd_usage(&cmd_import_entry, "--audio, --visual and "
		    "--silence are for import csv");
	memset(&target, 0, sizeof target);
	if (o->lips != NULL && o->fit == NULL)
		return cmd_usage(&cmd_import_entry, "--lips needs --fit");
	if (o->fit != NULL && strcmp(o->fit, "auto") != 0 &&
	    meshfit_parse_numbers(o->fit, target.corner, 4) != 0)
		return cmd_usage(&cmd_import_entry, "--fit takes the mouth "
		    "corners as X1,Y1,X2,Y2 (pixels), or auto");
	if (o->lips != NULL && meshfit_parse_numbers(o->lips, target.lips,
	    2) != 0)
		return cmd_usage(&cmd_import_entry, "--lips takes TOP,BOTTOM "
		    "(pixels)");
	target.has_lips = o->lips != NULL;
	if (o->inner != NULL && o->fit == NULL)
		return cmd_usage(&cmd_import_entry, "--inner needs --fit");
	if (o->inner != NULL && meshfit_parse_numbers(o->inner, target.inner,
	    2) != 0)
		return cmd_usage(&cmd_import_entry, "--inner takes TOP,BOTTOM "
		    "(pixels)");
	target.has_inner = o->inner != NULL;
	rc = app_import_face(ctx->db_path, o, &target, &found, &f, &err);
	if (found.found)
		print_found(&found);
	if (rc != 0)
		return cmd_error(&cmd_import_entry, &err);
	table_put_padded(stdout, f.name, 24);
	printf(" %d x %d %s  %d vertices  %d triangles  rig %s  scale "
	    "%.4g\n", f.image.width, f.image.height,
	    f.image.channels == 1 ? "gray" : "RGB", f.mesh.nverts,
	    f.mesh.ntris, face_rig_kind(&f), f.scale);
	face_free(&f);
	return CMD_OK;
}

/* --- dispatch ------------------------------------------------------- */

static const struct {
	const char *kind;
	int (*run)(struct cmd_ctx *, const struct import_opts *);
} import_kinds[] = {
	{ "mat", import_mat },
	{ "csv", import_csv },
	{ "wav", import_wav },
	{ "cues", import_cues },
	{ "face", import_face },
};

static int
cmd_import_run(struct cmd_ctx *ctx, void *request, int nargs, char **args)
{
	struct import_opts *o = request;
	struct averr nerr;

	if (nargs < 1)
		return cmd_usage(&cmd_import_entry, "what to import? mat, csv, "
		    "wav, cues or face");
	for (size_t k = 0; k < sizeof import_kinds / sizeof import_kinds[0];
	    k++) {
		if (strcmp(args[0], import_kinds[k].kind) != 0)
			continue;
		o->nfiles = nargs - 1;
		o->files = args + 1;
		if (o->name == NULL)
			return cmd_usage(&cmd_import_entry, "--name is "
			    "required");
		if (name_check(o->name, "--name", &nerr) != 0)
			return cmd_usage(&cmd_import_entry, nerr.msg);
		/* the sets' names are made from it: one line is enough */
		if (name_parts_check(o->name, "--name", &nerr) != 0) {
			cmd_error(&cmd_import_entry, &nerr);
			return CMD_USAGE;
		}
		if (o->wav_opts && import_kinds[k].run != import_wav)
			return cmd_usage(&cmd_import_entry, "--labels, --coeffs, "
			    "--context, --window, --cmn, --floor, --raw, "
			    "--track, --text, --text-file, --lang, --align and "
			    "--ps-model are for import wav");
		return import_kinds[k].run(ctx, o);
	}
	return cmd_usage(&cmd_import_entry, "unknown kind of import (mat, csv, "
	    "wav, cues or face)");
}
