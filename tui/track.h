/* track.h: the visual track the workbench previews and renders. */
#ifndef AVANIM_TUI_TRACK_H
#define AVANIM_TUI_TRACK_H

#include <stddef.h>

#include "error.h"
#include "featureset.h"
#include "matrix.h"
#include "store.h"

/*
 * The track (frames x 3: w, h1, h2, pixels) of fs: the prediction of the
 * stored run named run, exactly as "avanim predict" makes it, or fs's
 * own visual track when run is NULL or "". track is new, owned by the
 * caller (matrix_free). Fails when the run has no usable weights
 * (run_usable) or fs no track of its own. note (size bytes) gets "" or,
 * for a run that was stopped, what is used ("run r4 was stopped at epoch
 * 12; using its best weights").
 */
int track_of(struct store *st, const char *run, const struct featureset *fs,
    struct matrix *track, char *note, size_t size, struct averr *err);

#endif
