/* cmd-segment.c: avanim segment SET: find utterances and label them. */
#include "config.h"

#include <stdio.h>
#include <string.h>

#include "cmd.h"
#include "segment.h"
#include "sets.h"

static int cmd_segment_run(struct cmd_ctx *, void *, int, char **);

static const struct optdef segment_options[] = {
	OPT_INT(0, "gap", "FRAMES", struct segment_job, gap, 0, 100000,
	    "merge speech runs across at most this many silent frames "
	    "(default 10)"),
	OPT_INT(0, "min", "FRAMES", struct segment_job, min, 1, 100000,
	    "drop runs shorter than this (default 5)"),
	OPT_STRING(0, "labels", "STRING", struct segment_job, labels, "labels "
	    "that cycle over the utterances: one character each (1234567890) "
	    "or comma-separated; their number must divide the utterances'"),
	OPT_STRING(0, "labels-file", "FILE", struct segment_job, labels_file,
	    "one label a line, one line per utterance"),
	OPT_END
};

static void
segment_init(void *request)
{
	struct segment_job *job = request;

	job->gap = SEGMENT_DEFAULT_GAP;
	job->min = SEGMENT_DEFAULT_MIN;
}

const struct cmd_entry cmd_segment_entry = {
	.name = "segment",
	.operands = "SET",
	.summary = "Find a set's utterances with its silence model and label "
	    "them.",
	.options = segment_options,
	.request_size = sizeof(struct segment_job),
	.request_init = segment_init,
	.run = cmd_segment_run,
};

static int
cmd_segment_run(struct cmd_ctx *ctx, void *request, int nargs, char **args)
{
	struct segment_job *job = request;
	struct averr err;

	if (nargs != 1)
		return cmd_usage(&cmd_segment_entry, "segment takes one SET");
	if (job->labels != NULL && job->labels_file != NULL)
		return cmd_usage(&cmd_segment_entry, "--labels and "
		    "--labels-file exclude each other");
	job->set = args[0];
	if (app_segment(ctx->db_path, job, &err) != 0)
		return cmd_error(&cmd_segment_entry, &err);
	printf("%s: %d utterance%s (gap %d, min %d), %s\n", job->set,
	    job->nsegs, job->nsegs == 1 ? "" : "s", job->gap, job->min,
	    job->labelled ? "labelled" : job->kept ? "labels kept" :
	    "unlabelled");
	return CMD_OK;
}
