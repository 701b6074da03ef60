/* train-opts.h: the training options that train and cv share. */
#ifndef AVANIM_APP_TRAIN_OPTS_H
#define AVANIM_APP_TRAIN_OPTS_H

#include <stddef.h>

#include "error.h"
#include "optdef.h"
#include "train.h"

/* The keys of the training options; a command's own keys start at
 * TRAIN_OPT_NEXT. */
enum {
	TRAIN_OPT_ALGO = OPTDEF_LONG_ONLY, TRAIN_OPT_HIDDEN, TRAIN_OPT_LAYERS,
	TRAIN_OPT_EPOCHS, TRAIN_OPT_GOAL, TRAIN_OPT_SEED, TRAIN_OPT_PERDIM,
	TRAIN_OPT_JOINT, TRAIN_OPT_COMMITTEE, TRAIN_OPT_SMOOTH,
	TRAIN_OPT_LAMBDA,
	TRAIN_OPT_NEXT
};

/* The training options, declared once: the entries of struct optdef
 * for a command's option table (train_optdefs holds them alone). */
#define TRAIN_OPTIONS \
	{ "algo", TRAIN_OPT_ALGO, "ALGO", "lm, rprop (default), adam or " \
	    "ridge" }, \
	{ "hidden", TRAIN_OPT_HIDDEN, "N", "one hidden layer of N tanh " \
	    "units (default 20)" }, \
	{ "layers", TRAIN_OPT_LAYERS, "N,N...", "several hidden layers, " \
	    "e.g. 20,10" }, \
	{ "epochs", TRAIN_OPT_EPOCHS, "N", "the most epochs per network " \
	    "(default 1000)" }, \
	{ "goal", TRAIN_OPT_GOAL, "MSE", "stop when the training MSE is " \
	    "this low (pixels^2, default 0)" }, \
	{ "seed", TRAIN_OPT_SEED, "N", "the random seed of the initial " \
	    "weights (default 1)" }, \
	{ "per-dim", TRAIN_OPT_PERDIM, NULL, "one network per visual " \
	    "dimension (default)" }, \
	{ "joint", TRAIN_OPT_JOINT, NULL, "one network with the 3 outputs" }, \
	{ "committee", TRAIN_OPT_COMMITTEE, "K", "K networks for each, " \
	    "their predictions averaged (default 3)" }, \
	{ "smooth", TRAIN_OPT_SMOOTH, "N", "moving-average window of the " \
	    "predicted track, odd (default 3; 1 for none)" }, \
	{ "lambda", TRAIN_OPT_LAMBDA, "L", "ridge: the penalty (default " \
	    "0.001)" }

/* The training options alone, ending with { NULL }. */
extern const struct optdef train_optdefs[];

/* The synopsis of the training options, for a command's .usage. */
#define TRAIN_OPTIONS_USAGE \
	"[--algo lm|rprop|adam|ridge]\n" \
	"[--hidden N | --layers N,N...] [--epochs N] [--goal MSE] " \
	"[--seed N] [--per-dim | --joint] [--committee K] [--smooth N] " \
	"[--lambda L]"

/* What the options seen so far were, for the checks across them;
 * zeroed before the first option. */
struct train_opt_state {
	int shape;		/* --hidden and --layers seen */
	int mode;		/* TRAIN_OPT_PERDIM, _JOINT or 0 */
};

/* What train_opt_parse did with an option. */
enum {
	TRAIN_OPT_USAGE = -1,	/* a usage error, said in err */
	TRAIN_OPT_DONE = 0,	/* c was a training option, now in o */
	TRAIN_OPT_NOT_MINE = 1	/* c is not a training option */
};

/* Parse the training option c with argument arg (NULL for none) into o,
 * refusing --hidden or --layers given twice and --per-dim with --joint
 * as they come; returns a TRAIN_OPT_* code, with the usage error in err
 * for TRAIN_OPT_USAGE. */
int train_opt_parse(int c, const char *arg, struct train_opts *o,
    struct train_opt_state *s, struct averr *err);

/* The checks once all options are parsed (ridge has no hidden layer);
 * 0, or -1 with the usage error in err. */
int train_opt_finish(const struct train_opts *o,
    const struct train_opt_state *s, struct averr *err);

/*
 * The value of the training option key in o as its command line gives
 * it ("rprop", "20", "0.001") into buf of size bytes: what the new-run
 * form shows and starts train with. For a flag, "yes" when o has it set,
 * "no" when not; "" for --hidden or --layers when o has the other
 * shape. -1 (buf "") for a key it does not know.
 */
int train_opt_text(int key, const struct train_opts *o, char *buf,
    size_t size);

/* The hidden layer sizes as text ("20" or "20,10") into buf of size
 * bytes; "" for ridge, which has none. */
void train_opt_hidden_text(const struct train_opts *o, char *buf,
    size_t size);

/* A run's configuration, every training option of o with the names of
 * its training and validation sets, as a JSON object on one line, as
 * runs store it; by, when not NULL, adds a member "by" naming what made
 * the run. malloc'd, the caller frees; NULL when out of memory. */
char *train_config_json(const struct train_opts *o, const char *train,
    const char *valid, const char *by);

#endif
