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
int fuzz_cues(const uint8_t *data, size_t size);
int fuzz_json(const uint8_t *data, size_t size);

/* Where the file fuzz_input_file made is named, for its removal. */
static inline const char **
fuzz_input_made(void)
{
	static const char *made;

	return &made;
}

/* At exit: the file fuzz_input_file made goes. */
static inline void
fuzz_input_remove(void)
{
	const char *made = *fuzz_input_made();

	if (made != NULL && made[0] != '\0')
		unlink(made);
}

/* The room for the path of a fuzz input's file. */
#define FUZZ_PATH_MAX 4096

/*
 * For the parsers that read a path: the input written to a file of the
 * process's own in $TMPDIR or /tmp (path, made once, named after stem,
 * removed when the process exits). An input that cannot be written is
 * the machine's fault: abort.
 */
static inline const char *
fuzz_input_file(char path[FUZZ_PATH_MAX], const char *stem,
    const uint8_t *data, size_t size)
{
	FILE *fp;

	if (path[0] == '\0') {
		const char *dir = getenv("TMPDIR");
		int fd, n;

		if (dir == NULL || dir[0] == '\0')
			dir = "/tmp";
		n = snprintf(path, FUZZ_PATH_MAX, "%s/avanim-fuzz-%s.XXXXXX",
		    dir, stem);
		if (n < 0 || n >= FUZZ_PATH_MAX)
			abort();
		fd = mkstemp(path);
		if (fd < 0)
			abort();
		close(fd);
		*fuzz_input_made() = path;
		if (atexit(fuzz_input_remove) != 0)
			abort();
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
