/* cmd-predict.c: avanim predict RUN --on SET: a run's visual track. */
#include "config.h"

#include <errno.h>
#include <stdio.h>
#include <string.h>

#include "cmd.h"
#include "csv.h"
#include "outfile.h"
#include "run.h"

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
write_track(const char *path, const struct matrix *track, struct averr *err)
{
	struct outfile f;

	if (outfile_open(&f, path, err) != 0)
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
	struct averr err;
	char note[RUN_WHY_MAX + 256];
	struct matrix track = { 0 };
	int c, rc;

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
	rc = app_predict(ctx->db_path, p.args[0], on, &track, note,
	    sizeof note, &err);
	run_note_print(cmd->name, note);
	if (rc == 0 && output == NULL) {
		rc = csv_write(stdout, &track, "w,h1,h2");
		if (rc != 0 || fflush(stdout) != 0)
			rc = averr_set(&err, "cannot write the track to "
			    "standard output");
	} else if (rc == 0) {
		rc = write_track(output, &track, &err);
	}
	matrix_free(&track);
	return rc == 0 ? CMD_OK : cmd_error(cmd, &err);
}
