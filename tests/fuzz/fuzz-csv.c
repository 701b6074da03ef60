/* fuzz-csv.c: the CSV parser on any bytes. */
#include "config.h"

#include "fuzz.h"

#include <stdlib.h>
#include <string.h>

#include "csv.h"

int
fuzz_csv(const uint8_t *data, size_t size)
{
	struct matrix m;
	struct averr err;
	int header;

	if (csv_parse((const char *)data, size, "fuzz.csv", &m, &header,
	    &err) == 0) {
		/* What parses is finite and rectangular. */
		if (!matrix_all_finite(&m, NULL, NULL) || m.rows == 0)
			abort();
		matrix_free(&m);
	} else if (strchr(err.msg, '\n') != NULL) {
		abort();	/* messages are one line */
	}
	return 0;
}

FUZZ_ENTRY(fuzz_csv)
