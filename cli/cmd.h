/* cmd.h: the command table of the command-line front end. */
#ifndef AVANIM_CMD_H
#define AVANIM_CMD_H

#include <getopt.h>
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
};

/*
 * One command. A new command is one file src/cmd-NAME.c exporting a
 * const struct cmd_entry, and one line in the table in cmd.c.
 */
struct cmd_entry {
	const char *name;	/* "import" */
	const char *usage;	/* synopsis after the name; lines split by \n */
	const char *summary;	/* one line for "avanim help" */
	/* Its options, ending with { NULL }; NULL for none. The parser,
	 * the help and the man-page check are made from this table. */
	const struct optdef *options;
	/* Run with argv[0] == name; returns a CMD_* status. Errors are
	 * printed by the command with cmd_error. */
	int (*exec)(struct cmd_ctx *ctx, int argc, char **argv);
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

/* Print the full help of cmd (usage, summary, options) to fp. */
void cmd_print_help(const struct cmd_entry *cmd, FILE *fp);

/* The most options a command declares. */
#define CMD_MAX_OPTIONS 48

/*
 * The state of parsing one command line with cmd_getopt: a command fills
 * it with cmd_parse_init and reads arg after each option, and args and
 * nargs (the operands) once cmd_getopt has returned -1.
 */
struct cmd_parse {
	const struct cmd_entry *cmd;
	int argc;
	char **argv;
	const char *arg;	/* the value of the option just returned */
	int nargs;		/* the operands, once parsing is done */
	char **args;
	/* private: the getopt_long tables made from cmd->options */
	int started;
	int status;		/* after '?': CMD_OK for help, else CMD_USAGE */
	struct option longopts[CMD_MAX_OPTIONS + 2];
	char shortopts[3 * CMD_MAX_OPTIONS + 4];
};

/* Start parsing argv (argv[0] is the command's name) for cmd. */
void cmd_parse_init(struct cmd_parse *p, const struct cmd_entry *cmd,
    int argc, char **argv);

/*
 * The next option of p as its key (struct optdef), with its value in
 * p->arg; -1 when the options are done (operands in p->args); '?' after
 * printing a usage error for an unknown option (with the nearest one,
 * "did you mean --valid?") or a missing value, or after printing the
 * help for -h or --help, which every command takes.
 * getopt's own state is reset on the first call; commands never touch
 * optind or optarg.
 */
int cmd_getopt(struct cmd_parse *p);

/*
 * Run cmd on argv (argv[0] is its name): answer -h and --help with the
 * help (CMD_OK) and an unknown option or a missing value with a usage
 * error (CMD_USAGE), the same for every command, or else call its exec.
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
/* Wait for any child to end, its status into *status: its pid; 0 when
 * stop_wakes is set and a stop signal came (at once if one already had);
 * -1 with errno set (ECHILD: no child). Between cmd_stop_begin_waiting
 * and cmd_stop_end only. */
pid_t cmd_wait_child(const struct cmd_stop *s, int *status, int stop_wakes);

/* A progress_fn over a struct progress_bar that asks to stop once a
 * signal came (cmd_stopped). */
int cmd_progress(void *bar, double done, double total, const char *what);

/* When n > 0, one line on stderr: "avanim: CMD: warning: flipped or
 * degenerate triangles in N frames: 12-14, 40, ..." (frames 0-based,
 * sorted; the first 12 runs). */
void cmd_warn_bad_frames(const struct cmd_entry *cmd, const int *frames,
    size_t n);

/* Parse a number option; on failure print a usage error and return -1. */
int cmd_parse_double(const struct cmd_entry *cmd, const char *opt,
    const char *arg, double *out);
int cmd_parse_long(const struct cmd_entry *cmd, const char *opt,
    const char *arg, long lo, long hi, long *out);

#endif
