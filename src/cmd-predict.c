/* cmd-predict.c: avanim predict RUN --on SET: a run's visual track. */
#include "config.h"

#include <errno.h>
#include <stdio.h>
#include <string.h>

#include "cmd.h"
#include "csv.h"
#include "featureset.h"
#include "model.h"
#include "predict.h"
#include "store.h"
#include "store-run.h"
#include "store-set.h"

static int cmd_predict_exec(struct cmd_ctx *, int, char **);

enum { OPT_ON = OPTDEF_LONG_ONLY };

static const struct optdef predict_options[] = {
	{ "on", OPT_ON, "SET", "the set whose audio to map" },
	{ "output", 'o', "FILE", "write the CSV there (default: standard "
	    "output)" },
	{ NULL, 0, NULL, NULL }
};

const struct cmd_entry cmd_predict_entry = {
	.name = "predict",
	.usage = "RUN --on SET [-o FILE]",
	.summary = "Write the visual track (w, h1, h2 per frame) that a run "
	    "predicts for a set, as CSV.",
	.options = predict_options,
	.exec = cmd_predict_exec,
};

/* Write the track to path (created or truncated). */
static int
write_track(const char *path, const struct matrix *track, struct averr *err)
{
	FILE *fp = fopen(path, "w");
	int rc;

	if (fp == NULL)
		return averr_set(err, "%s: cannot create: %s", path,
		    strerror(errno));
	rc = csv_write(fp, track, "w,h1,h2");
	if (fclose(fp) != 0 || rc != 0)
		return averr_set(err, "%s: cannot write: %s", path,
		    strerror(errno));
	return 0;
}

static int
cmd_predict_exec(struct cmd_ctx *ctx, int argc, char **argv)
{
	const struct cmd_entry *cmd = &cmd_predict_entry;
	struct cmd_parse p;
	const char *on = NULL, *output = NULL;
	struct store *st;
	struct averr err;
	struct featureset fs;
	struct model model;
	struct matrix track = { 0 };
	int c, rc = -1;

	cmd_parse_init(&p, cmd, argc, argv);
	while ((c = cmd_getopt(&p)) != -1) {
		if (c == OPT_ON)
			on = p.arg;
		else if (c == 'o')
			output = p.arg;
		else
			return CMD_USAGE;
	}
	if (p.nargs != 1)
		return cmd_usage(cmd, "predict takes one RUN");
	if (on == NULL)
		return cmd_usage(cmd, "--on SET is required");
	if (store_open(&st, ctx->db_path, STORE_OPEN_EXISTING, &err) != 0)
		return cmd_error(cmd, &err);
	featureset_init(&fs);
	model_init(&model);
	if (store_run_model(st, p.args[0], &model, &err) == 0 &&
	    store_set_get(st, on, &fs, &err) == 0 &&
	    predict_track(&model, &fs, &track, &err) == 0) {
		if (output == NULL) {
			rc = csv_write(stdout, &track, "w,h1,h2");
			if (rc != 0 || fflush(stdout) != 0)
				rc = averr_set(&err, "cannot write the track to "
				    "standard output");
		} else {
			rc = write_track(output, &track, &err);
		}
	}
	matrix_free(&track);
	model_free(&model);
	featureset_free(&fs);
	store_close(st);
	return rc == 0 ? CMD_OK : cmd_error(cmd, &err);
}
