/* screen-eval.c: the Evaluate screen: a run measured on a set per digit
 * and per dimension, with the always-neutral reference, and a second run
 * beside it. */
#include "config.h"

#include <curses.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "eval.h"
#include "colour.h"
#include "draw.h"
#include "featureset.h"
#include "keys.h"
#include "metrics.h"
#include "store-run.h"
#include "store-set.h"
#include "workbench.h"

enum {
	ACT_FOCUS_NEXT = TUI_ACT_OWN,
	ACT_FOCUS_PREV,
	ACT_VALUE_NEXT,
	ACT_VALUE_PREV,
	ACT_STORE
};

static const struct tui_key eval_keys[] = {
	{ { 'j', KEY_DOWN }, ACT_FOCUS_NEXT, "the next choice: run, set, "
	    "second run" },
	{ { 'k', KEY_UP }, ACT_FOCUS_PREV, "the previous choice" },
	{ { 'l', KEY_RIGHT, ' ' }, ACT_VALUE_NEXT, "the next run or set" },
	{ { 'h', KEY_LEFT }, ACT_VALUE_PREV, "the previous run or set" },
	{ { 's' }, ACT_STORE, "store the evaluation (as avanim eval does)" },
	{ { 0 }, 0, NULL }
};

enum { CH_RUN, CH_SET, CH_OTHER, CH_COUNT };

/* The per-dimension columns of the table: where they start, how wide
 * each is (value and bar). */
#define EVAL_X0 15
#define EVAL_DIM_W 16

static struct {
	char **runs;		/* runs with weights */
	int nruns;
	char **trained_on;	/* each run's training set, or NULL */
	char **validated_on;	/* and its validation set */
	char **sets;		/* sets with a visual track and utterances */
	int nsets;
	char **all_sets;	/* every set, and the set each was split */
	char **parents;		/* from (or NULL), for what a run saw */
	int nall;
	int pick[CH_COUNT];	/* CH_OTHER == nruns: none */
	int focus;
	struct featureset fs;	/* the chosen set, loaded */
	int fs_loaded;
	struct metrics_result res[2];
	int have[2];
	int stale;		/* recompute before drawing */
} e;

static void
free_names(char **v, int n)
{
	for (int k = 0; k < n; k++)
		free(v[k]);
	free(v);
}

static void
free_results(void)
{
	for (int k = 0; k < 2; k++)
		if (e.have[k])
			metrics_result_free(&e.res[k]);
	e.have[0] = e.have[1] = 0;
}

static int
find_name(char **v, int n, const char *name)
{
	for (int k = 0; k < n; k++)
		if (strcmp(v[k], name) == 0)
			return k;
	return -1;
}

static int
load_lists(struct tui *t)
{
	struct averr err;
	struct run_info *runs;
	struct set_summary *sets;
	size_t nr, ns;

	if (store_run_list(t->st, &runs, &nr, &err) != 0)
		goto fail;
	if (store_set_list(t->st, &sets, &ns, &err) != 0) {
		store_run_list_free(runs, nr);
		goto fail;
	}
	free_names(e.runs, e.nruns);
	free_names(e.trained_on, e.nruns);
	free_names(e.validated_on, e.nruns);
	free_names(e.sets, e.nsets);
	e.runs = calloc(nr + 1, sizeof *e.runs);
	e.trained_on = calloc(nr + 1, sizeof *e.trained_on);
	e.validated_on = calloc(nr + 1, sizeof *e.validated_on);
	e.sets = calloc(ns + 1, sizeof *e.sets);
	e.nruns = e.nsets = 0;
	for (size_t k = 0; e.runs != NULL && e.trained_on != NULL &&
	    e.validated_on != NULL && k < nr; k++)
		if (runs[k].has_weights) {
			e.trained_on[e.nruns] = runs[k].train_set ?
			    strdup(runs[k].train_set) : NULL;
			e.validated_on[e.nruns] = runs[k].valid_set ?
			    strdup(runs[k].valid_set) : NULL;
			e.runs[e.nruns++] = strdup(runs[k].name);
		}
	for (size_t k = 0; e.sets != NULL && k < ns; k++)
		if (sets[k].visual_dims > 0 && sets[k].utterances > 0)
			e.sets[e.nsets++] = strdup(sets[k].name);
	free_names(e.all_sets, e.nall);
	free_names(e.parents, e.nall);
	e.all_sets = calloc(ns + 1, sizeof *e.all_sets);
	e.parents = calloc(ns + 1, sizeof *e.parents);
	e.nall = 0;
	for (size_t k = 0; e.all_sets != NULL && e.parents != NULL && k < ns;
	    k++, e.nall++) {
		e.all_sets[k] = strdup(sets[k].name);
		e.parents[k] = sets[k].parent ? strdup(sets[k].parent) : NULL;
	}
	store_run_list_free(runs, nr);
	store_set_summaries_free(sets, ns);
	return 0;
fail:
	tui_error(t, "%s", err.msg);
	return -1;
}

/* Whether set a is b or was split, at some remove, from b. */
static int
within(const char *a, const char *b)
{
	for (int hops = 0; a != NULL && hops <= e.nall; hops++) {
		int k;

		if (strcmp(a, b) == 0)
			return 1;
		k = find_name(e.all_sets, e.nall, a);
		a = k >= 0 ? e.parents[k] : NULL;
	}
	return 0;
}

/* Whether run k saw frames of set (trained or stopped early on it, on a
 * set it was split from or on one split from it). */
static int
seen_by(int k, const char *set)
{
	const char *used[2];

	if (k >= e.nruns)
		return 0;
	used[0] = e.trained_on[k];
	used[1] = e.validated_on[k];
	for (int u = 0; u < 2; u++)
		if (used[u] != NULL && (within(set, used[u]) ||
		    within(used[u], set)))
			return 1;
	return 0;
}

/* How much of a name two share up to its last '/': "hs/" of "hs/valid"
 * and "hs/test". */
static int
same_prefix(const char *a, const char *b)
{
	const char *sa = strrchr(a, '/'), *sb = strrchr(b, '/');

	return sa != NULL && sb != NULL && sa - a == sb - b &&
	    strncmp(a, b, (size_t)(sa - a)) == 0;
}

/* The set to measure the chosen run on: the selection when the run did
 * not see it; else a set it did not see, the test set of its split
 * first; else (none) its validation set, with the set chooser focused
 * and the user asked to choose. */
static void
pick_unseen_set(struct tui *t)
{
	int run = e.pick[CH_RUN], best = -1, score = -1, k;
	const char *valid;

	if (e.nruns == 0 || e.nsets == 0)
		return;
	if ((k = find_name(e.sets, e.nsets, t->sel.set)) >= 0 &&
	    !seen_by(run, t->sel.set)) {
		e.pick[CH_SET] = k;
		return;
	}
	valid = e.validated_on[run] != NULL ? e.validated_on[run] : "";
	for (k = 0; k < e.nsets; k++) {
		int sc;

		if (seen_by(run, e.sets[k]))
			continue;
		sc = 2 * same_prefix(e.sets[k], valid) +
		    (strstr(e.sets[k], "test") != NULL);
		if (sc > score)
			best = k, score = sc;
	}
	if (best >= 0) {
		e.pick[CH_SET] = best;
		return;
	}
	e.pick[CH_SET] = (k = find_name(e.sets, e.nsets, valid)) >= 0 ? k : 0;
	e.focus = CH_SET;
	tui_ask(t, "%s saw every set with a visual track: choose one (h/l)",
	    e.runs[run]);
}

static void
eval_enter(struct tui *t)
{
	int k;

	if (load_lists(t) != 0)
		return;
	e.pick[CH_RUN] = e.nruns > 0 ? e.nruns - 1 : 0;
	e.pick[CH_SET] = 0;
	e.pick[CH_OTHER] = e.nruns;
	if ((k = find_name(e.runs, e.nruns, t->sel.run)) >= 0)
		e.pick[CH_RUN] = k;
	pick_unseen_set(t);
	if (e.fs_loaded)
		featureset_free(&e.fs);
	e.fs_loaded = 0;
	e.stale = 1;
}

static void
eval_leave(struct tui *t)
{
	(void)t;
	free_results();
	free_names(e.runs, e.nruns);
	free_names(e.trained_on, e.nruns);
	free_names(e.validated_on, e.nruns);
	free_names(e.sets, e.nsets);
	free_names(e.all_sets, e.nall);
	free_names(e.parents, e.nall);
	e.runs = e.sets = e.trained_on = e.validated_on = NULL;
	e.all_sets = e.parents = NULL;
	e.nall = 0;
	e.nruns = e.nsets = 0;
	if (e.fs_loaded)
		featureset_free(&e.fs);
	e.fs_loaded = 0;
}

static void
compute(struct tui *t)
{
	struct averr err;
	const char *names[2];

	e.stale = 0;
	free_results();
	if (e.nruns == 0 || e.nsets == 0)
		return;
	if (!e.fs_loaded || strcmp(e.fs.name, e.sets[e.pick[CH_SET]]) != 0) {
		if (e.fs_loaded)
			featureset_free(&e.fs);
		featureset_init(&e.fs);
		e.fs_loaded = 0;
		if (store_set_get(t->st, e.sets[e.pick[CH_SET]], &e.fs,
		    &err) != 0) {
			featureset_free(&e.fs);
			tui_error(t, "%s", err.msg);
			return;
		}
		e.fs_loaded = 1;
	}
	names[0] = e.runs[e.pick[CH_RUN]];
	names[1] = e.pick[CH_OTHER] < e.nruns ? e.runs[e.pick[CH_OTHER]] : NULL;
	for (int k = 0; k < 2; k++) {
		if (names[k] == NULL)
			continue;
		if (eval_run_on_set(t->st, names[k], &e.fs, &e.res[k],
		    &err) != 0) {
			tui_error(t, "%s", err.msg);
			continue;
		}
		e.have[k] = 1;
	}
}

/* The largest RMSE the table shows in slot d, for the bars' scale. */
static double
scale_of(int d)
{
	double full = 1e-9;

	for (int k = 0; k < 2; k++) {
		const struct metrics_result *r = &e.res[k];

		if (!e.have[k])
			continue;
		for (int i = 0; i < r->ndigits; i++)
			full = fmax(full, fmax(r->digits[i].rmse[d],
			    r->digits[i].neutral_rmse[d]));
		full = fmax(full, fmax(r->overall.rmse[d],
		    r->overall.neutral_rmse[d]));
	}
	return full;
}

/* A bar of w cells for value with a mark at the neutral value. */
static void
bar_with_mark(int y, int x, int w, double value, double neutral,
    double full, enum colour_role role)
{
	int m = (int)lround(neutral / full * w);

	draw_bar(y, x, w, value / full, role);
	if (isfinite(neutral) && m >= 0 && m < w && value < neutral)
		draw_text(y, x + m, 1, COLOR_DIM, "\u2502");
}

/* How an error shows: worse than neutral is bad; the best of a row is
 * good only when it beats neutral. */
static enum colour_role
value_role(double v, double neutral, int best)
{
	if (isfinite(neutral) && v > neutral)
		return COLOR_BAD;
	if (best && (!isfinite(neutral) || v < neutral))
		return COLOR_GOOD;
	return COLOR_NORMAL;
}

static void
draw_one(int y, int cols, const struct metrics_row *row, const char *name,
    int neutral_row)
{
	static const enum colour_role roles[VIS_DIMS] = {
		COLOR_TRACK_W, COLOR_TRACK_H1, COLOR_TRACK_H2
	};
	const double *v = neutral_row ? row->neutral_rmse : row->rmse;
	int x = EVAL_X0;

	draw_text(y, 1, 14, neutral_row ? COLOR_DIM : COLOR_NORMAL, "%-7s%6zu",
	    name, row->frames);
	for (int d = 0; d < VIS_DIMS; d++, x += EVAL_DIM_W) {
		draw_text(y, x, 6, neutral_row ? COLOR_NORMAL :
		    value_role(v[d], row->neutral_rmse[d], 0), "%5.2f", v[d]);
		bar_with_mark(y, x + 6, EVAL_DIM_W - 7, v[d], neutral_row ? NAN :
		    row->neutral_rmse[d], scale_of(d), roles[d]);
	}
	draw_text(y, x, 6, neutral_row ? COLOR_NORMAL : value_role(
	    v[METRIC_ALL], row->neutral_rmse[METRIC_ALL], 0), "%5.2f",
	    v[METRIC_ALL]);
	draw_text(y, x + 5, cols - x - 6, COLOR_NORMAL, " %7.2f",
	    row->neutral_rmse[METRIC_ALL]);
}

static void
draw_two(int y, int cols, const struct metrics_row *a,
    const struct metrics_row *b, const char *name)
{
	double full = scale_of(METRIC_ALL), n = a->neutral_rmse[METRIC_ALL];
	int a_best = b == NULL || a->rmse[METRIC_ALL] < b->rmse[METRIC_ALL];
	enum colour_role ra = value_role(a->rmse[METRIC_ALL], n, a_best);
	enum colour_role rb = b != NULL ? value_role(b->rmse[METRIC_ALL], n,
	    !a_best) : COLOR_NORMAL;

	(void)cols;
	draw_text(y, 1, 14, COLOR_NORMAL, "%-7s%6zu", name, a->frames);
	draw_text(y, 15, 6, ra, "%5.2f", a->rmse[METRIC_ALL]);
	bar_with_mark(y, 21, 20, a->rmse[METRIC_ALL],
	    a->neutral_rmse[METRIC_ALL], full, COLOR_TRACK_W);
	if (b != NULL) {
		draw_text(y, 43, 6, rb, "%5.2f", b->rmse[METRIC_ALL]);
		bar_with_mark(y, 49, 20, b->rmse[METRIC_ALL],
		    b->neutral_rmse[METRIC_ALL], full, COLOR_TRACK_H2);
	}
	draw_text(y, 71, 8, COLOR_DIM, "%7.2f", a->neutral_rmse[METRIC_ALL]);
}

/* Row i of the other result that has the same label, or NULL. */
static const struct metrics_row *
same_label(const struct metrics_result *r, const char *label)
{
	for (int i = 0; i < r->ndigits; i++)
		if (strcmp(r->digits[i].label, label) == 0)
			return &r->digits[i];
	return NULL;
}

static void
eval_draw(struct tui *t, int top, int rows, int cols)
{
	static const char *const what[CH_COUNT] = { "run", "on set",
	    "beside" };
	const char *val[CH_COUNT];
	int y = top, two;
	const struct metrics_result *a = &e.res[0];

	if (e.runs == NULL)
		eval_enter(t);
	if (e.stale)
		compute(t);
	if (e.nruns == 0 || e.nsets == 0) {
		draw_text(y + 1, 1, cols - 2, COLOR_DIM, e.nruns == 0 ?
		    "No trained run yet: train one on the Runs screen (n)." :
		    "No set with a visual track and utterances to measure on.");
		return;
	}
	val[CH_RUN] = e.runs[e.pick[CH_RUN]];
	val[CH_SET] = e.sets[e.pick[CH_SET]];
	val[CH_OTHER] = e.pick[CH_OTHER] < e.nruns ? e.runs[e.pick[CH_OTHER]] :
	    "(none)";
	for (int c = 0, x = 1; c < CH_COUNT; c++) {
		draw_text(y, x, 8, COLOR_HEADING, "%s", what[c]);
		x += (int)strlen(what[c]) + 1;
		draw_text(y, x, 20, c == e.focus ? COLOR_SELECTED : COLOR_NORMAL,
		    "<%s>", val[c]);
		x += 22;
	}
	y++;
	draw_text(y++, 1, cols - 2, seen_by(e.pick[CH_RUN], val[CH_SET]) ?
	    COLOR_BAD : COLOR_DIM, "%s", seen_by(e.pick[CH_RUN],
	    val[CH_SET]) ? "a set the run saw in training: its error is "
	    "not honest" : "a set the run did not see in training");
	if (!e.have[0])
		return;
	two = e.have[1];
	if (two)
		draw_text(y++, 1, cols - 2, COLOR_HEADING, "%-7s%6s %-28.27s"
		    "%-28.27s%s", "DIGIT", "FRAMES", val[CH_RUN], val[CH_OTHER],
		    "NEUTRAL");
	else
		draw_text(y++, 1, cols - 2, COLOR_HEADING, "%-7s%6s %-*s%-*s%-*s"
		    "%5s %7s", "DIGIT", "FRAMES", EVAL_DIM_W, "RMSE w (px)",
		    EVAL_DIM_W, "h1", EVAL_DIM_W, "h2", "ALL", "NEUTRAL");
	for (int i = 0; i < a->ndigits && y < top + rows - 3; i++, y++) {
		if (two)
			draw_two(y, cols, &a->digits[i], same_label(&e.res[1],
			    a->digits[i].label), a->digits[i].label);
		else
			draw_one(y, cols, &a->digits[i], a->digits[i].label, 0);
	}
	if (two) {
		draw_two(y++, cols, &a->overall, &e.res[1].overall, "all");
	} else {
		draw_one(y++, cols, &a->overall, "all", 0);
		draw_one(y++, cols, &a->overall, "neutral", 1);
	}
	draw_text(y, 1, cols - 2, COLOR_DIM, "RMSE over speech frames, pixels; "
	    "\u2502 marks neutral; worse than neutral in red");
}

static int
eval_key(struct tui *t, int action, int ch)
{
	int *p = &e.pick[e.focus];
	int n = e.focus == CH_SET ? e.nsets : e.focus == CH_OTHER ?
	    e.nruns + 1 : e.nruns;

	(void)ch;
	switch (action) {
	case ACT_FOCUS_NEXT:
		e.focus = (e.focus + 1) % CH_COUNT;
		return 1;
	case ACT_FOCUS_PREV:
		e.focus = (e.focus + CH_COUNT - 1) % CH_COUNT;
		return 1;
	case ACT_VALUE_NEXT:
	case ACT_VALUE_PREV:
		if (n > 0)
			*p = (*p + (action == ACT_VALUE_NEXT ? 1 : n - 1)) % n;
		/* The second run is never the first: step over it. */
		if (e.focus == CH_OTHER && *p == e.pick[CH_RUN] && n > 0)
			*p = (*p + (action == ACT_VALUE_NEXT ? 1 : n - 1)) % n;
		if (e.focus == CH_RUN && e.pick[CH_OTHER] == *p)
			e.pick[CH_OTHER] = e.nruns;
		e.stale = 1;
		if (e.nruns > 0)
			snprintf(t->sel.run, sizeof t->sel.run, "%s",
			    e.runs[e.pick[CH_RUN]]);
		if (e.nsets > 0)
			snprintf(t->sel.set, sizeof t->sel.set, "%s",
			    e.sets[e.pick[CH_SET]]);
		return 1;
	case ACT_STORE:
		if (e.have[0]) {
			char *argv[] = { "eval", e.runs[e.pick[CH_RUN]], "--on",
			    e.sets[e.pick[CH_SET]], NULL };

			if (tui_spawn(t, argv) > 0)
				tui_status(t, "storing the evaluation of %s on "
				    "%s", argv[1], argv[3]);
		}
		return 1;
	default:
		return 0;
	}
}

static int
eval_tick(struct tui *t)
{
	static int polls;
	char run[TUI_NAME_MAX], other[TUI_NAME_MAX], set[TUI_NAME_MAX];
	int before = e.nruns, k;

	/* Every two seconds: a run that finished elsewhere becomes a
	 * choice; the choices made stay. */
	if (++polls % 8 != 0)
		return 0;
	snprintf(run, sizeof run, "%s", e.nruns ? e.runs[e.pick[CH_RUN]] : "");
	snprintf(other, sizeof other, "%s", e.pick[CH_OTHER] < e.nruns ?
	    e.runs[e.pick[CH_OTHER]] : "");
	snprintf(set, sizeof set, "%s", e.nsets ? e.sets[e.pick[CH_SET]] : "");
	if (load_lists(t) != 0 || e.nruns == before)
		return 0;
	e.pick[CH_RUN] = (k = find_name(e.runs, e.nruns, run)) >= 0 ? k :
	    e.nruns - 1;
	e.pick[CH_OTHER] = (k = find_name(e.runs, e.nruns, other)) >= 0 ? k :
	    e.nruns;
	e.pick[CH_SET] = (k = find_name(e.sets, e.nsets, set)) >= 0 ? k : 0;
	if (e.pick[CH_OTHER] == e.pick[CH_RUN])
		e.pick[CH_OTHER] = e.nruns;
	e.stale = 1;
	return 1;
}

const struct screen_ops screen_eval_ops = {
	.name = "Evaluate",
	.keys = eval_keys,
	.enter = eval_enter,
	.draw = eval_draw,
	.key = eval_key,
	.tick = eval_tick,
	.leave = eval_leave,
	.hints = "j/k choose  h/l change  s store",
};
