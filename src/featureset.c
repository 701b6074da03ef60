/* featureset.c: a feature set: audio and visual frames with their context. */
#include "config.h"

#include "featureset.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

const char *
vis_dim_name(int d)
{
	static const char *const name[VIS_DIMS] = { "w", "h1", "h2" };

	return d >= 0 && d < VIS_DIMS ? name[d] : "?";
}

void
featureset_init(struct featureset *fs)
{
	memset(fs, 0, sizeof *fs);
}

void
featureset_free(struct featureset *fs)
{
	free(fs->name);
	matrix_free(&fs->audio);
	matrix_free(&fs->visual);
	free(fs->segs);
	free(fs->source);
	free(fs->parent);
	free(fs->provenance);
	matrix_free(&fs->energy);
	free(fs->track_kind);
	free(fs->track_settings);
	free(fs->track_phones);
	featureset_init(fs);
}

void
featureset_frontend(const struct featureset *fs, struct frontend *fe)
{
	if (fs->fe.dims > 0)
		*fe = fs->fe;
	else
		frontend_external(fe, (int)fs->audio.cols);
}

/* Whether frame t is under the energy floor. */
static int
is_quiet(const struct featureset *fs, size_t t)
{
	return fs->energy.rows == fs->audio.rows && fs->energy.rows > t &&
	    fs->fe.kind == FRONTEND_AVANIM &&
	    fs->energy.data[t] <= fs->fe.floor_dbfs;
}

size_t
featureset_quiet_frames(const struct featureset *fs)
{
	if (fs->energy.rows != fs->audio.rows)
		return 0;
	return featureset_energy_quiet(&fs->energy, &fs->fe);
}

size_t
featureset_energy_quiet(const struct matrix *energy,
    const struct frontend *fe)
{
	size_t n = 0;

	if (fe->kind != FRONTEND_AVANIM)
		return 0;
	for (size_t t = 0; t < energy->rows; t++)
		n += energy->data[t] <= fe->floor_dbfs;
	return n;
}

int
featureset_is_speech(const struct featureset *fs, size_t t)
{
	if (is_quiet(fs, t))
		return 0;
	if (!fs->has_silence || fs->audio.cols < 2)
		return 1;
	return MATRIX_AT(&fs->audio, t, 0) > fs->silence[0] &&
	    MATRIX_AT(&fs->audio, t, 1) > fs->silence[1];
}

size_t
featureset_speech_frames(const struct featureset *fs)
{
	size_t n = 0;

	for (size_t t = 0; t < fs->audio.rows; t++)
		n += (size_t)featureset_is_speech(fs, t);
	return n;
}

int
featureset_segment_default(struct featureset *fs, struct averr *err)
{
	unsigned char *mask;
	int rc;

	free(fs->segs);
	fs->segs = NULL;
	fs->nsegs = 0;
	if (fs->audio.rows == 0)
		return 0;
	mask = malloc(fs->audio.rows);
	if (mask == NULL)
		return averr_set(err, "out of memory");
	for (size_t t = 0; t < fs->audio.rows; t++)
		mask[t] = (unsigned char)featureset_is_speech(fs, t);
	rc = segment_find(mask, fs->audio.rows, SEGMENT_DEFAULT_GAP,
	    SEGMENT_DEFAULT_MIN, &fs->segs, &fs->nsegs, err);
	free(mask);
	return rc;
}

int
featureset_validate(const struct featureset *fs, const char *name,
    struct averr *err)
{
	size_t r, c;

	if (fs->audio.rows == 0 || fs->audio.cols == 0)
		return averr_set(err, "%s: no audio frames", name);
	if (fs->visual.rows != 0 && fs->visual.rows != fs->audio.rows)
		return averr_set(err, "%s: %zu visual frames but %zu audio "
		    "frames", name, fs->visual.rows, fs->audio.rows);
	if (fs->visual.rows != 0 && fs->visual.cols != VIS_DIMS)
		return averr_set(err, "%s: visual frames have %zu values, "
		    "expected %d (w, h1, h2)", name, fs->visual.cols, VIS_DIMS);
	if (fs->has_silence && fs->audio.cols < 2)
		return averr_set(err, "%s: a silence model needs at least 2 "
		    "audio values a frame", name);
	if (!(fs->fps > 0 && fs->fps <= 1000))
		return averr_set(err, "%s: frame rate %g is not in (0, 1000]",
		    name, fs->fps);
	if (!matrix_all_finite(&fs->audio, &r, &c))
		return averr_set(err, "%s: audio frame %zu value %zu is not "
		    "finite", name, r + 1, c + 1);
	if (fs->visual.rows != 0 && !matrix_all_finite(&fs->visual, &r, &c))
		return averr_set(err, "%s: visual frame %zu value %zu is not "
		    "finite", name, r + 1, c + 1);
	if (fs->has_silence &&
	    (!isfinite(fs->silence[0]) || !isfinite(fs->silence[1])))
		return averr_set(err, "%s: silence model is not finite", name);
	if (fs->fe.dims > 0 && (size_t)fs->fe.dims != fs->audio.cols)
		return averr_set(err, "%s: %zu audio values a frame, but its "
		    "front end makes %d", name, fs->audio.cols, fs->fe.dims);
	if (fs->energy.rows != 0 && (fs->energy.rows != fs->audio.rows ||
	    fs->energy.cols != 1))
		return averr_set(err, "%s: %zu energies for %zu frames", name,
		    fs->energy.rows, fs->audio.rows);
	return 0;
}
