/* screen-runs.c: the Runs screen: the runs, live; one run's curves; a
 * form that starts a run in the background; cancelling a run. */
#include "config.h"

#include <curses.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "catalog.h"
#include "colour.h"
#include "draw.h"
#include "jsonread.h"
#include "keys.h"
#include "list.h"
#include "present.h"
#include "run.h"
#include "strlist.h"
#include "train-opts.h"
#include "train.h"
#include "workbench.h"

enum {
	ACT_NEW = TUI_ACT_OWN,
	ACT_CANCEL,
	ACT_LOG,
	ACT_NET_PREV,
	ACT_NET_NEXT,
	ACT_FORM_CHANGE,
	ACT_FORM_START,
	ACT_EVAL,
	ACT_PREVIEW,
	ACT_LIVE
};

static const struct tui_key runs_keys[] = {
	TUI_LIST_KEYS,
	{ { 'n' }, ACT_NEW, "open the form that starts a new run" },
	{ { 'c' }, ACT_CANCEL, "cancel the selected run (asks first)" },
	{ { 'L' }, ACT_LOG, "details: log or linear error axis" },
	{ { 'h', KEY_LEFT }, ACT_NET_PREV, "details: the previous network" },
	{ { 'l', KEY_RIGHT }, ACT_NET_NEXT, "details: the next network" },
	{ { 'e' }, ACT_EVAL, "evaluate the selected run" },
	{ { 'p' }, ACT_PREVIEW, "preview the selected run's prediction" },
	{ { 'v' }, ACT_LIVE, "the selected run live (the Live screen)" },
	{ { KEY_F(2) }, ACT_FORM_CHANGE,
	    "form: Left, Right or Space change a choice or a yes/no; typing "
	    "edits a value, Backspace erases" },
	{ { KEY_F(10) }, ACT_FORM_START,
	    "form: Enter starts the run, Up, Down, Tab, Home, End move, Esc "
	    "closes" },
	{ { 0 }, 0, NULL }
};

/* The new-run form: the sets, the name, then every training option of
 * the table train takes them from (train_optdefs), each with train's
 * default. */
enum { F_TRAIN, F_VALID, F_NAME, F_OPTS };
#define FORM_FIELDS_MAX 64
#define FORM_VALUE_MAX 64

/* The most body rows the list keeps track of for clicks. */
#define RUNS_ROWS_MAX 512

/* One field of the form: a set (a choice), the name (text), or a
 * training option (opt: a choice for the algorithm, yes/no for a flag,
 * text for a value), with its default as train has it. */
struct form_field {
	const struct optdef *opt;	/* NULL for the sets and the name */
	char value[FORM_VALUE_MAX];
	char dflt[FORM_VALUE_MAX];
	char flag[FORM_VALUE_MAX];	/* "--NAME", for the command line */
};

static struct {
	struct run_info *runs;		/* by id */
	size_t nruns;
	int64_t seen;			/* the run change count runs is
					 * as of; -1: not read */
	double *progress;		/* of each running run, 0 .. 1 */
	struct tui_list list;
	int detail;			/* showing one run */
	struct run_info run;		/* the one shown */
	struct train_epoch *curves;
	size_t ncurves;
	int net;			/* the network whose curves show */
	int logscale;
	int confirm;			/* asking whether to cancel */
	/* The run whose details closed on their own (it was deleted
	 * elsewhere), until the next key: a q then is the "back" meant
	 * for the details, not a quit. */
	char closed[TUI_NAME_MAX];
	int select_new;			/* select the last run once there
					 * are this many */
	pid_t job;			/* the training last started here */
	/* The form. */
	int form;
	int field;
	struct strlist sets;		/* sets with a visual track */
	int train_set, valid_set;
	struct form_field fields[FORM_FIELDS_MAX];
	int nfields;
	int form_top;			/* the first field shown */
	int loaded;
	/* The list's row at each body row as last drawn (its index in
	 * list.vis), -1 where there is none: what a click selects. */
	int at[RUNS_ROWS_MAX];
} r;

static const char *
run_name(void *ctx, int i)
{
	(void)ctx;
	return r.runs[i].name;
}

static void
free_runs(void)
{
	if (r.runs != NULL)
		app_runs_free(r.runs, r.nruns);
	r.runs = NULL;
	r.nruns = 0;
	r.seen = -1;
	free(r.progress);
	r.progress = NULL;
}

/* How far running run u is, from each network's last epoch: what its
 * algorithm will really do (the networks, their epochs, the stopping
 * rule). */
static double
run_progress(struct tui *t, const struct run_info *u)
{
	struct train_epoch *last = NULL;
	struct averr err;
	size_t n;
	double p;

	if (app_run_last_epochs(t->st, u->id, &last, &n, &err) != 0)
		return 0;
	p = train_progress(last, n, u->nets, u->max_epochs);
	free(last);
	return p;
}

static void
free_detail(void)
{
	if (r.detail)
		app_run_free(&r.run);
	free(r.curves);
	r.curves = NULL;
	r.ncurves = 0;
	r.detail = 0;
}

#define NSETS ((int)r.sets.n)

/* Bring the runs up to date, rereading the rows that changed alone
 * (app_runs_refresh); 1 when they changed. */
static int
reload(struct tui *t)
{
	struct averr err;
	double *progress;
	int changed;

	if (!r.loaded)
		free_runs();
	if (app_runs_refresh(t->st, &r.runs, &r.nruns, &r.seen, &changed,
	    &err) != 0) {
		tui_error(t, "%s", err.msg);
		return 0;
	}
	r.loaded = 1;
	if (!changed)
		return 0;
	progress = calloc(r.nruns + 1, sizeof *progress);
	free(r.progress);
	r.progress = progress;
	for (size_t k = 0; r.progress != NULL && k < r.nruns; k++)
		if (strcmp(r.runs[k].status, "running") == 0)
			r.progress[k] = run_progress(t, &r.runs[k]);
	list_update(&r.list, (int)r.nruns, run_name, NULL);
	if (r.select_new > 0 && (int)r.nruns >= r.select_new) {
		list_key(&r.list, TUI_ACT_END, 1);
		r.select_new = 0;
	}
	return 1;
}

/* Whether the run of id is no longer in the list as last read. */
static int
run_gone(int64_t id)
{
	for (size_t k = 0; k < r.nruns; k++)
		if (r.runs[k].id == id)
			return 0;
	return 1;
}

static int
reload_detail(struct tui *t)
{
	struct averr err;
	struct run_info info;
	struct train_epoch *c;
	size_t n;

	if (app_run_by_id(t->st, r.run.id, &info, &err) != 0) {
		/* deleted by another process: say so by its name, not as the
		 * store's "no run with id N" */
		if (run_gone(r.run.id))
			tui_error(t, "run %s was deleted: back to the list",
			    r.run.name);
		else
			tui_error(t, "%s", err.msg);
		free_detail();
		return 1;
	}
	if (app_run_curves(t->st, info.id, &c, &n, &err) != 0) {
		tui_error(t, "%s", err.msg);
		app_run_free(&info);
		return 1;
	}
	app_run_free(&r.run);
	free(r.curves);
	r.run = info;
	r.curves = c;
	r.ncurves = n;
	return 1;
}

static void
runs_enter(struct tui *t)
{
	reload(t);
	if (r.detail)
		reload_detail(t);
}

static void
runs_leave(struct tui *t)
{
	(void)t;
	free_detail();
	free_runs();
	strlist_clear(&r.sets);
	list_free(&r.list);
	r.form = 0;
	r.loaded = 0;
	r.closed[0] = '\0';
}

/* The most epochs the run can take: its limit for each network, all
 * networks together (epochs counts those of every network). */
static int
epoch_limit(const struct run_info *u)
{
	return u->max_epochs > 0 ? u->max_epochs * (u->nets > 0 ? u->nets :
	    1) : 0;
}

static enum colour_role
status_role(const char *status)
{
	if (strcmp(status, "done") == 0)
		return COLOR_GOOD;
	if (strcmp(status, "running") == 0)
		return COLOR_BUSY;
	if (strcmp(status, "failed") == 0)
		return COLOR_BAD;
	return COLOR_DIM;
}

static void
fmt_mse(char *buf, size_t n, double v)
{
	if (isnan(v))
		snprintf(buf, n, "-");
	else
		snprintf(buf, n, "%.4g", v);
}

/* The lines row k of the list (an index in list.vis) takes: 2 for a
 * running run with a limit, whose progress shows under it. */
static int
row_lines(int k)
{
	const struct run_info *u = &r.runs[r.list.vis[k]];

	return strcmp(u->status, "running") == 0 && epoch_limit(u) > 0 ? 2 :
	    1;
}

/* Scroll so that the selected row shows in a window of body lines,
 * counting the progress lines of the rows above it. */
static void
scroll_list(int body)
{
	list_scroll(&r.list, body);
	while (r.list.top < r.list.sel) {
		int used = 1;

		for (int k = r.list.top; k < r.list.sel; k++)
			used += row_lines(k);
		if (used <= body)
			break;
		r.list.top++;
	}
}

/* Where the list's columns go in a window cols wide: ALGO, whose
 * words ("w=adam,h1=ridge,h2=adam") are the longest, takes what the
 * others leave (cut with an ellipsis in its own column, whole from 100
 * columns), so that every other column is whole. */
struct run_cols {
	int algo;		/* ALGO's width, from x 25 */
	int x_rest;		/* where HIDDEN begins */
};

/* HIDDEN, BEST VALID, EPOCHS, TIME s and STARTED with the spaces
 * between them: 6 + 10 + 10 + 6 + 11 and 4. */
#define RUN_REST_COLS 47

static void
run_cols(int cols, struct run_cols *c)
{
	int room = cols - 2 - 25 - 1 - RUN_REST_COLS;

	c->algo = room < 4 ? 4 : room > 24 ? 24 : room;
	c->x_rest = 25 + c->algo + 1;
}

static void
draw_list(int top, int rows, int cols)
{
	int y = top, end = top + rows - 1;

	for (int k = 0; k < RUNS_ROWS_MAX; k++)
		r.at[k] = -1;
	struct run_cols c;

	run_cols(cols, &c);
	draw_text(y, 1, 14, COLOR_HEADING, "RUN");
	draw_text(y, 16, 8, COLOR_HEADING, "STATUS");
	draw_text(y, 25, c.algo, COLOR_HEADING, "ALGO");
	draw_text(y, c.x_rest, cols - 1 - c.x_rest, COLOR_HEADING,
	    "%-6s %10s %10s %6s %s", "HIDDEN", "BEST VALID", "EPOCHS",
	    "TIME s", "STARTED UTC");
	y++;
	scroll_list(rows - 2);
	for (int k = r.list.top; k < r.list.nvis && y < end; k++) {
		const struct run_info *u = &r.runs[r.list.vis[k]];
		int sel = k == r.list.sel;
		char mse[24], ep[24];
		enum colour_role role = sel ? COLOR_SELECTED : COLOR_NORMAL;

		fmt_mse(mse, sizeof mse, u->best_valid_mse);
		if (u->max_epochs > 0 && strcmp(u->status, "running") == 0)
			snprintf(ep, sizeof ep, "%d/%d", u->epochs,
			    epoch_limit(u));
		else if (run_only_ridge(u))
			snprintf(ep, sizeof ep, "-");	/* solved at once */
		else
			snprintf(ep, sizeof ep, "%d", u->epochs);
		if (sel)
			draw_fill(y, 0, cols, COLOR_SELECTED);
		draw_text(y, 1, 14, role, "%s", u->name);
		draw_text(y, 16, 8, sel ? role : status_role(u->status), "%s",
		    u->status);
		draw_text(y, 25, c.algo, role, "%s", u->algo);
		/* The start without the year and seconds: "MM-DD HH:MM". */
		draw_text(y, c.x_rest, cols - 1 - c.x_rest, role, "%-6.6s %10s "
		    "%10.10s %6.1f %.11s", u->hidden ? u->hidden : "-", mse,
		    ep, isnan(u->elapsed_s) ? 0.0 : u->elapsed_s,
		    strlen(u->started) > 5 ? u->started + 5 : u->started);
		if (y - top < RUNS_ROWS_MAX)
			r.at[y - top] = k;
		y++;
		if (row_lines(k) == 2 && y < end) {
			draw_text(y, 3, 12, COLOR_DIM, "training");
			draw_bar(y, 16, cols - 30, r.progress != NULL ?
			    r.progress[r.list.vis[k]] : 0, COLOR_BUSY);
			/* A click on the progress selects its run. */
			if (y - top < RUNS_ROWS_MAX)
				r.at[y - top] = k;
			y++;
		}
	}
	if (r.list.nvis == 0)
		draw_text(y, 1, cols - 2, COLOR_DIM, r.list.n == 0 ? "No runs "
		    "yet: n starts one, or 'avanim train' in a shell." :
		    "Nothing matches the filter.");
	if (r.list.filter[0] != '\0')
		draw_text(top + rows - 1, 1, cols - 2, COLOR_DIM, "filter: %s "
		    "(%d of %d)", r.list.filter, r.list.nvis, r.list.n);
}

/* The most rows a run's configuration takes in its details. */
#define CONFIG_ROWS 3

/* One value of a run's configuration as text. */
static size_t
config_value(const struct jsonread *v, char *buf, size_t n)
{
	size_t len = 0;
	int obj;

	switch (v->type) {
	case JSON_STRING:
		return (size_t)snprintf(buf, n, "%s", v->string);
	case JSON_NUMBER:
		return (size_t)snprintf(buf, n, "%.10g", v->number);
	case JSON_TRUE:
	case JSON_FALSE:
		return (size_t)snprintf(buf, n, "%s", v->type == JSON_TRUE ?
		    "yes" : "no");
	case JSON_ARRAY:
	case JSON_OBJECT:
		/* arrays as [a,b], objects (the inputs of each dimension)
		 * as {w: raw; h1: ...} */
		obj = v->type == JSON_OBJECT;
		len = (size_t)snprintf(buf, n, obj ? "{" : "[");
		for (size_t k = 0; k < v->nkids && len < n; k++) {
			if (obj)
				len += (size_t)snprintf(buf + len, n - len,
				    "%s%s: ", k > 0 ? "; " : "", v->kids[k].key);
			else if (k > 0)
				len += (size_t)snprintf(buf + len, n - len, ",");
			if (len < n)
				len += config_value(&v->kids[k], buf + len,
				    n - len);
		}
		if (len < n)
			len += (size_t)snprintf(buf + len, n - len, obj ? "}" :
			    "]");
		return len;
	default:
		return (size_t)snprintf(buf, n, "-");
	}
}

/* A run's configuration as "config: key=value, ..." in buf (size n),
 * which wraps at its spaces: what applies to its algorithm, as show
 * gives it (a ridge run has no epochs, seed or noise). */
static void
config_text(const struct run_info *u, char *buf, size_t n)
{
	struct jsonread v;
	struct averr err;
	char *json = run_config_shown(u);
	size_t len;
	int shown = 0;

	len = (size_t)snprintf(buf, n, "config:");
	if (json == NULL || jsonread_parse(json, "config", &v, &err) != 0) {
		snprintf(buf + len, n - len, " -");
		free(json);
		return;
	}
	free(json);
	for (size_t k = 0; k < v.nkids && len + 1 < n; k++) {
		if (v.kids[k].type == JSON_NULL)
			continue;
		len += (size_t)snprintf(buf + len, n - len, "%s %s=", shown++ ?
		    "," : "", v.kids[k].key);
		if (len < n)
			len += config_value(&v.kids[k], buf + len, n - len);
	}
	jsonread_free(&v);
}

static void
draw_detail(struct tui *t, int top, int rows, int cols)
{
	const struct run_info *u = &r.run;
	int y = top, x, nnets = u->nets > 0 ? u->nets : 1;
	double *tr, *va, lo, hi;
	size_t n = 0;
	char mse[24], conf[1024], best[24], axis[32];
	struct chart_series s[2];
	int ch, cw, first_epoch = 0, last_epoch = 0;
	int ridge = run_only_ridge(u);

	fmt_mse(mse, sizeof mse, u->best_valid_mse);
	draw_text(y, 1, cols - 2, COLOR_HEADING, "%s", u->name);
	draw_text(y++, 2 + (int)strlen(u->name), 10, status_role(u->status),
	    " %s", u->status);
	if (ridge)
		draw_text(y++, 1, cols - 2, COLOR_NORMAL, "%s, %d net%s",
		    u->algo, nnets, nnets == 1 ? "" : "s");
	else
		draw_text(y++, 1, cols - 2, COLOR_NORMAL, "%s, hidden %s, %d "
		    "net%s, seed %lld", u->algo, u->hidden ? u->hidden : "-",
		    nnets, nnets == 1 ? "" : "s", (long long)u->seed);
	draw_text(y++, 1, cols - 2, COLOR_NORMAL, "trained on %s, validated on "
	    "%s", u->train_set ? u->train_set : "-", u->valid_set ?
	    u->valid_set : "-");
	if (u->best_epoch >= 0)
		snprintf(best, sizeof best, "%d", u->best_epoch);
	else
		snprintf(best, sizeof best, "-");
	if (ridge)
		draw_text(y++, 1, cols - 2, COLOR_NORMAL, "solved at once, no "
		    "epochs; %.1f s, valid MSE %s", isnan(u->elapsed_s) ? 0.0 :
		    u->elapsed_s, mse);
	else
		draw_text(y++, 1, cols - 2, COLOR_NORMAL, "%d epochs (at most "
		    "%d a network), %.1f s; best epoch %s, valid MSE %s",
		    u->epochs, u->max_epochs, isnan(u->elapsed_s) ? 0.0 :
		    u->elapsed_s, best, mse);
	draw_text(y++, 1, cols - 2, COLOR_NORMAL, "stopped: %s", u->stop_reason ?
	    u->stop_reason : "-");
	config_text(u, conf, sizeof conf);
	y += draw_wrap(y, 1, cols - 2, CONFIG_ROWS, COLOR_DIM, conf);
	if (strcmp(u->status, "running") == 0 && epoch_limit(u) > 0) {
		double p = train_progress(r.curves, r.ncurves, u->nets,
		    u->max_epochs);

		draw_bar(y, 1, cols - 14, p, COLOR_BUSY);
		draw_text(y, cols - 12, 11, COLOR_BUSY, " %3.0f%%", 100.0 * p);
	}
	y++;
	if (r.net >= nnets)
		r.net = nnets - 1;
	tr = malloc((r.ncurves + 1) * sizeof *tr);
	va = malloc((r.ncurves + 1) * sizeof *va);
	if (tr == NULL || va == NULL) {
		free(tr);
		free(va);
		return;
	}
	for (size_t k = 0; k < r.ncurves; k++)
		if (r.curves[k].net == r.net) {
			tr[n] = r.curves[k].train_mse;
			va[n] = r.curves[k].valid_mse;
			/* The curve is checked every few epochs: the axis
			 * counts epochs, from the first check to the last. */
			if (n == 0)
				first_epoch = r.curves[k].epoch;
			last_epoch = r.curves[k].epoch;
			n++;
		}
	/* The legend follows the heading, however long its numbers; ridge
	 * has no epochs and no axis to choose. */
	snprintf(axis, sizeof axis, ridge ? "" : " by epoch, %s axis",
	    r.logscale ? "log" : "linear");
	x = 1 + snprintf(NULL, 0, "network %d of %d: MSE (px^2)%s; ",
	    r.net + 1, nnets, axis);
	draw_text(y, 1, cols - 2, COLOR_HEADING, "network %d of %d: MSE "
	    "(px^2)%s; ", r.net + 1, nnets, axis);
	draw_text(y, x, cols - x - 1, COLOR_TRAIN, "train");
	draw_text(y++, x + 7, cols - x - 8, COLOR_VALID, "valid");
	s[0] = (struct chart_series){ tr, n, COLOR_TRAIN };
	s[1] = (struct chart_series){ va, n, COLOR_VALID };
	ch = top + rows - y - 1;
	cw = cols - 12;
	if (n == 1 && strcmp(u->status, "running") != 0) {
		/* A network solved at once (ridge) has no curve to draw. */
		char v[24];

		fmt_mse(v, sizeof v, va[0]);
		draw_text(y, 11, cw, COLOR_DIM, "solved in one step (epoch %d): "
		    "train MSE %.4g, valid MSE %s; no curve", first_epoch,
		    tr[0], v);
	} else if (n > 0) {
		draw_chart(y, 11, cw, ch, s, 2, r.logscale, &lo, &hi);
		draw_text(y, 1, 9, COLOR_DIM, "%9.3g", hi);
		draw_text(y + ch - 1, 1, 9, COLOR_DIM, "%9.3g", lo);
		draw_text(y + ch, 11, cw, COLOR_DIM, "%-*d%d", cw - 6 -
		    (int)snprintf(NULL, 0, "%d", last_epoch), first_epoch,
		    last_epoch);
		draw_text(y + ch, 11 + cw - 6, 6, COLOR_DIM, " epoch");
	} else {
		draw_text(y, 11, cw, COLOR_DIM, "no epochs yet");
	}
	free(tr);
	free(va);
}

/* The label of field f. */
static const char *
field_label(int f)
{
	static const char *const own[F_OPTS] = { "training set",
	    "validation set", "name" };

	return f < F_OPTS ? own[f] : r.fields[f].opt->name;
}

/* Whether field f is a choice (Left and Right change it). */
static int
field_is_choice(int f)
{
	return f == F_TRAIN || f == F_VALID || (f >= F_OPTS &&
	    (r.fields[f].opt->arg == NULL ||
	    r.fields[f].opt->key == TRAIN_OPT_ALGO));
}

/* What field f shows. */
static const char *
field_value(int f)
{
	if (f == F_TRAIN)
		return NSETS ? r.sets.v[r.train_set] : "(no set with a visual "
		    "track)";
	if (f == F_VALID)
		return NSETS ? r.sets.v[r.valid_set] : "";
	if (f == F_NAME && r.fields[f].value[0] == '\0')
		return "(run-N)";
	return r.fields[f].value;
}

static void
draw_form(int top, int rows, int cols)
{
	int y = top + 1, shown = rows - 6, f;
	char help[512];

	draw_text(y++, 2, cols - 4, COLOR_HEADING, "New run: trains in the "
	    "background with train's options and defaults");
	y++;
	if (r.field < r.form_top)
		r.form_top = r.field;
	if (r.field >= r.form_top + shown)
		r.form_top = r.field - shown + 1;
	for (f = r.form_top; f < r.nfields && f < r.form_top + shown;
	    f++, y++) {
		int sel = f == r.field, choice = field_is_choice(f);
		const struct form_field *ff = &r.fields[f];

		draw_text(y, 4, 17, COLOR_NORMAL, "%s", field_label(f));
		draw_fill(y, 22, 30, sel ? COLOR_SELECTED : COLOR_DIM);
		draw_text(y, 23, choice ? 26 : 28, sel ? COLOR_SELECTED :
		    COLOR_NORMAL, "%s%s", choice ? "< " : "", field_value(f));
		if (choice)
			draw_text(y, 49, 2, sel ? COLOR_SELECTED :
			    COLOR_NORMAL, " >");
		if (f >= F_OPTS && strcmp(ff->value, ff->dflt) != 0)
			draw_text(y, 53, cols - 54, COLOR_DIM, "default %s",
			    ff->dflt[0] ? ff->dflt : "none");
	}
	if (r.form_top + shown < r.nfields)
		draw_text(y, 4, cols - 6, COLOR_DIM, "(%d more below)",
		    r.nfields - r.form_top - shown);
	if (r.field >= F_OPTS)
		snprintf(help, sizeof help, "--%s%s%s: %s",
		    r.fields[r.field].opt->name, r.fields[r.field].opt->arg ?
		    " " : "", r.fields[r.field].opt->arg ?
		    r.fields[r.field].opt->arg : "", r.fields[r.field].opt->help);
	else
		snprintf(help, sizeof help, "%s", r.field == F_NAME ? "the run's "
		    "name; empty for the next free run-N" : "the sets with a "
		    "visual track");
	draw_wrap(top + rows - 2, 2, cols - 4, 2, COLOR_DIM, help);
}

/* The most rows the reason a training started here failed takes. */
#define FAILED_ROWS_MAX 4

static void
runs_draw(struct tui *t, int top, int rows, int cols)
{
	const char *failed;

	if (!r.loaded)
		reload(t);
	if (r.form) {
		draw_form(top, rows, cols);
	} else if (r.detail) {
		draw_detail(t, top, rows, cols);
	} else if ((failed = tui_job_failed(r.job)) != NULL && rows > 8) {
		/* why the training failed, whole, under the list: the
		 * status line has a row */
		int n = draw_wrap_rows(cols - 2, failed);

		n = n < 1 ? 1 : n > FAILED_ROWS_MAX ? FAILED_ROWS_MAX : n;
		draw_list(top, rows - n, cols);
		draw_wrap(top + rows - n, 1, cols - 2, n, COLOR_BAD, failed);
	} else {
		draw_list(top, rows, cols);
	}
}

/* The form's fields: the sets, the name, and each training option with
 * train's default, from train_opts_default and the options' table. */
static void
form_fields(void)
{
	struct train_opts o;

	train_opts_default(&o);
	memset(r.fields, 0, sizeof r.fields);
	r.nfields = F_OPTS;
	for (const struct optdef *d = train_optdefs; d->name != NULL &&
	    r.nfields < FORM_FIELDS_MAX; d++) {
		struct form_field *ff = &r.fields[r.nfields++];

		ff->opt = d;
		train_opt_text(d->key, &o, ff->dflt, sizeof ff->dflt);
		memcpy(ff->value, ff->dflt, sizeof ff->value);
		snprintf(ff->flag, sizeof ff->flag, "--%s", d->name);
	}
}

static void
open_form(struct tui *t)
{
	struct averr err;
	struct set_summary *s;
	size_t n;
	int rc = 0;

	strlist_clear(&r.sets);
	if (app_sets(t->st, &s, &n, &err) != 0) {
		tui_error(t, "%s", err.msg);
		return;
	}
	for (size_t k = 0; rc == 0 && k < n; k++)
		if (s[k].visual_dims > 0)
			rc = strlist_add(&r.sets, s[k].name);
	app_sets_free(s, n);
	if (rc != 0) {
		strlist_clear(&r.sets);
		tui_error(t, "out of memory");
		return;
	}
	/* Defaults: a set named like ".../train" and ".../validate". */
	r.train_set = 0;
	r.valid_set = 0;
	for (int k = 0; k < NSETS; k++) {
		if (strstr(r.sets.v[k], "train") != NULL)
			r.train_set = k;
		if (strstr(r.sets.v[k], "valid") != NULL)
			r.valid_set = k;
	}
	form_fields();
	r.field = 0;
	r.form_top = 0;
	r.form = 1;
}

/* The command line of the form: train with the sets, the name when
 * given and every option that differs from its default; n is argv's
 * size. */
static void
form_argv(char **argv, int n)
{
	int a = 0;

	argv[a++] = "train";
	argv[a++] = "--train";
	argv[a++] = r.sets.v[r.train_set];
	argv[a++] = "--valid";
	argv[a++] = r.sets.v[r.valid_set];
	if (r.fields[F_NAME].value[0] != '\0') {
		argv[a++] = "--name";
		argv[a++] = r.fields[F_NAME].value;
	}
	for (int f = F_OPTS; f < r.nfields && a + 3 < n; f++) {
		struct form_field *ff = &r.fields[f];

		if (strcmp(ff->value, ff->dflt) == 0)
			continue;
		if (ff->opt->arg == NULL) {
			if (strcmp(ff->value, "yes") == 0)
				argv[a++] = ff->flag;
			continue;
		}
		argv[a++] = ff->flag;
		argv[a++] = ff->value;
	}
	argv[a] = NULL;
}

static void
start_run(struct tui *t)
{
	char *argv[2 * FORM_FIELDS_MAX + 8];
	pid_t pid;

	if (NSETS == 0) {
		tui_error(t, "no set with a visual track to train on");
		return;
	}
	form_argv(argv, (int)(sizeof argv / sizeof argv[0]));
	if ((pid = tui_spawn(t, argv)) > 0) {
		r.job = pid;
		tui_status(t, "training %s in the background",
		    r.sets.v[r.train_set]);
		r.form = 0;
		strlist_clear(&r.sets);
		/* The new run is the last: select it when it shows. */
		r.select_new = (int)r.nruns + 1;
	}
}

/* Change choice field f by dir: a set, the algorithm, a flag. */
static void
form_change(int f, int dir)
{
	struct form_field *ff = &r.fields[f];

	if (f == F_TRAIN && NSETS > 0)
		r.train_set = (r.train_set + dir + NSETS) % NSETS;
	else if (f == F_VALID && NSETS > 0)
		r.valid_set = (r.valid_set + dir + NSETS) % NSETS;
	else if (f >= F_OPTS && ff->opt->arg == NULL)
		snprintf(ff->value, sizeof ff->value, "%s",
		    strcmp(ff->value, "yes") == 0 ? "no" : "yes");
	else if (f >= F_OPTS && ff->opt->key == TRAIN_OPT_ALGO) {
		/* train's default recipe (per dimension), then each
		 * algorithm alone */
		const char *choice[TRAIN_RIDGE + 2];
		int nc = 0, at = 0;

		choice[nc++] = ff->dflt;
		for (int a = 0; a <= TRAIN_RIDGE; a++)
			if (strcmp(train_algo_name((enum train_algo)a),
			    ff->dflt) != 0)
				choice[nc++] = train_algo_name((enum train_algo)a);
		for (int k = 0; k < nc; k++)
			if (strcmp(choice[k], ff->value) == 0)
				at = k;
		snprintf(ff->value, sizeof ff->value, "%s",
		    choice[(at + dir + nc) % nc]);
	}
}

/* Typing into text field f: a printable character or Backspace. */
static void
form_type(int f, int ch)
{
	char *v = r.fields[f].value;
	size_t n = strlen(v);

	if (f < F_NAME || field_is_choice(f))
		return;
	if ((ch == KEY_BACKSPACE || ch == 127 || ch == 8) && n > 0)
		v[n - 1] = '\0';
	else if (ch == 21)
		v[0] = '\0';	/* Ctrl-U: the whole value */
	else if (ch > 32 && ch < 127 && n + 1 < FORM_VALUE_MAX) {
		v[n] = (char)ch;
		v[n + 1] = '\0';
	}
}

static int
form_key(struct tui *t, int ch)
{
	switch (ch) {
	case '?':
	case KEY_F(1):
		return 0;	/* the help */
	case 27:
		r.form = 0;
		strlist_clear(&r.sets);
		return 1;
	case '\n':
	case '\r':
	case KEY_ENTER:
	case KEY_F(10):
		start_run(t);
		return 1;
	case KEY_UP:
	case KEY_BTAB:
		r.field = (r.field + r.nfields - 1) % r.nfields;
		return 1;
	case KEY_DOWN:
	case '\t':
		r.field = (r.field + 1) % r.nfields;
		return 1;
	case KEY_HOME:
		r.field = 0;
		return 1;
	case KEY_END:
		r.field = r.nfields - 1;
		return 1;
	case KEY_LEFT:
		form_change(r.field, -1);
		return 1;
	case KEY_RIGHT:
	case ' ':
	case KEY_F(2):
		form_change(r.field, 1);
		return 1;
	default:
		form_type(r.field, ch);
		return 1;
	}
}

static void
cancel_run(struct tui *t, const struct run_info *u)
{
	struct averr err;

	int rc = run_cancel(t->st, u, &err);

	if (rc < 0)
		tui_error(t, "%s", err.msg);
	else if (rc > 0)
		tui_status(t, "%s: its trainer is gone; marked failed",
		    u->name);
	else
		tui_status(t, "asked %s to stop", u->name);
}

static void
select_run(struct tui *t, const struct run_info *u)
{
	snprintf(t->sel.run, sizeof t->sel.run, "%s", u->name);
	if (u->valid_set != NULL)
		snprintf(t->sel.set, sizeof t->sel.set, "%s", u->valid_set);
}

static int
runs_key(struct tui *t, int action, int ch)
{
	int i = list_selected(&r.list);
	const struct run_info *u = r.detail ? &r.run : i >= 0 ? &r.runs[i] :
	    NULL;

	if (r.closed[0] != '\0') {
		char name[sizeof r.closed];

		snprintf(name, sizeof name, "%s", r.closed);
		r.closed[0] = '\0';
		if (ch == 'q' && !r.detail && !r.form && !r.confirm) {
			tui_status(t, "this is the list: run %s's details "
			    "closed; q again quits", name);
			return 1;
		}
	}
	if (r.confirm) {
		r.confirm = 0;
		t->status[0] = '\0';
		t->status_bad = 0;
		if ((ch == 'y' || ch == 'Y') && u != NULL) {
			/* a run cancelled here has not failed: its line
			 * stays in the status line alone */
			r.job = 0;
			cancel_run(t, u);
		} else
			tui_status(t, "not cancelled");
		return 1;
	}
	if (r.form)
		return form_key(t, ch);
	if (r.detail && (ch == 'q' || ch == 27)) {
		free_detail();
		return 1;
	}
	if (!r.detail && tui_list_filter_key(t, &r.list, action, ch, run_name,
	    NULL))
		return 1;
	switch (action) {
	case ACT_NEW:
		open_form(t);
		return 1;
	case ACT_CANCEL:
		if (u == NULL)
			return 1;
		if (strcmp(u->status, "running") != 0) {
			tui_error(t, "%s is %s, not running", u->name,
			    u->status);
			return 1;
		}
		r.confirm = 1;
		tui_ask(t, "cancel run %s? y cancels it, any other key keeps "
		    "it", u->name);
		return 1;
	case ACT_LOG:
		r.logscale = !r.logscale;
		return 1;
	case ACT_NET_PREV:
	case ACT_NET_NEXT:
		if (r.detail) {
			int nn = r.run.nets > 0 ? r.run.nets : 1;

			r.net = (r.net + (action == ACT_NET_NEXT ? 1 : nn - 1)) %
			    nn;
		}
		return 1;
	case ACT_EVAL:
	case ACT_PREVIEW:
		if (u != NULL) {
			select_run(t, u);
			tui_switch(t, action == ACT_EVAL ? SCREEN_EVAL :
			    SCREEN_PREVIEW);
		}
		return 1;
	case ACT_LIVE:
		if (u != NULL) {
			select_run(t, u);
			tui_switch(t, SCREEN_LIVE);
		}
		return 1;
	case TUI_ACT_OPEN:
		if (!r.detail && u != NULL) {
			struct averr err;
			int64_t id = u->id;

			select_run(t, u);
			if (app_run_by_id(t->st, id, &r.run, &err) != 0) {
				tui_error(t, "%s", err.msg);
				return 1;
			}
			r.detail = 1;
			r.net = 0;
			reload_detail(t);
		}
		return 1;
	case TUI_ACT_CLICK:
		if (!r.detail && t->click_row >= 0 &&
		    t->click_row < RUNS_ROWS_MAX && r.at[t->click_row] >= 0 &&
		    r.at[t->click_row] < r.list.nvis) {
			r.list.sel = r.at[t->click_row];
			select_run(t, &r.runs[r.list.vis[r.list.sel]]);
		}
		return 1;
	default:
		if (r.detail)
			return action != TUI_ACT_NONE;
		if (!list_key(&r.list, action, t->rows - 2))
			return 0;
		if ((i = list_selected(&r.list)) >= 0)
			select_run(t, &r.runs[i]);
		return 1;
	}
}

static int
runs_tick(struct tui *t)
{
	int changed = reload(t);

	if (r.detail) {
		char name[sizeof r.closed];

		snprintf(name, sizeof name, "%s", r.run.name);
		changed |= reload_detail(t);
		if (!r.detail)
			snprintf(r.closed, sizeof r.closed, "%s", name);
	}
	return changed && !r.form;
}

static const char *
runs_hints_now(struct tui *t)
{
	(void)t;
	if (r.form)
		return "Enter start  Up/Down field  Left/Right choice  Esc close";
	if (r.detail && run_only_ridge(&r.run))
		return "h/l network  e evaluate  p preview  q back";
	if (r.detail)
		return "h/l network  L log axis  e evaluate  p preview  q back";
	return NULL;
}

const struct screen_ops screen_runs_ops = {
	.name = "Runs",
	.keys = runs_keys,
	.enter = runs_enter,
	.draw = runs_draw,
	.key = runs_key,
	.tick = runs_tick,
	.leave = runs_leave,
	.hints = "Enter curves  n new run  c cancel  e evaluate  p preview  v live",
	.hints_now = runs_hints_now,
};
