/* text.c: the name rule; text made safe for terminals and JSON. */
#include "config.h"

#include "text.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>

size_t
utf8_decode(const unsigned char *p, size_t n, uint32_t *cp)
{
	static const uint32_t min[5] = { 0, 0, 0x80, 0x800, 0x10000 };
	size_t len;
	uint32_t c;

	if (n == 0)
		return 0;
	if (p[0] < 0x80) {
		*cp = p[0];
		return 1;
	}
	if ((p[0] & 0xe0) == 0xc0)
		len = 2, c = p[0] & 0x1f;
	else if ((p[0] & 0xf0) == 0xe0)
		len = 3, c = p[0] & 0x0f;
	else if ((p[0] & 0xf8) == 0xf0)
		len = 4, c = p[0] & 0x07;
	else
		return 0;
	if (len > n)
		return 0;
	for (size_t k = 1; k < len; k++) {
		if ((p[k] & 0xc0) != 0x80)
			return 0;
		c = (c << 6) | (p[k] & 0x3f);
	}
	if (c < min[len] || c > 0x10ffff || (c >= 0xd800 && c <= 0xdfff))
		return 0;
	*cp = c;
	return len;
}

size_t
utf8_put(uint32_t c, char *out)
{
	unsigned char *o = (unsigned char *)out;

	if (c < 0x80) {
		o[0] = (unsigned char)c;
		return 1;
	}
	if (c < 0x800) {
		o[0] = (unsigned char)(0xc0 | c >> 6);
		o[1] = (unsigned char)(0x80 | (c & 0x3f));
		return 2;
	}
	if (c < 0x10000) {
		o[0] = (unsigned char)(0xe0 | c >> 12);
		o[1] = (unsigned char)(0x80 | (c >> 6 & 0x3f));
		o[2] = (unsigned char)(0x80 | (c & 0x3f));
		return 3;
	}
	o[0] = (unsigned char)(0xf0 | c >> 18);
	o[1] = (unsigned char)(0x80 | (c >> 12 & 0x3f));
	o[2] = (unsigned char)(0x80 | (c >> 6 & 0x3f));
	o[3] = (unsigned char)(0x80 | (c & 0x3f));
	return 4;
}

uint32_t
utf8_next(const unsigned char *p, size_t *len)
{
	uint32_t cp;
	size_t n = 0;

	/* at most one sequence's bytes, never past the NUL */
	while (n < 4 && p[n] != '\0')
		n++;
	if (n == 0) {
		*len = 1;
		return 0;
	}
	if ((*len = utf8_decode(p, n, &cp)) == 0) {
		*len = 1;
		return 0xfffd;
	}
	return cp;
}

/* Code points that separate words as the ASCII ones do: spaces,
 * punctuation and quotation marks of the scripts eSpeak NG reads (the
 * Latin-1 and general punctuation blocks, Greek, Arabic, Devanagari,
 * CJK and full-width punctuation, the marks and isolates of the
 * bidirectional algorithm, the byte order mark), inclusive ranges.
 * The zero-width joiners (U+200C, U+200D) are inside words. */
static const uint32_t separator_ranges[][2] = {
	{ 0xa0, 0xa9 }, { 0xab, 0xb1 }, { 0xb4, 0xb4 }, { 0xb6, 0xb8 },
	{ 0xbb, 0xbb }, { 0xbf, 0xbf }, { 0xd7, 0xd7 }, { 0xf7, 0xf7 },
	{ 0x37e, 0x37e }, { 0x387, 0x387 }, { 0x55a, 0x55f },
	{ 0x589, 0x58a }, { 0x5be, 0x5be }, { 0x5c0, 0x5c0 },
	{ 0x5c3, 0x5c3 }, { 0x5f3, 0x5f4 }, { 0x60c, 0x60d },
	{ 0x61b, 0x61c }, { 0x61e, 0x61f }, { 0x66a, 0x66d },
	{ 0x6d4, 0x6d4 }, { 0x964, 0x965 }, { 0x970, 0x970 },
	{ 0xe5a, 0xe5b }, { 0x10fb, 0x10fb }, { 0x1680, 0x1680 },
	{ 0x2000, 0x200b }, { 0x200e, 0x205f }, { 0x2066, 0x2069 },
	{ 0x2e00, 0x2e7f },
	{ 0x3000, 0x3003 }, { 0x3008, 0x3011 }, { 0x3014, 0x301f },
	{ 0x3030, 0x3030 }, { 0x303d, 0x303d }, { 0x30fb, 0x30fb },
	{ 0xfe10, 0xfe19 }, { 0xfe30, 0xfe6b }, { 0xfeff, 0xfeff },
	{ 0xff01, 0xff0f }, { 0xff1a, 0xff20 }, { 0xff3b, 0xff40 },
	{ 0xff5b, 0xff65 },
};

/* Whether c joins the parts of a word (l'été, dit-il, l’été): the
 * apostrophes (ASCII, U+2019, U+02BC) and the hyphens (ASCII, U+2010,
 * U+2011). Before and after a word, and alone ("Paris - Berlin"), they
 * separate. */
int
text_joins_words(uint32_t c)
{
	return c == '\'' || c == '-' || c == 0x2019 || c == 0x2bc ||
	    c == 0x2010 || c == 0x2011;
}

/* Whether code point c separates words: ASCII space and punctuation,
 * and the others of separator_ranges; not the joiners. */
int
text_separates_words(uint32_t c)
{
	if (text_joins_words(c))
		return 0;
	if (c < 0x80) {
		return !((c >= '0' && c <= '9') || (c >= 'a' && c <= 'z') ||
		    (c >= 'A' && c <= 'Z'));
	}
	for (size_t k = 0; k < sizeof separator_ranges /
	    sizeof separator_ranges[0]; k++)
		if (c >= separator_ranges[k][0] && c <= separator_ranges[k][1])
			return 1;
	return 0;
}

/* Whether c is a Han character (hanzi, kanji): Chinese and Japanese
 * write no spaces, so each is a word of its own, as eSpeak NG's
 * Mandarin voice reports them. */
int
text_is_han(uint32_t c)
{
	return (c >= 0x3400 && c <= 0x4dbf) || (c >= 0x4e00 && c <= 0x9fff) ||
	    (c >= 0xf900 && c <= 0xfaff) || (c >= 0x20000 && c <= 0x2ffff);
}

int
text_is_control(uint32_t cp)
{
	return cp < 0x20 || (cp >= 0x7f && cp <= 0x9f);
}

size_t
text_bom_len(const char *p, size_t n)
{
	return n >= 3 && memcmp(p, "\357\273\277", 3) == 0 ? 3 : 0;
}

int
name_check(const char *name, const char *what, struct averr *err)
{
	const unsigned char *p = (const unsigned char *)name;
	size_t n = strlen(name);

	if (n == 0)
		return averr_set(err, "%s is empty", what);
	if (n > NAME_MAX_BYTES)
		return averr_set(err, "%s of %zu bytes is longer than %d", what,
		    n, NAME_MAX_BYTES);
	if (strpbrk(name, " :") != NULL)
		return averr_set(err, "%s holds a space or a ':'", what);
	for (size_t k = 0; k < n;) {
		uint32_t cp;
		size_t len = utf8_decode(p + k, n - k, &cp);

		if (len == 0)
			return averr_set(err, "%s is not valid UTF-8 (byte %zu)",
			    what, k + 1);
		if (text_is_control(cp))
			return averr_set(err, "%s holds a control character "
			    "(U+%04X at byte %zu)", what, (unsigned)cp, k + 1);
		k += len;
	}
	return 0;
}

int
name_parts_check(const char *name, const char *what, struct averr *err)
{
	char meant[NAME_MAX_BYTES + 1];
	size_t n = strlen(name), o = 0;

	if (n == 0 || n > NAME_MAX_BYTES)
		return name_check(name, what, err);
	if (name[0] != '/' && name[n - 1] != '/' && strstr(name, "//") == NULL)
		return 0;
	for (size_t k = 0; k < n; k++)
		if (name[k] != '/' || (o > 0 && meant[o - 1] != '/'))
			meant[o++] = name[k];
	if (o > 0 && meant[o - 1] == '/')
		o--;
	meant[o] = '\0';
	if (o == 0)
		return averr_set(err, "%s '%s' has no part between its '/'s", what,
		    name);
	return averr_set(err, "%s '%s' has an empty part (a '/' at its start "
	    "or end, or \"//\"): write '%s'", what, name, meant);
}

size_t
text_escape_into(const char *s, char *out, size_t n)
{
	const unsigned char *p = (const unsigned char *)s;
	size_t len = strlen(s), k = 0, o = 0;

	while (k < len) {
		uint32_t cp;
		size_t c = utf8_decode(p + k, len - k, &cp);

		if (c == 0 || text_is_control(cp)) {
			/* a C1 control is two bytes: escape each */
			size_t bytes = c == 0 ? 1 : c;

			if (o + 4 * bytes >= n)
				break;
			for (size_t b = 0; b < bytes; b++)
				o += (size_t)snprintf(out + o, 5, "\\x%02X",
				    p[k + b]);
			k += bytes;
			continue;
		}
		if (o + c >= n)
			break;
		memcpy(out + o, p + k, c);
		o += c;
		k += c;
	}
	out[o] = '\0';
	return o;
}

char *
text_escape(const char *s)
{
	const unsigned char *p = (const unsigned char *)s;
	size_t n, k = 0, o = 0;
	char *out;

	if (s == NULL)
		return NULL;
	n = strlen(s);
	out = malloc(n * 4 + 1);
	if (out == NULL)
		return NULL;
	while (k < n) {
		uint32_t cp;
		size_t len = utf8_decode(p + k, n - k, &cp);

		if (len == 0 || text_is_control(cp)) {
			/* a C1 control is two bytes: escape each */
			size_t bytes = len == 0 ? 1 : len;

			for (size_t b = 0; b < bytes; b++)
				o += (size_t)snprintf(out + o, 5, "\\x%02X",
				    p[k + b]);
			k += bytes;
			continue;
		}
		memcpy(out + o, p + k, len);
		o += len;
		k += len;
	}
	out[o] = '\0';
	return out;
}

const char *
text_plural(long long n)
{
	return n == 1 ? "" : "s";
}
