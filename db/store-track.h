/* store-track.h: how a set's visual track was derived from its sound. */
#ifndef AVANIM_STORE_TRACK_H
#define AVANIM_STORE_TRACK_H

#include "featureset.h"
#include "store.h"

/* Record fs's derivation (fs->track_kind, _settings, _phones) for the
 * stored set fs->id; nothing when fs->track_kind is NULL. In a
 * transaction. */
int store_track_put(struct store *st, const struct featureset *fs,
    struct averr *err);

/* Load the derivation of the set fs->id into fs (the fields stay NULL
 * for a measured track). */
int store_track_get(struct store *st, struct featureset *fs,
    struct averr *err);

#endif
