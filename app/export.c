/* export.c: an export's record in the store, step by step. */
#include "config.h"

#include "export.h"

int
app_export_step(struct store *st, struct export_record *e,
    enum app_export_step step, struct averr *err)
{
	int rc;

	if (store_begin(st, err) != 0)
		return -1;
	if (step == APP_EXPORT_BEGIN)
		rc = store_export_begin(st, e, err);
	else if (step == APP_EXPORT_FINISH)
		rc = store_export_finish(st, e->id, e->frames, e->width,
		    e->height, e->fps, err);
	else
		rc = store_export_abandon(st, e->id, e->frames, err);
	if (rc != 0) {
		store_rollback(st);
		return -1;
	}
	return store_commit(st, err);
}
