/* fuzz.h: the fuzz targets, one per parser of a user's file. Each takes
 * any bytes and must neither crash, leak nor trip a sanitizer. Built as
 * libFuzzer programs with --enable-fuzzing, and always into the replay
 * test that make check runs over the seeds and the regression inputs. */
#ifndef AVANIM_FUZZ_H
#define AVANIM_FUZZ_H

#include <stddef.h>
#include <stdint.h>

typedef int (*fuzz_fn)(const uint8_t *data, size_t size);

int fuzz_csv(const uint8_t *data, size_t size);
int fuzz_mesh(const uint8_t *data, size_t size);
int fuzz_image(const uint8_t *data, size_t size);
int fuzz_matfile(const uint8_t *data, size_t size);
int fuzz_rig(const uint8_t *data, size_t size);
int fuzz_weights(const uint8_t *data, size_t size);
int fuzz_wav(const uint8_t *data, size_t size);
int fuzz_mat73(const uint8_t *data, size_t size);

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
