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
#include "store-set.h"
#include "synceval.h"

static int cmd_eval_exec(struct cmd_ctx *, int, char **);

enum { OPT_ON = OPTDEF_LONG_ONLY, OPT_NEW, OPT_JSON, OPT_SYNC, OPT_SHIFT,
	OPT_TRACK, OPT_NEUTRAL };

static const struct optdef eval_options[] = {
	{ "on", OPT_ON, "SET", "the set to measure on (it needs a visual "
	    "track)" },
	{ "new", OPT_NEW, NULL, "keep the run's earlier evaluation on the set "
	    "and add another (by default it is replaced)" },
	{ "json", OPT_JSON, NULL, "print the result as JSON" },
	{ "sync", OPT_SYNC, NULL, "score how well the mouth fits the set's "
	    "sound instead (RUN, another SET over the same sound, or none: "
	    "the set's own track)" },
	{ "shift", OPT_SHIFT, "MS", "with --sync: delay the sound by MS ms "
	    "first (a self-test: the lag moves by as much)" },
	{ "track", OPT_TRACK, "FILE", "with --sync: score a CSV of w,h1,h2 a "
	    "frame" },
	{ "neutral", OPT_NEUTRAL, NULL, "with --sync: score the always-neutral "
	    "track" },
	{ NULL, 0, NULL, NULL }
};

const struct cmd_entry cmd_eval_entry = {
	.name = "eval",
	.usage = "RUN --on SET [--new] [--json]\n"
	    "--sync [RUN | SET | --track FILE | --neutral] --on SET "
	    "[--shift MS] [--new] [--json]",
	.summary = "Measure a run on a set, per dimension and per digit, and "
	    "store the evaluation; with --sync, how well any mouth track fits "
	    "the set's sound.",
	.options = eval_options,
	.exec = cmd_eval_exec,
};

/* eval --sync: score the track src on set, store and print it. */
static int
cmd_eval_sync(struct cmd_ctx *ctx, const struct sync_source *src,
    const char *on, double shift_ms, int add_new, int as_json)
{
	struct store *st;
	struct sync_eval e;
	struct averr err;
	char note[RUN_WHY_MAX + 256], *json = NULL;
	int64_t id;
	int replaced = 0, rc;

	if (store_open(&st, ctx->db_path, STORE_OPEN_EXISTING, &err) != 0)
		return cmd_error(&cmd_eval_entry, &err);
	rc = sync_eval_on_set(st, src, on, shift_ms, add_new, &e, &json, &id,
	    &replaced, note, sizeof note, &err);
	store_close(st);
	if (rc != 0)
		return cmd_error(&cmd_eval_entry, &err);
	run_note_print(cmd_eval_entry.name, note);
	if (as_json) {
		fputs(json, stdout);
	} else {
		printf("eval-%lld: sync of %s on %s%s\n\n", (long long)id,
		    e.track, on, replaced ? " (replaces the earlier score)" : "");
		sync_eval_print(stdout, &e);
	}
	free(json);
	sync_eval_free(&e);
	return CMD_OK;
}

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
	int c, as_json = 0, add_new = 0, replaced = 0, rc = -1, sync = 0;
	struct sync_source src = { NULL, NULL, 0 };
	double shift_ms = 0;

	cmd_parse_init(&p, &cmd_eval_entry, argc, argv);
	while ((c = cmd_getopt(&p)) != -1) {
		if (c == OPT_ON)
			on = p.arg;
		else if (c == OPT_JSON)
			as_json = 1;
		else if (c == OPT_NEW)
			add_new = 1;
		else if (c == OPT_SYNC)
			sync = 1;
		else if (c == OPT_TRACK)
			src.file = p.arg;
		else if (c == OPT_NEUTRAL)
			src.neutral = 1;
		else if (c == OPT_SHIFT) {
			if (optdef_parse_double("--shift", p.arg, &shift_ms,
			    &err) != 0)
				return cmd_usage(&cmd_eval_entry, err.msg);
		} else
			return CMD_USAGE;
	}
	if (on == NULL)
		return cmd_usage(&cmd_eval_entry, "--on SET is required");
	if (!sync && (src.file != NULL || src.neutral || shift_ms != 0))
		return cmd_usage(&cmd_eval_entry, "--track, --neutral and "
		    "--shift go with --sync");
	if (sync) {
		if (p.nargs > 1 || (p.nargs == 1) + (src.file != NULL) +
		    src.neutral > 1)
			return cmd_usage(&cmd_eval_entry, "eval --sync scores "
			    "one track: RUN, SET, --track FILE or --neutral");
		src.name = p.nargs == 1 ? p.args[0] : NULL;
		return cmd_eval_sync(ctx, &src, on, shift_ms, add_new, as_json);
	}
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
