/* train-opts.c: the training options that train and cv share. */
#include "config.h"

#include "train-opts.h"

#include <stddef.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>

#include "json.h"
#include "mlp.h"
#include "model.h"
#include "train.h"

const struct optdef train_optdefs[] = {
	TRAIN_OPTIONS,
	{ NULL, 0, NULL, NULL }
};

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

int
train_opt_parse(int c, const char *arg, struct train_opts *o,
    struct train_opt_state *s, struct averr *err)
{
	switch (c) {
	case TRAIN_OPT_ALGO:
		if (train_algo_parse(arg, &o->algo) != 0)
			return usage_fail(err, "--algo is lm, rprop, adam or "
			    "ridge");
		return TRAIN_OPT_DONE;
	case TRAIN_OPT_HIDDEN:
	case TRAIN_OPT_LAYERS:
		return parse_shape(c, arg, o, s, err);
	case TRAIN_OPT_EPOCHS:
		return parse_int("--epochs", arg, 1, 100000000,
		    &o->max_epochs, err);
	case TRAIN_OPT_GOAL:
		return parse_nonneg("--goal", arg, &o->goal, err);
	case TRAIN_OPT_SEED:
		return parse_seed(arg, o, err);
	case TRAIN_OPT_PERDIM:
	case TRAIN_OPT_JOINT:
		return parse_mode(c, o, s, err);
	case TRAIN_OPT_COMMITTEE:
		return parse_int("--committee", arg, 1, MODEL_MAX_COMMITTEE,
		    &o->committee, err);
	case TRAIN_OPT_SMOOTH:
		return parse_smooth(arg, o, err);
	case TRAIN_OPT_LAMBDA:
		return parse_nonneg("--lambda", arg, &o->lambda, err);
	default:
		return TRAIN_OPT_NOT_MINE;
	}
}

int
train_opt_finish(const struct train_opts *o, const struct train_opt_state *s,
    struct averr *err)
{
	if (o->algo == TRAIN_RIDGE && s->shape)
		return averr_set(err, "ridge regression has no hidden layer");
	return 0;
}

int
train_opt_text(int key, const struct train_opts *o, char *buf, size_t size)
{
	buf[0] = '\0';
	switch (key) {
	case TRAIN_OPT_ALGO:
		snprintf(buf, size, "%s", train_algo_name(o->algo));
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
		return -1;
	}
}

void
train_opt_hidden_text(const struct train_opts *o, char *buf, size_t size)
{
	size_t len = 0;

	buf[0] = '\0';
	for (int l = 0; o->algo != TRAIN_RIDGE && l < o->nhidden &&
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

/* The parameters of o's algorithm, into the open object j. */
static void
algo_params(struct json *j, const struct train_opts *o)
{
	if (o->algo == TRAIN_LM) {
		json_kv_double(j, "mu", o->mu);
		json_kv_double(j, "mu_dec", o->mu_dec);
		json_kv_double(j, "mu_inc", o->mu_inc);
		json_kv_double(j, "mu_max", o->mu_max);
	} else if (o->algo == TRAIN_RPROP) {
		json_kv_double(j, "delta0", o->rp_delta0);
		json_kv_double(j, "delta_inc", o->rp_inc);
		json_kv_double(j, "delta_dec", o->rp_dec);
		json_kv_double(j, "delta_max", o->rp_max);
	} else if (o->algo == TRAIN_ADAM) {
		json_kv_double(j, "lr", o->lr);
		json_kv_double(j, "beta1", o->beta1);
		json_kv_double(j, "beta2", o->beta2);
		json_kv_double(j, "weight_decay", o->weight_decay);
	} else {
		json_kv_double(j, "lambda", o->lambda);
	}
}

/* The configuration object, pretty-printed to fp. */
static void
write_config(FILE *fp, const struct train_opts *o, const char *train,
    const char *valid, const char *by)
{
	struct json j;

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
	json_kv_string(&j, "train", train);
	json_kv_string(&j, "valid", valid);
	json_kv_int(&j, "epochs", o->max_epochs);
	json_kv_double(&j, "goal", o->goal);
	json_kv_int(&j, "max_fail", o->max_fail);
	json_kv_double(&j, "min_grad", o->min_grad);
	json_kv_int(&j, "seed", (int64_t)o->seed);
	json_kv_int(&j, "smooth", o->smooth);
	algo_params(&j, o);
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
