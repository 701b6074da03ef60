/* present.c: how "list" and "show" present training runs and
 * evaluations. */
#include "config.h"

#include "present.h"

#include <math.h>
#include <stddef.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "evalreport.h"
#include "jsonread.h"
#include "metrics.h"
#include "run.h"
#include "spark.h"
#include "model.h"
#include "store-eval.h"
#include "synceval.h"
#include "store-run.h"
#include "table.h"
#include "text.h"
#include "train.h"

/* Whether the run's algorithm text ("ridge", "w=ridge,h1=adam,h2=lm")
 * names name for some dimension. */
static int
algo_names(const char *algo, const char *name)
{
	size_t len = strlen(name);

	for (const char *p = algo; p != NULL && *p != '\0';) {
		const char *eq = strchr(p, '='), *end = strchr(p, ',');
		const char *v = eq != NULL && (end == NULL || eq < end) ?
		    eq + 1 : p;
		size_t n = end != NULL ? (size_t)(end - v) : strlen(v);

		if (n == len && strncmp(v, name, len) == 0)
			return 1;
		p = end != NULL ? end + 1 : NULL;
	}
	return 0;
}

int
run_only_ridge(const struct run_info *r)
{
	return r->algo != NULL && algo_names(r->algo, "ridge") &&
	    !algo_names(r->algo, "adam") && !algo_names(r->algo, "rprop") &&
	    !algo_names(r->algo, "gd") && !algo_names(r->algo, "lm");
}

/* Whether the member key of a run's stored configuration applies to
 * its algorithm (train_config_members writes the others null; a run
 * recorded before gives them their defaults). */
static int
config_member_applies(const struct run_info *r, const char *key, size_t len)
{
	static const char *const ridge_has_not[] = { "hidden",
	    "committee_by", "noise", "epochs", "goal", "max_fail",
	    "check_every", "min_grad", "seed" };

	if (len == 5 && strncmp(key, "noise", 5) == 0 && r->algo != NULL &&
	    !algo_names(r->algo, "adam") && !algo_names(r->algo, "rprop") &&
	    !algo_names(r->algo, "gd"))
		return 0;
	if (!run_only_ridge(r))
		return 1;
	for (size_t k = 0; k < sizeof ridge_has_not / sizeof *ridge_has_not;
	    k++)
		if (strlen(ridge_has_not[k]) == len &&
		    strncmp(ridge_has_not[k], key, len) == 0)
			return 0;
	return 1;
}

/*
 * The run's stored configuration (one line of JSON, as
 * train_config_json writes it) with each top-level member that does not
 * apply to its algorithm left out (drop) or made null: malloc'd, NULL
 * when out of memory. Those members' values are numbers, strings
 * without commas or null, so a value ends at the next ',' or '}'.
 */
static char *
config_applying(const struct run_info *r, int drop)
{
	const char *c = r->config;
	size_t len = strlen(c);
	/* a value made null grows by 3 bytes at most, a member being 6 */
	char *out = malloc(2 * len + 16), *o = out;
	int depth = 0;

	if (out == NULL)
		return NULL;
	while (*c != '\0') {
		if (*c == '"' && depth == 1) {
			const char *name = c + 1, *q = strchr(name, '"');
			const char *v, *end;

			if (q == NULL || strncmp(q, "\": ", 3) != 0 ||
			    config_member_applies(r, name, (size_t)(q - name))) {
				/* copy the key through its closing quote */
				size_t n = q != NULL ? (size_t)(q - c) + 1 :
				    strlen(c);

				memcpy(o, c, n);
				o += n;
				c += n;
				continue;
			}
			v = q + 3;
			end = v + strcspn(v, ",}");
			if (drop) {
				/* the member and the ", " after it, or the
				 * ", " before it when it is the last */
				if (*end == ',') {
					c = end + 1;
					while (*c == ' ')
						c++;
				} else {
					while (o > out && (o[-1] == ' ' ||
					    o[-1] == ','))
						o--;
					c = end;
				}
			} else {
				size_t n = (size_t)(v - c);

				memcpy(o, c, n);
				o += n;
				memcpy(o, "null", 4);
				o += 4;
				c = end;
			}
			continue;
		}
		if (*c == '"') {
			/* a string inside: copied whole */
			const char *q = c + 1;

			while (*q != '\0' && *q != '"')
				q += *q == '\\' && q[1] != '\0' ? 2 : 1;
			if (*q == '"')
				q++;
			memcpy(o, c, (size_t)(q - c));
			o += q - c;
			c = q;
			continue;
		}
		if (*c == '{' || *c == '[')
			depth++;
		else if (*c == '}' || *c == ']')
			depth--;
		*o++ = *c++;
	}
	*o = '\0';
	return out;
}

/* Whether the message in e says memory ran out ("...: out of memory",
 * "out of memory for a network"), which is an error, where other
 * failures to read a stored document show it as damaged. (Names hold
 * no space, so none of them says it.) */
static int
out_of_memory(const struct averr *e)
{
	return strstr(e->msg, "out of memory") != NULL;
}

int
present_table(struct table *t, struct averr *err)
{
	if (table_print(t, stdout) != 0)
		return averr_set(err, "out of memory");
	return 0;
}

char *
run_config_shown(const struct run_info *r)
{
	return r->config != NULL ? config_applying(r, 1) : NULL;
}

int
list_runs(struct store *st, struct json *j, struct averr *err)
{
	struct run_info *r;
	size_t n;
	struct table t;
	/* What tells runs apart, within 80 columns: the recipe and how
	 * well it did on what; the rest is in show and the JSON. */
	static const char *const head[] = { "RUN", "STATUS", "ALGO", "HIDDEN",
	    ">VALID_MSE", "TRAIN" };
	int rc = 0;

	if (store_run_list(st, &r, &n, err) != 0)
		return -1;
	if (j != NULL) {
		json_array_begin(j);
		for (size_t k = 0; k < n; k++) {
			json_object_begin(j);
			json_kv_string(j, "name", r[k].name);
			json_kv_string(j, "status", r[k].status);
			json_kv_string(j, "algo", r[k].algo);
			json_kv_int_list(j, "hidden", r[k].hidden);
			json_kv_int(j, "nets", r[k].nets);
			/* ridge alone is solved at once: no epochs */
			json_key(j, "epochs");
			if (run_only_ridge(&r[k]))
				json_null(j);
			else
				json_int(j, r[k].epochs);
			json_kv_double(j, "best_valid_mse",
			    r[k].best_valid_mse);
			json_kv_string(j, "stop_reason", r[k].stop_reason);
			json_kv_string(j, "train_set", r[k].train_set);
			json_kv_string(j, "valid_set", r[k].valid_set);
			json_kv_string(j, "started", r[k].started);
			json_object_end(j);
		}
		json_array_end(j);
	} else {
		table_init(&t, 6, head);
		for (size_t k = 0; k < n; k++) {
			char mse[32] = "-";

			/* three decimals, as show's and compare's tables */
			if (isfinite(r[k].best_valid_mse))
				snprintf(mse, sizeof mse, "%.3f",
				    r[k].best_valid_mse);
			table_addf(&t, "%s\t%s\t%s\t%s\t%s\t%s", r[k].name,
			    r[k].status, r[k].algo,
			    r[k].hidden ? r[k].hidden : "-", mse,
			    r[k].train_set ? r[k].train_set : "-");
		}
		rc = present_table(&t, err);
	}
	store_run_list_free(r, n);
	return rc;
}

/* A summary of one network's curve. */
struct curve_summary {
	int epochs;		/* the last epoch */
	int best_epoch;		/* the lowest valid MSE (or train MSE) */
	double first_train, last_train, best_train, best_valid;
};

static void
summarise(const struct train_epoch *e, size_t n, int net,
    struct curve_summary *c)
{
	int seen = 0;

	memset(c, 0, sizeof *c);
	c->first_train = c->last_train = c->best_train = NAN;
	c->best_valid = NAN;
	for (size_t k = 0; k < n; k++) {
		double key, best;

		if (e[k].net != net)
			continue;
		if (!seen++)
			c->first_train = e[k].train_mse;
		c->last_train = e[k].train_mse;
		c->epochs = e[k].epoch;
		key = isnan(e[k].valid_mse) ? e[k].train_mse : e[k].valid_mse;
		best = isnan(e[k].valid_mse) ? c->best_train : c->best_valid;
		if (seen == 1 || key < best) {
			c->best_epoch = e[k].epoch;
			c->best_train = e[k].train_mse;
			c->best_valid = e[k].valid_mse;
		}
	}
}

/* One field of a network's epochs as a JSON array: the epoch numbers
 * (field 0) or the double at that offset (NaN becomes null). */
static void
json_curve_array(struct json *j, const char *key, const struct train_epoch *e,
    size_t n, int net, size_t field)
{
	json_key(j, key);
	json_array_begin(j);
	for (size_t k = 0; k < n; k++) {
		if (e[k].net != net)
			continue;
		if (field == 0)
			json_int(j, e[k].epoch);
		else
			json_double(j, *(const double *)((const char *)&e[k] +
			    field));
	}
	json_array_end(j);
}

static void
show_run_json(const struct run_info *r, const struct train_epoch *e,
    size_t n)
{
	struct json j;
	char why[RUN_WHY_MAX], *config = NULL;
	int usable, ridge = run_only_ridge(r);

	json_init(&j, stdout);
	json_object_begin(&j);
	json_kv_string(&j, "kind", "run");
	json_kv_string(&j, "name", r->name);
	json_kv_string(&j, "status", r->status);
	json_kv_string(&j, "algo", r->algo);
	json_kv_int_list(&j, "hidden", r->hidden);
	json_kv_int(&j, "nets", r->nets);
	json_key(&j, "config");
	/* what does not apply to the algorithm null, as a run recorded
	 * now stores it */
	if (r->config != NULL && (config = config_applying(r, 0)) != NULL)
		json_raw(&j, config);
	else if (r->config != NULL)
		json_raw(&j, r->config);
	else
		json_null(&j);
	free(config);
	json_kv_string(&j, "train_set", r->train_set);
	json_kv_string(&j, "valid_set", r->valid_set);
	json_kv_string(&j, "frontend", r->frontend);
	json_key(&j, "seed");
	if (ridge)
		json_null(&j);
	else
		json_int(&j, r->seed);
	json_kv_int(&j, "pid", r->pid);
	json_kv_string(&j, "host", r->host);
	json_kv_string(&j, "started", r->started);
	json_kv_string(&j, "updated", r->updated[0] ? r->updated : NULL);
	json_kv_string(&j, "finished", r->finished[0] ? r->finished : NULL);
	/* ridge alone is solved at once: no epochs */
	json_key(&j, "epochs");
	if (ridge)
		json_null(&j);
	else
		json_int(&j, r->epochs);
	json_key(&j, "max_epochs");
	if (r->max_epochs >= 0 && !ridge)
		json_int(&j, r->max_epochs);
	else
		json_null(&j);
	json_kv_double(&j, "elapsed_s", r->elapsed_s);
	json_key(&j, "best_epoch");
	if (r->best_epoch >= 0 && !ridge)
		json_int(&j, r->best_epoch);
	else
		json_null(&j);
	json_kv_double(&j, "best_valid_mse", r->best_valid_mse);
	json_kv_string(&j, "stop_reason", r->stop_reason);
	json_key(&j, "has_weights");
	json_bool(&j, r->has_weights);
	usable = run_usable(r, e, n, why, sizeof why);
	json_key(&j, "usable");
	json_bool(&j, usable);
	json_key(&j, "usable_why");
	if (why[0] != '\0')
		json_string(&j, why);
	else
		json_null(&j);
	json_key(&j, "curves");
	json_array_begin(&j);
	for (int net = 0; net < r->nets; net++) {
		struct curve_summary c;

		summarise(e, n, net, &c);
		json_object_begin(&j);
		json_kv_int(&j, "net", net + 1);
		json_kv_int(&j, "epochs", c.epochs);
		json_kv_int(&j, "best_epoch", c.best_epoch);
		json_kv_double(&j, "best_train_mse", c.best_train);
		json_kv_double(&j, "best_valid_mse", c.best_valid);
		json_curve_array(&j, "epoch", e, n, net, 0);
		json_curve_array(&j, "train_mse", e, n, net,
		    offsetof(struct train_epoch, train_mse));
		json_curve_array(&j, "valid_mse", e, n, net,
		    offsetof(struct train_epoch, valid_mse));
		json_curve_array(&j, "mu", e, n, net,
		    offsetof(struct train_epoch, mu));
		json_curve_array(&j, "grad_norm", e, n, net,
		    offsetof(struct train_epoch, grad_norm));
		json_curve_array(&j, "elapsed_s", e, n, net,
		    offsetof(struct train_epoch, elapsed_s));
		json_object_end(&j);
	}
	json_array_end(&j);
	json_object_end(&j);
	json_finish(&j);
}

/* An MSE for a table, in buf: three decimals, as every table of MSEs
 * and RMSEs prints them, or "-" when there is none (ridge has no
 * validation curve). */
static const char *
mse_text(double v, char buf[24])
{
	if (!isfinite(v))
		return "-";
	snprintf(buf, 24, "%.3f", v);
	return buf;
}

/* The columns of a network's sparkline. */
#define SPARK_WIDTH 40

/* What network net of model m speaks for ("w,h2", "w+cmn"), into buf;
 * from the configuration's mode when there are no weights (m NULL). */
static void
net_predicts(const struct model *m, int joint, int net, char *buf,
    size_t size)
{
	static const char *const dims[] = { "w", "h1", "h2" };

	if (m == NULL || net >= m->nnets) {
		snprintf(buf, size, "%s", joint ? "w,h1,h2" : dims[net % 3]);
		return;
	}
	model_net_text(m, net, buf, size);
}

/* Each network's validation curve (its training curve when it has no
 * validation) as a sparkline, with its first and last values. */
static int
print_sparklines(const struct run_info *r, const struct train_epoch *e,
    size_t n, const struct model *model, int joint, struct averr *err)
{
	int unicode = MB_CUR_MAX > 1;
	double *v = malloc((n + 1) * sizeof *v);
	char line[SPARK_WIDTH * 4 + 1];

	if (v == NULL)
		return averr_set(err, "out of memory");
	printf("\ncurves       validation MSE by epoch, lowest %s to highest "
	    "%s\n", unicode ? "\u2581" : "_", unicode ? "\u2588" : "#");
	for (int net = 0; net < r->nets; net++) {
		size_t m = 0, valid = 0;
		char predicts[16];

		for (size_t k = 0; k < n; k++)
			if (e[k].net == net)
				valid += !isnan(e[k].valid_mse);
		for (size_t k = 0; k < n; k++)
			if (e[k].net == net)
				v[m++] = valid ? e[k].valid_mse :
				    e[k].train_mse;
		spark_line(v, m, SPARK_WIDTH, unicode, line, sizeof line);
		net_predicts(model, joint, net, predicts, sizeof predicts);
		if (m == 0)
			printf("  %2d %-7s  not trained\n", net + 1, predicts);
		else
			printf("  %2d %-7s  %s  %.4g to %.4g%s\n", net + 1,
			    predicts, line, v[0], v[m - 1], valid ? "" :
			    " (training MSE)");
	}
	free(v);
	return 0;
}

/* The run in text on stdout; -1 with "out of memory" in err when its
 * table of networks cannot be made (nothing of the table printed). */
static int
show_run_text(const struct run_info *r, const struct train_epoch *e,
    size_t n, const struct model *m, struct averr *err)
{
	static const char *const head[] = { ">NET", "PREDICTS", ">EPOCHS",
	    ">BEST", ">FIRST_TRAIN", ">BEST_TRAIN", ">BEST_VALID",
	    ">LAST_TRAIN" };
	static const char *const ridge_head[] = { ">NET", "PREDICTS",
	    ">TRAIN_MSE" };
	struct table t;
	char why[RUN_WHY_MAX], *config;
	int usable, ridge = run_only_ridge(r);
	int joint = r->config != NULL &&
	    strstr(r->config, "\"mode\": \"joint\"") != NULL;

	/* what applies to the algorithm (a ridge run has no seed), made
	 * before anything is printed */
	config = r->config != NULL ? config_applying(r, 1) : NULL;
	if (r->config != NULL && config == NULL)
		return averr_set(err, "out of memory");
	printf("run          %s\n", r->name);
	printf("status       %s%s%s%s\n", r->status, r->stop_reason ? " (" :
	    "", r->stop_reason ? r->stop_reason : "", r->stop_reason ? ")" :
	    "");
	/* ridge alone: no hidden layer, seed or epochs to tell */
	if (ridge)
		printf("algorithm    %s, %d network%s\n", r->algo, r->nets,
		    r->nets == 1 ? "" : "s");
	else
		printf("algorithm    %s, hidden %s, %d network%s\n", r->algo,
		    r->hidden ? r->hidden : "none", r->nets,
		    r->nets == 1 ? "" : "s");
	printf("train        %s\n", r->train_set ? r->train_set : "-");
	printf("front end    %s\n", r->frontend ? r->frontend :
	    "unknown (recorded before avanim kept it)");
	printf("valid        %s\n", r->valid_set ? r->valid_set : "-");
	if (!ridge) {
		printf("seed         %lld\n", (long long)r->seed);
		printf("epochs       %d", r->epochs);
		if (r->best_epoch >= 0)
			printf(" (best %d)", r->best_epoch);
		putchar('\n');
	}
	if (!isnan(r->best_valid_mse))
		printf("best valid   %.6g MSE (pixels^2)\n", r->best_valid_mse);
	if (!isnan(r->elapsed_s))
		printf("elapsed      %.2f s\n", r->elapsed_s);
	printf("started      %s UTC by pid %lld on %s\n", r->started,
	    (long long)r->pid, r->host ? r->host : "-");
	if (r->finished[0])
		printf("finished     %s UTC\n", r->finished);
	printf("weights      %s\n", r->has_weights ? "yes" : "none yet");
	usable = run_usable(r, e, n, why, sizeof why);
	printf("usable       %s%s%s\n", usable ? "yes" : "no",
	    why[0] != '\0' ? ": " : "", why);
	printf("config       %s\n", config != NULL ? config : "-");
	free(config);
	if (n == 0)
		return 0;
	putchar('\n');
	if (ridge) {
		/* solved at once: each network's training MSE, no curve */
		table_init(&t, 3, ridge_head);
		for (int net = 0; net < r->nets; net++) {
			struct curve_summary c;
			char predicts[16], f[24];

			summarise(e, n, net, &c);
			net_predicts(m, joint, net, predicts, sizeof predicts);
			table_addf(&t, "%d\t%s\t%s", net + 1, predicts,
			    mse_text(c.last_train, f));
		}
		return present_table(&t, err);
	}
	table_init(&t, 8, head);
	for (int net = 0; net < r->nets; net++) {
		struct curve_summary c;
		char predicts[16], f[4][24];

		summarise(e, n, net, &c);
		net_predicts(m, joint, net, predicts, sizeof predicts);
		table_addf(&t, "%d\t%s\t%d\t%d\t%s\t%s\t%s\t%s",
		    net + 1, predicts, c.epochs, c.best_epoch,
		    mse_text(c.first_train, f[0]), mse_text(c.best_train, f[1]),
		    mse_text(c.best_valid, f[2]), mse_text(c.last_train, f[3]));
	}
	if (present_table(&t, err) != 0)
		return -1;
	return print_sparklines(r, e, n, m, joint, err);
}

int
show_run(struct store *st, int64_t id, int as_json, struct averr *err)
{
	struct run_info r;
	struct train_epoch *e;
	size_t n;
	int rc = 0;

	if (store_run_get_id(st, id, &r, err) != 0)
		return -1;
	if (store_run_curves(st, id, &e, &n, err) != 0) {
		store_run_free(&r);
		return -1;
	}
	if (as_json) {
		show_run_json(&r, e, n);
	} else {
		struct model m;
		struct averr merr;
		int have = r.has_weights &&
		    store_run_model(st, r.name, &m, &merr) == 0;

		/* weights that do not decode are shown as such; a store
		 * that fails to give them is an error */
		if (!have && r.has_weights && (store_failure(st) != NULL ||
		    out_of_memory(&merr))) {
			averr_set(err, "%s", merr.msg);
			free(e);
			store_run_free(&r);
			return -1;
		}
		rc = show_run_text(&r, e, n, have ? &m : NULL, err);
		if (have)
			model_free(&m);
	}
	free(e);
	store_run_free(&r);
	return rc;
}

/* --- evaluations ---------------------------------------------------- */

/* What a sync score scored, as its stored JSON says: the track's
 * description into track (SYNC_TRACK_MAX bytes, "" when unknown), the
 * sound's delay into *shift and its overall score into *score (every
 * number NaN when unknown); *known is 0 when the JSON cannot be read (a
 * damaged row is listed, not an error). */
static int
sync_row_track(struct store *st, int64_t id, char *track, double *shift,
    struct sync_score *score, int *known, struct averr *err)
{
	struct eval_record ev;
	struct averr why = { "" };
	char name[32];
	int rc = 0;

	*known = 0;
	*shift = 0;
	track[0] = '\0';
	if (store_eval_get(st, id, &ev, err) != 0)
		return -1;
	snprintf(name, sizeof name, "eval-%lld", (long long)id);
	*known = sync_stored_track(ev.result, name, track, SYNC_TRACK_MAX,
	    shift, score, &why) == 0 && track[0] != '\0';
	if (out_of_memory(&why))
		rc = averr_set(err, "out of memory");
	store_eval_free(&ev);
	return rc;
}

/* The label a sweep gave cross-validation id (its stored "label") into
 * label of size bytes, "" when it has none or its JSON cannot be read
 * (a damaged row is listed, not an error). */
static int
cv_row_label(struct store *st, int64_t id, char *label, size_t size,
    struct averr *err)
{
	struct eval_record ev;
	struct jsonread doc;
	const struct jsonread *l;
	struct averr why = { "" };
	int rc = 0;

	label[0] = '\0';
	if (store_eval_get(st, id, &ev, err) != 0)
		return -1;
	if (ev.result != NULL && jsonread_parse(ev.result, "cv", &doc,
	    &why) == 0) {
		l = jsonread_get(&doc, "label");
		if (l != NULL && l->type == JSON_STRING)
			snprintf(label, size, "%s", l->string);
		jsonread_free(&doc);
	} else if (out_of_memory(&why)) {
		rc = averr_set(err, "out of memory");
	}
	store_eval_free(&ev);
	return rc;
}

/* The longest base name of a file the table shows whole; a longer one
 * is shown as "..." and its end (cut where a character starts), in as
 * many bytes. */
#define FILE_BASE_MAX 15

/* The RUN cell of a sync row (size bytes), what it scored: the run's
 * name, "set:NAME", "neutral" or "file:BASE" (the file's base name,
 * FILE_BASE_MAX bytes at most), then a self-test's delay ("+100ms"). */
static void
sync_cell(char *cell, size_t size, const char *track, double shift)
{
	char what[SYNC_TRACK_MAX];

	if (strncmp(track, "run ", 4) == 0) {
		snprintf(what, sizeof what, "%s", track + 4);
	} else if (strncmp(track, "set ", 4) == 0) {
		snprintf(what, sizeof what, "set:%s", track + 4);
	} else if (strncmp(track, "file ", 5) == 0) {
		const char *base = strrchr(track + 5, '/');
		size_t len;

		base = base != NULL && base[1] != '\0' ? base + 1 : track + 5;
		len = strlen(base);
		if (len <= FILE_BASE_MAX) {
			snprintf(what, sizeof what, "file:%s", base);
		} else {
			const char *end = base + len - (FILE_BASE_MAX - 3);

			while (((unsigned char)*end & 0xc0) == 0x80)
				end++;
			snprintf(what, sizeof what, "file:...%s", end);
		}
	} else {
		snprintf(what, sizeof what, "%s", track[0] ? track : "?");
	}
	if (shift != 0)
		snprintf(cell, size, "%s%+gms", what, shift);
	else
		snprintf(cell, size, "%s", what);
}

/* The row of sync score ev in t: what it scored and its overall score
 * rounded as show and compare --sync print it ("?" when it cannot be
 * read). */
static void
sync_row(struct table *t, const struct eval_record *ev, const char *track,
    double shift, const struct sync_score *s)
{
	char what[SYNC_TRACK_MAX + 32], z[32] = "-", p[32] = "-", lag[32] = "-";
	const char *set = ev->set_name ? ev->set_name : "-";

	sync_cell(what, sizeof what, track, shift);
	if (!isfinite(s->coherence)) {
		table_addf(t, "eval-%lld\t%s\t%s\t%lld\t?\t?\t?\t?",
		    (long long)ev->id, what, set, (long long)ev->frames);
		return;
	}
	/* "-" for what the score does not have: no lag without a peak */
	if (isfinite(s->z))
		snprintf(z, sizeof z, "%.2f", s->z);
	if (isfinite(s->p))
		snprintf(p, sizeof p, "%.4f", s->p);
	if (isfinite(s->lag_ms))
		snprintf(lag, sizeof lag, "%+.0f", s->lag_ms);
	table_addf(t, "eval-%lld\t%s\t%s\t%lld\t%.3f\t%s\t%s\t%s",
	    (long long)ev->id, what, set, (long long)ev->frames, s->coherence,
	    z, p, lag);
}

/* The "sync" member of a listed evaluation: a sync score's overall
 * figures (null where unknown), null for the other kinds. */
static void
sync_row_json(struct json *j, int is_sync, const struct sync_score *s)
{
	json_key(j, "sync");
	if (!is_sync) {
		json_null(j);
		return;
	}
	json_object_begin(j);
	json_kv_double(j, "coherence", s->coherence);
	json_kv_double(j, "z", s->z);
	json_kv_double(j, "p", s->p);
	json_kv_double(j, "lag_ms", s->lag_ms);
	json_kv_double(j, "null_mean", s->null_mean);
	json_object_end(j);
}

int
list_evals(struct store *st, struct json *j, struct averr *err)
{
	struct eval_record *e;
	size_t n, nsync = 0;
	struct table t, ts;
	/* Within 80 columns: the figures, not when each was made (show
	 * and the JSON give that). */
	static const char *const head[] = { "EVAL", "KIND", "RUN", "SET",
	    ">FRAMES", ">RMSE W", ">H1", ">H2", ">ALL" };
	static const char *const shead[] = { "EVAL", "TRACK", "SET",
	    ">FRAMES", ">COH", ">Z", ">P", ">LAG" };
	/* a sweep's configurations, by the labels it gave them: what
	 * tells apart those merged from shards, whole, folded within 80
	 * columns */
	static const char *const lhead[] = { "EVAL", "CONFIGURATION" };
	struct table tl;
	size_t nlabel = 0;
	static const char *const dim[4] = { "w", "h1", "h2", "all" };
	int rc = 0;

	if (store_eval_list(st, &e, &n, err) != 0)
		return -1;
	if (j != NULL) {
		json_array_begin(j);
	} else {
		table_init(&t, 9, head);
		table_init(&ts, 8, shead);
		table_init(&tl, 2, lhead);
		table_fold(&tl, 1, 80);
	}
	for (size_t k = 0; k < n && rc == 0; k++) {
		int is_sync = strcmp(e[k].kind, "sync") == 0, known = 0;
		int is_cv = strcmp(e[k].kind, "cv") == 0;
		char track[SYNC_TRACK_MAX], label[512] = "";
		struct sync_score score;
		double shift = 0;

		/* what a sync score scored, and its score, are in its
		 * result alone */
		if (is_sync && (rc = sync_row_track(st, e[k].id, track, &shift,
		    &score, &known, err)) != 0)
			break;
		if (is_cv && (rc = cv_row_label(st, e[k].id, label,
		    sizeof label, err)) != 0)
			break;
		if (j != NULL) {
			char name[32];

			snprintf(name, sizeof name, "eval-%lld",
			    (long long)e[k].id);
			json_object_begin(j);
			json_kv_string(j, "name", name);
			json_kv_string(j, "kind", e[k].kind);
			json_kv_string(j, "run", e[k].run_name);
			json_kv_string(j, "set", e[k].set_name);
			/* what a sync score scored; null for the others */
			json_kv_string(j, "track", known ? track : NULL);
			json_kv_double(j, "shift_ms", known ? shift : NAN);
			/* what a sweep called a cross-validation; null
			 * for the others */
			json_kv_string(j, "label", label[0] ? label : NULL);
			json_kv_int(j, "frames", e[k].frames);
			json_key(j, "rmse");
			json_object_begin(j);
			/* a sync score has no error in pixels: null */
			for (int d = 0; d < 4; d++)
				json_kv_double(j, dim[d], is_sync ? NAN :
				    e[k].rmse[d]);
			json_object_end(j);
			sync_row_json(j, is_sync, &score);
			json_kv_string(j, "created", e[k].created);
			json_object_end(j);
		} else if (is_sync) {
			/* a table of their own: no error in pixels */
			sync_row(&ts, &e[k], track, shift, &score);
			nsync++;
		} else {
			table_addf(&t, "eval-%lld\t%s\t%s\t%s\t%lld\t"
			    "%.3f\t%.3f\t%.3f\t%.3f",
			    (long long)e[k].id, e[k].kind,
			    e[k].run_name ? e[k].run_name : "-",
			    e[k].set_name ? e[k].set_name : "-",
			    (long long)e[k].frames, e[k].rmse[0],
			    e[k].rmse[1], e[k].rmse[2], e[k].rmse[3]);
			if (label[0] != '\0') {
				table_addf(&tl, "eval-%lld\t%s",
				    (long long)e[k].id, label);
				nlabel++;
			}
		}
	}
	if (j != NULL && rc == 0) {
		json_array_end(j);
	} else if (j == NULL && rc == 0 && (t.failed || ts.failed ||
	    tl.failed)) {
		rc = averr_set(err, "out of memory");
	} else if (j == NULL && rc == 0) {
		/* the errors as before (their header alone when there is
		 * nothing), then the sync scores under a blank line when
		 * there are any */
		if (nsync < n || nsync == 0) {
			if (table_print(&t, stdout) != 0)
				rc = averr_set(err, "out of memory");
			else if (nlabel > 0 && (putchar('\n'),
			    table_print(&tl, stdout) != 0))
				rc = averr_set(err, "out of memory");
			else if (nsync > 0)
				putchar('\n');
		}
		if (rc == 0 && nsync > 0 && table_print(&ts, stdout) != 0)
			rc = averr_set(err, "out of memory");
	}
	if (j == NULL) {
		table_free(&t);
		table_free(&ts);
		table_free(&tl);
	}
	store_eval_list_free(e, n);
	return rc;
}

/* v as one line of JSON on stdout, as a run's config line has it
 * ({"key": value, ...}); the null members of v itself left out when
 * skip_null (what does not apply to a configuration's algorithm). */
static void
print_json_line(const struct jsonread *v, int skip_null)
{
	int first = 1;

	switch (v->type) {
	case JSON_NULL:
	case JSON_FALSE:
	case JSON_TRUE:
		fputs(v->type == JSON_NULL ? "null" : v->type == JSON_TRUE ?
		    "true" : "false", stdout);
		break;
	case JSON_NUMBER:
		printf("%.15g", v->number);
		break;
	case JSON_STRING:
		putchar('"');
		for (const char *c = v->string; *c != '\0'; c++)
			if (*c == '"' || *c == '\\')
				printf("\\%c", *c);
			else if ((unsigned char)*c < 0x20)
				printf("\\u%04x", (unsigned char)*c);
			else
				putchar(*c);
		putchar('"');
		break;
	case JSON_ARRAY:
	case JSON_OBJECT:
		putchar(v->type == JSON_ARRAY ? '[' : '{');
		for (size_t k = 0; k < v->nkids; k++) {
			if (skip_null && v->type == JSON_OBJECT &&
			    v->kids[k].type == JSON_NULL)
				continue;
			if (!first)
				fputs(", ", stdout);
			first = 0;
			if (v->type == JSON_OBJECT) {
				struct jsonread key = { .type = JSON_STRING,
				    .string = v->kids[k].key };

				print_json_line(&key, 0);
				fputs(": ", stdout);
			}
			print_json_line(&v->kids[k], 0);
		}
		putchar(v->type == JSON_ARRAY ? ']' : '}');
		break;
	}
}

/* The lines a cross-validation adds: what was trained, and the folds. */
static void
show_cv_lines(const char *result, const char *name)
{
	struct jsonread doc;
	const struct jsonread *config, *algo, *hidden, *label;

	if (jsonread_parse(result, name, &doc, NULL) != 0)
		return;
	config = jsonread_get(&doc, "config");
	algo = jsonread_get(config, "algo");
	hidden = jsonread_get(config, "hidden");
	label = jsonread_get(&doc, "label");
	if (label != NULL && label->type == JSON_STRING) {
		/* given on a command line: no control character reaches
		 * the terminal */
		char *safe = text_escape(label->string);

		printf("label        %s\n", safe != NULL ? safe : "?");
		free(safe);
	}
	printf("folds        %g, by repetition, each held out once\n",
	    jsonread_number(&doc, "reps"));
	/* as show RUN's algorithm line: ", hidden 20,10" or "none" */
	printf("training     %s", algo != NULL &&
	    algo->type == JSON_STRING ? algo->string : "?");
	/* ridge alone has no hidden layer to tell */
	if (algo == NULL || algo->type != JSON_STRING ||
	    strcmp(algo->string, "ridge") != 0 || (hidden != NULL &&
	    hidden->nkids > 0)) {
		printf(", hidden");
		if (hidden == NULL || hidden->nkids == 0)
			printf(" none");
		for (size_t k = 0; hidden != NULL && k < hidden->nkids; k++)
			printf("%s%g", k == 0 ? " " : ",",
			    hidden->kids[k].number);
	}
	printf(", %.1f s for all folds\n", jsonread_number(&doc, "elapsed_s"));
	/* the whole recipe, as show RUN gives it: what tells apart the
	 * configurations of a sweep merged from shards */
	if (config != NULL && config->type == JSON_OBJECT) {
		fputs("config       ", stdout);
		print_json_line(config, 1);
		putchar('\n');
	}
	jsonread_free(&doc);
}

/* A sync score in full (eval --sync); frees ev. */
static int
show_sync(struct eval_record *ev, const char *name, struct averr *err)
{
	struct sync_eval e;
	char *report;

	if (sync_eval_parse(ev->result, name, &e, err) != 0) {
		store_eval_free(ev);
		return -1;
	}
	/* the whole report or, out of memory, none of it */
	report = sync_eval_report(&e);
	sync_eval_free(&e);
	if (report == NULL) {
		store_eval_free(ev);
		return averr_set(err, "out of memory");
	}
	printf("evaluation   %s (sync)\n", name);
	if (ev->run_name != NULL)
		printf("run          %s\n", ev->run_name);
	printf("set          %s\n", ev->set_name ? ev->set_name : "-");
	printf("created      %s UTC\n", ev->created);
	fputs(report, stdout);
	free(report);
	store_eval_free(ev);
	return 0;
}

int
show_eval(struct store *st, int64_t id, int as_json, struct averr *err)
{
	struct eval_record ev;
	struct metrics_result r;
	char name[32];

	if (store_eval_get(st, id, &ev, err) != 0)
		return -1;
	snprintf(name, sizeof name, "eval-%lld", (long long)id);
	if (as_json) {
		/* The result as "eval --json" or "cv --json" printed it. */
		fputs(ev.result, stdout);
		if (ev.result[0] != '\0' &&
		    ev.result[strlen(ev.result) - 1] != '\n')
			putchar('\n');
		store_eval_free(&ev);
		return 0;
	}
	if (strcmp(ev.kind, "sync") == 0)
		return show_sync(&ev, name, err);
	if (evalreport_parse(ev.result, name, &r, err) != 0) {
		store_eval_free(&ev);
		return -1;
	}
	printf("evaluation   %s (%s)\n", name, ev.kind);
	if (ev.run_name != NULL)
		printf("run          %s\n", ev.run_name);
	printf("set          %s\n", ev.set_name ? ev.set_name : "-");
	printf("frames       %lld non-silent\n", (long long)ev.frames);
	if (strcmp(ev.kind, "cv") == 0)
		show_cv_lines(ev.result, name);
	printf("created      %s UTC\n\n", ev.created);
	evalreport_print(stdout, &r);
	metrics_result_free(&r);
	store_eval_free(&ev);
	return 0;
}
