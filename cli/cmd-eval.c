/* cmd-eval.c: avanim eval RUN --on SET: per-digit error, stored. */
#include "config.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "cmd.h"
#include "eval.h"
#include "evalreport.h"
#include "run.h"
#include "store-set.h"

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
	struct store *st;
	struct featureset fs;
	struct metrics_result r;
	struct averr err;
	char note[RUN_WHY_MAX + 256];
	const char *on = NULL, *run;
	char *json = NULL;
	int64_t id;
	int c, as_json = 0, add_new = 0, replaced = 0, rc = -1;

	cmd_parse_init(&p, &cmd_eval_entry, argc, argv);
	while ((c = cmd_getopt(&p)) != -1) {
		if (c == OPT_ON)
			on = p.arg;
		else if (c == OPT_JSON)
			as_json = 1;
		else if (c == OPT_NEW)
			add_new = 1;
		else
			return CMD_USAGE;
	}
	if (on == NULL)
		return cmd_usage(&cmd_eval_entry, "--on SET is required");
	if (p.nargs != 1)
		return cmd_usage(&cmd_eval_entry, "eval takes one RUN");
	run = p.args[0];
	if (store_open(&st, ctx->db_path, STORE_OPEN_EXISTING, &err) != 0)
		return cmd_error(&cmd_eval_entry, &err);
	featureset_init(&fs);
	memset(&r, 0, sizeof r);
	if (store_set_get(st, on, &fs, &err) != 0 ||
	    eval_run_on_set(st, run, &fs, &r, note, sizeof note, &err) != 0)
		goto out;
	run_note_print(cmd_eval_entry.name, note);
	if ((json = eval_doc_json(run, on, &r)) == NULL) {
		averr_set(&err, "out of memory");
		goto out;
	}
	if (eval_store(st, "eval", run, on, &r, json, &id, add_new ? NULL :
	    &replaced, &err) != 0)
		goto out;
	if (as_json) {
		fputs(json, stdout);
	} else {
		printf("eval-%lld: %s on %s%s\n\n", (long long)id, run, on,
		    replaced ? " (replaces the earlier evaluation)" : "");
		evalreport_print(stdout, &r);
	}
	rc = 0;
out:
	free(json);
	metrics_result_free(&r);
	featureset_free(&fs);
	store_close(st);
	return rc == 0 ? CMD_OK : cmd_error(&cmd_eval_entry, &err);
}
