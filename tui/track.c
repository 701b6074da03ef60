/* track.c: a run's predicted track, or a set's own. */
#include "config.h"

#include "track.h"

#include <stdlib.h>
#include <string.h>

#include "model.h"
#include "predict.h"
#include "run.h"

int
track_of(struct store *st, const char *run, const struct featureset *fs,
    struct matrix *track, char *note, size_t size, struct averr *err)
{
	struct model m;
	int rc;

	memset(track, 0, sizeof *track);
	if (size > 0)
		note[0] = '\0';
	if (run == NULL || run[0] == '\0') {
		if (fs->visual.rows == 0)
			return averr_set(err, "%s has no visual track of its "
			    "own: choose a run's prediction", fs->name);
		return matrix_copy(track, &fs->visual, err);
	}
	/* A run that failed or was stopped before its networks trained is
	 * refused, one that was stopped later says so, as in predict. */
	if (run_load_model(st, run, &m, note, size, err) != 0)
		return -1;
	rc = predict_track(&m, fs, track, err);
	model_free(&m);
	return rc;
}
