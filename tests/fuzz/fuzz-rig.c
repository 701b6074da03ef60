/* fuzz-rig.c: the rig file parser on any bytes. */
#include "config.h"

#include "fuzz.h"

#include <stdlib.h>
#include <string.h>

#include "rig.h"

int
fuzz_rig(const uint8_t *data, size_t size)
{
	struct rig r;
	struct averr err;

	if (rig_parse(&r, (const char *)data, size, "fuzz.rig", &err) != 0) {
		if (strchr(err.msg, '\n') != NULL)
			abort();	/* messages are one line */
		return 0;
	}
	rig_free(&r);
	return 0;
}

FUZZ_ENTRY(fuzz_rig)
