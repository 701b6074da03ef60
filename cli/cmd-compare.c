/* cmd-compare.c: avanim compare RUN... --on SET: runs side by side. */
#include "config.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "cmd.h"
#include "eval.h"
#include "evalreport.h"
#include "json.h"
#include "metrics.h"
#include "run.h"
#include "table.h"

static int cmd_compare_run(struct cmd_ctx *, void *, int, char **);

/* What compare is asked. */
struct compare_request {
	const char *on;		/* the set */
	int json;
};

static const struct optdef compare_options[] = {
	OPT_STRING(0, "on", "SET", struct compare_request, on, "the set to "
	    "measure on (it needs a visual track)", .flags = OPTDEF_REQUIRED),
	OPT_FLAG(0, "json", struct compare_request, json, "print JSON instead "
	    "of a table"),
	OPT_END
};

const struct cmd_entry cmd_compare_entry = {
	.name = "compare",
	.operands = "RUN...",
	.summary = "Compare runs on a set, per dimension and per digit, "
	    "against always-neutral, the best of each row marked.",
	.options = compare_options,
	.request_size = sizeof(struct compare_request),
	.run = cmd_compare_run,
};

/* The most runs one table takes (it has TABLE_MAX_COLS columns). */
#define COMPARE_MAX_RUNS (TABLE_MAX_COLS - 2)

static const char *const dim_key[METRIC_SLOTS] = { "w", "h1", "h2", "all" };

/* The index of the best of n figures (lowest, or highest when high),
 * ignoring NaN; -1 when none is defined, or when the best error is not
 * below neutral (NaN: no reference), which then beats every run. */
static int
best_of(const double *v, int n, int high, double neutral)
{
	int best = -1;

	for (int k = 0; k < n; k++)
		if (isfinite(v[k]) && (best < 0 || (high ? v[k] > v[best] :
		    v[k] < v[best])))
			best = k;
	if (best >= 0 && !high && isfinite(neutral) && !(v[best] < neutral))
		return -1;
	return best;
}

/* Whether an error is worse than predicting neutral. */
static int
worse_than_neutral(double v, double neutral)
{
	return isfinite(v) && isfinite(neutral) && v > neutral;
}

/* One row of the table: the runs' figures, the best marked with '*'
 * when it beats neutral, those worse than neutral with '!', and the
 * neutral reference (or "-"). */
static void
add_row(struct table *t, const char *name, const double *v, int n, int high,
    double neutral)
{
	char line[TABLE_MAX_COLS * 32], *p = line;
	size_t left = sizeof line;
	int best = best_of(v, n, high, neutral), w;

	w = snprintf(p, left, "%s", name);
	p += w;
	left -= (size_t)w;
	for (int k = 0; k < n; k++) {
		if (isfinite(v[k]))
			w = snprintf(p, left, "\t%.3f%s", v[k],
			    k == best ? " *" : worse_than_neutral(v[k],
			    neutral) ? " !" : "  ");
		else
			w = snprintf(p, left, "\t-  ");
		p += w;
		left -= (size_t)w;
	}
	if (isfinite(neutral))
		snprintf(p, left, "\t%.3f", neutral);
	else
		snprintf(p, left, "\t-");
	table_addf(t, "%s", line);
}

static void
print_table(char **runs, int n, const struct metrics_result *r)
{
	struct table t;
	const char *head[TABLE_MAX_COLS];
	char heads[COMPARE_MAX_RUNS][64];
	double v[COMPARE_MAX_RUNS];
	char name[64];

	head[0] = "";
	for (int k = 0; k < n; k++) {
		snprintf(heads[k], sizeof heads[k], ">%s  ", runs[k]);
		head[k + 1] = heads[k];
	}
	head[n + 1] = ">NEUTRAL";
	table_init(&t, n + 2, head);
	for (int d = 0; d < METRIC_SLOTS; d++) {
		for (int k = 0; k < n; k++)
			v[k] = r[k].overall.rmse[d];
		snprintf(name, sizeof name, "rmse %s", dim_key[d]);
		add_row(&t, name, v, n, 0, r[0].overall.neutral_rmse[d]);
	}
	for (int d = 0; d < METRIC_SLOTS; d++) {
		for (int k = 0; k < n; k++)
			v[k] = r[k].overall.corr[d];
		snprintf(name, sizeof name, "corr %s", dim_key[d]);
		add_row(&t, name, v, n, 1, NAN);
	}
	for (int g = 0; g < r[0].ndigits; g++) {
		for (int k = 0; k < n; k++)
			v[k] = g < r[k].ndigits ? r[k].digits[g].rmse[METRIC_ALL] :
			    NAN;
		snprintf(name, sizeof name, "digit %s", r[0].digits[g].label);
		add_row(&t, name, v, n, 0,
		    r[0].digits[g].neutral_rmse[METRIC_ALL]);
	}
	table_print(&t, stdout);
	printf("\nRMSE over the non-silent frames (%zu), in pixels; * marks the "
	    "best run of each row when it beats always-neutral, ! a run worse "
	    "than neutral.\n", r[0].overall.frames);
}

/* Which of run r's figures are worse than neutral, into the open
 * object j: the overall RMSEs by dimension, and the digits' labels. */
static void
json_worse(struct json *j, const struct metrics_result *r)
{
	json_key(j, "worse_than_neutral");
	json_object_begin(j);
	for (int d = 0; d < METRIC_SLOTS; d++) {
		json_key(j, dim_key[d]);
		json_bool(j, worse_than_neutral(r->overall.rmse[d],
		    r->overall.neutral_rmse[d]));
	}
	json_key(j, "digits");
	json_array_begin(j);
	for (int g = 0; g < r->ndigits; g++)
		if (worse_than_neutral(r->digits[g].rmse[METRIC_ALL],
		    r->digits[g].neutral_rmse[METRIC_ALL]))
			json_string(j, r->digits[g].label);
	json_array_end(j);
	json_object_end(j);
}

static void
print_json(char **runs, int n, const char *set,
    const struct metrics_result *r)
{
	struct json j;
	double v[COMPARE_MAX_RUNS];
	int b;

	json_init(&j, stdout);
	json_object_begin(&j);
	json_kv_string(&j, "set", set);
	/* Neutral's errors, shaped as each run's "neutral". */
	json_key(&j, "neutral");
	json_object_begin(&j);
	json_key(&j, "rmse");
	json_object_begin(&j);
	for (int d = 0; d < METRIC_SLOTS; d++)
		json_kv_double(&j, dim_key[d], r[0].overall.neutral_rmse[d]);
	json_object_end(&j);
	json_object_end(&j);
	json_key(&j, "runs");
	json_array_begin(&j);
	for (int k = 0; k < n; k++) {
		json_object_begin(&j);
		json_kv_string(&j, "run", runs[k]);
		evalreport_json(&j, &r[k]);
		json_worse(&j, &r[k]);
		json_object_end(&j);
	}
	json_array_end(&j);
	json_key(&j, "best");
	json_object_begin(&j);
	for (int c = 0; c < 2; c++) {
		json_key(&j, c == 0 ? "rmse" : "corr");
		json_object_begin(&j);
		for (int d = 0; d < METRIC_SLOTS; d++) {
			for (int k = 0; k < n; k++)
				v[k] = c == 0 ? r[k].overall.rmse[d] :
				    r[k].overall.corr[d];
			b = best_of(v, n, c == 1, c == 0 ?
			    r[0].overall.neutral_rmse[d] : NAN);
			json_kv_string(&j, dim_key[d], b >= 0 ? runs[b] : NULL);
		}
		json_object_end(&j);
	}
	json_key(&j, "digits");
	json_array_begin(&j);
	for (int g = 0; g < r[0].ndigits; g++) {
		for (int k = 0; k < n; k++)
			v[k] = g < r[k].ndigits ? r[k].digits[g].rmse[METRIC_ALL] :
			    NAN;
		b = best_of(v, n, 0, r[0].digits[g].neutral_rmse[METRIC_ALL]);
		json_object_begin(&j);
		json_kv_string(&j, "label", r[0].digits[g].label);
		json_kv_string(&j, "run", b >= 0 ? runs[b] : NULL);
		json_object_end(&j);
	}
	json_array_end(&j);
	json_object_end(&j);
	json_object_end(&j);
	json_finish(&j);
}

static int
cmd_compare_run(struct cmd_ctx *ctx, void *request, int nargs, char **runs)
{
	const struct compare_request *q = request;
	struct metrics_result r[COMPARE_MAX_RUNS];
	eval_note notes[COMPARE_MAX_RUNS];
	struct averr err;
	int n = nargs, rc;

	if (q->on == NULL)
		return cmd_usage(&cmd_compare_entry, "--on SET is required");
	if (n < 1)
		return cmd_usage(&cmd_compare_entry, "compare takes one or more "
		    "RUNs");
	if (n > COMPARE_MAX_RUNS)
		return cmd_usage(&cmd_compare_entry, "compare takes at most 14 "
		    "RUNs");
	rc = app_compare(ctx->db_path, q->on, runs, n, r, notes, &err);
	for (int k = 0; k < n; k++)
		run_note_print(cmd_compare_entry.name, notes[k]);
	if (rc == 0 && q->json)
		print_json(runs, n, q->on, r);
	else if (rc == 0)
		print_table(runs, n, r);
	for (int k = 0; k < n; k++)
		metrics_result_free(&r[k]);
	return rc == 0 ? CMD_OK : cmd_error(&cmd_compare_entry, &err);
}
