/* cmd-merge.c: avanim merge SHARD.db...: the sets, runs, evaluations and
 * exports of shard stores (from sweep --emit) into this store, in one
 * transaction. */
#include "config.h"

#include <stdio.h>

#include "cmd.h"
#include "merge.h"

static int cmd_merge_run(struct cmd_ctx *, void *, int, char **);

const struct cmd_entry cmd_merge_entry = {
	.name = "merge",
	.operands = "SHARD.db...",
	.summary = "Merge the sets, runs and evaluations of shard stores into "
	    "this one; a shard whose sets differ from the store's is refused.",
	.options = NULL,
	.run = cmd_merge_run,
};

static int
cmd_merge_run(struct cmd_ctx *ctx, void *request, int nargs, char **args)
{
	struct merge_counts cnt;
	struct averr err;

	(void)request;
	if (nargs < 1)
		return cmd_usage(&cmd_merge_entry, "name one or more shard "
		    "stores");
	if (app_merge(ctx->db_path, args, nargs, &cnt, &err) != 0)
		return cmd_error(&cmd_merge_entry, &err);
	printf("merged %d shard%s: %d set%s, %d run%s, %d evaluation%s, "
	    "%d export%s added; %d already here\n", nargs, nargs == 1 ? "" :
	    "s", cnt.sets, cnt.sets == 1 ? "" : "s", cnt.runs, cnt.runs == 1 ?
	    "" : "s", cnt.evals, cnt.evals == 1 ? "" : "s", cnt.exports,
	    cnt.exports == 1 ? "" : "s", cnt.same);
	/* a shard whose run was still training (or whose trainer died
	 * there) is not all merged: say so */
	if (cnt.running > 0)
		printf("left out %d run%s still running in %s shard: merge "
		    "again once %s finished\n", cnt.running,
		    cnt.running == 1 ? " that is" : "s that are",
		    cnt.running == 1 ? "its" : "their",
		    cnt.running == 1 ? "it has" : "they have");
	return CMD_OK;
}
