/* cmd-split.c: avanim split SET: new sets from ranges of utterances. */
#include "config.h"

#include <stdio.h>

#include "cmd.h"
#include "sets.h"
#include "text.h"

static int cmd_split_run(struct cmd_ctx *, void *, int, char **);

static const struct optdef split_options[] = {
	OPT_CALLBACK(0, "train", "A-B", struct split_job, part[SPLIT_TRAIN],
	    split_range_option, SPLIT_TRAIN, "utterances A to B (0-based, "
	    "inclusive) become PREFIX/train"),
	OPT_CALLBACK(0, "valid", "C-D", struct split_job, part[SPLIT_VALID],
	    split_range_option, SPLIT_VALID, "utterances C to D become "
	    "PREFIX/valid"),
	OPT_CALLBACK(0, "test", "E-F", struct split_job, part[SPLIT_TEST],
	    split_range_option, SPLIT_TEST, "utterances E to F become "
	    "PREFIX/test"),
	OPT_STRING(0, "name", "PREFIX", struct split_job, prefix, "the prefix "
	    "of the new sets' names (default: SET)"),
	OPT_END
};

const struct cmd_entry cmd_split_entry = {
	.name = "split",
	.operands = "SET",
	.summary = "Make new sets from ranges of a set's utterances.",
	.options = split_options,
	.request_size = sizeof(struct split_job),
	.run = cmd_split_run,
};

static int
cmd_split_run(struct cmd_ctx *ctx, void *request, int nargs, char **args)
{
	struct split_job *job = request;
	struct averr err;
	int rc = CMD_OK, any = 0;

	for (int k = 0; k < SPLIT_PARTS; k++)
		any |= job->part[k].given;
	if (nargs != 1)
		return cmd_usage(&cmd_split_entry, "split takes one SET");
	if (!any)
		return cmd_usage(&cmd_split_entry, "give at least one of "
		    "--train, --valid and --test");
	job->set = args[0];
	if (job->prefix == NULL)
		job->prefix = job->set;
	if (name_check(job->prefix, "--name", &err) != 0)
		return cmd_usage(&cmd_split_entry, err.msg);
	if (app_split(ctx->db_path, job, &err) != 0) {
		rc = cmd_error(&cmd_split_entry, &err);
	} else {
		for (int k = 0; k < SPLIT_PARTS; k++)
			if (job->part[k].given)
				printf("%-24s %6zu frames  %d utterance%s "
				    "(%ld-%ld of %s)\n", job->out[k].name,
				    job->out[k].audio.rows, job->out[k].nsegs,
				    job->out[k].nsegs == 1 ? "" : "s",
				    job->part[k].lo, job->part[k].hi, job->set);
	}
	split_job_free(job);
	return rc;
}
