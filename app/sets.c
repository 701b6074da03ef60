/* sets.c: a set's utterances found and labelled, and new sets made from
 * ranges of them: what segment and split do. */
#include "config.h"

#include "sets.h"

#include <errno.h>
#include <limits.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "fileio.h"
#include "import.h"
#include "segment.h"
#include "store.h"
#include "store-set.h"
#include "utterance.h"

const char *const split_part_name[SPLIT_PARTS] = { "train", "valid", "test" };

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

int
app_segment(const char *db_path, struct segment_job *job, struct averr *err)
{
	int rc;

	memset(&job->file, 0, sizeof job->file);
	if (job->labels_file != NULL && filebuf_read(&job->file,
	    job->labels_file, FILE_MAX_BYTES, err) != 0)
		return -1;
	rc = import_in_one_transaction(db_path, put_segments, job, err);
	filebuf_free(&job->file);
	return rc;
}

/* Parse "A-B" or "A" (0-based utterance indices). */
static int
parse_range(const char *opt, const char *arg, long *lo, long *hi,
    struct averr *err)
{
	char *end;

	errno = 0;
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
	/* a number past the range of long would read as LONG_MAX */
	if (errno == ERANGE || *hi > INT_MAX)
		return averr_set(err, "--%s: '%s': an utterance index past "
		    "%d", opt, arg, INT_MAX);
	if (*lo < 0 || *hi < *lo || arg[0] == '-' || arg[0] == '+')
		goto bad;
	return 0;
bad:
	return averr_set(err, "--%s: '%s' is not a range A-B of utterances "
	    "(0-based, A <= B)", opt, arg);
}

int
split_range_option(void *dest, const struct optdef *o, const char *arg,
    struct averr *err)
{
	struct split_range *r = dest;

	if (parse_range(o->name, arg, &r->lo, &r->hi, err) != 0)
		return -1;
	r->given = 1;
	return 0;
}

/* Refuse ranges outside the set and ranges that overlap. */
static int
check_ranges(const struct split_job *job, int nsegs, struct averr *err)
{
	for (int p = 0; p < SPLIT_PARTS; p++) {
		if (!job->part[p].given)
			continue;
		if (nsegs == 0)
			return averr_set(err, "%s has no utterances to split "
			    "(see avanim segment)", job->set);
		if (job->part[p].hi >= nsegs)
			return averr_set(err, "--%s %ld-%ld: %s has %d "
			    "utterance%s (0-%d)", split_part_name[p], job->part[p].lo,
			    job->part[p].hi, job->set, nsegs, nsegs == 1 ? "" : "s",
			    nsegs - 1);
		for (int q = p + 1; q < SPLIT_PARTS; q++) {
			long a, b;

			if (!job->part[q].given)
				continue;
			a = job->part[p].lo > job->part[q].lo ? job->part[p].lo : job->part[q].lo;
			b = job->part[p].hi < job->part[q].hi ? job->part[p].hi : job->part[q].hi;
			if (a <= b)
				return averr_set(err, "--%s %ld-%ld and --%s "
				    "%ld-%ld overlap (utterances %ld-%ld)",
				    split_part_name[p], job->part[p].lo, job->part[p].hi,
				    split_part_name[q], job->part[q].lo, job->part[q].hi, a, b);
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
	int lo = (int)job->part[p].lo, hi = (int)job->part[p].hi;
	char prov[256];
	size_t n;

	utterance_span(parent->segs, parent->nsegs, lo, parent->audio.rows,
	    &begin, &dummy);
	utterance_span(parent->segs, parent->nsegs, hi, parent->audio.rows,
	    &dummy, &end);
	if (utterance_subset(parent, &lo, &hi, 1, fs, err) != 0)
		return -1;
	n = strlen(job->prefix) + strlen(split_part_name[p]) + 2;
	if ((fs->name = malloc(n)) == NULL)
		return averr_set(err, "out of memory");
	snprintf(fs->name, n, "%s/%s", job->prefix, split_part_name[p]);
	snprintf(prov, sizeof prov, "split of %s: utterances %d-%d, frames "
	    "%zu-%zu", parent->name, lo, hi, begin, end - 1);
	fs->provenance = strdup(prov);
	fs->parent = strdup(parent->name);
	if (fs->provenance == NULL || fs->parent == NULL)
		return averr_set(err, "out of memory");
	return parent->track_kind != NULL ? derived_part(fs, parent, begin,
	    err) : 0;
}

/* Refuse a new set's name that a set has already (split replaces
 * nothing: the old set, and what was cut or measured on it, stay). */
static int
name_free(struct store *st, const char *name, struct averr *err)
{
	int have = store_set_exists(st, name, err);

	if (have < 0)
		return -1;
	if (have)
		return averr_set(err, "a set named '%s' exists already; choose "
		    "another --name, or delete that set first", name);
	return 0;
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
	for (int p = 0; p < SPLIT_PARTS; p++) {
		if (!job->part[p].given)
			continue;
		if (make_part(job, p, &parent, err) != 0 ||
		    name_free(st, job->out[p].name, err) != 0 ||
		    store_set_put(st, &job->out[p], 0, err) != 0)
			goto out;
	}
	rc = 0;
out:
	featureset_free(&parent);
	return rc;
}

int
app_split(const char *db_path, struct split_job *job, struct averr *err)
{
	return import_in_one_transaction(db_path, put_split, job, err);
}

void
split_job_free(struct split_job *job)
{
	for (int k = 0; k < SPLIT_PARTS; k++)
		featureset_free(&job->out[k]);
}
