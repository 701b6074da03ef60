/* cmd-demo.c: avanim demo: the whole pipeline on the built-in demo corpus. */
#include "config.h"

#include <stdint.h>
#include <stdio.h>

#include "cmd.h"
#include "demo-run.h"

static int cmd_demo_run(struct cmd_ctx *, void *, int, char **);

/* What demo is asked. */
struct demo_request {
	const char *dir;	/* where the files go */
	int seed;
};

static const struct optdef demo_options[] = {
	OPT_STRING('o', "output", "DIR", struct demo_request, dir, "where the "
	    "files go (default avanim-demo)"),
	OPT_INT(0, "seed", "N", struct demo_request, seed, 0, 2147483647L,
	    "the corpus's and the training's seed (default 1)"),
	OPT_END
};

static void
demo_init(void *request)
{
	struct demo_request *q = request;

	q->dir = "avanim-demo";
	q->seed = 1;
}

const struct cmd_entry cmd_demo_entry = {
	.name = "demo",
	.summary = "Build the demo corpus (digits spoken by eSpeak NG, a drawn "
	    "mouth), train, evaluate per digit and render a video.",
	.options = demo_options,
	.request_size = sizeof(struct demo_request),
	.request_init = demo_init,
	.run = cmd_demo_run,
};

static int
cmd_demo_run(struct cmd_ctx *ctx, void *request, int nargs, char **args)
{
	const struct demo_request *q = request;
	struct averr err;
	double elapsed_s;

	(void)args;
	if (q->dir[0] == '\0')
		return cmd_usage(&cmd_demo_entry, "-o needs a folder");
	if (nargs != 0)
		return cmd_usage(&cmd_demo_entry, "demo takes no arguments");
	if (app_demo(ctx->db_path, q->dir, (uint64_t)q->seed, &elapsed_s,
	    &err) != 0)
		return cmd_error(&cmd_demo_entry, &err);
	printf("demo: done in %.2f s\n", elapsed_s);
	return CMD_OK;
}
