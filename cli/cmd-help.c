/* cmd-help.c: avanim help [COMMAND]. */
#include "config.h"

#include <stdio.h>

#include "cmd.h"

static int cmd_help_run(struct cmd_ctx *, void *, int, char **);

const struct cmd_entry cmd_help_entry = {
	.name = "help",
	.operands = "[COMMAND]",
	.summary = "List the commands, or explain one.",
	.options = NULL,
	.run = cmd_help_run,
};

static int
cmd_help_run(struct cmd_ctx *ctx, void *request, int nargs, char **args)
{
	const struct cmd_entry *cmd;

	(void)ctx;
	(void)request;
	if (nargs > 1)
		return cmd_usage(&cmd_help_entry, "too many arguments");
	if (nargs == 1) {
		cmd = cmd_find(args[0]);
		if (cmd == NULL) {
			fprintf(stderr, "avanim: help: no command '%s'\n",
			    args[0]);
			return CMD_USAGE;
		}
		cmd_print_help(cmd, stdout);
		return CMD_OK;
	}
	printf("usage: avanim [-d DB] COMMAND [ARG...]\n\n"
	    "The store is ./avanim.db unless -d DB or AVANIM_DB says "
	    "otherwise.\n\ncommands:\n");
	/* each summary wrapped under its own column */
	for (int k = 0; cmd_table[k] != NULL; k++) {
		int col = printf("  %-10s ", cmd_table[k]->name);

		cmd_print_wrapped(stdout, cmd_table[k]->summary, col,
		    col);
	}
	printf("\navanim help COMMAND and man avanim-COMMAND explain each.\n");
	return CMD_OK;
}
