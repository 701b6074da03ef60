/* livetrack.h: the visual track of a stream of feature rows, frame by frame,
 * as predict_track gives it for the whole set. */
#ifndef AVANIM_LIVETRACK_H
#define AVANIM_LIVETRACK_H

#include <stddef.h>

#include "audio.h"
#include "error.h"
#include "mlp.h"
#include "model.h"

/*
 * A model applied to feature rows as they come (live_track_push) and
 * giving each frame of the track (live_track_next) once every row it
 * rests on has come: the networks' inputs of frame t rest on rows up to
 * t + inputs_future, the smoothing on the frames up to t + (smooth -
 * 1) / 2. What it gives is what predict_track gives on the whole set of
 * those rows (silent frames neutral, smoothed the same way, the windows
 * narrowing at the end once live_track_end says it came), to the
 * rounding of the networks' arithmetic. Frames are speech when their
 * energy is above the front end's floor: a live set has no silence
 * model estimated from a whole recording. The model is borrowed.
 */
struct live_track {
	const struct model *m;
	int dims;		/* values a row */
	int past;		/* rows before t the inputs reach back */
	int ahead;		/* rows after t the inputs reach */
	int half;		/* the smoothing's half window */
	int nets[3];		/* networks of each dimension */
	double floor;		/* dBFS */
	double *rows, *energy;	/* rows row_first .. row_first + row_n - 1 */
	size_t row_first, row_n, row_cap, energy_cap;
	double *raw;		/* unsmoothed frames raw_first .. + raw_n - 1 */
	size_t raw_first, raw_n, raw_cap;
	size_t made;		/* unsmoothed frames made */
	size_t given;		/* frames given out */
	int ended;
	struct mlp_work *work;	/* each network's, for one frame */
	double *xs;		/* a frame's inputs, scaled */
};

/*
 * The front-end options that make the features m was trained on (for
 * stream_fe_init); -1 saying why a stream cannot make them: features
 * from outside avanim, or a mean over each whole recording (a run for
 * live is trained on a set imported with --cmn causal), or inputs
 * centred on their repetition.
 */
int live_model_opts(const struct model *m, struct audio_opts *o,
    struct averr *err);

/* Start applying m (checked with live_model_opts). */
int live_track_init(struct live_track *lt, const struct model *m,
    struct averr *err);

void live_track_free(struct live_track *lt);

/* The next row (dims values, as the front end gives them) and its
 * frame's energy in dBFS. */
int live_track_push(struct live_track *lt, const double *row, double energy,
    struct averr *err);

/* No more rows: the last frames are made with the set's end as near. */
int live_track_end(struct live_track *lt, struct averr *err);

/* The next frame of the track, when it is ready: w, h1, h2 (pixels)
 * into p, its index into *t; 1, or 0 when none is ready. */
int live_track_next(struct live_track *lt, double p[3], size_t *t);

/* Frames after its own the track of a frame waits for: the inputs'
 * reach and the smoothing's half window. */
int live_track_wait(const struct live_track *lt);

#endif
