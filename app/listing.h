/* listing.h: the store's objects listed, as avanim list prints them. */
#ifndef AVANIM_APP_LISTING_H
#define AVANIM_APP_LISTING_H

#include "error.h"

/* Whether word is a kind app_list knows: sets, faces, runs, evals,
 * exports. */
int app_list_known(const char *word);

/*
 * Print the objects of the store at db_path on stdout, from one
 * snapshot: every kind under its heading, or only the kind named only
 * (NULL for all); as JSON (an object of arrays, or one array) when
 * as_json, else as tables. A store upgraded on opening says so on
 * stderr.
 */
int app_list(const char *db_path, const char *only, int as_json,
    struct averr *err);

#endif
