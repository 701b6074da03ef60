/* cmd-cv.c: avanim cv --on SET --by repetition: cross-validation. */
#include "config.h"

#include <stdio.h>
#include <string.h>

#include "cmd.h"
#include "cv.h"
#include "evalreport.h"
#include "metrics.h"
#include "progress.h"
#include "table.h"
#include "train.h"
#include "train-opts.h"

static int cmd_cv_run(struct cmd_ctx *, void *, int, char **);

/* --by: the folds are repetitions, the only kind. */
static int
by_option(void *dest, const struct optdef *o, const char *arg,
    struct averr *err)
{
	(void)dest;
	(void)o;
	if (strcmp(arg, "repetition") != 0)
		return averr_set(err, "--by: the folds are by repetition");
	return 0;
}

static const struct optdef cv_options[] = {
	OPT_STRING(0, "on", "SET", struct cv_request, on, "the set to "
	    "cross-validate on (with a visual track)",
	    .flags = OPTDEF_REQUIRED),
	OPT_CALLBACK(0, "by", "repetition", struct cv_request, on, by_option,
	    0, "what the folds are (the only kind: repetitions of the "
	    "utterances)"),
	OPT_INT(0, "reps", "N", struct cv_request, reps, 3, CV_MAX_REPS,
	    "the set's utterances are N repetitions (default: those of 10 "
	    "utterances, as train counts them); one fold each"),
	TRAIN_OPTIONS(struct cv_request, t),
	OPT_STRING(0, "label", "TEXT", struct cv_request, label, "a name for "
	    "the configuration, kept with the evaluation and shown by list "
	    "and show (sweep gives each its own)"),
	OPT_STRING(0, "shard", "FILE", struct cv_request, shard, "store the "
	    "set and the evaluation in the store FILE (made when missing) "
	    "instead of this one, for merge"),
	OPT_FLAG(0, "json", struct cv_request, json, "print the result as "
	    "JSON"),
	OPT_END
};

static void
cv_init(void *request)
{
	struct cv_request *q = request;

	train_opts_default(&q->t.o);
}

const struct cmd_entry cmd_cv_entry = {
	.name = "cv",
	.summary = "Cross-validate training by repetition: each repetition "
	    "held out in turn; the pooled errors are stored.",
	.options = cv_options,
	.request_size = sizeof(struct cv_request),
	.request_init = cv_init,
	.run = cmd_cv_run,
};

static void
print_text(const struct cv_request *a, int64_t id,
    const struct metrics_result *r, const struct cv_fold *folds,
    double elapsed_s)
{
	/* Within 80 columns: the repetitions by their number under TEST
	 * and VALID, the frames under TRAIN and FRAMES, as the line under
	 * the table says. */
	static const char *const head[] = { ">FOLD", ">TEST", ">VALID",
	    ">TRAIN", ">FRAMES", ">RMSE W", ">H1", ">H2", ">ALL", ">EPOCHS" };
	struct table t;

	char algo[64], valid[16];

	train_opts_algo_text(&a->t.o, algo, sizeof algo);
	printf("eval-%lld: cv on %s by repetition, %d folds, %s, %.1f s\n\n",
	    (long long)id, a->on, a->reps, algo, elapsed_s);
	table_init(&t, 10, head);
	for (int k = 0; k < a->reps; k++) {
		if (folds[k].valid_rep >= 0)
			snprintf(valid, sizeof valid, "%d",
			    folds[k].valid_rep + 1);
		else
			snprintf(valid, sizeof valid, "the rest");
		table_addf(&t, "%d\t%d\t%s\t%zu\t%zu\t%.3f\t%.3f\t%.3f\t%.3f\t%d",
		    k + 1, folds[k].test_rep + 1, valid,
		    folds[k].train_frames, folds[k].test.frames,
		    folds[k].test.rmse[VIS_W], folds[k].test.rmse[VIS_H1],
		    folds[k].test.rmse[VIS_H2], folds[k].test.rmse[METRIC_ALL],
		    folds[k].epochs);
	}
	table_print(&t, stdout);
	printf("\nTEST: the repetition held out; VALID: the one stopped early "
	    "on; TRAIN: the\nframes trained on; FRAMES: the held-out frames "
	    "the RMSE (pixels) is over;\nEPOCHS: those of all the fold's "
	    "networks, added up (--epochs bounds each).\n");
	printf("\npooled over the held-out frames:\n\n");
	evalreport_print(stdout, r);
}

static int
cmd_cv_run(struct cmd_ctx *ctx, void *request, int nargs, char **args)
{
	struct cv_request *a = request;
	struct cv_made made;
	struct progress_bar bar;
	struct averr err;
	int rc;

	(void)args;
	if (nargs != 0)
		return cmd_usage(&cmd_cv_entry, "cv takes no operands");
	if (a->on == NULL)
		return cmd_usage(&cmd_cv_entry, "--on SET is required");
	train_opts_settle(&a->t.o);
	if (train_opt_finish(&a->t.o, &a->t.s, &err) != 0)
		return cmd_usage(&cmd_cv_entry, err.msg);
	progress_bar_init(&bar, stderr);
	a->progress = cmd_progress;
	a->progress_ctx = &bar;
	rc = app_cv(ctx->db_path, a, &made, &err);
	progress_bar_end(&bar);
	if (rc == 0 && a->json)
		fputs(made.json, stdout);
	else if (rc == 0)
		print_text(a, made.id, &made.r, made.folds, made.elapsed_s);
	cv_made_free(&made);
	return rc == 0 ? CMD_OK : cmd_error(&cmd_cv_entry, &err);
}
