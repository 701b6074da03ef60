/* train-job.c: a mapping trained on a stored set, recorded live. */
#include "config.h"

#include "train-job.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "featureset.h"
#include "mlp.h"
#include "run.h"
#include "store.h"
#include "store-set.h"

/* What the epoch callback needs. */
struct live {
	struct run_record rec;
	int nnets, max_epochs;
	struct train_pace pace;
	progress_fn progress;
	void *progress_ctx;
	int failed;
};

/* Record the epoch and report the progress; stop when asked. */
static int
on_epoch(void *ctx, const struct train_epoch *e)
{
	struct live *lv = ctx;
	char stage[32];

	if (run_record_epoch(&lv->rec, e) != 0) {
		lv->failed = 1;
		return 1;
	}
	if (lv->progress == NULL)
		return 0;
	/* How far by what the algorithm will really do (the stopping rule,
	 * from the networks done), as the workbench shows it. */
	train_pace_add(&lv->pace, e);
	snprintf(stage, sizeof stage, "net %d/%d", e->net + 1, lv->nnets);
	return lv->progress(lv->progress_ctx, lv->nnets *
	    train_pace_fraction(&lv->pace, lv->nnets, lv->max_epochs),
	    lv->nnets, stage) != 0;
}

/* Load both sets; the store is open. */
static int
load_sets(struct store *st, const struct train_request *a,
    struct featureset *tr, struct featureset *va, struct averr *err)
{
	featureset_init(tr);
	featureset_init(va);
	if (store_set_get(st, a->train, tr, err) != 0)
		return -1;
	if (store_set_get(st, a->valid, va, err) != 0) {
		featureset_free(tr);
		return -1;
	}
	if (tr->visual.rows == 0 || va->visual.rows == 0) {
		averr_set(err, "%s has no visual track to learn from",
		    tr->visual.rows == 0 ? tr->name : va->name);
	} else if (tr->audio.cols != va->audio.cols) {
		averr_set(err, "%s has %zu audio dimensions, %s has %zu",
		    tr->name, tr->audio.cols, va->name, va->audio.cols);
	} else if (featureset_speech_frames(tr) == 0) {
		averr_set(err, "%s has no speech frames to train on",
		    tr->name);
	} else if (train_check(&a->t.o, (int)tr->audio.cols,
	    featureset_speech_frames(tr), err) == 0) {
		return 0;
	}
	featureset_free(tr);
	featureset_free(va);
	return -1;
}

int
app_train(const char *db_path, struct train_request *q,
    struct train_made *made, struct averr *err)
{
	struct featureset tr, va;
	struct store *st;
	struct averr ferr;
	struct live lv;
	struct run_start rs;
	char *weights = NULL;
	int trc, rc = -1;

	memset(made, 0, sizeof *made);
	model_init(&made->model);
	if (store_open(&st, db_path, STORE_OPEN_EXISTING, err) != 0)
		return -1;
	if (load_sets(st, q, &tr, &va, err) != 0) {
		store_close(st);
		return -1;
	}
	memset(&lv, 0, sizeof lv);
	lv.progress = q->progress;
	lv.progress_ctx = q->progress_ctx;
	err->msg[0] = '\0';
	/* the run is recorded before training starts, in its own
	 * transaction, so that others see it running; not when training
	 * cannot start for want of memory */
	memset(&rs, 0, sizeof rs);
	rs.name = q->name;
	rs.opts = &q->t.o;
	rs.train = &tr;
	rs.valid = &va;
	if (mlp_blas_headroom(err) != 0 ||
	    run_record_begin(&lv.rec, st, &rs, err) != 0)
		goto out;
	lv.nnets = lv.rec.nnets;
	lv.max_epochs = q->t.o.max_epochs;
	train_pace_init(&lv.pace);
	q->t.o.trace = train_trace_open();
	trc = train_model(&made->model, &tr, &va, &q->t.o, on_epoch, &lv,
	    &made->res, err);
	if (q->t.o.trace != NULL)
		fclose(q->t.o.trace);
	q->t.o.trace = NULL;
	if (lv.failed) {
		*err = lv.rec.err;
		trc = -1;
	}
	if (trc == 0 && model_format(&made->model, &weights, err) != 0)
		trc = -1;
	/* the end of the run: the last epochs and the result together */
	if (run_record_finish(&lv.rec, trc, &made->res, weights, err->msg,
	    &ferr) != 0) {
		if (trc == 0)
			*err = ferr;
		goto out;
	}
	snprintf(made->name, sizeof made->name, "%s", lv.rec.name);
	made->stopped = made->res.stop == TRAIN_STOP_CANCEL;
	/* the same words as show's "usable" line */
	if (trc == 0 && made->stopped) {
		struct averr uerr;

		if (run_usable_named(st, made->name, made->stop_why,
		    sizeof made->stop_why, &uerr) < 0)
			snprintf(made->stop_why, sizeof made->stop_why,
			    "was stopped");
	}
	rc = trc;
out:
	run_record_free(&lv.rec);
	free(weights);
	featureset_free(&tr);
	featureset_free(&va);
	store_close(st);
	return rc;
}
