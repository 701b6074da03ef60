/* showing.h: one object of the store in full, as avanim show prints it. */
#ifndef AVANIM_APP_SHOWING_H
#define AVANIM_APP_SHOWING_H

#include "error.h"

/*
 * Print the set, face, run, evaluation or export named name in the
 * store at db_path on stdout, from one snapshot: as text, or as JSON
 * when as_json. With sheet (a face only), draw its mesh, numbered, over
 * its image into that PNG file.
 */
int app_show(const char *db_path, const char *name, int as_json,
    const char *sheet, struct averr *err);

#endif
