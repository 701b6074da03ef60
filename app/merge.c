/* merge.c: shard stores into this one, ids translated. */
#include "config.h"

#include "merge.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "evalreport.h"
#include "featureset.h"
#include "fileio.h"
#include "metrics.h"
#include "store.h"
#include "store-eval.h"
#include "store-export.h"
#include "store-face.h"
#include "store-run.h"
#include "store-set.h"
#include "synceval.h"
#include "vec.h"

/* A shard's id and the target's for the same object. */
struct id_pair {
	int64_t from, to;
};

struct id_map {
	struct id_pair *v;
	size_t n, cap;
};

/* One shard being merged into st. */
struct merge_job {
	struct store *st, *sh;
	const char *shard;
	struct id_map sets, runs;
	struct merge_counts *cnt;
};

static int
map_add(struct id_map *m, int64_t from, int64_t to, struct averr *err)
{
	if (VEC_GROW(m->v, m->n + 1, m->cap) != 0)
		return averr_set(err, "out of memory");
	m->v[m->n].from = from;
	m->v[m->n++].to = to;
	return 0;
}

/* The target's id for the shard's from, 0 when it has none. */
static int64_t
map_get(const struct id_map *m, int64_t from)
{
	for (size_t k = 0; from > 0 && k < m->n; k++)
		if (m->v[k].from == from)
			return m->v[k].to;
	return 0;
}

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

/* The target's set of a's name is a's (same source and frames): its id
 * mapped to; else refused. */
static int
same_set(struct merge_job *j, const struct featureset *a, struct averr *err)
{
	struct featureset b;
	char da[65], db[65];
	int src, rc = -1;

	featureset_init(&b);
	if (store_set_get(j->st, a->name, &b, err) != 0)
		goto out;
	frames_digest(a, da);
	frames_digest(&b, db);
	src = strcmp(a->sha256, b.sha256) != 0;
	if (src || strcmp(da, db) != 0) {
		averr_set(err, "%s: set %s differs from the store's (sha256 "
		    "%.12s of %s, the store's %.12s of %s)", j->shard, a->name,
		    src ? a->sha256 : da, src ? "its source" : "its frames",
		    src ? b.sha256 : db, src ? "its source" : "its frames");
		goto out;
	}
	/* the shards of one sweep share their sets: not counted */
	rc = map_add(&j->sets, a->id, b.id, err);
out:
	featureset_free(&b);
	return rc;
}

static int merge_set_id(struct merge_job *j, int64_t id, int depth,
    struct averr *err);

/* The set of the shard named name (merged first: a set's parent and the
 * set that holds its sound), 0 when the shard has none so named. */
static int
merge_set_named(struct merge_job *j, const char *name, int depth,
    struct averr *err)
{
	struct featureset fs;
	int rc;

	featureset_init(&fs);
	if (store_set_get(j->sh, name, &fs, err) != 0)
		/* none so named, unless the shard failed to say */
		return store_failure(j->sh) != NULL ? -1 : 0;
	rc = merge_set_id(j, fs.id, depth, err);
	featureset_free(&fs);
	return rc;
}

/* Copy the shard's sound files of set from into the target's set to. */
static int
copy_sounds(struct merge_job *j, int64_t from, int64_t to, struct averr *err)
{
	struct set_sound *s = NULL;
	int n = 0, rc;

	if (store_set_sounds(j->sh, from, &s, &n, err) != 0)
		return -1;
	rc = n > 0 ? store_set_put_sounds(j->st, to, s, n, err) : 0;
	store_set_sounds_free(s, n);
	return rc;
}

/*
 * The shard's set id into the target, once: added when missing (with
 * its segments, derived track and sound files, its sound set id the
 * target's), mapped to the target's when the same set is there, refused
 * when another of its name is.
 */
static int
merge_set_id(struct merge_job *j, int64_t id, int depth, struct averr *err)
{
	struct featureset fs;
	int64_t sound_from;
	int have, rc = -1;

	if (map_get(&j->sets, id) != 0)
		return 0;
	/* parents and sound sets form a chain a few links long; a loop
	 * would be a damaged shard */
	if (depth > 64)
		return averr_set(err, "%s: set %lld: its parents or sound "
		    "sets loop", j->shard, (long long)id);
	featureset_init(&fs);
	if (store_set_get_id(j->sh, id, &fs, err) != 0)
		return averr_prefix(err, j->shard);
	sound_from = fs.sound_set;
	if ((fs.parent != NULL && merge_set_named(j, fs.parent, depth + 1,
	    err) != 0))
		goto out;
	if (sound_from != 0 && sound_from != id &&
	    merge_set_id(j, sound_from, depth + 1, err) != 0)
		goto out;
	if ((have = store_set_exists(j->st, fs.name, err)) < 0)
		goto out;
	if (have) {
		rc = same_set(j, &fs, err);
		goto out;
	}
	/* Ids are the shard's: the target's copy points at the target's
	 * set that holds the sound, or at itself once its files are in. */
	fs.sound_set = sound_from == id ? 0 : map_get(&j->sets, sound_from);
	if (fs.sound_set == 0)
		fs.sound_frame = 0;
	if (store_set_put(j->st, &fs, 0, err) != 0 ||
	    map_add(&j->sets, id, fs.id, err) != 0 ||
	    (sound_from == id && copy_sounds(j, id, fs.id, err) != 0))
		goto out;
	j->cnt->sets++;
	rc = 0;
out:
	featureset_free(&fs);
	return rc;
}

static int
same_text(const char *a, const char *b)
{
	return (a == NULL && b == NULL) ||
	    (a != NULL && b != NULL && strcmp(a, b) == 0);
}

/* The shard's finished run r into the store with its curves and
 * weights; mapped when the store has the same run, refused when it has
 * another of that name. */
static int
merge_run(struct merge_job *j, const struct run_info *r, struct averr *err)
{
	struct run_info old;
	struct run_new rn;
	struct train_epoch *curves = NULL;
	char *weights = NULL, *oldw = NULL;
	size_t nc = 0;
	int64_t id;
	int rc = -1;

	if (strcmp(r->status, "running") == 0) {
		j->cnt->running++;
		return 0;
	}
	if (r->has_weights && store_run_weights(j->sh, r->name, &weights,
	    err) != 0)
		return -1;
	if (store_run_get(j->st, r->name, &old, err) == 0) {
		int same = same_text(old.config, r->config) &&
		    (!old.has_weights || store_run_weights(j->st, old.name,
		    &oldw, err) == 0) && same_text(oldw, weights);

		id = old.id;
		store_run_free(&old);
		if (!same) {
			averr_set(err, "%s: run %s is another run than the "
			    "store's of that name", j->shard, r->name);
			goto out;
		}
		j->cnt->same++;
		rc = map_add(&j->runs, r->id, id, err);
		goto out;
	}
	/* Not found is a new run; a store that failed to answer is an
	 * error, never taken for "not there". */
	if (store_failure(j->st) != NULL) {
		averr_set(err, "%s", store_failure(j->st));
		goto out;
	}
	if (store_run_curves(j->sh, r->id, &curves, &nc, err) != 0)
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
	rn.frontend = r->frontend;
	if (store_run_begin(j->st, &rn, &id, err) != 0 ||
	    store_run_progress(j->st, id, curves, nc, r->epochs, r->elapsed_s,
	    err) != 0 ||
	    store_run_finish(j->st, id, r->status, r->stop_reason != NULL ?
	    r->stop_reason : "none", r->best_epoch, r->best_valid_mse,
	    r->epochs, r->elapsed_s, weights, err) != 0 ||
	    map_add(&j->runs, r->id, id, err) != 0)
		goto out;
	j->cnt->runs++;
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

/* An evaluation's result must read as show reads it: a sync score's
 * as eval --sync --json prints it, the others' as eval --json does. */
static int
check_result(struct merge_job *j, const struct eval_record *ev,
    struct averr *err)
{
	struct metrics_result r;
	struct sync_eval se;
	char name[64];
	int rc;

	snprintf(name, sizeof name, "%s: eval-%lld", j->shard,
	    (long long)ev->id);
	if (ev->result == NULL)
		rc = -1;
	else if (strcmp(ev->kind, "sync") == 0)
		rc = sync_eval_parse(ev->result, name, &se, err);
	else
		rc = evalreport_parse(ev->result, name, &r, err);
	if (rc != 0)
		return averr_set(err, "%s: eval-%lld: its result is not an "
		    "evaluation report (JSON as eval --json prints it)",
		    j->shard, (long long)ev->id);
	if (strcmp(ev->kind, "sync") == 0)
		sync_eval_free(&se);
	else
		metrics_result_free(&r);
	return 0;
}

static int
merge_evals(struct merge_job *j, struct averr *err)
{
	struct eval_record *list;
	size_t n;
	int rc = 0;

	if (store_eval_list(j->sh, &list, &n, err) != 0)
		return -1;
	for (size_t k = 0; k < n && rc == 0; k++) {
		struct eval_record ev;
		int have;

		if (store_eval_get(j->sh, list[k].id, &ev, err) != 0) {
			rc = -1;
			break;
		}
		rc = check_result(j, &ev, err);
		if (rc == 0)
			rc = have_eval(j->st, &ev, &have, err);
		if (rc == 0 && have)
			j->cnt->same++;
		else if (rc == 0 && (rc = store_eval_put(j->st, &ev, err)) == 0)
			j->cnt->evals++;
		store_eval_free(&ev);
	}
	store_eval_list_free(list, n);
	return rc;
}

/* The target's face of that name, 0 when it has none. */
static int
face_id(struct store *st, const char *name, int64_t *id, struct averr *err)
{
	struct face_summary *f;
	size_t n;

	*id = 0;
	if (name == NULL)
		return 0;
	if (store_face_list(st, &f, &n, err) != 0)
		return -1;
	for (size_t k = 0; k < n; k++)
		if (strcmp(f[k].name, name) == 0)
			*id = f[k].id;
	store_face_summaries_free(f, n);
	return 0;
}

static int
merge_exports(struct merge_job *j, struct averr *err)
{
	struct export_record *list;
	size_t n;
	int rc = 0;

	if (store_export_list(j->sh, &list, &n, err) != 0)
		return -1;
	for (size_t k = 0; k < n && rc == 0; k++) {
		struct export_record e = list[k];
		int added;

		e.run_id = map_get(&j->runs, list[k].run_id);
		e.set_id = map_get(&j->sets, list[k].set_id);
		if ((rc = face_id(j->st, e.face_name, &e.face_id, err)) != 0)
			break;
		rc = store_export_copy(j->st, &e, &added, err);
		if (rc == 0) {
			j->cnt->exports += added;
			j->cnt->same += !added;
		}
	}
	store_export_list_free(list, n);
	return rc;
}

/* Everything of one shard into st (inside the transaction). */
static int
merge_shard(struct store *st, const char *path, struct merge_counts *cnt,
    struct averr *err)
{
	struct merge_job j;
	struct set_summary *sets = NULL;
	struct run_info *runs = NULL;
	size_t ns = 0, nr = 0;
	int rc = -1;

	memset(&j, 0, sizeof j);
	j.st = st;
	j.shard = path;
	j.cnt = cnt;
	if (file_check_regular(path, err) != 0)
		return -1;
	if (store_open(&j.sh, path, STORE_OPEN_READONLY, err) != 0)
		return -1;
	if (store_read_begin(j.sh, err) != 0 ||
	    store_set_list(j.sh, &sets, &ns, err) != 0)
		goto out;
	for (size_t k = 0; k < ns; k++)
		if (merge_set_id(&j, sets[k].id, 0, err) != 0)
			goto out;
	if (store_run_list(j.sh, &runs, &nr, err) != 0)
		goto out;
	for (size_t k = 0; k < nr; k++)
		if (merge_run(&j, &runs[k], err) != 0)
			goto out;
	if (merge_evals(&j, err) != 0 || merge_exports(&j, err) != 0)
		goto out;
	rc = 0;
out:
	store_set_summaries_free(sets, ns);
	store_run_list_free(runs, nr);
	store_read_end(j.sh);
	store_close(j.sh);
	free(j.sets.v);
	free(j.runs.v);
	return rc;
}

int
app_merge(const char *db_path, char *const *paths, int n,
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
		if (merge_shard(st, paths[k], cnt, err) != 0) {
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
