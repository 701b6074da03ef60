/* catalog.c: what the workbench reads of the store, and a face saved. */
#include "config.h"

#include "catalog.h"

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
