/* cmd-init.c: avanim init: create the store. */
#include "config.h"

#include <stdio.h>
#include <sys/stat.h>

#include "cmd.h"
#include "store.h"

static int cmd_init_exec(struct cmd_ctx *, int, char **);

enum { OPT_FORCE = OPTDEF_LONG_ONLY };

static const struct optdef init_options[] = {
	{ "force", OPT_FORCE, NULL, "add the store's tables to an SQLite "
	  "database of another program (never to a file that is not SQLite)" },
	{ NULL, 0, NULL, NULL }
};

const struct cmd_entry cmd_init_entry = {
	.name = "init",
	.usage = "[--force]",
	.summary = "Create the store (or bring an existing one up to date).",
	.options = init_options,
	.exec = cmd_init_exec,
};

static int
cmd_init_exec(struct cmd_ctx *ctx, int argc, char **argv)
{
	struct store *st;
	struct averr err;
	struct stat sb;
	struct cmd_parse p;
	int existed, c, force = 0;

	cmd_parse_init(&p, &cmd_init_entry, argc, argv);
	while ((c = cmd_getopt(&p)) != -1) {
		if (c != OPT_FORCE)
			return CMD_USAGE;
		force = 1;
	}
	if (p.nargs != 0)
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
