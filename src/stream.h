/* stream.h: the front end frame by frame, as samples come. */
#ifndef AVANIM_STREAM_H
#define AVANIM_STREAM_H

#include <stddef.h>

#include "audio.h"
#include "error.h"

/*
 * A streaming front end: samples go in as they come (stream_fe_push),
 * feature rows come out as soon as every sample they rest on has come
 * (stream_fe_next). The rows are those audio_features gives on the
 * whole signal under the same options, frame for frame: the same
 * resampling (libsoxr's, fed in pieces), window, cepstra and context,
 * clamped at the signal's start and, once the stream ends, at its end.
 * Only cmn must be none or causal: a mean of the whole recording is not
 * known until it ends.
 *
 * A row t rests on the samples of frames t .. t + context (each window
 * reaches half a hop past its frame) and, through the resampler, on a
 * few samples more. What it holds: the samples that later frames still
 * need, 2 context + 1 cepstra and the rows not yet taken.
 */
struct stream_fe {
	struct audio_opts o;
	double in_rate;		/* Hz of the samples pushed */
	double rate;		/* Hz of the analysis */
	void *rs;		/* the resampler (soxr_t), NULL at one rate */
	struct audio_analysis a;
	struct audio_cmn cmn;
	double *x;		/* analysis samples x_first .. x_first+x_n-1 */
	size_t x_first, x_n, x_cap;
	double *tmp;		/* the resampler's output */
	size_t tmp_cap;
	size_t in_n;		/* samples pushed */
	size_t frames;		/* frames analysed */
	size_t rows;		/* rows made */
	int ended;
	size_t total;		/* frames of the whole stream, once ended */
	size_t sig_n;		/* analysis samples of the whole stream */
	size_t ring_n;		/* 2 context + 1 */
	double *ring;		/* normalised cepstra of the last frames */
	double *ring_e;		/* their energies, dBFS */
	double *out;		/* rows made, not yet taken: (dims + 1) each */
	size_t out_first, out_n, out_cap;
	size_t dims;
};

/* Start a stream of samples at in_rate Hz under o (cmn none or causal);
 * s is the caller's, freed with stream_fe_free. */
int stream_fe_init(struct stream_fe *s, const struct audio_opts *o,
    double in_rate, struct averr *err);

/* Free what s holds. */
void stream_fe_free(struct stream_fe *s);

/* The next n mono samples (full scale [-1, 1]). */
int stream_fe_push(struct stream_fe *s, const double *x, size_t n,
    struct averr *err);

/* The stream ends: the frames still waiting for later samples are made
 * with silence after the end, as the offline front end makes them. */
int stream_fe_end(struct stream_fe *s, struct averr *err);

/* The time (s from the stream's start, at the analysis rate) of the end
 * of frame t's window: row t rests on the samples up to that of frame
 * t + context (stream_fe_ahead), and, through the resampler, on more. */
double stream_fe_frame_end_s(const struct stream_fe *s, size_t t);

/* A resampler from in_rate to rate Hz into *made (a soxr_t, libsoxr
 * loaded): double samples, one thread, soxr's quality recipe (SOXR_VHQ,
 * SOXR_LQ | SOXR_MINIMUM_PHASE, ...), in its smallest DFTs when
 * small_dfts (samples out every few ms, not in blocks of a hundred).
 * -1 saying why. */
int resampler_new(double in_rate, double rate, unsigned long recipe,
    int small_dfts, void **made, struct averr *err);

/* How a resampler is made: from in_rate to rate Hz into *rs (a soxr_t,
 * libsoxr loaded), or -1 saying why. */
typedef int (*resampler_make_fn)(double in_rate, double rate, void **rs,
    struct averr *err);

/*
 * How long a resampler that make makes keeps the sound when it comes in
 * pieces of piece input samples: the median over a throwaway one fed
 * silence of the seconds from the time an output sample's own sound
 * came to the piece that let it out (its filter's reach and its
 * blocks), into *median_s.
 */
int resampler_piece_wait(resampler_make_fn make, double in_rate, double rate,
    size_t piece, double *median_s, struct averr *err);

/* resampler_piece_wait for the stream's resampler; *median_s is 0 at one
 * rate. */
int stream_fe_resample_wait(const struct stream_fe *s, size_t piece,
    double *median_s, struct averr *err);

/* The next row, when one is ready: its dims values into row, its
 * frame's energy in dBFS into *energy (may be NULL), its index into *t
 * (may be NULL); 1, or 0 when no row is ready. */
int stream_fe_next(struct stream_fe *s, double *row, double *energy,
    size_t *t);

/* Frames a row waits for after its own: the context. */
int stream_fe_ahead(const struct stream_fe *s);

#endif
