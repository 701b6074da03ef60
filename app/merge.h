/* merge.h: the sets, runs and evaluations of shard stores (from sweep
 * --emit or cv --shard) merged into a store, in one transaction. */
#ifndef AVANIM_APP_MERGE_H
#define AVANIM_APP_MERGE_H

#include "error.h"

/* What a merge added. */
struct merge_counts {
	int sets, runs, evals, same;
};

/* Merge the shard stores shards[0..n) into the store at db_path in one
 * transaction, all or none; a shard whose sets differ from the store's
 * is refused. *cnt gets what was added and what was already there. */
int app_merge(const char *db_path, char *const *shards, int n,
    struct merge_counts *cnt, struct averr *err);

#endif
