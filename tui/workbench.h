/* workbench.h: what the workbench's screens share: the state, the screen
 * operations, the status line. Only tui/ includes it. */
#ifndef AVANIM_TUI_WORKBENCH_H
#define AVANIM_TUI_WORKBENCH_H

#include <stdarg.h>
#include <sys/types.h>

#include "keys.h"
#include "list.h"
#include "catalog.h"
#include "tui.h"

/* The screens, in tab order (keys 1-7). */
enum {
	SCREEN_DATA,
	SCREEN_RUNS,
	SCREEN_EVAL,
	SCREEN_PREVIEW,
	SCREEN_EXPORT,
	SCREEN_FACE,
	SCREEN_LIVE,
	SCREEN_COUNT
};

/* The smallest terminal the layout is made for. */
#define TUI_MIN_COLS 80
#define TUI_MIN_ROWS 24
/* How often the store is polled while no key comes, in ms. */
#define TUI_POLL_MS 250
/* Screens' ticks go on this many polls after the store last changed, so
 * that a tick that rereads only every few polls still sees the change;
 * after that an idle workbench reads nothing but the change mark. */
#define TUI_QUIET_POLLS 8

#define TUI_NAME_MAX 128

/* Mouse and other inputs reach a screen's key op as these actions. */
enum {
	TUI_ACT_CLICK = 90	/* a click in the body: tui.click_row/col */
};

struct tui;

/*
 * One screen. The workbench draws the header, the tab bar and the status
 * line; the screen owns the rows between them (the body). Every member
 * may be NULL except name, keys and draw.
 */
struct screen_ops {
	const char *name;		/* the tab's title: "Data" */
	const struct tui_key *keys;	/* its key table (help, man page) */
	/* It became the current screen: load what it shows. */
	void (*enter)(struct tui *t);
	/* Paint the body: rows top .. top + rows - 1, cols columns. The
	 * size may differ from one call to the next (a resize): what
	 * depends on it (scrolling, image sizes) is worked out here. */
	void (*draw)(struct tui *t, int top, int rows, int cols);
	/* A key (action from its table, or TUI_ACT_NONE, and the raw code
	 * ch): 1 when it used the key, 0 to let the workbench have it. */
	int (*key)(struct tui *t, int action, int ch);
	/* Called every poll (at most TUI_POLL_MS apart): reread the store
	 * or advance playback; 1 when the body must be redrawn. */
	int (*tick)(struct tui *t);
	/* 1: tick every poll; 0: only while the store changes (and
	 * TUI_QUIET_POLLS polls after), as ticks that reread it need. */
	int tick_always;
	/* Another screen becomes current, or the workbench quits: free
	 * what enter loaded. */
	void (*leave)(struct tui *t);
	/* The short key hints for the status line. */
	const char *hints;
	/* The hints for what the screen shows now (a form, a run's
	 * details), or NULL for hints; may itself be NULL. */
	const char *(*hints_now)(struct tui *t);
};

/* What the screens hand each other: the selection that Evaluate,
 * Preview and Export start from. "" when none. */
struct tui_selection {
	char run[TUI_NAME_MAX];
	char set[TUI_NAME_MAX];
	char face[TUI_NAME_MAX];
};

struct tui {
	struct store *st;		/* open read-mostly; no transaction
					 * is ever held across getch */
	const char *db_path;
	struct store_counts counts;
	int64_t store_mark;		/* store_change_mark at the last poll */
	int quiet_polls;		/* polls since it last moved */
	int cur;			/* the current screen */
	int rows, cols;			/* the body's size */
	int body_top;
	int redraw;			/* the whole screen must be redrawn */
	int quit;
	int wake_ms;			/* the next getch timeout; screens
					 * may lower it (playback) */
	int click_row, click_col;	/* body-relative, for TUI_ACT_CLICK */
	char status[256];
	int status_bad;
	double status_until;		/* monotonic s; 0 = until replaced */
	int status_job;			/* status is a failed job's line: two
					 * rows when it needs them and no
					 * screen shows it whole */
	char *edit;			/* the text being typed in the
					 * status line (a filter), or NULL */
	size_t edit_size;
	const char *edit_prompt;
	struct tui_selection sel;
	tui_cmd_fn run_cmd;		/* runs a subcommand in a child */
};

/* The screens, indexed by SCREEN_*; defined in their files. */
extern const struct screen_ops screen_data_ops;
extern const struct screen_ops screen_runs_ops;
extern const struct screen_ops screen_eval_ops;
extern const struct screen_ops screen_preview_ops;
extern const struct screen_ops screen_export_ops;
extern const struct screen_ops screen_face_ops;
extern const struct screen_ops screen_live_ops;

/* Put a message in the status line for a few seconds. */
void tui_status(struct tui *t, const char *fmt, ...)
    __attribute__((format(printf, 2, 3)));

/* Put an error in the status line (kept until the next message). */
void tui_error(struct tui *t, const char *fmt, ...)
    __attribute__((format(printf, 2, 3)));

/* Ask a question in the status line (kept until the next key). */
void tui_ask(struct tui *t, const char *fmt, ...)
    __attribute__((format(printf, 2, 3)));

/* Start typing into buf (size n) in the status line after prompt: the
 * typed text is kept in buf as it changes; Enter ends, Esc empties it. */
void tui_edit_begin(struct tui *t, const char *prompt, char *buf, size_t n);

/*
 * Run the subcommand argv (NULL-terminated, argv[0] the command) in a
 * child process: fork, no shell, the same code as on the command line.
 * Its output is dropped; when it fails, its last error line appears in
 * the status line. It goes on if the workbench quits. Returns its pid,
 * or -1 with the reason in the status line.
 */
pid_t tui_spawn(struct tui *t, char **argv);

/* Whether the job tui_spawn started as pid is still running. */
int tui_job_alive(pid_t pid);

/* The whole last error line of the job tui_spawn started as pid, once
 * it has failed (the status line shows as much of it as fits in one row
 * once a screen has asked for it here, else in two), without
 * "avanim: "; NULL while it runs, when it succeeded or said nothing, or
 * once another job has failed since. Static, the workbench's. */
const char *tui_job_failed(pid_t pid);

/*
 * The filter keys of a list screen: '/' (action TUI_ACT_FILTER) starts
 * typing the filter in the status line, every change of it (the same
 * action with ch 0) reapplies it, and Esc clears a filter that is set.
 * 1 when the key was one of these.
 */
int tui_list_filter_key(struct tui *t, struct tui_list *l, int action,
    int ch, list_name_fn name, void *ctx);

/* Switch to screen k (SCREEN_*). */
void tui_switch(struct tui *t, int k);

/* Draw the whole screen now, at the terminal's size now: for a screen
 * busy in a loop of its own (a live take), whose keys it reads itself. */
void tui_draw_now(struct tui *t);

/* 1 once a signal (SIGINT, SIGTERM, SIGHUP) has asked the workbench to
 * quit, else 0: for a loop of a screen's own to end on. */
int tui_signalled(void);

#endif
