/* cmd-compare.c: avanim compare RUN... --on SET: runs side by side;
 * with --sync, tracks ranked by how well they fit the set's sound. */
#include "config.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>

#include "cmd.h"
#include "eval.h"
#include "evalreport.h"
#include "json.h"
#include "metrics.h"
#include "run.h"
#include "synceval.h"
#include "table.h"

static int cmd_compare_run(struct cmd_ctx *, void *, int, char **);

/* The most runs one table takes (it has TABLE_MAX_COLS columns). */
#define COMPARE_MAX_RUNS (TABLE_MAX_COLS - 2)

/* --sync's tracks given as options (--track FILE, --neutral), in their
 * order; the RUNs and SETs are added after them. */
struct compare_tracks {
	int n;
	struct sync_source src[COMPARE_MAX_RUNS];
};

/* What compare is asked. */
struct compare_request {
	const char *on;		/* the set */
	int json;
	int sync;
	struct compare_tracks tracks;
};

enum { TRACK_FILE, TRACK_NEUTRAL };

/* --track FILE and --neutral: one more track to rank. */
static int
track_option(void *dest, const struct optdef *o, const char *arg,
    struct averr *err)
{
	struct compare_tracks *t = dest;

	if (t->n == COMPARE_MAX_RUNS)
		return averr_set(err, "compare takes at most %d tracks",
		    COMPARE_MAX_RUNS);
	memset(&t->src[t->n], 0, sizeof t->src[t->n]);
	if (o->id == TRACK_FILE)
		t->src[t->n].file = arg;
	else
		t->src[t->n].neutral = 1;
	t->n++;
	return 0;
}

static const struct optdef compare_options[] = {
	OPT_STRING(0, "on", "SET", struct compare_request, on, "the set to "
	    "measure on (it needs a visual track; with --sync, its sound)",
	    .flags = OPTDEF_REQUIRED),
	OPT_FLAG(0, "json", struct compare_request, json, "print JSON instead "
	    "of a table"),
	OPT_FLAG(0, "sync", struct compare_request, sync, "rank tracks by how "
	    "well the mouth fits the set's sound (RUNs, SETs over the same "
	    "sound)"),
	OPT_CALLBACK(0, "track", "FILE", struct compare_request, tracks,
	    track_option, TRACK_FILE, "with --sync: a CSV of w,h1,h2 a frame "
	    "to rank too (again for more)"),
	OPT_CALLBACK(0, "neutral", NULL, struct compare_request, tracks,
	    track_option, TRACK_NEUTRAL, "with --sync: rank the always-neutral "
	    "track too"),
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

/* text, one paragraph without a newline, printed in lines of at most
 * 80 columns (UTF-8 code points), broken at spaces. */
static void
print_wrapped(const char *text)
{
	const char *p = text;

	while (*p != '\0' && *p != '\n') {
		const char *brk = NULL, *q = p;
		size_t cols = 0;

		for (; *q != '\0' && *q != '\n'; q++) {
			if (*q == ' ')
				brk = q;
			if (((unsigned char)*q & 0xc0) != 0x80 && ++cols > 80)
				break;
		}
		if (*q == '\0' || *q == '\n' || brk == NULL)
			brk = q;
		printf("%.*s\n", (int)(brk - p), p);
		p = *brk == ' ' ? brk + 1 : brk;
	}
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
	char top[32] = "";

	/* runs tied with the best at the figures shown are all best */
	if (best >= 0)
		snprintf(top, sizeof top, "%.3f", v[best]);
	for (int k = 0; k < n; k++) {
		char fig[32];

		snprintf(fig, sizeof fig, "%.3f", v[k]);
		if (isfinite(v[k]))
			w = snprintf(p, left, "\t%s%s", fig,
			    best >= 0 && strcmp(fig, top) == 0 ? " *" :
			    worse_than_neutral(v[k], neutral) ? " !" : "  ");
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
	char heads[COMPARE_MAX_RUNS][64], legend[256];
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
	snprintf(legend, sizeof legend, "RMSE over the non-silent frames "
	    "(%zu), in pixels; * marks the best run of each row (each of those "
	    "tied at the figures shown) when it beats always-neutral, ! a run "
	    "worse than neutral.", r[0].overall.frames);
	putchar('\n');
	print_wrapped(legend);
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

/* The lines under the table: each rank against the next. */
static void
print_diffs(int n, const struct sync_diff *next)
{
	char text[320];

	if (n < 2)
		return;
	snprintf(text, sizeof text, "Each against the next: the difference "
	    "in coherence and its 95%% interval (the jackknife over the %zu "
	    "segments of 2 s):", next[0].units);
	putchar('\n');
	print_wrapped(text);
	for (int k = 0; k + 1 < n; k++) {
		const struct sync_diff *d = &next[k];

		if (!isfinite(d->lo))
			printf("  %d over %d: %+.3f (too few segments for an "
			    "interval: %d needed)\n", k + 1, k + 2, d->diff,
			    SYNC_DIFF_MIN_SEGMENTS);
		else
			printf("  %d over %d: %+.3f, %+.3f to %+.3f: %s\n",
			    k + 1, k + 2, d->diff, d->lo, d->hi,
			    sync_diff_apart(d) ? "apart" :
			    "not told apart on this sound");
	}
}

/* compare --sync: the tracks ranked, as a table or JSON; -1 when the
 * table could not be made (out of memory), nothing printed. */
static int
print_sync(const char *set, const struct sync_eval *e, const int *rank,
    const struct sync_diff *next, int n, int as_json)
{
	struct table t;
	struct json j;
	char legend[512];
	/* COH and LAG as list evals heads them, to leave a track's path
	 * room within 80 columns; COH over the figure, not its '~'. */
	static const char *const head[] = { ">RANK", "TRACK", ">COH  ",
	    ">NULL", ">Z", ">PCT", ">P", ">LAG" };

	if (as_json) {
		json_init(&j, stdout);
		json_object_begin(&j);
		json_kv_string(&j, "set", set);
		json_key(&j, "sync");
		json_array_begin(&j);
		for (int k = 0; k < n; k++) {
			json_object_begin(&j);
			json_kv_int(&j, "rank", k + 1);
			sync_eval_json_fields(&j, &e[rank[k]]);
			if (k + 1 < n) {
				json_key(&j, "vs_next");
				sync_diff_json(&j, &next[k]);
			}
			json_object_end(&j);
		}
		json_array_end(&j);
		json_object_end(&j);
		json_finish(&j);
		return 0;
	}
	table_init(&t, 8, head);
	for (int k = 0; k < n; k++) {
		const struct sync_score *o = &e[rank[k]].r.overall;
		char lag[32] = "-";

		if (isfinite(o->lag_ms))
			snprintf(lag, sizeof lag, "%+.0f", o->lag_ms);
		table_addf(&t, "%d\t%s\t%.3f%s\t%.3f\t%.2f\t%.1f\t%.4f\t%s",
		    k + 1, e[rank[k]].track, o->coherence,
		    sync_score_at_null(o) ? " ~" : "  ", o->null_mean, o->z,
		    o->percentile, o->p, lag);
	}
	if (table_print(&t, stdout) != 0)
		return -1;
	snprintf(legend, sizeof legend, "Ranked by the coherence of h2 with "
	    "%.200s's %s envelope over %g-%g Hz; ~ marks a track at its null "
	    "(under its 95th percentile). Lag: in ms, positive when the mouth "
	    "leads the sound.", set, e[0].envelope, e[0].opts.band_lo_hz,
	    e[0].opts.band_hi_hz);
	putchar('\n');
	print_wrapped(legend);
	print_diffs(n, next);
	return 0;
}

/* Whether two --track files are one file: the same path, or the same
 * file by another path (both found). */
static int
same_file(const char *a, const char *b)
{
	struct stat sa, sb;

	if (strcmp(a, b) == 0)
		return 1;
	return stat(a, &sa) == 0 && stat(b, &sb) == 0 &&
	    sa.st_dev == sb.st_dev && sa.st_ino == sb.st_ino;
}

/* Whether compare --sync's sources a and b are one track. */
static int
same_source(const struct sync_source *a, const struct sync_source *b)
{
	if (a->neutral || b->neutral)
		return a->neutral && b->neutral;
	if (a->file != NULL || b->file != NULL)
		return a->file != NULL && b->file != NULL &&
		    same_file(a->file, b->file);
	return strcmp(a->name, b->name) == 0;
}

/* The usage status with the line naming the first of the n tracks given
 * twice (it would be ranked against itself), or CMD_OK. */
static int
refuse_twice(const struct sync_source *src, int n)
{
	char why[320];

	for (int k = 1; k < n; k++)
		for (int j = 0; j < k; j++) {
			const struct sync_source *s = &src[k];

			if (!same_source(&src[j], s))
				continue;
			if (s->neutral)
				snprintf(why, sizeof why, "--neutral is given "
				    "twice");
			else if (s->file != NULL)
				snprintf(why, sizeof why, "track %.260s is "
				    "given twice", s->file);
			else
				snprintf(why, sizeof why, "%.260s is named "
				    "twice", s->name);
			return cmd_usage(&cmd_compare_entry, why);
		}
	return CMD_OK;
}

/* compare --sync: the tracks given as options, then the operands. */
static int
compare_sync(struct cmd_ctx *ctx, struct compare_request *q, int nargs,
    char **names)
{
	struct compare_tracks *t = &q->tracks;
	struct sync_eval e[COMPARE_MAX_RUNS];
	struct sync_diff next[COMPARE_MAX_RUNS];
	struct averr err;
	int rank[COMPARE_MAX_RUNS], rc;

	if (t->n + nargs < 1 || t->n + nargs > COMPARE_MAX_RUNS)
		return cmd_usage(&cmd_compare_entry, "compare --sync takes 1 to "
		    "14 tracks");
	for (int k = 0; k < nargs; k++) {
		memset(&t->src[t->n], 0, sizeof t->src[t->n]);
		t->src[t->n++].name = names[k];
	}
	if ((rc = refuse_twice(t->src, t->n)) != CMD_OK)
		return rc;
	if (app_compare_sync(ctx->db_path, t->src, t->n, q->on, e, rank, next,
	    &err) != 0)
		return cmd_error(&cmd_compare_entry, &err);
	rc = print_sync(q->on, e, rank, next, t->n, q->json);
	for (int k = 0; k < t->n; k++)
		sync_eval_free(&e[k]);
	if (rc != 0) {
		averr_set(&err, "out of memory");
		return cmd_error(&cmd_compare_entry, &err);
	}
	return CMD_OK;
}

static int
cmd_compare_run(struct cmd_ctx *ctx, void *request, int nargs, char **runs)
{
	struct compare_request *q = request;
	struct metrics_result r[COMPARE_MAX_RUNS];
	eval_note notes[COMPARE_MAX_RUNS];
	struct averr err;
	int n = nargs, rc;

	if (q->on == NULL)
		return cmd_usage(&cmd_compare_entry, "--on SET is required");
	if (!q->sync && q->tracks.n > 0)
		return cmd_usage(&cmd_compare_entry, "--track and --neutral go "
		    "with --sync");
	if (q->sync)
		return compare_sync(ctx, q, nargs, runs);
	if (n < 1)
		return cmd_usage(&cmd_compare_entry, "compare takes one or more "
		    "RUNs");
	if (n > COMPARE_MAX_RUNS)
		return cmd_usage(&cmd_compare_entry, "compare takes at most 14 "
		    "RUNs");
	/* a run twice is two equal columns, one of them marked best */
	for (int k = 1; k < n; k++)
		for (int j = 0; j < k; j++)
			if (strcmp(runs[j], runs[k]) == 0) {
				fprintf(stderr, "avanim: compare: run %s is "
				    "named twice\n", runs[k]);
				return cmd_usage(&cmd_compare_entry, NULL);
			}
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
