/* cmd-init.c: avanim init: create the store. */
#include "config.h"

#include <stdio.h>

#include "admin.h"
#include "cmd.h"

static int cmd_init_run(struct cmd_ctx *, void *, int, char **);

/* What init is asked. */
struct init_request {
	int force;	/* take an SQLite database of another program */
};

static const struct optdef init_options[] = {
	OPT_FLAG(0, "force", struct init_request, force, "add the store's "
	    "tables to an SQLite database of another program (never to a "
	    "file that is not SQLite)"),
	OPT_END
};

const struct cmd_entry cmd_init_entry = {
	.name = "init",
	.summary = "Create the store (or bring an existing one up to date).",
	.options = init_options,
	.request_size = sizeof(struct init_request),
	.run = cmd_init_run,
};

static int
cmd_init_run(struct cmd_ctx *ctx, void *request, int nargs, char **args)
{
	const struct init_request *q = request;
	struct averr err;
	int existed, version;

	(void)args;
	if (nargs != 0)
		return cmd_usage(&cmd_init_entry, "init takes no arguments");
	if (app_init(ctx->db_path, q->force, &existed, &version, &err) != 0)
		return cmd_error(&cmd_init_entry, &err);
	if (existed == 2)
		printf("added a store's tables to %s, another program's SQLite "
		    "database (schema version %d)\n", ctx->db_path, version);
	else
		printf("%s store %s (schema version %d)\n",
		    existed ? "opened existing" : "created", ctx->db_path,
		    version);
	return CMD_OK;
}
