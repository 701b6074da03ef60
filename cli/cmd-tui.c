/* cmd-tui.c: avanim tui [--keys]: the workbench. */
#include "config.h"

#include <stdio.h>

#include "cmd.h"
#include "tui/tui.h"

static int cmd_tui_run(struct cmd_ctx *, void *, int, char **);

/* What tui is asked. */
struct tui_request {
	int keys;	/* print the keys and exit */
};

static const struct optdef tui_options[] = {
	OPT_FLAG(0, "keys", struct tui_request, keys, "print every screen's "
	    "keys and exit"),
	OPT_END
};

const struct cmd_entry cmd_tui_entry = {
	.name = "tui",
	.summary = "Open the workbench: the store full screen, in the terminal.",
	.options = tui_options,
	.request_size = sizeof(struct tui_request),
	.run = cmd_tui_run,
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
cmd_tui_run(struct cmd_ctx *ctx, void *request, int nargs, char **args)
{
	const struct tui_request *q = request;
	struct averr err;

	(void)args;
	if (nargs != 0)
		return cmd_usage(&cmd_tui_entry, "no arguments expected");
	if (q->keys) {
		tui_print_keys(stdout);
		return CMD_OK;
	}
	tui_ctx = ctx;
	if (tui_run(ctx->db_path, run_subcommand, &err) != 0)
		return cmd_error(&cmd_tui_entry, &err);
	return CMD_OK;
}
