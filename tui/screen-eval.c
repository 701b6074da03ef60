/* screen-eval.c: the Evaluate screen: a run measured on a set per digit
 * and per dimension, with the always-neutral reference, and a second run
 * beside it. */
#include "config.h"

#include <curses.h>
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "catalog.h"
#include "colour.h"
#include "draw.h"
#include "eval.h"
#include "featureset.h"
#include "keys.h"
#include "metrics.h"
#include "strlist.h"
#include "synceval.h"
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

/* The names the choices offer, read from the store together. */
struct eval_names {
	struct strlist runs;		/* runs with weights */
	struct strlist trained_on;	/* each run's training set, or NULL */
	struct strlist validated_on;	/* and its validation set */
	struct strlist sets;		/* sets with a visual track and
					 * utterances */
	struct strlist all_sets;	/* every set */
	struct strlist parents;		/* the set each was split from, or
					 * NULL: for what a run saw */
};

static struct {
	struct eval_names nm;
	int loaded;		/* nm holds the store's names */
	int pick[CH_COUNT];	/* CH_OTHER == NRUNS: none */
	int focus;
	struct featureset fs;	/* the chosen set, loaded */
	int fs_loaded;
	struct metrics_result res[2];
	int have[2];
	struct sync_eval sync[2];	/* each run's sync score on the set */
	int have_sync[2];
	char sync_why[AVERR_MAX];	/* why there is none for the run */
	struct matrix track[2];	/* the tracks scored, while both are */
	struct sync_diff diff;	/* the first run's sync less the second's */
	int have_diff;
	char why[AVERR_MAX];	/* why the first run has no table */
	int stale;		/* recompute before drawing */
	pid_t job;		/* the eval last started here (s) */
} e;

#define NRUNS ((int)e.nm.runs.n)
#define NSETS ((int)e.nm.sets.n)
#define NALL ((int)e.nm.all_sets.n)
#define RUN(k) (e.nm.runs.v[k])
#define SET(k) (e.nm.sets.v[k])

static void
names_clear(struct eval_names *nm)
{
	strlist_clear(&nm->runs);
	strlist_clear(&nm->trained_on);
	strlist_clear(&nm->validated_on);
	strlist_clear(&nm->sets);
	strlist_clear(&nm->all_sets);
	strlist_clear(&nm->parents);
}

static void
free_results(void)
{
	for (int k = 0; k < 2; k++) {
		if (e.have[k])
			metrics_result_free(&e.res[k]);
		if (e.have_sync[k])
			sync_eval_free(&e.sync[k]);
		matrix_free(&e.track[k]);
	}
	e.have[0] = e.have[1] = 0;
	e.have_sync[0] = e.have_sync[1] = 0;
	e.have_diff = 0;
	e.sync_why[0] = '\0';
}

/* Run k's sync score on the loaded set (as eval --sync gives it), its
 * track kept in e.track[k]; when there is none, sync_why says why for
 * the first run. */
static void
compute_sync(struct tui *t, int k, const char *run)
{
	struct sync_source src = { run, NULL, 0 };
	struct averr err;
	char desc[SYNC_TRACK_MAX];
	const char *name;

	memset(&e.track[k], 0, sizeof e.track[k]);
	if (sync_source_track(t->st, &src, &e.fs, &e.track[k], desc, &name,
	    NULL, 0, &err) == 0 &&
	    sync_eval_track(&e.fs, &e.track[k], desc, 0, &e.sync[k],
	    &err) == 0) {
		e.have_sync[k] = 1;
		return;
	}
	if (k == 0)
		snprintf(e.sync_why, sizeof e.sync_why, "%s", err.msg);
	matrix_free(&e.track[k]);
}

/* With both runs scored: the first told from the second, as compare
 * --sync tells them. */
static void
compute_diff(void)
{
	struct averr err;

	if (e.have_sync[0] && e.have_sync[1])
		e.have_diff = sync_eval_diff(&e.fs, &e.track[0], &e.track[1],
		    &e.diff, &err) == 0;
}

/* Fill the empty nm from the store's runs and sets: 0, or -1 with err
 * set (nm then holds what was added; the caller clears it). */
static int
names_read(struct tui *t, struct eval_names *nm, struct averr *err)
{
	struct run_info *runs;
	struct set_summary *sets;
	size_t nr, ns;
	int rc = 0;

	if (app_runs(t->st, &runs, &nr, err) != 0)
		return -1;
	if (app_sets(t->st, &sets, &ns, err) != 0) {
		app_runs_free(runs, nr);
		return -1;
	}
	for (size_t k = 0; rc == 0 && k < nr; k++)
		if (runs[k].has_weights && (strlist_add(&nm->runs,
		    runs[k].name) != 0 || strlist_add(&nm->trained_on,
		    runs[k].train_set) != 0 || strlist_add(&nm->validated_on,
		    runs[k].valid_set) != 0))
			rc = -1;
	for (size_t k = 0; rc == 0 && k < ns; k++)
		if ((sets[k].visual_dims > 0 && sets[k].utterances > 0 &&
		    strlist_add(&nm->sets, sets[k].name) != 0) ||
		    strlist_add(&nm->all_sets, sets[k].name) != 0 ||
		    strlist_add(&nm->parents, sets[k].parent) != 0)
			rc = -1;
	app_runs_free(runs, nr);
	app_sets_free(sets, ns);
	if (rc != 0)
		averr_set(err, "out of memory");
	return rc;
}

/* Read the names afresh; on an error the names held stay. */
static int
load_lists(struct tui *t)
{
	struct eval_names nm = { STRLIST_INIT, STRLIST_INIT, STRLIST_INIT,
	    STRLIST_INIT, STRLIST_INIT, STRLIST_INIT };
	struct averr err;

	if (names_read(t, &nm, &err) != 0) {
		names_clear(&nm);
		tui_error(t, "%s", err.msg);
		return -1;
	}
	names_clear(&e.nm);
	e.nm = nm;
	e.loaded = 1;
	return 0;
}

/* Whether set a is b or was split, at some remove, from b. */
static int
within(const char *a, const char *b)
{
	for (int hops = 0; a != NULL && hops <= NALL; hops++) {
		int k;

		if (strcmp(a, b) == 0)
			return 1;
		k = strlist_find(&e.nm.all_sets, a);
		a = k >= 0 ? e.nm.parents.v[k] : NULL;
	}
	return 0;
}

/* Whether run k saw frames of set (trained or stopped early on it, on a
 * set it was split from or on one split from it). */
static int
seen_by(int k, const char *set)
{
	const char *used[2];

	if (k >= NRUNS)
		return 0;
	used[0] = e.nm.trained_on.v[k];
	used[1] = e.nm.validated_on.v[k];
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

	if (NRUNS == 0 || NSETS == 0)
		return;
	if ((k = strlist_find(&e.nm.sets, t->sel.set)) >= 0 &&
	    !seen_by(run, t->sel.set)) {
		e.pick[CH_SET] = k;
		return;
	}
	if ((valid = e.nm.validated_on.v[run]) == NULL)
		valid = "";
	for (k = 0; k < NSETS; k++) {
		int sc;

		if (seen_by(run, SET(k)))
			continue;
		sc = 2 * same_prefix(SET(k), valid) +
		    (strstr(SET(k), "test") != NULL);
		if (sc > score)
			best = k, score = sc;
	}
	if (best >= 0) {
		e.pick[CH_SET] = best;
		return;
	}
	e.pick[CH_SET] = (k = strlist_find(&e.nm.sets, valid)) >= 0 ? k : 0;
	e.focus = CH_SET;
	tui_ask(t, "%s saw every set with a visual track: choose one (h/l)",
	    RUN(run));
}

static void
eval_enter(struct tui *t)
{
	int k;

	if (load_lists(t) != 0)
		return;
	e.pick[CH_RUN] = NRUNS > 0 ? NRUNS - 1 : 0;
	e.pick[CH_SET] = 0;
	e.pick[CH_OTHER] = NRUNS;
	if ((k = strlist_find(&e.nm.runs, t->sel.run)) >= 0)
		e.pick[CH_RUN] = k;
	pick_unseen_set(t);
	/* a run without weights (one still in its first network) is no
	 * choice: say so rather than measure another in silence */
	if (k < 0 && t->sel.run[0] != '\0' && NRUNS > 0)
		tui_error(t, "%s has no weights to measure yet: %s instead",
		    t->sel.run, RUN(e.pick[CH_RUN]));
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
	names_clear(&e.nm);
	e.loaded = 0;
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
	e.why[0] = '\0';
	if (NRUNS == 0 || NSETS == 0)
		return;
	if (!e.fs_loaded || strcmp(e.fs.name, SET(e.pick[CH_SET])) != 0) {
		if (e.fs_loaded)
			featureset_free(&e.fs);
		featureset_init(&e.fs);
		e.fs_loaded = 0;
		if (app_set(t->st, SET(e.pick[CH_SET]), &e.fs,
		    &err) != 0) {
			featureset_free(&e.fs);
			tui_error(t, "%s", err.msg);
			snprintf(e.why, sizeof e.why, "%s", err.msg);
			return;
		}
		e.fs_loaded = 1;
	}
	names[0] = RUN(e.pick[CH_RUN]);
	names[1] = e.pick[CH_OTHER] < NRUNS ? RUN(e.pick[CH_OTHER]) : NULL;
	for (int k = 0; k < 2; k++) {
		if (names[k] == NULL)
			continue;
		if (eval_run_on_set(t->st, names[k], &e.fs, &e.res[k],
		    NULL, 0, &err) != 0) {
			tui_error(t, "%s", err.msg);
			if (k == 0)
				snprintf(e.why, sizeof e.why, "%s", err.msg);
			continue;
		}
		e.have[k] = 1;
		compute_sync(t, k, names[k]);
	}
	compute_diff();
}

/* name into out (size n) in room columns at most (2 at least): whole,
 * or cut with an ellipsis, so that the numbers after it stay whole. */
static void
fit_name(const char *name, int room, char *out, size_t n)
{
	int len = (int)strlen(name);

	if (room < 2)
		room = 2;
	if (len <= room)
		snprintf(out, n, "%s", name);
	else
		snprintf(out, n, "%.*s\u2026", room - 1, name);
}

/* The sync lines from y: each run's coherence of h2 with the sound's
 * envelope against its null (its mean and z), and the lag, a line each (two do not fit
 * in 80 columns), at most last - y + 1 of them; the next free line. */
static int
draw_sync(int y, int last, int cols, const char *const *names)
{
	static const char head[] = "sync of h2 with the sound: ";

	if (!e.have_sync[0]) {
		draw_text(y, 1, cols - 2, COLOR_DIM, "sync: %s", e.sync_why);
		return y + 1;
	}
	for (int k = 0; k < 2 && y <= last; k++) {
		const struct sync_score *o = &e.sync[k].r.overall;
		char lag[24] = "-", z[24] = "-", tail[96], name[TUI_NAME_MAX];

		if (!e.have_sync[k])
			continue;
		if (isfinite(o->lag_ms))
			snprintf(lag, sizeof lag, "%+.0f ms", o->lag_ms);
		/* z, not the percentile, which is 100 for any good run */
		if (isfinite(o->z))
			snprintf(z, sizeof z, "%.1f", o->z);
		/* the numbers whole: a long run name is what is cut */
		snprintf(tail, sizeof tail, " %.2f (null %.2f, z %s) lag %s",
		    o->coherence, o->null_mean, z, lag);
		fit_name(names[k], cols - 2 - ((int)sizeof head - 1) -
		    (int)strlen(tail), name, sizeof name);
		draw_text(y++, 1, cols - 2, sync_score_at_null(o) ? COLOR_BAD :
		    COLOR_NORMAL, "%-*s%s%s", (int)sizeof head - 1, k == 0 ?
		    head : "", name, tail);
	}
	return y;
}

/* The line under it with two runs: the first's coherence less the
 * second's and its 95 % interval (the jackknife, as compare --sync). */
static void
draw_diff(int y, int cols, const char *const *names)
{
	const struct sync_diff *d = &e.diff;
	char tail[128], a[TUI_NAME_MAX], b[TUI_NAME_MAX];
	int room, la, lb;

	if (!e.have_diff)
		return;
	if (!isfinite(d->lo))
		snprintf(tail, sizeof tail, ": %+.3f (too few segments for an "
		    "interval)", d->diff);
	else
		snprintf(tail, sizeof tail, ": %+.3f, %+.3f to %+.3f: %s",
		    d->diff, d->lo, d->hi, sync_diff_apart(d) ? "apart" :
		    "not told apart");
	/* the two names share what the words and numbers leave */
	room = cols - 2 - (int)strlen("sync,  less ") - (int)strlen(tail);
	la = (int)strlen(names[0]);
	lb = (int)strlen(names[1]);
	if (la + lb > room) {
		/* the shorter whole when it fits in half, else half each */
		if (lb <= room / 2)
			la = room - lb;
		else if (la <= room - room / 2)
			lb = room - la;
		else
			la = room - room / 2, lb = room / 2;
	}
	fit_name(names[0], la, a, sizeof a);
	fit_name(names[1], lb, b, sizeof b);
	draw_text(y, 1, cols - 2, isfinite(d->lo) ? COLOR_NORMAL : COLOR_DIM,
	    "sync, %s less %s%s", a, b, tail);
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

/* The most rows the reason a stored evaluation failed takes. */
#define FAILED_ROWS_MAX 4

static void
eval_draw(struct tui *t, int top, int rows, int cols)
{
	static const char *const what[CH_COUNT] = { "run", "on set",
	    "beside" };
	const char *val[CH_COUNT];
	const char *failed;
	int y = top, two;
	const struct metrics_result *a = &e.res[0];

	if (!e.loaded)
		eval_enter(t);
	if (e.stale)
		compute(t);
	if ((failed = tui_job_failed(e.job)) != NULL && rows > 12) {
		/* why storing the evaluation failed, whole, at the
		 * bottom: the status line has a row */
		int n = draw_wrap_rows(cols - 2, failed);

		n = n < 1 ? 1 : n > FAILED_ROWS_MAX ? FAILED_ROWS_MAX : n;
		rows -= n;
		draw_wrap(top + rows, 1, cols - 2, n, COLOR_BAD, failed);
	}
	if (NRUNS == 0 || NSETS == 0) {
		draw_text(y + 1, 1, cols - 2, COLOR_DIM, NRUNS == 0 ?
		    "No trained run yet: train one on the Runs screen (n)." :
		    "No set with a visual track and utterances to measure on.");
		return;
	}
	val[CH_RUN] = RUN(e.pick[CH_RUN]);
	val[CH_SET] = SET(e.pick[CH_SET]);
	val[CH_OTHER] = e.pick[CH_OTHER] < NRUNS ? RUN(e.pick[CH_OTHER]) :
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
	if (!e.have[0]) {
		/* the reason whole in the body: the status line has a row
		 * and is replaced by the next message */
		if (e.why[0] != '\0')
			draw_wrap(y + 1, 1, cols - 2, top + rows - y - 1,
			    COLOR_BAD, e.why);
		return;
	}
	two = e.have[1];
	if (two)
		draw_text(y++, 1, cols - 2, COLOR_HEADING, "%-7s%6s %-28.27s"
		    "%-28.27s%s", "DIGIT", "FRAMES", val[CH_RUN], val[CH_OTHER],
		    "NEUTRAL");
	else
		draw_text(y++, 1, cols - 2, COLOR_HEADING, "%-7s%6s %-*s%-*s%-*s"
		    "%5s %7s", "DIGIT", "FRAMES", EVAL_DIM_W, "RMSE w (px)",
		    EVAL_DIM_W, "h1", EVAL_DIM_W, "h2", "ALL", "NEUTRAL");
	/* under the table: all, (neutral,) the legend, sync (and with two
	 * runs the difference) */
	for (int i = 0; i < a->ndigits && y < top + rows - 4 - two; i++, y++) {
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
	draw_text(y++, 1, cols - 2, COLOR_DIM, "RMSE over speech frames, pixels; "
	    "\u2502 marks neutral; worse than neutral in red");
	if (y < top + rows) {
		const char *names[2] = { val[CH_RUN], val[CH_OTHER] };

		y = draw_sync(y, top + rows - 1, cols, names);
		if (two && y < top + rows)
			draw_diff(y, cols, names);
	}
}

static int
eval_key(struct tui *t, int action, int ch)
{
	int *p = &e.pick[e.focus];
	int n = e.focus == CH_SET ? NSETS : e.focus == CH_OTHER ?
	    NRUNS + 1 : NRUNS;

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
			e.pick[CH_OTHER] = NRUNS;
		e.stale = 1;
		if (NRUNS > 0)
			snprintf(t->sel.run, sizeof t->sel.run, "%s",
			    RUN(e.pick[CH_RUN]));
		if (NSETS > 0)
			snprintf(t->sel.set, sizeof t->sel.set, "%s",
			    SET(e.pick[CH_SET]));
		return 1;
	case ACT_STORE:
		if (e.have[0]) {
			char *argv[] = { "eval", RUN(e.pick[CH_RUN]), "--on",
			    SET(e.pick[CH_SET]), NULL };

			pid_t pid = tui_spawn(t, argv);

			if (pid > 0) {
				e.job = pid;
				tui_status(t, "storing the evaluation of %s on "
				    "%s", argv[1], argv[3]);
			}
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
	int before = NRUNS, k;

	/* Every two seconds: a run that finished elsewhere becomes a
	 * choice; the choices made stay. */
	if (++polls % 8 != 0)
		return 0;
	snprintf(run, sizeof run, "%s", NRUNS ? RUN(e.pick[CH_RUN]) : "");
	snprintf(other, sizeof other, "%s", e.pick[CH_OTHER] < NRUNS ?
	    RUN(e.pick[CH_OTHER]) : "");
	snprintf(set, sizeof set, "%s", NSETS ? SET(e.pick[CH_SET]) : "");
	if (load_lists(t) != 0 || NRUNS == before)
		return 0;
	e.pick[CH_RUN] = (k = strlist_find(&e.nm.runs, run)) >= 0 ? k :
	    NRUNS - 1;
	e.pick[CH_OTHER] = (k = strlist_find(&e.nm.runs, other)) >= 0 ? k :
	    NRUNS;
	e.pick[CH_SET] = (k = strlist_find(&e.nm.sets, set)) >= 0 ? k : 0;
	if (e.pick[CH_OTHER] == e.pick[CH_RUN])
		e.pick[CH_OTHER] = NRUNS;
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
