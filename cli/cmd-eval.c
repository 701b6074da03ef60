/* cmd-eval.c: avanim eval RUN --on SET: per-digit error, stored. */
#include "config.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "cmd.h"
#include "eval.h"
#include "evalreport.h"
#include "run.h"

static int cmd_eval_exec(struct cmd_ctx *, int, char **);

enum { OPT_ON = OPTDEF_LONG_ONLY, OPT_NEW, OPT_JSON };

static const struct optdef eval_options[] = {
	{ "on", OPT_ON, "SET", "the set to measure on (it needs a visual "
	    "track)" },
	{ "new", OPT_NEW, NULL, "keep the run's earlier evaluation on the set "
	    "and add another (by default it is replaced)" },
	{ "json", OPT_JSON, NULL, "print the result as JSON" },
	{ NULL, 0, NULL, NULL }
};

const struct cmd_entry cmd_eval_entry = {
	.name = "eval",
	.usage = "RUN --on SET [--new] [--json]",
	.summary = "Measure a run on a set, per dimension and per digit, and "
	    "store the evaluation.",
	.options = eval_options,
	.exec = cmd_eval_exec,
};

static int
cmd_eval_exec(struct cmd_ctx *ctx, int argc, char **argv)
{
	struct cmd_parse p;
	struct eval_request q;
	struct eval_made made;
	struct averr err;
	int c, rc;

	memset(&q, 0, sizeof q);
	cmd_parse_init(&p, &cmd_eval_entry, argc, argv);
	while ((c = cmd_getopt(&p)) != -1) {
		if (c == OPT_ON)
			q.on = p.arg;
		else if (c == OPT_JSON)
			q.json = 1;
		else if (c == OPT_NEW)
			q.add_new = 1;
		else
			return CMD_USAGE;
	}
	if (q.on == NULL)
		return cmd_usage(&cmd_eval_entry, "--on SET is required");
	if (p.nargs != 1)
		return cmd_usage(&cmd_eval_entry, "eval takes one RUN");
	q.run = p.args[0];
	rc = app_eval(ctx->db_path, &q, &made, &err);
	run_note_print(cmd_eval_entry.name, made.note);
	if (rc == 0 && q.json) {
		fputs(made.json, stdout);
	} else if (rc == 0) {
		printf("eval-%lld: %s on %s%s\n\n", (long long)made.id, q.run,
		    q.on, made.replaced ? " (replaces the earlier evaluation)" :
		    "");
		evalreport_print(stdout, &made.r);
	}
	eval_made_free(&made);
	return rc == 0 ? CMD_OK : cmd_error(&cmd_eval_entry, &err);
}
