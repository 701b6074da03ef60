/* rng.h: a small seeded pseudo-random generator of our own. */
#ifndef AVANIM_RNG_H
#define AVANIM_RNG_H

#include <stdint.h>

/*
 * xoshiro256** seeded through splitmix64: the same seed gives the same
 * sequence on every machine. Not for cryptography.
 */
struct rng {
	uint64_t s[4];
};

/* Seed the generator; stream picks one of many independent sequences
 * for the same seed (e.g. one per network). */
void rng_seed(struct rng *r, uint64_t seed, uint64_t stream);

/* The next 64 random bits. */
uint64_t rng_next(struct rng *r);

/* A double uniform in [0, 1), 53 random bits. */
double rng_uniform(struct rng *r);

/* A double uniform in [lo, hi). */
double rng_range(struct rng *r, double lo, double hi);

/* A standard normal double (mean 0, standard deviation 1). */
double rng_normal(struct rng *r);

#endif
