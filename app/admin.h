/* admin.h: the store itself, deleting what it holds, and a run's
 * trained mapping as text: what init, delete and weights do. */
#ifndef AVANIM_APP_ADMIN_H
#define AVANIM_APP_ADMIN_H

#include "error.h"

/* Create the store at db_path, or bring one up to date; with take, add
 * its tables to an SQLite database of another program. *existed is 0
 * when the store was made (no file, or an empty one), 1 when a store was
 * there, 2 when its tables were added to another program's database;
 * *version is the schema version. */
int app_init(const char *db_path, int take, int *existed, int *version,
    struct averr *err);

/*
 * Delete the objects named names[0..n) (sets, faces, runs, evaluations,
 * exports) in one transaction: all or none. With stop_training, a run
 * that is training on this host is stopped first (saying so on stderr)
 * and its trainer waited for.
 */
int app_delete(const char *db_path, char *const *names, int n,
    int stop_training, struct averr *err);

/* Write the trained mapping of run as a weights text file at path, or
 * to standard output when path is "-" (only a text that reads back). */
int app_weights_export(const char *db_path, const char *run,
    const char *path, struct averr *err);

/* Import the weights file at path as a new finished run named name;
 * *nets gets its network count. */
int app_weights_import(const char *db_path, const char *path,
    const char *name, int *nets, struct averr *err);

#endif
