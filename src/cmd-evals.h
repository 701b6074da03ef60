/* cmd-evals.h: how "list" and "show" present evaluations. */
#ifndef AVANIM_CMD_EVALS_H
#define AVANIM_CMD_EVALS_H

#include <stdint.h>

#include "error.h"
#include "json.h"
#include "store.h"

/* The table of evaluations on stdout (eval-N, kind, run, set, frames,
 * overall RMSEs), or a JSON array into j when j is not NULL. */
int list_evals(struct store *st, struct json *j, struct averr *err);

/* One evaluation in full on stdout: its run and set and the per-digit
 * table; with as_json, the JSON stored when it was made. */
int show_eval(struct store *st, int64_t id, int as_json, struct averr *err);

#endif
