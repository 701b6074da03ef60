/* present.h: how "list" and "show" present training runs and
 * evaluations. */
#ifndef AVANIM_APP_PRESENT_H
#define AVANIM_APP_PRESENT_H

#include <stdint.h>

#include "error.h"
#include "json.h"
#include "store.h"

struct run_info;
struct table;

/* Print the table t on stdout and free it; 0 when printed, else -1 with
 * "out of memory" in err and nothing printed: a header or row that
 * could not be added (table_init, table_addf) fails the whole table. */
int present_table(struct table *t, struct averr *err);

/* The table of runs on stdout, or a JSON array into j when j is not
 * NULL. */
int list_runs(struct store *st, struct json *j, struct averr *err);

/* One run in full on stdout: configuration, status, stop reason,
 * epochs, best epoch and a summary of each network's curve; as JSON
 * with the per-epoch arrays when as_json. */
int show_run(struct store *st, int64_t id, int as_json, struct averr *err);

/* The table of evaluations on stdout (eval-N, kind, run, set, frames,
 * overall RMSEs), or a JSON array into j when j is not NULL. */
int list_evals(struct store *st, struct json *j, struct averr *err);

/* One evaluation in full on stdout: its run and set and the per-digit
 * table; with as_json, the JSON stored when it was made. */
int show_eval(struct store *st, int64_t id, int as_json, struct averr *err);

/* Whether every dimension of the run r is ridge regression: solved at
 * once, so that epochs, a best epoch, hidden units, a seed, a
 * committee and noise mean nothing for it. */
int run_only_ridge(const struct run_info *r);

/* The run's stored configuration as show prints it: one line of JSON
 * with only the members that apply to its algorithm. Malloc'd, the
 * caller frees it; NULL when the run has none or memory runs out. */
char *run_config_shown(const struct run_info *r);

#endif
