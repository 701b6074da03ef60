/* cmd-eval.c: avanim eval RUN --on SET: per-digit error, stored; with
 * --sync, how well a track fits the set's sound. */
#include "config.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "cmd.h"
#include "eval.h"
#include "evalreport.h"
#include "run.h"
#include "synceval.h"

static int cmd_eval_run(struct cmd_ctx *, void *, int, char **);

/* What eval is asked: the app's request, and --sync's track. */
struct eval_cmd {
	struct eval_request q;
	int sync;
	struct sync_source src;	/* with --sync; its name is the operand */
	double shift_ms;	/* with --sync: the sound's delay */
};

static const struct optdef eval_options[] = {
	OPT_STRING(0, "on", "SET", struct eval_cmd, q.on, "the set to "
	    "measure on (it needs a visual track; with --sync, its sound)",
	    .flags = OPTDEF_REQUIRED),
	OPT_FLAG(0, "new", struct eval_cmd, q.add_new, "keep the run's "
	    "(with --sync: the track's) earlier evaluation on the set and add "
	    "another (by default it is replaced)"),
	OPT_FLAG(0, "json", struct eval_cmd, q.json, "print the result as "
	    "JSON"),
	OPT_FLAG(0, "sync", struct eval_cmd, sync, "score how well the mouth "
	    "fits the set's sound instead (RUN, another SET over the same "
	    "sound, or none: the set's own track)"),
	OPT_NUMBER(0, "shift", "MS", struct eval_cmd, shift_ms, -10000,
	    10000, "with --sync: delay the sound by MS ms first (a "
	    "self-test: the lag moves by as much)", .flags = OPTDEF_FROM_LO),
	OPT_STRING(0, "track", "FILE", struct eval_cmd, src.file, "with "
	    "--sync: score a CSV of w,h1,h2 a frame"),
	OPT_FLAG(0, "neutral", struct eval_cmd, src.neutral, "with --sync: "
	    "score the always-neutral track"),
	OPT_END
};

const struct cmd_entry cmd_eval_entry = {
	.name = "eval",
	.operands = "[RUN | SET]",
	.summary = "Measure a run on a set, per dimension and per digit, and "
	    "store the evaluation; with --sync, how well any mouth track fits "
	    "the set's sound.",
	.options = eval_options,
	.request_size = sizeof(struct eval_cmd),
	.run = cmd_eval_run,
};

/* eval --sync: score the track c->src on the set, store and print it. */
static int
eval_sync(struct cmd_ctx *ctx, const struct eval_cmd *c)
{
	struct sync_made made;
	struct averr err;
	int rc;

	rc = app_eval_sync(ctx->db_path, &c->src, c->q.on, c->shift_ms,
	    c->q.add_new, &made, &err);
	if (rc == 0) {
		run_note_print(cmd_eval_entry.name, made.note);
		if (c->q.json) {
			fputs(made.json, stdout);
		} else {
			printf("eval-%lld: sync of %s on %s%s\n\n",
			    (long long)made.id, made.e.track, c->q.on,
			    made.replaced ? " (replaces the earlier score)" :
			    "");
			fputs(made.report, stdout);
		}
	}
	sync_made_free(&made);
	return rc == 0 ? CMD_OK : cmd_error(&cmd_eval_entry, &err);
}

static int
cmd_eval_run(struct cmd_ctx *ctx, void *request, int nargs, char **args)
{
	struct eval_cmd *c = request;
	struct eval_request *q = &c->q;
	struct eval_made made;
	struct averr err;
	int rc;

	if (q->on == NULL)
		return cmd_usage(&cmd_eval_entry, "--on SET is required");
	if (!c->sync && (c->src.file != NULL || c->src.neutral ||
	    c->shift_ms != 0))
		return cmd_usage(&cmd_eval_entry, "--track, --neutral and "
		    "--shift go with --sync");
	if (c->sync) {
		if (nargs > 1 || (nargs == 1) + (c->src.file != NULL) +
		    c->src.neutral > 1)
			return cmd_usage(&cmd_eval_entry, "eval --sync scores "
			    "one track: RUN, SET, --track FILE or --neutral");
		c->src.name = nargs == 1 ? args[0] : NULL;
		return eval_sync(ctx, c);
	}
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
