/* sync.h: how well a mouth track fits its sound: coherence of the mouth
 * opening with the sound's envelope, their lag, and a null model. */
#ifndef AVANIM_SYNC_H
#define AVANIM_SYNC_H

#include <stddef.h>

#include "error.h"
#include "featureset.h"

/* The fewest segments an interval is given for: a coherence of one
 * segment is 1 whatever the signals, and of a few hardly less, so
 * leaving one of a few out says nothing of the spread. */
#define SYNC_DIFF_MIN_SEGMENTS 6

/* The settings of a measurement; sync_opts_default fills them. */
struct sync_opts {
	double fps;		/* frames a second of both signals */
	double segment_s;	/* Welch segment, seconds (2) */
	double band_lo_hz;	/* the band coherence is averaged over (2) */
	double band_hi_hz;	/* (7) */
	double max_lag_ms;	/* the lag is searched within +- this (500) */
	double min_shift_s;	/* the null's circular shifts are at least
				 * this far from the true alignment (1) */
	int shifts;		/* circular shifts in the null (200) */
	int pairings;		/* at most this many other-utterance
				 * pairings per utterance (40) */
};

/* The defaults above at fps frames a second. */
void sync_opts_default(struct sync_opts *o, double fps);

/* The fewest frames a measurement under o takes: one Welch segment,
 * and room for the null's least shift either way. Fewer are refused
 * (sync_measure's "too few"). */
size_t sync_min_frames(const struct sync_opts *o);

/* A stretch of frames [start, start + len). */
struct sync_span {
	size_t start, len;
};

/*
 * One score. coherence is the magnitude-squared coherence of mouth and
 * sound averaged over the band (0 .. 1; 0 when either does not move).
 * lag_ms is where their cross-correlation peaks within +- max_lag_ms,
 * in ms: positive when the mouth leads the sound (the sound at t + lag
 * matches the mouth at t); peak_corr is the correlation there. lag_ms
 * is NaN when either does not move (peak_corr NaN too) and when the
 * largest correlation lies at the edge of the search, so that no peak
 * lies within it (peak_corr is that edge's correlation). The null
 * is the coherence of the same mouth with the sound circularly shifted
 * and with other utterances' sound: its mean and standard deviation,
 * z = (coherence - mean) / sd (0 when sd is 0 and the two are equal),
 * percentile (0 .. 100, ties counted half) and the one-sided p-value
 * (1 + null at or above) / (1 + nnull).
 */
struct sync_score {
	size_t frames;		/* frames measured (overall: in any window) */
	double coherence;
	double lo, hi;		/* overall: the coherence's 95 % interval by
				 * the jackknife over the segments (on
				 * Fisher's atanh scale); NaN per utterance
				 * and under SYNC_DIFF_MIN_SEGMENTS */
	double lag_ms;
	double peak_corr;
	size_t nnull;
	double null_mean, null_sd;
	double z, percentile, p;
};

/* Whether s is no better than chance: under the 95th percentile of its
 * null. */
int sync_score_at_null(const struct sync_score *s);

/* Whether a is the better pick of the two for a take: a score in time
 * with the sound (not at its null) over one that is not; then the higher
 * coherence; then the higher z. */
int sync_score_better(const struct sync_score *a, const struct sync_score *b);

/* The whole measurement: overall and one score per utterance. */
struct sync_result {
	struct sync_score overall;
	struct sync_score *utt;	/* nutt scores, malloc'd */
	size_t nutt;
};

void sync_result_free(struct sync_result *r);

/*
 * Measure mouth against sound (n frames each, at o->fps) on the
 * utterances spans (nspans; none: the whole track is one). Each
 * utterance is measured on a window of it widened to at least two
 * segments around its middle (so that the coherence averages at least
 * three half-overlapping segments); the overall figures on the union of
 * those windows. *r is filled (free with sync_result_free). Refuses a
 * track too short for a segment and a null.
 */
int sync_measure(const double *mouth, const double *sound, size_t n,
    const struct sync_span *spans, size_t nspans, const struct sync_opts *o,
    struct sync_result *r, struct averr *err);

/*
 * Two tracks told apart on one sound: diff is the overall coherence of
 * mouth a minus that of mouth b (each as sync_measure gives it), se its
 * standard error by the jackknife over the 2 s segments the coherence
 * pools (each left out in turn, as Thomson and Chave give coherence its
 * error) and lo .. hi the 95 % interval diff -+ t se, t Student's with
 * units - 1 degrees of freedom. units is the number of segments; with
 * fewer than SYNC_DIFF_MIN_SEGMENTS, se, lo and hi are NaN.
 */

struct sync_diff {
	double diff, se, lo, hi;
	size_t units;
};

/* Tell a from b (n frames each, against sound, on spans as
 * sync_measure) into *d. */
int sync_diff(const double *a, const double *b, const double *sound,
    size_t n, const struct sync_span *spans, size_t nspans,
    const struct sync_opts *o, struct sync_diff *d, struct averr *err);

/* Whether d tells its tracks apart: its interval excludes 0. */
int sync_diff_apart(const struct sync_diff *d);

/* The sound delayed by shift frames (negative: advanced), linearly
 * interpolated, the edges held: out[t] = sound[t - shift]. */
void sync_shift(const double *sound, size_t n, double shift, double *out);

/*
 * The amplitude envelope of fs's sound at its frame rate into out
 * (fs->audio.rows values): when the set has the frames' energy (dBFS),
 * the RMS amplitude of each frame's windowed samples, held at or above
 * 60 dB under its loudest frame so that digital silence does not
 * dominate; otherwise the frame's own first cepstral coefficient (log
 * energy), column fe.own.
 * *what names the source ("energy", "c0").
 */
int sync_envelope(const struct featureset *fs, double *out,
    const char **what, struct averr *err);

/*
 * The area of the mouth opening for each frame of track (frames x 3,
 * w, h1, h2 in pixels of the data's face) into out (track->rows values,
 * square pixels): the track moves the demo's drawn mouth (its mesh, the
 * course's rig at the drawn mouth's scale), and the area is that of the
 * polygon of its inner-lip contour, 0 where the lips close or cross.
 */
int sync_inner_area(const struct matrix *track, double *out,
    struct averr *err);

#endif
