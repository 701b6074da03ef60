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

int
text_is_control(uint32_t cp)
{
	return cp < 0x20 || (cp >= 0x7f && cp <= 0x9f);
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
