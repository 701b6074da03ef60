/* fuzz-mat73.c: the MAT-file importer on MATLAB v7.3 (HDF5) files and
 * what mutations make of them: never a crash, never a diagnostic of
 * libhdf5's, and a file with a v7.3 header is always refused. */
#include "config.h"

#include "fuzz.h"

#include <stdlib.h>
#include <string.h>

#include "matfile.h"

int
fuzz_mat73(const uint8_t *data, size_t size)
{
	static char path[FUZZ_PATH_MAX];
	struct matfile_av av;
	struct averr err;
	int v73 = size >= 128 && data[124] == 0x00 && data[125] == 0x02;

	fuzz_input_file(path, "mat73", data, size);
	if (matfile_read_av(path, &av, &err) == 0) {
		if (v73)
			abort();	/* v7.3 reached libhdf5 */
		matfile_free(&av);
	} else if (strchr(err.msg, '\n') != NULL) {
		abort();		/* a message of more than one line */
	}
	return 0;
}

FUZZ_ENTRY(fuzz_mat73)
