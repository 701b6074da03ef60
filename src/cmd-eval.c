/* cmd-eval.c: avanim eval RUN --on SET: per-digit error, stored. */
#include "config.h"

#include "cmd-eval.h"

#include <getopt.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "cmd.h"
#include "evalreport.h"
#include "json.h"
#include "predict.h"
#include "store-eval.h"
#include "store-run.h"
#include "store-set.h"
#include "utterance.h"

static int cmd_eval_exec(struct cmd_ctx *, int, char **);

const struct cmd_entry cmd_eval_entry = {
	.name = "eval",
	.usage = "RUN --on SET [--new] [--json]",
	.summary = "Measure a run on a set, per dimension and per digit, and "
	    "store the evaluation.",
	.options =
	    "  --on SET          the set to measure on (it needs a visual "
	    "track)\n"
	    "  --new             keep the run's earlier evaluation on the set "
	    "and add another (by default it is replaced)\n"
	    "  --json            print the result as JSON\n",
	.exec = cmd_eval_exec,
};

int
eval_check_set(const struct featureset *fs, struct averr *err)
{
	if (fs->visual.rows == 0)
		return averr_set(err, "%s has no visual track to measure "
		    "against", fs->name);
	return 0;
}

int
eval_model_on_set(const struct model *model, const struct featureset *fs,
    struct metrics *m, struct metrics *also, struct averr *err)
{
	struct matrix track;
	unsigned char *speech;
	int rc;

	if (eval_check_set(fs, err) != 0)
		return -1;
	if (predict_track(model, fs, &track, err) != 0)
		return -1;
	if (utterance_speech_mask(fs, &speech, err) != 0) {
		matrix_free(&track);
		return -1;
	}
	rc = metrics_add(m, &fs->visual, &track, speech, fs->segs, fs->nsegs,
	    err);
	if (rc == 0 && also != NULL)
		rc = metrics_add(also, &fs->visual, &track, speech, fs->segs,
		    fs->nsegs, err);
	free(speech);
	matrix_free(&track);
	return rc;
}

int
eval_run_on_set(struct store *st, const char *run,
    const struct featureset *fs, struct metrics_result *out,
    struct averr *err)
{
	struct model model;
	struct metrics m;
	char *text;
	int rc;

	memset(out, 0, sizeof *out);
	if (store_run_weights(st, run, &text, err) != 0)
		return -1;
	rc = model_parse(text, strlen(text), run, &model, err);
	free(text);
	if (rc != 0)
		return -1;
	metrics_init(&m);
	rc = eval_model_on_set(&model, fs, &m, NULL, err);
	if (rc == 0)
		rc = metrics_finish(&m, out, err);
	metrics_free(&m);
	model_free(&model);
	return rc;
}

int
eval_store(struct store *st, const char *kind, const char *run,
    const char *set, const struct metrics_result *r, const char *result,
    int64_t *id, int *replaced, struct averr *err)
{
	struct eval_record ev;
	int rc;

	memset(&ev, 0, sizeof ev);
	snprintf(ev.kind, sizeof ev.kind, "%s", kind);
	ev.run_name = (char *)run;
	ev.set_name = (char *)set;
	ev.frames = (int64_t)r->overall.frames;
	memcpy(ev.rmse, r->overall.rmse, sizeof ev.rmse);
	ev.result = (char *)result;
	if (store_begin(st, err) != 0)
		return -1;
	if (replaced != NULL)
		rc = store_eval_replace(st, &ev, replaced, err);
	else
		rc = store_eval_put(st, &ev, err);
	if (rc != 0) {
		store_rollback(st);
		return -1;
	}
	*id = ev.id;
	return store_commit(st, err);
}

int
eval_parse_on_json(const struct cmd_entry *cmd, int argc, char **argv,
    const char **on, int *as_json, int *add_new)
{
	static const struct option longopts[] = {
		{ "on", required_argument, NULL, 'o' },
		{ "json", no_argument, NULL, 'j' },
		{ "new", no_argument, NULL, 'n' },
		{ NULL, 0, NULL, 0 }
	};
	int c;

	*on = NULL;
	*as_json = 0;
	if (add_new != NULL)
		*add_new = 0;
	optind = 1;
	while ((c = cmd_getopt(cmd, argc, argv, "", longopts)) != -1) {
		if (c == 'o')
			*on = optarg;
		else if (c == 'j')
			*as_json = 1;
		else if (c == 'n' && add_new != NULL)
			*add_new = 1;
		else
			return c == 'n' ? cmd_usage(cmd, "unknown option "
			    "--new"), -1 : -1;
	}
	if (*on == NULL) {
		cmd_usage(cmd, "--on SET is required");
		return -1;
	}
	return 0;
}

char *
eval_json_text(void (*write)(struct json *j, const void *arg),
    const void *arg)
{
	struct json j;
	char *text = NULL;
	size_t len;
	FILE *fp = open_memstream(&text, &len);

	if (fp == NULL)
		return NULL;
	json_init(&j, fp);
	write(&j, arg);
	json_finish(&j);
	if (fclose(fp) != 0) {
		free(text);
		return NULL;
	}
	return text;
}

struct eval_doc {
	const char *run, *set;
	const struct metrics_result *r;
};

/* The JSON of an evaluation, as stored and printed. */
static void
write_eval(struct json *j, const void *arg)
{
	const struct eval_doc *d = arg;

	json_object_begin(j);
	json_kv_string(j, "kind", "eval");
	json_kv_string(j, "run", d->run);
	json_kv_string(j, "set", d->set);
	evalreport_json(j, d->r);
	json_object_end(j);
}

char *
eval_doc_json(const char *run, const char *set,
    const struct metrics_result *r)
{
	struct eval_doc doc = { run, set, r };

	return eval_json_text(write_eval, &doc);
}

static int
cmd_eval_exec(struct cmd_ctx *ctx, int argc, char **argv)
{
	struct store *st;
	struct featureset fs;
	struct metrics_result r;
	struct eval_doc doc;
	struct averr err;
	const char *on, *run;
	char *json = NULL;
	int64_t id;
	int as_json, add_new, replaced = 0, rc = -1;

	if (eval_parse_on_json(&cmd_eval_entry, argc, argv, &on, &as_json,
	    &add_new) != 0)
		return CMD_USAGE;
	if (argc - optind != 1)
		return cmd_usage(&cmd_eval_entry, "eval takes one RUN");
	run = argv[optind];
	if (store_open(&st, ctx->db_path, STORE_OPEN_EXISTING, &err) != 0)
		return cmd_error(&cmd_eval_entry, &err);
	featureset_init(&fs);
	memset(&r, 0, sizeof r);
	if (store_set_get(st, on, &fs, &err) != 0 ||
	    eval_run_on_set(st, run, &fs, &r, &err) != 0)
		goto out;
	doc.run = run;
	doc.set = on;
	doc.r = &r;
	if ((json = eval_json_text(write_eval, &doc)) == NULL) {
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
