/* model.h: a trained audio-to-visual mapping and its weights text. */
#ifndef AVANIM_MODEL_H
#define AVANIM_MODEL_H

#include <stddef.h>

#include "error.h"
#include "featureset.h"
#include "inputs.h"
#include "frontend.h"
#include "mlp.h"

/* The largest committee, and the most networks a model has: a
 * committee of up to 16 for each of the 3 visual dimensions, twice
 * over when each is centred both ways (train.h). */
#define MODEL_MAX_COMMITTEE 16
/* The largest weight or scaling bound a model may hold: far beyond what
 * the data (pixels, audio features) give, short of what overflows. */
#define MODEL_VALUE_MAX 1e6

#define MODEL_MAX_NETS (MODEL_MAX_COMMITTEE * VIS_DIMS * 2)

/* The largest weights text avanim reads, in bytes. */
#define MODEL_MAX_TEXT ((size_t)256 * 1024 * 1024)

/*
 * A mapping from audio frames to the visual track: nnets networks, net k
 * predicting visual dimensions first_dim[k] .. first_dim[k] + outputs - 1
 * (one network per dimension, or one with all 3). Together they cover
 * w, h1 and h2 the same number of times, the committee size: a
 * dimension's prediction is the mean of its networks'. Network k's
 * inputs are made from a set's audio frames as in[k] says, and it
 * speaks only for the dimensions in use[k] (bit d for dimension d; a
 * joint network may learn a dimension another network predicts).
 * smooth is the window of the moving average that smooths the
 * predicted track (odd, 1 for none). fe is the front end of the features
 * it was trained on (dims 0 until known: model_check then takes it to be
 * external of the networks' inputs). Owns its networks.
 */
struct model {
	int nnets;
	struct mlp net[MODEL_MAX_NETS];
	int first_dim[MODEL_MAX_NETS];
	struct inputs in[MODEL_MAX_NETS];
	unsigned use[MODEL_MAX_NETS];
	int smooth;
	struct frontend fe;
	int lookahead;		/* frames of the future it was trained to
				 * use at most (--lookahead), -1 unbounded */
};

/*
 * The frames after t the prediction of frame t rests on: the most any
 * network's inputs look ahead, with the front end's context when a
 * network reads the raw stacked columns, plus the smoothing's half
 * window.
 */
int model_future(const struct model *m);

/* Network k (its mlp and first_dim set) takes a set's features as they
 * are and speaks for every dimension it predicts. */
void model_net_plain(struct model *m, int k);

/* Whether network k of m speaks for visual dimension d. */
int model_uses(const struct model *m, int k, int d);

/* An empty model. */
void model_init(struct model *m);

/* Free the networks and leave m empty. */
void model_free(struct model *m);

/* Number of audio dimensions the model takes from a set (0 when empty). */
int model_inputs(const struct model *m);

/* Check that the networks agree on the inputs, cover every visual
 * dimension (not always the same number of times), hold weights and scaling ranges
 * that are finite and within +-MODEL_VALUE_MAX (ranges with max >= min),
 * and that smooth is odd and at least 1. */
int model_check(const struct model *m, struct averr *err);

/* How many networks speak for visual dimension d: its prediction is
 * their mean. */
int model_dim_nets(const struct model *m, int d);

/* What network k of m speaks for, as runs show it: "w", "w,h1,h2", with
 * "+cmn" when its inputs are centred per repetition ("w+cmn"); buf of
 * size bytes. */
void model_net_text(const struct model *m, int k, char *buf, size_t size);

/*
 * The weights text of m (see avanim-weights(1)): the front end,
 * architecture, scaling and weights, every double with 17 significant digits so that parsing
 * it gives back the same bits. *text is malloc'd, owned by the caller.
 */
int model_format(const struct model *m, char **text, struct averr *err);

/*
 * Parse a weights text of size bytes into m (initialised here). Strict:
 * any unknown word, wrong count, non-finite or extra value fails with
 * "NAME: line N: problem"; sizes are checked against the limits before
 * anything is allocated. name is the file, for messages. A file of
 * version 1, older than the front end, reads as external features.
 */
int model_parse(const char *text, size_t size, const char *name,
    struct model *m, struct averr *err);

#endif
