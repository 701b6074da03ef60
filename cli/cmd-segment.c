/* cmd-segment.c: avanim segment SET: find utterances and label them. */
#include "config.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "cmd.h"
#include "import.h"
#include "featureset.h"
#include "fileio.h"
#include "segment.h"
#include "store.h"
#include "store-set.h"
#include "utterance.h"

static int cmd_segment_exec(struct cmd_ctx *, int, char **);

enum { OPT_GAP = OPTDEF_LONG_ONLY, OPT_MIN, OPT_LABELS, OPT_LABELS_FILE };

static const struct optdef segment_options[] = {
	{ "gap", OPT_GAP, "FRAMES", "merge speech runs across at most this "
	    "many silent frames (default 10)" },
	{ "min", OPT_MIN, "FRAMES", "drop runs shorter than this (default 5)" },
	{ "labels", OPT_LABELS, "STRING", "labels that cycle over the "
	    "utterances: one character each (1234567890) or comma-separated; "
	    "their number must divide the utterances'" },
	{ "labels-file", OPT_LABELS_FILE, "FILE", "one label a line, one line "
	    "per utterance" },
	{ NULL, 0, NULL, NULL }
};

const struct cmd_entry cmd_segment_entry = {
	.name = "segment",
	.usage = "SET [--gap FRAMES] [--min FRAMES] "
	    "[--labels STRING | --labels-file FILE]",
	.summary = "Find a set's utterances with its silence model and label "
	    "them.",
	.options = segment_options,
	.exec = cmd_segment_exec,
};

struct segment_job {
	const char *set;
	long gap, min;
	const char *labels;
	const char *labels_file;
	struct filebuf file;
	/* What was done, for the report. */
	int nsegs;
	int labelled;
	int kept;
};

/* Whether two segmentations have the same utterance boundaries. */
static int
same_bounds(const struct segment *a, int na, const struct segment *b, int nb)
{
	if (na != nb)
		return 0;
	for (int k = 0; k < na; k++)
		if (a[k].first != b[k].first || a[k].last != b[k].last)
			return 0;
	return 1;
}

static int
put_segments(struct store *st, void *arg, struct averr *err)
{
	struct segment_job *job = arg;
	struct featureset fs;
	struct segment *segs;
	int nsegs, rc = -1;

	if (store_set_get(st, job->set, &fs, err) != 0)
		return -1;
	if (utterance_find(&fs, (int)job->gap, (int)job->min, &segs, &nsegs,
	    err) != 0)
		goto out;
	if (job->labels != NULL) {
		if (utterance_label_cycle(segs, nsegs, job->labels, err) != 0)
			goto out;
		job->labelled = 1;
	} else if (job->labels_file != NULL) {
		if (utterance_label_text(segs, nsegs, job->file.data,
		    job->file.size, job->labels_file, err) != 0)
			goto out;
		job->labelled = 1;
	} else if (same_bounds(segs, nsegs, fs.segs, fs.nsegs)) {
		/* The same utterances: they keep their labels. */
		for (int k = 0; k < nsegs; k++) {
			memcpy(segs[k].label, fs.segs[k].label,
			    SEGMENT_LABEL_MAX);
			job->kept |= segs[k].label[0] != '\0';
		}
	}
	if (store_set_put_segments(st, fs.id, segs, nsegs, err) != 0)
		goto out;
	job->nsegs = nsegs;
	rc = 0;
out:
	if (rc != 0)
		averr_prefix(err, job->set);
	free(segs);
	featureset_free(&fs);
	return rc;
}

static int
cmd_segment_exec(struct cmd_ctx *ctx, int argc, char **argv)
{
	struct cmd_parse p;
	struct segment_job job;
	struct averr err;
	int c, rc;

	memset(&job, 0, sizeof job);
	job.gap = SEGMENT_DEFAULT_GAP;
	job.min = SEGMENT_DEFAULT_MIN;
	cmd_parse_init(&p, &cmd_segment_entry, argc, argv);
	while ((c = cmd_getopt(&p)) != -1) {
		switch (c) {
		case OPT_GAP:
			if (cmd_parse_long(&cmd_segment_entry, "--gap", p.arg,
			    0, 100000, &job.gap) != 0)
				return CMD_USAGE;
			break;
		case OPT_MIN:
			if (cmd_parse_long(&cmd_segment_entry, "--min", p.arg,
			    1, 100000, &job.min) != 0)
				return CMD_USAGE;
			break;
		case OPT_LABELS: job.labels = p.arg; break;
		case OPT_LABELS_FILE: job.labels_file = p.arg; break;
		default:
			return CMD_USAGE;
		}
	}
	if (p.nargs != 1)
		return cmd_usage(&cmd_segment_entry, "segment takes one SET");
	if (job.labels != NULL && job.labels_file != NULL)
		return cmd_usage(&cmd_segment_entry, "--labels and "
		    "--labels-file exclude each other");
	job.set = p.args[0];
	if (job.labels_file != NULL && filebuf_read(&job.file,
	    job.labels_file, FILE_MAX_BYTES, &err) != 0)
		return cmd_error(&cmd_segment_entry, &err);
	rc = import_in_one_transaction(ctx->db_path, put_segments, &job, &err);
	filebuf_free(&job.file);
	if (rc != 0)
		return cmd_error(&cmd_segment_entry, &err);
	printf("%s: %d utterance%s (gap %ld, min %ld), %s\n", job.set,
	    job.nsegs, job.nsegs == 1 ? "" : "s", job.gap, job.min,
	    job.labelled ? "labelled" : job.kept ? "labels kept" :
	    "unlabelled");
	return CMD_OK;
}
