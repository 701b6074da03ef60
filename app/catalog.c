/* catalog.c: what the workbench reads of the store, and a face saved. */
#include "config.h"

#include "catalog.h"

#include <stdlib.h>
#include <string.h>

int
app_store_open(struct store **st, const char *db_path, struct averr *err)
{
	return store_open(st, db_path, STORE_OPEN_EXISTING, err);
}

void
app_store_close(struct store *st)
{
	store_close(st);
}

int
app_store_counts(struct store *st, struct store_counts *c, struct averr *err)
{
	return store_counts(st, c, err);
}

int
app_store_mark(struct store *st, int64_t *mark, struct averr *err)
{
	return store_change_mark(st, mark, err);
}

int
app_store_guard(struct store *st, struct outguard *g, struct averr *err)
{
	return store_output_guard(st, g, err);
}

int
app_sets(struct store *st, struct set_summary **out, size_t *n,
    struct averr *err)
{
	return store_set_list(st, out, n, err);
}

void
app_sets_free(struct set_summary *list, size_t n)
{
	store_set_summaries_free(list, n);
}

int
app_faces(struct store *st, struct face_summary **out, size_t *n,
    struct averr *err)
{
	return store_face_list(st, out, n, err);
}

void
app_faces_free(struct face_summary *list, size_t n)
{
	store_face_summaries_free(list, n);
}

int
app_runs(struct store *st, struct run_info **out, size_t *n,
    struct averr *err)
{
	return store_run_list(st, out, n, err);
}

void
app_runs_free(struct run_info *list, size_t n)
{
	store_run_list_free(list, n);
}

/* The index in list (n rows by id) of the run id, or -1. */
static ptrdiff_t
find_run(const struct run_info *list, size_t n, int64_t id)
{
	size_t lo = 0, hi = n;

	while (lo < hi) {
		size_t mid = lo + (hi - lo) / 2;

		if (list[mid].id == id)
			return (ptrdiff_t)mid;
		if (list[mid].id < id)
			lo = mid + 1;
		else
			hi = mid;
	}
	return -1;
}

/* Put the changed rows (nc, by id) into *list: each replaces the row
 * of its id, or is added after the last one. 0, or -1 when a row would
 * go elsewhere or memory runs out (the list is then as it was, the
 * rows still the caller's). */
static int
merge_runs(struct run_info **list, size_t *n, struct run_info *rows,
    size_t nc)
{
	size_t add = 0;
	struct run_info *grown;

	for (size_t k = 0; k < nc; k++)
		if (find_run(*list, *n, rows[k].id) < 0) {
			/* ids only grow: a new run follows every row kept */
			if (*n > 0 && rows[k].id < (*list)[*n - 1].id)
				return -1;
			add++;
		}
	if (add > 0) {
		grown = realloc(*list, (*n + add) * sizeof **list);
		if (grown == NULL)
			return -1;
		*list = grown;
	}
	for (size_t k = 0; k < nc; k++) {
		ptrdiff_t at = find_run(*list, *n, rows[k].id);

		if (at >= 0) {
			store_run_free(&(*list)[at]);
			(*list)[at] = rows[k];
		} else {
			(*list)[(*n)++] = rows[k];
		}
		memset(&rows[k], 0, sizeof rows[k]);
	}
	return 0;
}

int
app_runs_refresh(struct store *st, struct run_info **list, size_t *n,
    int64_t *seen, int *changed, struct averr *err)
{
	struct run_info *rows = NULL, *all;
	size_t nc = 0, nall;
	int64_t count, total;

	*changed = 0;
	/* one snapshot: the count, the rows it covers and the number of runs */
	if (store_read_begin(st, err) != 0)
		return -1;
	if (store_run_change_count(st, &count, err) != 0) {
		store_read_end(st);
		return -1;
	}
	if (*seen >= 0 && count == *seen) {
		store_read_end(st);
		return 0;
	}
	if (*seen >= 0 && (store_run_list_changed(st, *seen, &rows, &nc,
	    err) != 0 || store_run_count(st, &total, err) != 0)) {
		store_read_end(st);
		store_run_list_free(rows, nc);
		return -1;
	}
	store_read_end(st);
	if (*seen >= 0 && merge_runs(list, n, rows, nc) == 0 &&
	    (int64_t)*n == total) {
		store_run_list_free(rows, nc);
		*seen = count;
		*changed = 1;
		return 0;
	}
	/* the first read, or runs deleted: the whole list */
	store_run_list_free(rows, nc);
	if (store_read_begin(st, err) != 0)
		return -1;
	if (store_run_change_count(st, &count, err) != 0 ||
	    store_run_list(st, &all, &nall, err) != 0) {
		store_read_end(st);
		return -1;
	}
	store_read_end(st);
	store_run_list_free(*list, *n);
	*list = all;
	*n = nall;
	*seen = count;
	*changed = 1;
	return 0;
}

int
app_run_last_epochs(struct store *st, int64_t id, struct train_epoch **out,
    size_t *n, struct averr *err)
{
	return store_run_last_epochs(st, id, out, n, err);
}

int
app_exports(struct store *st, struct export_record **out, size_t *n,
    struct averr *err)
{
	return store_export_list(st, out, n, err);
}

void
app_exports_free(struct export_record *list, size_t n)
{
	store_export_list_free(list, n);
}

int
app_set(struct store *st, const char *name, struct featureset *fs,
    struct averr *err)
{
	return store_set_get(st, name, fs, err);
}

int
app_set_by_id(struct store *st, int64_t id, struct featureset *fs,
    struct averr *err)
{
	return store_set_get_id(st, id, fs, err);
}

int
app_run_by_id(struct store *st, int64_t id, struct run_info *r,
    struct averr *err)
{
	return store_run_get_id(st, id, r, err);
}

void
app_run_free(struct run_info *r)
{
	store_run_free(r);
}

int
app_run_curves(struct store *st, int64_t id, struct train_epoch **out,
    size_t *n, struct averr *err)
{
	return store_run_curves(st, id, out, n, err);
}

int
app_face_save(struct store *st, struct face *f, struct averr *err)
{
	if (store_begin(st, err) != 0)
		return -1;
	if (store_face_put(st, f, 0, err) != 0 ||
	    store_commit(st, err) != 0) {
		store_rollback(st);
		return -1;
	}
	return 0;
}
