/* cmd-demo.c: avanim demo: the whole pipeline on the built-in demo corpus. */
#include "config.h"

#include <errno.h>
#include <getopt.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>

#include "audio.h"
#include "cmd.h"
#include "csv.h"
#include "demo.h"
#include "mouth.h"
#include "progress.h"
#include "store.h"
#include "store-face.h"
#include "store-set.h"

static int cmd_demo_exec(struct cmd_ctx *, int, char **);

const struct cmd_entry cmd_demo_entry = {
	.name = "demo",
	.usage = "[-o DIR] [--seed N]",
	.summary = "Build the demo corpus (digits spoken by eSpeak NG, a drawn "
	    "mouth), train, evaluate per digit and render a video.",
	.options =
	    "  -o DIR            where the files go (default avanim-demo)\n"
	    "  --seed N          the corpus's and the training's seed "
	    "(default 1)\n",
	.exec = cmd_demo_exec,
};

enum { OPT_SEED = 256 };

static const struct option demo_longopts[] = {
	{ "seed", required_argument, NULL, OPT_SEED },
	{ NULL, 0, NULL, 0 }
};

/* The prefix of the demo's sets in the store. */
#define DEMO_PREFIX "demo"

/* What the stages share. */
struct demo_run {
	struct cmd_ctx *ctx;
	const char *dir;
	struct demo_opts opts;
	struct demo_corpus corpus;
	struct progress_bar bar;
	double t0;		/* when the demo began */
	double stage_t0;	/* when the current stage began */
};

static void
stage_begin(struct demo_run *r)
{
	r->stage_t0 = progress_now();
}

/* The progress line of a finished stage: its time, and what it made. */
static void
stage_end(struct demo_run *r, const char *stage, const char *fmt, ...)
    __attribute__((format(printf, 3, 4)));

static void
stage_end(struct demo_run *r, const char *stage, const char *fmt, ...)
{
	va_list ap;

	progress_bar_end(&r->bar);
	printf("demo: %-8s %6.2f s  ", stage, progress_now() - r->stage_t0);
	va_start(ap, fmt);
	vprintf(fmt, ap);
	va_end(ap);
	putchar('\n');
	fflush(stdout);
}

static int
make_dir(const char *dir, struct averr *err)
{
	struct stat sb;

	if (mkdir(dir, 0777) == 0)
		return 0;
	if (errno == EEXIST && stat(dir, &sb) == 0 && S_ISDIR(sb.st_mode))
		return 0;
	return averr_set(err, "%s: cannot make the folder: %s", dir,
	    strerror(errno));
}

/* DIR/NAME into out. */
static void
out_path(const struct demo_run *r, const char *name, char *out, size_t n)
{
	snprintf(out, n, "%s/%s", r->dir, name);
}

/* The corpus's files: the mouth image and mesh, and for each set its
 * speech as a WAV and its true visual track as a CSV, so that "import
 * wav" and "import face" can make the same objects again. */
static int
write_files(struct demo_run *r, struct averr *err)
{
	char path[4096];
	FILE *fp;

	out_path(r, "mouth.png", path, sizeof path);
	if (image_save_png(&r->corpus.face.image, path, 6, err) != 0)
		return -1;
	out_path(r, "mouth-mesh.txt", path, sizeof path);
	fp = fopen(path, "w");
	if (fp == NULL)
		return averr_set(err, "%s: %s", path, strerror(errno));
	if (mouth_mesh_write(&r->corpus.face.mesh, fp) != 0 ||
	    fclose(fp) != 0)
		return averr_set(err, "%s: cannot write", path);
	for (int k = 0; k < DEMO_SETS; k++) {
		const struct demo_set *s = &r->corpus.set[k];
		struct audio_signal sig;
		char name[64];
		int rc;

		snprintf(name, sizeof name, "%s.wav", demo_set_suffix[k]);
		out_path(r, name, path, sizeof path);
		if (demo_set_signal(s, &sig, err) != 0)
			return -1;
		rc = audio_save_wav(path, &sig, err);
		audio_signal_free(&sig);
		if (rc != 0)
			return -1;
		snprintf(name, sizeof name, "%s.csv", demo_set_suffix[k]);
		out_path(r, name, path, sizeof path);
		fp = fopen(path, "w");
		if (fp == NULL)
			return averr_set(err, "%s: %s", path, strerror(errno));
		if (csv_write(fp, &s->fs.visual, "w,h1,h2") != 0 ||
		    fclose(fp) != 0)
			return averr_set(err, "%s: cannot write", path);
	}
	return 0;
}

/* The corpus into the store, in one transaction: the three sets and the
 * face replace the demo's earlier ones. */
static int
store_corpus(struct demo_run *r, struct averr *err)
{
	struct store *st;
	int rc = -1;

	if (store_open(&st, r->ctx->db_path, STORE_OPEN_CREATE, err) != 0)
		return -1;
	if (store_begin(st, err) != 0)
		goto out;
	for (int k = 0; k < DEMO_SETS; k++)
		if (store_set_put(st, &r->corpus.set[k].fs, 1, err) != 0)
			goto fail;
	if (store_face_put(st, &r->corpus.face, 1, err) != 0)
		goto fail;
	rc = store_commit(st, err);
	goto out;
fail:
	store_rollback(st);
out:
	store_close(st);
	return rc;
}

static int
run_demo(struct demo_run *r, struct averr *err)
{
	size_t frames = 0;
	int utts = 0;

	stage_begin(r);
	if (demo_build(&r->corpus, &r->opts, DEMO_PREFIX, progress_bar_update,
	    &r->bar, err) != 0)
		return -1;
	for (int k = 0; k < DEMO_SETS; k++) {
		frames += r->corpus.set[k].fs.audio.rows;
		utts += r->corpus.set[k].fs.nsegs;
	}
	stage_end(r, "corpus", "%d utterances of the ten digits in %d voices, "
	    "%zu frames (seed %llu)", utts, r->opts.reps[DEMO_TRAIN] +
	    r->opts.reps[DEMO_VALIDATE] + r->opts.reps[DEMO_TEST], frames,
	    (unsigned long long)r->opts.seed);

	stage_begin(r);
	if (make_dir(r->dir, err) != 0 || write_files(r, err) != 0)
		return -1;
	stage_end(r, "files", "%s/: mouth.png, mouth-mesh.txt, "
	    "{train,validate,test}.{wav,csv}", r->dir);

	stage_begin(r);
	if (store_corpus(r, err) != 0)
		return -1;
	stage_end(r, "store", "%s: sets %s/train, %s/validate, %s/test and "
	    "face %s", r->ctx->db_path, DEMO_PREFIX, DEMO_PREFIX, DEMO_PREFIX,
	    DEMO_FACE_NAME);
	return 0;
}

static int
cmd_demo_exec(struct cmd_ctx *ctx, int argc, char **argv)
{
	struct demo_run r;
	struct averr err;
	long seed;
	int c, rc;

	memset(&r, 0, sizeof r);
	r.ctx = ctx;
	r.dir = "avanim-demo";
	demo_opts_default(&r.opts);
	while ((c = cmd_getopt(&cmd_demo_entry, argc, argv, "o:",
	    demo_longopts)) != -1) {
		switch (c) {
		case 'o':
			if (optarg[0] == '\0')
				return cmd_usage(&cmd_demo_entry, "-o needs a "
				    "folder");
			r.dir = optarg;
			break;
		case OPT_SEED:
			if (cmd_parse_long(&cmd_demo_entry, "--seed", optarg, 0,
			    2147483647L, &seed) != 0)
				return CMD_USAGE;
			r.opts.seed = (uint64_t)seed;
			break;
		default:
			return CMD_USAGE;
		}
	}
	if (optind != argc)
		return cmd_usage(&cmd_demo_entry, "demo takes no arguments");
	progress_bar_init(&r.bar, stderr);
	r.t0 = progress_now();
	rc = run_demo(&r, &err);
	progress_bar_end(&r.bar);
	demo_free(&r.corpus);
	if (rc != 0)
		return cmd_error(&cmd_demo_entry, &err);
	printf("demo: done in %.2f s\n", progress_now() - r.t0);
	return CMD_OK;
}
