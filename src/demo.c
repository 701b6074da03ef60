/* demo.c: the built-in demo corpus: digits spoken by eSpeak NG with lip tracks. */
#include "config.h"

#include "demo.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "fileio.h"
#include "mouth.h"
#include "rng.h"
#include "segment.h"
#include "synth.h"
#include "vec.h"
#include "viseme.h"

const char *const demo_set_suffix[DEMO_SETS] = { "train", "validate",
    "test" };

static const char *const digit_words[10] = { "zero", "one", "two", "three",
    "four", "five", "six", "seven", "eight", "nine" };

/* Accents and voice variants the repetitions draw from. */
static const char *const demo_voices[] = { "en", "en-us", "en-gb-x-rp",
    "en-gb-scotland", "en-029", "en-us-nyc" };
static const char *const demo_variants[] = { "", "+m1", "+m3", "+m7",
    "+f2", "+f4" };

#define NELEM(a) (sizeof (a) / sizeof (a)[0])

void
demo_opts_default(struct demo_opts *o)
{
	o->seed = 1;
	o->reps[DEMO_TRAIN] = 12;
	o->reps[DEMO_VALIDATE] = 2;
	o->reps[DEMO_TEST] = 2;
	o->fps = 30;
}

/* A growing sample buffer and phoneme span list for one repetition. */
struct rep_build {
	double *x;
	size_t n, cap;
	struct viseme_span *spans;
	size_t nspans, spcap;
	/* Each digit's speech, [start, end) in samples. */
	size_t word_start[10], word_end[10];
};

static int
rep_silence(struct rep_build *r, size_t n, struct averr *err)
{
	if (VEC_GROW_FROM(r->x, r->n + n, r->cap, 1 << 18) != 0)
		return averr_set(err, "out of memory");
	memset(r->x + r->n, 0, n * sizeof *r->x);
	r->n += n;
	return 0;
}

static int
rep_span(struct rep_build *r, double start, double end, const char *ph,
    struct averr *err)
{
	if (VEC_GROW_FROM(r->spans, r->nspans + 1, r->spcap, 128) != 0)
		return averr_set(err, "out of memory");
	r->spans[r->nspans++] = (struct viseme_span){ start, end, ph, 1.0 };
	return 0;
}

/* The phoneme names of a spoken word live as long as the corpus build:
 * they are interned here, in a table that never moves (the spans point
 * into it), large enough for eSpeak's English inventory. */
#define DEMO_MAX_PHONEMES 256

struct names {
	char name[DEMO_MAX_PHONEMES][8];
	size_t n;
};

static const char *
intern(struct names *nm, const char *s)
{
	for (size_t k = 0; k < nm->n; k++)
		if (strcmp(nm->name[k], s) == 0)
			return nm->name[k];
	if (nm->n == DEMO_MAX_PHONEMES)
		return NULL;
	snprintf(nm->name[nm->n], 8, "%s", s);
	return nm->name[nm->n++];
}

/* The random choices for one repetition, all made before any speech
 * is synthesized. */
struct rep_plan {
	char voice[40];
	int rate_wpm, pitch;
	double gain;		/* loudness, 0.7 to 1 */
	double lead;		/* silence before the first digit, s */
	double pause[10];	/* silence after each digit, s */
};

static void
plan_repetition(struct rep_plan *p, struct rng *rng)
{
	snprintf(p->voice, sizeof p->voice, "%s%s",
	    demo_voices[rng_next(rng) % NELEM(demo_voices)],
	    demo_variants[rng_next(rng) % NELEM(demo_variants)]);
	p->rate_wpm = 135 + (int)(rng_next(rng) % 56);
	p->pitch = 30 + (int)(rng_next(rng) % 41);
	p->gain = rng_range(rng, 0.7, 1.0);
	p->lead = rng_range(rng, 0.35, 0.6);
	/* Pauses longer than the gap that segmentation merges across. */
	for (int k = 0; k < 10; k++)
		p->pause[k] = rng_range(rng, 0.5, 0.85);
}

/*
 * Put one repetition of the ten digits together in r from their speech
 * (sp[k] is digit DEMO_DIGITS[k]): a lead-in silence, then each digit
 * followed by its pause, the phonemes as spans in seconds.
 */
static int
assemble_repetition(struct rep_build *r, const struct rep_plan *plan,
    const struct synth_speech *sp, double rate, struct names *nm,
    struct averr *err)
{
	size_t lead = (size_t)(plan->lead * rate);

	if (rep_silence(r, lead, err) != 0 ||
	    rep_span(r, 0, (double)lead / rate, "_", err) != 0)
		return -1;
	for (int k = 0; k < 10; k++) {
		int d = DEMO_DIGITS[k] - '0';
		size_t at = r->n, pause, end_speech = sp[k].n;

		if (rep_silence(r, sp[k].n, err) != 0)
			return -1;
		memcpy(r->x + at, sp[k].x, sp[k].n * sizeof *sp[k].x);
		for (size_t p = 0; p < sp[k].nph; p++) {
			size_t s0 = sp[k].ph[p].start;
			size_t s1 = p + 1 < sp[k].nph ? sp[k].ph[p + 1].start :
			    sp[k].n;
			const char *name = intern(nm, sp[k].ph[p].name);

			if (name == NULL)
				return averr_set(err, "more than %d kinds of "
				    "phoneme", DEMO_MAX_PHONEMES);
			if (name[0] == '_' && s0 < end_speech && p > 0)
				end_speech = s0;
			if (s1 > s0 && rep_span(r, (double)(at + s0) / rate,
			    (double)(at + s1) / rate, name, err) != 0)
				return -1;
		}
		r->word_start[d] = at + (sp[k].nph > 0 ? sp[k].ph[0].start : 0);
		r->word_end[d] = at + end_speech;
		pause = (size_t)(plan->pause[k] * rate);
		if (rep_span(r, (double)r->n / rate, (double)(r->n + pause) /
		    rate, "_", err) != 0 || rep_silence(r, pause, err) != 0)
			return -1;
	}
	return 0;
}

/* Append rows of src to dst (same columns); dst grows. */
static int
append_rows(struct matrix *dst, const struct matrix *src, struct averr *err)
{
	struct matrix m;

	if (dst->rows == 0)
		return matrix_copy(dst, src, err);
	if (matrix_init(&m, dst->rows + src->rows, src->cols, err) != 0)
		return -1;
	memcpy(m.data, dst->data, dst->rows * dst->cols * sizeof(double));
	memcpy(m.data + dst->rows * dst->cols, src->data,
	    src->rows * src->cols * sizeof(double));
	matrix_free(dst);
	*dst = m;
	return 0;
}

/* Where each digit is, in frames of the set, for labelling segments. */
struct word_frames {
	int first, last;
	char label;
};

static int
build_set(struct demo_set *s, const struct demo_opts *o,
    const struct rep_plan *plans, const struct synth_speech *speech,
    struct rng *noise, double rate, struct names *nm, struct word_frames *wf,
    int *nwf, progress_fn progress, void *ctx, double *done, double total,
    struct averr *err)
{
	double hop = rate / o->fps;
	struct audio_opts ao;
	size_t frame_at = 0;

	audio_opts_default(&ao);
	ao.fps = o->fps;
	s->reps = calloc((size_t)s->nreps, sizeof *s->reps);
	s->voices = calloc((size_t)s->nreps, sizeof *s->voices);
	if (s->reps == NULL || s->voices == NULL)
		return averr_set(err, "out of memory");
	*nwf = 0;
	for (int r = 0; r < s->nreps; r++) {
		const struct rep_plan *plan = &plans[r];
		struct rep_build rb;
		struct matrix feat, vis, en;
		size_t frames;
		int rc;

		memset(&rb, 0, sizeof rb);
		snprintf(s->voices[r], sizeof s->voices[r], "%s %d wpm pitch %d",
		    plan->voice, plan->rate_wpm, plan->pitch);
		if (assemble_repetition(&rb, plan, &speech[10 * r], rate, nm,
		    err) != 0)
			goto fail_rep;
		/* A whole number of frames, so repetitions join exactly. */
		frames = (size_t)ceil((double)rb.n / hop);
		if (rep_silence(&rb, frames * (size_t)hop - rb.n, err) != 0)
			goto fail_rep;
		/* The room: a little noise, so silence is not digital zero. */
		for (size_t i = 0; i < rb.n; i++)
			rb.x[i] = plan->gain * rb.x[i] + 0.0008 *
			    (rng_range(noise, -1, 1) +
			    rng_range(noise, -1, 1));
		s->reps[r].rate = rate;
		s->reps[r].n = rb.n;
		s->reps[r].x = rb.x;
		rb.x = NULL;
		rc = audio_features_concat(&s->reps[r], 1, &ao, &feat, NULL,
		    &en, err);
		if (rc == 0)
			rc = viseme_track(rb.spans, rb.nspans, frames, o->fps,
			    MOUTH_SCALE, &vis, err);
		if (rc == 0) {
			rc = append_rows(&s->fs.audio, &feat, err);
			if (rc == 0)
				rc = append_rows(&s->fs.visual, &vis, err);
			if (rc == 0)
				rc = append_rows(&s->fs.energy, &en, err);
			matrix_free(&vis);
		}
		matrix_free(&feat);
		matrix_free(&en);
		if (rc != 0)
			goto fail_rep;
		for (int d = 0; d < 10; d++) {
			int k = DEMO_DIGITS[d] - '0';

			/* Segments are found on the features' first columns,
			 * which belong to the frame ao.context before. */
			wf[*nwf].first = (int)(frame_at +
			    (size_t)floor((double)rb.word_start[k] / hop)) +
			    ao.context;
			wf[*nwf].last = (int)(frame_at +
			    (size_t)floor((double)rb.word_end[k] / hop)) +
			    ao.context;
			wf[*nwf].label = DEMO_DIGITS[d];
			(*nwf)++;
		}
		frame_at += frames;
		free(rb.spans);
		*done += 1;
		if (progress != NULL && progress(ctx, *done, total, "corpus"))
			return averr_set(err, "cancelled");
		continue;
fail_rep:
		free(rb.x);
		free(rb.spans);
		return -1;
	}
	return 0;
}

/* Label each segment with the digit whose speech overlaps it most. */
static void
label_segments(struct featureset *fs, const struct word_frames *wf, int nwf)
{
	for (int k = 0; k < fs->nsegs; k++) {
		int best = -1, best_overlap = 0;

		for (int w = 0; w < nwf; w++) {
			int a = wf[w].first > fs->segs[k].first ? wf[w].first :
			    fs->segs[k].first;
			int b = wf[w].last < fs->segs[k].last ? wf[w].last :
			    fs->segs[k].last;

			if (b - a + 1 > best_overlap) {
				best_overlap = b - a + 1;
				best = w;
			}
		}
		fs->segs[k].label[0] = best >= 0 ? wf[best].label : '?';
		fs->segs[k].label[1] = '\0';
	}
}

int
demo_build(struct demo_corpus *c, const struct demo_opts *o,
    const char *prefix, progress_fn progress, void *ctx, struct averr *err)
{
	struct word_frames *wf[DEMO_SETS] = { NULL, NULL, NULL };
	int nwf[DEMO_SETS] = { 0, 0, 0 };
	struct names *nm = NULL;
	struct rep_plan *plans = NULL;
	struct synth_request *req = NULL;
	struct synth_speech *speech = NULL;
	double rate, done = 0, total = 0, silence[2];
	struct audio_opts ao;
	struct rng rng, noise;
	char name[256], prov[512];
	int rc = -1, nreps = 0;

	memset(c, 0, sizeof *c);
	face_init(&c->face);
	for (int k = 0; k < DEMO_SETS; k++) {
		featureset_init(&c->set[k].fs);
		if (o->reps[k] < 1 || o->reps[k] > 100)
			return averr_set(err, "%d repetitions in a set; 1 to "
			    "100 expected", o->reps[k]);
		c->set[k].nreps = o->reps[k];
		nreps += o->reps[k];
	}
	total = nreps;
	/* One stream for the choices, another for the background noise. */
	rng_seed(&rng, o->seed, 0);
	rng_seed(&noise, o->seed, 1);
	/* Every random choice first, then all the speech in one batch. */
	nm = calloc(1, sizeof *nm);
	plans = calloc((size_t)nreps, sizeof *plans);
	req = calloc((size_t)nreps * 10, sizeof *req);
	speech = calloc((size_t)nreps * 10, sizeof *speech);
	if (nm == NULL || plans == NULL || req == NULL || speech == NULL) {
		averr_set(err, "out of memory");
		goto out;
	}
	for (int r = 0; r < nreps; r++) {
		plan_repetition(&plans[r], &rng);
		for (int k = 0; k < 10; k++) {
			struct synth_request *q = &req[10 * r + k];

			q->voice.name = plans[r].voice;
			q->voice.rate_wpm = plans[r].rate_wpm;
			q->voice.pitch = plans[r].pitch;
			q->text = digit_words[DEMO_DIGITS[k] - '0'];
		}
	}
	if (synth_batch(req, (size_t)nreps * 10, speech, err) != 0)
		goto out;
	rate = speech[0].rate;
	if (!(o->fps > 0) || fmod(rate, o->fps) != 0) {
		averr_set(err, "the demo needs a frame rate that divides the "
		    "synthesizer's %g Hz", rate);
		goto out;
	}
	for (int k = 0, first = 0; k < DEMO_SETS; k++) {
		struct featureset *fs = &c->set[k].fs;

		wf[k] = calloc((size_t)o->reps[k] * 10, sizeof *wf[k]);
		if (wf[k] == NULL) {
			averr_set(err, "out of memory");
			goto out;
		}
		if (build_set(&c->set[k], o, &plans[first],
		    &speech[10 * first], &noise, rate, nm, wf[k], &nwf[k],
		    progress, ctx, &done, total, err) != 0)
			goto out;
		first += o->reps[k];
		snprintf(name, sizeof name, "%s/%s", prefix,
		    demo_set_suffix[k]);
		snprintf(prov, sizeof prov, "avanim demo corpus, seed %llu: "
		    "%d repetitions of the digits %s spoken by eSpeak NG; "
		    "visual track from its phonemes through the viseme table "
		    "of avanim-demo(1), in pixels of the face %s",
		    (unsigned long long)o->seed, o->reps[k], DEMO_DIGITS,
		    DEMO_FACE_NAME);
		fs->name = strdup(name);
		fs->source = strdup("avanim demo");
		fs->provenance = strdup(prov);
		fs->fps = o->fps;
		audio_opts_default(&ao);
		ao.fps = o->fps;
		audio_frontend(&ao, &fs->fe);
		if (fs->name == NULL || fs->source == NULL ||
		    fs->provenance == NULL) {
			averr_set(err, "out of memory");
			goto out;
		}
	}
	/* One silence model for the corpus, estimated on the training set
	 * as import wav does it. */
	if (audio_silence_estimate(&c->set[DEMO_TRAIN].fs.audio, silence,
	    err) != 0)
		goto out;
	for (int k = 0; k < DEMO_SETS; k++) {
		struct featureset *fs = &c->set[k].fs;
		char sha[65];
		size_t n = matrix_blob_size(&fs->audio);
		unsigned char *blob = malloc(n);

		fs->has_silence = 1;
		fs->silence[0] = silence[0];
		fs->silence[1] = silence[1];
		if (blob == NULL) {
			averr_set(err, "out of memory");
			goto out;
		}
		matrix_to_blob(&fs->audio, blob);
		sha256_hex(blob, n, sha);
		free(blob);
		memcpy(fs->sha256, sha, sizeof sha);
		if (featureset_validate(fs, fs->name, err) != 0 ||
		    featureset_segment_default(fs, err) != 0)
			goto out;
		label_segments(fs, wf[k], nwf[k]);
	}
	/* The face. */
	if (mouth_draw(&c->face.image, err) != 0 ||
	    mouth_mesh(&c->face.mesh, err) != 0)
		goto out;
	c->face.name = strdup(DEMO_FACE_NAME);
	c->face.rig = strdup("ece417");
	c->face.source = strdup("avanim demo (drawn)");
	c->face.mesh_source = strdup("avanim demo (fitted)");
	if (c->face.name == NULL || c->face.rig == NULL ||
	    c->face.source == NULL || c->face.mesh_source == NULL) {
		averr_set(err, "out of memory");
		goto out;
	}
	sha256_hex(c->face.image.px, (size_t)c->face.image.width *
	    (size_t)c->face.image.height, c->face.sha256);
	sha256_hex(c->face.mesh.xy, 66 * sizeof(double), c->face.mesh_sha256);
	rc = 0;
out:
	for (int k = 0; k < DEMO_SETS; k++)
		free(wf[k]);
	for (int k = 0; speech != NULL && k < nreps * 10; k++)
		synth_speech_free(&speech[k]);
	free(speech);
	free(req);
	free(plans);
	free(nm);
	if (rc != 0)
		demo_free(c);
	return rc;
}

void
demo_free(struct demo_corpus *c)
{
	for (int k = 0; k < DEMO_SETS; k++) {
		struct demo_set *s = &c->set[k];

		featureset_free(&s->fs);
		for (int r = 0; s->reps != NULL && r < s->nreps; r++)
			audio_signal_free(&s->reps[r]);
		free(s->reps);
		free(s->voices);
		s->reps = NULL;
		s->voices = NULL;
		s->nreps = 0;
	}
	face_free(&c->face);
}

int
demo_set_signal(const struct demo_set *s, struct audio_signal *out,
    struct averr *err)
{
	size_t n = 0, at = 0;

	memset(out, 0, sizeof *out);
	for (int r = 0; r < s->nreps; r++)
		n += s->reps[r].n;
	out->x = malloc((n ? n : 1) * sizeof *out->x);
	if (out->x == NULL)
		return averr_set(err, "out of memory for %zu samples", n);
	for (int r = 0; r < s->nreps; r++) {
		memcpy(out->x + at, s->reps[r].x, s->reps[r].n * sizeof *out->x);
		at += s->reps[r].n;
	}
	out->n = n;
	out->rate = s->nreps > 0 ? s->reps[0].rate : 0;
	return 0;
}

int
demo_digest(const struct demo_corpus *c, char out[65], struct averr *err)
{
	size_t size = 0, at = 0;
	unsigned char *buf;

	for (int k = 0; k < DEMO_SETS; k++) {
		const struct featureset *fs = &c->set[k].fs;

		size += matrix_blob_size(&fs->audio) +
		    matrix_blob_size(&fs->visual) + 2 * sizeof(double) +
		    (size_t)fs->nsegs * sizeof(struct segment);
	}
	size += (size_t)c->face.image.width * (size_t)c->face.image.height +
	    (size_t)c->face.mesh.nverts * 2 * sizeof(double);
	buf = malloc(size ? size : 1);
	if (buf == NULL)
		return averr_set(err, "out of memory");
	for (int k = 0; k < DEMO_SETS; k++) {
		const struct featureset *fs = &c->set[k].fs;

		matrix_to_blob(&fs->audio, buf + at);
		at += matrix_blob_size(&fs->audio);
		matrix_to_blob(&fs->visual, buf + at);
		at += matrix_blob_size(&fs->visual);
		memcpy(buf + at, fs->silence, 2 * sizeof(double));
		at += 2 * sizeof(double);
		for (int s = 0; s < fs->nsegs; s++) {
			struct segment seg;

			/* Copy field by field so padding is zero. */
			memset(&seg, 0, sizeof seg);
			seg.first = fs->segs[s].first;
			seg.last = fs->segs[s].last;
			memcpy(seg.label, fs->segs[s].label, sizeof seg.label);
			memcpy(buf + at, &seg, sizeof seg);
			at += sizeof seg;
		}
	}
	memcpy(buf + at, c->face.image.px, (size_t)c->face.image.width *
	    (size_t)c->face.image.height);
	at += (size_t)c->face.image.width * (size_t)c->face.image.height;
	memcpy(buf + at, c->face.mesh.xy, (size_t)c->face.mesh.nverts * 2 *
	    sizeof(double));
	at += (size_t)c->face.mesh.nverts * 2 * sizeof(double);
	sha256_hex(buf, at, out);
	free(buf);
	return 0;
}
