/* track.h: the visual track the workbench previews and renders. */
#ifndef AVANIM_TUI_TRACK_H
#define AVANIM_TUI_TRACK_H

#include "error.h"
#include "featureset.h"
#include "matrix.h"
#include "store.h"

/*
 * The track (frames x 3: w, h1, h2, pixels) of fs: the prediction of the
 * stored run named run, exactly as "avanim predict" makes it, or fs's
 * own visual track when run is NULL or "". track is new, owned by the
 * caller (matrix_free). Fails when the run has no weights or fs no track
 * of its own.
 */
int track_of(struct store *st, const char *run, const struct featureset *fs,
    struct matrix *track, struct averr *err);

#endif
