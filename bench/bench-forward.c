/* bench-forward.c: the forward pass alone of a trained mapping's
 * networks, the floor under what an evaluation or a prediction costs.
 *
 *   bench-forward WEIGHTS FRAMES
 *       read the weights text (avanim weights export), give every
 *       network FRAMES rows of scaled inputs (made once, not timed),
 *       and time mlp_forward of every network over them, blocks of
 *       4096 frames; print "forward_cpu_s N" (CPU seconds of the
 *       process, every thread counted).
 */
#include "config.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include "fileio.h"
#include "mlp.h"
#include "model.h"

#define BLOCK 4096

static double
cpu_s(void)
{
	struct timespec ts;

	clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &ts);
	return (double)ts.tv_sec + (double)ts.tv_nsec / 1e9;
}

int
main(int argc, char **argv)
{
	struct averr err = { 0 };
	struct model m;
	struct mlp_work wk[MODEL_MAX_NETS];
	double *xs[MODEL_MAX_NETS];
	struct filebuf fb = { 0 };
	size_t frames;
	double t0, sink = 0;

	if (argc != 3) {
		fprintf(stderr, "usage: bench-forward WEIGHTS FRAMES\n");
		return 2;
	}
	frames = strtoul(argv[2], NULL, 10);
	if (filebuf_read(&fb, argv[1], MODEL_MAX_TEXT, &err) != 0 ||
	    model_parse(fb.data, fb.size, argv[1], &m, &err) != 0) {
		fprintf(stderr, "bench-forward: %s\n", err.msg);
		return 1;
	}
	filebuf_free(&fb);
	for (int k = 0; k < m.nnets; k++) {
		size_t cells = (size_t)BLOCK * (size_t)m.net[k].size[0];

		xs[k] = malloc(cells * sizeof *xs[k]);
		if (xs[k] == NULL || mlp_work_init(&wk[k], &m.net[k], BLOCK,
		    &err) != 0) {
			fprintf(stderr, "bench-forward: out of memory\n");
			return 1;
		}
		for (size_t i = 0; i < cells; i++)
			xs[k][i] = (double)((i * 7919) % 2001) / 1000 - 1;
	}
	t0 = cpu_s();
	for (size_t f = 0; f < frames; f += BLOCK) {
		size_t bn = frames - f < BLOCK ? frames - f : BLOCK;

		for (int k = 0; k < m.nnets; k++) {
			wk[k].n = bn;
			mlp_forward(&m.net[k], &wk[k], xs[k]);
			sink += mlp_work_output(&wk[k])[0];
		}
	}
	printf("forward_cpu_s %.3f\n", cpu_s() - t0);
	for (int k = 0; k < m.nnets; k++) {
		mlp_work_free(&wk[k]);
		free(xs[k]);
	}
	model_free(&m);
	return sink == 12345.6789 ? 1 : 0;
}
