/* store-track.c: how a set's visual track was derived from its sound. */
#include "config.h"

#include "store-track.h"

#include <stdlib.h>

#include "store-internal.h"

int
store_track_put(struct store *st, const struct featureset *fs,
    struct averr *err)
{
	sqlite3_stmt *stmt;

	if (fs->track_kind == NULL)
		return 0;
	if (store_prepare(st, &stmt, "INSERT INTO visual_derivation (set_id, "
	    "kind, settings, phones) VALUES (?, ?, ?, ?)", err) != 0)
		return -1;
	sqlite3_bind_int64(stmt, 1, fs->id);
	store_bind_text(stmt, 2, fs->track_kind);
	store_bind_text(stmt, 3, fs->track_settings ? fs->track_settings :
	    "{}");
	store_bind_text(stmt, 4, fs->track_phones ? fs->track_phones : "[]");
	return store_step_done(st, stmt, "cannot store the track's "
	    "derivation", err);
}

int
store_track_get(struct store *st, struct featureset *fs, struct averr *err)
{
	sqlite3_stmt *stmt;
	int rc;

	if (store_prepare(st, &stmt, "SELECT kind, settings, phones FROM "
	    "visual_derivation WHERE set_id = ?", err) != 0)
		return -1;
	sqlite3_bind_int64(stmt, 1, fs->id);
	rc = sqlite3_step(stmt);
	if (rc == SQLITE_ROW) {
		fs->track_kind = store_column_strdup(stmt, 0);
		fs->track_settings = store_column_strdup(stmt, 1);
		fs->track_phones = store_column_strdup(stmt, 2);
		if (fs->track_kind == NULL || fs->track_settings == NULL ||
		    fs->track_phones == NULL) {
			sqlite3_finalize(stmt);
			return averr_set(err, "out of memory");
		}
	}
	sqlite3_finalize(stmt);
	if (rc != SQLITE_ROW && rc != SQLITE_DONE)
		return store_fail(st, err, "cannot read the track's derivation");
	return 0;
}
