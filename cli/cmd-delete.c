/* cmd-delete.c: avanim delete NAME...: remove objects from the store. */
#include "config.h"

#include <stdio.h>
#include <string.h>
#include <time.h>

#include "cmd.h"
#include "run.h"
#include "store.h"
#include "store-run.h"

static int cmd_delete_exec(struct cmd_ctx *, int, char **);

enum { OPT_FORCE = OPTDEF_LONG_ONLY };

static const struct optdef delete_options[] = {
	{ "force", OPT_FORCE, NULL, "stop a run that is training first (and "
	  "say so), then delete it" },
	{ NULL, 0, NULL, NULL }
};

const struct cmd_entry cmd_delete_entry = {
	.name = "delete",
	.usage = "[--force] NAME...",
	.summary = "Delete sets, faces, runs or evaluations (all or none).",
	.options = delete_options,
	.exec = cmd_delete_exec,
};

/* How long delete --force waits for a stopped run's trainer, in s. */
#define DELETE_STOP_WAIT_S 60

/* If name is a run that is training here, stop it and wait until its
 * trainer has recorded that it stopped. */
static int
stop_if_training(struct store *st, const char *name, struct averr *err)
{
	struct run_info u;
	int waited = 0, asked;

	memset(&u, 0, sizeof u);
	if (store_run_get(st, name, &u, NULL) != 0)
		return 0;	/* not a run: delete says what it is */
	if (strcmp(u.status, "running") != 0) {
		store_run_free(&u);
		return 0;
	}
	if ((asked = run_cancel(st, &u, err)) != 0) {
		store_run_free(&u);
		return asked < 0 ? -1 : 0;	/* 1: it was failed, not running */
	}
	fprintf(stderr, "avanim: delete: stopping run %s (pid %lld) first\n",
	    u.name, (long long)u.pid);
	while (strcmp(u.status, "running") == 0) {
		struct timespec ts = { 0, 100000000 };

		if (waited++ > DELETE_STOP_WAIT_S * 10) {
			averr_set(err, "run '%s' did not stop within %d s",
			    u.name, DELETE_STOP_WAIT_S);
			store_run_free(&u);
			return -1;
		}
		nanosleep(&ts, NULL);
		store_run_free(&u);
		memset(&u, 0, sizeof u);
		if (store_run_get(st, name, &u, err) != 0)
			return -1;
	}
	store_run_free(&u);
	return 0;
}

static int
cmd_delete_exec(struct cmd_ctx *ctx, int argc, char **argv)
{
	struct cmd_parse p;
	struct store *st;
	struct averr err;
	int c, force = 0;

	cmd_parse_init(&p, &cmd_delete_entry, argc, argv);
	while ((c = cmd_getopt(&p)) != -1) {
		if (c != OPT_FORCE)
			return CMD_USAGE;
		force = 1;
	}
	if (p.nargs < 1)
		return cmd_usage(&cmd_delete_entry, "delete what?");
	if (store_open(&st, ctx->db_path, STORE_OPEN_EXISTING, &err) != 0)
		return cmd_error(&cmd_delete_entry, &err);
	for (int k = 0; force && k < p.nargs; k++)
		if (stop_if_training(st, p.args[k], &err) != 0)
			goto fail;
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
