/* eval.c: measure a run on a set, and store the evaluation. */
#include "config.h"

#include "eval.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "evalreport.h"
#include "json.h"
#include "predict.h"
#include "run.h"
#include "store-set.h"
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

/* The metrics of track against fs's own on fs's non-silent frames,
 * added to m and also (when not NULL). */
static int
eval_track_on_set(const struct matrix *track, const struct featureset *fs,
    struct metrics *m, struct metrics *also, struct averr *err)
{
	unsigned char *speech;
	int rc;

	if (utterance_speech_mask(fs, &speech, err) != 0)
		return -1;
	rc = metrics_add(m, &fs->visual, track, speech, fs->segs, fs->nsegs,
	    err);
	if (rc == 0 && also != NULL)
		rc = metrics_add(also, &fs->visual, track, speech, fs->segs,
		    fs->nsegs, err);
	free(speech);
	return rc;
}

int
eval_model_on_set(const struct model *model, const struct featureset *fs,
    struct metrics *m, struct metrics *also, struct averr *err)
{
	struct matrix track;
	int rc;

	if (eval_check_set(fs, err) != 0)
		return -1;
	if (predict_track(model, fs, &track, err) != 0)
		return -1;
	rc = eval_track_on_set(&track, fs, m, also, err);
	matrix_free(&track);
	return rc;
}

int
eval_run_on_set(struct store *st, const char *run,
    const struct featureset *fs, struct metrics_result *out, char *note,
    size_t size, struct averr *err)
{
	struct matrix track;
	struct metrics m;
	int rc;

	memset(out, 0, sizeof *out);
	if (eval_check_set(fs, err) != 0 ||
	    app_run_track(st, run, fs, &track, NULL, note, size, err) != 0)
		return -1;
	metrics_init(&m);
	rc = eval_track_on_set(&track, fs, &m, NULL, err);
	if (rc == 0)
		rc = metrics_finish(&m, out, err);
	metrics_free(&m);
	matrix_free(&track);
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

int
app_eval(const char *db_path, const struct eval_request *q,
    struct eval_made *made, struct averr *err)
{
	struct store *st;
	struct featureset fs;
	int rc = -1;

	memset(made, 0, sizeof *made);
	if (store_open(&st, db_path, STORE_OPEN_EXISTING, err) != 0)
		return -1;
	featureset_init(&fs);
	if (store_set_get(st, q->on, &fs, err) != 0 ||
	    eval_run_on_set(st, q->run, &fs, &made->r, made->note,
	    sizeof made->note, err) != 0)
		goto out;
	if ((made->json = eval_doc_json(q->run, q->on, &made->r)) == NULL) {
		averr_set(err, "out of memory");
		goto out;
	}
	rc = eval_store(st, "eval", q->run, q->on, &made->r, made->json,
	    &made->id, q->add_new ? NULL : &made->replaced, err);
out:
	featureset_free(&fs);
	store_close(st);
	return rc;
}

void
eval_made_free(struct eval_made *made)
{
	free(made->json);
	metrics_result_free(&made->r);
	made->json = NULL;
}

int
app_compare(const char *db_path, const char *on, char *const *runs,
    int n, struct metrics_result *r, eval_note *notes, struct averr *err)
{
	struct store *st;
	struct featureset fs;
	int rc = 0;

	memset(r, 0, (size_t)n * sizeof *r);
	for (int k = 0; k < n; k++)
		notes[k][0] = '\0';
	if (store_open(&st, db_path, STORE_OPEN_EXISTING, err) != 0)
		return -1;
	if (store_set_get(st, on, &fs, err) != 0) {
		store_close(st);
		return -1;
	}
	for (int k = 0; k < n && rc == 0; k++)
		rc = eval_run_on_set(st, runs[k], &fs, &r[k], notes[k],
		    sizeof notes[k], err);
	featureset_free(&fs);
	store_close(st);
	return rc;
}
