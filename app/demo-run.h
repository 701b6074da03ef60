/* demo-run.h: the whole pipeline on the built-in demo corpus: the
 * whole of avanim demo. */
#ifndef AVANIM_APP_DEMO_RUN_H
#define AVANIM_APP_DEMO_RUN_H

#include <stdint.h>

#include "error.h"

/*
 * Build the demo corpus with seed, write its files into dir, store it
 * in the store at db_path (made when missing), train, evaluate per
 * digit and render, each stage reported on stdout as it ends (a
 * progress bar on stderr). *elapsed_s gets the time it took.
 */
int app_demo(const char *db_path, const char *dir, uint64_t seed,
    double *elapsed_s, struct averr *err);

#endif
