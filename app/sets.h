/* sets.h: a set's utterances found and labelled, and new sets made from
 * ranges of them: what segment and split do. */
#ifndef AVANIM_APP_SETS_H
#define AVANIM_APP_SETS_H

#include "error.h"
#include "featureset.h"
#include "fileio.h"
#include "optdef.h"

/* What segment is asked, and what it did. */
struct segment_job {
	const char *set;
	int gap, min;		/* frames: silence merged, shortest run */
	const char *labels;	/* cycling labels, or NULL */
	const char *labels_file;	/* one label a line, or NULL */
	struct filebuf file;	/* private: the labels file */
	/* What was done, for the report. */
	int nsegs;
	int labelled;
	int kept;		/* the old labels were kept (same bounds) */
};

/* Find job->set's utterances with its silence model and label them (or
 * keep the labels of the same utterances), in one transaction. */
int app_segment(const char *db_path, struct segment_job *job,
    struct averr *err);

/* The parts a split makes, and their names. */
enum { SPLIT_TRAIN, SPLIT_VALID, SPLIT_TEST, SPLIT_PARTS };
extern const char *const split_part_name[SPLIT_PARTS];

/* A range of utterances (0-based, inclusive). */
struct split_range {
	int given;
	long lo, hi;
};

/* The parser of a --train, --valid or --test row: "A-B" or "A" into
 * the struct split_range at dest. */
int split_range_option(void *dest, const struct optdef *o, const char *arg,
    struct averr *err);

/* What split is asked, and what it made. */
struct split_job {
	const char *set;
	const char *prefix;	/* of the new sets' names */
	struct split_range part[SPLIT_PARTS];
	struct featureset out[SPLIT_PARTS];	/* made; split_job_free */
};

/* Store the parts given of job->set as PREFIX/train, ... in one
 * transaction; ranges outside the set or overlapping are refused. */
int app_split(const char *db_path, struct split_job *job, struct averr *err);
void split_job_free(struct split_job *job);

#endif
