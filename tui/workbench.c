/* workbench.c: the workbench: the one input loop, the header, the tab bar,
 * the status line, the help overlay and the screens' switching. */
#include "config.h"

#include "tui.h"

#include <curses.h>
#include <errno.h>
#include <fcntl.h>
#include <signal.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/wait.h>
#include <unistd.h>

#include "catalog.h"
#include "colour.h"
#include "draw.h"
#include "keys.h"
#include "list.h"
#include "progress.h"
#include "workbench.h"

enum {
	ACT_HELP = TUI_ACT_OWN,
	ACT_QUIT,
	ACT_BACK,
	ACT_NEXT,
	ACT_PREV,
	ACT_SCREEN,
	ACT_REFRESH,
	ACT_ERASE
};

static const struct tui_key global_keys[] = {
	{ { '?', KEY_F(1) }, ACT_HELP, "show or hide the keys of this screen" },
	{ { 'q' }, ACT_QUIT, "go back; quit from the top of a screen" },
	{ { 27 }, ACT_BACK, "go back, close a form or the help" },
	/* (taken by the line being typed; nothing when none is) */
	{ { 21 }, ACT_ERASE, "typing a name, path, filter or form value: "
	    "erase all of it" },
	{ { '\t' }, ACT_NEXT, "the next screen" },
	{ { KEY_BTAB }, ACT_PREV, "the previous screen" },
	{ { '1', '2', '3', '4', '5', '6' }, ACT_SCREEN,
	    "Data, Runs, Evaluate, Preview, Export, Face" },
	{ { '7' }, ACT_SCREEN, "Live" },
	{ { 'r', KEY_F(5) }, ACT_REFRESH, "reread the store and redraw" },
	{ { 0 }, 0, NULL }
};

static const struct screen_ops *const screens[SCREEN_COUNT] = {
	[SCREEN_DATA] = &screen_data_ops,
	[SCREEN_RUNS] = &screen_runs_ops,
	[SCREEN_EVAL] = &screen_eval_ops,
	[SCREEN_PREVIEW] = &screen_preview_ops,
	[SCREEN_EXPORT] = &screen_export_ops,
	[SCREEN_FACE] = &screen_face_ops,
	[SCREEN_LIVE] = &screen_live_ops,
};

/* The last job that failed and its last error line. */
static pid_t failed_pid;
static char failed_line[AVERR_MAX];
/* Whether a screen has asked for that line, to show it whole. */
static int failed_shown;

/* Set by signal handlers, read by the loop. */
static volatile sig_atomic_t got_quit;
static volatile sig_atomic_t got_child;

static void
on_quit(int sig)
{
	(void)sig;
	got_quit = 1;
}

static void
on_child(int sig)
{
	(void)sig;
	got_child = 1;
}

static void set_status(struct tui *, int, double, const char *, va_list)
    __attribute__((format(printf, 4, 0)));

static void
set_status(struct tui *t, int bad, double secs, const char *fmt, va_list ap)
{
	vsnprintf(t->status, sizeof t->status, fmt, ap);
	t->status_bad = bad;
	t->status_job = 0;
	t->status_until = secs > 0 ? progress_now() + secs : 0;
}

void
tui_status(struct tui *t, const char *fmt, ...)
{
	va_list ap;

	va_start(ap, fmt);
	set_status(t, 0, 4, fmt, ap);
	va_end(ap);
}

void
tui_error(struct tui *t, const char *fmt, ...)
{
	va_list ap;

	va_start(ap, fmt);
	set_status(t, 1, 0, fmt, ap);
	va_end(ap);
	beep();
}

void
tui_ask(struct tui *t, const char *fmt, ...)
{
	va_list ap;

	va_start(ap, fmt);
	set_status(t, 1, 0, fmt, ap);
	va_end(ap);
}

void
tui_edit_begin(struct tui *t, const char *prompt, char *buf, size_t n)
{
	t->edit = buf;
	t->edit_size = n;
	t->edit_prompt = prompt;
	curs_set(1);
}

void
tui_switch(struct tui *t, int k)
{
	if (k < 0 || k >= SCREEN_COUNT || k == t->cur)
		return;
	if (screens[t->cur]->leave != NULL)
		screens[t->cur]->leave(t);
	t->cur = k;
	t->status[0] = '\0';
	if (screens[k]->enter != NULL)
		screens[k]->enter(t);
}

int
tui_list_filter_key(struct tui *t, struct tui_list *l, int action,
    int ch, list_name_fn name, void *ctx)
{
	if (ch == 27 && l->filter[0] != '\0') {
		l->filter[0] = '\0';
		list_update(l, l->n, name, ctx);
		return 1;
	}
	if (action != TUI_ACT_FILTER)
		return 0;
	if (t->edit == NULL && ch == '/')
		tui_edit_begin(t, "filter: ", l->filter, sizeof l->filter);
	list_update(l, l->n, name, ctx);
	return 1;
}

static void
draw_header(struct tui *t)
{
	int w = COLS;
	const struct store_counts *c = &t->counts;
	const char *path = t->db_path, *slash = strrchr(path, '/');
	char counts[200];

	snprintf(counts, sizeof counts, "%d set%s  %d face%s  %d run%s  "
	    "%d eval%s  %d export%s", c->sets, c->sets == 1 ? "" : "s",
	    c->faces, c->faces == 1 ? "" : "s", c->runs, c->runs == 1 ? "" :
	    "s", c->evals, c->evals == 1 ? "" : "s", c->exports,
	    c->exports == 1 ? "" : "s");
	/* The store's name alone when its path leaves no room. */
	if (slash != NULL && (int)(strlen(path) + strlen(counts)) + 12 > w)
		path = slash + 1;
	draw_fill(0, 0, w, COLOR_TITLE);
	draw_text(0, 1, w - 2, COLOR_TITLE, "avanim  %s  %s", path, counts);
}

/* The column where tab k starts, and its width. */
static int
tab_pos(int k, int *width)
{
	int x = 0;

	for (int i = 0; i < k; i++)
		x += (int)strlen(screens[i]->name) + 5;
	*width = (int)strlen(screens[k]->name) + 4;
	return x;
}

static void
draw_tabs(struct tui *t)
{
	draw_fill(1, 0, COLS, COLOR_TAB);
	for (int k = 0; k < SCREEN_COUNT; k++) {
		int w, x = tab_pos(k, &w);

		draw_text(1, x, w, k == t->cur ? COLOR_TAB_ACTIVE : COLOR_TAB,
		    " %d %s ", k + 1, screens[k]->name);
	}
}

/* The current screen's hints for what it shows now, into buf: its own
 * hints end with how to go back, the list's with help and quit. */
static const char *
screen_hints(struct tui *t, char *buf, size_t n)
{
	const struct screen_ops *s = screens[t->cur];
	const char *h = s->hints_now != NULL ? s->hints_now(t) : NULL;

	if (h != NULL)
		snprintf(buf, n, "%s  ? help", h);
	else
		snprintf(buf, n, "%s  ? help  q quit", s->hints != NULL ?
		    s->hints : "");
	return buf;
}

static void
draw_status(struct tui *t)
{
	int y = LINES - 1;
	char hints[256];

	draw_fill(y, 0, COLS, COLOR_STATUS);
	if (t->edit != NULL) {
		draw_text(y, 0, COLS - 1, COLOR_STATUS, "%s%s", t->edit_prompt,
		    t->edit);
		move(y, (int)(strlen(t->edit_prompt) + strlen(t->edit)));
		return;
	}
	if (t->status[0] != '\0' && t->status_job && !failed_shown &&
	    draw_wrap_rows(COLS, t->status) > 1) {
		/* a job's line no screen shows whole: the row above too, so
		 * that its end (why it stopped) is read, not cut */
		draw_fill(y - 1, 0, COLS, COLOR_STATUS);
		draw_wrap(y - 1, 0, COLS, 2, t->status_bad ? COLOR_BAD :
		    COLOR_STATUS, t->status);
	} else if (t->status[0] != '\0')
		draw_text(y, 0, COLS, t->status_bad ? COLOR_BAD : COLOR_STATUS,
		    "%s", t->status);
	else
		draw_text(y, 0, COLS, COLOR_STATUS, "%s", screen_hints(t, hints,
		    sizeof hints));
}

static int help_shown;
static int help_top;		/* the first help line shown */

/* The columns of the help overlay: keys at HELP_KEYS_X, their help
 * wrapped from HELP_TEXT_X to the overlay's right edge less 2. */
#define HELP_LEFT 4
#define HELP_KEYS_X 8
#define HELP_TEXT_X 28

static void
draw_help(struct tui *t)
{
	const struct tui_key *tables[2] = { screens[t->cur]->keys, global_keys };
	const char *titles[2] = { screens[t->cur]->name, "Everywhere" };
	int n = 0, w = COLS - 2 * HELP_LEFT, top = 3, h = LINES - 5, line = 0;
	int tw = HELP_LEFT + w - 2 - HELP_TEXT_X, y;
	char names[128], text[512];

	for (int k = 0; k < 2; k++) {
		n++;
		for (const struct tui_key *r = tables[k]; r->help; r++)
			n += draw_wrap_rows(tw, r->help);
	}
	if (help_top > n - (h - 1))
		help_top = n - (h - 1);
	if (help_top < 0)
		help_top = 0;
	/* The overlay's rows are its own: what the screen had beside it
	 * would show as cut pieces of words. */
	for (int r = 0; r < h; r++) {
		draw_fill(top + r, 0, COLS, COLOR_NORMAL);
		draw_fill(top + r, HELP_LEFT, w, COLOR_STATUS);
	}
	/* and the row under it, above the status line, is blank: no part
	 * of a picture or a table shows between the two */
	draw_fill(top + h, 0, COLS, COLOR_NORMAL);
	draw_text(top, HELP_LEFT + 2, w - 4, COLOR_STATUS, "Keys of the %s "
	    "screen (%sany other key closes)", screens[t->cur]->name,
	    n > h - 1 ? "j, k scroll, " : "");
	y = top + 1;
	/* Line by line: a title, then each key's help wrapped, its keys on
	 * the first of its lines. */
	for (int k = 0; k < 2; k++) {
		if (line++ >= help_top && y < top + h)
			draw_text(y++, HELP_LEFT + 2, w - 4, COLOR_STATUS, "%s:",
			    titles[k]);
		for (const struct tui_key *r = tables[k]; r->help; r++)
			for (int i = 0; draw_wrap_line(tw, r->help, i, text,
			    sizeof text); i++) {
				if (line++ < help_top || y >= top + h)
					continue;
				if (i == 0)
					draw_text(y, HELP_KEYS_X, HELP_TEXT_X -
					    HELP_KEYS_X - 2, COLOR_STATUS, "%s",
					    tui_key_names(r, names,
					    sizeof names));
				draw_text(y++, HELP_TEXT_X, tw, COLOR_STATUS,
				    "%s", text);
			}
	}
}

/* Keys while the help shows: scroll it, or close it. */
static void
help_key(int ch)
{
	switch (ch) {
	case 'j':
	case KEY_DOWN:
		help_top++;
		break;
	case 'k':
	case KEY_UP:
		help_top--;
		break;
	case KEY_NPAGE:
		help_top += LINES / 2;
		break;
	case KEY_PPAGE:
		help_top -= LINES / 2;
		break;
	default:
		help_shown = 0;
		break;
	}
}

static void
draw_all(struct tui *t)
{
	erase();
	curs_set(t->edit != NULL);
	if (COLS < TUI_MIN_COLS || LINES < TUI_MIN_ROWS) {
		draw_text(LINES / 2 - 1, 0, COLS, COLOR_BAD, "The terminal is "
		    "%dx%d.", COLS, LINES);
		draw_text(LINES / 2, 0, COLS, COLOR_NORMAL, "avanim needs at "
		    "least %dx%d:", TUI_MIN_COLS, TUI_MIN_ROWS);
		draw_text(LINES / 2 + 1, 0, COLS, COLOR_NORMAL, "make it "
		    "larger, or q to quit.");
		refresh();
		return;
	}
	draw_header(t);
	draw_tabs(t);
	screens[t->cur]->draw(t, t->body_top, t->rows, t->cols);
	if (help_shown)
		draw_help(t);
	draw_status(t);
	refresh();
}

static void
layout(struct tui *t)
{
	t->body_top = 2;
	t->rows = LINES - 3;
	t->cols = COLS;
}

static void
poll_store(struct tui *t)
{
	struct averr err;
	struct store_counts c;
	int64_t mark = 0;

	if (app_store_mark(t->st, &mark, &err) != 0 ||
	    mark != t->store_mark)
		t->quiet_polls = 0;
	else if (t->quiet_polls <= TUI_QUIET_POLLS)
		t->quiet_polls++;
	t->store_mark = mark;
	if (t->quiet_polls <= TUI_QUIET_POLLS &&
	    app_store_counts(t->st, &c, &err) == 0)
		t->counts = c;
	if (screens[t->cur]->tick != NULL && (screens[t->cur]->tick_always ||
	    t->quiet_polls <= TUI_QUIET_POLLS) && screens[t->cur]->tick(t))
		t->redraw = 1;
}

/* Keys typed into the status line (a filter); 1 when it took the key. */
static int
edit_key(struct tui *t, int ch)
{
	size_t n;

	if (t->edit == NULL)
		return 0;
	n = strlen(t->edit);
	if (ch == 27) {
		t->edit[0] = '\0';
		t->edit = NULL;
	} else if (ch == '\n' || ch == '\r' || ch == KEY_ENTER) {
		t->edit = NULL;
	} else if (ch == KEY_BACKSPACE || ch == 127 || ch == 8) {
		if (n > 0)
			t->edit[n - 1] = '\0';
	} else if (ch == 21) {
		t->edit[0] = '\0';	/* Ctrl-U, as in a shell */
	} else if (ch >= 32 && ch < 127 && n + 1 < t->edit_size) {
		t->edit[n] = (char)ch;
		t->edit[n + 1] = '\0';
	} else {
		return 1;
	}
	/* The screen sees the change as an action of its own. */
	screens[t->cur]->key(t, TUI_ACT_FILTER, 0);
	return 1;
}

static void
mouse_key(struct tui *t)
{
	MEVENT ev;

	if (getmouse(&ev) != OK)
		return;
	if (ev.y == 1) {
		for (int k = 0; k < SCREEN_COUNT; k++) {
			int w, x = tab_pos(k, &w);

			if (ev.x >= x && ev.x < x + w)
				tui_switch(t, k);
		}
		return;
	}
	if (ev.y >= t->body_top && ev.y < t->body_top + t->rows) {
		t->click_row = ev.y - t->body_top;
		t->click_col = ev.x;
		screens[t->cur]->key(t, TUI_ACT_CLICK, KEY_MOUSE);
	}
}

static void
handle_key(struct tui *t, int ch)
{
	int small = COLS < TUI_MIN_COLS || LINES < TUI_MIN_ROWS;
	int action;

	if (ch == KEY_RESIZE) {
		layout(t);
		return;
	}
	if (small) {
		if (ch == 'q')
			t->quit = 1;
		return;
	}
	if (help_shown) {
		help_key(ch);
		return;
	}
	if (edit_key(t, ch))
		return;
	if (ch == KEY_MOUSE) {
		mouse_key(t);
		return;
	}
	if (t->status_bad)
		t->status[0] = '\0', t->status_bad = 0;
	action = tui_key_lookup(screens[t->cur]->keys, ch);
	if (screens[t->cur]->key(t, action, ch))
		return;
	switch (tui_key_lookup(global_keys, ch)) {
	case ACT_HELP:
		help_shown = 1;
		help_top = 0;
		break;
	case ACT_QUIT:
		t->quit = 1;
		break;
	case ACT_NEXT:
		tui_switch(t, (t->cur + 1) % SCREEN_COUNT);
		break;
	case ACT_PREV:
		tui_switch(t, (t->cur + SCREEN_COUNT - 1) % SCREEN_COUNT);
		break;
	case ACT_SCREEN:
		tui_switch(t, ch - '1');
		break;
	case ACT_REFRESH:
		if (screens[t->cur]->enter != NULL)
			screens[t->cur]->enter(t);
		layout(t);
		clearok(curscr, TRUE);
		tui_status(t, "reread the store");
		break;
	default:
		break;
	}
}

/* The children tui_spawn started and the pipes of their stderr. */
#define MAX_JOBS 16
static struct {
	pid_t pid;
	int fd;
	char name[32];
} jobs[MAX_JOBS];


pid_t
tui_spawn(struct tui *t, char **argv)
{
	int fds[2], slot = -1, argc = 0;
	pid_t pid;

	for (int k = 0; k < MAX_JOBS; k++)
		if (jobs[k].pid == 0)
			slot = k;
	if (slot < 0) {
		tui_error(t, "too many background jobs");
		return -1;
	}
	if (pipe(fds) != 0) {
		tui_error(t, "cannot start %s: %s", argv[0], strerror(errno));
		return -1;
	}
	while (argv[argc] != NULL)
		argc++;
	pid = fork();
	if (pid < 0) {
		close(fds[0]);
		close(fds[1]);
		tui_error(t, "cannot start %s: %s", argv[0], strerror(errno));
		return -1;
	}
	if (pid == 0) {
		/* The child: its own process group (a Ctrl-C in the
		 * workbench is not for it), default signals, no terminal. */
		struct sigaction sa;
		int null = open("/dev/null", O_RDWR);

		memset(&sa, 0, sizeof sa);
		sa.sa_handler = SIG_DFL;
		sigemptyset(&sa.sa_mask);
		sigaction(SIGTERM, &sa, NULL);
		sigaction(SIGHUP, &sa, NULL);
		sigaction(SIGINT, &sa, NULL);
		sigaction(SIGCHLD, &sa, NULL);
		sigaction(SIGWINCH, &sa, NULL);
		setpgid(0, 0);
		dup2(null, STDIN_FILENO);
		dup2(null, STDOUT_FILENO);
		dup2(fds[1], STDERR_FILENO);
		close(null);
		close(fds[0]);
		close(fds[1]);
		_exit(t->run_cmd(argc, argv));
	}
	close(fds[1]);
	fcntl(fds[0], F_SETFL, O_NONBLOCK);
	jobs[slot].pid = pid;
	jobs[slot].fd = fds[0];
	snprintf(jobs[slot].name, sizeof jobs[slot].name, "%s", argv[0]);
	return pid;
}

const char *
tui_job_failed(pid_t pid)
{
	if (pid == 0 || pid != failed_pid || failed_line[0] == '\0')
		return NULL;
	failed_shown = 1;
	return failed_line;
}

int
tui_job_alive(pid_t pid)
{
	for (int k = 0; k < MAX_JOBS; k++)
		if (jobs[k].pid == pid)
			return 1;
	return 0;
}

/* The last line of what a finished job wrote to its stderr that
 * begins "avanim: " (its error, not the usage lines a usage error
 * prints after it), or its last line when none does. */
static void
job_last_line(int fd, char *out, size_t n)
{
	char buf[4096];
	const char *last;
	ssize_t got;
	size_t len = 0;

	out[0] = '\0';
	while ((got = read(fd, buf + len, sizeof buf - 1 - len)) > 0) {
		len += (size_t)got;
		if (len == sizeof buf - 1) {
			/* Keep the last half. */
			memmove(buf, buf + len / 2, len - len / 2);
			len -= len / 2;
		}
	}
	buf[len] = '\0';
	while (len > 0 && buf[len - 1] == '\n')
		buf[--len] = '\0';
	last = strrchr(buf, '\n') != NULL ? strrchr(buf, '\n') + 1 : buf;
	for (const char *l = buf; l != NULL; ) {
		const char *nl = strchr(l, '\n');

		if (strncmp(l, "avanim: ", 8) == 0)
			last = l;
		l = nl != NULL ? nl + 1 : NULL;
	}
	len = strcspn(last, "\n");
	if (len >= n)
		len = n - 1;
	memcpy(out, last, len);
	out[len] = '\0';
}

static void
reap_children(struct tui *t)
{
	int status;
	pid_t pid;

	while ((pid = waitpid(-1, &status, WNOHANG)) > 0)
		for (int k = 0; k < MAX_JOBS; k++) {
			char line[AVERR_MAX];
			const char *msg;

			if (jobs[k].pid != pid)
				continue;
			job_last_line(jobs[k].fd, line, sizeof line);
			close(jobs[k].fd);
			jobs[k].pid = 0;
			msg = strncmp(line, "avanim: ", 8) == 0 ? line + 8 : line;
			if (!WIFEXITED(status) || WEXITSTATUS(status) != 0) {
				failed_pid = pid;
				snprintf(failed_line, sizeof failed_line, "%s",
				    msg);
				failed_shown = 0;
			}
			if (WIFEXITED(status) && WEXITSTATUS(status) == 0)
				tui_status(t, "%s finished", jobs[k].name);
			else if (line[0] != '\0') {
				tui_error(t, "%s", msg);
				t->status_job = 1;
			}
			else
				tui_error(t, "%s ended with status %d",
				    jobs[k].name, WIFEXITED(status) ?
				    WEXITSTATUS(status) :
				    128 + WTERMSIG(status));
		}
}

/* Forget the jobs (they go on running) and close their pipes. */
static void
drop_jobs(void)
{
	for (int k = 0; k < MAX_JOBS; k++)
		if (jobs[k].pid != 0) {
			close(jobs[k].fd);
			jobs[k].pid = 0;
		}
}

static void
loop(struct tui *t)
{
	double last_poll = 0;

	t->redraw = 1;
	while (!t->quit && !got_quit) {
		int ch;
		double now;

		if (t->redraw) {
			draw_all(t);
			t->redraw = 0;
		}
		timeout(t->wake_ms);
		ch = getch();
		t->wake_ms = TUI_POLL_MS;
		if (got_child) {
			/* a job's end shows at once, its line in the status
			 * line and on its screen */
			got_child = 0;
			reap_children(t);
			t->redraw = 1;
		}
		if (ch != ERR) {
			handle_key(t, ch);
			t->redraw = 1;
		}
		now = progress_now();
		if (t->status_until > 0 && now > t->status_until) {
			t->status[0] = '\0';
			t->status_until = 0;
			t->redraw = 1;
		}
		if (ch == ERR || now - last_poll >= TUI_POLL_MS / 1000.0) {
			poll_store(t);
			last_poll = now;
		}
	}
}

void
tui_draw_now(struct tui *t)
{
	layout(t);
	draw_all(t);
}

int
tui_signalled(void)
{
	return got_quit;
}

int
tui_run(const char *db_path, tui_cmd_fn run_cmd, struct averr *err)
{
	struct tui t;
	struct sigaction sa;
	SCREEN *scr;

	if (!isatty(STDIN_FILENO) || !isatty(STDOUT_FILENO))
		return averr_set(err, "the workbench needs a terminal "
		    "(use the other commands in scripts)");
	memset(&t, 0, sizeof t);
	t.db_path = db_path;
	t.wake_ms = TUI_POLL_MS;
	t.run_cmd = run_cmd;
	if (app_store_open(&t.st, db_path, err) != 0)
		return -1;
	if (app_store_counts(t.st, &t.counts, err) != 0) {
		app_store_close(t.st);
		return -1;
	}
	scr = newterm(NULL, stdout, stdin);
	if (scr == NULL) {
		app_store_close(t.st);
		return averr_set(err, "cannot set up the terminal (TERM=%s)",
		    getenv("TERM") ? getenv("TERM") : "");
	}
	set_term(scr);
	memset(&sa, 0, sizeof sa);
	sa.sa_handler = on_quit;
	sigemptyset(&sa.sa_mask);
	sigaction(SIGTERM, &sa, NULL);
	sigaction(SIGHUP, &sa, NULL);
	sigaction(SIGINT, &sa, NULL);
	sa.sa_handler = on_child;
	sa.sa_flags = SA_NOCLDSTOP | SA_RESTART;
	sigaction(SIGCHLD, &sa, NULL);
	cbreak();
	noecho();
	nonl();
	keypad(stdscr, TRUE);
	set_escdelay(25);
	curs_set(0);
	colour_init();
	mousemask(BUTTON1_CLICKED | BUTTON1_PRESSED, NULL);
	mouseinterval(0);
	t.cur = SCREEN_DATA;
	layout(&t);
	if (screens[t.cur]->enter != NULL)
		screens[t.cur]->enter(&t);
	layout(&t);
	loop(&t);
	for (int k = 0; k < SCREEN_COUNT; k++)
		if (screens[k]->leave != NULL)
			screens[k]->leave(&t);
	endwin();
	delscreen(scr);
	drop_jobs();
	app_store_close(t.st);
	return 0;
}

void
tui_print_keys(FILE *fp)
{
	tui_keys_print(fp, "All", global_keys);
	for (int k = 0; k < SCREEN_COUNT; k++)
		tui_keys_print(fp, screens[k]->name, screens[k]->keys);
}
