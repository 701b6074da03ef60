/* cmd-init.c: avanim init: create the store. */
#include "config.h"

#include <stdio.h>
#include <sys/stat.h>

#include "cmd.h"
#include "store.h"

static int cmd_init_exec(struct cmd_ctx *, int, char **);

const struct cmd_entry cmd_init_entry = {
	.name = "init",
	.usage = "",
	.summary = "Create the store (or bring an existing one up to date).",
	.options = NULL,
	.exec = cmd_init_exec,
};

static int
cmd_init_exec(struct cmd_ctx *ctx, int argc, char **argv)
{
	struct store *st;
	struct averr err;
	struct stat sb;
	struct cmd_parse p;
	int existed;

	cmd_parse_init(&p, &cmd_init_entry, argc, argv);
	if (cmd_getopt(&p) != -1)
		return CMD_USAGE;
	if (p.nargs != 0)
		return cmd_usage(&cmd_init_entry, "init takes no arguments");
	existed = stat(ctx->db_path, &sb) == 0;
	if (store_open(&st, ctx->db_path, STORE_OPEN_CREATE, &err) != 0)
		return cmd_error(&cmd_init_entry, &err);
	store_close(st);
	printf("%s store %s (schema version %d)\n",
	    existed ? "opened existing" : "created", ctx->db_path,
	    STORE_SCHEMA_VERSION);
	return CMD_OK;
}
