/* cmd-weights.c: avanim weights export|import: trained mappings as text. */
#include "config.h"

#include <errno.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "cmd.h"
#include "fileio.h"
#include "model.h"
#include "outfile.h"
#include "store.h"
#include "store-run.h"
#include "text.h"

static int cmd_weights_exec(struct cmd_ctx *, int, char **);

enum { OPT_NAME = OPTDEF_LONG_ONLY };

static const struct optdef weights_options[] = {
	{ "output", 'o', "FILE", "export: the file to write" },
	{ "name", OPT_NAME, "NAME", "import: the name of the new run" },
	{ NULL, 0, NULL, NULL }
};

const struct cmd_entry cmd_weights_entry = {
	.name = "weights",
	.usage = "export RUN -o FILE\n"
	    "import FILE --name NAME",
	.summary = "Export a run's trained mapping as a weights text file, or "
	    "import one as a new run.",
	.options = weights_options,
	.exec = cmd_weights_exec,
};

static int
weights_export(struct cmd_ctx *ctx, const char *run, const char *output,
    struct averr *err)
{
	struct store *st;
	struct model model;
	struct outguard guard;
	char *text;
	int rc;

	if (store_open(&st, ctx->db_path, STORE_OPEN_EXISTING, err) != 0)
		return -1;
	rc = store_output_guard(st, &guard, err) != 0 ? -1 :
	    store_run_weights(st, run, &text, err);
	store_close(st);
	if (rc != 0)
		return -1;
	/* only a text that reads back is written out */
	if (model_parse(text, strlen(text), run, &model, err) != 0) {
		free(text);
		return -1;
	}
	model_free(&model);
	rc = outfile_write_all(output, text, strlen(text), &guard, err);
	free(text);
	return rc;
}

/* Whether s can go between JSON quotes as it is, and is short enough
 * for the configuration text. */
static int
json_safe(const char *s)
{
	if (strlen(s) > 200)
		return 0;
	for (; *s != '\0'; s++)
		if ((unsigned char)*s < 0x20 || *s == '"' || *s == '\\')
			return 0;
	return 1;
}

static int
weights_import(struct cmd_ctx *ctx, const char *path, const char *name,
    struct averr *err)
{
	struct filebuf fb = { 0 };
	struct store *st;
	struct model model;
	struct run_new rn;
	char hidden[128] = "", config[512], fe[FRONTEND_TEXT_MAX];
	char *text = NULL;
	int64_t id;
	int rc = -1;

	if (filebuf_read(&fb, path, MODEL_MAX_TEXT, err) != 0)
		return -1;
	if (model_parse(fb.data, fb.size, path, &model, err) != 0) {
		filebuf_free(&fb);
		return -1;
	}
	filebuf_free(&fb);
	/* store the canonical text, which is the same as the file's when
	 * avanim wrote it */
	if (model_format(&model, &text, err) != 0)
		goto done;
	for (int l = 1, len = 0; l < model.net[0].nlayers; l++)
		len += snprintf(hidden + len, sizeof hidden - (size_t)len,
		    "%s%d", l > 1 ? "," : "", model.net[0].size[l]);
	snprintf(config, sizeof config, "{\"algo\": \"imported\", "
	    "\"source\": \"%s\", \"mode\": \"%s\", \"smooth\": %d}",
	    path_basename(path), model.net[0].size[model.net[0].nlayers] > 1 ?
	    "joint" : "per-dim",
	    model.smooth);
	if (!json_safe(path_basename(path)))
		snprintf(config, sizeof config, "{\"algo\": \"imported\"}");
	memset(&rn, 0, sizeof rn);
	rn.name = name;
	rn.algo = "imported";
	rn.hidden = hidden[0] != '\0' ? hidden : NULL;
	rn.nets = model.nnets;
	rn.config = config;
	rn.frontend = frontend_text(&model.fe, fe);
	if (store_open(&st, ctx->db_path, STORE_OPEN_EXISTING, err) != 0)
		goto done;
	if (store_begin(st, err) == 0) {
		if (store_run_begin(st, &rn, &id, err) == 0 &&
		    store_run_finish(st, id, "done", "imported", -1, NAN, 0,
		    NAN, text, err) == 0)
			rc = store_commit(st, err);
		else
			store_rollback(st);
	}
	store_close(st);
	if (rc == 0)
		printf("run %s: imported from %s (%d network%s)\n", name,
		    path, model.nnets, model.nnets == 1 ? "" : "s");
done:
	free(text);
	model_free(&model);
	return rc;
}

static int
cmd_weights_exec(struct cmd_ctx *ctx, int argc, char **argv)
{
	const struct cmd_entry *cmd = &cmd_weights_entry;
	struct cmd_parse p;
	const char *output = NULL, *name = NULL, *what;
	struct averr err;
	int c, rc;

	cmd_parse_init(&p, cmd, argc, argv);
	while ((c = cmd_getopt(&p)) != -1) {
		if (c == 'o')
			output = p.arg;
		else if (c == OPT_NAME)
			name = p.arg;
		else
			return CMD_USAGE;
	}
	if (p.nargs != 2)
		return cmd_usage(cmd, "weights takes export RUN or import FILE");
	what = p.args[0];
	if (strcmp(what, "export") == 0) {
		if (output == NULL || name != NULL)
			return cmd_usage(cmd, "weights export takes RUN -o "
			    "FILE");
		rc = weights_export(ctx, p.args[1], output, &err);
	} else if (strcmp(what, "import") == 0) {
		if (name == NULL || output != NULL)
			return cmd_usage(cmd, "weights import takes FILE "
			    "--name NAME");
		if (name_check(name, "--name", &err) != 0)
			return cmd_usage(cmd, err.msg);
		rc = weights_import(ctx, p.args[1], name, &err);
	} else {
		return cmd_usage(cmd, "weights export or weights import?");
	}
	return rc == 0 ? CMD_OK : cmd_error(cmd, &err);
}
