/* train-opts.c: the training options that train and cv share. */
#include "config.h"

#include "train-opts.h"

#include <stddef.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "json.h"
#include "mlp.h"
#include "model.h"
#include "train.h"

/* train_optdefs' rows point into one of these (nothing parses them). */
struct train_rows {
	struct train_args args;
};

const struct optdef train_optdefs[] = {
	TRAIN_OPTIONS(struct train_rows, args),
	OPT_END
};

int
train_option(void *dest, const struct optdef *o, const char *arg,
    struct averr *err)
{
	struct train_args *a = dest;
	int rc = train_opt_parse(o->id, arg, &a->o, &a->s, err);

	if (rc == TRAIN_OPT_NOT_MINE)
		return averr_set(err, "--%s is not a training option",
		    o->name);
	return rc == TRAIN_OPT_DONE ? 0 : -1;
}

/* "20,10": hidden layer sizes into o; -1 when arg is not such a list. */
static int
parse_layers(const char *arg, struct train_opts *o)
{
	const char *p = arg;
	char *end;

	o->nhidden = 0;
	do {
		long v = strtol(p, &end, 10);

		if (end == p || v < 1 || v > MLP_MAX_UNITS ||
		    o->nhidden == MLP_MAX_LAYERS - 1 ||
		    (*end != ',' && *end != '\0'))
			return -1;
		o->hidden[o->nhidden++] = (int)v;
		p = end + 1;
	} while (*end == ',');
	return 0;
}

/* Say the usage error why in err; return TRAIN_OPT_USAGE. */
static int
usage_fail(struct averr *err, const char *why)
{
	averr_set(err, "%s", why);
	return TRAIN_OPT_USAGE;
}

/* --hidden N or --layers N,N..., once between them. */
static int
parse_shape(int c, const char *arg, struct train_opts *o,
    struct train_opt_state *s, struct averr *err)
{
	long v;

	if (s->shape++)
		return usage_fail(err, "give --hidden or --layers once");
	if (c == TRAIN_OPT_LAYERS) {
		if (parse_layers(arg, o) != 0)
			return usage_fail(err, "--layers takes sizes like "
			    "20,10 (at most 7 layers)");
		return TRAIN_OPT_DONE;
	}
	if (optdef_parse_long("--hidden", arg, 1, MLP_MAX_UNITS, &v,
	    err) != 0)
		return TRAIN_OPT_USAGE;
	o->hidden[0] = (int)v;
	o->nhidden = 1;
	return TRAIN_OPT_DONE;
}

/* A number at least 0 into out, for --goal and --lambda. */
static int
parse_nonneg(const char *opt, const char *arg, double *out,
    struct averr *err)
{
	double d;

	if (optdef_parse_double(opt, arg, &d, err) != 0)
		return TRAIN_OPT_USAGE;
	if (d < 0) {
		averr_set(err, "%s must be at least 0", opt);
		return TRAIN_OPT_USAGE;
	}
	*out = d;
	return TRAIN_OPT_DONE;
}

/* An integer option in lo..hi into out. */
static int
parse_int(const char *opt, const char *arg, long lo, long hi, int *out,
    struct averr *err)
{
	long v;

	if (optdef_parse_long(opt, arg, lo, hi, &v, err) != 0)
		return TRAIN_OPT_USAGE;
	*out = (int)v;
	return TRAIN_OPT_DONE;
}

/* --smooth N: an odd window. */
static int
parse_smooth(const char *arg, struct train_opts *o, struct averr *err)
{
	int v;

	if (parse_int("--smooth", arg, 1, 1001, &v, err) != TRAIN_OPT_DONE)
		return TRAIN_OPT_USAGE;
	if (v % 2 == 0)
		return usage_fail(err, "--smooth must be odd (1, 3, 5, ...)");
	o->smooth = v;
	return TRAIN_OPT_DONE;
}

/* --seed N: 0 to 2^31-1. */
static int
parse_seed(const char *arg, struct train_opts *o, struct averr *err)
{
	long v;

	if (optdef_parse_long("--seed", arg, 0, 2147483647L, &v, err) != 0)
		return TRAIN_OPT_USAGE;
	o->seed = (uint64_t)v;
	return TRAIN_OPT_DONE;
}

/* --per-dim or --joint, not both. */
static int
parse_mode(int c, struct train_opts *o, struct train_opt_state *s,
    struct averr *err)
{
	if (s->mode != 0 && s->mode != c)
		return usage_fail(err, "--per-dim and --joint exclude each "
		    "other");
	s->mode = c;
	o->joint = c == TRAIN_OPT_JOINT;
	return TRAIN_OPT_DONE;
}

/* The visual dimension named s of len bytes ("w", "h1", "h2"); -1. */
static int
dim_index(const char *s, size_t len)
{
	for (int d = 0; d < VIS_DIMS; d++)
		if (strlen(vis_dim_name(d)) == len &&
		    strncmp(s, vis_dim_name(d), len) == 0)
			return d;
	return -1;
}

/* Split arg at commas into "DIM=VALUE" items, calling item(d, value)
 * for each; every dimension once at most. -1 when malformed. */
static int
per_dim(const char *arg, int (*item)(int, const char *, void *), void *ctx)
{
	char buf[128], *save = NULL, *tok;
	unsigned seen = 0;

	if (strlen(arg) >= sizeof buf)
		return -1;
	strcpy(buf, arg);
	for (tok = strtok_r(buf, ",", &save); tok != NULL;
	    tok = strtok_r(NULL, ",", &save)) {
		char *eq = strchr(tok, '=');
		int d;

		if (eq == NULL || (d = dim_index(tok, (size_t)(eq - tok))) < 0 ||
		    (seen & (1u << d)) || item(d, eq + 1, ctx) != 0)
			return -1;
		seen |= 1u << d;
	}
	return seen != 0 ? 0 : -1;
}

static int
algo_item(int d, const char *v, void *ctx)
{
	struct train_opts *o = ctx;

	return train_algo_parse(v, &o->dim_algo[d]);
}

/* --algo ALGO or --algo w=ALGO,h1=ALGO,h2=ALGO (all three). */
static int
parse_algo(const char *arg, struct train_opts *o, struct averr *err)
{
	enum train_algo a;
	struct train_opts t = *o;

	if (train_algo_parse(arg, &a) == 0) {
		train_opts_set_algo(o, a);
		return TRAIN_OPT_DONE;
	}
	for (int d = 0; d < VIS_DIMS; d++)
		t.dim_algo[d] = (enum train_algo)-1;
	if (strchr(arg, '=') == NULL || per_dim(arg, algo_item, &t) != 0 ||
	    (int)t.dim_algo[0] < 0 || (int)t.dim_algo[1] < 0 ||
	    (int)t.dim_algo[2] < 0)
		return usage_fail(err, "--algo is lm, rprop, adam, gd or ridge, "
		    "or one for each of w, h1 and h2 (w=adam,h1=ridge,"
		    "h2=adam)");
	*o = t;
	o->recipe = 1;
	o->algo = o->dim_algo[0];
	if (o->dim_algo[1] == o->algo && o->dim_algo[2] == o->algo)
		o->recipe = 0;
	return TRAIN_OPT_DONE;
}

/* "K" or "K:STEP" into in; -1 when it is not. */
static int
context_value(const char *v, struct train_inputs *in)
{
	char *end;
	long k = strtol(v, &end, 10), step = 1;

	if (end == v || k < 0 || k > INPUTS_MAX_CONTEXT)
		return -1;
	if (*end == ':') {
		const char *p = end + 1;

		step = strtol(p, &end, 10);
		if (end == p || step < 1 || step > INPUTS_MAX_CONTEXT)
			return -1;
	}
	if (*end != '\0' || (k > 0 && k % step != 0))
		return -1;
	in->context = (int)k;
	in->step = k > 0 ? (int)step : 1;
	return 0;
}

static int
context_item(int d, const char *v, void *ctx)
{
	struct train_opts *o = ctx;

	return context_value(v, &o->in[d]);
}

/* --context K[:STEP] for every dimension, or DIM=K[:STEP],... (the
 * dimensions not named get none). */
static int
parse_context(const char *arg, struct train_opts *o, struct averr *err)
{
	struct train_opts t = *o;
	int bad;

	for (int d = 0; d < VIS_DIMS; d++) {
		t.in[d].context = 0;
		t.in[d].step = 1;
	}
	if (strchr(arg, '=') != NULL) {
		bad = per_dim(arg, context_item, &t) != 0;
	} else {
		bad = context_value(arg, &t.in[0]) != 0;
		t.in[1].context = t.in[2].context = t.in[0].context;
		t.in[1].step = t.in[2].step = t.in[0].step;
	}
	if (bad)
		return usage_fail(err, "--context takes K or K:STEP frames (K "
		    "a multiple of STEP, at most 50), or w=K:STEP,h2=K:STEP");
	for (int d = 0; d < VIS_DIMS; d++)
		o->in[d] = t.in[d];
	return TRAIN_OPT_DONE;
}

/* all (the word every), none, or dimensions "h1" or "w,h2" into *dims;
 * -1 when arg is none of those. */
static int
parse_dims(const char *arg, const char *every, unsigned *dims)
{
	const char *p = arg;

	*dims = 0;
	if (strcmp(arg, every) == 0) {
		*dims = 7;
		return 0;
	}
	if (strcmp(arg, "none") == 0)
		return 0;
	while (*p != '\0') {
		size_t len = strcspn(p, ",");
		int d = dim_index(p, len);

		if (d < 0 || (*dims & (1u << d)))
			return -1;
		*dims |= 1u << d;
		p += len;
		if (*p == ',' && *++p == '\0')
			return -1;
	}
	return *dims != 0 ? 0 : -1;
}

/* --deltas all, none, or dimensions "h1" or "w,h2". */
static int
parse_deltas(const char *arg, struct train_opts *o, struct averr *err)
{
	unsigned dims;

	if (parse_dims(arg, "all", &dims) != 0)
		return usage_fail(err, "--deltas is all, none or dimensions "
		    "such as h1 or w,h2");
	for (int d = 0; d < VIS_DIMS; d++)
		o->in[d].deltas = (dims >> d) & 1u;
	return TRAIN_OPT_DONE;
}

static int
center_item(int d, const char *v, void *ctx)
{
	struct train_opts *o = ctx;

	if (strcmp(v, "cmn") == 0)
		o->in[d].center = TRAIN_CENTER_CMN;
	else if (strcmp(v, "both") == 0)
		o->in[d].center = TRAIN_CENTER_BOTH;
	else if (strcmp(v, "none") == 0)
		o->in[d].center = TRAIN_CENTER_NONE;
	else
		return -1;
	return 0;
}

/* --center-inputs repetition, none or dimensions "w,h2" (those
 * centred), or per dimension w=both,h2=cmn (cmn, both or none; the
 * dimensions not named none). */
static int
parse_center_inputs(const char *arg, struct train_opts *o,
    struct averr *err)
{
	struct train_opts t = *o;
	unsigned dims;
	int bad;

	for (int d = 0; d < VIS_DIMS; d++)
		t.in[d].center = TRAIN_CENTER_NONE;
	if (strchr(arg, '=') != NULL) {
		bad = per_dim(arg, center_item, &t) != 0;
	} else {
		bad = parse_dims(arg, "repetition", &dims) != 0;
		for (int d = 0; !bad && d < VIS_DIMS; d++)
			t.in[d].center = (dims >> d) & 1u ?
			    TRAIN_CENTER_CMN : TRAIN_CENTER_NONE;
	}
	if (bad)
		return usage_fail(err, "--center-inputs is repetition (every "
		    "dimension), none, dimensions such as w,h2, or per "
		    "dimension cmn, both or none, as w=both,h2=cmn");
	for (int d = 0; d < VIS_DIMS; d++)
		o->in[d].center = t.in[d].center;
	return TRAIN_OPT_DONE;
}

/* An option that is one of two words; *out becomes 1 for yes, 0 for
 * no. */
static int
parse_choice(const char *opt, const char *arg, const char *yes,
    const char *no, int *out, struct averr *err)
{
	char why[128];

	if (strcmp(arg, yes) == 0 || strcmp(arg, no) == 0) {
		*out = strcmp(arg, yes) == 0;
		return TRAIN_OPT_DONE;
	}
	snprintf(why, sizeof why, "%s is %s or %s", opt, yes, no);
	return usage_fail(err, why);
}

/* The options of the inputs and of early stopping. */
static int
parse_more(int c, const char *arg, struct train_opts *o,
    struct train_opt_state *s, struct averr *err)
{
	int v;

	switch (c) {
	case TRAIN_OPT_CONTEXT:
		return parse_context(arg, o, err);
	case TRAIN_OPT_DELTAS:
		return parse_deltas(arg, o, err);
	case TRAIN_OPT_NOISE:
		s->noise = 1;
		return parse_nonneg("--noise", arg, &o->noise, err);
	case TRAIN_OPT_LR:
		s->lr = 1;
		if (parse_nonneg("--lr", arg, &o->lr, err) != TRAIN_OPT_DONE)
			return TRAIN_OPT_USAGE;
		return o->lr > 0 ? TRAIN_OPT_DONE :
		    usage_fail(err, "--lr must be above 0");
	case TRAIN_OPT_CENTER:
		if (parse_dims(arg, "repetition", &o->center) != 0)
			return usage_fail(err, "--center-targets is repetition "
			    "(every dimension), none, or dimensions such as "
			    "w,h2");
		return TRAIN_OPT_DONE;
	case TRAIN_OPT_CENTER_INPUTS:
		s->center_inputs = 1;
		return parse_center_inputs(arg, o, err);
	case TRAIN_OPT_LOOKAHEAD:
		if (parse_nonneg("--lookahead", arg, &o->lookahead_ms,
		    err) != TRAIN_OPT_DONE)
			return TRAIN_OPT_USAGE;
		return o->lookahead_ms <= 10000 ? TRAIN_OPT_DONE :
		    usage_fail(err, "--lookahead is 0 to 10000 ms");
	case TRAIN_OPT_COMMITTEE_BY:
		if (parse_choice("--committee-by", arg, "repetition",
		    "valid", &v, err) != TRAIN_OPT_DONE)
			return TRAIN_OPT_USAGE;
		o->stop_on = v ? TRAIN_STOP_ON_REP : TRAIN_STOP_ON_VALID;
		return TRAIN_OPT_DONE;
	case TRAIN_OPT_PATIENCE:
		if (optdef_parse_long("--patience", arg, 1, 100000000,
		    &s->patience, err) != 0)
			return TRAIN_OPT_USAGE;
		return TRAIN_OPT_DONE;
	case TRAIN_OPT_CHECK_EVERY:
		s->check_every = 1;
		return parse_int("--check-every", arg, 1, 100000,
		    &o->valid_every, err);
	default:
		return TRAIN_OPT_NOT_MINE;
	}
}

int
train_opt_parse(int c, const char *arg, struct train_opts *o,
    struct train_opt_state *s, struct averr *err)
{
	switch (c) {
	case TRAIN_OPT_ALGO:
		return parse_algo(arg, o, err);
	case TRAIN_OPT_HIDDEN:
	case TRAIN_OPT_LAYERS:
		return parse_shape(c, arg, o, s, err);
	case TRAIN_OPT_EPOCHS:
		s->epochs = 1;
		return parse_int("--epochs", arg, 1, 100000000,
		    &o->max_epochs, err);
	case TRAIN_OPT_GOAL:
		s->goal = 1;
		return parse_nonneg("--goal", arg, &o->goal, err);
	case TRAIN_OPT_SEED:
		s->seed = 1;
		return parse_seed(arg, o, err);
	case TRAIN_OPT_PERDIM:
	case TRAIN_OPT_JOINT:
		return parse_mode(c, o, s, err);
	case TRAIN_OPT_COMMITTEE:
		if (parse_int("--committee", arg, 1, MODEL_MAX_COMMITTEE,
		    &o->committee, err) != TRAIN_OPT_DONE)
			return TRAIN_OPT_USAGE;
		s->committee = o->committee;
		return TRAIN_OPT_DONE;
	case TRAIN_OPT_SMOOTH:
		s->smooth = 1;
		return parse_smooth(arg, o, err);
	case TRAIN_OPT_LAMBDA:
		s->lambda = 1;
		return parse_nonneg("--lambda", arg, &o->lambda, err);
	default:
		return parse_more(c, arg, o, s, err);
	}
}

static int uses_algo(const struct train_opts *o, enum train_algo a);

/* Whether every dimension of o is ridge regression. */
static int
only_ridge(const struct train_opts *o)
{
	for (int d = 0; d < VIS_DIMS; d++)
		if (train_opts_dim_algo(o, d) != TRAIN_RIDGE)
			return 0;
	return 1;
}

int
train_opt_used(int key, const struct train_opts *o, char *why, size_t size)
{
	char algo[64];

	train_opts_algo_text(o, algo, sizeof algo);
	why[0] = '\0';
	switch (key) {
	case TRAIN_OPT_HIDDEN:
	case TRAIN_OPT_LAYERS:
		if (train_opts_has_hidden(o))
			return 1;
		snprintf(why, size, "ridge regression has no hidden layer");
		return 0;
	case TRAIN_OPT_LR:
		if (uses_algo(o, TRAIN_ADAM))
			return 1;
		snprintf(why, size, "--lr is Adam's learning rate, and no "
		    "dimension is trained with adam (--algo %s)", algo);
		return 0;
	case TRAIN_OPT_NOISE:
		if (uses_algo(o, TRAIN_ADAM) || uses_algo(o, TRAIN_RPROP) ||
		    uses_algo(o, TRAIN_GD))
			return 1;
		snprintf(why, size, "--noise is for adam, rprop and gd, and "
		    "ridge and lm ignore it (--algo %s)", algo);
		return 0;
	case TRAIN_OPT_LAMBDA:
		if (uses_algo(o, TRAIN_RIDGE))
			return 1;
		snprintf(why, size, "--lambda is ridge regression's penalty, "
		    "and no dimension is ridge (--algo %s)", algo);
		return 0;
	case TRAIN_OPT_EPOCHS:
	case TRAIN_OPT_PATIENCE:
	case TRAIN_OPT_CHECK_EVERY:
	case TRAIN_OPT_GOAL:
		/* ridge is solved at once: no epochs to count, stop or
		 * check */
		if (!only_ridge(o))
			return 1;
		snprintf(why, size, "--%s is for networks trained in epochs, "
		    "and every dimension is ridge, solved at once (--algo %s)",
		    key == TRAIN_OPT_EPOCHS ? "epochs" :
		    key == TRAIN_OPT_PATIENCE ? "patience" :
		    key == TRAIN_OPT_CHECK_EVERY ? "check-every" : "goal",
		    algo);
		return 0;
	case TRAIN_OPT_SEED:
		if (!only_ridge(o))
			return 1;
		snprintf(why, size, "--seed draws a network's initial weights "
		    "and noise, and every dimension is ridge, which has "
		    "neither (--algo %s)", algo);
		return 0;
	case TRAIN_OPT_COMMITTEE:
		/* every member of ridge alone fits the same frames */
		if (!only_ridge(o))
			return 1;
		snprintf(why, size, "--committee averages members that start "
		    "and stop differently, and every dimension is ridge, "
		    "whose members would all be one solution of the same "
		    "frames (--algo %s)", algo);
		return 0;
	default:
		return 1;
	}
}

int
train_opt_finish(struct train_opts *o, const struct train_opt_state *s,
    struct averr *err)
{
	long patience = s->patience != 0 ? s->patience : TRAIN_PATIENCE;
	/* an option no dimension's algorithm reads would be kept and do
	 * nothing; --noise 0 asks for none, which is what they do */
	const struct {
		int key, given;
	} given[] = {
		{ TRAIN_OPT_HIDDEN, s->shape }, { TRAIN_OPT_LR, s->lr },
		{ TRAIN_OPT_NOISE, s->noise && o->noise > 0 },
		{ TRAIN_OPT_LAMBDA, s->lambda },
		{ TRAIN_OPT_EPOCHS, s->epochs },
		{ TRAIN_OPT_PATIENCE, s->patience != 0 },
		{ TRAIN_OPT_CHECK_EVERY, s->check_every },
		{ TRAIN_OPT_GOAL, s->goal }, { TRAIN_OPT_SEED, s->seed },
		/* one member is what ridge alone is */
		{ TRAIN_OPT_COMMITTEE, s->committee > 1 },
	};
	char why[256];

	for (size_t k = 0; k < sizeof given / sizeof *given; k++)
		if (given[k].given && !train_opt_used(given[k].key, o, why,
		    sizeof why))
			return averr_set(err, "%s", why);
	if (o->lookahead_ms >= 0) {
		/* a repetition's mean is not known until it ends: the
		 * causal front end's running mean (import --cmn causal)
		 * takes its place */
		if (s->center_inputs)
			return averr_set(err, "--center-inputs uses the whole "
			    "repetition, which --lookahead cannot wait for: "
			    "import the set with --cmn causal instead");
		for (int d = 0; d < VIS_DIMS; d++)
			o->in[d].center = TRAIN_CENTER_NONE;
		if (!s->smooth)
			o->smooth = 1;
	}
	o->max_fail = (int)((patience + o->valid_every - 1) / o->valid_every);
	return 0;
}

/* The dimensions of bits dims as an option gives them: every for all
 * three, "none", or "w,h2"; into buf of size bytes. */
static void
dims_text(unsigned dims, const char *every, char *buf, size_t size)
{
	size_t len = 0;

	buf[0] = '\0';
	if (dims == 7 || dims == 0) {
		snprintf(buf, size, "%s", dims ? every : "none");
		return;
	}
	for (int d = 0; d < VIS_DIMS && len < size; d++)
		if ((dims >> d) & 1u)
			len += (size_t)snprintf(buf + len, size - len, "%s%s",
			    len ? "," : "", vis_dim_name(d));
}

/* --center-inputs as it gives o's: "repetition", "none" or "w,h2" when
 * no dimension is centred both ways, else per dimension ("w=both",
 * "w=both,h2=cmn"). */
static void
center_inputs_text(const struct train_opts *o, char *buf, size_t size)
{
	static const char *const word[] = { "none", "cmn", "both" };
	unsigned dims = 0;
	int both = 0;
	size_t len = 0;

	for (int d = 0; d < VIS_DIMS; d++) {
		dims |= (unsigned)(o->in[d].center != TRAIN_CENTER_NONE) << d;
		both |= o->in[d].center == TRAIN_CENTER_BOTH;
	}
	if (!both) {
		dims_text(dims, "repetition", buf, size);
		return;
	}
	buf[0] = '\0';
	for (int d = 0; d < VIS_DIMS && len < size; d++)
		if (o->in[d].center != TRAIN_CENTER_NONE)
			len += (size_t)snprintf(buf + len, size - len,
			    "%s%s=%s", len ? "," : "", vis_dim_name(d),
			    word[o->in[d].center]);
}

/* --context as it gives o's: "10:2" when every dimension has it, else
 * per dimension ("w=8:1,h2=12:2", those without context left out). */
static void
context_text(const struct train_opts *o, char *buf, size_t size)
{
	const struct train_inputs *in = o->in;
	size_t len = 0;

	buf[0] = '\0';
	if (in[1].context == in[0].context && in[2].context == in[0].context &&
	    (in[0].context == 0 || (in[1].step == in[0].step &&
	    in[2].step == in[0].step))) {
		if (in[0].context == 0)
			snprintf(buf, size, "0");
		else
			snprintf(buf, size, "%d:%d", in[0].context,
			    in[0].step);
		return;
	}
	for (int d = 0; d < VIS_DIMS && len < size; d++)
		if (in[d].context > 0)
			len += (size_t)snprintf(buf + len, size - len,
			    "%s%s=%d:%d", len ? "," : "", vis_dim_name(d),
			    in[d].context, in[d].step);
}

/* The values of the options of the inputs, as train_opt_text gives
 * them; -1 for a key that is not one. */
static int
inputs_opt_text(int key, const struct train_opts *o, char *buf,
    size_t size)
{
	unsigned dims = 0;

	switch (key) {
	case TRAIN_OPT_CONTEXT:
		context_text(o, buf, size);
		return 0;
	case TRAIN_OPT_DELTAS:
		for (int d = 0; d < VIS_DIMS; d++)
			if (o->in[d].deltas)
				dims |= 1u << d;
		dims_text(dims, "all", buf, size);
		return 0;
	case TRAIN_OPT_CENTER_INPUTS:
		center_inputs_text(o, buf, size);
		return 0;
	case TRAIN_OPT_CENTER:
		dims_text(o->center, "repetition", buf, size);
		return 0;
	case TRAIN_OPT_PATIENCE:
		snprintf(buf, size, "%d", o->max_fail * o->valid_every);
		return 0;
	default:
		return -1;
	}
}

int
train_opt_text(int key, const struct train_opts *o, char *buf, size_t size)
{
	buf[0] = '\0';
	switch (key) {
	case TRAIN_OPT_ALGO:
		train_opts_algo_text(o, buf, size);
		return 0;
	case TRAIN_OPT_NOISE:
	case TRAIN_OPT_LR:
		snprintf(buf, size, "%g", key == TRAIN_OPT_NOISE ? o->noise :
		    o->lr);
		return 0;
	case TRAIN_OPT_CHECK_EVERY:
		snprintf(buf, size, "%d", o->valid_every);
		return 0;
	case TRAIN_OPT_LOOKAHEAD:
		if (o->lookahead_ms >= 0)
			snprintf(buf, size, "%g", o->lookahead_ms);
		return 0;
	case TRAIN_OPT_COMMITTEE_BY:
		snprintf(buf, size, "%s", o->stop_on == TRAIN_STOP_ON_REP ?
		    "repetition" : "valid");
		return 0;
	case TRAIN_OPT_HIDDEN:
	case TRAIN_OPT_LAYERS:
		if ((o->nhidden > 1) == (key == TRAIN_OPT_LAYERS))
			train_opt_hidden_text(o, buf, size);
		return 0;
	case TRAIN_OPT_EPOCHS:
	case TRAIN_OPT_COMMITTEE:
	case TRAIN_OPT_SMOOTH:
		snprintf(buf, size, "%d", key == TRAIN_OPT_EPOCHS ?
		    o->max_epochs : key == TRAIN_OPT_COMMITTEE ? o->committee :
		    o->smooth);
		return 0;
	case TRAIN_OPT_GOAL:
	case TRAIN_OPT_LAMBDA:
		snprintf(buf, size, "%g", key == TRAIN_OPT_GOAL ? o->goal :
		    o->lambda);
		return 0;
	case TRAIN_OPT_SEED:
		snprintf(buf, size, "%llu", (unsigned long long)o->seed);
		return 0;
	case TRAIN_OPT_PERDIM:
	case TRAIN_OPT_JOINT:
		snprintf(buf, size, "%s", (key == TRAIN_OPT_JOINT) ==
		    !!o->joint ? "yes" : "no");
		return 0;
	default:
		return inputs_opt_text(key, o, buf, size);
	}
}

void
train_opt_hidden_text(const struct train_opts *o, char *buf, size_t size)
{
	size_t len = 0;

	buf[0] = '\0';
	for (int l = 0; train_opts_has_hidden(o) && l < o->nhidden &&
	    len < size; l++)
		len += (size_t)snprintf(buf + len, size - len, "%s%d",
		    l ? "," : "", o->hidden[l]);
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

/* Whether o trains any network with algorithm a. */
static int
uses_algo(const struct train_opts *o, enum train_algo a)
{
	for (int d = 0; d < VIS_DIMS; d++)
		if (train_opts_dim_algo(o, d) == a)
			return 1;
	return 0;
}

/* The parameters of o's algorithms, into the open object j. */
static void
algo_params(struct json *j, const struct train_opts *o)
{
	if (uses_algo(o, TRAIN_LM)) {
		json_kv_double(j, "mu", o->mu);
		json_kv_double(j, "mu_dec", o->mu_dec);
		json_kv_double(j, "mu_inc", o->mu_inc);
		json_kv_double(j, "mu_max", o->mu_max);
	}
	if (uses_algo(o, TRAIN_RPROP)) {
		json_kv_double(j, "delta0", o->rp_delta0);
		json_kv_double(j, "delta_inc", o->rp_inc);
		json_kv_double(j, "delta_dec", o->rp_dec);
		json_kv_double(j, "delta_max", o->rp_max);
	}
	if (uses_algo(o, TRAIN_ADAM)) {
		json_kv_double(j, "lr", o->lr);
		json_kv_double(j, "beta1", o->beta1);
		json_kv_double(j, "beta2", o->beta2);
		json_kv_double(j, "weight_decay", o->weight_decay);
	}
	if (uses_algo(o, TRAIN_GD)) {
		json_kv_double(j, "gd_lr", o->gd_lr);
		json_kv_double(j, "gd_lr_inc", o->gd_inc);
		json_kv_double(j, "gd_lr_dec", o->gd_dec);
		json_kv_double(j, "gd_momentum", o->gd_mc);
		json_kv_double(j, "gd_max_perf_inc", o->gd_max_inc);
	}
	if (uses_algo(o, TRAIN_RIDGE))
		json_kv_double(j, "lambda", o->lambda);
}

FILE *
train_trace_open(void)
{
	const char *path = getenv("AVANIM_TRACE_TRAINER");
	FILE *fp;

	if (path == NULL || path[0] == '\0')
		return NULL;
	if ((fp = fopen(path, "a")) == NULL)
		fprintf(stderr, "avanim: AVANIM_TRACE_TRAINER: %s: cannot be "
		    "opened\n", path);
	return fp;
}

/* key: the names of the dimensions whose inputs are centred as kind
 * says (TRAIN_CENTER_CMN or _BOTH). */
static void
center_json(struct json *j, const char *key, const struct train_opts *o,
    int kind)
{
	json_key(j, key);
	json_array_begin(j);
	for (int d = 0; d < VIS_DIMS; d++)
		if (o->in[d].center == kind)
			json_string(j, vis_dim_name(d));
	json_array_end(j);
}

/* key: v when the training option opt applies to o (train_opt_used),
 * else null: the key is there whatever the algorithm. */
static void
kv_int_used(struct json *j, const char *key, int64_t v, int opt,
    const struct train_opts *o)
{
	char why[256];

	json_key(j, key);
	if (train_opt_used(opt, o, why, sizeof why))
		json_int(j, v);
	else
		json_null(j);
}

static void
kv_double_used(struct json *j, const char *key, double v, int opt,
    const struct train_opts *o)
{
	char why[256];

	json_key(j, key);
	if (train_opt_used(opt, o, why, sizeof why))
		json_double(j, v);
	else
		json_null(j);
}

void
train_config_members(struct json *j, const struct train_opts *o)
{
	char text[64], why[256];

	train_opts_algo_text(o, text, sizeof text);
	json_kv_string(j, "algo", text);
	train_opt_hidden_json(j, o);
	json_kv_string(j, "mode", o->joint ? "joint" : "per-dim");
	/* ridge alone is one model: a committee of 1, split no way */
	json_kv_int(j, "committee", o->committee);
	json_kv_string(j, "committee_by", !train_opt_used(TRAIN_OPT_COMMITTEE,
	    o, why, sizeof why) ? NULL : o->stop_on == TRAIN_STOP_ON_REP ?
	    "repetition" : "valid");
	json_key(j, "inputs");
	json_object_begin(j);
	for (int d = 0; d < VIS_DIMS; d++) {
		train_opts_inputs_text(o, d, text, sizeof text);
		json_kv_string(j, vis_dim_name(d), text);
	}
	json_object_end(j);
	kv_double_used(j, "noise", o->noise, TRAIN_OPT_NOISE, o);
	json_key(j, "center_targets");
	json_array_begin(j);
	for (int d = 0; d < VIS_DIMS; d++)
		if ((o->center >> d) & 1u)
			json_string(j, vis_dim_name(d));
	json_array_end(j);
	center_json(j, "center_inputs", o, TRAIN_CENTER_CMN);
	center_json(j, "center_inputs_both", o, TRAIN_CENTER_BOTH);
	/* what counts epochs and draws weights is null for ridge alone */
	kv_int_used(j, "epochs", o->max_epochs, TRAIN_OPT_EPOCHS, o);
	kv_double_used(j, "goal", o->goal, TRAIN_OPT_GOAL, o);
	kv_int_used(j, "max_fail", o->max_fail, TRAIN_OPT_PATIENCE, o);
	kv_int_used(j, "check_every", o->valid_every, TRAIN_OPT_CHECK_EVERY,
	    o);
	kv_double_used(j, "min_grad", o->min_grad, TRAIN_OPT_EPOCHS, o);
	kv_int_used(j, "seed", (int64_t)o->seed, TRAIN_OPT_SEED, o);
	json_kv_int(j, "smooth", o->smooth);
	if (o->lookahead_ms >= 0)
		json_kv_double(j, "lookahead_ms", o->lookahead_ms);
	algo_params(j, o);
}

void
train_opt_hidden_json(struct json *j, const struct train_opts *o)
{
	char text[128];

	train_opt_hidden_text(o, text, sizeof text);
	json_kv_int_list(j, "hidden", text);
}

/* The configuration object, pretty-printed to fp. */
static void
write_config(FILE *fp, const struct train_opts *o, const char *train,
    const char *valid, const char *by)
{
	struct json j;

	json_init(&j, fp);
	json_object_begin(&j);
	train_config_members(&j, o);
	json_kv_string(&j, "train", train);
	json_kv_string(&j, "valid", valid);
	if (by != NULL)
		json_kv_string(&j, "by", by);
	json_object_end(&j);
}

char *
train_config_json(const struct train_opts *o, const char *train,
    const char *valid, const char *by)
{
	char *text = NULL;
	size_t len;
	FILE *fp = open_memstream(&text, &len);

	if (fp == NULL)
		return NULL;
	write_config(fp, o, train, valid, by);
	if (fclose(fp) != 0) {
		free(text);
		return NULL;
	}
	compact(text);
	return text;
}
