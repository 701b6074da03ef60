/* utterance.c: utterances as units of a set: frame spans and labels. */
#include "config.h"

#include "utterance.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "text.h"

int
utterance_speech_mask(const struct featureset *fs, unsigned char **mask,
    struct averr *err)
{
	*mask = malloc(fs->audio.rows > 0 ? fs->audio.rows : 1);
	if (*mask == NULL)
		return averr_set(err, "out of memory");
	for (size_t t = 0; t < fs->audio.rows; t++)
		(*mask)[t] = (unsigned char)featureset_is_speech(fs, t);
	return 0;
}

int
utterance_find(const struct featureset *fs, int gap, int min,
    struct segment **out, int *nout, struct averr *err)
{
	unsigned char *mask;
	int rc;

	*out = NULL;
	*nout = 0;
	if (utterance_speech_mask(fs, &mask, err) != 0)
		return -1;
	rc = segment_find(mask, fs->audio.rows, gap, min, out, nout, err);
	free(mask);
	return rc;
}

void
utterance_span(const struct segment *segs, int nsegs, int k, size_t nframes,
    size_t *begin, size_t *end)
{
	*begin = (size_t)segs[k].first;
	*end = k + 1 < nsegs ? (size_t)segs[k + 1].first : nframes;
	if (*end > nframes)
		*end = nframes;
	if (*begin > *end)
		*begin = *end;
}

int
utterance_frame_reps(const struct featureset *fs, int rep_len, int *rep)
{
	size_t nf = fs->audio.rows;

	for (size_t t = 0; t < nf; t++)
		rep[t] = 0;
	for (int k = 0; k < fs->nsegs; k++) {
		size_t b, e;

		utterance_span(fs->segs, fs->nsegs, k, nf, &b, &e);
		for (size_t t = b; t < e && t < nf; t++)
			rep[t] = k / rep_len;
	}
	return fs->nsegs > 0 ? (fs->nsegs - 1) / rep_len + 1 : 1;
}

void
utterance_label(const struct segment *segs, int k, char out[SEGMENT_LABEL_MAX])
{
	if (segs[k].label[0] != '\0')
		snprintf(out, SEGMENT_LABEL_MAX, "%s", segs[k].label);
	else
		snprintf(out, SEGMENT_LABEL_MAX, "#%d",
		    k % UTTERANCE_REPETITION);
}

/* Copy one label of len bytes into out, refusing what cannot be one.
 * Returns 0, or -1 with the reason in why. */
static int
take_label(const char *s, size_t len, char out[SEGMENT_LABEL_MAX],
    const char **why)
{
	if (len == 0) {
		*why = "empty label";
		return -1;
	}
	if (len >= SEGMENT_LABEL_MAX) {
		*why = "label longer than 31 bytes";
		return -1;
	}
	/* a label is printed in tables and JSON: UTF-8 text, no control
	 * character (C1's either) */
	for (size_t i = 0, n; i < len; i += n) {
		uint32_t cp;

		n = utf8_decode((const unsigned char *)s + i, len - i, &cp);
		if (n == 0) {
			*why = "not valid UTF-8";
			return -1;
		}
		if (text_is_control(cp)) {
			*why = "control character in a label";
			return -1;
		}
	}
	memcpy(out, s, len);
	out[len] = '\0';
	return 0;
}

int
utterance_label_cycle(struct segment *segs, int nsegs, const char *spec,
    struct averr *err)
{
	char labels[UTTERANCE_CYCLE_MAX][SEGMENT_LABEL_MAX];
	const char *why, *p = spec;
	int n = 0, comma = strchr(spec, ',') != NULL;

	if (spec[0] == '\0')
		return averr_set(err, "--labels: empty label string");
	/* every count divides 0: labels given to nothing are a mistake */
	if (nsegs == 0)
		return averr_set(err, "--labels: the set has no utterances to "
		    "label");
	for (;;) {
		size_t len = 1;

		if (comma)
			len = strcspn(p, ",");
		else	/* one UTF-8 character */
			while (((unsigned char)p[len] & 0xc0) == 0x80)
				len++;
		if (n == UTTERANCE_CYCLE_MAX)
			return averr_set(err, "--labels: more than %d labels",
			    UTTERANCE_CYCLE_MAX);
		if (take_label(p, len, labels[n], &why) != 0)
			return averr_set(err, "--labels: label %d: %s", n + 1,
			    why);
		n++;
		p += len;
		if (*p == '\0')
			break;
		if (comma)
			p++;
	}
	/* A string that does not fit the utterances a whole number of
	 * times is most likely a mistake: cycling it would shift every
	 * repetition after the first. */
	if (nsegs % n != 0)
		return averr_set(err, "--labels: %d label%s do not fit the %d "
		    "utterances a whole number of times (give a number of "
		    "labels that divides %d, or --labels-file)", n,
		    n == 1 ? "" : "s", nsegs, nsegs);
	for (int k = 0; k < nsegs; k++)
		memcpy(segs[k].label, labels[k % n], SEGMENT_LABEL_MAX);
	return 0;
}

int
utterance_label_text(struct segment *segs, int nsegs, const char *text,
    size_t size, const char *name, struct averr *err)
{
	const char *p = text, *endp = text + size, *why;
	int n = 0, line = 0, blank_from = 0;

	/* an editor's UTF-8 byte order mark is no part of the first label */
	p += text_bom_len(p, size);

	/* Count the lines up to the last one that is not blank. */
	while (p < endp) {
		const char *nl = memchr(p, '\n', (size_t)(endp - p));
		const char *e = nl != NULL ? nl : endp;
		const char *s = p;
		char label[SEGMENT_LABEL_MAX];

		line++;
		while (s < e && (*s == ' ' || *s == '\t'))
			s++;
		while (e > s && (e[-1] == ' ' || e[-1] == '\t' ||
		    e[-1] == '\r'))
			e--;
		if (s == e) {
			if (blank_from == 0)
				blank_from = line;
		} else {
			if (blank_from != 0)
				return averr_set(err, "%s: line %d: empty "
				    "label", name, blank_from);
			if (take_label(s, (size_t)(e - s), label, &why) != 0)
				return averr_set(err, "%s: line %d: %s", name,
				    line, why);
			if (n < nsegs)
				memcpy(segs[n].label, label, sizeof label);
			n++;
		}
		p = nl != NULL ? nl + 1 : endp;
	}
	if (n != nsegs)
		return averr_set(err, "%s: %d label%s, but the set has %d "
		    "utterance%s", name, n, n == 1 ? "" : "s", nsegs,
		    nsegs == 1 ? "" : "s");
	return 0;
}

int
utterance_subset(const struct featureset *parent, const int *lo,
    const int *hi, int nranges, struct featureset *out, struct averr *err)
{
	const struct matrix *a = &parent->audio, *v = &parent->visual;
	size_t frames = 0, at = 0, begin, end, dummy;
	int nsegs = 0, k = 0;

	featureset_init(out);
	for (int r = 0; r < nranges; r++) {
		if (lo[r] < 0 || hi[r] < lo[r] || hi[r] >= parent->nsegs)
			return averr_set(err, "utterances %d-%d: not in %s",
			    lo[r], hi[r], parent->name);
		utterance_span(parent->segs, parent->nsegs, lo[r], a->rows,
		    &begin, &dummy);
		utterance_span(parent->segs, parent->nsegs, hi[r], a->rows,
		    &dummy, &end);
		frames += end - begin;
		nsegs += hi[r] - lo[r] + 1;
	}
	if (matrix_init(&out->audio, frames, a->cols, err) != 0 ||
	    (v->rows > 0 && matrix_init(&out->visual, frames, v->cols,
	    err) != 0) || (parent->energy.rows > 0 &&
	    matrix_init(&out->energy, frames, 1, err) != 0)) {
		featureset_free(out);
		return -1;
	}
	if ((out->segs = calloc((size_t)nsegs, sizeof *out->segs)) == NULL)
		goto oom;
	for (int r = 0; r < nranges; r++) {
		utterance_span(parent->segs, parent->nsegs, lo[r], a->rows,
		    &begin, &dummy);
		utterance_span(parent->segs, parent->nsegs, hi[r], a->rows,
		    &dummy, &end);
		memcpy(out->audio.data + at * a->cols, a->data + begin * a->cols,
		    (end - begin) * a->cols * sizeof *a->data);
		if (v->rows > 0)
			memcpy(out->visual.data + at * v->cols,
			    v->data + begin * v->cols,
			    (end - begin) * v->cols * sizeof *v->data);
		if (parent->energy.rows > 0)
			memcpy(out->energy.data + at, parent->energy.data +
			    begin, (end - begin) * sizeof *v->data);
		/* One stretch of the parent's sound is this set's sound. */
		if (r == 0 && nranges == 1 && parent->sound_set != 0) {
			out->sound_set = parent->sound_set;
			out->sound_frame = parent->sound_frame +
			    (int64_t)begin;
		}
		for (int u = lo[r]; u <= hi[r]; u++, k++) {
			out->segs[k] = parent->segs[u];
			out->segs[k].first += (int)at - (int)begin;
			out->segs[k].last += (int)at - (int)begin;
		}
		at += end - begin;
	}
	out->nsegs = nsegs;
	out->fps = parent->fps;
	out->has_silence = parent->has_silence;
	memcpy(out->silence, parent->silence, sizeof out->silence);
	memcpy(out->sha256, parent->sha256, sizeof out->sha256);
	out->fe = parent->fe;
	if (parent->source != NULL &&
	    (out->source = strdup(parent->source)) == NULL)
		goto oom;
	return 0;
oom:
	featureset_free(out);
	return averr_set(err, "out of memory");
}
