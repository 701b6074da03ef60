/* cmd-train-opts.h: the training options that train and cv share. */
#ifndef AVANIM_CMD_TRAIN_OPTS_H
#define AVANIM_CMD_TRAIN_OPTS_H

#include <stddef.h>

#include "cmd.h"
#include "train.h"

/* The getopt codes of the training options; a command's own codes start
 * at TRAIN_OPT_NEXT. */
enum {
	TRAIN_OPT_ALGO = 256, TRAIN_OPT_HIDDEN, TRAIN_OPT_LAYERS,
	TRAIN_OPT_EPOCHS, TRAIN_OPT_GOAL, TRAIN_OPT_SEED, TRAIN_OPT_PERDIM,
	TRAIN_OPT_JOINT, TRAIN_OPT_COMMITTEE, TRAIN_OPT_SMOOTH,
	TRAIN_OPT_LAMBDA, TRAIN_OPT_CONTEXT, TRAIN_OPT_DELTAS,
	TRAIN_OPT_NOISE, TRAIN_OPT_CENTER, TRAIN_OPT_COMMITTEE_BY,
	TRAIN_OPT_PATIENCE, TRAIN_OPT_CHECK_EVERY, TRAIN_OPT_LR,
	TRAIN_OPT_NEXT
};

/* The struct option entries of the training options, for a command's
 * long option table (which needs <getopt.h>). */
#define TRAIN_OPTIONS_LONG \
	{ "algo", required_argument, NULL, TRAIN_OPT_ALGO }, \
	{ "hidden", required_argument, NULL, TRAIN_OPT_HIDDEN }, \
	{ "layers", required_argument, NULL, TRAIN_OPT_LAYERS }, \
	{ "epochs", required_argument, NULL, TRAIN_OPT_EPOCHS }, \
	{ "goal", required_argument, NULL, TRAIN_OPT_GOAL }, \
	{ "seed", required_argument, NULL, TRAIN_OPT_SEED }, \
	{ "per-dim", no_argument, NULL, TRAIN_OPT_PERDIM }, \
	{ "joint", no_argument, NULL, TRAIN_OPT_JOINT }, \
	{ "committee", required_argument, NULL, TRAIN_OPT_COMMITTEE }, \
	{ "smooth", required_argument, NULL, TRAIN_OPT_SMOOTH }, \
	{ "lambda", required_argument, NULL, TRAIN_OPT_LAMBDA }, \
	{ "context", required_argument, NULL, TRAIN_OPT_CONTEXT }, \
	{ "deltas", required_argument, NULL, TRAIN_OPT_DELTAS }, \
	{ "noise", required_argument, NULL, TRAIN_OPT_NOISE }, \
	{ "center-targets", required_argument, NULL, TRAIN_OPT_CENTER }, \
	{ "committee-by", required_argument, NULL, TRAIN_OPT_COMMITTEE_BY }, \
	{ "patience", required_argument, NULL, TRAIN_OPT_PATIENCE }, \
	{ "check-every", required_argument, NULL, TRAIN_OPT_CHECK_EVERY }, \
	{ "lr", required_argument, NULL, TRAIN_OPT_LR }

/* The synopsis of the training options, for a command's .usage. */
#define TRAIN_OPTIONS_USAGE \
	"[--algo ALGO | --algo w=ALGO,h1=ALGO,h2=ALGO]\n" \
	"[--hidden N | --layers N,N...] [--epochs N] [--goal MSE] " \
	"[--seed N] [--per-dim | --joint] [--committee K] " \
	"[--committee-by repetition|valid] [--smooth N] [--lambda L] " \
	"[--context K[:STEP]] [--deltas all|none|DIMS] [--noise SIGMA] " \
	"[--center-targets repetition|none|DIMS] [--patience EPOCHS] " \
	"[--check-every N] [--lr RATE]"

/* The help lines of the training options, for a command's .options. */
#define TRAIN_OPTIONS_HELP \
	"  --algo ALGO       lm, rprop, adam, gd or ridge for every " \
	"dimension, or one each:\n" \
	"                    w=adam,h1=ridge,h2=adam (the default)\n" \
	"  --hidden N        one hidden layer of N tanh units (default " \
	"20)\n" \
	"  --layers N,N...   several hidden layers, e.g. 20,10\n" \
	"  --epochs N        the most epochs per network (default 1000)\n" \
	"  --goal MSE        stop when the training MSE is this low " \
	"(pixels^2, default 0)\n" \
	"  --seed N          the random seed of the initial weights " \
	"(default 1)\n" \
	"  --per-dim         one network per visual dimension (default)\n" \
	"  --joint           one network for the dimensions that share an " \
	"algorithm and\n" \
	"                    inputs (default)\n" \
	"  --committee K     K networks for each, their predictions " \
	"averaged (default 3)\n" \
	"  --committee-by B  repetition: member j stops early on the j-th " \
	"training\n" \
	"                    repetition from the end (default); valid: " \
	"every member\n" \
	"                    stops on the validation set\n" \
	"  --smooth N        moving-average window of the predicted " \
	"track, odd (default 3; 1 for none)\n" \
	"  --lambda L        ridge: the penalty on z-scored inputs, as " \
	"Ridge(alpha) (default 1)\n" \
	"  --context K[:STEP]  the frame's own coefficients of frames t-K, " \
	"t-K+STEP, ..., t+K\n" \
	"                    instead of the set's features; per dimension " \
	"as w=10:2,h2=10:2\n" \
	"                    (default w=10:2,h2=10:2; 0 for none)\n" \
	"  --deltas D        add deltas and delta-deltas of the own " \
	"coefficients: all, none\n" \
	"                    or dimensions such as h1 (default h1)\n" \
	"  --noise SIGMA     fresh Gaussian noise on the z-scored inputs " \
	"each epoch (default 1)\n" \
	"  --center-targets C  each training repetition's mean target " \
	"becomes the training\n" \
	"                    mean: repetition (every dimension), none, or " \
	"dimensions\n" \
	"                    such as w,h2 (the default)\n" \
	"  --patience EPOCHS stop after this many epochs without a better " \
	"validation error\n" \
	"                    (default 400)\n" \
	"  --check-every N   epochs between validation checks (default 5)\n" \
	"  --lr RATE         adam's learning rate (default 0.003)\n"

/* What the options seen so far were, for the checks across them;
 * zeroed before the first option. */
struct train_opt_state {
	int shape;		/* --hidden and --layers seen */
	int mode;		/* TRAIN_OPT_PERDIM, _JOINT or 0 */
	long patience;		/* --patience, epochs; 0 when not given */
};

/* What train_opt_parse did with an option. */
enum {
	TRAIN_OPT_USAGE = -1,	/* a usage error, printed for cmd */
	TRAIN_OPT_DONE = 0,	/* c was a training option, now in o */
	TRAIN_OPT_NOT_MINE = 1	/* c is not a training option */
};

/* Parse the training option c with argument arg (NULL for none) into o,
 * refusing --hidden or --layers given twice and --per-dim with --joint
 * as they come; returns a TRAIN_OPT_* code. */
int train_opt_parse(const struct cmd_entry *cmd, int c, const char *arg,
    struct train_opts *o, struct train_opt_state *s);

/* The checks once all options are parsed (ridge has no hidden layer),
 * and --patience in validation checks;
 * 0, or -1 after printing a usage error for cmd. */
int train_opt_finish(const struct cmd_entry *cmd, struct train_opts *o,
    const struct train_opt_state *s);

/* The hidden layer sizes as text ("20" or "20,10") into buf of size
 * bytes; "" for ridge, which has none. */
void train_opt_hidden_text(const struct train_opts *o, char *buf,
    size_t size);

/* A run's configuration, every training option of o with the names of
 * its training and validation sets, as a JSON object on one line, as
 * runs store it; by, when not NULL, adds a member "by" naming what made
 * the run. malloc'd, the caller frees; NULL when out of memory. */
/* The file named by AVANIM_TRACE_TRAINER, opened to append, for
 * o->trace (what the trainer receives, see avanim(1)); NULL when the
 * variable is unset or the file cannot be opened (said on stderr). */
FILE *train_trace_open(void);

/* The members of a configuration object for o (algorithm, inputs,
 * committee, stopping, parameters), into the open JSON object j. */
struct json;
void train_config_members(struct json *j, const struct train_opts *o);

char *train_config_json(const struct train_opts *o, const char *train,
    const char *valid, const char *by);

#endif
