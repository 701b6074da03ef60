/* cmd-show.c: avanim show NAME [--json]: one object in full. */
#include "config.h"

#include "cmd.h"
#include "showing.h"

static int cmd_show_run(struct cmd_ctx *, void *, int, char **);

/* What show is asked. */
struct show_request {
	int json;
	const char *sheet;	/* a face's mesh drawn into this PNG */
};

static const struct optdef show_options[] = {
	OPT_FLAG(0, "json", struct show_request, json, "print JSON instead of "
	    "text (a face: with its vertices, triangles and rig)"),
	OPT_STRING(0, "sheet", "FILE", struct show_request, sheet, "a face: "
	    "draw its mesh, numbered, over its image into FILE (PNG)"),
	OPT_END
};

const struct cmd_entry cmd_show_entry = {
	.name = "show",
	.operands = "NAME",
	.summary = "Show a set, face, run or evaluation in full.",
	.options = show_options,
	.request_size = sizeof(struct show_request),
	.run = cmd_show_run,
};

static int
cmd_show_run(struct cmd_ctx *ctx, void *request, int nargs, char **args)
{
	const struct show_request *q = request;
	struct averr err;

	if (nargs != 1)
		return cmd_usage(&cmd_show_entry, "show takes one NAME");
	if (app_show(ctx->db_path, args[0], q->json, q->sheet, &err) != 0)
		return cmd_error(&cmd_show_entry, &err);
	return CMD_OK;
}
