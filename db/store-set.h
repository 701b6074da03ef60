/* store-set.h: feature sets in the store. */
#ifndef AVANIM_STORE_SET_H
#define AVANIM_STORE_SET_H

#include "audio.h"
#include "featureset.h"
#include "store.h"

/* One line of the list of sets: no matrices. Strings owned (free with
 * store_set_summaries_free). */
struct set_summary {
	int64_t id;
	char *name;
	size_t frames;
	size_t audio_dims;
	size_t visual_dims;	/* 0 when there is no visual track */
	size_t speech_frames;
	int utterances;
	int labelled;		/* utterances that have a label */
	double fps;
	char *source;
	char *parent;		/* the set it was split from, or NULL */
	char created[32];
	char *track_kind;	/* "phonetic" for a derived track, or NULL */
};

/*
 * Store fs under fs->name with its segments; sets fs->id. When a set of
 * that name exists: with replace it is replaced (its runs keep pointing
 * at the name they were trained on), without it the call fails saying
 * so, and fails with "already imported" when the same source sha256 is
 * already stored under that name. Call inside a transaction.
 */
int store_set_put(struct store *st, struct featureset *fs, int replace,
    struct averr *err);

/* Load the set named name whole (matrices, segments, provenance). */
int store_set_get(struct store *st, const char *name, struct featureset *fs,
    struct averr *err);

/* Load the set with this id. */
int store_set_get_id(struct store *st, int64_t id, struct featureset *fs,
    struct averr *err);

/* The shapes of a set's matrices and its speech frames as stored. */
struct set_shape {
	size_t frames;
	size_t audio_cols;
	size_t visual_rows, visual_cols;
	size_t speech_frames;
};

/*
 * The set of that id without its audio and visual matrices (left 0 x 0
 * in fs, their shapes in shape): its segments, front end, energies and
 * derived track, read without the frames, so that describing a set of
 * any length costs little memory and time. fs is the caller's to free.
 */
int store_set_get_id_head(struct store *st, int64_t id, struct featureset *fs,
    struct set_shape *shape, struct averr *err);

/* Replace the set's segments (labels included). In a transaction. */
int store_set_put_segments(struct store *st, int64_t set_id,
    const struct segment *segs, int nsegs, struct averr *err);

/* All sets by name; *out owned by the caller. */
int store_set_list(struct store *st, struct set_summary **out, size_t *n,
    struct averr *err);
void store_set_summaries_free(struct set_summary *list, size_t n);

/* One sound file a set was made from, as stored: its bytes as given.
 * Owned (free with store_set_sounds_free) when the store made it. */
struct set_sound {
	char *name;		/* the file as it was given */
	char sha256[65];
	int64_t frames;		/* the set's frames it makes */
	void *data;
	size_t size;
};

/*
 * Store the n sound files set set_id was made from, in order, and make
 * them the set's sound (from its frame 0). In a transaction.
 */
int store_set_put_sounds(struct store *st, int64_t set_id,
    const struct set_sound *s, int n, struct averr *err);

/* The sound files of set set_id in order (*n is 0 when it has none). */
int store_set_sounds(struct store *st, int64_t set_id, struct set_sound **out,
    int *n, struct averr *err);
void store_set_sounds_free(struct set_sound *s, int n);

/*
 * The sound of fs's frames 0 .. frames-1, as one mono signal: the files
 * of the set that holds it (fs->sound_set), decoded, brought to the
 * highest of their rates, each padded or cut to the frames it made, one
 * after the other, and cut from fs->sound_frame. *out is empty (n 0)
 * when fs has no sound. Owned by the caller (audio_signal_free).
 */
int store_set_sound_signal(struct store *st, const struct featureset *fs,
    size_t frames, struct audio_signal *out, struct averr *err);

/* Whether a set of that name exists (1), not (0), or error (-1). */
int store_set_exists(struct store *st, const char *name, struct averr *err);

#endif
