/* cmd-import.c: avanim import mat|csv|wav|cues|face: bring data into the store. */
#include "config.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "cmd.h"
#include "csv.h"
#include "face.h"
#include "featureset.h"
#include "frontend.h"
#include "fileio.h"
#include "import.h"
#include "matfile.h"
#include "meshfit.h"
#include "mouthfind.h"
#include "mouth.h"
#include "rig.h"
#include "store.h"
#include "store-face.h"
#include "store-set.h"
#include "text.h"

static int cmd_import_exec(struct cmd_ctx *, int, char **);

enum { OPT_NAME = OPTDEF_LONG_ONLY, OPT_AUDIO, OPT_VISUAL, OPT_SILENCE,
    OPT_FPS, OPT_IMAGE, OPT_MESH, OPT_RIG, OPT_REPLACE, OPT_LABELS,
    OPT_COEFFS, OPT_CONTEXT, OPT_WINDOW, OPT_FIT, OPT_LIPS, OPT_CMN, OPT_FLOOR,
    OPT_TRACK, OPT_TEXT, OPT_TEXT_FILE, OPT_PS_MODEL, OPT_INNER, OPT_LANG,
    OPT_ALIGN };

static const struct optdef import_options[] = {
	{ "name", OPT_NAME, "NAME", "the name (for mat, the prefix of "
	    "NAME/train, NAME/validate, NAME/test)" },
	{ "audio", OPT_AUDIO, "FILE", "csv: audio features, one row per "
	    "frame; cues: the sound the cues are for" },
	{ "visual", OPT_VISUAL, "FILE", "csv, wav: visual features (w,h1,h2), "
	    "one row per frame" },
	{ "silence", OPT_SILENCE, "T1,T2", "csv, wav: the silence model "
	    "thresholds (wav: estimated when not given)" },
	{ "labels", OPT_LABELS, "STRING", "wav: utterance labels, one "
	    "character each, cycling (1234567890)" },
	{ "coeffs", OPT_COEFFS, "N", "wav: cepstral coefficients a frame "
	    "(default 12)" },
	{ "context", OPT_CONTEXT, "N", "wav: frames of context on each side "
	    "(default 2)" },
	{ "window", OPT_WINDOW, "SECONDS", "wav: the analysis window (default "
	    "twice the hop, 1/15 s at 30 fps)" },
	{ "cmn", OPT_CMN, "HOW", "wav: cepstral mean normalisation, "
	    "recording (default), none, or causal (a running mean over 3 s, "
	    "as live makes it)" },
	{ "floor", OPT_FLOOR, "DBFS", "wav: frames whose energy is at or "
	    "under DBFS are silence (default -55)" },
	{ "track", OPT_TRACK, "phonetic", "wav: make the visual track from the "
	    "phones PocketSphinx recognises" },
	{ "text", OPT_TEXT, "WORDS", "wav, with --track phonetic: the words "
	    "said, aligned to the sound" },
	{ "text-file", OPT_TEXT_FILE, "F", "the same from a file (several "
	    "sound files: a line each)" },
	{ "ps-model", OPT_PS_MODEL, "DIR", "the PocketSphinx en-us model "
	    "(default the Debian package's)" },
	{ "lang", OPT_LANG, "CODE", "wav, with --text: the language (an "
	    "eSpeak NG voice: de, fi, ...), aligned by eSpeak NG and DTW" },
	{ "align", OPT_ALIGN, "HOW", "wav, with --text: pocketsphinx "
	    "(English's default) or dtw" },
	{ "fps", OPT_FPS, "RATE", "frames a second (default 30; cues: also "
	    "the rate a .dat counts in)" },
	{ "image", OPT_IMAGE, "FILE", "face: the neutral image, PNG or JPEG" },
	{ "mesh", OPT_MESH, "FILE", "face: the triangle mesh (with --fit: the "
	    "template to place)" },
	{ "fit", OPT_FIT, "X1,Y1,X2,Y2|auto", "face: place the template "
	    "mesh (default the demo's drawn mouth) by the mouth corners, "
	    "0-based pixels, or by the mouth found in the image (auto)" },
	{ "inner", OPT_INNER, "TOP,BOTTOM", "face, with --fit: the y of the "
	    "inner edges of the lips at the middle, for a mouth open at rest" },
	{ "lips", OPT_LIPS, "TOP,BOTTOM", "face, with --fit: the y of the "
	    "outer edge of the upper and lower lip at the middle" },
	{ "rig", OPT_RIG, "FILE", "face: a rig file (default: the ece417 rig "
	    "for a 33-vertex mesh)" },
	{ "replace", OPT_REPLACE, NULL, "replace an object of the same name" },
	{ NULL, 0, NULL, NULL }
};

const struct cmd_entry cmd_import_entry = {
	.name = "import",
	.usage = "mat FILE --name PREFIX [--fps RATE] [--replace]\n"
	    "csv --audio A.csv [--visual V.csv] --name NAME "
	    "[--silence T1,T2] [--fps RATE] [--replace]\n"
	    "wav FILE... --name NAME [--visual V.csv] [--labels STRING] "
	    "[--silence T1,T2] [--fps RATE] [--coeffs N] [--context N] "
	    "[--window SECONDS] [--cmn none|recording|causal] [--floor DBFS] "
	    "[--track phonetic [--text WORDS | --text-file F] "
	    "[--lang CODE] [--align pocketsphinx|dtw] [--ps-model DIR]] "
	    "[--replace]\n"
	    "cues FILE --name NAME [--audio SOUND] [--fps RATE] [--replace]\n"
	    "face --image IMG (--mesh MESH | --fit X1,Y1,X2,Y2|auto [--mesh "
	    "TEMPLATE]) [--lips TOP,BOTTOM] [--inner TOP,BOTTOM] --name NAME "
	    "[--rig FILE] "
	    "[--replace]",
	.summary = "Import feature sets from a MAT-file, CSV files, speech "
	    "recordings or another tool's mouth cues, or a face from an image "
	    "and a mesh.",
	.options = import_options,
	.exec = cmd_import_exec,
};

static int
parse_silence(const char *arg, double out[2])
{
	char *end;

	out[0] = strtod(arg, &end);
	if (end == arg || *end != ',')
		return -1;
	arg = end + 1;
	out[1] = strtod(arg, &end);
	return end == arg || *end != '\0' ? -1 : 0;
}

static int
parse_import_opts(int argc, char **argv, struct import_opts *o)
{
	struct cmd_parse p;
	struct averr nerr;
	long n;
	int c;

	import_opts_default(o);
	cmd_parse_init(&p, &cmd_import_entry, argc, argv);
	while ((c = cmd_getopt(&p)) != -1) {
		switch (c) {
		case OPT_NAME: o->name = p.arg; break;
		case OPT_AUDIO: o->audio = p.arg; break;
		case OPT_VISUAL: o->visual = p.arg; break;
		case OPT_IMAGE: o->image = p.arg; break;
		case OPT_MESH: o->mesh = p.arg; break;
		case OPT_RIG: o->rig = p.arg; break;
		case OPT_FIT: o->fit = p.arg; break;
		case OPT_LIPS: o->lips = p.arg; break;
		case OPT_INNER: o->inner = p.arg; break;
		case OPT_REPLACE: o->replace = 1; break;
		case OPT_LABELS:
			o->labels = p.arg;
			o->wav_opts = 1;
			break;
		case OPT_TRACK:
			if (strcmp(p.arg, "phonetic") != 0) {
				cmd_usage(&cmd_import_entry, "--track is "
				    "phonetic");
				return -1;
			}
			o->track = p.arg;
			o->wav_opts = 1;
			break;
		case OPT_TEXT: o->text = p.arg; o->wav_opts = 1; break;
		case OPT_LANG: o->lang = p.arg; o->wav_opts = 1; break;
		case OPT_ALIGN: o->align = p.arg; o->wav_opts = 1; break;
		case OPT_TEXT_FILE:
			o->text_file = p.arg;
			o->wav_opts = 1;
			break;
		case OPT_PS_MODEL:
			o->ps_model = p.arg;
			o->wav_opts = 1;
			break;
		case OPT_COEFFS:
			if (cmd_parse_long(&cmd_import_entry, "--coeffs", p.arg,
			    2, 64, &n) != 0)
				return -1;
			o->coeffs = (int)n;
			o->wav_opts = 1;
			break;
		case OPT_CONTEXT:
			if (cmd_parse_long(&cmd_import_entry, "--context",
			    p.arg, 0, 10, &n) != 0)
				return -1;
			o->context = (int)n;
			o->wav_opts = 1;
			break;
		case OPT_WINDOW:
			if (cmd_parse_double(&cmd_import_entry, "--window",
			    p.arg, &o->window) != 0)
				return -1;
			if (o->window <= 0 || o->window > 1) {
				cmd_usage(&cmd_import_entry, "--window must be "
				    "above 0 and at most 1 second");
				return -1;
			}
			o->wav_opts = 1;
			break;
		case OPT_CMN:
			o->cmn = frontend_cmn_parse(p.arg);
			if (o->cmn < 0) {
				cmd_usage(&cmd_import_entry, "--cmn is none, "
				    "recording or causal");
				return -1;
			}
			o->wav_opts = 1;
			break;
		case OPT_FLOOR:
			if (cmd_parse_double(&cmd_import_entry, "--floor",
			    p.arg, &o->floor) != 0)
				return -1;
			if (o->floor < -200 || o->floor > 0) {
				cmd_usage(&cmd_import_entry, "--floor is from -200 "
				    "to 0 dBFS");
				return -1;
			}
			o->has_floor = 1;
			o->wav_opts = 1;
			break;
		case OPT_FPS:
			if (cmd_parse_double(&cmd_import_entry, "--fps", p.arg,
			    &o->fps) != 0)
				return -1;
			if (o->fps <= 0 || o->fps > 1000) {
				cmd_usage(&cmd_import_entry, "--fps must be "
				    "above 0 and at most 1000");
				return -1;
			}
			break;
		case OPT_SILENCE:
			if (parse_silence(p.arg, o->silence) != 0) {
				cmd_usage(&cmd_import_entry, "--silence takes "
				    "two numbers, T1,T2");
				return -1;
			}
			o->has_silence = 1;
			break;
		default:
			return -1;
		}
	}
	o->nfiles = p.nargs;
	o->files = p.args;
	if (o->name == NULL) {
		cmd_usage(&cmd_import_entry, "--name is required");
		return -1;
	}
	if (name_check(o->name, "--name", &nerr) != 0) {
		cmd_usage(&cmd_import_entry, nerr.msg);
		return -1;
	}
	return 0;
}

/* avanim import wav: audio features from speech recordings. */
static int
import_wav(struct cmd_ctx *ctx, const struct import_opts *o)
{
	struct import_wav w;
	struct featureset *fs = &w.p.fs;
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
	memset(&w, 0, sizeof w);
	w.p.replace = o->replace;
	if (import_wav_set(o, fs, &w.sounds, &err) != 0)
		return cmd_error(&cmd_import_entry, &err);
	w.nsounds = o->nfiles;
	rc = import_in_one_transaction(ctx->db_path, import_put_wav, &w, &err);
	if (rc == 0)
		printf("%-24s %6zu frames  audio %zu x %zu  visual %zu x %zu  "
		    "%d utterances  silence %.6g,%.6g  %zu speech frames, %zu "
		    "under %g dBFS\n", fs->name, fs->audio.rows, fs->audio.rows,
		    fs->audio.cols, fs->visual.rows, fs->visual.cols,
		    fs->nsegs, fs->silence[0], fs->silence[1],
		    featureset_speech_frames(fs), featureset_quiet_frames(fs),
		    fs->fe.floor_dbfs);
	featureset_free(fs);
	import_sounds_free(w.sounds, w.nsounds);
	return rc == 0 ? CMD_OK : cmd_error(&cmd_import_entry, &err);
}

/* avanim import cues: another tool's mouth cues as a visual track. */
static int
import_cues(struct cmd_ctx *ctx, const struct import_opts *o)
{
	struct import_wav w;
	struct featureset *fs = &w.p.fs;
	struct averr err;
	int rc;

	if (o->nfiles != 1)
		return cmd_usage(&cmd_import_entry, "import cues takes one cue "
		    "file");
	if (o->visual || o->image || o->mesh || o->rig || o->fit || o->lips ||
	    o->has_silence)
		return cmd_usage(&cmd_import_entry, "import cues takes --name, "
		    "--audio, --fps and --replace");
	memset(&w, 0, sizeof w);
	w.p.replace = o->replace;
	if (import_cues_set(o, fs, &w.sounds, &err) != 0)
		return cmd_error(&cmd_import_entry, &err);
	w.nsounds = w.sounds != NULL ? 1 : 0;
	rc = import_in_one_transaction(ctx->db_path, import_put_wav, &w, &err);
	if (rc == 0)
		printf("%-24s %6zu frames  visual %zu x %zu  %s  %g fps\n",
		    fs->name, fs->visual.rows, fs->visual.rows,
		    fs->visual.cols, o->audio != NULL ? "with its sound" :
		    "no sound", fs->fps);
	featureset_free(fs);
	import_sounds_free(w.sounds, w.nsounds);
	return rc == 0 ? CMD_OK : cmd_error(&cmd_import_entry, &err);
}

static void
print_set_line(const struct featureset *fs)
{
	printf("%-24s %6zu frames  audio %zu x %zu  visual %s%zu x %zu  "
	    "%d utterances\n", fs->name, fs->audio.rows, fs->audio.rows,
	    fs->audio.cols, "", fs->visual.rows, fs->visual.cols, fs->nsegs);
}

/* --- mat ------------------------------------------------------------ */

struct mat_sets {
	struct featureset fs[3];
	int replace;
};

static int
put_sets(struct store *st, void *arg, struct averr *err)
{
	struct mat_sets *m = arg;

	for (int k = 0; k < 3; k++)
		if (store_set_put(st, &m->fs[k], m->replace, err) != 0)
			return -1;
	return 0;
}

static char *
join_name(const char *prefix, const char *suffix)
{
	size_t n = strlen(prefix) + strlen(suffix) + 2;
	char *s = malloc(n);

	if (s != NULL)
		snprintf(s, n, "%s/%s", prefix, suffix);
	return s;
}

static int
import_mat(struct cmd_ctx *ctx, const struct import_opts *o)
{
	static const char *const suffix[3] = { "train", "validate", "test" };
	static const char *const var[3] = { "av_train", "av_validate",
	    "testAudio" };
	struct matfile_av av;
	struct mat_sets sets;
	struct averr err;
	char sha[65];
	int rc = CMD_FAIL;

	if (o->nfiles != 1)
		return cmd_usage(&cmd_import_entry, "import mat takes one "
		    "MAT-file");
	if (o->audio || o->visual || o->image || o->mesh || o->rig || o->fit ||
	    o->lips || o->inner || o->has_silence)
		return cmd_usage(&cmd_import_entry, "import mat takes only "
		    "--name, --fps and --replace");
	if (matfile_read_av(o->files[0], &av, &err) != 0)
		return cmd_error(&cmd_import_entry, &err);
	if (sha256_file(o->files[0], sha, &err) != 0) {
		matfile_free(&av);
		return cmd_error(&cmd_import_entry, &err);
	}
	memset(&sets, 0, sizeof sets);
	sets.replace = o->replace;
	/* The matrices move into the sets, which free them. */
	sets.fs[0].audio = av.train_audio;
	sets.fs[0].visual = av.train_visual;
	sets.fs[1].audio = av.valid_audio;
	sets.fs[1].visual = av.valid_visual;
	sets.fs[2].audio = av.test_audio;
	for (int k = 0; k < 3; k++) {
		struct featureset *fs = &sets.fs[k];
		char prov[64];

		fs->name = join_name(o->name, suffix[k]);
		fs->source = strdup(o->files[0]);
		memcpy(fs->sha256, sha, sizeof sha);
		snprintf(prov, sizeof prov, "MAT-file variable %s", var[k]);
		fs->provenance = strdup(prov);
		fs->fps = o->fps;
		fs->has_silence = 1;
		fs->silence[0] = av.silence[0];
		fs->silence[1] = av.silence[1];
		if (fs->name == NULL || fs->source == NULL ||
		    fs->provenance == NULL) {
			averr_set(&err, "out of memory");
			goto out;
		}
		if (featureset_validate(fs, o->files[0], &err) != 0 ||
		    featureset_segment_default(fs, &err) != 0)
			goto out;
	}
	if (import_in_one_transaction(ctx->db_path, put_sets, &sets, &err) != 0)
		goto out;
	for (int k = 0; k < 3; k++)
		print_set_line(&sets.fs[k]);
	rc = CMD_OK;
out:
	if (rc != CMD_OK)
		cmd_error(&cmd_import_entry, &err);
	for (int k = 0; k < 3; k++)
		featureset_free(&sets.fs[k]);
	return rc;
}

/* --- csv ------------------------------------------------------------ */

static int
import_csv(struct cmd_ctx *ctx, const struct import_opts *o)
{
	struct import_set set;
	struct featureset *fs = &set.fs;
	struct averr err;
	char vsha[65] = "";
	char prov[512];
	int rc = CMD_FAIL;

	if (o->audio == NULL)
		return cmd_usage(&cmd_import_entry, "import csv: --audio FILE "
		    "is missing");
	if (o->nfiles != 0)
		return cmd_usage(&cmd_import_entry, "import csv takes no file "
		    "arguments: give the files with --audio and --visual");
	if (o->image || o->mesh || o->rig || o->fit || o->lips || o->inner)
		return cmd_usage(&cmd_import_entry, "--image, --mesh and --rig "
		    "are for import face");
	memset(&set, 0, sizeof set);
	set.replace = o->replace;
	if (csv_load(o->audio, &fs->audio, NULL, &err) != 0 ||
	    sha256_file(o->audio, fs->sha256, &err) != 0)
		goto out;
	if (o->visual != NULL) {
		if (import_load_visual(o->visual, &fs->visual, vsha,
		    &err) != 0)
			goto out;
		if (fs->visual.rows != fs->audio.rows) {
			averr_set(&err, "%s: %zu frames, but %s has %zu",
			    o->visual, fs->visual.rows, o->audio,
			    fs->audio.rows);
			goto out;
		}
	}
	if (o->has_silence && fs->audio.cols < 2) {
		averr_set(&err, "%s: a silence model needs at least 2 values "
		    "a row, the file has %zu", o->audio, fs->audio.cols);
		goto out;
	}
	fs->name = strdup(o->name);
	fs->source = strdup(o->audio);
	fs->fps = o->fps;
	fs->has_silence = o->has_silence;
	fs->silence[0] = o->silence[0];
	fs->silence[1] = o->silence[1];
	if (o->visual != NULL)
		snprintf(prov, sizeof prov, "CSV files: audio %s, visual %s "
		    "(sha256 %s)", o->audio, o->visual, vsha);
	else
		snprintf(prov, sizeof prov, "CSV file: audio %s", o->audio);
	fs->provenance = strdup(prov);
	if (featureset_validate(fs, o->audio, &err) != 0 ||
	    featureset_segment_default(fs, &err) != 0 ||
	    import_in_one_transaction(ctx->db_path, import_put_set, &set, &err) != 0)
		goto out;
	print_set_line(fs);
	rc = CMD_OK;
out:
	if (rc != CMD_OK)
		cmd_error(&cmd_import_entry, &err);
	featureset_free(fs);
	return rc;
}

/* --- face ----------------------------------------------------------- */

struct face_put {
	struct face face;
	int replace;
};

static int
put_face(struct store *st, void *arg, struct averr *err)
{
	struct face_put *p = arg;

	return store_face_put(st, &p->face, p->replace, err);
}

/* The mesh of the face: the file o->mesh, or with --fit and no --mesh
 * the demo's drawn mouth as the template. */
static int
load_face_mesh(struct face *f, const struct import_opts *o, struct averr *err)
{
	struct filebuf buf;
	int rc;

	if (o->mesh == NULL) {
		f->mesh_source = strdup("the demo's drawn mouth");
		return f->mesh_source == NULL ? averr_set(err, "out of memory") :
		    mouth_mesh(&f->mesh, err);
	}
	if (filebuf_read(&buf, o->mesh, FILE_MAX_BYTES, err) != 0)
		return -1;
	rc = mesh_parse(&f->mesh, buf.data, buf.size, o->mesh, err);
	sha256_hex(buf.data, buf.size, f->mesh_sha256);
	filebuf_free(&buf);
	f->mesh_source = strdup(o->mesh);
	if (rc == 0 && f->mesh_source == NULL)
		return averr_set(err, "out of memory");
	return rc;
}

/* The rig of the face: the file o->rig, or the ece417 rig for a mesh of
 * its 33 vertices. */
static int
load_face_rig(struct face *f, const struct import_opts *o, struct rig *rig,
    struct averr *err)
{
	struct filebuf buf;

	if (o->rig != NULL) {
		if (filebuf_read(&buf, o->rig, FILE_MAX_BYTES, err) != 0)
			return -1;
		f->rig = buf.data;
		if (rig_parse(rig, buf.data, buf.size, o->rig, err) != 0)
			return -1;
		return rig_check_mesh(rig, &f->mesh, o->rig, err);
	}
	if (f->mesh.nverts != FACE_ECE417_VERTICES)
		return averr_set(err, "%s: %d vertices, but the ece417 rig "
		    "needs %d: give a rig file with --rig", f->mesh_source,
		    f->mesh.nverts, FACE_ECE417_VERTICES);
	f->rig = strdup("ece417");
	rig_ece417(rig);
	return f->rig == NULL ? averr_set(err, "out of memory") : 0;
}

/* --fit: the template mesh placed on the image by the corners (and the
 * lips), its scale the ratio of the mouth widths. */
static int
fit_face_mesh(struct face *f, const struct import_opts *o,
    const struct fit_target *t, const struct rig *rig, struct averr *err)
{
	struct mesh fitted;
	double ratio;

	if (meshfit_place(&f->mesh, rig, t, f->image.width, f->image.height,
	    o->image, &fitted, &ratio, err) != 0)
		return -1;
	mesh_free(&f->mesh);
	f->mesh = fitted;
	f->scale = ratio;
	return rig_check_mesh(rig, &f->mesh, o->image, err);
}

/* --fit auto: the corners and lips found in the image (--lips, when
 * given, wins over the lips found), said on standard output with how to
 * correct them. */
static int
fit_face_auto(const struct face *f, const struct import_opts *o,
    struct fit_target *t, struct averr *err)
{
	struct mouth_found m;
	int thickened;

	if (mouthfind(&f->image, o->image, &m, err) != 0)
		return -1;
	mouthfind_target(&m, &f->mesh, t->has_lips, t, &thickened);
	if (m.has_inner && !t->has_inner) {
		t->has_inner = 1;
		memcpy(t->inner, m.inner, sizeof t->inner);
	}
	printf("found: face %d,%d %dx%d  corners %.0f,%.0f %.0f,%.0f  lips "
	    "%.0f,%.0f", m.face[0], m.face[1], m.face[2], m.face[3],
	    m.corner[0], m.corner[1], m.corner[2], m.corner[3], m.lips[0],
	    m.lips[1]);
	if (m.has_inner)
		printf("  open %.0f,%.0f", m.inner[0], m.inner[1]);
	printf("  confidence %.2f\n", m.confidence);
	if (thickened)
		printf("(the %s lip%s, thinner than the template's lips can "
		    "take, placed at %.0f,%.0f)\n", thickened == 3 ? "upper and "
		    "lower" : thickened == 1 ? "upper" : "lower",
		    thickened == 3 ? "s" : "", t->lips[0], t->lips[1]);
	printf("(if it is off: --fit %.0f,%.0f,%.0f,%.0f --lips %.0f,%.0f",
	    m.corner[0], m.corner[1], m.corner[2], m.corner[3], t->lips[0],
	    t->lips[1]);
	if (t->has_inner)
		printf(" --inner %.0f,%.0f", t->inner[0], t->inner[1]);
	printf(" with the right pixels)\n");
	return 0;
}

static int
import_face(struct cmd_ctx *ctx, const struct import_opts *o)
{
	struct face_put p;
	struct face *f = &p.face;
	struct fit_target target;
	struct rig rig;
	struct averr err;
	int rc = CMD_FAIL;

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
	face_init(f);
	memset(&rig, 0, sizeof rig);
	p.replace = o->replace;
	if (image_load(&f->image, o->image, &err) != 0 ||
	    sha256_file(o->image, f->sha256, &err) != 0 ||
	    load_face_mesh(f, o, &err) != 0 ||
	    load_face_rig(f, o, &rig, &err) != 0)
		goto out;
	if (o->fit != NULL && strcmp(o->fit, "auto") == 0 &&
	    fit_face_auto(f, o, &target, &err) != 0)
		goto out;
	/* A vertex outside the image means the image is too small for the
	 * mesh: the message names the image. */
	if (o->fit != NULL ? fit_face_mesh(f, o, &target, &rig, &err) != 0 :
	    mesh_check_fits(&f->mesh, f->image.width, f->image.height,
	    o->image, &err) != 0)
		goto out;
	f->name = strdup(o->name);
	f->source = strdup(o->image);
	if (f->name == NULL || f->source == NULL) {
		averr_set(&err, "out of memory");
		goto out;
	}
	if (import_in_one_transaction(ctx->db_path, put_face, &p, &err) != 0)
		goto out;
	printf("%-24s %d x %d %s  %d vertices  %d triangles  rig %s  scale "
	    "%.4g\n", f->name, f->image.width, f->image.height,
	    f->image.channels == 1 ? "gray" : "RGB", f->mesh.nverts,
	    f->mesh.ntris, face_rig_kind(f), f->scale);
	rc = CMD_OK;
out:
	if (rc != CMD_OK)
		cmd_error(&cmd_import_entry, &err);
	rig_free(&rig);
	face_free(f);
	return rc;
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
cmd_import_exec(struct cmd_ctx *ctx, int argc, char **argv)
{
	struct import_opts o;

	if (argc < 2)
		return cmd_usage(&cmd_import_entry, "what to import? mat, csv, "
		    "wav, cues or face");
	for (size_t k = 0; k < sizeof import_kinds / sizeof import_kinds[0];
	    k++) {
		if (strcmp(argv[1], import_kinds[k].kind) != 0)
			continue;
		if (parse_import_opts(argc - 1, argv + 1, &o) != 0)
			return CMD_USAGE;
		if (o.wav_opts && import_kinds[k].run != import_wav)
			return cmd_usage(&cmd_import_entry, "--labels, --coeffs, "
			    "--context, --window, --cmn, --floor, --track, "
			    "--text, --text-file, --lang, --align and "
			    "--ps-model are for import wav");
		return import_kinds[k].run(ctx, &o);
	}
	return cmd_usage(&cmd_import_entry, "unknown kind of import (mat, csv, "
	    "wav, cues or face)");
}
