/* bench-blas.c: whether OpenBLAS gains from more than one thread on the
 * products avanim makes: each shape's best time of 5 with one thread and
 * with every processor, and the ratio. The threshold in src/linalg.h
 * (LINALG_THREAD_FLOPS) comes from these figures.
 *
 *   bench-blas
 */
#include "config.h"

#include <cblas.h>
#include <dlfcn.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>
#include <unistd.h>

static double
now(void)
{
	struct timespec ts;

	clock_gettime(CLOCK_MONOTONIC, &ts);
	return (double)ts.tv_sec + (double)ts.tv_nsec * 1e-9;
}

/* m x n outputs over k: kind 0 A B' (forward), 1 A' B (gradient),
 * 2 syrk (LM). */
static const struct shape {
	int m, n, k, kind;
	const char *what;
} shapes[] = {
	{ 3000, 20, 60, 0, "forward, course size" },
	{ 30000, 20, 60, 0, "forward, 10x the frames" },
	{ 100000, 20, 60, 0, "forward, 33x" },
	{ 20, 60, 3000, 1, "gradient, course size" },
	{ 20, 60, 30000, 1, "gradient, 10x" },
	{ 456, 456, 1241, 2, "LM J J', 456 x 1241" },
	{ 1241, 1241, 3000, 2, "LM J'J, 3000 x 1241" },
	{ 1000, 1000, 1000, 0, "square 1000" },
	/* the default recipe's first layer (228 inputs, 20 units, blocks of
	 * 640 frames): one network, and a committee of 7 stacked, as one
	 * product would take them were their inputs the same */
	{ 640, 20, 228, 0, "1st layer fwd, 1 net" },
	{ 640, 140, 228, 0, "1st layer fwd, 7 stacked" },
	{ 20, 228, 640, 1, "1st layer grad, 1 net" },
	{ 140, 228, 640, 1, "1st layer grad, 7 stacked" },
};

static void
product(const struct shape *s, const double *a, const double *b, double *c)
{
	if (s->kind == 2)
		cblas_dsyrk(CblasRowMajor, CblasUpper, CblasNoTrans, s->m, s->k,
		    1.0, a, s->k, 0.0, c, s->m);
	else if (s->kind == 1)
		cblas_dgemm(CblasRowMajor, CblasTrans, CblasNoTrans, s->m, s->n,
		    s->k, 1.0, a, s->m, b, s->n, 0.0, c, s->n);
	else
		cblas_dgemm(CblasRowMajor, CblasNoTrans, CblasTrans, s->m, s->n,
		    s->k, 1.0, a, s->k, b, s->k, 0.0, c, s->n);
}

int
main(void)
{
	void (*set_threads)(int) = NULL;
	void *sym = dlsym(RTLD_DEFAULT, "openblas_set_num_threads");
	long cpus = sysconf(_SC_NPROCESSORS_ONLN);
	size_t big = (size_t)8e6;
	double *a = calloc(big, sizeof *a), *b = calloc(big, sizeof *b);
	double *c = calloc(big, sizeof *c);

	if (sym == NULL || cpus < 2 || a == NULL || b == NULL || c == NULL) {
		printf("skipped: not OpenBLAS, or one processor\n");
		return 0;
	}
	memcpy(&set_threads, &sym, sizeof set_threads);
	for (size_t i = 0; i < big; i++) {
		a[i] = 1e-3 * (double)(i % 89);
		b[i] = 1e-3 * (double)(i % 97);
	}
	printf("  %-28s %10s %9s %9s %7s\n", "product", "flops", "1 thr ms",
	    "all ms", "gain");
	for (size_t s = 0; s < sizeof shapes / sizeof *shapes; s++) {
		const struct shape *sh = &shapes[s];
		double best[2] = { 1e9, 1e9 };
		double flops = (sh->kind == 2 ? 1.0 : 2.0) * sh->m * sh->n *
		    sh->k;

		for (int t = 0; t < 2; t++) {
			set_threads(t == 0 ? 1 : (int)cpus);
			for (int r = 0; r < 5; r++) {
				double t0 = now(), dt;
				int reps = 0;

				do {
					product(sh, a, b, c);
					reps++;
				} while (now() - t0 < 0.05);
				dt = (now() - t0) / reps;
				if (dt < best[t])
					best[t] = dt;
			}
		}
		printf("  %-28s %10.2g %9.3f %9.3f %6.2fx\n", sh->what, flops,
		    best[0] * 1e3, best[1] * 1e3, best[0] / best[1]);
	}
	free(a);
	free(b);
	free(c);
	return 0;
}
