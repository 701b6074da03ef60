/* fuzz-json.c: the JSON reader on any bytes (what it reads must write
 * back through the JSON writer and read again as the same tree), the
 * stored evaluation's figures read from it, and the --raw layout spec. */
#include "config.h"

#include "fuzz.h"

#include <math.h>
#include <string.h>

#include "audio.h"
#include "evalreport.h"
#include "json.h"
#include "jsonread.h"
#include "metrics.h"
#include "text.h"

/* Whether s (n bytes) is all valid UTF-8. */
static int
valid_utf8(const char *s, size_t n)
{
	const unsigned char *p = (const unsigned char *)s;
	size_t k = 0;

	while (k < n) {
		uint32_t cp;
		size_t len = utf8_decode(p + k, n - k, &cp);

		if (len == 0)
			return 0;
		k += len;
	}
	return 1;
}

/* What reads is a well-formed tree; its getters find what it holds.
 * Its depth into *depth. utf8: the text was valid UTF-8, so is every
 * string decoded from it. */
static void
check_tree(const struct jsonread *v, int level, int utf8, int *depth)
{
	if (level > JSONREAD_MAX_DEPTH + 1)
		abort();
	if (level > *depth)
		*depth = level;
	switch (v->type) {
	case JSON_NULL: case JSON_TRUE: case JSON_FALSE:
		if (v->nkids != 0 || v->string != NULL)
			abort();
		break;
	case JSON_NUMBER:
		/* JSON has no NaN or infinity. */
		if (!isfinite(v->number))
			abort();
		break;
	case JSON_STRING:
		if (v->string == NULL || (utf8 &&
		    !valid_utf8(v->string, strlen(v->string))))
			abort();
		break;
	case JSON_ARRAY:
	case JSON_OBJECT:
		if ((v->nkids > 0) != (v->kids != NULL))
			abort();
		for (size_t k = 0; k < v->nkids; k++) {
			const struct jsonread *kid = &v->kids[k];

			if ((v->type == JSON_OBJECT) != (kid->key != NULL))
				abort();
			if (kid->key != NULL) {
				const struct jsonread *got;

				if (utf8 && !valid_utf8(kid->key,
				    strlen(kid->key)))
					abort();
				got = jsonread_get(v, kid->key);
				if (got == NULL || got > kid ||
				    strcmp(got->key, kid->key) != 0)
					abort();
				if (got == kid && got->type == JSON_NUMBER &&
				    jsonread_number(v, kid->key) != kid->number)
					abort();
				if (got == kid && got->type != JSON_NUMBER &&
				    !isnan(jsonread_number(v, kid->key)))
					abort();
			}
			check_tree(kid, level + 1, utf8, depth);
		}
		break;
	default:
		abort();
	}
	if (v->type != JSON_OBJECT && (jsonread_get(v, "") != NULL ||
	    !isnan(jsonread_number(v, "x"))))
		abort();
}

/* v through the JSON writer. */
static void
write_tree(struct json *j, const struct jsonread *v)
{
	if (v->key != NULL)
		json_key(j, v->key);
	switch (v->type) {
	case JSON_NULL: json_null(j); break;
	case JSON_TRUE: json_bool(j, 1); break;
	case JSON_FALSE: json_bool(j, 0); break;
	case JSON_NUMBER: json_double(j, v->number); break;
	case JSON_STRING: json_string(j, v->string); break;
	case JSON_ARRAY:
	case JSON_OBJECT:
		if (v->type == JSON_ARRAY)
			json_array_begin(j);
		else
			json_object_begin(j);
		for (size_t k = 0; k < v->nkids; k++)
			write_tree(j, &v->kids[k]);
		if (v->type == JSON_ARRAY)
			json_array_end(j);
		else
			json_object_end(j);
		break;
	}
}

/* a and b hold the same; strings compared when utf8 (the writer makes
 * any other byte U+FFFD). */
static int
same_tree(const struct jsonread *a, const struct jsonread *b, int utf8)
{
	if (a->type != b->type || a->nkids != b->nkids ||
	    (a->key == NULL) != (b->key == NULL))
		return 0;
	if (utf8 && a->key != NULL && strcmp(a->key, b->key) != 0)
		return 0;
	if (a->type == JSON_NUMBER && a->number != b->number)
		return 0;
	if (utf8 && a->type == JSON_STRING && strcmp(a->string, b->string) != 0)
		return 0;
	for (size_t k = 0; k < a->nkids; k++)
		if (!same_tree(&a->kids[k], &b->kids[k], utf8))
			return 0;
	return 1;
}

static void
round_trip(const struct jsonread *v, int utf8)
{
	struct jsonread back;
	struct averr err;
	struct json j;
	char *text = NULL;
	size_t len = 0;
	FILE *fp = open_memstream(&text, &len);

	if (fp == NULL)
		return;
	json_init(&j, fp);
	write_tree(&j, v);
	json_finish(&j);
	if (fclose(fp) != 0) {
		free(text);
		return;
	}
	if (jsonread_parse(text, "again", &back, &err) != 0)
		abort();
	if (!same_tree(v, &back, utf8))
		abort();
	jsonread_free(&back);
	free(text);
}

/* The --raw spec: what parses is within its limits. */
static void
raw_spec(const char *text)
{
	struct audio_raw raw;
	struct averr err;

	if (audio_raw_parse(text, &raw, &err) != 0) {
		if (strchr(err.msg, '\n') != NULL)
			abort();
		return;
	}
	if (!(raw.rate >= AUDIO_MIN_RATE && raw.rate <= AUDIO_MAX_RATE) ||
	    raw.rate != floor(raw.rate) || raw.channels < 1 ||
	    raw.channels > AUDIO_MAX_CHANNELS || audio_pcm_bytes(raw.format) < 1)
		abort();
}

int
fuzz_json(const uint8_t *data, size_t size)
{
	struct jsonread v;
	struct metrics_result r;
	struct averr err;
	char *text;
	int depth = 0, utf8;

	text = malloc(size + 1);
	if (text == NULL)
		return 0;
	if (size > 0)
		memcpy(text, data, size);
	text[size] = '\0';
	utf8 = valid_utf8(text, strlen(text));
	if (jsonread_parse(text, "fuzz.json", &v, &err) != 0) {
		if (strchr(err.msg, '\n') != NULL ||
		    strncmp(err.msg, "fuzz.json: ", 11) != 0)
			abort();
	} else {
		check_tree(&v, 1, utf8, &depth);
		/* The writer indents no deeper than JSON_MAX_DEPTH. */
		if (depth < JSON_MAX_DEPTH)
			round_trip(&v, utf8);
		jsonread_free(&v);
	}
	/* A stored evaluation's figures, as show reads them. */
	if (evalreport_parse(text, "fuzz.json", &r, &err) == 0)
		metrics_result_free(&r);
	raw_spec(text);
	free(text);
	return 0;
}

FUZZ_ENTRY(fuzz_json)
