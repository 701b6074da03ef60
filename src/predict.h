/* predict.h: the visual track a trained mapping gives for a feature set. */
#ifndef AVANIM_PREDICT_H
#define AVANIM_PREDICT_H

#include "error.h"
#include "featureset.h"
#include "matrix.h"
#include "model.h"

/*
 * The visual track of fs under m, exactly as "avanim predict" writes it:
 * track becomes fs's frames x 3 (w, h1, h2, pixels, caller frees with
 * matrix_free). Each dimension is the mean of the networks that predict
 * it; frames the set's silence model calls silent are 0 (neutral); then
 * the track is smoothed with m->smooth (see predict_smooth). Fails,
 * naming both settings, when the set's front end is not the one the
 * model was trained on (frontend_same), and when the set's audio
 * dimensions differ from the model's inputs.
 */
int predict_track(const struct model *m, const struct featureset *fs,
    struct matrix *track, struct averr *err);

/*
 * Whether m can be applied to fs: 1 when fs's front end is the one m
 * was trained on (frontend_same) and its audio dimensions are m's
 * inputs, else 0 with err saying why, naming both settings.
 */
int predict_accepts(const struct model *m, const struct featureset *fs,
    struct averr *err);

/*
 * Smooth each column of track in place with a centred moving average of
 * window frames (odd; 1 leaves it as it is): frame t becomes the mean of
 * frames t-h .. t+h, h = (window - 1) / 2, and frames nearer an end than
 * h use the widest centred window that fits, so the first and last
 * frames stay as they are.
 */
int predict_smooth(struct matrix *track, int window, struct averr *err);

#endif
