/* featureset.h: a feature set: audio and visual frames with their context. */
#ifndef AVANIM_FEATURESET_H
#define AVANIM_FEATURESET_H

#include <stdint.h>

#include "frontend.h"
#include "matrix.h"
#include "segment.h"

/* The visual dimensions, in this order: the change from the neutral
 * mouth of the width, the upper-lip height and the lower-lip height,
 * in pixels of the face the data was measured on. */
enum { VIS_W = 0, VIS_H1 = 1, VIS_H2 = 2, VIS_DIMS = 3 };

/* The name of visual dimension d (0 .. VIS_DIMS - 1): "w", "h1", "h2". */
const char *vis_dim_name(int d);

/*
 * A feature set: audio (frames x audio dims) and optionally visual
 * (frames x 3, or 0 x 0 when there is none) at fps frames a second, a
 * silence model (frame t is speech when audio(t, 0) > silence[0] and
 * audio(t, 1) > silence[1], and its energy, when known, is above the
 * front end's floor), its utterance segments and provenance.
 * Strings are owned (free with featureset_free); NULL when unknown.
 */
struct featureset {
	int64_t id;		/* store id, 0 before it is stored */
	char *name;		/* "mp5/train" */
	struct matrix audio;
	struct matrix visual;
	double fps;		/* frames a second */
	int has_silence;
	double silence[2];
	struct segment *segs;	/* utterances, in frame order */
	int nsegs;
	char *source;		/* the file it came from, as given */
	char sha256[65];	/* of that file, "" when none */
	char *parent;		/* the set it was split from, or NULL */
	char *provenance;	/* free text: variable, ranges, ... */
	char created[32];	/* UTC, "YYYY-MM-DD HH:MM:SS" */
	struct frontend fe;	/* how the audio was made; dims 0: external */
	struct matrix energy;	/* frames x 1, dBFS; 0 x 0 when unknown */
	int64_t sound_set;	/* the set whose sound this is, 0 for none */
	int64_t sound_frame;	/* where this set begins in that sound */
	/* How the visual track was made when it was derived from the sound
	 * rather than measured: NULL for a measured track, "phonetic" for
	 * one made from recognised phones; then the recogniser's settings
	 * (a JSON object) and the phones with their times (a JSON array). */
	char *track_kind;
	char *track_settings;
	char *track_phones;
};

/* An empty set (all zero, NULL strings). */
void featureset_init(struct featureset *fs);

/* Free everything fs owns and leave it empty. */
void featureset_free(struct featureset *fs);

/* Whether frame t is speech: its energy (when known) above the front
 * end's floor, and the set's silence model; every frame is speech when
 * the set has neither. */
int featureset_is_speech(const struct featureset *fs, size_t t);

/* The number of speech frames. */
size_t featureset_speech_frames(const struct featureset *fs);

/* Find and store the set's utterances with the segment defaults, all
 * unlabelled (replaces any segments it had). */
int featureset_segment_default(struct featureset *fs, struct averr *err);

/* The set's front end, external of the audio's width when it has none
 * recorded. */
void featureset_frontend(const struct featureset *fs, struct frontend *fe);

/* The frames whose energy is at or under the floor. */
size_t featureset_quiet_frames(const struct featureset *fs);

/* The same from the energies alone (frames x 1, dBFS) under the front
 * end fe: 0 unless fe is avanim's own. */
size_t featureset_energy_quiet(const struct matrix *energy,
    const struct frontend *fe);

/* Check a set before it is stored: names, shapes, finite values. name is
 * the file it came from, for messages. */
int featureset_validate(const struct featureset *fs, const char *name,
    struct averr *err);

#endif
