/* cmd-check.c: avanim check: is the store sound? */
#include "config.h"

#include "checking.h"
#include "cmd.h"

static int cmd_check_run(struct cmd_ctx *, void *, int, char **);

/* What check is asked. */
struct check_request {
	int quiet;
};

static const struct optdef check_options[] = {
	OPT_FLAG(0, "quiet", struct check_request, quiet, "print only the "
	    "problems"),
	OPT_END
};

const struct cmd_entry cmd_check_entry = {
	.name = "check",
	.summary = "Check the store: SQLite's integrity check and avanim's own "
	    "consistency checks.",
	.options = check_options,
	.request_size = sizeof(struct check_request),
	.run = cmd_check_run,
};

static int
cmd_check_run(struct cmd_ctx *ctx, void *request, int nargs, char **args)
{
	const struct check_request *q = request;
	struct averr err;
	int problems;

	(void)args;
	if (nargs != 0)
		return cmd_usage(&cmd_check_entry, "check takes no arguments");
	if (app_check(ctx->db_path, q->quiet, &problems, &err) != 0)
		return cmd_error(&cmd_check_entry, &err);
	return problems == 0 ? CMD_OK : CMD_FAIL;
}
