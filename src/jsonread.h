/* jsonread.h: a small JSON reader, for the JSON texts avanim stores. */
#ifndef AVANIM_JSONREAD_H
#define AVANIM_JSONREAD_H

#include <stddef.h>

#include "error.h"

/* The deepest nesting jsonread accepts. */
#define JSONREAD_MAX_DEPTH 64

enum jsonread_type {
	JSON_NULL, JSON_FALSE, JSON_TRUE, JSON_NUMBER, JSON_STRING,
	JSON_ARRAY, JSON_OBJECT
};

/*
 * One value. An object's members are its kids, each with its key; an
 * array's elements are its kids, without keys. Strings are decoded
 * (escapes, \u to UTF-8). A tree owns everything below it.
 */
struct jsonread {
	enum jsonread_type type;
	char *key;		/* within an object, else NULL */
	double number;
	char *string;
	struct jsonread *kids;
	size_t nkids;
};

/* Parse one JSON value (and nothing after it but white space) from text
 * into *out (free with jsonread_free). name is for messages:
 * "NAME: offset 12: expected ':'". */
int jsonread_parse(const char *text, const char *name, struct jsonread *out,
    struct averr *err);

void jsonread_free(struct jsonread *v);

/* The member key of object v, or NULL (also when v is not an object). */
const struct jsonread *jsonread_get(const struct jsonread *v,
    const char *key);

/* The number at key of object v; NaN when missing, null or not a
 * number. */
double jsonread_number(const struct jsonread *v, const char *key);

#endif
