/* libload.h: the rarely used libraries, loaded when a command needs them.
 *
 * libmatio (and with it HDF5 and its network stack), libsndfile (and its
 * codecs), libespeak-ng (and its audio output stack), FFTW and libsoxr
 * make up most of the shared objects and relocations avanim would
 * otherwise have at every start. Their
 * functions that avanim calls are defined in src/load-*.c with the
 * libraries' own prototypes and forward to the library, loaded by the
 * call below; a function not yet used needs its line there.
 */
#ifndef AVANIM_LIBLOAD_H
#define AVANIM_LIBLOAD_H

#include "error.h"

/* Load the library (once per process); -1 with err naming it and the
 * loader's reason. Call before any of its functions. */
int libload_matio(struct averr *err);
int libload_sndfile(struct averr *err);
int libload_espeak(struct averr *err);
/* FFTW and libsoxr (with its OpenMP runtime): sound analysis and
 * resampling, which listing, training or rendering never need. */
int libload_fftw(struct averr *err);
int libload_soxr(struct averr *err);
/* PocketSphinx and sphinxbase (the phonetic track). */
int libload_pocketsphinx(struct averr *err);
/* libasound, ALSA capture (live); without it the message names the
 * Debian package to install. */
int libload_alsa(struct averr *err);

#endif
