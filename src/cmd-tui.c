/* cmd-tui.c: avanim tui [--keys]: the workbench. */
#include "config.h"

#include <getopt.h>
#include <stdio.h>

#include "cmd.h"
#include "tui/tui.h"

static int cmd_tui_exec(struct cmd_ctx *, int, char **);

const struct cmd_entry cmd_tui_entry = {
	.name = "tui",
	.usage = "[--keys]",
	.summary = "Open the workbench: the store full screen, in the terminal.",
	.options = "  --keys            print every screen's keys and exit\n",
	.exec = cmd_tui_exec,
};

/* What background work runs with: the workbench's own context. */
static struct cmd_ctx *tui_ctx;

static int
run_subcommand(int argc, char **argv)
{
	const struct cmd_entry *cmd = cmd_find(argv[0]);

	if (cmd == NULL)
		return cmd_errorf(&cmd_tui_entry, "no command '%s'", argv[0]);
	return cmd->exec(tui_ctx, argc, argv);
}

static int
cmd_tui_exec(struct cmd_ctx *ctx, int argc, char **argv)
{
	static const struct option longopts[] = {
		{ "keys", no_argument, NULL, 'k' },
		{ NULL, 0, NULL, 0 }
	};
	struct averr err;
	int c, keys = 0;

	optind = 1;
	while ((c = cmd_getopt(&cmd_tui_entry, argc, argv, "", longopts)) !=
	    -1) {
		if (c != 'k')
			return CMD_USAGE;
		keys = 1;
	}
	if (optind != argc)
		return cmd_usage(&cmd_tui_entry, "no arguments expected");
	if (keys) {
		tui_print_keys(stdout);
		return CMD_OK;
	}
	tui_ctx = ctx;
	if (tui_run(ctx->db_path, run_subcommand, &err) != 0)
		return cmd_error(&cmd_tui_entry, &err);
	return CMD_OK;
}
