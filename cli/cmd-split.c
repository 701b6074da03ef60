/* cmd-split.c: avanim split SET: new sets from ranges of utterances. */
#include "config.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "cmd.h"
#include "import.h"
#include "featureset.h"
#include "matrix.h"
#include "segment.h"
#include "store.h"
#include "store-set.h"
#include "utterance.h"
#include "text.h"

static int cmd_split_exec(struct cmd_ctx *, int, char **);

enum { PART_TRAIN, PART_VALID, PART_TEST, NPARTS };
enum { OPT_PART = OPTDEF_LONG_ONLY, OPT_NAME = OPT_PART + NPARTS };

static const struct optdef split_options[] = {
	{ "train", OPT_PART + PART_TRAIN, "A-B", "utterances A to B (0-based, "
	    "inclusive) become PREFIX/train" },
	{ "valid", OPT_PART + PART_VALID, "C-D", "utterances C to D become "
	    "PREFIX/valid" },
	{ "test", OPT_PART + PART_TEST, "E-F", "utterances E to F become "
	    "PREFIX/test" },
	{ "name", OPT_NAME, "PREFIX", "the prefix of the new sets' names "
	    "(default: SET)" },
	{ NULL, 0, NULL, NULL }
};

const struct cmd_entry cmd_split_entry = {
	.name = "split",
	.usage = "SET [--train A-B] [--valid C-D] [--test E-F] "
	    "[--name PREFIX]",
	.summary = "Make new sets from ranges of a set's utterances.",
	.options = split_options,
	.exec = cmd_split_exec,
};

static const char *const part_name[NPARTS] = { "train", "valid", "test" };

struct split_job {
	const char *set;
	const char *prefix;
	int given[NPARTS];
	long lo[NPARTS], hi[NPARTS];	/* utterance indices, inclusive */
	/* What was made, for the report. */
	struct featureset out[NPARTS];
};

/* Parse "A-B" or "A" (0-based utterance indices). */
static int
parse_range(const char *opt, const char *arg, long *lo, long *hi)
{
	char *end;
	char why[160];

	*lo = strtol(arg, &end, 10);
	if (end != arg && *end == '\0') {
		*hi = *lo;
	} else if (end != arg && *end == '-') {
		const char *b = end + 1;

		*hi = strtol(b, &end, 10);
		if (end == b || *end != '\0')
			goto bad;
	} else {
		goto bad;
	}
	if (*lo < 0 || *hi < *lo || arg[0] == '-' || arg[0] == '+')
		goto bad;
	return 0;
bad:
	snprintf(why, sizeof why, "--%s: '%s' is not a range A-B of "
	    "utterances (0-based, A <= B)", opt, arg);
	cmd_usage(&cmd_split_entry, why);
	return -1;
}

/* Refuse ranges outside the set and ranges that overlap. */
static int
check_ranges(const struct split_job *job, int nsegs, struct averr *err)
{
	for (int p = 0; p < NPARTS; p++) {
		if (!job->given[p])
			continue;
		if (nsegs == 0)
			return averr_set(err, "%s has no utterances to split "
			    "(see avanim segment)", job->set);
		if (job->hi[p] >= nsegs)
			return averr_set(err, "--%s %ld-%ld: %s has %d "
			    "utterance%s (0-%d)", part_name[p], job->lo[p],
			    job->hi[p], job->set, nsegs, nsegs == 1 ? "" : "s",
			    nsegs - 1);
		for (int q = p + 1; q < NPARTS; q++) {
			long a, b;

			if (!job->given[q])
				continue;
			a = job->lo[p] > job->lo[q] ? job->lo[p] : job->lo[q];
			b = job->hi[p] < job->hi[q] ? job->hi[p] : job->hi[q];
			if (a <= b)
				return averr_set(err, "--%s %ld-%ld and --%s "
				    "%ld-%ld overlap (utterances %ld-%ld)",
				    part_name[p], job->lo[p], job->hi[p],
				    part_name[q], job->lo[q], job->hi[q], a, b);
		}
	}
	return 0;
}

/* A part of a set whose visual track was derived is derived too: its
 * settings say which frames of the parent it holds, whose phones (in the
 * parent's times) are the parent's. */
static int
derived_part(struct featureset *fs, const struct featureset *parent,
    size_t begin, struct averr *err)
{
	size_t n = strlen(parent->track_settings) + 64;

	fs->track_kind = strdup(parent->track_kind);
	fs->track_settings = malloc(n);
	fs->track_phones = strdup("[]");
	if (fs->track_kind == NULL || fs->track_settings == NULL ||
	    fs->track_phones == NULL)
		return averr_set(err, "out of memory");
	snprintf(fs->track_settings, n, "{\"from_frame\": %zu, \"of\": %s}",
	    begin, parent->track_settings);
	return 0;
}

/* Make part p of the split from the parent set. */
static int
make_part(struct split_job *job, int p, const struct featureset *parent,
    struct averr *err)
{
	struct featureset *fs = &job->out[p];
	size_t begin, end, dummy;
	int lo = (int)job->lo[p], hi = (int)job->hi[p];
	char prov[256];
	size_t n;

	utterance_span(parent->segs, parent->nsegs, lo, parent->audio.rows,
	    &begin, &dummy);
	utterance_span(parent->segs, parent->nsegs, hi, parent->audio.rows,
	    &dummy, &end);
	if (utterance_subset(parent, &lo, &hi, 1, fs, err) != 0)
		return -1;
	n = strlen(job->prefix) + strlen(part_name[p]) + 2;
	if ((fs->name = malloc(n)) == NULL)
		return averr_set(err, "out of memory");
	snprintf(fs->name, n, "%s/%s", job->prefix, part_name[p]);
	snprintf(prov, sizeof prov, "split of %s: utterances %d-%d, frames "
	    "%zu-%zu", parent->name, lo, hi, begin, end - 1);
	fs->provenance = strdup(prov);
	fs->parent = strdup(parent->name);
	if (fs->provenance == NULL || fs->parent == NULL)
		return averr_set(err, "out of memory");
	return parent->track_kind != NULL ? derived_part(fs, parent, begin,
	    err) : 0;
}

static int
put_split(struct store *st, void *arg, struct averr *err)
{
	struct split_job *job = arg;
	struct featureset parent;
	int rc = -1;

	if (store_set_get(st, job->set, &parent, err) != 0)
		return -1;
	if (check_ranges(job, parent.nsegs, err) != 0)
		goto out;
	for (int p = 0; p < NPARTS; p++) {
		if (!job->given[p])
			continue;
		if (make_part(job, p, &parent, err) != 0 ||
		    store_set_put(st, &job->out[p], 0, err) != 0)
			goto out;
	}
	rc = 0;
out:
	featureset_free(&parent);
	return rc;
}

static int
cmd_split_exec(struct cmd_ctx *ctx, int argc, char **argv)
{
	struct cmd_parse p;
	struct split_job job;
	struct averr err;
	int c, rc = CMD_OK, any = 0;

	memset(&job, 0, sizeof job);
	cmd_parse_init(&p, &cmd_split_entry, argc, argv);
	while ((c = cmd_getopt(&p)) != -1) {
		if (c == OPT_NAME) {
			job.prefix = p.arg;
		} else if (c >= OPT_PART && c < OPT_PART + NPARTS) {
			c -= OPT_PART;
			if (parse_range(part_name[c], p.arg, &job.lo[c],
			    &job.hi[c]) != 0)
				return CMD_USAGE;
			job.given[c] = 1;
			any = 1;
		} else {
			return CMD_USAGE;
		}
	}
	if (p.nargs != 1)
		return cmd_usage(&cmd_split_entry, "split takes one SET");
	if (!any)
		return cmd_usage(&cmd_split_entry, "give at least one of "
		    "--train, --valid and --test");
	job.set = p.args[0];
	if (job.prefix == NULL)
		job.prefix = job.set;
	if (name_check(job.prefix, "--name", &err) != 0)
		return cmd_usage(&cmd_split_entry, err.msg);
	if (import_in_one_transaction(ctx->db_path, put_split, &job, &err) != 0) {
		rc = cmd_error(&cmd_split_entry, &err);
	} else {
		for (int k = 0; k < NPARTS; k++)
			if (job.given[k])
				printf("%-24s %6zu frames  %d utterance%s "
				    "(%ld-%ld of %s)\n", job.out[k].name,
				    job.out[k].audio.rows, job.out[k].nsegs,
				    job.out[k].nsegs == 1 ? "" : "s",
				    job.lo[k], job.hi[k], job.set);
	}
	for (int k = 0; k < NPARTS; k++)
		featureset_free(&job.out[k]);
	return rc;
}
