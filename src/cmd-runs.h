/* cmd-runs.h: how "list" and "show" present training runs. */
#ifndef AVANIM_CMD_RUNS_H
#define AVANIM_CMD_RUNS_H

#include <stdint.h>

#include "error.h"
#include "json.h"
#include "store.h"

/* The table of runs on stdout, or a JSON array into j when j is not
 * NULL. */
int list_runs(struct store *st, struct json *j, struct averr *err);

/* One run in full on stdout: configuration, status, stop reason,
 * epochs, best epoch and a summary of each network's curve; as JSON
 * with the per-epoch arrays when as_json. */
int show_run(struct store *st, int64_t id, int as_json, struct averr *err);

#endif
