/* eval.h: measure a run on a set and store the evaluation; what eval,
 * compare, cv, demo and the workbench share. */
#ifndef AVANIM_APP_EVAL_H
#define AVANIM_APP_EVAL_H

#include "featureset.h"
#include "json.h"
#include "metrics.h"
#include "model.h"
#include "run.h"
#include "store.h"

/* A JSON document made by write(j, arg) as malloc'd text (NULL when out
 * of memory). */
char *eval_json_text(void (*write)(struct json *j, const void *arg),
    const void *arg);

/* The JSON of an evaluation of run on set, as "avanim eval" stores and
 * prints it (malloc'd text, NULL when out of memory). */
char *eval_doc_json(const char *run, const char *set,
    const struct metrics_result *r);

/* Refuse a set without a visual track or utterances to measure on. */
int eval_check_set(const struct featureset *fs, struct averr *err);

/*
 * Measure model on the non-silent frames of fs: the track exactly as
 * "avanim predict" makes it (predict_track), then the metrics, added to
 * m and, when it is not NULL, to also (so that folds pool).
 */
int eval_model_on_set(const struct model *model, const struct featureset *fs,
    struct metrics *m, struct metrics *also, struct averr *err);

/* Measure the stored run named run on fs; *out as metrics_finish. A
 * run without usable weights is refused, and note (size bytes, may be
 * NULL) says what is used of a stopped one (run_load_model). */
int eval_run_on_set(struct store *st, const char *run,
    const struct featureset *fs, struct metrics_result *out, char *note,
    size_t size, struct averr *err);

/*
 * Store an evaluation of kind ("eval" or "cv") in one transaction, with
 * result as its JSON text; *id is its id. With replaced not NULL, it
 * replaces the evaluation of the same kind of the run on the set if
 * there is one (keeping its id), and *replaced says whether it did.
 */
int eval_store(struct store *st, const char *kind, const char *run,
    const char *set, const struct metrics_result *r, const char *result,
    int64_t *id, int *replaced, struct averr *err);

/* What avanim eval measures. Strings are borrowed. */
struct eval_request {
	const char *run;	/* the run's name */
	const char *on;		/* the set's */
	int add_new;		/* add an evaluation rather than replace the
				 * run's on the set */
	int json;		/* print the JSON (the command's) */
};

/* What it measured and stored. */
struct eval_made {
	struct metrics_result r;
	char *json;		/* the stored document, malloc'd */
	int64_t id;
	int replaced;		/* it replaced an earlier evaluation */
	char note[RUN_WHY_MAX + 256];	/* a stopped run's warning, or "" */
};

/* Measure q->run on q->on in the store at db_path and store the
 * evaluation (eval_run_on_set, eval_store). Free made with
 * eval_made_free, also on failure. */
int app_eval(const char *db_path, const struct eval_request *q,
    struct eval_made *made, struct averr *err);
void eval_made_free(struct eval_made *made);

/* The note of each run app_compare measures. */
typedef char eval_note[RUN_WHY_MAX + 256];

/* Measure each of runs[0..n) on the set named on in the store at
 * db_path (eval_run_on_set) into r[k] (zeroed first; the caller frees
 * each with metrics_result_free, also on failure), notes[k] getting
 * what a stopped run's users say; stops at the first that fails. */
int app_compare(const char *db_path, const char *on, char *const *runs,
    int n, struct metrics_result *r, eval_note *notes, struct averr *err);

#endif
