/* jsonread.c: a small JSON reader, for the JSON texts avanim stores. */
#include "config.h"

#include "jsonread.h"

#include <math.h>
#include <stdint.h>
#include <stdlib.h>
#include <string.h>

#include "text.h"
#include "vec.h"

struct reader {
	const char *s;
	const char *p;
	const char *name;
	struct averr *err;
};

static int
fail(struct reader *r, const char *what)
{
	return averr_set(r->err, "%s: offset %zu: %s", r->name,
	    (size_t)(r->p - r->s), what);
}

static void
skip_space(struct reader *r)
{
	while (*r->p == ' ' || *r->p == '\t' || *r->p == '\n' ||
	    *r->p == '\r')
		r->p++;
}

static int
hex4(const char *p, unsigned long *out)
{
	*out = 0;
	for (int i = 0; i < 4; i++) {
		int c = p[i], v;

		if (c >= '0' && c <= '9')
			v = c - '0';
		else if (c >= 'a' && c <= 'f')
			v = c - 'a' + 10;
		else if (c >= 'A' && c <= 'F')
			v = c - 'A' + 10;
		else
			return -1;
		*out = *out * 16 + (unsigned long)v;
	}
	return 0;
}

/* The escape at *p (past its backslash; the string ends at q) decoded
 * at *o, both advanced; NULL, or what is wrong with it. */
static const char *
read_escape(const char **p, const char *q, char **o)
{
	unsigned long c;

	switch (*(*p)++) {
	case '"': *(*o)++ = '"'; break;
	case '\\': *(*o)++ = '\\'; break;
	case '/': *(*o)++ = '/'; break;
	case 'b': *(*o)++ = '\b'; break;
	case 'f': *(*o)++ = '\f'; break;
	case 'n': *(*o)++ = '\n'; break;
	case 'r': *(*o)++ = '\r'; break;
	case 't': *(*o)++ = '\t'; break;
	case 'u':
		if (q - *p < 4 || hex4(*p, &c) != 0)
			return "bad \\u escape";
		*p += 4;
		/* A character beyond U+FFFF is a pair of surrogates, high
		 * then low; one alone is no character. */
		if (c >= 0xdc00 && c <= 0xdfff)
			return "bad \\u escape: a low surrogate without its "
			    "high one";
		if (c >= 0xd800 && c <= 0xdbff) {
			unsigned long lo;

			if (q - *p < 6 || (*p)[0] != '\\' || (*p)[1] != 'u' ||
			    hex4(*p + 2, &lo) != 0 || lo < 0xdc00 ||
			    lo > 0xdfff)
				return "bad \\u escape: a high surrogate "
				    "without its low one";
			*p += 6;
			c = 0x10000 + ((c - 0xd800) << 10) + (lo - 0xdc00);
		}
		/* A NUL would cut the string short. */
		if (c == 0)
			return "\\u0000 in a string";
		*o += utf8_put((uint32_t)c, *o);
		break;
	default:
		return "bad escape";
	}
	return NULL;
}

/* A string at r->p (at its opening quote); *out is malloc'd. When it
 * cannot be read, *out is NULL (it may be a value's, which jsonread_free
 * frees) and r->p is at what is wrong. */
static int
read_string(struct reader *r, char **out)
{
	const char *q = ++r->p;
	char *o;

	/* The decoded text is never longer than the encoded one. */
	while (*q != '"' && *q != '\0')
		q += (*q == '\\' && q[1] != '\0') ? 2 : 1;
	if (*q != '"')
		return fail(r, "unterminated string");
	if ((*out = o = malloc((size_t)(q - r->p) + 1)) == NULL)
		return fail(r, "out of memory");
	while (r->p < q) {
		const char *at = r->p, *why;

		if ((unsigned char)*r->p < 0x20) {
			why = "control character in a string";
		} else if (*r->p != '\\') {
			*o++ = *r->p++;
			continue;
		} else {
			r->p++;
			why = read_escape(&r->p, q, &o);
		}
		if (why != NULL) {
			free(*out);
			*out = NULL;
			r->p = at;
			return fail(r, why);
		}
	}
	*o = '\0';
	r->p = q + 1;
	return 0;
}

static int read_value(struct reader *r, struct jsonread *v, int depth);

/* The end of the JSON number at p (-?int frac? exp?: decimal, with no
 * NaN, infinity, hex, leading zero or bare point as strtod takes them),
 * or NULL. */
static const char *
number_end(const char *p)
{
	if (*p == '-')
		p++;
	if (*p == '0')
		p++;
	else if (*p >= '1' && *p <= '9')
		while (*p >= '0' && *p <= '9')
			p++;
	else
		return NULL;
	if (*p == '.') {
		p++;
		if (!(*p >= '0' && *p <= '9'))
			return NULL;
		while (*p >= '0' && *p <= '9')
			p++;
	}
	if (*p == 'e' || *p == 'E') {
		p++;
		if (*p == '+' || *p == '-')
			p++;
		if (!(*p >= '0' && *p <= '9'))
			return NULL;
		while (*p >= '0' && *p <= '9')
			p++;
	}
	return p;
}

/* The elements of an array or the members of an object. */
static int
read_container(struct reader *r, struct jsonread *v, int depth)
{
	int is_object = *r->p == '{';
	char close = is_object ? '}' : ']';
	size_t cap = 0;

	v->type = is_object ? JSON_OBJECT : JSON_ARRAY;
	r->p++;
	skip_space(r);
	if (*r->p == close) {
		r->p++;
		return 0;
	}
	for (;;) {
		struct jsonread *kid;
		char *key = NULL;

		skip_space(r);
		if (is_object) {
			if (*r->p != '"')
				return fail(r, "expected a key");
			if (read_string(r, &key) != 0)
				return -1;
			skip_space(r);
			if (*r->p != ':') {
				free(key);
				return fail(r, "expected ':'");
			}
			r->p++;
		}
		if (VEC_GROW_FROM(v->kids, v->nkids + 1, cap, 8) != 0) {
			free(key);
			return fail(r, "out of memory");
		}
		kid = &v->kids[v->nkids++];
		memset(kid, 0, sizeof *kid);
		kid->key = key;
		if (read_value(r, kid, depth + 1) != 0)
			return -1;
		skip_space(r);
		if (*r->p == ',') {
			r->p++;
			continue;
		}
		if (*r->p != close)
			return fail(r, is_object ? "expected ',' or '}'" :
			    "expected ',' or ']'");
		r->p++;
		return 0;
	}
}

static int
read_value(struct reader *r, struct jsonread *v, int depth)
{
	static const struct {
		const char *word;
		enum jsonread_type type;
	} words[] = {
		{ "null", JSON_NULL }, { "true", JSON_TRUE },
		{ "false", JSON_FALSE }
	};
	char *end;

	if (depth > JSONREAD_MAX_DEPTH)
		return fail(r, "nested too deeply");
	skip_space(r);
	if (*r->p == '{' || *r->p == '[')
		return read_container(r, v, depth);
	if (*r->p == '"') {
		v->type = JSON_STRING;
		return read_string(r, &v->string);
	}
	for (size_t k = 0; k < sizeof words / sizeof words[0]; k++)
		if (strncmp(r->p, words[k].word, strlen(words[k].word)) == 0) {
			v->type = words[k].type;
			r->p += strlen(words[k].word);
			return 0;
		}
	if (*r->p == '-' || (*r->p >= '0' && *r->p <= '9')) {
		const char *q = number_end(r->p);

		v->type = JSON_NUMBER;
		if (q == NULL)
			return fail(r, "bad number");
		v->number = strtod(r->p, &end);
		if (end != q)
			return fail(r, "bad number");
		if (!isfinite(v->number))
			return fail(r, "number out of range");
		r->p = end;
		return 0;
	}
	return fail(r, "expected a value");
}

int
jsonread_parse(const char *text, const char *name, struct jsonread *out,
    struct averr *err)
{
	struct reader r = { text, text, name, err };

	memset(out, 0, sizeof *out);
	if (read_value(&r, out, 0) != 0) {
		jsonread_free(out);
		return -1;
	}
	skip_space(&r);
	if (*r.p != '\0') {
		jsonread_free(out);
		return fail(&r, "text after the value");
	}
	return 0;
}

void
jsonread_free(struct jsonread *v)
{
	for (size_t k = 0; k < v->nkids; k++)
		jsonread_free(&v->kids[k]);
	free(v->kids);
	free(v->key);
	free(v->string);
	memset(v, 0, sizeof *v);
}

const struct jsonread *
jsonread_get(const struct jsonread *v, const char *key)
{
	if (v == NULL || v->type != JSON_OBJECT)
		return NULL;
	for (size_t k = 0; k < v->nkids; k++)
		if (strcmp(v->kids[k].key, key) == 0)
			return &v->kids[k];
	return NULL;
}

double
jsonread_number(const struct jsonread *v, const char *key)
{
	const struct jsonread *m = jsonread_get(v, key);

	return m != NULL && m->type == JSON_NUMBER ? m->number : NAN;
}
