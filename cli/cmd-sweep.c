/* cmd-sweep.c: avanim sweep --on SET --grid SPEC: cross-validate every
 * configuration of a grid of training options, in parallel processes,
 * or print one command a configuration for others to run. */
#include "config.h"

#include <errno.h>
#include <fcntl.h>
#include <math.h>
#include <signal.h>
#include <spawn.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include "child.h"
#include "cmd.h"
#include "diskspace.h"
#include "evalreport.h"
#include "cv.h"
#include "fileio.h"
#include "metrics.h"
#include "progress.h"
#include "table.h"
#include "train-opts.h"

extern char **environ;

static int cmd_sweep_run(struct cmd_ctx *, void *, int, char **);
static int base_option(void *, const struct optdef *, const char *,
    struct averr *);

#define SWEEP_MAX_KEYS 16
#define SWEEP_MAX_VALUES 64
#define SWEEP_MAX_CONFIGS 4096
#define SWEEP_MAX_JOBS 64
#define SWEEP_MAX_BASE 64

/* A configuration that runs: its place in the grid's product (the first
 * key slowest), and the grid's keys and sweep's own options it takes,
 * those that change what it trains. */
struct sweep_config {
	int index;
	unsigned keys;		/* bit k: the grid's key k */
	uint64_t base;		/* bit k: sweep's own option k */
};

/* One option of the grid and its values. */
struct grid_key {
	const struct optdef *opt;
	char *values[SWEEP_MAX_VALUES];	/* pointers into the grid text */
	int nvalues;
};

struct sweep_args {
	const char *on, *shards;
	const char *grid;		/* --grid as given */
	const char *lookaheads;		/* --lookahead LIST: a grid key */
	char *grid_text;		/* owned copy, cut into values */
	struct grid_key key[SWEEP_MAX_KEYS];
	int nkeys;
	int reps, jobs;
	int emit;
	const struct optdef *base[SWEEP_MAX_BASE];	/* shared options */
	const char *base_arg[SWEEP_MAX_BASE];	/* their values or NULL */
	int nbase;
	int ngrid;		/* the grid's product */
	struct sweep_config *cfg;	/* those that run, malloc'd */
	int nconfigs;		/* how many: the grid's product less the
				 * configurations the same as an earlier one
				 * once what they do not use is left out */
};

/* A configuration's result. */
struct sweep_row {
	char label[256];
	double rmse[METRIC_SLOTS];
	double neutral[METRIC_SLOTS];
	int ok;
};

static const struct optdef sweep_options[] = {
	OPT_STRING(0, "on", "SET", struct sweep_args, on, "the set to "
	    "cross-validate on, by repetition", .flags = OPTDEF_REQUIRED),
	OPT_STRING(0, "grid", "SPEC", struct sweep_args, grid, "training "
	    "options and their values, e.g. 'context=0,10:2 noise=0,1 "
	    "hidden=20,40'; a '/' in a value stands for a comma",
	    .flags = OPTDEF_REQUIRED),
	OPT_INT(0, "reps", "N", struct sweep_args, reps, 3, 100, "the set's "
	    "utterances are N repetitions (default: those of 10 utterances, "
	    "as cv counts them)"),
	OPT_INT(0, "jobs", "N", struct sweep_args, jobs, 1, SWEEP_MAX_JOBS,
	    "configurations cross-validated at once, each its own process "
	    "(default 1)"),
	OPT_FLAG(0, "emit", struct sweep_args, emit, "print one "
	    "self-contained avanim command a configuration instead, each "
	    "writing its own shard store (see merge)"),
	OPT_STRING(0, "shards", "DIR", struct sweep_args, shards, "where the "
	    "emitted commands write their shards (default shards)"),
	/* on is the request's first member: base_option gets the whole */
	TRAIN_OPTIONS_PARSED_BY(struct sweep_args, on, base_option),
	OPT_END
};

/* --shards' default, told apart from a --shards given */
static const char default_shards[] = "shards";

static void
sweep_init(void *request)
{
	struct sweep_args *a = request;

	a->jobs = 1;
	a->shards = default_shards;
}

const struct cmd_entry cmd_sweep_entry = {
	.name = "sweep",
	.summary = "Cross-validate every configuration of a grid of training "
	    "options; a leaderboard with ridge and neutral beside them.",
	.options = sweep_options,
	.request_size = sizeof(struct sweep_args),
	.request_init = sweep_init,
	.run = cmd_sweep_run,
};

static int
usage_fail(const char *why)
{
	cmd_usage(&cmd_sweep_entry, why);
	return -1;
}

/* The training option named name (with a value), or NULL. */
static const struct optdef *
train_option_named(const char *name, size_t len)
{
	for (const struct optdef *d = train_optdefs; d->name != NULL; d++)
		if (strlen(d->name) == len && strncmp(d->name, name, len) == 0 &&
		    d->arg != NULL)
			return d;
	return NULL;
}

/* Whether value is a good value of the training option opt; a usage
 * error when not. */
static int
value_ok(const struct optdef *opt, const char *value)
{
	struct train_opts o;
	struct train_opt_state s;
	struct averr err;

	memset(&s, 0, sizeof s);
	train_opts_default(&o);
	if (train_opt_parse(opt->key, value, &o, &s, &err) == TRAIN_OPT_DONE)
		return 1;
	cmd_usage(&cmd_sweep_entry, err.msg);
	return 0;
}

/* Turn the '/' of a value into commas. */
static void
slashes(char *v)
{
	for (; *v != '\0'; v++)
		if (*v == '/')
			*v = ',';
}

/* Whether two training options set the same thing: the same option, or
 * --hidden and --layers (the network's shape, given once). */
static int
same_slot(const struct optdef *x, const struct optdef *y)
{
	int xs = strcmp(x->name, "hidden") == 0 || strcmp(x->name, "layers") == 0;
	int ys = strcmp(y->name, "hidden") == 0 || strcmp(y->name, "layers") == 0;

	/* the grid's rows are train_optdefs', sweep's own its table's */
	return strcmp(x->name, y->name) == 0 || (xs && ys);
}

/* "KEY=V,V KEY=V" into a->key; -1 after a usage error. */
static int
parse_grid(struct sweep_args *a)
{
	char *save = NULL, *item;
	long n = 1;

	for (item = strtok_r(a->grid_text, " \t\n", &save); item != NULL;
	    item = strtok_r(NULL, " \t\n", &save)) {
		char *eq = strchr(item, '='), *vsave = NULL, *v;
		struct grid_key *k;

		if (a->nkeys == SWEEP_MAX_KEYS)
			return usage_fail("--grid: at most 16 options");
		k = &a->key[a->nkeys];
		if (eq == NULL || (k->opt = train_option_named(item,
		    (size_t)(eq - item))) == NULL) {
			fprintf(stderr, "avanim: sweep: --grid: '%.40s' is not "
			    "OPTION=VALUES of a training option\n", item);
			return usage_fail(NULL);
		}
		for (int o = 0; o < a->nkeys; o++)
			if (same_slot(a->key[o].opt, k->opt)) {
				fprintf(stderr, "avanim: sweep: --grid: %s is "
				    "given twice (give its values once, "
				    "comma-separated)\n", k->opt->name);
				return usage_fail(NULL);
			}
		k->nvalues = 0;
		for (v = strtok_r(eq + 1, ",", &vsave); v != NULL;
		    v = strtok_r(NULL, ",", &vsave)) {
			if (k->nvalues == SWEEP_MAX_VALUES)
				return usage_fail("--grid: at most 64 values an "
				    "option");
			slashes(v);
			if (!value_ok(k->opt, v))
				return -1;
			k->values[k->nvalues++] = v;
		}
		if (k->nvalues == 0)
			return usage_fail("--grid: an option without values");
		n *= k->nvalues;
		if (n > SWEEP_MAX_CONFIGS)
			return usage_fail("--grid: more than 4096 "
			    "configurations");
		a->nkeys++;
	}
	if (a->nkeys == 0)
		return usage_fail("--grid needs at least one OPTION=VALUES");
	a->ngrid = (int)n;
	return 0;
}

/* A training option given to sweep itself (dest is the request): checked,
 * and kept for every configuration. */
static int
base_option(void *dest, const struct optdef *row, const char *arg,
    struct averr *err)
{
	struct sweep_args *a = dest;
	struct train_opts o;
	struct train_opt_state s;

	/* --lookahead 0,33,67: the latency-accuracy curve, as the grid's
	 * lookahead=0,33,67 */
	if (row->id == TRAIN_OPT_LOOKAHEAD && strchr(arg, ',') != NULL) {
		a->lookaheads = arg;
		return 0;
	}
	memset(&s, 0, sizeof s);
	train_opts_default(&o);
	if (train_opt_parse(row->id, arg, &o, &s, err) != TRAIN_OPT_DONE)
		return -1;
	if (a->nbase == SWEEP_MAX_BASE)
		return averr_set(err, "too many training options");
	a->base[a->nbase] = row;
	a->base_arg[a->nbase++] = arg;
	return 0;
}

/* The grid gains lookahead=LIST (after what --grid gave, if any). */
static int
add_lookaheads(struct sweep_args *a, const char *list)
{
	size_t n = (a->grid_text ? strlen(a->grid_text) : 0) + strlen(list) +
	    16;
	char *g = malloc(n);

	if (g == NULL)
		return usage_fail("out of memory");
	snprintf(g, n, "%s%slookahead=%s", a->grid_text ? a->grid_text : "",
	    a->grid_text ? " " : "", list);
	free(a->grid_text);
	a->grid_text = g;
	return 0;
}

static int settle_configs(struct sweep_args *);

/* The operands and what must be given; the grid cut up. -1 after a
 * usage error. */
static int
check_args(struct sweep_args *a, int nargs)
{
	if (nargs != 0)
		return usage_fail("sweep takes no operands");
	if (a->on == NULL || (a->grid == NULL && a->lookaheads == NULL))
		return usage_fail("--on SET and --grid SPEC are required");
	/* an option that would do nothing is refused */
	if (a->shards != default_shards && !a->emit)
		return usage_fail("--shards goes with --emit");
	if (a->emit && a->jobs > 1)
		return usage_fail("--jobs runs the cross-validations here; with "
		    "--emit, give parallel its -j instead");
	if (a->grid != NULL && (a->grid_text = strdup(a->grid)) == NULL)
		return usage_fail("out of memory");
	if (a->lookaheads != NULL && add_lookaheads(a, a->lookaheads) != 0)
		return -1;
	if (parse_grid(a) != 0)
		return -1;
	return settle_configs(a);
}

/* A growing argument vector of owned strings. */
struct args {
	char *v[2 * (SWEEP_MAX_BASE + SWEEP_MAX_KEYS) + 24];
	int n;
};

static int
args_add(struct args *l, const char *prefix, const char *s)
{
	size_t len = strlen(prefix) + strlen(s) + 1;

	if ((size_t)l->n + 1 >= sizeof l->v / sizeof *l->v ||
	    (l->v[l->n] = malloc(len)) == NULL)
		return -1;
	snprintf(l->v[l->n], len, "%s%s", prefix, s);
	l->v[++l->n] = NULL;
	return 0;
}

static void
args_free(struct args *l)
{
	for (int k = 0; k < l->n; k++)
		free(l->v[k]);
	l->n = 0;
}

/* The value of key k in configuration i (mixed radix, the first key
 * slowest). */
static const char *
config_value(const struct sweep_args *a, int i, int k)
{
	for (int j = a->nkeys - 1; j > k; j--)
		i /= a->key[j].nvalues;
	return a->key[k].values[i % a->key[k].nvalues];
}

/* "context=10:2 noise=1" of configuration c (of a->cfg) into buf, the
 * grid's keys it takes, each value's commas written '/' as --grid takes
 * them ("algo=w=ridge/h1=adam"), so that a label pastes back into
 * --grid; "ridge" for -1. */
static void
config_label(const struct sweep_args *a, int c, char *buf, size_t size)
{
	size_t len = 0;

	buf[0] = '\0';
	if (c < 0) {
		snprintf(buf, size, "ridge");
		return;
	}
	for (int k = 0; k < a->nkeys && len < size; k++)
		if ((a->cfg[c].keys >> k) & 1u) {
			size_t at;

			len += (size_t)snprintf(buf + len, size - len,
			    "%s%s=", len ? " " : "", a->key[k].opt->name);
			at = len < size ? len : size;
			len += (size_t)snprintf(buf + at, size - at, "%s",
			    config_value(a, a->cfg[c].index, k));
			for (; at < size && buf[at] != '\0'; at++)
				if (buf[at] == ',')
					buf[at] = '/';
		}
}

/* The options of the ridge row, as option and value. */
static const char *const ridge_row[] = { "--algo", "ridge", "--context",
    "0", "--deltas", "none", "--center-targets", "none",
    "--center-inputs", "none" };
#define RIDGE_ROW_N (sizeof ridge_row / sizeof *ridge_row)

/* The training option named name ("--algo"), or NULL. */
static const struct optdef *
ridge_option_named(const char *name)
{
	return train_option_named(name + 2, strlen(name + 2));
}

/*
 * Whether sweep's own training option d (value arg) goes to the ridge
 * row too: not when the row sets it itself, nor when ridge regression
 * refuses it (a network's --hidden, --lr, ...) or leaves it unused
 * (--committee 1, --noise 0).
 */
static int
ridge_takes(const struct optdef *d, const char *arg)
{
	struct train_opts o;
	struct train_opt_state s;
	struct averr err;

	memset(&s, 0, sizeof s);
	train_opts_default(&o);
	for (size_t k = 0; k < RIDGE_ROW_N; k += 2) {
		const struct optdef *r = ridge_option_named(ridge_row[k]);

		if (r == NULL || strcmp(r->name, d->name) == 0 ||
		    train_opt_parse(r->key, ridge_row[k + 1], &o, &s,
		    &err) != TRAIN_OPT_DONE)
			return 0;
	}
	return train_opt_parse(d->key, arg, &o, &s, &err) == TRAIN_OPT_DONE &&
	    train_opt_finish(&o, &s, &err) == 0 &&
	    train_opt_used(d->key, &o, err.msg, sizeof err.msg);
}

/* Whether the grid sets sweep's own training option k itself: then the
 * grid's value wins. */
static int
base_overridden(const struct sweep_args *a, int k)
{
	for (int g = 0; g < a->nkeys; g++)
		if (same_slot(a->key[g].opt, a->base[k]))
			return 1;
	return 0;
}

/* Every training option given to configuration i of the grid's product
 * parsed into o: sweep's own that the grid does not set, then the
 * grid's values; -1 with the usage error in err. */
static int
grid_opts(const struct sweep_args *a, int i, struct train_opts *o,
    struct averr *err)
{
	struct train_opt_state s;

	memset(&s, 0, sizeof s);
	train_opts_default(o);
	for (int k = 0; k < a->nbase; k++)
		if (!base_overridden(a, k) && train_opt_parse(a->base[k]->key,
		    a->base_arg[k], o, &s, err) != TRAIN_OPT_DONE)
			return -1;
	for (int k = 0; k < a->nkeys; k++)
		if (train_opt_parse(a->key[k].opt->key, config_value(a, i, k),
		    o, &s, err) != TRAIN_OPT_DONE)
			return -1;
	return 0;
}

/* Configuration i of the grid's product (its options o) into c: the
 * options given to it that it uses. */
static void
grid_uses(const struct sweep_args *a, int i, const struct train_opts *o,
    struct sweep_config *c)
{
	char why[256];

	c->index = i;
	c->keys = 0;
	c->base = 0;
	for (int k = 0; k < a->nbase; k++)
		if (!base_overridden(a, k) && train_opt_used(a->base[k]->key,
		    o, why, sizeof why))
			c->base |= (uint64_t)1 << k;
	for (int k = 0; k < a->nkeys; k++)
		if (train_opt_used(a->key[k].opt->key, o, why, sizeof why))
			c->keys |= 1u << k;
}

/* Whether configurations x and y of the grid run the same command. */
static int
config_same(const struct sweep_args *a, const struct sweep_config *x,
    const struct sweep_config *y)
{
	if (x->keys != y->keys || x->base != y->base)
		return 0;
	for (int k = 0; k < a->nkeys; k++)
		if (((x->keys >> k) & 1u) && strcmp(config_value(a, x->index,
		    k), config_value(a, y->index, k)) != 0)
			return 0;
	return 1;
}

/* Why option key changes no configuration, in the first's words. */
static void
unused_why(const struct sweep_args *a, int key, char *why, size_t size)
{
	struct train_opts o;
	struct averr err;

	if (grid_opts(a, 0, &o, &err) != 0 ||
	    train_opt_used(key, &o, why, size))
		snprintf(why, size, "it changes nothing");
}

/* Whether train accepts configuration c of a->cfg as it runs, with
 * sweep's own option extra too when it is not -1: its options checked
 * across each other, as cv would; 0, or -1 with the usage error in
 * err. */
static int
config_accepted(const struct sweep_args *a, int c, int extra,
    struct averr *err)
{
	const struct sweep_config *cf = &a->cfg[c];
	struct train_opts o;
	struct train_opt_state s;
	int bad = 0;

	memset(&s, 0, sizeof s);
	train_opts_default(&o);
	for (int k = 0; k < a->nbase && !bad; k++)
		bad = (((cf->base >> k) & 1u) || k == extra) &&
		    train_opt_parse(a->base[k]->key, a->base_arg[k], &o, &s,
		    err) != TRAIN_OPT_DONE;
	for (int k = 0; k < a->nkeys && !bad; k++)
		bad = ((cf->keys >> k) & 1u) && train_opt_parse(
		    a->key[k].opt->key, config_value(a, cf->index, k), &o, &s,
		    err) != TRAIN_OPT_DONE;
	if (!bad) {
		train_opts_settle(&o);
		bad = train_opt_finish(&o, &s, err) != 0;
	}
	return bad ? -1 : 0;
}

/* Whether configuration c of a->cfg, as it runs, is good usage for
 * train, before anything runs; -1 after a usage error naming it. */
static int
config_check(const struct sweep_args *a, int c)
{
	struct averr err;
	char label[256];

	if (config_accepted(a, c, -1, &err) == 0)
		return 0;
	config_label(a, c, label, sizeof label);
	fprintf(stderr, "avanim: sweep: %s: %s\n", label, err.msg);
	return usage_fail(NULL);
}

/*
 * The configurations that run into a->cfg: each of the grid's product
 * with only the options it uses (a ridge configuration has no --hidden,
 * --epochs, --lr, ...), once when several become the same command.
 * -1 after a usage error: a configuration whose options do not go
 * together, an option of the grid that changes no configuration, or
 * one of sweep's own that changes none of them nor the ridge row and
 * that train would refuse.
 */
static int
settle_configs(struct sweep_args *a)
{
	unsigned keys = 0, all = (1u << a->nkeys) - 1;
	uint64_t base = 0;
	char why[256];

	a->nconfigs = 0;
	if ((a->cfg = malloc((size_t)a->ngrid * sizeof *a->cfg)) == NULL)
		return usage_fail("out of memory");
	for (int i = 0; i < a->ngrid; i++) {
		struct sweep_config c;
		struct train_opts o;
		struct averr err;
		int j = 0;

		if (grid_opts(a, i, &o, &err) != 0)
			return usage_fail(err.msg);
		grid_uses(a, i, &o, &c);
		keys |= c.keys;
		base |= c.base;
		/* only one that leaves a key out can be an earlier one */
		for (j = 0; c.keys != all && j < a->nconfigs; j++)
			if (config_same(a, &a->cfg[j], &c))
				break;
		if (c.keys == all || j == a->nconfigs)
			a->cfg[a->nconfigs++] = c;
	}
	/* sweep's own, as train refuses it (--committee 1 and --noise 0
	 * are what ridge does; they are only left out) */
	for (int k = 0; k < a->nbase; k++) {
		struct averr err;

		if (!base_overridden(a, k) && !((base >> k) & 1u) &&
		    !ridge_takes(a->base[k], a->base_arg[k]) &&
		    config_accepted(a, 0, k, &err) != 0)
			return usage_fail(err.msg);
	}
	for (int k = 0; k < a->nkeys; k++)
		if (!((keys >> k) & 1u)) {
			unused_why(a, a->key[k].opt->key, why, sizeof why);
			fprintf(stderr, "avanim: sweep: --grid: %s changes none "
			    "of the configurations: %s\n", a->key[k].opt->name,
			    why);
			return usage_fail(NULL);
		}
	for (int c = 0; c < a->nconfigs; c++)
		if (config_check(a, c) != 0)
			return -1;
	return 0;
}

/* Whether sweep's own training option k goes to configuration c (of
 * a->cfg): the grid's value of the same option wins, and it goes only
 * where it is used; the ridge row (-1) takes what ridge regression
 * uses. */
static int
base_applies(const struct sweep_args *a, int c, int k)
{
	if (c < 0)
		return ridge_takes(a->base[k], a->base_arg[k]);
	return (a->cfg[c].base >> k) & 1u;
}

/* The cv command line of configuration i of a->cfg (-1: plain ridge
 * regression, the baseline), after "avanim -d DB". shard, when not
 * NULL, is the shard store it writes. */
static int
config_args(const struct sweep_args *a, int i, const char *shard,
    struct args *l)
{
	char reps[24], label[256];
	int bad = 0;

	snprintf(reps, sizeof reps, "%d", a->reps);
	bad |= args_add(l, "", "cv") | args_add(l, "", "--on") |
	    args_add(l, "", a->on) | args_add(l, "", "--by") |
	    args_add(l, "", "repetition");
	/* the label goes with the evaluation: list tells the merged
	 * configurations apart by it */
	if (i < 0)
		snprintf(label, sizeof label, "ridge regression");
	else
		config_label(a, i, label, sizeof label);
	bad |= args_add(l, "", "--label") | args_add(l, "", label);
	/* without --reps, cv counts the set's repetitions */
	if (a->reps > 0)
		bad |= args_add(l, "", "--reps") | args_add(l, "", reps);
	for (int k = 0; k < a->nbase; k++) {
		if (!base_applies(a, i, k))
			continue;
		bad |= args_add(l, "--", a->base[k]->name);
		if (a->base_arg[k] != NULL)
			bad |= args_add(l, "", a->base_arg[k]);
	}
	if (i < 0) {
		for (size_t k = 0; k < RIDGE_ROW_N; k++)
			bad |= args_add(l, "", ridge_row[k]);
	} else {
		for (int k = 0; k < a->nkeys; k++)
			if ((a->cfg[i].keys >> k) & 1u)
				bad |= args_add(l, "--", a->key[k].opt->name) |
				    args_add(l, "", config_value(a,
				    a->cfg[i].index, k));
	}
	if (shard != NULL)
		bad |= args_add(l, "", "--shard") | args_add(l, "", shard);
	bad |= args_add(l, "", "--json");
	return bad ? -1 : 0;
}

/* s quoted for a POSIX shell when it needs it. */
static void
put_quoted(FILE *fp, const char *s)
{
	if (s[0] != '\0' && strspn(s, "abcdefghijklmnopqrstuvwxyz"
	    "ABCDEFGHIJKLMNOPQRSTUVWXYZ0123456789-_./:=,+@%") == strlen(s)) {
		fputs(s, fp);
		return;
	}
	fputc('\'', fp);
	for (; *s != '\0'; s++)
		if (*s == '\'')
			fputs("'\\''", fp);
		else
			fputc(*s, fp);
	fputc('\'', fp);
}

/* --emit: one line a configuration (and the ridge baseline), each
 * reading the store and writing its own shard under a->shards, and
 * each starting the program as self names it. */
static int
emit(const struct sweep_args *a, const char *self, const char *db)
{
	for (int i = -1; i < a->nconfigs; i++) {
		struct args l = { .n = 0 };
		char shard[4096];

		if (i < 0)
			snprintf(shard, sizeof shard, "%s/ridge.db", a->shards);
		else
			snprintf(shard, sizeof shard, "%s/config-%04d.db",
			    a->shards, i + 1);
		if (config_args(a, i, shard, &l) != 0) {
			args_free(&l);
			return cmd_errorf(&cmd_sweep_entry, "out of memory");
		}
		fputs("mkdir -p ", stdout);
		put_quoted(stdout, a->shards);
		fputs(" && ", stdout);
		put_quoted(stdout, self);
		fputs(" -d ", stdout);
		put_quoted(stdout, db);
		for (int k = 0; k < l.n; k++) {
			fputc(' ', stdout);
			put_quoted(stdout, l.v[k]);
		}
		fputs(" >/dev/null\n", stdout);
		args_free(&l);
	}
	return fflush(stdout) == 0 ? CMD_OK :
	    cmd_errorf(&cmd_sweep_entry, "standard output: %s",
	    strerror(errno));
}

/* The disk held for each of a cross-validation's outputs, in bytes. */
#define SWEEP_OUTPUT_ROOM (256 * 1024)

/* The room for a temporary file's path. */
#define SWEEP_PATH_MAX 1024

/* One configuration's process. */
struct job {
	pid_t pid;
	int config;		/* -1 for ridge */
	/* its standard output and error */
	char out[SWEEP_PATH_MAX], errf[SWEEP_PATH_MAX];
};

/* A temporary file of this process's in $TMPDIR or /tmp, its path into
 * path; its descriptor, or -1 with err set. */
static int
temp_file(char path[SWEEP_PATH_MAX], struct averr *err)
{
	const char *dir = getenv("TMPDIR");
	int n, fd;

	if (dir == NULL || dir[0] == '\0')
		dir = "/tmp";
	n = snprintf(path, SWEEP_PATH_MAX, "%s/avanim-sweep-XXXXXX", dir);
	if (n < 0 || n >= SWEEP_PATH_MAX)
		return averr_set(err, "TMPDIR %s: the path is too long", dir);
	fd = mkstemp(path);
	if (fd < 0)
		return averr_set(err, "a temporary file in %s: %s", dir,
		    strerror(errno));
	/* the cross-validation's output must not be lost to a full disk:
	 * its room is taken now, and a full TMPDIR is said at once */
	if (disk_reserve(fd, SWEEP_OUTPUT_ROOM) != 0) {
		int e = errno;

		close(fd);
		unlink(path);
		return averr_set(err, "TMPDIR %s: %s", dir, strerror(e));
	}
	return fd;
}

/* Start configuration i's cv as a process of this very program, its
 * output into temporary files, its signal mask mask. */
static int
job_start(const struct sweep_args *a, const char *db, int i,
    const sigset_t *mask, struct job *j, struct averr *err)
{
	struct args l = { .n = 0 };
	int fo, fe, rc;

	j->config = i;
	if ((fo = temp_file(j->out, err)) < 0)
		return -1;
	if ((fe = temp_file(j->errf, err)) < 0) {
		close(fo);
		unlink(j->out);
		return -1;
	}
	if (args_add(&l, "", "avanim") != 0 || args_add(&l, "", "-d") != 0 ||
	    args_add(&l, "", db) != 0 || config_args(a, i, NULL, &l) != 0) {
		args_free(&l);
		close(fo);
		close(fe);
		return averr_set(err, "out of memory");
	}
	/* its own process group, SIGTERM when sweep dies: it stops and
	 * removes what it wrote, as on sweep's own SIGTERM */
	fcntl(fo, F_SETFD, FD_CLOEXEC);
	fcntl(fe, F_SETFD, FD_CLOEXEC);
	rc = child_spawn(&j->pid, "/proc/self/exe", l.v, -1, fo, fe, NULL,
	    SIGTERM, mask, err);
	args_free(&l);
	close(fo);
	close(fe);
	if (rc != 0)
		return averr_prefix(err, "starting a cross-validation");
	return 0;
}

/* A finished job's figures into row (ok 0 and its error printed when
 * it failed); its temporary files removed. */
static void
job_finish(const struct sweep_args *a, struct job *j, int status,
    struct sweep_row *row)
{
	struct metrics_result r;
	struct averr err;
	struct filebuf out = { NULL, 0 }, ebuf = { NULL, 0 };

	config_label(a, j->config, row->label, sizeof row->label);
	row->ok = 0;
	if (WIFEXITED(status) && WEXITSTATUS(status) == 0 &&
	    filebuf_read(&out, j->out, FILE_MAX_BYTES, &err) == 0 &&
	    evalreport_parse(out.data, j->out, &r, &err) == 0) {
		memcpy(row->rmse, r.overall.rmse, sizeof row->rmse);
		memcpy(row->neutral, r.overall.neutral_rmse,
		    sizeof row->neutral);
		row->ok = 1;
		metrics_result_free(&r);
	} else {
		int got = filebuf_read(&ebuf, j->errf, FILE_MAX_BYTES,
		    &err) == 0 && ebuf.size > 0;
		const char *msg = got ? ebuf.data :
		    "the cross-validation failed\n";
		const char *usage = got ? strstr(msg, "\nusage: ") : NULL;

		/* the child's "avanim: cv: ..." reads as "cv: ..." here,
		 * without cv's usage after a usage error: the one line */
		if (strncmp(msg, "avanim: ", 8) == 0)
			msg += 8;
		fprintf(stderr, "avanim: sweep: %s: %.*s", row->label,
		    usage != NULL ? (int)(usage + 1 - msg) : (int)strlen(msg),
		    msg);
	}
	filebuf_free(&out);
	filebuf_free(&ebuf);
	unlink(j->out);
	unlink(j->errf);
}

/* Stop every running job: SIGTERM, once. */
static void
jobs_stop(const struct job *jobs, int running)
{
	for (int k = 0; k < running; k++)
		kill(jobs[k].pid, SIGTERM);
}

/* Run every configuration and the baseline, a->jobs at a time, into
 * rows (nconfigs + 1, the baseline last), a bar on stderr when it is a
 * terminal counting those finished; the number that failed, or -1 when
 * a process could not be started or a signal (SIGINT, SIGTERM) stopped
 * the sweep: then the running cross-validations are stopped and waited
 * for, and their temporary files removed. */
static int
run_all(const struct sweep_args *a, const char *db, struct sweep_row *rows,
    struct averr *err)
{
	struct job jobs[SWEEP_MAX_JOBS];
	struct cmd_stop stop;
	struct progress_bar bar;
	int running = 0, next = 0, total = a->nconfigs + 1, failed = 0;
	int started_ok = 1, done = 0, stopping = 0;

	progress_bar_init(&bar, stderr);
	progress_bar_update(&bar, 0, total, "sweep");
	cmd_stop_begin_waiting(&stop);
	while (next < total || running > 0) {
		int status;
		pid_t pid;

		if (cmd_stopped() && !stopping) {
			stopping = 1;
			jobs_stop(jobs, running);
		}
		while (!stopping && started_ok && next < total &&
		    running < a->jobs) {
			int cfg = next < a->nconfigs ? next : -1;

			if (job_start(a, db, cfg, &stop.old_mask,
			    &jobs[running], err) != 0) {
				started_ok = 0;
				break;
			}
			running++;
			next++;
		}
		if (running == 0)
			break;
		pid = cmd_wait_child(&stop, &status, !stopping);
		if (pid == 0)
			continue;
		if (pid < 0) {
			jobs_stop(jobs, running);
			cmd_stop_end(&stop);
			progress_bar_end(&bar);
			return averr_set(err, "waiting: %s", strerror(errno));
		}
		for (int k = 0; k < running; k++) {
			struct sweep_row *row;

			if (jobs[k].pid != pid)
				continue;
			row = &rows[jobs[k].config < 0 ? a->nconfigs :
			    jobs[k].config];
			if (stopping && !(WIFEXITED(status) &&
			    WEXITSTATUS(status) == 0)) {
				unlink(jobs[k].out);
				unlink(jobs[k].errf);
			} else {
				/* a failure's line, then the bar again */
				progress_bar_end(&bar);
				job_finish(a, &jobs[k], status, row);
				failed += !row->ok;
				done += row->ok;
				bar.last_draw = 0;
				progress_bar_update(&bar, done + failed, total,
				    "sweep");
			}
			jobs[k] = jobs[--running];
			break;
		}
	}
	cmd_stop_end(&stop);
	progress_bar_end(&bar);
	if (stopping)
		return averr_set(err, "stopped by a signal: %d of %d "
		    "cross-validations done (stored)", done, total);
	return started_ok ? failed : -1;
}

/* Rows in order of the pooled RMSE of all three, failed ones last. */
static int
by_all(const void *pa, const void *pb)
{
	const struct sweep_row *x = pa, *y = pb;

	if (x->ok != y->ok)
		return y->ok - x->ok;
	if (!x->ok)
		return 0;
	return (x->rmse[METRIC_ALL] > y->rmse[METRIC_ALL]) -
	    (x->rmse[METRIC_ALL] < y->rmse[METRIC_ALL]);
}

/* The leaderboard: configurations by their pooled RMSE, with ridge
 * and neutral beside them, and the best of each dimension. */
static void
leaderboard(const struct sweep_args *a, struct sweep_row *rows)
{
	static const char *const head[] = { ">RANK", "CONFIGURATION",
	    ">W", ">H1", ">H2", ">ALL", ">VS RIDGE" };
	struct sweep_row ridge = rows[a->nconfigs];
	const double *neutral = NULL;
	struct table t;
	char line[512], top[32];
	int n = a->nconfigs, len, first = 1, ties;

	qsort(rows, (size_t)n, sizeof *rows, by_all);
	printf("sweep on %s: %d configuration%s, %d folds each\n\n", a->on,
	    n, n == 1 ? "" : "s", a->reps);
	table_init(&t, 7, head);
	/* 80 columns: a long configuration folds onto more lines, whole */
	table_fold(&t, 1, 80);
	for (int i = 0, rank = 0; i < n; i++) {
		char fig[32];

		if (!rows[i].ok) {
			table_addf(&t, "-\t%s\t-\t-\t-\t-\t-", rows[i].label);
			continue;
		}
		/* configurations alike at the figures shown share a rank
		 * (1, 1, 3): neither is ahead */
		snprintf(fig, sizeof fig, "%.3f", rows[i].rmse[METRIC_ALL]);
		if (i == 0 || strcmp(fig, top) != 0)
			rank = i + 1;
		snprintf(top, sizeof top, "%s", fig);
		neutral = rows[i].neutral;
		if (ridge.ok)
			table_addf(&t, "%d\t%s\t%.3f\t%.3f\t%.3f\t%.3f\t%+.1f%%",
			    rank, rows[i].label, rows[i].rmse[0],
			    rows[i].rmse[1], rows[i].rmse[2],
			    rows[i].rmse[METRIC_ALL],
			    100 * (rows[i].rmse[METRIC_ALL] /
			    ridge.rmse[METRIC_ALL] - 1));
		else
			table_addf(&t, "%d\t%s\t%.3f\t%.3f\t%.3f\t%.3f\t-",
			    rank, rows[i].label, rows[i].rmse[0],
			    rows[i].rmse[1], rows[i].rmse[2],
			    rows[i].rmse[METRIC_ALL]);
	}
	if (ridge.ok) {
		table_addf(&t, "\tridge regression\t%.3f\t%.3f\t%.3f\t%.3f\t",
		    ridge.rmse[0], ridge.rmse[1], ridge.rmse[2],
		    ridge.rmse[METRIC_ALL]);
		neutral = neutral != NULL ? neutral : ridge.neutral;
	}
	if (neutral != NULL)
		table_addf(&t, "\tneutral (always 0)\t%.3f\t%.3f\t%.3f\t%.3f\t",
		    neutral[0], neutral[1], neutral[2], neutral[METRIC_ALL]);
	table_print(&t, stdout);
	for (int d = 0; d < VIS_DIMS; d++) {
		int best = -1;

		for (int i = 0; i < n; i++)
			if (rows[i].ok && (best < 0 ||
			    rows[i].rmse[d] < rows[best].rmse[d]))
				best = i;
		if (best < 0)
			continue;
		/* configurations tied with it at the figures shown: a
		 * dimension no option of the grid changes has no best */
		snprintf(top, sizeof top, "%.3f", rows[best].rmse[d]);
		ties = 0;
		for (int i = 0; i < n; i++) {
			char fig[32];

			snprintf(fig, sizeof fig, "%.3f", rows[i].rmse[d]);
			ties += rows[i].ok && strcmp(fig, top) == 0;
		}
		if (ties > 1 && ties == n)
			len = snprintf(line, sizeof line, "best %s: every "
			    "configuration alike, %.3f", vis_dim_name(d),
			    rows[best].rmse[d]);
		else if (ties > 1)
			len = snprintf(line, sizeof line, "best %s: %s and %d "
			    "more tied, %.3f", vis_dim_name(d),
			    rows[best].label, ties - 1, rows[best].rmse[d]);
		else
			len = snprintf(line, sizeof line, "best %s: %s, %.3f",
			    vis_dim_name(d), rows[best].label,
			    rows[best].rmse[d]);
		if (ridge.ok && len > 0 && (size_t)len < sizeof line)
			snprintf(line + len, sizeof line - (size_t)len,
			    " (ridge %.3f, %+.1f%%)", ridge.rmse[d],
			    100 * (rows[best].rmse[d] / ridge.rmse[d] - 1));
		if (first)
			putchar('\n');
		first = 0;
		/* within 80 columns, the label whole */
		table_print_wrapped(stdout, line, 80, 0, 2);
	}
}

/* What check_args made. */
static void
sweep_free(struct sweep_args *a)
{
	free(a->grid_text);
	free(a->cfg);
}

static int
cmd_sweep_run(struct cmd_ctx *ctx, void *request, int nargs, char **args)
{
	struct sweep_args *req = request;
	struct sweep_row *rows;
	struct averr err;
	int failed, rc;

	(void)args;
	if (check_args(req, nargs) != 0) {
		sweep_free(req);
		return CMD_USAGE;
	}
	if (req->emit) {
		rc = emit(req, ctx->self, ctx->db_path);
		sweep_free(req);
		return rc;
	}
	if (access(ctx->db_path, F_OK) != 0) {
		sweep_free(req);
		return cmd_errorf(&cmd_sweep_entry, "%s: no store here (run "
		    "avanim init)", ctx->db_path);
	}
	/* the set and its folds checked once, not in every process; the
	 * folds' number then goes to each */
	if (app_cv_check(ctx->db_path, req->on, &req->reps, &err) != 0) {
		sweep_free(req);
		return cmd_error(&cmd_sweep_entry, &err);
	}
	rows = calloc((size_t)req->nconfigs + 1, sizeof *rows);
	if (rows == NULL) {
		sweep_free(req);
		return cmd_errorf(&cmd_sweep_entry, "out of memory");
	}
	failed = run_all(req, ctx->db_path, rows, &err);
	if (failed >= 0)
		leaderboard(req, rows);
	free(rows);
	sweep_free(req);
	if (failed < 0)
		return cmd_error(&cmd_sweep_entry, &err);
	if (failed > 0)
		return cmd_errorf(&cmd_sweep_entry, "%d of %d "
		    "cross-validations failed", failed, req->nconfigs + 1);
	return CMD_OK;
}
