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
	    "[--algo lm|rprop|adam|ridge]\n"
	    "[--hidden N | --layers N,N...] [--epochs N] [--goal MSE] "
	    "[--seed N] [--per-dim | --joint] [--committee K] [--smooth N] "
	    "[--lambda L] [--json]",
	.summary = "Train an audio-to-visual mapping; the run is recorded in "
	    "the store as it goes.",
	.options =
	    "  --train SET       the set to train on (its speech frames)\n"
	    "  --valid SET       the set to stop early on\n"
	    "  --name NAME       the run's name (default run-N)\n"
	    "  --algo ALGO       lm, rprop (default), adam or ridge\n"
	    "  --hidden N        one hidden layer of N tanh units (default "
	    "20)\n"
	    "  --layers N,N...   several hidden layers, e.g. 20,10\n"
	    "  --epochs N        the most epochs per network (default 1000)\n"
	    "  --goal MSE        stop when the training MSE is this low "
	    "(pixels^2, default 0)\n"
	    "  --seed N          the random seed of the initial weights "
	    "(default 1)\n"
	    "  --per-dim         one network per visual dimension (default)\n"
	    "  --joint           one network with the 3 outputs\n"
	    "  --committee K     K networks for each, their predictions "
	    "averaged (default 3)\n"
	    "  --smooth N        moving-average window of the predicted "
	    "track, odd (default 3; 1 for none)\n"
	    "  --lambda L        ridge: the penalty (default 0.001)\n"
	    "  --json            print the result as JSON\n",
	.exec = cmd_train_exec,
};

enum { OPT_TRAIN = 256, OPT_VALID, OPT_NAME, OPT_ALGO, OPT_HIDDEN,
    OPT_LAYERS, OPT_EPOCHS, OPT_GOAL, OPT_SEED, OPT_PERDIM, OPT_JOINT,
    OPT_SMOOTH, OPT_LAMBDA, OPT_JSON, OPT_COMMITTEE };

static const struct option train_longopts[] = {
	{ "train", required_argument, NULL, OPT_TRAIN },
	{ "valid", required_argument, NULL, OPT_VALID },
	{ "name", required_argument, NULL, OPT_NAME },
	{ "algo", required_argument, NULL, OPT_ALGO },
	{ "hidden", required_argument, NULL, OPT_HIDDEN },
	{ "layers", required_argument, NULL, OPT_LAYERS },
	{ "epochs", required_argument, NULL, OPT_EPOCHS },
	{ "goal", required_argument, NULL, OPT_GOAL },
	{ "seed", required_argument, NULL, OPT_SEED },
	{ "per-dim", no_argument, NULL, OPT_PERDIM },
	{ "joint", no_argument, NULL, OPT_JOINT },
	{ "committee", required_argument, NULL, OPT_COMMITTEE },
	{ "smooth", required_argument, NULL, OPT_SMOOTH },
	{ "lambda", required_argument, NULL, OPT_LAMBDA },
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

static int
parse_layers(const char *arg, struct train_opts *o)
{
	const char *p = arg;

	o->nhidden = 0;
	while (*p != '\0') {
		char *end;
		long v = strtol(p, &end, 10);

		if (end == p || v < 1 || v > MLP_MAX_UNITS ||
		    o->nhidden == MLP_MAX_LAYERS - 1 ||
		    (*end != ',' && *end != '\0'))
			return -1;
		o->hidden[o->nhidden++] = (int)v;
		p = *end == ',' ? end + 1 : end;
		if (*end == ',' && *p == '\0')
			return -1;
	}
	return o->nhidden > 0 ? 0 : -1;
}

struct train_args {
	const char *train, *valid, *name;
	int as_json;
	struct train_opts o;
};

static int
parse_args(int argc, char **argv, struct train_args *a)
{
	const struct cmd_entry *cmd = &cmd_train_entry;
	int c, shape = 0, mode = 0;
	long v;
	double d;

	memset(a, 0, sizeof *a);
	train_opts_default(&a->o);
	optind = 1;
	while ((c = cmd_getopt(cmd, argc, argv, "", train_longopts)) != -1) {
		switch (c) {
		case OPT_TRAIN: a->train = optarg; break;
		case OPT_VALID: a->valid = optarg; break;
		case OPT_NAME: a->name = optarg; break;
		case OPT_JSON: a->as_json = 1; break;
		case OPT_ALGO:
			if (train_algo_parse(optarg, &a->o.algo) != 0) {
				cmd_usage(cmd, "--algo is lm, rprop, adam or "
				    "ridge");
				return -1;
			}
			break;
		case OPT_HIDDEN:
			if (shape++ || cmd_parse_long(cmd, "--hidden", optarg,
			    1, MLP_MAX_UNITS, &v) != 0) {
				if (shape > 1)
					cmd_usage(cmd, "give --hidden or "
					    "--layers once");
				return -1;
			}
			a->o.hidden[0] = (int)v;
			a->o.nhidden = 1;
			break;
		case OPT_LAYERS:
			if (shape++ || parse_layers(optarg, &a->o) != 0) {
				cmd_usage(cmd, shape > 1 ? "give --hidden or "
				    "--layers once" : "--layers takes sizes "
				    "like 20,10 (at most 7 layers)");
				return -1;
			}
			break;
		case OPT_EPOCHS:
			if (cmd_parse_long(cmd, "--epochs", optarg, 1,
			    100000000, &v) != 0)
				return -1;
			a->o.max_epochs = (int)v;
			break;
		case OPT_GOAL:
			if (cmd_parse_double(cmd, "--goal", optarg, &d) != 0)
				return -1;
			if (d < 0) {
				cmd_usage(cmd, "--goal must be at least 0");
				return -1;
			}
			a->o.goal = d;
			break;
		case OPT_SEED:
			if (cmd_parse_long(cmd, "--seed", optarg, 0,
			    2147483647L, &v) != 0)
				return -1;
			a->o.seed = (uint64_t)v;
			break;
		case OPT_PERDIM:
		case OPT_JOINT:
			if (mode != 0 && mode != c) {
				cmd_usage(cmd, "--per-dim and --joint exclude "
				    "each other");
				return -1;
			}
			mode = c;
			a->o.joint = c == OPT_JOINT;
			break;
		case OPT_COMMITTEE:
			if (cmd_parse_long(cmd, "--committee", optarg, 1,
			    MODEL_MAX_COMMITTEE, &v) != 0)
				return -1;
			a->o.committee = (int)v;
			break;
		case OPT_SMOOTH:
			if (cmd_parse_long(cmd, "--smooth", optarg, 1, 1001,
			    &v) != 0)
				return -1;
			if (v % 2 == 0) {
				cmd_usage(cmd, "--smooth must be odd (1, 3, 5, "
				    "...)");
				return -1;
			}
			a->o.smooth = (int)v;
			break;
		case OPT_LAMBDA:
			if (cmd_parse_double(cmd, "--lambda", optarg, &d) != 0)
				return -1;
			if (d < 0) {
				cmd_usage(cmd, "--lambda must be at least 0");
				return -1;
			}
			a->o.lambda = d;
			break;
		default:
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
	if (a->o.algo == TRAIN_RIDGE && shape) {
		cmd_usage(cmd, "ridge regression has no hidden layer");
		return -1;
	}
	return 0;
}

/* "20" or "20,10"; NULL for ridge. */
static char *
hidden_text(const struct train_opts *o)
{
	char buf[128] = "";
	size_t len = 0;

	if (o->algo == TRAIN_RIDGE)
		return NULL;
	for (int l = 0; l < o->nhidden; l++)
		len += (size_t)snprintf(buf + len, sizeof buf - len, "%s%d",
		    l ? "," : "", o->hidden[l]);
	return strdup(buf);
}

/* Put a pretty-printed JSON text on one line, in place: a newline and
 * the indent after it become one space (strings hold no raw newlines,
 * the writer escapes them). */
static void
compact(char *s)
{
	char *out = s;

	for (char *p = s; *p != '\0'; p++) {
		if (*p == '\n') {
			while (p[1] == ' ')
				p++;
			if (out > s && out[-1] != '{' && out[-1] != '[' &&
			    p[1] != '}' && p[1] != ']' && p[1] != '\0')
				*out++ = ' ';
			continue;
		}
		*out++ = *p;
	}
	*out = '\0';
}

/* The configuration as JSON text on one line (malloc'd). */
static char *
config_json(const struct train_args *a)
{
	const struct train_opts *o = &a->o;
	char *text = NULL;
	size_t len;
	FILE *fp = open_memstream(&text, &len);
	struct json j;

	if (fp == NULL)
		return NULL;
	json_init(&j, fp);
	json_object_begin(&j);
	json_kv_string(&j, "algo", train_algo_name(o->algo));
	json_key(&j, "hidden");
	json_array_begin(&j);
	for (int l = 0; o->algo != TRAIN_RIDGE && l < o->nhidden; l++)
		json_int(&j, o->hidden[l]);
	json_array_end(&j);
	json_kv_string(&j, "mode", o->joint ? "joint" : "per-dim");
	json_kv_int(&j, "committee", o->committee);
	json_kv_string(&j, "train", a->train);
	json_kv_string(&j, "valid", a->valid);
	json_kv_int(&j, "epochs", o->max_epochs);
	json_kv_double(&j, "goal", o->goal);
	json_kv_int(&j, "max_fail", o->max_fail);
	json_kv_double(&j, "min_grad", o->min_grad);
	json_kv_int(&j, "seed", (int64_t)o->seed);
	json_kv_int(&j, "smooth", o->smooth);
	if (o->algo == TRAIN_LM) {
		json_kv_double(&j, "mu", o->mu);
		json_kv_double(&j, "mu_dec", o->mu_dec);
		json_kv_double(&j, "mu_inc", o->mu_inc);
		json_kv_double(&j, "mu_max", o->mu_max);
	} else if (o->algo == TRAIN_RPROP) {
		json_kv_double(&j, "delta0", o->rp_delta0);
		json_kv_double(&j, "delta_inc", o->rp_inc);
		json_kv_double(&j, "delta_dec", o->rp_dec);
		json_kv_double(&j, "delta_max", o->rp_max);
	} else if (o->algo == TRAIN_ADAM) {
		json_kv_double(&j, "lr", o->lr);
		json_kv_double(&j, "beta1", o->beta1);
		json_kv_double(&j, "beta2", o->beta2);
		json_kv_double(&j, "weight_decay", o->weight_decay);
	} else {
		json_kv_double(&j, "lambda", o->lambda);
	}
	json_object_end(&j);
	if (fclose(fp) != 0) {
		free(text);
		return NULL;
	}
	compact(text);
	return text;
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
	char name[256], *config = NULL, *hidden = NULL, *weights = NULL;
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
	config = config_json(&a);
	hidden = hidden_text(&a.o);
	if (config == NULL || (a.o.algo != TRAIN_RIDGE && hidden == NULL)) {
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
	rn.hidden = hidden;
	rn.nets = (a.o.joint ? 1 : VIS_DIMS) * a.o.committee;
	rn.config = config;
	rn.train_set = tr.name;
	rn.valid_set = va.name;
	rn.seed = (int64_t)a.o.seed;
	rn.max_epochs = a.o.max_epochs;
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
	free(hidden);
	featureset_free(&tr);
	featureset_free(&va);
	store_close(st);
	if (rc == CMD_FAIL && err.msg[0] != '\0')
		return cmd_error(cmd, &err);
	return rc;
}
