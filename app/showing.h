/* showing.h: one object of the store in full, as avanim show prints it. */
#ifndef AVANIM_APP_SHOWING_H
#define AVANIM_APP_SHOWING_H

#include "error.h"

/*
 * Print the set, face, run, evaluation or export named name in the
 * store at db_path on stdout, from one snapshot: as text, or as JSON
 * when as_json. With sheet (a face only), draw its mesh, numbered, over
 * its image into that PNG file (never over the store's files); with
 * crop ("mouth" or "X,Y,W,H", meshdraw_parse_crop) only that box,
 * enlarged.
 */
int app_show(const char *db_path, const char *name, int as_json,
    const char *sheet, const char *crop, struct averr *err);

#endif
