/* train-opts.h: the training options that train and cv share. */
#ifndef AVANIM_APP_TRAIN_OPTS_H
#define AVANIM_APP_TRAIN_OPTS_H

#include <stddef.h>
#include <stdio.h>

#include "error.h"
#include "optdef.h"
#include "train.h"

struct json;

/* The keys of the training options; a command's own keys start at
 * TRAIN_OPT_NEXT. */
enum {
	TRAIN_OPT_ALGO = OPTDEF_LONG_ONLY, TRAIN_OPT_HIDDEN, TRAIN_OPT_LAYERS,
	TRAIN_OPT_EPOCHS, TRAIN_OPT_GOAL, TRAIN_OPT_SEED, TRAIN_OPT_PERDIM,
	TRAIN_OPT_JOINT, TRAIN_OPT_COMMITTEE, TRAIN_OPT_SMOOTH,
	TRAIN_OPT_LAMBDA, TRAIN_OPT_CONTEXT, TRAIN_OPT_DELTAS,
	TRAIN_OPT_NOISE, TRAIN_OPT_CENTER, TRAIN_OPT_COMMITTEE_BY,
	TRAIN_OPT_PATIENCE, TRAIN_OPT_CHECK_EVERY, TRAIN_OPT_LR,
	TRAIN_OPT_CENTER_INPUTS, TRAIN_OPT_LOOKAHEAD, TRAIN_OPT_NEXT
};

/* The training options, declared once, for the option table of a
 * command whose request T holds a struct train_args as member M (the
 * rows keep their TRAIN_OPT_* keys, which train_opt_text and the
 * workbench read). */
#define TRAIN_OPTIONS(T, M) TRAIN_OPTIONS_PARSED_BY(T, M, train_option)

/* The same rows, each parsed by F (an optdef_callback) instead. */
#define TRAIN_OPTIONS_PARSED_BY(T, M, F) \
	OPT_CALLBACK(TRAIN_OPT_ALGO, "algo", "ALGO", T, M, \
	    F, TRAIN_OPT_ALGO, \
	    "lm, rprop, adam, gd or ridge for every dimension, or one " \
	    "each: w=adam,h1=ridge,h2=adam (the default)"), \
	OPT_CALLBACK(TRAIN_OPT_HIDDEN, "hidden", "N", T, M, \
	    F, TRAIN_OPT_HIDDEN, \
	    "one hidden layer of N tanh units (default 20)"), \
	OPT_CALLBACK(TRAIN_OPT_LAYERS, "layers", "N,N...", T, M, \
	    F, TRAIN_OPT_LAYERS, \
	    "several hidden layers, e.g. 20,10"), \
	OPT_CALLBACK(TRAIN_OPT_EPOCHS, "epochs", "N", T, M, \
	    F, TRAIN_OPT_EPOCHS, \
	    "the most epochs per network (default 600)"), \
	OPT_CALLBACK(TRAIN_OPT_GOAL, "goal", "MSE", T, M, \
	    F, TRAIN_OPT_GOAL, \
	    "stop when the training MSE is this low (pixels^2, default 0)"), \
	OPT_CALLBACK(TRAIN_OPT_SEED, "seed", "N", T, M, \
	    F, TRAIN_OPT_SEED, \
	    "the random seed of the initial weights and the noise (default " \
	    "1)"), \
	OPT_CALLBACK(TRAIN_OPT_PERDIM, "per-dim", NULL, T, M, \
	    F, TRAIN_OPT_PERDIM, \
	    "one network per visual dimension"), \
	OPT_CALLBACK(TRAIN_OPT_JOINT, "joint", NULL, T, M, \
	    F, TRAIN_OPT_JOINT, \
	    "one network for the dimensions that share an algorithm and " \
	    "inputs, learning all three (default)"), \
	OPT_CALLBACK(TRAIN_OPT_COMMITTEE, "committee", "K", T, M, \
	    F, TRAIN_OPT_COMMITTEE, \
	    "K members, their predictions averaged (default 7)"), \
	OPT_CALLBACK(TRAIN_OPT_COMMITTEE_BY, "committee-by", "B", T, M, \
	    F, TRAIN_OPT_COMMITTEE_BY, \
	    "repetition: member j stops early on the j-th training " \
	    "repetition from the end (default); valid: every member on the " \
	    "validation set"), \
	OPT_CALLBACK(TRAIN_OPT_SMOOTH, "smooth", "N", T, M, \
	    F, TRAIN_OPT_SMOOTH, \
	    "moving-average window of the predicted track, odd (default 3; " \
	    "1 for none)"), \
	OPT_CALLBACK(TRAIN_OPT_LAMBDA, "lambda", "L", T, M, \
	    F, TRAIN_OPT_LAMBDA, \
	    "ridge: the penalty on z-scored inputs, as Ridge(alpha) " \
	    "(default 10)"), \
	OPT_CALLBACK(TRAIN_OPT_CONTEXT, "context", "K[:STEP]", T, M, \
	    F, TRAIN_OPT_CONTEXT, \
	    "the frame's own coefficients of frames t-K, t-K+STEP, ..., " \
	    "t+K instead of the set's features; per dimension as " \
	    "w=8:1,h2=12:2 (the default; 0 for none)"), \
	OPT_CALLBACK(TRAIN_OPT_DELTAS, "deltas", "D", T, M, \
	    F, TRAIN_OPT_DELTAS, \
	    "add deltas and delta-deltas of the own coefficients: all, " \
	    "none or dimensions such as h1 (default all)"), \
	OPT_CALLBACK(TRAIN_OPT_NOISE, "noise", "SIGMA", T, M, \
	    F, TRAIN_OPT_NOISE, \
	    "fresh Gaussian noise on the z-scored inputs each epoch " \
	    "(default 1)"), \
	OPT_CALLBACK(TRAIN_OPT_CENTER, "center-targets", "C", T, M, \
	    F, TRAIN_OPT_CENTER, \
	    "each training repetition's mean target becomes the training " \
	    "mean: repetition (every dimension), none, or dimensions such " \
	    "as w,h2 (the default)"), \
	OPT_CALLBACK(TRAIN_OPT_CENTER_INPUTS, "center-inputs", "C", T, M, \
	    F, TRAIN_OPT_CENTER_INPUTS, \
	    "each repetition of a set loses its mean input over its speech " \
	    "frames (cepstral mean normalisation), in training and " \
	    "prediction: repetition (every dimension), none, dimensions " \
	    "such as w, or per dimension cmn, both (a committee on the " \
	    "inputs as they are and one on them centred, averaged) or " \
	    "none, as w=both (the default)"), \
	OPT_CALLBACK(TRAIN_OPT_PATIENCE, "patience", "EPOCHS", T, M, \
	    F, TRAIN_OPT_PATIENCE, \
	    "stop after this many epochs without a better validation error " \
	    "(default 100)"), \
	OPT_CALLBACK(TRAIN_OPT_CHECK_EVERY, "check-every", "N", T, M, \
	    F, TRAIN_OPT_CHECK_EVERY, \
	    "epochs between validation checks (default 5)"), \
	OPT_CALLBACK(TRAIN_OPT_LR, "lr", "RATE", T, M, \
	    F, TRAIN_OPT_LR, \
	    "adam's learning rate (default 0.01)"), \
	OPT_CALLBACK(TRAIN_OPT_LOOKAHEAD, "lookahead", "MS", T, M, \
	    F, TRAIN_OPT_LOOKAHEAD, \
	    "for live use: the inputs, deltas and smoothing of a frame use " \
	    "at most MS of the future (to the nearest frame), no input " \
	    "centring (default smoothing 1)")

/* The training options alone, ending with { NULL }. */
extern const struct optdef train_optdefs[];

/* What the options seen so far were, for the checks across them;
 * zeroed before the first option. */
struct train_opt_state {
	int shape;		/* --hidden and --layers seen */
	int mode;		/* TRAIN_OPT_PERDIM, _JOINT or 0 */
	long patience;		/* --patience, epochs; 0 when not given */
	int smooth;		/* --smooth seen */
	int center_inputs;	/* --center-inputs seen */
	int lr;			/* --lr seen */
	int lambda;		/* --lambda seen */
	int noise;		/* --noise seen */
	int epochs;		/* --epochs seen */
	int goal;		/* --goal seen */
	int seed;		/* --seed seen */
	int check_every;	/* --check-every seen */
	int committee;		/* --committee's K; 0 when not given */
};

/* The destination of the TRAIN_OPTIONS rows: the options and what was
 * seen of them; o set up with train_opts_default, s zeroed, and
 * train_opt_finish once all are parsed. */
struct train_args {
	struct train_opts o;
	struct train_opt_state s;
};

/* The parser of a TRAIN_OPTIONS row: dest is the struct train_args. */
int train_option(void *dest, const struct optdef *o, const char *arg,
    struct averr *err);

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

/* The checks once all options are parsed (ridge has no hidden layer),
 * and --patience in validation checks; 0, or -1 with the usage error in
 * err. */
int train_opt_finish(struct train_opts *o, const struct train_opt_state *s,
    struct averr *err);

/* Whether the training option key changes what o trains: a hidden
 * shape, --lr, --noise and --lambda only when a dimension's algorithm
 * has or reads them, and what counts epochs, --seed and --committee
 * only when a dimension is not ridge; every other option always. When
 * not, why, in one line naming the option, into why of size bytes (""
 * when it is used). train_opt_finish refuses any of these given and
 * unused but --committee 1 and --noise 0, which ask for what ridge
 * alone does. */
int train_opt_used(int key, const struct train_opts *o, char *why,
    size_t size);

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

/* "hidden": the hidden layer sizes as a JSON list of integers, null for
 * ridge, which has none (avanim(5), JSON). */
void train_opt_hidden_json(struct json *j, const struct train_opts *o);

/* A run's configuration, every training option of o with the names of
 * its training and validation sets, as a JSON object on one line, as
 * runs store it; by, when not NULL, adds a member "by" naming what made
 * the run. malloc'd, the caller frees; NULL when out of memory. */
/* The file named by AVANIM_TRACE_TRAINER, opened to append, for
 * o->trace (what the trainer receives, see avanim(1)); NULL when the
 * variable is unset or the file cannot be opened (said on stderr). */
FILE *train_trace_open(void);

/* The members of a configuration object for o (algorithm, inputs,
 * committee, stopping, parameters), into the open JSON object j; a
 * member whose option does not apply to o (train_opt_used: the epochs,
 * seed and committee_by of ridge alone, the noise of ridge and lm) is
 * null,
 * an algorithm's own parameters only there when it is used. */
struct json;
void train_config_members(struct json *j, const struct train_opts *o);

char *train_config_json(const struct train_opts *o, const char *train,
    const char *valid, const char *by);

#endif
