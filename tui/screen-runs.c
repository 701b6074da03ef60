/* screen-runs.c: the Runs screen: the runs, live; one run's curves; a
 * form that starts a run in the background; cancelling a run. */
#include "config.h"

#include <curses.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "colour.h"
#include "draw.h"
#include "keys.h"
#include "list.h"
#include "run.h"
#include "store-run.h"
#include "store-set.h"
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
	ACT_PREVIEW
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
	{ { KEY_F(2) }, ACT_FORM_CHANGE,
	    "form: Left, Right or Space change a choice, digits edit" },
	{ { KEY_F(10) }, ACT_FORM_START,
	    "form: Enter starts the run, Up, Down, Tab move, Esc closes" },
	{ { 0 }, 0, NULL }
};

/* The fields of the new-run form. */
enum { F_TRAIN, F_VALID, F_ALGO, F_HIDDEN, F_EPOCHS, F_SEED, F_COUNT };

/* The most body rows the list keeps track of for clicks. */
#define RUNS_ROWS_MAX 512

static const char *const algos[] = { "lm", "rprop", "adam", "ridge" };
#define NALGOS ((int)(sizeof algos / sizeof algos[0]))

static struct {
	struct run_info *runs;
	size_t nruns;
	struct tui_list list;
	int detail;			/* showing one run */
	struct run_info run;		/* the one shown */
	struct train_epoch *curves;
	size_t ncurves;
	int net;			/* the network whose curves show */
	int logscale;
	int confirm;			/* asking whether to cancel */
	int select_new;			/* select the last run once there
					 * are this many */
	/* The form. */
	int form;
	int field;
	char **sets;			/* sets with a visual track */
	int nsets;
	int train_set, valid_set;
	int algo;
	char num[3][16];		/* hidden, epochs, seed */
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
		store_run_list_free(r.runs, r.nruns);
	r.runs = NULL;
	r.nruns = 0;
}

static void
free_detail(void)
{
	if (r.detail)
		store_run_free(&r.run);
	free(r.curves);
	r.curves = NULL;
	r.ncurves = 0;
	r.detail = 0;
}

static void
free_form_sets(void)
{
	for (int k = 0; k < r.nsets; k++)
		free(r.sets[k]);
	free(r.sets);
	r.sets = NULL;
	r.nsets = 0;
}

static int
reload(struct tui *t)
{
	struct averr err;
	struct run_info *list;
	size_t n;

	if (store_run_list(t->st, &list, &n, &err) != 0) {
		tui_error(t, "%s", err.msg);
		return 0;
	}
	free_runs();
	r.runs = list;
	r.nruns = n;
	list_update(&r.list, (int)n, run_name, NULL);
	if (r.select_new > 0 && (int)n >= r.select_new) {
		list_key(&r.list, TUI_ACT_END, 1);
		r.select_new = 0;
	}
	r.loaded = 1;
	return 1;
}

static int
reload_detail(struct tui *t)
{
	struct averr err;
	struct run_info info;
	struct train_epoch *c;
	size_t n;

	if (store_run_get_id(t->st, r.run.id, &info, &err) != 0) {
		tui_error(t, "%s", err.msg);
		free_detail();
		return 1;
	}
	if (store_run_curves(t->st, info.id, &c, &n, &err) != 0) {
		tui_error(t, "%s", err.msg);
		store_run_free(&info);
		return 1;
	}
	store_run_free(&r.run);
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
	free_form_sets();
	list_free(&r.list);
	r.form = 0;
	r.loaded = 0;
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

static void
draw_list(int top, int rows, int cols)
{
	int y = top, end = top + rows - 1;

	for (int k = 0; k < RUNS_ROWS_MAX; k++)
		r.at[k] = -1;
	draw_text(y++, 1, cols - 2, COLOR_HEADING, "%-14s %-8s %-5s %-6s %10s "
	    "%11s %6s %s", "RUN", "STATUS", "ALGO", "HIDDEN", "BEST VALID",
	    "EPOCHS", "TIME s", "STARTED UTC");
	scroll_list(rows - 2);
	for (int k = r.list.top; k < r.list.nvis && y < end; k++) {
		const struct run_info *u = &r.runs[r.list.vis[k]];
		int sel = k == r.list.sel;
		char mse[24], ep[24];
		enum colour_role role = sel ? COLOR_SELECTED : COLOR_NORMAL;

		fmt_mse(mse, sizeof mse, u->best_valid_mse);
		if (u->max_epochs > 0)
			snprintf(ep, sizeof ep, "%d/%d", u->epochs,
			    epoch_limit(u));
		else
			snprintf(ep, sizeof ep, "%d", u->epochs);
		if (sel)
			draw_fill(y, 0, cols, COLOR_SELECTED);
		draw_text(y, 1, 14, role, "%s", u->name);
		draw_text(y, 16, 8, sel ? role : status_role(u->status), "%s",
		    u->status);
		/* The start without the year: "MM-DD HH:MM:SS". */
		draw_text(y, 25, cols - 26, role, "%-5s %-6s %10s %11s %6.1f %s",
		    u->algo, u->hidden ? u->hidden : "-", mse, ep,
		    isnan(u->elapsed_s) ? 0.0 : u->elapsed_s,
		    strlen(u->started) > 5 ? u->started + 5 : u->started);
		if (y - top < RUNS_ROWS_MAX)
			r.at[y - top] = k;
		y++;
		if (row_lines(k) == 2 && y < end) {
			draw_text(y, 3, 12, COLOR_DIM, "training");
			draw_bar(y, 16, cols - 30, (double)u->epochs /
			    epoch_limit(u), COLOR_BUSY);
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

static void
draw_detail(int top, int rows, int cols)
{
	const struct run_info *u = &r.run;
	int y = top, x, nnets = u->nets > 0 ? u->nets : 1;
	double *tr, *va, lo, hi;
	size_t n = 0;
	char mse[24];
	struct chart_series s[2];
	int ch, cw;

	fmt_mse(mse, sizeof mse, u->best_valid_mse);
	draw_text(y, 1, cols - 2, COLOR_HEADING, "%s", u->name);
	draw_text(y++, 2 + (int)strlen(u->name), 10, status_role(u->status),
	    " %s", u->status);
	draw_text(y++, 1, cols - 2, COLOR_NORMAL, "%s, hidden %s, %d net%s, "
	    "seed %lld", u->algo, u->hidden ? u->hidden : "-", nnets,
	    nnets == 1 ? "" : "s", (long long)u->seed);
	draw_text(y++, 1, cols - 2, COLOR_NORMAL, "trained on %s, validated on "
	    "%s", u->train_set ? u->train_set : "-", u->valid_set ?
	    u->valid_set : "-");
	draw_text(y++, 1, cols - 2, COLOR_NORMAL, "%d epochs (at most %d a "
	    "network), %.1f s; best epoch %d, valid MSE %s", u->epochs,
	    u->max_epochs, isnan(u->elapsed_s) ? 0.0 : u->elapsed_s,
	    u->best_epoch, mse);
	draw_text(y++, 1, cols - 2, COLOR_NORMAL, "stopped: %s", u->stop_reason ?
	    u->stop_reason : "-");
	x = 12 + (u->stop_reason ? (int)strlen(u->stop_reason) : 1);
	draw_text(y - 1, x, cols - x - 1, COLOR_DIM, "config %s", u->config ?
	    u->config : "-");
	if (strcmp(u->status, "running") == 0 && epoch_limit(u) > 0) {
		draw_bar(y, 1, cols - 14, (double)u->epochs / epoch_limit(u),
		    COLOR_BUSY);
		draw_text(y, cols - 12, 11, COLOR_BUSY, " %3.0f%%", 100.0 *
		    u->epochs / epoch_limit(u));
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
			n++;
		}
	/* The legend follows the heading, however long its numbers. */
	x = 1 + snprintf(NULL, 0, "network %d of %d: MSE (px^2) by epoch, %s "
	    "axis; ", r.net + 1, nnets, r.logscale ? "log" : "linear");
	draw_text(y, 1, cols - 2, COLOR_HEADING, "network %d of %d: MSE "
	    "(px^2) by epoch, %s axis; ", r.net + 1, nnets, r.logscale ?
	    "log" : "linear");
	draw_text(y, x, cols - x - 1, COLOR_TRAIN, "train");
	draw_text(y++, x + 7, cols - x - 8, COLOR_VALID, "valid");
	s[0] = (struct chart_series){ tr, n, COLOR_TRAIN };
	s[1] = (struct chart_series){ va, n, COLOR_VALID };
	ch = top + rows - y - 1;
	cw = cols - 12;
	draw_chart(y, 11, cw, ch, s, 2, r.logscale, &lo, &hi);
	if (n > 0) {
		draw_text(y, 1, 9, COLOR_DIM, "%9.3g", hi);
		draw_text(y + ch - 1, 1, 9, COLOR_DIM, "%9.3g", lo);
		draw_text(y + ch, 11, cw, COLOR_DIM, "0%*zu", cw - 1, n - 1);
	} else {
		draw_text(y, 11, cw, COLOR_DIM, "no epochs yet");
	}
	free(tr);
	free(va);
}

static void
draw_form(int top, int rows, int cols)
{
	static const char *const labels[F_COUNT] = {
		"training set", "validation set", "algorithm",
		"hidden units", "epochs", "seed"
	};
	int y = top + 1;

	(void)rows;
	draw_text(y++, 2, cols - 4, COLOR_HEADING, "New run: trains in the "
	    "background; Enter starts it, Esc closes the form");
	y++;
	for (int f = 0; f < F_COUNT; f++, y += 2) {
		const char *v = "";

		switch (f) {
		case F_TRAIN:
			v = r.nsets ? r.sets[r.train_set] : "(no set with a "
			    "visual track)";
			break;
		case F_VALID:
			v = r.nsets ? r.sets[r.valid_set] : "";
			break;
		case F_ALGO:
			v = algos[r.algo];
			break;
		default:
			v = r.num[f - F_HIDDEN];
			break;
		}
		draw_text(y, 4, 18, COLOR_NORMAL, "%s", labels[f]);
		draw_fill(y, 22, 30, f == r.field ? COLOR_SELECTED : COLOR_DIM);
		draw_text(y, 23, 28, f == r.field ? COLOR_SELECTED :
		    COLOR_NORMAL, "%s%s", f <= F_ALGO ? "< " : "", v);
		if (f <= F_ALGO)
			draw_text(y, 49, 2, f == r.field ? COLOR_SELECTED :
			    COLOR_NORMAL, " >");
	}
}

static void
runs_draw(struct tui *t, int top, int rows, int cols)
{
	if (!r.loaded)
		reload(t);
	if (r.form)
		draw_form(top, rows, cols);
	else if (r.detail)
		draw_detail(top, rows, cols);
	else
		draw_list(top, rows, cols);
}

static void
open_form(struct tui *t)
{
	struct averr err;
	struct set_summary *s;
	size_t n;

	free_form_sets();
	if (store_set_list(t->st, &s, &n, &err) != 0) {
		tui_error(t, "%s", err.msg);
		return;
	}
	r.sets = calloc(n + 1, sizeof *r.sets);
	for (size_t k = 0; r.sets != NULL && k < n; k++)
		if (s[k].visual_dims > 0)
			r.sets[r.nsets++] = strdup(s[k].name);
	store_set_summaries_free(s, n);
	/* Defaults: a set named like ".../train" and ".../validate". */
	r.train_set = 0;
	r.valid_set = 0;
	for (int k = 0; k < r.nsets; k++) {
		if (strstr(r.sets[k], "train") != NULL)
			r.train_set = k;
		if (strstr(r.sets[k], "valid") != NULL)
			r.valid_set = k;
	}
	r.algo = 1;	/* rprop, the train command's default */
	snprintf(r.num[0], sizeof r.num[0], "%s", "5");
	snprintf(r.num[1], sizeof r.num[1], "%s", "30");
	snprintf(r.num[2], sizeof r.num[2], "%s", "1");
	r.field = 0;
	r.form = 1;
}

static void
start_run(struct tui *t)
{
	char *argv[16];
	int a = 0;

	if (r.nsets == 0) {
		tui_error(t, "no set with a visual track to train on");
		return;
	}
	for (int k = 0; k < 3; k++)
		if (r.num[k][0] == '\0') {
			tui_error(t, "the form has an empty number");
			return;
		}
	argv[a++] = "train";
	argv[a++] = "--train";
	argv[a++] = r.sets[r.train_set];
	argv[a++] = "--valid";
	argv[a++] = r.sets[r.valid_set];
	argv[a++] = "--algo";
	argv[a++] = (char *)algos[r.algo];
	if (strcmp(algos[r.algo], "ridge") != 0) {
		argv[a++] = "--hidden";
		argv[a++] = r.num[0];
	}
	argv[a++] = "--epochs";
	argv[a++] = r.num[1];
	argv[a++] = "--seed";
	argv[a++] = r.num[2];
	argv[a] = NULL;
	if (tui_spawn(t, argv) > 0) {
		tui_status(t, "training %s in the background",
		    r.sets[r.train_set]);
		r.form = 0;
		free_form_sets();
		/* The new run is the last: select it when it shows. */
		r.select_new = (int)r.nruns + 1;
	}
}

static int
form_key(struct tui *t, int ch)
{
	int dir = 0;

	switch (ch) {
	case '?':
	case KEY_F(1):
		return 0;	/* the help */
	case 27:
	case 'q':
		r.form = 0;
		free_form_sets();
		return 1;
	case '\n':
	case '\r':
	case KEY_ENTER:
	case KEY_F(10):
		start_run(t);
		return 1;
	case KEY_UP:
	case KEY_BTAB:
		r.field = (r.field + F_COUNT - 1) % F_COUNT;
		return 1;
	case KEY_DOWN:
	case '\t':
		r.field = (r.field + 1) % F_COUNT;
		return 1;
	case KEY_LEFT:
		dir = -1;
		break;
	case KEY_RIGHT:
	case ' ':
	case KEY_F(2):
		dir = 1;
		break;
	case KEY_BACKSPACE:
	case 127:
	case 8:
		if (r.field >= F_HIDDEN) {
			char *v = r.num[r.field - F_HIDDEN];
			size_t n = strlen(v);

			if (n > 0)
				v[n - 1] = '\0';
		}
		return 1;
	default:
		if (ch >= '0' && ch <= '9' && r.field >= F_HIDDEN) {
			char *v = r.num[r.field - F_HIDDEN];
			size_t n = strlen(v);

			if (n < 9) {
				v[n] = (char)ch;
				v[n + 1] = '\0';
			}
		}
		return 1;
	}
	if (r.field == F_TRAIN && r.nsets > 0)
		r.train_set = (r.train_set + dir + r.nsets) % r.nsets;
	else if (r.field == F_VALID && r.nsets > 0)
		r.valid_set = (r.valid_set + dir + r.nsets) % r.nsets;
	else if (r.field == F_ALGO)
		r.algo = (r.algo + dir + NALGOS) % NALGOS;
	return 1;
}

static void
cancel_run(struct tui *t, const struct run_info *u)
{
	struct averr err;

	if (run_cancel(u, &err) != 0)
		tui_error(t, "%s", err.msg);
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

	if (r.confirm) {
		r.confirm = 0;
		t->status[0] = '\0';
		t->status_bad = 0;
		if ((ch == 'y' || ch == 'Y') && u != NULL)
			cancel_run(t, u);
		else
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
	case TUI_ACT_OPEN:
		if (!r.detail && u != NULL) {
			struct averr err;
			int64_t id = u->id;

			select_run(t, u);
			if (store_run_get_id(t->st, id, &r.run, &err) != 0) {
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

	if (r.detail)
		changed |= reload_detail(t);
	return changed && !r.form;
}

const struct screen_ops screen_runs_ops = {
	.name = "Runs",
	.keys = runs_keys,
	.enter = runs_enter,
	.draw = runs_draw,
	.key = runs_key,
	.tick = runs_tick,
	.leave = runs_leave,
	.hints = "Enter curves  n new run  c cancel  e evaluate  p preview",
};
