/* cmd-delete.c: avanim delete NAME...: remove objects from the store. */
#include "config.h"

#include <stdio.h>
#include <string.h>

#include "admin.h"
#include "cmd.h"

static int cmd_delete_run(struct cmd_ctx *, void *, int, char **);

/* What delete is asked. */
struct delete_request {
	int force;	/* stop a run that is training first */
};

static const struct optdef delete_options[] = {
	OPT_FLAG(0, "force", struct delete_request, force, "stop a run that "
	    "is training first (and say so), then delete it"),
	OPT_END
};

const struct cmd_entry cmd_delete_entry = {
	.name = "delete",
	.operands = "NAME...",
	.summary = "Delete sets, faces, runs, evaluations or exports (all or none).",
	.options = delete_options,
	.request_size = sizeof(struct delete_request),
	.run = cmd_delete_run,
};

/* Whether args[k] was given before it: it was deleted once. */
static int
named_before(char **args, int k)
{
	for (int j = 0; j < k; j++)
		if (strcmp(args[j], args[k]) == 0)
			return 1;
	return 0;
}

static int
cmd_delete_run(struct cmd_ctx *ctx, void *request, int nargs, char **args)
{
	const struct delete_request *q = request;
	struct averr err;

	if (nargs < 1)
		return cmd_usage(&cmd_delete_entry, "delete what?");
	if (app_delete(ctx->db_path, args, nargs, q->force, &err) != 0)
		return cmd_error(&cmd_delete_entry, &err);
	for (int k = 0; k < nargs; k++)
		if (!named_before(args, k))
			printf("deleted %s\n", args[k]);
	return CMD_OK;
}
