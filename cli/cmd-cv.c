/* cmd-cv.c: avanim cv --on SET --by repetition: cross-validation. */
#include "config.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "cmd.h"
#include "eval.h"
#include "evalreport.h"
#include "featureset.h"
#include "json.h"
#include "metrics.h"
#include "model.h"
#include "progress.h"
#include "store.h"
#include "store-set.h"
#include "table.h"
#include "train.h"
#include "train-opts.h"
#include "utterance.h"

static int cmd_cv_exec(struct cmd_ctx *, int, char **);

enum { OPT_ON = TRAIN_OPT_NEXT, OPT_BY, OPT_REPS, OPT_JSON, OPT_SHARD };

static const struct optdef cv_options[] = {
	{ "on", OPT_ON, "SET", "the set to cross-validate on (with a visual "
	    "track)" },
	{ "by", OPT_BY, "repetition", "what the folds are (the only kind: "
	    "repetitions of the utterances)" },
	{ "reps", OPT_REPS, "N", "the set's utterances are N repetitions "
	    "(default 8); one fold each" },
	TRAIN_OPTIONS,
	{ "shard", OPT_SHARD, "FILE", "store the set and the evaluation in "
	    "the store FILE (made when missing) instead of this one, for "
	    "merge" },
	{ "json", OPT_JSON, NULL, "print the result as JSON" },
	{ NULL, 0, NULL, NULL }
};

const struct cmd_entry cmd_cv_entry = {
	.name = "cv",
	.usage = "--on SET [--by repetition] [--reps N] "
	    TRAIN_OPTIONS_USAGE " [--shard FILE] [--json]",
	.summary = "Cross-validate training by repetition: each repetition "
	    "held out in turn; the pooled errors are stored.",
	.options = cv_options,
	.exec = cmd_cv_exec,
};


/* The most folds (repetitions). */
#define CV_MAX_REPS 100

struct cv_args {
	const char *on, *shard;
	long reps;
	int as_json;
	struct train_opts o;
};

/* One fold's figures, for the report. */
struct cv_fold {
	int test_rep, valid_rep;	/* 0-based */
	size_t train_frames;		/* speech frames trained on */
	struct metrics_row test;	/* on the held-out repetition */
	int epochs;
	double elapsed_s;
};

/* Print a usage error for cv; return -1. */
static int
usage_fail(const char *why)
{
	cmd_usage(&cmd_cv_entry, why);
	return -1;
}

/* The command line into a; -1 after a usage error. */
static int
parse_args(int argc, char **argv, struct cv_args *a)
{
	struct train_opt_state s = { 0 };
	struct cmd_parse p;
	struct averr err;
	int c;

	memset(a, 0, sizeof *a);
	a->reps = 8;
	train_opts_default(&a->o);
	cmd_parse_init(&p, &cmd_cv_entry, argc, argv);
	while ((c = cmd_getopt(&p)) != -1) {
		switch (c) {
		case OPT_ON: a->on = p.arg; break;
		case OPT_JSON: a->as_json = 1; break;
		case OPT_SHARD: a->shard = p.arg; break;
		case OPT_BY:
			if (strcmp(p.arg, "repetition") != 0)
				return usage_fail("--by: the folds are by "
				    "repetition");
			break;
		case OPT_REPS:
			if (cmd_parse_long(&cmd_cv_entry, "--reps", p.arg, 3,
			    CV_MAX_REPS, &a->reps) != 0)
				return -1;
			break;
		case '?': return -1;
		default:
			if (train_opt_parse(c, p.arg, &a->o, &s, &err) !=
			    TRAIN_OPT_DONE)
				return usage_fail(err.msg);
		}
	}
	if (p.nargs != 0)
		return usage_fail("cv takes no operands");
	if (a->on == NULL)
		return usage_fail("--on SET is required");
	train_opts_settle(&a->o);
	if (train_opt_finish(&a->o, &s, &err) != 0)
		return usage_fail(err.msg);
	return 0;
}

/* Train on all repetitions but test and valid, stop early on valid,
 * measure on test: into pooled and the fold's own figures. */
static int
run_fold(const struct featureset *fs, const struct cv_args *a, int per,
    struct cv_fold *f, struct metrics *pooled, struct averr *err)
{
	int lo[CV_MAX_REPS], hi[CV_MAX_REPS], n = 0, rc = -1;
	int tl = f->test_rep * per, th = tl + per - 1;
	int vl = f->valid_rep * per, vh = vl + per - 1;
	struct featureset tr, va, te;
	struct model model;
	struct train_result res;
	struct metrics own;
	struct metrics_result r;

	for (int k = 0; k < a->reps; k++)
		if (k != f->test_rep && (f->valid_rep < 0 ||
		    k != f->valid_rep)) {
			lo[n] = k * per;
			hi[n++] = k * per + per - 1;
		}
	featureset_init(&tr);
	featureset_init(&va);
	featureset_init(&te);
	model_init(&model);
	metrics_init(&own);
	if (utterance_subset(fs, lo, hi, n, &tr, err) != 0 ||
	    (f->valid_rep >= 0 &&
	    utterance_subset(fs, &vl, &vh, 1, &va, err) != 0) ||
	    utterance_subset(fs, &tl, &th, 1, &te, err) != 0)
		goto out;
	tr.name = strdup("train");
	va.name = strdup("valid");
	te.name = strdup("test");
	f->train_frames = featureset_speech_frames(&tr);
	if (a->o.trace != NULL)
		fprintf(a->o.trace, "fold %d test repetition %d\n",
		    f->test_rep + 1, f->test_rep + 1);
	if (train_model(&model, &tr, f->valid_rep >= 0 ? &va : NULL, &a->o,
	    NULL, NULL, &res, err) != 0 ||
	    eval_model_on_set(&model, &te, pooled, &own, err) != 0 ||
	    metrics_finish(&own, &r, err) != 0)
		goto out;
	f->test = r.overall;
	f->epochs = res.epochs;
	f->elapsed_s = res.elapsed_s;
	metrics_result_free(&r);
	rc = 0;
out:
	if (rc != 0) {
		char what[64];

		snprintf(what, sizeof what, "fold %d (repetition %d held out)",
		    f->test_rep + 1, f->test_rep + 1);
		averr_prefix(err, what);
	}
	metrics_free(&own);
	model_free(&model);
	featureset_free(&tr);
	featureset_free(&va);
	featureset_free(&te);
	return rc;
}

static void
json_rmse(struct json *j, const double *v)
{
	static const char *const key[METRIC_SLOTS] = { "w", "h1", "h2", "all" };

	json_key(j, "rmse");
	json_object_begin(j);
	for (int d = 0; d < METRIC_SLOTS; d++)
		json_kv_double(j, key[d], v[d]);
	json_object_end(j);
}

struct cv_doc {
	const struct cv_args *a;
	const struct metrics_result *r;
	const struct cv_fold *folds;
	double elapsed_s;
};

/* The JSON of the cross-validation, as stored and printed. */
static void
write_cv(struct json *j, const void *arg)
{
	const struct cv_doc *doc = arg;
	const struct cv_args *a = doc->a;
	const struct cv_fold *folds = doc->folds;
	const struct train_opts *o = &a->o;

	json_object_begin(j);
	json_kv_string(j, "kind", "cv");
	json_kv_string(j, "set", a->on);
	json_kv_string(j, "by", "repetition");
	json_kv_int(j, "reps", a->reps);
	json_key(j, "config");
	json_object_begin(j);
	train_config_members(j, o);
	json_object_end(j);
	json_kv_double(j, "elapsed_s", doc->elapsed_s);
	evalreport_json(j, doc->r);
	json_key(j, "folds");
	json_array_begin(j);
	for (int k = 0; k < a->reps; k++) {
		json_object_begin(j);
		json_kv_int(j, "test_rep", folds[k].test_rep + 1);
		if (folds[k].valid_rep >= 0)
			json_kv_int(j, "valid_rep", folds[k].valid_rep + 1);
		json_kv_int(j, "train_frames",
		    (int64_t)folds[k].train_frames);
		json_kv_int(j, "frames", (int64_t)folds[k].test.frames);
		json_rmse(j, folds[k].test.rmse);
		json_kv_int(j, "epochs", folds[k].epochs);
		json_kv_double(j, "elapsed_s", folds[k].elapsed_s);
		json_object_end(j);
	}
	json_array_end(j);
	json_object_end(j);
}

static void
print_text(const struct cv_args *a, int64_t id,
    const struct metrics_result *r, const struct cv_fold *folds,
    double elapsed_s)
{
	static const char *const head[] = { ">FOLD", ">TEST REP",
	    ">VALID REP", ">TRAIN FRAMES", ">TEST FRAMES", ">RMSE W", ">H1",
	    ">H2", ">ALL", ">EPOCHS" };
	struct table t;

	char algo[64], valid[16];

	train_opts_algo_text(&a->o, algo, sizeof algo);
	printf("eval-%lld: cv on %s by repetition, %ld folds, %s, %.1f s\n\n",
	    (long long)id, a->on, a->reps, algo, elapsed_s);
	table_init(&t, 10, head);
	for (int k = 0; k < a->reps; k++) {
		if (folds[k].valid_rep >= 0)
			snprintf(valid, sizeof valid, "%d",
			    folds[k].valid_rep + 1);
		else
			snprintf(valid, sizeof valid, "the rest");
		table_addf(&t, "%d\t%d\t%s\t%zu\t%zu\t%.3f\t%.3f\t%.3f\t%.3f\t%d",
		    k + 1, folds[k].test_rep + 1, valid,
		    folds[k].train_frames, folds[k].test.frames,
		    folds[k].test.rmse[VIS_W], folds[k].test.rmse[VIS_H1],
		    folds[k].test.rmse[VIS_H2], folds[k].test.rmse[METRIC_ALL],
		    folds[k].epochs);
	}
	table_print(&t, stdout);
	printf("\npooled over the held-out frames:\n\n");
	evalreport_print(stdout, r);
}

/* The set fs and the evaluation into the shard store at path (made
 * when missing), in one transaction; a set of that name already there
 * must be the same. */
static int
store_in_shard(const char *path, struct featureset *fs,
    const struct metrics_result *r, const char *json, int64_t *id,
    struct averr *err)
{
	struct store *sh;
	int have, rc;

	if (store_open(&sh, path, STORE_OPEN_CREATE, err) != 0)
		return -1;
	if ((have = store_set_exists(sh, fs->name, err)) < 0) {
		store_close(sh);
		return -1;
	}
	rc = 0;
	if (!have) {
		if (store_begin(sh, err) != 0) {
			store_close(sh);
			return -1;
		}
		rc = store_set_put(sh, fs, 0, err);
		if (rc == 0)
			rc = store_commit(sh, err);
		else
			store_rollback(sh);
	}
	if (rc == 0)
		rc = eval_store(sh, "cv", NULL, fs->name, r, json, id, NULL, err);
	store_close(sh);
	return rc;
}

static int
cmd_cv_exec(struct cmd_ctx *ctx, int argc, char **argv)
{
	struct cv_args a;
	struct store *st;
	struct featureset fs;
	struct metrics pooled;
	struct metrics_result r;
	struct cv_fold folds[CV_MAX_REPS];
	struct progress_bar bar;
	struct cv_doc doc;
	struct averr err;
	char *json = NULL;
	double t0;
	int64_t id;
	int per, rc = -1;

	if (parse_args(argc, argv, &a) != 0)
		return CMD_USAGE;
	if (store_open(&st, ctx->db_path, STORE_OPEN_EXISTING, &err) != 0)
		return cmd_error(&cmd_cv_entry, &err);
	metrics_init(&pooled);
	memset(&r, 0, sizeof r);
	if (store_set_get(st, a.on, &fs, &err) != 0) {
		store_close(st);
		return cmd_error(&cmd_cv_entry, &err);
	}
	if (eval_check_set(&fs, &err) != 0)
		goto out;
	if (fs.nsegs == 0 || fs.nsegs % a.reps != 0) {
		averr_set(&err, "%s: %d utterances do not make %ld repetitions "
		    "of the same length (see --reps)", a.on, fs.nsegs, a.reps);
		goto out;
	}
	per = fs.nsegs / (int)a.reps;
	a.o.rep_len = per;
	a.o.trace = train_trace_open();
	t0 = progress_now();
	progress_bar_init(&bar, stderr);
	for (int k = 0; k < a.reps; k++) {
		memset(&folds[k], 0, sizeof folds[k]);
		folds[k].test_rep = k;
		/* a committee by repetition stops on training repetitions:
		 * no repetition is set aside */
		folds[k].valid_rep = a.o.stop_on == TRAIN_STOP_ON_REP ? -1 :
		    (k + 1) % (int)a.reps;
		progress_bar_update(&bar, k, (double)a.reps, "fold");
		if (run_fold(&fs, &a, per, &folds[k], &pooled, &err) != 0) {
			progress_bar_end(&bar);
			goto out;
		}
	}
	progress_bar_end(&bar);
	if (metrics_finish(&pooled, &r, &err) != 0)
		goto out;
	doc.a = &a;
	doc.r = &r;
	doc.folds = folds;
	doc.elapsed_s = progress_now() - t0;
	if ((json = eval_json_text(write_cv, &doc)) == NULL) {
		averr_set(&err, "out of memory");
		goto out;
	}
	if (a.shard != NULL ? store_in_shard(a.shard, &fs, &r, json, &id,
	    &err) != 0 : eval_store(st, "cv", NULL, a.on, &r, json, &id,
	    NULL, &err) != 0)
		goto out;
	if (a.as_json)
		fputs(json, stdout);
	else
		print_text(&a, id, &r, folds, progress_now() - t0);
	rc = 0;
out:
	if (a.o.trace != NULL)
		fclose(a.o.trace);
	free(json);
	metrics_result_free(&r);
	metrics_free(&pooled);
	featureset_free(&fs);
	store_close(st);
	return rc == 0 ? CMD_OK : cmd_error(&cmd_cv_entry, &err);
}
