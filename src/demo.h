/* demo.h: the built-in demo corpus: digits spoken by eSpeak NG with lip tracks. */
#ifndef AVANIM_DEMO_H
#define AVANIM_DEMO_H

#include <stddef.h>
#include <stdint.h>

#include "audio.h"
#include "error.h"
#include "face.h"
#include "featureset.h"
#include "progress.h"

/* The three sets of the corpus, in this order. */
enum { DEMO_TRAIN = 0, DEMO_VALIDATE = 1, DEMO_TEST = 2, DEMO_SETS = 3 };

/* The digits of a repetition, in the order spoken, with their words. */
#define DEMO_DIGITS "1234567890"

/*
 * What to make: repetitions of the ten digits in each set, and the seed
 * every random choice comes from (voice, variant, speed, pitch, pauses,
 * loudness, background noise).
 */
struct demo_opts {
	uint64_t seed;
	int reps[DEMO_SETS];
	double fps;
};

/* The defaults: seed 1, 12 / 2 / 2 repetitions, 30 fps. */
void demo_opts_default(struct demo_opts *o);

/*
 * One set of the corpus: the feature set (audio features from the
 * synthesized speech through audio.c, the coarticulated visual track in
 * pixels of the drawn mouth, the corpus's silence model, the utterances
 * with their true digit labels), and each repetition's signal; every
 * repetition is a whole number of frames long, so the signals one after
 * the other have exactly the set's frame count. voices[r] names the
 * eSpeak voice of repetition r ("en-us+f2 170 wpm pitch 40").
 */
struct demo_set {
	struct featureset fs;
	struct audio_signal *reps;
	char (*voices)[64];
	int nreps;
};

/* The corpus: its three sets and the face "demo-mouth" (the drawn mouth,
 * its fitted mesh and the ece417 rig). The struct owns everything. */
struct demo_corpus {
	struct demo_set set[DEMO_SETS];
	struct face face;
};

/* The set names under a prefix: "demo/train", "demo/validate",
 * "demo/test"; and the face's name. */
extern const char *const demo_set_suffix[DEMO_SETS];
#define DEMO_FACE_NAME "demo-mouth"

/*
 * Build the corpus. The same options give the same corpus, bit for bit.
 * Set names are prefix/train etc. progress (may be NULL) is called per
 * repetition with stage "corpus". Needs the eSpeak NG data.
 */
int demo_build(struct demo_corpus *c, const struct demo_opts *o,
    const char *prefix, progress_fn progress, void *ctx, struct averr *err);

void demo_free(struct demo_corpus *c);

/* The sha256 of everything in the corpus (matrices, silence model,
 * segments and labels, image, mesh), as 64 hex digits. */
int demo_digest(const struct demo_corpus *c, char out[65], struct averr *err);

/* A set's repetitions one after the other as one signal (owned by the
 * caller), for a WAV of the whole set. */
int demo_set_signal(const struct demo_set *s, struct audio_signal *out,
    struct averr *err);

#endif
