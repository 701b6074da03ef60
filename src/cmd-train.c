/* cmd-train.c: avanim train: train a mapping, recorded live in the store. */
#include "config.h"

#include <getopt.h>
#include <math.h>
#include <signal.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "cmd.h"
#include "cmd-train-opts.h"
#include "featureset.h"
#include "json.h"
#include "model.h"
#include "progress.h"
#include "store.h"
#include "store-run.h"
#include "store-set.h"
#include "table.h"
#include "train.h"

static int cmd_train_exec(struct cmd_ctx *, int, char **);

const struct cmd_entry cmd_train_entry = {
	.name = "train",
	.usage = "--train SET --valid SET [--name NAME] "
	    TRAIN_OPTIONS_USAGE " [--json]",
	.summary = "Train an audio-to-visual mapping; the run is recorded in "
	    "the store as it goes.",
	.options =
	    "  --train SET       the set to train on (its speech frames)\n"
	    "  --valid SET       the set to stop early on\n"
	    "  --name NAME       the run's name (default run-N)\n"
	    TRAIN_OPTIONS_HELP
	    "  --json            print the result as JSON\n",
	.exec = cmd_train_exec,
};

enum { OPT_TRAIN = TRAIN_OPT_NEXT, OPT_VALID, OPT_NAME, OPT_JSON };

static const struct option train_longopts[] = {
	{ "train", required_argument, NULL, OPT_TRAIN },
	{ "valid", required_argument, NULL, OPT_VALID },
	{ "name", required_argument, NULL, OPT_NAME },
	TRAIN_OPTIONS_LONG,
	{ "json", no_argument, NULL, OPT_JSON },
	{ NULL, 0, NULL, 0 }
};

/* Set by SIGINT and SIGTERM; training stops after the current epoch. */
static volatile sig_atomic_t stop_signal;

static void
on_signal(int sig)
{
	stop_signal = sig;
}

/* How often the run's progress is written, in seconds. */
#define FLUSH_EVERY_S 0.25

/* What the epoch callback needs. */
struct live {
	struct store *st;
	int64_t run_id;
	struct train_epoch *buf;
	size_t n, cap;
	int epochs;		/* over all networks */
	double last_flush;
	int nnets, max_epochs;
	struct progress_bar bar;
	int failed;
	struct averr err;
};

/* Write the buffered epochs and the progress, in one short transaction. */
static int
live_flush(struct live *lv, double elapsed_s)
{
	if (store_begin(lv->st, &lv->err) != 0)
		return -1;
	if (store_run_progress(lv->st, lv->run_id, lv->buf, lv->n, lv->epochs,
	    elapsed_s, &lv->err) != 0) {
		store_rollback(lv->st);
		return -1;
	}
	if (store_commit(lv->st, &lv->err) != 0)
		return -1;
	lv->n = 0;
	lv->last_flush = progress_now();
	return 0;
}

static int
on_epoch(void *ctx, const struct train_epoch *e)
{
	struct live *lv = ctx;
	char stage[32];

	if (lv->n == lv->cap) {
		size_t ncap = lv->cap ? lv->cap * 2 : 256;
		struct train_epoch *g = realloc(lv->buf, ncap * sizeof *g);

		if (g == NULL) {
			averr_set(&lv->err, "out of memory");
			lv->failed = 1;
			return 1;
		}
		lv->buf = g;
		lv->cap = ncap;
	}
	lv->buf[lv->n++] = *e;
	if (e->epoch > 0)
		lv->epochs++;
	if (progress_now() - lv->last_flush >= FLUSH_EVERY_S &&
	    live_flush(lv, e->elapsed_s) != 0) {
		lv->failed = 1;
		return 1;
	}
	snprintf(stage, sizeof stage, "net %d/%d", e->net + 1, lv->nnets);
	progress_bar_update(&lv->bar, e->net + (double)e->epoch /
	    lv->max_epochs, lv->nnets, stage);
	return stop_signal != 0;
}

struct train_args {
	const char *train, *valid, *name;
	int as_json;
	struct train_opts o;
};

/* The command line into a; -1 after a usage error. */
static int
parse_args(int argc, char **argv, struct train_args *a)
{
	const struct cmd_entry *cmd = &cmd_train_entry;
	struct train_opt_state s = { 0, 0 };
	int c;

	memset(a, 0, sizeof *a);
	train_opts_default(&a->o);
	optind = 1;
	while ((c = cmd_getopt(cmd, argc, argv, "", train_longopts)) != -1) {
		switch (c) {
		case OPT_TRAIN: a->train = optarg; break;
		case OPT_VALID: a->valid = optarg; break;
		case OPT_NAME: a->name = optarg; break;
		case OPT_JSON: a->as_json = 1; break;
		default:
			if (train_opt_parse(cmd, c, optarg, &a->o, &s) !=
			    TRAIN_OPT_DONE)
				return -1;
		}
	}
	if (optind != argc) {
		cmd_usage(cmd, "train takes no operands");
		return -1;
	}
	if (a->train == NULL || a->valid == NULL) {
		cmd_usage(cmd, "--train SET and --valid SET are required");
		return -1;
	}
	if (a->name != NULL && (a->name[0] == '\0' || strlen(a->name) > 200 ||
	    strpbrk(a->name, " \t\n:") != NULL)) {
		cmd_usage(cmd, "--name must be 1 to 200 characters without "
		    "spaces or ':'");
		return -1;
	}
	return train_opt_finish(cmd, &a->o, &s);
}

static void
print_result(const char *name, const char *status,
    const struct train_result *r, int joint, int as_json)
{
	static const char *const dims[] = { "w", "h1", "h2" };
	static const char *const head[] = { ">NET", "PREDICTS", ">EPOCHS",
	    ">BEST", ">TRAIN_MSE", ">VALID_MSE", "STOP" };
	struct json j;
	struct table t;

	if (as_json) {
		json_init(&j, stdout);
		json_object_begin(&j);
		json_kv_string(&j, "run", name);
		json_kv_string(&j, "status", status);
		json_kv_string(&j, "stop_reason", train_stop_word(r->stop));
		json_kv_int(&j, "epochs", r->epochs);
		json_kv_int(&j, "best_epoch", r->best_epoch);
		json_kv_double(&j, "best_valid_mse", r->best_valid_mse);
		json_kv_double(&j, "elapsed_s", r->elapsed_s);
		json_key(&j, "nets");
		json_array_begin(&j);
		for (int k = 0; k < r->nnets; k++) {
			json_object_begin(&j);
			json_kv_int(&j, "net", k);
			json_kv_int(&j, "epochs", r->net[k].epochs);
			json_kv_int(&j, "best_epoch", r->net[k].best_epoch);
			json_kv_double(&j, "best_train_mse",
			    r->net[k].best_train_mse);
			json_kv_double(&j, "best_valid_mse",
			    r->net[k].best_valid_mse);
			json_kv_string(&j, "stop_reason",
			    train_stop_word(r->net[k].stop));
			json_object_end(&j);
		}
		json_array_end(&j);
		json_object_end(&j);
		json_finish(&j);
		return;
	}
	printf("run %s: %s (%s) after %d epochs in %.2f s, best valid MSE "
	    "%.6g\n", name, status, train_stop_word(r->stop), r->epochs,
	    r->elapsed_s, r->best_valid_mse);
	table_init(&t, 7, head);
	for (int k = 0; k < r->nnets; k++)
		table_addf(&t, "%d\t%s\t%d\t%d\t%.6g\t%.6g\t%s", k + 1,
		    joint ? "w,h1,h2" : dims[k % VIS_DIMS], r->net[k].epochs,
		    r->net[k].best_epoch, r->net[k].best_train_mse,
		    r->net[k].best_valid_mse, train_stop_word(r->net[k].stop));
	table_print(&t, stdout);
}

/* Load both sets; the store is open. */
static int
load_sets(struct store *st, const struct train_args *a,
    struct featureset *tr, struct featureset *va, struct averr *err)
{
	featureset_init(tr);
	featureset_init(va);
	if (store_set_get(st, a->train, tr, err) != 0)
		return -1;
	if (store_set_get(st, a->valid, va, err) != 0) {
		featureset_free(tr);
		return -1;
	}
	if (tr->visual.rows == 0 || va->visual.rows == 0) {
		averr_set(err, "%s has no visual track to learn from",
		    tr->visual.rows == 0 ? tr->name : va->name);
	} else if (tr->audio.cols != va->audio.cols) {
		averr_set(err, "%s has %zu audio dimensions, %s has %zu",
		    tr->name, tr->audio.cols, va->name, va->audio.cols);
	} else if (!frontend_same(&tr->fe, &va->fe)) {
		char a1[FRONTEND_TEXT_MAX], a2[FRONTEND_TEXT_MAX];

		averr_set(err, "%s was made by '%s', %s by '%s'", tr->name,
		    frontend_text(&tr->fe, a1), va->name,
		    frontend_text(&va->fe, a2));
	} else if (featureset_speech_frames(tr) == 0) {
		averr_set(err, "%s has no speech frames to train on",
		    tr->name);
	} else if (train_check(&a->o, (int)tr->audio.cols,
	    featureset_speech_frames(tr), err) == 0) {
		return 0;
	}
	featureset_free(tr);
	featureset_free(va);
	return -1;
}

static int
cmd_train_exec(struct cmd_ctx *ctx, int argc, char **argv)
{
	const struct cmd_entry *cmd = &cmd_train_entry;
	struct train_args a;
	struct featureset tr, va;
	struct store *st;
	struct averr err;
	struct live lv;
	struct model model;
	struct train_result res;
	struct run_new rn;
	struct sigaction sa, old_int, old_term;
	char name[256], hidden[128], *config = NULL, *weights = NULL;
	char fe[FRONTEND_TEXT_MAX];
	const char *status;
	int trc, rc = CMD_FAIL;

	if (parse_args(argc, argv, &a) != 0)
		return CMD_USAGE;
	if (store_open(&st, ctx->db_path, STORE_OPEN_EXISTING, &err) != 0)
		return cmd_error(cmd, &err);
	if (load_sets(st, &a, &tr, &va, &err) != 0) {
		store_close(st);
		return cmd_error(cmd, &err);
	}
	memset(&lv, 0, sizeof lv);
	err.msg[0] = '\0';
	config = train_config_json(&a.o, a.train, a.valid, NULL);
	train_opt_hidden_text(&a.o, hidden, sizeof hidden);
	if (config == NULL) {
		averr_set(&err, "out of memory");
		goto out;
	}
	/* from here a signal stops the run instead of the process */
	stop_signal = 0;
	memset(&sa, 0, sizeof sa);
	sa.sa_handler = on_signal;
	sigemptyset(&sa.sa_mask);
	sa.sa_flags = SA_RESTART;
	sigaction(SIGINT, &sa, &old_int);
	sigaction(SIGTERM, &sa, &old_term);
	/* the run is recorded before training starts, in its own
	 * transaction, so that others see it running */
	if (store_begin(st, &err) != 0)
		goto restore;
	if (a.name != NULL)
		snprintf(name, sizeof name, "%s", a.name);
	else if (store_run_default_name(st, name, sizeof name, &err) != 0)
		goto rollback;
	memset(&rn, 0, sizeof rn);
	rn.name = name;
	rn.algo = train_algo_name(a.o.algo);
	rn.hidden = a.o.algo == TRAIN_RIDGE ? NULL : hidden;
	rn.nets = (a.o.joint ? 1 : VIS_DIMS) * a.o.committee;
	rn.config = config;
	rn.train_set = tr.name;
	rn.valid_set = va.name;
	rn.seed = (int64_t)a.o.seed;
	rn.max_epochs = a.o.max_epochs;
	rn.frontend = frontend_text(&tr.fe, fe);
	if (store_run_begin(st, &rn, &lv.run_id, &err) != 0)
		goto rollback;
	if (store_commit(st, &err) != 0)
		goto restore;

	lv.st = st;
	lv.nnets = rn.nets;
	lv.max_epochs = a.o.max_epochs;
	lv.last_flush = progress_now();
	progress_bar_init(&lv.bar, stderr);
	trc = train_model(&model, &tr, &va, &a.o, on_epoch, &lv, &res, &err);
	progress_bar_end(&lv.bar);
	if (lv.failed) {
		err = lv.err;
		trc = -1;
	}
	model.fe = tr.fe;
	if (trc == 0 && model_format(&model, &weights, &err) != 0)
		trc = -1;
	model_free(&model);
	status = trc != 0 ? "failed" : res.stop == TRAIN_STOP_CANCEL ?
	    "stopped" : "done";

	/* the end of the run: the last epochs and the result together */
	{
		struct averr ferr;
		char why[AVERR_MAX + 16];

		snprintf(why, sizeof why, "error: %s", err.msg);
		if (store_begin(st, &ferr) != 0 ||
		    store_run_progress(st, lv.run_id, lv.buf, lv.n,
		    lv.epochs, res.elapsed_s, &ferr) != 0 ||
		    store_run_finish(st, lv.run_id, status, trc != 0 ? why :
		    train_stop_word(res.stop), trc != 0 ? -1 : res.best_epoch,
		    trc != 0 ? NAN : res.best_valid_mse, lv.epochs,
		    res.elapsed_s, weights, &ferr) != 0 ||
		    store_commit(st, &ferr) != 0) {
			store_rollback(st);
			if (trc == 0)
				err = ferr;
			trc = -1;
			goto restore;
		}
	}
	if (trc == 0) {
		print_result(name, status, &res, a.o.joint, a.as_json);
		if (res.stop == TRAIN_STOP_CANCEL)
			fprintf(stderr, "avanim: train: stopped by a signal; "
			    "run %s keeps the best weights so far\n", name);
		rc = res.stop == TRAIN_STOP_CANCEL ? CMD_FAIL : CMD_OK;
	}
	goto restore;
rollback:
	store_rollback(st);
restore:
	sigaction(SIGINT, &old_int, NULL);
	sigaction(SIGTERM, &old_term, NULL);
out:
	free(lv.buf);
	free(weights);
	free(config);
	featureset_free(&tr);
	featureset_free(&va);
	store_close(st);
	if (rc == CMD_FAIL && err.msg[0] != '\0')
		return cmd_error(cmd, &err);
	return rc;
}
