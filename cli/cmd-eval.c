/* cmd-eval.c: avanim eval RUN --on SET: per-digit error, stored. */
#include "config.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "cmd.h"
#include "eval.h"
#include "evalreport.h"
#include "run.h"

static int cmd_eval_run(struct cmd_ctx *, void *, int, char **);

static const struct optdef eval_options[] = {
	OPT_STRING(0, "on", "SET", struct eval_request, on, "the set to "
	    "measure on (it needs a visual track)", .flags = OPTDEF_REQUIRED),
	OPT_FLAG(0, "new", struct eval_request, add_new, "keep the run's "
	    "earlier evaluation on the set and add another (by default it is "
	    "replaced)"),
	OPT_FLAG(0, "json", struct eval_request, json, "print the result as "
	    "JSON"),
	OPT_END
};

const struct cmd_entry cmd_eval_entry = {
	.name = "eval",
	.operands = "RUN",
	.summary = "Measure a run on a set, per dimension and per digit, and "
	    "store the evaluation.",
	.options = eval_options,
	.request_size = sizeof(struct eval_request),
	.run = cmd_eval_run,
};

static int
cmd_eval_run(struct cmd_ctx *ctx, void *request, int nargs, char **args)
{
	struct eval_request *q = request;
	struct eval_made made;
	struct averr err;
	int rc;

	if (q->on == NULL)
		return cmd_usage(&cmd_eval_entry, "--on SET is required");
	if (nargs != 1)
		return cmd_usage(&cmd_eval_entry, "eval takes one RUN");
	q->run = args[0];
	rc = app_eval(ctx->db_path, q, &made, &err);
	run_note_print(cmd_eval_entry.name, made.note);
	if (rc == 0 && q->json) {
		fputs(made.json, stdout);
	} else if (rc == 0) {
		printf("eval-%lld: %s on %s%s\n\n", (long long)made.id, q->run,
		    q->on, made.replaced ? " (replaces the earlier evaluation)" :
		    "");
		evalreport_print(stdout, &made.r);
	}
	eval_made_free(&made);
	return rc == 0 ? CMD_OK : cmd_error(&cmd_eval_entry, &err);
}
