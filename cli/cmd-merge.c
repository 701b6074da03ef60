/* cmd-merge.c: avanim merge SHARD.db...: the sets, runs, evaluations and
 * exports of shard stores (from sweep --emit) into this store, in one
 * transaction. */
#include "config.h"

#include <stdio.h>

#include "cmd.h"
#include "merge.h"

static int cmd_merge_exec(struct cmd_ctx *, int, char **);

const struct cmd_entry cmd_merge_entry = {
	.name = "merge",
	.usage = "SHARD.db...",
	.summary = "Merge the sets, runs and evaluations of shard stores into "
	    "this one; a shard whose sets differ from the store's is refused.",
	.options = NULL,
	.exec = cmd_merge_exec,
};

static int
cmd_merge_exec(struct cmd_ctx *ctx, int argc, char **argv)
{
	struct merge_counts cnt;
	struct averr err;

	if (argc > 1 && argv[1][0] == '-' && argv[1][1] != '\0')
		return cmd_usage(&cmd_merge_entry, "merge takes no options");
	if (argc < 2)
		return cmd_usage(&cmd_merge_entry, "name one or more shard "
		    "stores");
	if (app_merge(ctx->db_path, argv + 1, argc - 1, &cnt, &err) != 0)
		return cmd_error(&cmd_merge_entry, &err);
	printf("merged %d shard%s: %d set%s, %d run%s, %d evaluation%s, "
	    "%d export%s added; %d already here\n", argc - 1, argc == 2 ? "" :
	    "s", cnt.sets, cnt.sets == 1 ? "" : "s", cnt.runs, cnt.runs == 1 ?
	    "" : "s", cnt.evals, cnt.evals == 1 ? "" : "s", cnt.exports,
	    cnt.exports == 1 ? "" : "s", cnt.same);
	return CMD_OK;
}
