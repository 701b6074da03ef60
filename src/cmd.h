/* cmd.h: the command table of the command-line front end. */
#ifndef AVANIM_CMD_H
#define AVANIM_CMD_H

#include <stdio.h>

#include "error.h"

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
	const char *options;	/* "  --name P   text\n" lines, or NULL */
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

/*
 * Parse argv with getopt_long for cmd: resets getopt, and turns an
 * unknown option or missing argument into a usage error. Callers loop
 * "while ((c = cmd_getopt(...)) != -1)"; '?' means usage was printed.
 */
struct option;
int cmd_getopt(const struct cmd_entry *cmd, int argc, char **argv,
    const char *shortopts, const struct option *longopts);

/* Parse a number option; on failure print a usage error and return -1. */
int cmd_parse_double(const struct cmd_entry *cmd, const char *opt,
    const char *arg, double *out);
int cmd_parse_long(const struct cmd_entry *cmd, const char *opt,
    const char *arg, long lo, long hi, long *out);

#endif
