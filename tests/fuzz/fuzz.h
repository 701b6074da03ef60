/* fuzz.h: the fuzz targets, one per parser of a user's file. Each takes
 * any bytes and must neither crash, leak nor trip a sanitizer. Built as
 * libFuzzer programs with --enable-fuzzing, and always into the replay
 * test that make check runs over the seeds and the regression inputs. */
#ifndef AVANIM_FUZZ_H
#define AVANIM_FUZZ_H

#include <stddef.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <unistd.h>

typedef int (*fuzz_fn)(const uint8_t *data, size_t size);

int fuzz_csv(const uint8_t *data, size_t size);
int fuzz_mesh(const uint8_t *data, size_t size);
int fuzz_image(const uint8_t *data, size_t size);
int fuzz_matfile(const uint8_t *data, size_t size);
int fuzz_rig(const uint8_t *data, size_t size);
int fuzz_weights(const uint8_t *data, size_t size);
int fuzz_wav(const uint8_t *data, size_t size);
int fuzz_mat73(const uint8_t *data, size_t size);

/*
 * For the parsers that read a path: the input written to a file of the
 * process's own under /tmp (path, made once, named after stem). An
 * input that cannot be written is the machine's fault: abort.
 */
static inline const char *
fuzz_input_file(char path[64], const char *stem, const uint8_t *data,
    size_t size)
{
	FILE *fp;

	if (path[0] == '\0') {
		int fd;

		snprintf(path, 64, "/tmp/avanim-fuzz-%s.XXXXXX", stem);
		fd = mkstemp(path);
		if (fd < 0)
			abort();
		close(fd);
	}
	fp = fopen(path, "wb");
	if (fp == NULL)
		abort();
	if (size > 0 && fwrite(data, 1, size, fp) != size)
		abort();
	fclose(fp);
	return path;
}

/* In a libFuzzer build, one target per program. */
#ifdef AVANIM_FUZZER
#define FUZZ_ENTRY(fn) \
	int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size); \
	int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size) \
	{ return fn(data, size); }
#else
#define FUZZ_ENTRY(fn)
#endif

#endif
