/* cmd.h: the command table of the command-line front end. */
#ifndef AVANIM_CMD_H
#define AVANIM_CMD_H

#include <signal.h>
#include <stdio.h>
#include <sys/types.h>

#include "error.h"
#include "optdef.h"

/* Exit status of every command. */
enum {
	CMD_OK = 0,	/* success */
	CMD_FAIL = 1,	/* bad data or a failed operation */
	CMD_USAGE = 2	/* bad usage */
};

/* What main hands every command. */
struct cmd_ctx {
	const char *db_path;	/* the store, from -d, AVANIM_DB or default */
	const char *argv0;	/* "avanim" */
	/* how to start this program again in a command line printed for
	 * the user: argv[0] when it names a path (holds a '/'), else
	 * "avanim"; main's argv owns it */
	const char *self;
};

/*
 * One command. A new command is one file cli/cmd-NAME.c exporting a
 * const struct cmd_entry, and one line in the table in cmd.c.
 *
 * Its options are rows of a table (struct optdef), each naming its
 * destination in the command's request struct and its parser: cmd_run
 * makes the request (zeroed, then request_init), fills it from the
 * options, and hands it with the operands to run, which checks what
 * goes together, makes one app/ call and prints the result. The usage
 * and the help are made from the rows.
 */
struct cmd_entry {
	const char *name;	/* "import" */
	const char *operands;	/* what the usage shows after the options
				 * ("SOUND..."; lines split by \n for other
				 * forms); never an option */
	const char *summary;	/* one line for "avanim help" */
	/* Its options, ending with OPT_END; NULL for none. */
	const struct optdef *options;
	size_t request_size;	/* sizeof the request */
	void (*request_init)(void *request);	/* defaults; may be NULL */
	/* Run with the filled request and the operands; returns a CMD_*
	 * status. Errors are printed with cmd_error. */
	int (*run)(struct cmd_ctx *ctx, void *request, int nargs,
	    char **args);
};

/* The table, NULL-terminated. */
extern const struct cmd_entry *const cmd_table[];

/* The entry named name, or NULL. */
const struct cmd_entry *cmd_find(const char *name);

/* Print "avanim: CMD: MESSAGE" to stderr and return CMD_FAIL. */
int cmd_error(const struct cmd_entry *cmd, const struct averr *err);

/* Print "avanim: CMD: " and a formatted message; return CMD_FAIL. */
int cmd_errorf(const struct cmd_entry *cmd, const char *fmt, ...)
    __attribute__((format(printf, 2, 3)));

/* Print an optional message and the usage lines to stderr; return
 * CMD_USAGE. why may be NULL. */
int cmd_usage(const struct cmd_entry *cmd, const char *why);

/* The usage and the help fit an 80-column terminal: no line of them is
 * longer than this many columns, but for a word that is longer alone. */
#define CMD_WIDTH 79

/* Print the full help of cmd (usage, summary, options) to fp, every
 * line within CMD_WIDTH: the summary and each option's help wrapped
 * with cmd_print_wrapped, an option's help in a column of its own. */
void cmd_print_help(const struct cmd_entry *cmd, FILE *fp);

/*
 * Print text to fp, whose line already holds col columns (characters),
 * wrapped at spaces so that no line passes CMD_WIDTH, each further line
 * starting with indent spaces, and end it with a newline. Words are
 * never cut: a word too long for the room left is printed whole on a
 * line of its own. Runs of spaces print as one; joined with one space,
 * the lines' words are text's.
 */
void cmd_print_wrapped(FILE *fp, const char *text, int col, int indent);


/*
 * Run cmd on argv (argv[0] is its name): answer -h and --help with the
 * help (CMD_OK); an unknown option, a missing value or a value its row's
 * parser refuses with a usage error naming it (CMD_USAGE, with "did you
 * mean --x?" for a near miss), the same for every command; or else fill
 * cmd's request from the rows and call its run with the operands.
 */
int cmd_run(const struct cmd_entry *cmd, struct cmd_ctx *ctx, int argc,
    char **argv);

/*
 * SIGINT and SIGTERM ask a long command (train, render, animate) to stop
 * where it is and clean up, rather than killing it: between
 * cmd_stop_begin and cmd_stop_end, cmd_stopped gives the signal that
 * came (0 for none).
 */
struct cmd_stop {
	struct sigaction old_int, old_term, old_chld;
	sigset_t old_mask;	/* the mask before; a child's to start with */
	int waiting;		/* begun by cmd_stop_begin_waiting */
};
void cmd_stop_begin(struct cmd_stop *s);
/* The same, for a command that waits on its child processes with
 * cmd_wait_child: SIGINT, SIGTERM and SIGCHLD stay blocked but while it
 * waits, so a signal can never come between the check and the wait.
 * Children are to start with s->old_mask (posix_spawnattr_setsigmask). */
void cmd_stop_begin_waiting(struct cmd_stop *s);
void cmd_stop_end(struct cmd_stop *s);
int cmd_stopped(void);
/* How many of them came since cmd_stop_begin. */
int cmd_stop_count(void);
/* Wait for any child to end, its status into *status: its pid; 0 when
 * stop_wakes is set and a stop signal came (at once if one already had);
 * -1 with errno set (ECHILD: no child). Between cmd_stop_begin_waiting
 * and cmd_stop_end only. */
pid_t cmd_wait_child(const struct cmd_stop *s, int *status, int stop_wakes);

/* A progress_fn over a struct progress_bar that asks to stop once a
 * signal came (cmd_stopped). */
int cmd_progress(void *bar, double done, double total, const char *what);

/* When warning is not "", one line on stderr: "avanim: CMD: warning:
 * WARNING". */
void cmd_warn(const struct cmd_entry *cmd, const char *warning);

/* When n > 0, one line on stderr: "avanim: CMD: warning: flipped or
 * degenerate triangles in N frames: 12-14, 40, ..." (frames 0-based,
 * sorted; the first 12 runs). */
void cmd_warn_bad_frames(const struct cmd_entry *cmd, const int *frames,
    size_t n);

#endif
