/* cmd-train.c: avanim train: train a mapping, recorded live in the store. */
#include "config.h"

#include <signal.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "cmd.h"
#include "featureset.h"
#include "json.h"
#include "mlp.h"
#include "model.h"
#include "progress.h"
#include "run.h"
#include "store.h"
#include "store-run.h"
#include "store-set.h"
#include "table.h"
#include "train.h"
#include "train-opts.h"
#include "text.h"

static int cmd_train_exec(struct cmd_ctx *, int, char **);

enum { OPT_TRAIN = TRAIN_OPT_NEXT, OPT_VALID, OPT_NAME, OPT_JSON };

static const struct optdef train_options[] = {
	{ "train", OPT_TRAIN, "SET", "the set to train on (its speech "
	    "frames)" },
	{ "valid", OPT_VALID, "SET", "the set to stop early on" },
	{ "name", OPT_NAME, "NAME", "the run's name (default run-N)" },
	TRAIN_OPTIONS,
	{ "json", OPT_JSON, NULL, "print the result as JSON" },
	{ NULL, 0, NULL, NULL }
};

const struct cmd_entry cmd_train_entry = {
	.name = "train",
	.usage = "--train SET --valid SET [--name NAME] "
	    TRAIN_OPTIONS_USAGE " [--json]",
	.summary = "Train an audio-to-visual mapping; the run is recorded in "
	    "the store as it goes.",
	.options = train_options,
	.exec = cmd_train_exec,
};

/* What the epoch callback needs. */
struct live {
	struct run_record rec;
	int nnets, max_epochs;
	struct train_pace pace;
	struct progress_bar bar;
	int failed;
};

/* Record the epoch and move the bar; stop on a signal. */
static int
on_epoch(void *ctx, const struct train_epoch *e)
{
	struct live *lv = ctx;
	char stage[32];

	if (run_record_epoch(&lv->rec, e) != 0) {
		lv->failed = 1;
		return 1;
	}
	/* How far by what the algorithm will really do (the stopping rule,
	 * from the networks done), as the workbench shows it. */
	train_pace_add(&lv->pace, e);
	snprintf(stage, sizeof stage, "net %d/%d", e->net + 1, lv->nnets);
	progress_bar_update(&lv->bar, lv->nnets * train_pace_fraction(
	    &lv->pace, lv->nnets, lv->max_epochs), lv->nnets, stage);
	return cmd_stopped() != 0;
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
	struct train_opt_state s = { 0 };
	struct cmd_parse p;
	struct averr err;
	int c;

	memset(a, 0, sizeof *a);
	train_opts_default(&a->o);
	cmd_parse_init(&p, cmd, argc, argv);
	while ((c = cmd_getopt(&p)) != -1) {
		switch (c) {
		case OPT_TRAIN: a->train = p.arg; break;
		case OPT_VALID: a->valid = p.arg; break;
		case OPT_NAME: a->name = p.arg; break;
		case OPT_JSON: a->as_json = 1; break;
		case '?': return -1;
		default:
			if (train_opt_parse(c, p.arg, &a->o, &s, &err) !=
			    TRAIN_OPT_DONE) {
				cmd_usage(cmd, err.msg);
				return -1;
			}
		}
	}
	if (p.nargs != 0) {
		cmd_usage(cmd, "train takes no operands");
		return -1;
	}
	if (a->train == NULL || a->valid == NULL) {
		cmd_usage(cmd, a->valid != NULL ? "--train SET is missing" :
		    a->train != NULL ? "--valid SET is missing" :
		    "--train SET and --valid SET are missing");
		return -1;
	}
	if (a->name != NULL && name_check(a->name, "--name", &err) != 0) {
		cmd_usage(cmd, err.msg);
		return -1;
	}
	train_opts_settle(&a->o);
	if (train_opt_finish(&a->o, &s, &err) != 0) {
		cmd_usage(cmd, err.msg);
		return -1;
	}
	return 0;
}

static int
print_result(const char *name, const char *status,
    const struct train_result *r, const struct model *m, int as_json)
{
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
			json_kv_int(&j, "net", k + 1);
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
		return 0;
	}
	printf("run %s: %s (%s) after %d epochs in %.2f s, best valid MSE "
	    "%.6g\n", name, status, train_stop_word(r->stop), r->epochs,
	    r->elapsed_s, r->best_valid_mse);
	table_init(&t, 7, head);
	for (int k = 0; k < r->nnets; k++) {
		char predicts[16];

		model_net_text(m, k, predicts, sizeof predicts);
		table_addf(&t, "%d\t%s\t%d\t%d\t%.6g\t%.6g\t%s", k + 1,
		    predicts, r->net[k].epochs,
		    r->net[k].best_epoch, r->net[k].best_train_mse,
		    r->net[k].best_valid_mse, train_stop_word(r->net[k].stop));
	}
	return table_print(&t, stdout);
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
	struct averr err, ferr;
	struct live lv;
	struct model model;
	struct train_result res;
	struct run_start rs;
	struct cmd_stop stop;
	char *weights = NULL;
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
	model_init(&model);
	err.msg[0] = '\0';
	/* from here a signal stops the run instead of the process */
	/* SIGINT or SIGTERM: training stops after the current epoch. */
	cmd_stop_begin(&stop);
	/* the run is recorded before training starts, in its own
	 * transaction, so that others see it running; not when training
	 * cannot start for want of memory */
	memset(&rs, 0, sizeof rs);
	rs.name = a.name;
	rs.opts = &a.o;
	rs.train = &tr;
	rs.valid = &va;
	if (mlp_blas_headroom(&err) != 0 ||
	    run_record_begin(&lv.rec, st, &rs, &err) != 0)
		goto restore;
	lv.nnets = lv.rec.nnets;
	lv.max_epochs = a.o.max_epochs;
	train_pace_init(&lv.pace);
	progress_bar_init(&lv.bar, stderr);
	a.o.trace = train_trace_open();
	trc = train_model(&model, &tr, &va, &a.o, on_epoch, &lv, &res, &err);
	if (a.o.trace != NULL)
		fclose(a.o.trace);
	progress_bar_end(&lv.bar);
	if (lv.failed) {
		err = lv.rec.err;
		trc = -1;
	}
	if (trc == 0 && model_format(&model, &weights, &err) != 0)
		trc = -1;
	/* the end of the run: the last epochs and the result together */
	if (run_record_finish(&lv.rec, trc, &res, weights, err.msg,
	    &ferr) != 0) {
		if (trc == 0)
			err = ferr;
		goto restore;
	}
	if (trc == 0) {
		if (print_result(lv.rec.name, res.stop == TRAIN_STOP_CANCEL ?
		    "stopped" : "done", &res, &model, a.as_json) != 0) {
			averr_set(&err, "run %s is recorded, but its table: out "
			    "of memory", lv.rec.name);
			goto restore;
		}
		if (res.stop == TRAIN_STOP_CANCEL) {
			char why[RUN_WHY_MAX];
			struct averr uerr;

			/* The same words as show's "usable" line. */
			if (run_usable_named(st, lv.rec.name, why, sizeof why,
			    &uerr) < 0)
				snprintf(why, sizeof why, "was stopped");
			fprintf(stderr, "avanim: train: stopped by a signal; "
			    "run %s %s\n", lv.rec.name, why);
		}
		rc = res.stop == TRAIN_STOP_CANCEL ? CMD_FAIL : CMD_OK;
	}
restore:
	model_free(&model);
	cmd_stop_end(&stop);
	run_record_free(&lv.rec);
	free(weights);
	featureset_free(&tr);
	featureset_free(&va);
	store_close(st);
	if (rc == CMD_FAIL && err.msg[0] != '\0')
		return cmd_error(cmd, &err);
	return rc;
}
