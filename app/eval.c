/* eval.c: measure a run on a set, and store the evaluation. */
#include "config.h"

#include "eval.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "evalreport.h"
#include "json.h"
#include "predict.h"
#include "store-eval.h"
#include "store-run.h"
#include "utterance.h"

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
