/* strbuf.c: a growing string. */
#include "config.h"

#include "strbuf.h"

#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "vec.h"

int
strbuf_add(struct strbuf *b, const char *s, size_t len)
{
	if (len > (size_t)-1 - b->n - 1 ||
	    VEC_GROW_FROM(b->s, b->n + len + 1, b->cap, 256) != 0)
		return -1;
	memcpy(b->s + b->n, s, len);
	b->n += len;
	b->s[b->n] = '\0';
	return 0;
}

int
strbuf_adds(struct strbuf *b, const char *s)
{
	return strbuf_add(b, s, strlen(s));
}

int
strbuf_addf(struct strbuf *b, const char *fmt, ...)
{
	va_list ap;
	int len;

	va_start(ap, fmt);
	len = vsnprintf(NULL, 0, fmt, ap);
	va_end(ap);
	if (len < 0 || VEC_GROW_FROM(b->s, b->n + (size_t)len + 1, b->cap,
	    256) != 0)
		return -1;
	va_start(ap, fmt);
	vsnprintf(b->s + b->n, (size_t)len + 1, fmt, ap);
	va_end(ap);
	b->n += (size_t)len;
	return 0;
}

char *
strbuf_detach(struct strbuf *b)
{
	char *s = b->s != NULL ? b->s : strdup("");

	b->s = NULL;
	b->n = b->cap = 0;
	return s;
}

void
strbuf_release(struct strbuf *b)
{
	free(b->s);
	b->s = NULL;
	b->n = b->cap = 0;
}
