/* cmd-tui.c: avanim tui [--keys]: the workbench. */
#include "config.h"

#include <stdio.h>

#include "cmd.h"
#include "tui/tui.h"

static int cmd_tui_exec(struct cmd_ctx *, int, char **);

enum { OPT_KEYS = OPTDEF_LONG_ONLY };

static const struct optdef tui_options[] = {
	{ "keys", OPT_KEYS, NULL, "print every screen's keys and exit" },
	{ NULL, 0, NULL, NULL }
};

const struct cmd_entry cmd_tui_entry = {
	.name = "tui",
	.usage = "[--keys]",
	.summary = "Open the workbench: the store full screen, in the terminal.",
	.options = tui_options,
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
	return cmd_run(cmd, tui_ctx, argc, argv);
}

static int
cmd_tui_exec(struct cmd_ctx *ctx, int argc, char **argv)
{
	struct cmd_parse p;
	struct averr err;
	int c, keys = 0;

	cmd_parse_init(&p, &cmd_tui_entry, argc, argv);
	while ((c = cmd_getopt(&p)) != -1) {
		if (c == '?')
			return CMD_USAGE;
		keys = 1;
	}
	if (p.nargs != 0)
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
