/* cmd-init.c: avanim init: create the store. */
#include "config.h"

#include <getopt.h>
#include <stdio.h>
#include <sys/stat.h>

#include "cmd.h"
#include "store.h"

static int cmd_init_exec(struct cmd_ctx *, int, char **);

const struct cmd_entry cmd_init_entry = {
	.name = "init",
	.usage = "[--force]",
	.summary = "Create the store (or bring an existing one up to date).",
	.options = "  --force           add the store's tables to an SQLite "
	    "database of another\n"
	    "                    program (never to a file that is not "
	    "SQLite)\n",
	.exec = cmd_init_exec,
};

static int
cmd_init_exec(struct cmd_ctx *ctx, int argc, char **argv)
{
	static const struct option longopts[] = {
		{ "force", no_argument, NULL, 'f' },
		{ NULL, 0, NULL, 0 }
	};
	struct store *st;
	struct averr err;
	struct stat sb;
	int existed, c, force = 0;

	optind = 1;
	while ((c = cmd_getopt(&cmd_init_entry, argc, argv, "", longopts)) !=
	    -1) {
		if (c != 'f')
			return CMD_USAGE;
		force = 1;
	}
	if (optind != argc)
		return cmd_usage(&cmd_init_entry, "init takes no arguments");
	existed = stat(ctx->db_path, &sb) == 0 && sb.st_size > 0;
	if (store_open(&st, ctx->db_path, force ? STORE_OPEN_TAKE :
	    STORE_OPEN_CREATE, &err) != 0)
		return cmd_error(&cmd_init_entry, &err);
	store_close(st);
	printf("%s store %s (schema version %d)\n",
	    existed ? "opened existing" : "created", ctx->db_path,
	    store_schema_version());
	return CMD_OK;
}
