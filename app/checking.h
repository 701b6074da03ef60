/* checking.h: is the store sound? What avanim check prints. */
#ifndef AVANIM_APP_CHECKING_H
#define AVANIM_APP_CHECKING_H

#include "error.h"

/*
 * Check the store at db_path: SQLite's integrity check, then every
 * object (a set's shapes, a face's mesh and rig, a run's weights, an
 * export's files), printing each problem on stdout as it is found and
 * a count at the end (only the problems and the count when quiet).
 * *problems gets their number; -1 only when the store cannot be opened
 * or fails under the checks (store_failure: busy, an I/O error).
 */
int app_check(const char *db_path, int quiet, int *problems,
    struct averr *err);

#endif
