/* fuzz-weights.c: the weights text parser on any bytes; what parses must
 * format and parse back to the same text. */
#include "config.h"

#include "fuzz.h"

#include <stdlib.h>
#include <string.h>

#include "model.h"

int
fuzz_weights(const uint8_t *data, size_t size)
{
	struct model m, back;
	struct averr err;
	char *text, *again;

	if (model_parse((const char *)data, size, "fuzz.weights", &m,
	    &err) != 0) {
		if (strchr(err.msg, '\n') != NULL)
			abort();
		return 0;
	}
	if (model_format(&m, &text, &err) != 0)
		abort();
	if (model_parse(text, strlen(text), "again", &back, &err) != 0)
		abort();
	if (model_format(&back, &again, &err) != 0 || strcmp(text, again) != 0)
		abort();
	free(text);
	free(again);
	model_free(&m);
	model_free(&back);
	return 0;
}

FUZZ_ENTRY(fuzz_weights)
