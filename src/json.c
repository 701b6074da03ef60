/* json.c: a small streaming JSON writer for --json output. */
#include "config.h"

#include "json.h"
#include "text.h"

#include <inttypes.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

void
json_init(struct json *j, FILE *fp)
{
	j->fp = fp;
	j->depth = 0;
	j->count[0] = 0;
	j->after_key = 0;
}

static void
indent(struct json *j)
{
	fputc('\n', j->fp);
	for (int i = 0; i < j->depth; i++)
		fputs("  ", j->fp);
}

/* Before any value: a comma and a new line unless it follows a key. */
static void
before_value(struct json *j)
{
	if (j->after_key) {
		j->after_key = 0;
		return;
	}
	if (j->depth > 0) {
		if (j->count[j->depth] > 0)
			fputc(',', j->fp);
		indent(j);
	}
	j->count[j->depth]++;
}

static void
open_container(struct json *j, int c)
{
	before_value(j);
	fputc(c, j->fp);
	if (j->depth + 1 < JSON_MAX_DEPTH)
		j->depth++;
	j->count[j->depth] = 0;
}

static void
close_container(struct json *j, int c)
{
	int had = j->count[j->depth] > 0;

	if (j->depth > 0)
		j->depth--;
	if (had)
		indent(j);
	fputc(c, j->fp);
}

void json_object_begin(struct json *j) { open_container(j, '{'); }
void json_object_end(struct json *j) { close_container(j, '}'); }
void json_array_begin(struct json *j) { open_container(j, '['); }
void json_array_end(struct json *j) { close_container(j, ']'); }

void
json_write_string(FILE *fp, const char *s)
{
	const unsigned char *p = (const unsigned char *)s;
	size_t n = strlen(s), k = 0;

	fputc('"', fp);
	while (k < n) {
		uint32_t cp;
		size_t len = utf8_decode(p + k, n - k, &cp);

		if (len == 0) {
			fputs("\\ufffd", fp);
			k++;
			continue;
		}
		switch (cp) {
		case '"': fputs("\\\"", fp); break;
		case '\\': fputs("\\\\", fp); break;
		case '\n': fputs("\\n", fp); break;
		case '\r': fputs("\\r", fp); break;
		case '\t': fputs("\\t", fp); break;
		default:
			if (text_is_control(cp))
				fprintf(fp, "\\u%04x", (unsigned)cp);
			else
				fwrite(p + k, 1, len, fp);
		}
		k += len;
	}
	fputc('"', fp);
}

void
json_key(struct json *j, const char *key)
{
	before_value(j);
	json_write_string(j->fp, key);
	fputs(": ", j->fp);
	j->after_key = 1;
}

void
json_string(struct json *j, const char *s)
{
	before_value(j);
	if (s == NULL)
		fputs("null", j->fp);
	else
		json_write_string(j->fp, s);
}

void
json_int(struct json *j, int64_t v)
{
	before_value(j);
	fprintf(j->fp, "%" PRId64, v);
}

/* v in the fewest digits (15 to 17) that read back as v: 1e-07, not
 * 9.9999999999999995e-08. */
static void
put_shortest(FILE *fp, double v)
{
	char buf[40];

	for (int p = 15; p <= 17; p++) {
		snprintf(buf, sizeof buf, "%.*g", p, v);
		if (strtod(buf, NULL) == v)
			break;
	}
	fputs(buf, fp);
}

void
json_double(struct json *j, double v)
{
	before_value(j);
	if (!isfinite(v))
		fputs("null", j->fp);
	else if (v == floor(v) && fabs(v) < 1e15)
		fprintf(j->fp, "%.1f", v);
	else
		put_shortest(j->fp, v);
}

void
json_bool(struct json *j, int v)
{
	before_value(j);
	fputs(v ? "true" : "false", j->fp);
}

void
json_null(struct json *j)
{
	before_value(j);
	fputs("null", j->fp);
}

void
json_raw(struct json *j, const char *text)
{
	before_value(j);
	fputs(text, j->fp);
}

void
json_finish(struct json *j)
{
	fputc('\n', j->fp);
}

void
json_kv_string(struct json *j, const char *key, const char *s)
{
	json_key(j, key);
	json_string(j, s);
}

void
json_kv_int(struct json *j, const char *key, int64_t v)
{
	json_key(j, key);
	json_int(j, v);
}

void
json_kv_double(struct json *j, const char *key, double v)
{
	json_key(j, key);
	json_double(j, v);
}

void
json_kv_int_list(struct json *j, const char *key, const char *text)
{
	char *end;

	json_key(j, key);
	if (text == NULL || *text == '\0') {
		json_null(j);
		return;
	}
	json_array_begin(j);
	while (*text != '\0') {
		long long v = strtoll(text, &end, 10);

		if (end == text)
			break;
		json_int(j, v);
		text = *end == ',' ? end + 1 : end;
	}
	json_array_end(j);
}
