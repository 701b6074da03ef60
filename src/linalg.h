/* linalg.h: BLAS and LAPACKE, loaded when a command first needs them. */
#ifndef AVANIM_LINALG_H
#define AVANIM_LINALG_H

#include "error.h"

/*
 * Load BLAS and LAPACKE (once per process; later calls return at once).
 * Code that calls cblas_* or LAPACKE_* calls this first and fails with
 * its message; the functions of <cblas.h> and <lapacke.h> that avanim
 * uses are defined in linalg.c and forward to the loaded libraries (a
 * new one needs its line there). OpenBLAS starts with one thread, so no
 * thread is ever started by a command that does no linear algebra or
 * only small products; a product of at least LINALG_THREAD_FLOPS uses
 * every processor. Safe from any thread.
 */
int linalg_load(struct averr *err);

/* Floating-point operations from which a product gains from more than
 * one thread (bench/bench-blas.c, in make bench). */
#define LINALG_THREAD_FLOPS 1e9

#endif
