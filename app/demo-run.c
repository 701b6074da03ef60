/* demo-run.c: the whole pipeline on the built-in demo corpus, its
 * stages reported on stdout as avanim demo shows them. */
#include "config.h"

#include "demo-run.h"

#include <errno.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "audio.h"
#include "eval.h"
#include "csv.h"
#include "demo.h"
#include "evalreport.h"
#include "fileio.h"
#include "metrics.h"
#include "model.h"
#include "mouth.h"
#include "mp4.h"
#include "predict.h"
#include "progress.h"
#include "render.h"
#include "rig.h"
#include "outfile.h"
#include "run.h"
#include "store.h"
#include "store-export.h"
#include "store-face.h"
#include "store-run.h"
#include "store-set.h"
#include "train.h"
#include "train-opts.h"

/* The prefix of the demo's sets in the store. */
#define DEMO_PREFIX "demo"

/* What the stages share. */
struct demo_run {
	const char *db_path;
	const char *dir;
	struct demo_opts opts;
	struct demo_corpus corpus;
	struct progress_bar bar;
	double t0;		/* when the demo began */
	double stage_t0;	/* when the current stage began */
	struct store *st;	/* open from the store stage on */
	/* training */
	struct model model;
	struct train_result res;
	int nets;		/* the networks training makes */
	struct run_record rec;	/* the run, recorded as it trains */
	int failed;
	char run[256];		/* the run's name */
	int64_t run_id;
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

/* DIR/NAME into out. */
static void
out_path(const struct demo_run *r, const char *name, char *out, size_t n)
{
	snprintf(out, n, "%s/%s", r->dir, name);
}

/* The mesh or a set's true visual track, by what, to path through
 * outfile (see write_files). */
static int
write_text(const char *path, const struct outguard *guard,
    int (*what)(const void *, FILE *), const void *arg, struct averr *err)
{
	struct outfile f;

	if (outfile_open(&f, path, guard, err) != 0)
		return -1;
	if (what(arg, f.fp) != 0) {
		outfile_abandon(&f);
		return averr_set(err, "%s: cannot write", path);
	}
	return outfile_commit(&f, 0, err);
}

static int
mesh_text(const void *mesh, FILE *fp)
{
	return mouth_mesh_write(mesh, fp);
}

static int
visual_text(const void *m, FILE *fp)
{
	return csv_write(fp, m, "w,h1,h2");
}

/* The corpus's files: the mouth image and mesh, and for each set its
 * speech as a WAV and its true visual track as a CSV, so that "import
 * wav" and "import face" can make the same objects again. Each is
 * written to a temporary name and renamed into place, never through a
 * symlink and never over the store's files. */
static int
write_files(struct demo_run *r, struct averr *err)
{
	struct outguard guard;
	char path[4096];

	if (store_output_guard(r->st, &guard, err) != 0)
		return -1;
	out_path(r, "mouth.png", path, sizeof path);
	if (image_save_png(&r->corpus.face.image, path, 6, &guard, err) != 0)
		return -1;
	out_path(r, "mouth-mesh.txt", path, sizeof path);
	if (write_text(path, &guard, mesh_text, &r->corpus.face.mesh,
	    err) != 0)
		return -1;
	for (int k = 0; k < DEMO_SETS; k++) {
		const struct demo_set *s = &r->corpus.set[k];
		struct audio_signal sig;
		char name[64];
		int rc;

		snprintf(name, sizeof name, "%s.wav", demo_set_suffix[k]);
		out_path(r, name, path, sizeof path);
		if (demo_set_signal(s, &sig, err) != 0)
			return -1;
		rc = audio_save_wav(path, &sig, &guard, err);
		audio_signal_free(&sig);
		if (rc != 0)
			return -1;
		snprintf(name, sizeof name, "%s.csv", demo_set_suffix[k]);
		out_path(r, name, path, sizeof path);
		if (write_text(path, &guard, visual_text, &s->fs.visual,
		    err) != 0)
			return -1;
	}
	return 0;
}

/* Set k's sound, the WAV write_files wrote, as the set's sound. */
static int
store_sound(struct demo_run *r, int k, struct averr *err)
{
	struct filebuf fb = { 0 };
	struct set_sound snd;
	char name[64], path[4096];
	int rc;

	snprintf(name, sizeof name, "%s.wav", demo_set_suffix[k]);
	out_path(r, name, path, sizeof path);
	if (filebuf_read(&fb, path, FILE_MAX_BYTES, err) != 0)
		return -1;
	memset(&snd, 0, sizeof snd);
	snd.name = path;
	sha256_hex(fb.data, fb.size, snd.sha256);
	snd.frames = (int64_t)r->corpus.set[k].fs.audio.rows;
	snd.data = fb.data;
	snd.size = fb.size;
	rc = store_set_put_sounds(r->st, r->corpus.set[k].fs.id, &snd, 1,
	    err);
	filebuf_free(&fb);
	return rc;
}

/* The corpus into the store, in one transaction: the three sets with
 * their sound and the face replace the demo's earlier ones. */
static int
store_corpus(struct demo_run *r, struct averr *err)
{
	if (store_begin(r->st, err) != 0)
		return -1;
	for (int k = 0; k < DEMO_SETS; k++)
		if (store_set_put(r->st, &r->corpus.set[k].fs, 1, err) != 0 ||
		    store_sound(r, k, err) != 0)
			goto fail;
	if (store_face_put(r->st, &r->corpus.face, 1, err) != 0)
		goto fail;
	return store_commit(r->st, err);
fail:
	store_rollback(r->st);
	return -1;
}

/* --- training ------------------------------------------------------- */

/* Record the epoch, and move the bar. */
static int
on_epoch(void *ctx, const struct train_epoch *e)
{
	struct demo_run *r = ctx;

	if (run_record_epoch(&r->rec, e) != 0) {
		r->failed = 1;
		return 1;
	}
	progress_bar_update(&r->bar, e->net, r->nets, "train");
	return 0;
}

/* Train the default network on demo/train, stopping early on
 * demo/validate, recorded as the run "demo" (or "demo-2", ...) with its
 * curves and weights. */
static int
train_stage(struct demo_run *r, struct averr *err)
{
	struct train_opts o;
	struct run_start rs;
	struct averr ferr;
	char *weights = NULL;
	int rc;

	train_opts_default(&o);
	o.seed = r->opts.seed;
	r->nets = train_opts_nets(&o);
	model_init(&r->model);
	memset(&rs, 0, sizeof rs);
	rs.prefix = DEMO_PREFIX;
	rs.opts = &o;
	rs.train = &r->corpus.set[DEMO_TRAIN].fs;
	rs.valid = &r->corpus.set[DEMO_VALIDATE].fs;
	rs.by = "avanim demo";
	if (run_record_begin(&r->rec, r->st, &rs, err) != 0)
		return -1;
	snprintf(r->run, sizeof r->run, "%s", r->rec.name);
	r->run_id = r->rec.id;
	rc = train_model(&r->model, rs.train, rs.valid, &o, on_epoch, r,
	    &r->res, err);
	if (r->failed) {
		*err = r->rec.err;
		rc = -1;
	}
	if (rc == 0 && model_format(&r->model, &weights, err) != 0)
		rc = -1;
	if (run_record_finish(&r->rec, rc, &r->res, weights, err->msg,
	    &ferr) != 0 && rc == 0) {
		*err = ferr;
		rc = -1;
	}
	free(weights);
	return rc;
}

/* --- evaluation ----------------------------------------------------- */

/* Measure the run on demo/test per digit, store the evaluation and print
 * the table. */
static int
eval_stage(struct demo_run *r, double rmse[3], double neutral[3],
    int *digits, struct averr *err)
{
	const struct featureset *test = &r->corpus.set[DEMO_TEST].fs;
	struct metrics m;
	struct metrics_result res;
	char *json = NULL;
	int64_t id;
	int rc = -1;

	memset(&res, 0, sizeof res);
	metrics_init(&m);
	if (eval_model_on_set(&r->model, test, &m, NULL, err) != 0 ||
	    metrics_finish(&m, &res, err) != 0)
		goto out;
	json = eval_doc_json(r->run, test->name, &res);
	if (json == NULL) {
		averr_set(err, "out of memory");
		goto out;
	}
	if (eval_store(r->st, "eval", r->run, test->name, &res, json, &id, NULL,
	    err) != 0)
		goto out;
	for (int j = 0; j < 3; j++) {
		rmse[j] = res.overall.rmse[j];
		neutral[j] = res.overall.neutral_rmse[j];
	}
	*digits = res.ndigits;
	progress_bar_end(&r->bar);
	printf("\neval-%lld: run %s on %s\n\n", (long long)id, r->run,
	    test->name);
	evalreport_print(stdout, &res);
	putchar('\n');
	rc = 0;
out:
	free(json);
	metrics_result_free(&res);
	metrics_free(&m);
	return rc;
}

/* --- rendering ------------------------------------------------------ */

/* Render track into sub (a folder under the output folder) as format,
 * with the store's export record around it. */
static int
render_one(struct demo_run *r, const struct rig *rig,
    const struct matrix *track, enum render_format format, const char *sub,
    const char *audio, int sheet, struct render_result *res,
    struct averr *err)
{
	const struct face *f = &r->corpus.face;
	struct export_record e;
	struct render_opts o;
	struct outguard guard;
	char dir[4000], path[4096], what[600];
	struct averr ignored, *ferr = err;
	int rc;

	/* The record keeps the absolute path, as avanim(5) says. */
	snprintf(path, sizeof path, "%s/%s", r->dir, sub);
	if (path_absolute(path, dir, sizeof dir) != 0)
		return averr_set(err, "%s: path too long", path);
	if (store_output_guard(r->st, &guard, err) != 0 ||
	    render_make_dir(dir, err) != 0)
		return -1;
	snprintf(path, sizeof path, "%s%s", dir, format == RENDER_PNG ? "" :
	    format == RENDER_Y4M ? "/video.y4m" : "/video.mp4");
	snprintf(what, sizeof what, "%s on %s", r->run,
	    r->corpus.set[DEMO_TEST].fs.name);
	memset(&e, 0, sizeof e);
	e.run_id = r->run_id;
	e.set_id = r->corpus.set[DEMO_TEST].fs.id;
	e.face_id = f->id;
	e.face_name = f->name;
	e.track = what;
	e.path = path;
	snprintf(e.format, sizeof e.format, "%s", render_format_name(format));
	e.width = f->image.width;
	e.height = f->image.height;
	e.fps = r->opts.fps;
	if (store_begin(r->st, err) != 0)
		return -1;
	if (store_export_begin(r->st, &e, err) != 0) {
		store_rollback(r->st);
		return -1;
	}
	if (store_commit(r->st, err) != 0)
		return -1;
	memset(&o, 0, sizeof o);
	o.format = format;
	o.dir = dir;
	o.guard = &guard;
	o.fps = r->opts.fps;
	/* The mesh covers all but the mouth opening, which is dark. */
	o.look.outside = WARP_OUTSIDE_BLACK;
	o.look.interior = frame_default_interior(rig);
	o.audio = audio;
	o.sheet = sheet;
	o.segs = r->corpus.set[DEMO_TEST].fs.segs;
	o.nsegs = r->corpus.set[DEMO_TEST].fs.nsegs;
	o.progress = progress_bar_update;
	o.progress_ctx = &r->bar;
	rc = render_track(&f->image, &f->mesh, rig, track, &o, res, err);
	progress_bar_end(&r->bar);
	if (rc == 0) {
		e.width = res->width;
		e.height = res->height;
	}
	/* A failed render keeps its own message; the record says so. */
	if (rc != 0)
		ferr = &ignored;
	if (store_begin(r->st, ferr) != 0)
		return -1;
	if ((rc == 0 ? store_export_finish(r->st, e.id, (int64_t)res->frames,
	    e.width, e.height, e.fps, ferr) : store_export_abandon(r->st, e.id,
	    (int64_t)res->frames, ferr)) != 0) {
		store_rollback(r->st);
		return -1;
	}
	if (store_commit(r->st, ferr) != 0)
		return -1;
	return rc;
}

/* The test set's predicted track as PNG frames with a contact sheet, and
 * as a video: MP4 with the speech when ffmpeg is there, Y4M otherwise. */
static int
render_stage(struct demo_run *r, struct render_result *frames,
    struct render_result *video, struct averr *err)
{
	struct matrix track;
	struct rig rig;
	char ffmpeg[4096], wav[4096];
	struct averr no_ffmpeg;
	int rc = -1;

	memset(&rig, 0, sizeof rig);
	if (predict_track(&r->model, &r->corpus.set[DEMO_TEST].fs, &track,
	    err) != 0)
		return -1;
	if (face_rig(&r->corpus.face, DEMO_FACE_NAME, &rig, err) != 0)
		goto out;
	if (render_one(r, &rig, &track, RENDER_PNG, "frames", NULL, 1, frames,
	    err) != 0)
		goto out;
	out_path(r, "test.wav", wav, sizeof wav);
	if (mp4_find_ffmpeg(ffmpeg, sizeof ffmpeg, &no_ffmpeg) == 0)
		rc = render_one(r, &rig, &track, RENDER_MP4, "video", wav, 0,
		    video, err);
	else
		rc = render_one(r, &rig, &track, RENDER_Y4M, "video", NULL, 0,
		    video, err);
out:
	rig_free(&rig);
	matrix_free(&track);
	return rc;
}

static int
run_demo(struct demo_run *r, struct averr *err)
{
	struct render_result frames, video;
	double rmse[3], neutral[3];
	size_t nframes = 0;
	int utts = 0, digits = 0;

	stage_begin(r);
	if (demo_build(&r->corpus, &r->opts, DEMO_PREFIX, progress_bar_update,
	    &r->bar, err) != 0)
		return -1;
	for (int k = 0; k < DEMO_SETS; k++) {
		nframes += r->corpus.set[k].fs.audio.rows;
		utts += r->corpus.set[k].fs.nsegs;
	}
	stage_end(r, "corpus", "%d utterances: the ten digits %d times, each "
	    "time in its own voice, %zu frames (seed %llu)", utts, r->opts.reps[DEMO_TRAIN] +
	    r->opts.reps[DEMO_VALIDATE] + r->opts.reps[DEMO_TEST], nframes,
	    (unsigned long long)r->opts.seed);

	stage_begin(r);
	/* the store is opened first, so that no file is written over it */
	if (store_open(&r->st, r->db_path, STORE_OPEN_CREATE, err) != 0 ||
	    render_make_dir(r->dir, err) != 0 || write_files(r, err) != 0)
		return -1;
	stage_end(r, "files", "%s/: mouth.png, mouth-mesh.txt, "
	    "{train,validate,test}.{wav,csv}", r->dir);

	stage_begin(r);
	if (store_corpus(r, err) != 0)
		return -1;
	stage_end(r, "store", "%s: sets %s/train, %s/validate, %s/test and "
	    "face %s", r->db_path, DEMO_PREFIX, DEMO_PREFIX, DEMO_PREFIX,
	    DEMO_FACE_NAME);

	stage_begin(r);
	if (train_stage(r, err) != 0)
		return -1;
	stage_end(r, "train", "run %s: %d networks, %d epochs, best valid MSE "
	    "%.4g px^2 (%s)", r->run, r->res.nnets, r->res.epochs,
	    r->res.best_valid_mse, train_stop_word(r->res.stop));

	stage_begin(r);
	if (eval_stage(r, rmse, neutral, &digits, err) != 0)
		return -1;
	stage_end(r, "eval", "%d digits; RMSE w %.2f h1 %.2f h2 %.2f px "
	    "(always neutral: %.2f %.2f %.2f)", digits, rmse[0], rmse[1],
	    rmse[2], neutral[0], neutral[1], neutral[2]);

	stage_begin(r);
	if (render_stage(r, &frames, &video, err) != 0)
		return -1;
	stage_end(r, "render", "%zu frames in %s, sheet %s, video %s%s",
	    frames.frames, frames.path, frames.sheet, video.path,
	    strstr(video.path, ".y4m") != NULL ? " (no ffmpeg on the PATH: "
	    "Y4M, without sound)" : " (with the speech)");

	printf("\nThe demo is in the store %s and the folder %s:\n"
	    "  sets      demo/train, demo/validate, demo/test (avanim -d %s "
	    "show demo/test)\n"
	    "  face      %s (%s/mouth.png, %s/mouth-mesh.txt)\n"
	    "  run       %s (avanim -d %s show %s), evaluated on demo/test\n"
	    "  frames    %s/frame_0000.png ...\n"
	    "  sheet     %s\n"
	    "  video     %s (play it with: ffplay %s)\n"
	    "Open the workbench on it with:  avanim -d %s tui\n",
	    r->db_path, r->dir, r->db_path, DEMO_FACE_NAME, r->dir, r->dir,
	    r->run, r->db_path, r->run, frames.path, frames.sheet, video.path,
	    video.path, r->db_path);
	return 0;
}

int
app_demo(const char *db_path, const char *dir, uint64_t seed,
    double *elapsed_s, struct averr *err)
{
	struct demo_run r;
	int rc;

	memset(&r, 0, sizeof r);
	r.db_path = db_path;
	r.dir = dir;
	model_init(&r.model);
	demo_opts_default(&r.opts);
	r.opts.seed = seed;
	progress_bar_init(&r.bar, stderr);
	r.t0 = progress_now();
	rc = run_demo(&r, err);
	progress_bar_end(&r.bar);
	model_free(&r.model);
	run_record_free(&r.rec);
	store_close(r.st);
	demo_free(&r.corpus);
	*elapsed_s = progress_now() - r.t0;
	return rc;
}
