/* catalog.h: what the workbench reads of the store and the one change
 * it makes itself (a face's edited mesh), so that its screens reach the
 * store through app/ alone. The types are the store's. */
#ifndef AVANIM_APP_CATALOG_H
#define AVANIM_APP_CATALOG_H

#include <stddef.h>
#include <stdint.h>

#include "error.h"
#include "face.h"
#include "featureset.h"
#include "store.h"
#include "store-export.h"
#include "store-face.h"
#include "store-run.h"
#include "store-set.h"

/* The store at db_path, which must exist, open for the workbench. */
int app_store_open(struct store **st, const char *db_path,
    struct averr *err);
void app_store_close(struct store *st);

/* How many objects of each kind the store holds. */
int app_store_counts(struct store *st, struct store_counts *c,
    struct averr *err);

/* A number that changes whenever the store's content may have (see
 * store_change_mark): a screen rereads only when it moved. */
int app_store_mark(struct store *st, int64_t *mark, struct averr *err);

/* The store's files, which no output may be written over
 * (store_output_guard). */
int app_store_guard(struct store *st, struct outguard *g, struct averr *err);

/* The lists of sets, faces, runs and exports, by id; each malloc'd,
 * freed with its _free. */
int app_sets(struct store *st, struct set_summary **out, size_t *n,
    struct averr *err);
void app_sets_free(struct set_summary *list, size_t n);
int app_faces(struct store *st, struct face_summary **out, size_t *n,
    struct averr *err);
void app_faces_free(struct face_summary *list, size_t n);
int app_runs(struct store *st, struct run_info **out, size_t *n,
    struct averr *err);
void app_runs_free(struct run_info *list, size_t n);

/*
 * Bring the runs *list (*n of them, by id, read by app_runs or this) up
 * to date, rereading only the rows changed since the run change count
 * *seen (store_run_change_count): nothing is read but the count when no
 * run changed, and the whole list when *seen is -1 (never read; *list
 * NULL) or runs were deleted. *changed is 1 when the list changed. On failure the list is
 * as it was.
 */
int app_runs_refresh(struct store *st, struct run_info **list, size_t *n,
    int64_t *seen, int *changed, struct averr *err);

/* Each network's last epoch of run id, by network (store_run_last_epochs):
 * enough for train_progress. *out malloc'd, the caller's. */
int app_run_last_epochs(struct store *st, int64_t id,
    struct train_epoch **out, size_t *n, struct averr *err);

int app_exports(struct store *st, struct export_record **out, size_t *n,
    struct averr *err);
void app_exports_free(struct export_record *list, size_t n);

/* One set in full, by name or id (fs the caller's, featureset_free). */
int app_set(struct store *st, const char *name, struct featureset *fs,
    struct averr *err);
int app_set_by_id(struct store *st, int64_t id, struct featureset *fs,
    struct averr *err);

/* One run by id (free with app_run_free), and its curves ordered by
 * network then epoch (*out malloc'd, the caller's). */
int app_run_by_id(struct store *st, int64_t id, struct run_info *r,
    struct averr *err);
void app_run_free(struct run_info *r);
int app_run_curves(struct store *st, int64_t id, struct train_epoch **out,
    size_t *n, struct averr *err);

/* Store f as a new face in one transaction (its name must be free). */
int app_face_save(struct store *st, struct face *f, struct averr *err);

#endif
