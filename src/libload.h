/* libload.h: the rarely used libraries, loaded when a command needs them.
 *
 * libmatio (and with it HDF5 and its network stack), libsndfile (and its
 * codecs) and libespeak-ng (and its audio output stack) make up most of
 * the shared objects avanim would otherwise load at every start. Their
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
/* PocketSphinx and sphinxbase (the phonetic track). */
int libload_pocketsphinx(struct averr *err);

#endif
