/* store-eval.h: evaluations (eval and cv results) in the store. */
#ifndef AVANIM_STORE_EVAL_H
#define AVANIM_STORE_EVAL_H

#include <stddef.h>
#include <stdint.h>

#include "store.h"

/*
 * One evaluation: a run (or a cross-validation) measured on a set. The
 * RMSEs are the overall ones over the non-silent frames, in the units of
 * the visual track (pixels): w, h1, h2 and all three. result is the JSON
 * that "eval --json" (or "cv --json") prints. Strings are owned (free
 * with store_eval_free); NULL when unknown.
 */
struct eval_record {
	int64_t id;
	char kind[8];		/* "eval", "cv" or "sync" */
	char *run_name;		/* the run, NULL for cv */
	char *set_name;
	int64_t frames;		/* frames measured */
	double rmse[4];		/* w, h1, h2, all */
	char *result;		/* JSON; NULL in a list */
	char created[32];
};

/*
 * Store ev; sets ev->id. The run and the set are looked up by name to
 * link them (the evaluation goes when they are deleted); the names are
 * kept as text too. Call inside a transaction.
 */
int store_eval_put(struct store *st, struct eval_record *ev,
    struct averr *err);

/*
 * Store ev in place of the newest evaluation of the same kind of the
 * same run on the same set (its id kept, its time now), or as a new one
 * when there is none; *replaced says which. Call inside a transaction.
 */
int store_eval_replace(struct store *st, struct eval_record *ev,
    int *replaced, struct averr *err);

/*
 * Store ev in place of the evaluation with this id (its id kept, its
 * time now); sets ev->id. Call inside a transaction.
 */
int store_eval_update(struct store *st, int64_t id, struct eval_record *ev,
    struct averr *err);

/* Load the evaluation with this id, result included. */
int store_eval_get(struct store *st, int64_t id, struct eval_record *ev,
    struct averr *err);

/* All evaluations, oldest first, without their result; *out owned by the
 * caller (free with store_eval_list_free). */
int store_eval_list(struct store *st, struct eval_record **out, size_t *n,
    struct averr *err);

void store_eval_free(struct eval_record *ev);
void store_eval_list_free(struct eval_record *list, size_t n);

#endif
