/*
 * features.c: the audio front end on sound files, for tests and make bench.
 *
 *   features compare REF FILE...  frame counts, and how far each FILE's
 *                                 features are from REF's
 *   features speed FILE...        seconds of sound analysed a second
 *
 * compare prints one line a file: "FILE frames N ref N maxabs X rms X
 * c0 X", where maxabs is the largest absolute difference of any
 * coefficient, rms the root mean square difference over the frame's own
 * coefficients 1..11 (the spectral shape), and c0 the largest difference
 * of the frame's own c(0) (the level), all over the frames whose energy is
 * above the floor in REF (speech, which is what the mapping sees).
 */
#include "config.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include "audio.h"

static int
features(const char *path, struct matrix *f, struct matrix *e)
{
	struct audio_signal s;
	struct audio_opts o;
	struct matrix c;
	struct averr err;

	audio_opts_default(&o);
	if (audio_load(path, &s, &err) != 0 ||
	    audio_analyse(&s, &o, &c, e, &err) != 0 ||
	    audio_stack_context(&c, o.context, f, &err) != 0) {
		fprintf(stderr, "features: %s\n", err.msg);
		return -1;
	}
	matrix_free(&c);
	audio_signal_free(&s);
	return 0;
}

static int
compare(int argc, char **argv)
{
	struct matrix ref, refe;
	struct frontend fe;
	struct audio_opts o;

	audio_opts_default(&o);
	audio_frontend(&o, &fe);
	if (features(argv[0], &ref, &refe) != 0)
		return 1;
	for (int k = 1; k < argc; k++) {
		struct matrix f, e;
		double maxabs = 0, sum2 = 0, c0 = 0;
		size_t n = 0;

		if (features(argv[k], &f, &e) != 0)
			return 1;
		for (size_t t = 0; t < f.rows && t < ref.rows; t++) {
			if (refe.data[t] <= fe.floor_dbfs)
				continue;
			for (size_t j = 0; j < f.cols; j++) {
				double d = fabs(MATRIX_AT(&f, t, j) -
				    MATRIX_AT(&ref, t, j));

				maxabs = d > maxabs ? d : maxabs;
			}
			for (int j = 1; j < fe.coeffs; j++) {
				double d = MATRIX_AT(&f, t, fe.own + j) -
				    MATRIX_AT(&ref, t, fe.own + j);

				sum2 += d * d;
				n++;
			}
			c0 = fmax(c0, fabs(MATRIX_AT(&f, t, fe.own) -
			    MATRIX_AT(&ref, t, fe.own)));
		}
		printf("%s frames %zu ref %zu maxabs %.6f rms %.6f c0 %.6f\n",
		    argv[k], f.rows, ref.rows, maxabs,
		    n > 0 ? sqrt(sum2 / (double)n) : 0, c0);
		matrix_free(&f);
		matrix_free(&e);
	}
	matrix_free(&ref);
	matrix_free(&refe);
	return 0;
}

static double
now(void)
{
	struct timespec ts;

	clock_gettime(CLOCK_MONOTONIC, &ts);
	return (double)ts.tv_sec + (double)ts.tv_nsec * 1e-9;
}

static int
speed(int argc, char **argv)
{
	for (int k = 0; k < argc; k++) {
		struct audio_signal s;
		struct audio_opts o;
		struct matrix f;
		struct averr err;
		double t0, dt;
		int reps = 0;

		audio_opts_default(&o);
		if (audio_load(argv[k], &s, &err) != 0) {
			fprintf(stderr, "features: %s\n", err.msg);
			return 1;
		}
		t0 = now();
		do {
			if (audio_features(&s, &o, &f, &err) != 0) {
				fprintf(stderr, "features: %s\n", err.msg);
				return 1;
			}
			matrix_free(&f);
			reps++;
			dt = now() - t0;
		} while (dt < 1.0);
		printf("%-28s %6.0f Hz  %8.1f s of sound a second\n", argv[k],
		    s.rate, (double)s.n / s.rate * reps / dt);
		audio_signal_free(&s);
	}
	return 0;
}

int
main(int argc, char **argv)
{
	if (argc >= 4 && strcmp(argv[1], "compare") == 0)
		return compare(argc - 2, argv + 2);
	if (argc >= 3 && strcmp(argv[1], "speed") == 0)
		return speed(argc - 2, argv + 2);
	fputs("usage: features compare REF FILE... | features speed FILE...\n",
	    stderr);
	return 2;
}
