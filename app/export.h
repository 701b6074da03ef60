/* export.h: an export's record in the store, step by step. */
#ifndef AVANIM_APP_EXPORT_H
#define AVANIM_APP_EXPORT_H

#include "error.h"
#include "store.h"
#include "store-export.h"

/* The steps of an export's record. */
enum app_export_step {
	APP_EXPORT_BEGIN,	/* running, before any file (sets e->id) */
	APP_EXPORT_FINISH,	/* done, with e's frames, size and rate */
	APP_EXPORT_ABANDON	/* incomplete after e->frames frames */
};

/* Take one step of e's record, in a transaction of its own. */
int app_export_step(struct store *st, struct export_record *e,
    enum app_export_step step, struct averr *err);

#endif
