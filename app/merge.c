/* merge.c: shard stores merged into a store, in one transaction. */
#include "config.h"

#include "merge.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "featureset.h"
#include "fileio.h"
#include "store.h"
#include "store-eval.h"
#include "store-run.h"
#include "store-set.h"

/* The digest of a set's frames: its audio and visual matrices. */
static void
frames_digest(const struct featureset *fs, char out[65])
{
	char a[65], v[65], both[130];

	sha256_hex(fs->audio.data, fs->audio.rows * fs->audio.cols *
	    sizeof(double), a);
	sha256_hex(fs->visual.data, fs->visual.rows * fs->visual.cols *
	    sizeof(double), v);
	snprintf(both, sizeof both, "%s%s", a, v);
	sha256_hex(both, strlen(both), out);
}

/* The shard's set name into the store: added when missing, refused when
 * the store's differs (the source sha256 or the frames). */
static int
merge_set(struct store *st, struct store *sh, const char *shard,
    const char *name, struct merge_counts *n, struct averr *err)
{
	struct featureset a, b;
	char da[65], db[65];
	int rc = -1, have;

	featureset_init(&a);
	featureset_init(&b);
	if (store_set_get(sh, name, &a, err) != 0)
		goto out;
	if ((have = store_set_exists(st, name, err)) < 0)
		goto out;
	if (!have) {
		rc = store_set_put(st, &a, 0, err);
		n->sets += rc == 0;
		goto out;
	}
	if (store_set_get(st, name, &b, err) != 0)
		goto out;
	frames_digest(&a, da);
	frames_digest(&b, db);
	if (strcmp(a.sha256, b.sha256) != 0 || strcmp(da, db) != 0) {
		averr_set(err, "%s: set %s differs from the store's (sha256 "
		    "%.12s of %s, the store's %.12s of %s)", shard, name,
		    strcmp(a.sha256, b.sha256) != 0 ? a.sha256 : da,
		    strcmp(a.sha256, b.sha256) != 0 ? "its source" :
		    "its frames", strcmp(a.sha256, b.sha256) != 0 ?
		    b.sha256 : db, strcmp(a.sha256, b.sha256) != 0 ?
		    "its source" : "its frames");
		goto out;
	}
	rc = 0;
out:
	featureset_free(&a);
	featureset_free(&b);
	return rc;
}

static int
same_text(const char *a, const char *b)
{
	return (a == NULL && b == NULL) ||
	    (a != NULL && b != NULL && strcmp(a, b) == 0);
}

/* The shard's finished run r into the store with its curves and
 * weights; skipped when the store has the same run, refused when it has
 * another of that name. */
static int
merge_run(struct store *st, struct store *sh, const char *shard,
    const struct run_info *r, struct merge_counts *n, struct averr *err)
{
	struct run_info old;
	struct run_new rn;
	struct train_epoch *curves = NULL;
	char *weights = NULL, *oldw = NULL;
	size_t nc = 0;
	int64_t id;
	int rc = -1;

	if (strcmp(r->status, "running") == 0)
		return 0;
	if (r->has_weights && store_run_weights(sh, r->name, &weights,
	    err) != 0)
		return -1;
	if (store_run_get(st, r->name, &old, err) == 0) {
		int same = same_text(old.config, r->config) &&
		    (!old.has_weights || store_run_weights(st, old.name, &oldw,
		    err) == 0) && same_text(oldw, weights);

		store_run_free(&old);
		if (!same) {
			averr_set(err, "%s: run %s is another run than the "
			    "store's of that name", shard, r->name);
			goto out;
		}
		n->same++;
		rc = 0;
		goto out;
	}
	if (store_run_curves(sh, r->id, &curves, &nc, err) != 0)
		goto out;
	memset(&rn, 0, sizeof rn);
	rn.name = r->name;
	rn.algo = r->algo;
	rn.hidden = r->hidden;
	rn.nets = r->nets;
	rn.config = r->config;
	rn.train_set = r->train_set;
	rn.valid_set = r->valid_set;
	rn.seed = r->seed;
	rn.max_epochs = r->max_epochs;
	if (store_run_begin(st, &rn, &id, err) != 0 ||
	    store_run_progress(st, id, curves, nc, r->epochs, r->elapsed_s,
	    err) != 0 ||
	    store_run_finish(st, id, r->status, r->stop_reason != NULL ?
	    r->stop_reason : "none", r->best_epoch, r->best_valid_mse,
	    r->epochs, r->elapsed_s, weights, err) != 0)
		goto out;
	n->runs++;
	rc = 0;
out:
	free(curves);
	free(weights);
	free(oldw);
	return rc;
}

/* Whether the store holds an evaluation like ev (kind, run, set and
 * result, which has its timings). */
static int
have_eval(struct store *st, const struct eval_record *ev, int *have,
    struct averr *err)
{
	struct eval_record *list;
	size_t n;

	*have = 0;
	if (store_eval_list(st, &list, &n, err) != 0)
		return -1;
	for (size_t k = 0; k < n && !*have; k++) {
		struct eval_record full;

		if (strcmp(list[k].kind, ev->kind) != 0 ||
		    !same_text(list[k].set_name, ev->set_name) ||
		    !same_text(list[k].run_name, ev->run_name))
			continue;
		if (store_eval_get(st, list[k].id, &full, err) != 0) {
			store_eval_list_free(list, n);
			return -1;
		}
		*have = same_text(full.result, ev->result);
		store_eval_free(&full);
	}
	store_eval_list_free(list, n);
	return 0;
}

static int
merge_evals(struct store *st, struct store *sh, struct merge_counts *cnt,
    struct averr *err)
{
	struct eval_record *list;
	size_t n;
	int rc = 0;

	if (store_eval_list(sh, &list, &n, err) != 0)
		return -1;
	for (size_t k = 0; k < n && rc == 0; k++) {
		struct eval_record ev;
		int have;

		if (store_eval_get(sh, list[k].id, &ev, err) != 0) {
			rc = -1;
			break;
		}
		rc = have_eval(st, &ev, &have, err);
		if (rc == 0 && have)
			cnt->same++;
		else if (rc == 0 && (rc = store_eval_put(st, &ev, err)) == 0)
			cnt->evals++;
		store_eval_free(&ev);
	}
	store_eval_list_free(list, n);
	return rc;
}

/* Everything of one shard into st (inside the transaction). */
static int
merge_shard(struct store *st, const char *path, struct merge_counts *cnt,
    struct averr *err)
{
	struct store *sh;
	struct set_summary *sets = NULL;
	struct run_info *runs = NULL;
	size_t ns = 0, nr = 0;
	int rc = -1;

	if (file_check_regular(path, err) != 0)
		return -1;
	if (store_open(&sh, path, STORE_OPEN_EXISTING, err) != 0)
		return averr_prefix(err, path);
	if (store_set_list(sh, &sets, &ns, err) != 0)
		goto out;
	for (size_t k = 0; k < ns; k++)
		if (merge_set(st, sh, path, sets[k].name, cnt, err) != 0)
			goto out;
	if (store_run_list(sh, &runs, &nr, err) != 0)
		goto out;
	for (size_t k = 0; k < nr; k++)
		if (merge_run(st, sh, path, &runs[k], cnt, err) != 0)
			goto out;
	rc = merge_evals(st, sh, cnt, err);
out:
	store_set_summaries_free(sets, ns);
	store_run_list_free(runs, nr);
	store_close(sh);
	return rc;
}

int
app_merge(const char *db_path, char *const *shards, int n,
    struct merge_counts *cnt, struct averr *err)
{
	struct store *st;

	memset(cnt, 0, sizeof *cnt);
	if (store_open(&st, db_path, STORE_OPEN_EXISTING, err) != 0)
		return -1;
	if (store_begin(st, err) != 0) {
		store_close(st);
		return -1;
	}
	for (int k = 0; k < n; k++)
		if (merge_shard(st, shards[k], cnt, err) != 0) {
			store_rollback(st);
			store_close(st);
			return -1;
		}
	if (store_commit(st, err) != 0) {
		store_close(st);
		return -1;
	}
	store_close(st);
	return 0;
}
