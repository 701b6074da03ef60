/* cmd-eval.h: what eval, compare and cv share. */
#ifndef AVANIM_CMD_EVAL_H
#define AVANIM_CMD_EVAL_H

#include "featureset.h"
#include "metrics.h"
#include "model.h"
#include "store.h"

/* Refuse a set without a visual track or utterances to measure on. */
int eval_check_set(const struct featureset *fs, struct averr *err);

/*
 * Measure model on the non-silent frames of fs: the track exactly as
 * "avanim predict" makes it (predict_track), then the metrics, added to
 * m (so that folds pool).
 */
int eval_model_on_set(const struct model *model, const struct featureset *fs,
    struct metrics *m, struct averr *err);

/* Measure the stored run named run on fs; *out as metrics_finish. */
int eval_run_on_set(struct store *st, const char *run,
    const struct featureset *fs, struct metrics_result *out,
    struct averr *err);

/*
 * Store an evaluation of kind ("eval" or "cv") in one transaction, with
 * result as its JSON text; *id is its id.
 */
int eval_store(struct store *st, const char *kind, const char *run,
    const char *set, const struct metrics_result *r, const char *result,
    int64_t *id, struct averr *err);

#endif
