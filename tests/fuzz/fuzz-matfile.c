/* fuzz-matfile.c: the MAT-file importer on any bytes (libmatio reads
 * files, so the bytes go through a private temporary file). */
#include "config.h"

#include "fuzz.h"

#include <stdlib.h>
#include <string.h>

#include "matfile.h"

int
fuzz_matfile(const uint8_t *data, size_t size)
{
	static char path[FUZZ_PATH_MAX];
	struct matfile_av av;
	struct averr err;

	fuzz_input_file(path, "mat", data, size);
	if (matfile_read_av(path, &av, &err) == 0) {
		if (av.train_visual.cols != 3 || av.train_audio.cols < 2 ||
		    av.test_audio.cols != av.train_audio.cols)
			abort();
		matfile_free(&av);
	}
	return 0;
}

FUZZ_ENTRY(fuzz_matfile)
