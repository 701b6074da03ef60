/* track.c: a run's predicted track, or a set's own. */
#include "config.h"

#include "track.h"

#include <stdlib.h>
#include <string.h>

#include "model.h"
#include "predict.h"
#include "store-run.h"

int
track_of(struct store *st, const char *run, const struct featureset *fs,
    struct matrix *track, struct averr *err)
{
	struct model m;
	char *text;
	int rc;

	memset(track, 0, sizeof *track);
	if (run == NULL || run[0] == '\0') {
		if (fs->visual.rows == 0)
			return averr_set(err, "%s has no visual track of its "
			    "own: choose a run's prediction", fs->name);
		return matrix_copy(track, &fs->visual, err);
	}
	if (store_run_weights(st, run, &text, err) != 0)
		return -1;
	rc = model_parse(text, strlen(text), run, &m, err);
	free(text);
	if (rc != 0)
		return -1;
	rc = predict_track(&m, fs, track, err);
	model_free(&m);
	return rc;
}
