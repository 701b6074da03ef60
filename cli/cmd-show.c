/* cmd-show.c: avanim show NAME [--json]: one object in full. */
#include "config.h"

#include "cmd.h"
#include "meshdraw.h"
#include "showing.h"

static int cmd_show_run(struct cmd_ctx *, void *, int, char **);

/* What show is asked. */
struct show_request {
	int json;
	const char *sheet;	/* a face's mesh drawn into this PNG */
	const char *crop;	/* with sheet: "mouth" or "X,Y,W,H" */
};

static const struct optdef show_options[] = {
	OPT_FLAG(0, "json", struct show_request, json, "print JSON instead of "
	    "text (a face: with its vertices, triangles and rig)"),
	OPT_STRING(0, "sheet", "FILE", struct show_request, sheet, "a face: "
	    "draw its mesh, numbered, over its image into FILE (PNG)"),
	OPT_STRING(0, "crop", "mouth|X,Y,W,H", struct show_request, crop,
	    "with --sheet: draw only the mouth (or the box given, 0-based "
	    "pixels), enlarged"),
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
	int box[4], is_mouth;

	if (nargs != 1)
		return cmd_usage(&cmd_show_entry, "show takes one NAME");
	if (q->crop != NULL && q->sheet == NULL)
		return cmd_usage(&cmd_show_entry, "--crop goes with --sheet");
	if (q->crop != NULL && meshdraw_parse_crop(q->crop, box,
	    &is_mouth) != 0)
		return cmd_usage(&cmd_show_entry, "--crop takes mouth or "
		    "X,Y,W,H (whole pixels, W and H at least 1)");
	if (app_show(ctx->db_path, args[0], q->json, q->sheet, q->crop,
	    &err) != 0)
		return cmd_error(&cmd_show_entry, &err);
	return CMD_OK;
}
