/* strbuf.h: a growing string. */
#ifndef AVANIM_STRBUF_H
#define AVANIM_STRBUF_H

#include <stddef.h>

/* The n bytes of s, always followed by a '\0' once anything was added;
 * s is NULL while nothing was. Zero it (STRBUF_INIT) before the first
 * use; free it with strbuf_release, or take s with strbuf_detach. */
struct strbuf {
	char *s;
	size_t n, cap;
};

#define STRBUF_INIT { NULL, 0, 0 }

/* Append the len bytes of s; 0, or -1 when out of memory (the string
 * unchanged). */
int strbuf_add(struct strbuf *b, const char *s, size_t len);

/* Append the string s; as strbuf_add. */
int strbuf_adds(struct strbuf *b, const char *s);

/* Append printf(fmt, ...); as strbuf_add. */
int strbuf_addf(struct strbuf *b, const char *fmt, ...)
    __attribute__((format(printf, 2, 3)));

/* The string, malloc'd and now the caller's ("" when empty), the buffer
 * empty again; NULL when out of memory (the buffer then released). */
char *strbuf_detach(struct strbuf *b);

/* Free the string; the buffer is empty again. */
void strbuf_release(struct strbuf *b);

#endif
