/* replay.c: run every fuzz target over the files in its folders: the
 * seeds made by make-seeds.sh and the regression inputs kept from past
 * findings (tests/fuzz/regress/TARGET/). A crash or sanitizer report is a
 * failure.
 *
 *   fuzz-replay DIR...   each DIR holds TARGET/ subfolders
 */
#include "config.h"

#include <dirent.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "fileio.h"
#include "fuzz.h"

static const struct {
	const char *name;
	fuzz_fn fn;
} targets[] = {
	{ "csv", fuzz_csv },
	{ "mesh", fuzz_mesh },
	{ "image", fuzz_image },
	{ "matfile", fuzz_matfile },
	{ "rig", fuzz_rig },
	{ "weights", fuzz_weights },
	{ "wav", fuzz_wav },
	{ "mat73", fuzz_mat73 },
	{ "cues", fuzz_cues },
	{ "json", fuzz_json },
	/* --- more fuzz targets --- */
};

static int
replay_dir(const char *dir, const char *name, fuzz_fn fn)
{
	char path[4096];
	struct dirent *de;
	DIR *d;
	int n = 0;

	snprintf(path, sizeof path, "%s/%s", dir, name);
	d = opendir(path);
	if (d == NULL)
		return 0;
	while ((de = readdir(d)) != NULL) {
		struct filebuf buf;
		struct averr err;
		char file[8192];

		if (de->d_name[0] == '.')
			continue;
		snprintf(file, sizeof file, "%s/%s", path, de->d_name);
		if (filebuf_read(&buf, file, FILE_MAX_BYTES, &err) != 0)
			continue;
		fn((const uint8_t *)buf.data, buf.size);
		filebuf_free(&buf);
		n++;
	}
	closedir(d);
	return n;
}

int
main(int argc, char **argv)
{
	int total = 0;

	for (size_t t = 0; t < sizeof targets / sizeof targets[0]; t++) {
		int n = 0;

		for (int a = 1; a < argc; a++)
			n += replay_dir(argv[a], targets[t].name,
			    targets[t].fn);
		printf("%-8s %d inputs\n", targets[t].name, n);
		total += n;
	}
	if (total == 0) {
		fprintf(stderr, "fuzz-replay: no inputs found\n");
		return 1;
	}
	return 0;
}
