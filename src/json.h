/* json.h: a small streaming JSON writer for --json output. */
#ifndef AVANIM_JSON_H
#define AVANIM_JSON_H

#include <stdint.h>
#include <stdio.h>

#define JSON_MAX_DEPTH 32

/*
 * Writes one JSON value to fp, pretty-printed with two-space indents.
 * Inside an object, every value is preceded by json_key. Doubles are
 * written with 17 significant digits (they read back exactly); NaN and
 * infinities, which JSON lacks, are written as null.
 */
struct json {
	FILE *fp;
	int depth;
	int count[JSON_MAX_DEPTH];	/* values written at each depth */
	int after_key;
};

void json_init(struct json *j, FILE *fp);
void json_object_begin(struct json *j);
void json_object_end(struct json *j);
void json_array_begin(struct json *j);
void json_array_end(struct json *j);
void json_key(struct json *j, const char *key);
void json_string(struct json *j, const char *s);	/* NULL -> null */
void json_int(struct json *j, int64_t v);
void json_double(struct json *j, double v);
void json_bool(struct json *j, int v);
void json_null(struct json *j);
/* Write text as-is as the next value (for an already-made JSON text). */
void json_raw(struct json *j, const char *text);
/* s as a JSON string on fp, quotes included, outside any struct json:
 * always valid UTF-8, whatever s holds (a byte that is not UTF-8
 * becomes U+FFFD), with every control character escaped. */
void json_write_string(FILE *fp, const char *s);
/* End the document with a newline. */
void json_finish(struct json *j);

/* Shorthands for "key": value inside an object. */
void json_kv_string(struct json *j, const char *key, const char *s);
void json_kv_int(struct json *j, const char *key, int64_t v);
void json_kv_double(struct json *j, const char *key, double v);
/* "key": a list of integers made from text of comma-separated integers
 * ("20,10" gives [20, 10]); NULL or "" gives null. */
void json_kv_int_list(struct json *j, const char *key, const char *text);

#endif
