/* cmd-predict.c: avanim predict RUN --on SET: a run's visual track. */
#include "config.h"

#include <errno.h>
#include <stdio.h>
#include <string.h>

#include "cmd.h"
#include "csv.h"
#include "featureset.h"
#include "model.h"
#include "outfile.h"
#include "predict.h"
#include "run.h"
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

/* Write the track to path: a temporary file renamed into place. */
static int
write_track(struct store *st, const char *path, const struct matrix *track,
    struct averr *err)
{
	struct outguard guard;
	struct outfile f;

	if (store_output_guard(st, &guard, err) != 0 ||
	    outfile_open(&f, path, &guard, err) != 0)
		return -1;
	if (csv_write(f.fp, track, "w,h1,h2") != 0) {
		outfile_abandon(&f);
		return averr_set(err, "%s: cannot write: %s", path,
		    strerror(errno));
	}
	return outfile_commit(&f, 1, err);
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
	char note[RUN_WHY_MAX + 256];
	struct matrix track = { 0 };
	int c, loaded, rc = -1;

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
	loaded = run_load_model(st, p.args[0], &model, note, sizeof note,
	    &err) == 0;
	if (loaded)
		run_note_print(cmd->name, note);
	if (loaded && store_set_get(st, on, &fs, &err) == 0 &&
	    predict_track(&model, &fs, &track, &err) == 0) {
		if (output == NULL) {
			rc = csv_write(stdout, &track, "w,h1,h2");
			if (rc != 0 || fflush(stdout) != 0)
				rc = averr_set(&err, "cannot write the track to "
				    "standard output");
		} else {
			rc = write_track(st, output, &track, &err);
		}
	}
	matrix_free(&track);
	model_free(&model);
	featureset_free(&fs);
	store_close(st);
	return rc == 0 ? CMD_OK : cmd_error(cmd, &err);
}
