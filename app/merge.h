/* merge.h: shard stores into this one: their sets with their sound and
 * derived tracks, runs, evaluations and exports, ids translated. */
#ifndef AVANIM_APP_MERGE_H
#define AVANIM_APP_MERGE_H

#include "error.h"

/* What a merge added, what was there already, and the runs left out
 * as still running in their shard. */
struct merge_counts {
	int sets, runs, evals, exports, same, running;
};

/*
 * Merge the shard stores paths[0..n) into the store db_path in one
 * transaction: nothing is added unless everything is. Each shard is
 * opened read-only and never written (one of an older schema is
 * refused). A set comes with its segments, its sound files and its
 * derived track; a set whose sound is another set's points at the
 * target's copy of that set. Runs, evaluations and exports point at the
 * target's sets, runs and faces (by name; an export's face that the
 * target lacks is kept by name only). A set or run of a name the target
 * has with other content is refused, as is an evaluation whose result
 * is not an evaluation report. *cnt counts what was added, and the
 * runs left out because their shard says they are running.
 */
int app_merge(const char *db_path, char *const *paths, int n,
    struct merge_counts *cnt, struct averr *err);

#endif
