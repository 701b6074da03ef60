/* cmd-evals.c: how "list" and "show" present evaluations. */
#include "config.h"

#include "cmd-evals.h"

#include <stdio.h>
#include <string.h>

#include "evalreport.h"
#include "jsonread.h"
#include "metrics.h"
#include "store-eval.h"
#include "table.h"

int
list_evals(struct store *st, struct json *j, struct averr *err)
{
	struct eval_record *e;
	size_t n;
	struct table t;
	static const char *const head[] = { "EVAL", "KIND", "RUN", "SET",
	    ">FRAMES", ">RMSE W", ">H1", ">H2", ">ALL", "CREATED" };
	static const char *const dim[4] = { "w", "h1", "h2", "all" };

	if (store_eval_list(st, &e, &n, err) != 0)
		return -1;
	if (j != NULL) {
		json_array_begin(j);
		for (size_t k = 0; k < n; k++) {
			char name[32];

			snprintf(name, sizeof name, "eval-%lld",
			    (long long)e[k].id);
			json_object_begin(j);
			json_kv_string(j, "name", name);
			json_kv_string(j, "kind", e[k].kind);
			json_kv_string(j, "run", e[k].run_name);
			json_kv_string(j, "set", e[k].set_name);
			json_kv_int(j, "frames", e[k].frames);
			json_key(j, "rmse");
			json_object_begin(j);
			for (int d = 0; d < 4; d++)
				json_kv_double(j, dim[d], e[k].rmse[d]);
			json_object_end(j);
			json_kv_string(j, "created", e[k].created);
			json_object_end(j);
		}
		json_array_end(j);
	} else {
		table_init(&t, 10, head);
		for (size_t k = 0; k < n; k++)
			table_addf(&t, "eval-%lld\t%s\t%s\t%s\t%lld\t%.3f\t"
			    "%.3f\t%.3f\t%.3f\t%s", (long long)e[k].id,
			    e[k].kind, e[k].run_name ? e[k].run_name : "-",
			    e[k].set_name ? e[k].set_name : "-",
			    (long long)e[k].frames, e[k].rmse[0], e[k].rmse[1],
			    e[k].rmse[2], e[k].rmse[3], e[k].created);
		table_print(&t, stdout);
	}
	store_eval_list_free(e, n);
	return 0;
}

/* The lines a cross-validation adds: what was trained, and the folds. */
static void
show_cv_lines(const char *result, const char *name)
{
	struct jsonread doc;
	const struct jsonread *config, *algo, *hidden;

	if (jsonread_parse(result, name, &doc, NULL) != 0)
		return;
	config = jsonread_get(&doc, "config");
	algo = jsonread_get(config, "algo");
	hidden = jsonread_get(config, "hidden");
	printf("folds        %g, by repetition, each held out once\n",
	    jsonread_number(&doc, "reps"));
	printf("training     %s", algo != NULL && algo->type == JSON_STRING ?
	    algo->string : "?");
	for (size_t k = 0; hidden != NULL && k < hidden->nkids; k++)
		printf("%s%g", k == 0 ? " " : ",", hidden->kids[k].number);
	printf(", %.1f s for all folds\n", jsonread_number(&doc, "elapsed_s"));
	jsonread_free(&doc);
}

int
show_eval(struct store *st, int64_t id, int as_json, struct averr *err)
{
	struct eval_record ev;
	struct metrics_result r;
	char name[32];

	if (store_eval_get(st, id, &ev, err) != 0)
		return -1;
	snprintf(name, sizeof name, "eval-%lld", (long long)id);
	if (as_json) {
		/* The result as "eval --json" or "cv --json" printed it. */
		fputs(ev.result, stdout);
		if (ev.result[0] != '\0' &&
		    ev.result[strlen(ev.result) - 1] != '\n')
			putchar('\n');
		store_eval_free(&ev);
		return 0;
	}
	if (evalreport_parse(ev.result, name, &r, err) != 0) {
		store_eval_free(&ev);
		return -1;
	}
	printf("evaluation   %s (%s)\n", name, ev.kind);
	if (ev.run_name != NULL)
		printf("run          %s\n", ev.run_name);
	printf("set          %s\n", ev.set_name ? ev.set_name : "-");
	printf("frames       %lld non-silent\n", (long long)ev.frames);
	if (strcmp(ev.kind, "cv") == 0)
		show_cv_lines(ev.result, name);
	printf("created      %s UTC\n\n", ev.created);
	evalreport_print(stdout, &r);
	metrics_result_free(&r);
	store_eval_free(&ev);
	return 0;
}
