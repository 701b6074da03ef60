/* cmd-delete.c: avanim delete NAME...: remove objects from the store. */
#include "config.h"

#include <stdio.h>

#include "cmd.h"
#include "store.h"

static int cmd_delete_exec(struct cmd_ctx *, int, char **);

const struct cmd_entry cmd_delete_entry = {
	.name = "delete",
	.usage = "NAME...",
	.summary = "Delete sets, faces, runs or evaluations (all or none).",
	.options = NULL,
	.exec = cmd_delete_exec,
};

static int
cmd_delete_exec(struct cmd_ctx *ctx, int argc, char **argv)
{
	struct cmd_parse p;
	struct store *st;
	struct averr err;

	cmd_parse_init(&p, &cmd_delete_entry, argc, argv);
	if (cmd_getopt(&p) != -1)
		return CMD_USAGE;
	if (p.nargs < 1)
		return cmd_usage(&cmd_delete_entry, "delete what?");
	if (store_open(&st, ctx->db_path, STORE_OPEN_EXISTING, &err) != 0)
		return cmd_error(&cmd_delete_entry, &err);
	if (store_begin(st, &err) != 0)
		goto fail;
	for (int k = 0; k < p.nargs; k++) {
		enum store_kind kind;
		int64_t id;

		if (store_resolve(st, p.args[k], &kind, &id, &err) != 0 ||
		    store_delete(st, kind, id, &err) != 0)
			goto fail;
	}
	if (store_commit(st, &err) != 0)
		goto fail;
	for (int k = 0; k < p.nargs; k++)
		printf("deleted %s\n", p.args[k]);
	store_close(st);
	return CMD_OK;
fail:
	store_rollback(st);
	store_close(st);
	return cmd_error(&cmd_delete_entry, &err);
}
