/* cv.c: cross-validation by repetition on a stored set. */
#include "config.h"

#include "cv.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "eval.h"
#include "evalreport.h"
#include "featureset.h"
#include "json.h"
#include "model.h"
#include "store.h"
#include "store-set.h"
#include "train.h"
#include "utterance.h"

/* Train on all repetitions but test and valid, stop early on valid,
 * measure on test: into pooled and the fold's own figures. */
static int
run_fold(const struct featureset *fs, const struct cv_request *a, int per,
    struct cv_fold *f, struct metrics *pooled, struct averr *err)
{
	int lo[CV_MAX_REPS], hi[CV_MAX_REPS], n = 0, rc = -1;
	int tl = f->test_rep * per, th = tl + per - 1;
	int vl = f->valid_rep * per, vh = vl + per - 1;
	struct featureset tr, va, te;
	struct model model;
	struct train_result res;
	struct metrics own;
	struct metrics_result r;

	for (int k = 0; k < a->reps; k++)
		if (k != f->test_rep && (f->valid_rep < 0 ||
		    k != f->valid_rep)) {
			lo[n] = k * per;
			hi[n++] = k * per + per - 1;
		}
	featureset_init(&tr);
	featureset_init(&va);
	featureset_init(&te);
	model_init(&model);
	metrics_init(&own);
	if (utterance_subset(fs, lo, hi, n, &tr, err) != 0 ||
	    (f->valid_rep >= 0 &&
	    utterance_subset(fs, &vl, &vh, 1, &va, err) != 0) ||
	    utterance_subset(fs, &tl, &th, 1, &te, err) != 0)
		goto out;
	tr.name = strdup("train");
	va.name = strdup("valid");
	te.name = strdup("test");
	f->train_frames = featureset_speech_frames(&tr);
	if (a->t.o.trace != NULL)
		fprintf(a->t.o.trace, "fold %d test repetition %d\n",
		    f->test_rep + 1, f->test_rep + 1);
	if (train_model(&model, &tr, f->valid_rep >= 0 ? &va : NULL, &a->t.o,
	    NULL, NULL, &res, err) != 0 ||
	    eval_model_on_set(&model, &te, pooled, &own, err) != 0 ||
	    metrics_finish(&own, &r, err) != 0)
		goto out;
	f->test = r.overall;
	f->epochs = res.epochs;
	f->elapsed_s = res.elapsed_s;
	metrics_result_free(&r);
	rc = 0;
out:
	if (rc != 0) {
		char what[64];

		snprintf(what, sizeof what, "fold %d (repetition %d held out)",
		    f->test_rep + 1, f->test_rep + 1);
		averr_prefix(err, what);
	}
	metrics_free(&own);
	model_free(&model);
	featureset_free(&tr);
	featureset_free(&va);
	featureset_free(&te);
	return rc;
}

static void
json_rmse(struct json *j, const double *v)
{
	static const char *const key[METRIC_SLOTS] = { "w", "h1", "h2", "all" };

	json_key(j, "rmse");
	json_object_begin(j);
	for (int d = 0; d < METRIC_SLOTS; d++)
		json_kv_double(j, key[d], v[d]);
	json_object_end(j);
}

struct cv_doc {
	const struct cv_request *a;
	const struct metrics_result *r;
	const struct cv_fold *folds;
	double elapsed_s;
};

/* The JSON of the cross-validation, as stored and printed. */
static void
write_cv(struct json *j, const void *arg)
{
	const struct cv_doc *doc = arg;
	const struct cv_request *a = doc->a;
	const struct cv_fold *folds = doc->folds;
	const struct train_opts *o = &a->t.o;

	json_object_begin(j);
	json_kv_string(j, "kind", "cv");
	json_kv_string(j, "set", a->on);
	json_kv_string(j, "by", "repetition");
	json_kv_int(j, "reps", a->reps);
	/* what a sweep called the configuration, or null */
	json_kv_string(j, "label", a->label);
	json_key(j, "config");
	json_object_begin(j);
	train_config_members(j, o);
	json_object_end(j);
	json_kv_double(j, "elapsed_s", doc->elapsed_s);
	evalreport_json(j, doc->r);
	json_key(j, "folds");
	json_array_begin(j);
	for (int k = 0; k < a->reps; k++) {
		json_object_begin(j);
		json_kv_int(j, "test_rep", folds[k].test_rep + 1);
		if (folds[k].valid_rep >= 0)
			json_kv_int(j, "valid_rep", folds[k].valid_rep + 1);
		json_kv_int(j, "train_frames",
		    (int64_t)folds[k].train_frames);
		json_kv_int(j, "frames", (int64_t)folds[k].test.frames);
		json_rmse(j, folds[k].test.rmse);
		json_kv_int(j, "epochs", folds[k].epochs);
		json_kv_double(j, "elapsed_s", folds[k].elapsed_s);
		json_object_end(j);
	}
	json_array_end(j);
	json_object_end(j);
}

/* The set fs and the evaluation into the shard store at path (made
 * when missing), in one transaction; a set of that name already there
 * must be the same. */
static int
store_in_shard(const char *path, struct featureset *fs,
    const struct metrics_result *r, const char *json, int64_t *id,
    struct averr *err)
{
	struct store *sh;
	int have, rc;

	if (store_open(&sh, path, STORE_OPEN_CREATE, err) != 0)
		return -1;
	if ((have = store_set_exists(sh, fs->name, err)) < 0) {
		store_close(sh);
		return -1;
	}
	rc = 0;
	if (!have) {
		if (store_begin(sh, err) != 0) {
			store_close(sh);
			return -1;
		}
		rc = store_set_put(sh, fs, 0, err);
		if (rc == 0)
			rc = store_commit(sh, err);
		else
			store_rollback(sh);
	}
	if (rc == 0)
		rc = eval_store(sh, "cv", NULL, fs->name, r, json, id, NULL, err);
	store_close(sh);
	return rc;
}

/* Whether fs (named on) can be cross-validated in *reps repetitions:
 * it has a visual track and its utterances make them; *reps 0 becomes
 * the number of repetitions of len utterances, those training counts,
 * so that a fold is one of them (demo/train's 12, not 8 of 15). */
static int
set_folds(const struct featureset *fs, const char *on, int len, int *reps,
    struct averr *err)
{
	int n = fs->nsegs / len;

	if (eval_check_set(fs, err) != 0)
		return -1;
	if (*reps == 0 && (fs->nsegs == 0 || fs->nsegs % len != 0 ||
	    n > CV_MAX_REPS))
		return averr_set(err, "%s: %d utterances are not repetitions "
		    "of %d (give their number with --reps)", on, fs->nsegs,
		    len);
	if (*reps == 0 && n < 3)
		return averr_set(err, "%s: %d utterances are %d repetition%s "
		    "of %d, and cross-validation needs 3 (or give their "
		    "number with --reps)", on, fs->nsegs, n, n == 1 ? "" : "s",
		    len);
	if (*reps == 0)
		*reps = n;
	if (fs->nsegs == 0 || fs->nsegs % *reps != 0)
		return averr_set(err, "%s: %d utterances do not make %d "
		    "repetitions of the same length (see --reps)", on,
		    fs->nsegs, *reps);
	return 0;
}

int
app_cv_check(const char *db_path, const char *on, int *reps,
    struct averr *err)
{
	struct store *st;
	struct featureset fs;
	struct train_opts o;
	int rc;

	train_opts_default(&o);
	if (store_open(&st, db_path, STORE_OPEN_EXISTING, err) != 0)
		return -1;
	rc = store_set_get(st, on, &fs, err);
	if (rc == 0) {
		rc = set_folds(&fs, on, o.rep_len, reps, err);
		featureset_free(&fs);
	}
	store_close(st);
	return rc;
}

int
app_cv(const char *db_path, struct cv_request *a, struct cv_made *made,
    struct averr *err)
{
	struct store *st;
	struct featureset fs;
	struct metrics pooled;
	struct cv_doc doc;
	double t0;
	int per, rc = -1;

	memset(made, 0, sizeof *made);
	if (store_open(&st, db_path, STORE_OPEN_EXISTING, err) != 0)
		return -1;
	metrics_init(&pooled);
	if (store_set_get(st, a->on, &fs, err) != 0) {
		store_close(st);
		return -1;
	}
	if (set_folds(&fs, a->on, a->t.o.rep_len, &a->reps, err) != 0)
		goto out;
	per = fs.nsegs / a->reps;
	a->t.o.rep_len = per;
	a->t.o.trace = train_trace_open();
	t0 = progress_now();
	for (int k = 0; k < a->reps; k++) {
		struct cv_fold *f = &made->folds[k];

		f->test_rep = k;
		/* a committee by repetition stops on training repetitions:
		 * no repetition is set aside */
		f->valid_rep = a->t.o.stop_on == TRAIN_STOP_ON_REP ? -1 :
		    (k + 1) % a->reps;
		if (a->progress != NULL)
			a->progress(a->progress_ctx, k, (double)a->reps, "fold");
		if (run_fold(&fs, a, per, f, &pooled, err) != 0)
			goto out;
	}
	if (metrics_finish(&pooled, &made->r, err) != 0)
		goto out;
	doc.a = a;
	doc.r = &made->r;
	doc.folds = made->folds;
	doc.elapsed_s = progress_now() - t0;
	if ((made->json = eval_json_text(write_cv, &doc)) == NULL) {
		averr_set(err, "out of memory");
		goto out;
	}
	if (a->shard != NULL ? store_in_shard(a->shard, &fs, &made->r,
	    made->json, &made->id, err) != 0 : eval_store(st, "cv", NULL,
	    a->on, &made->r, made->json, &made->id, NULL, err) != 0)
		goto out;
	made->elapsed_s = progress_now() - t0;
	rc = 0;
out:
	if (a->t.o.trace != NULL)
		fclose(a->t.o.trace);
	a->t.o.trace = NULL;
	metrics_free(&pooled);
	featureset_free(&fs);
	store_close(st);
	return rc;
}

void
cv_made_free(struct cv_made *made)
{
	free(made->json);
	made->json = NULL;
	metrics_result_free(&made->r);
}
