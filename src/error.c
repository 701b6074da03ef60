/* error.c: error messages for the caller. */
#include "config.h"

#include "error.h"
#include "text.h"

#include <stdarg.h>
#include <stdio.h>
#include <string.h>

int
averr_set(struct averr *err, const char *fmt, ...)
{
	va_list ap;

	if (err == NULL)
		return -1;
	char raw[AVERR_MAX];

	va_start(ap, fmt);
	vsnprintf(raw, sizeof raw, fmt, ap);
	va_end(ap);
	/* A message is one line on a terminal: the file names and the
	 * bytes of a file it quotes may hold anything. */
	text_escape_into(raw, err->msg, sizeof err->msg);
	return -1;
}

int
averr_prefix(struct averr *err, const char *prefix)
{
	char safe[AVERR_MAX];
	size_t plen, mlen;

	if (err == NULL)
		return -1;
	text_escape_into(prefix, safe, sizeof safe);
	prefix = safe;
	plen = strlen(prefix) + 2;
	mlen = strlen(err->msg);
	if (plen >= sizeof err->msg)
		plen = sizeof err->msg - 1;
	if (mlen > sizeof err->msg - 1 - plen)
		mlen = sizeof err->msg - 1 - plen;
	memmove(err->msg + plen, err->msg, mlen);
	err->msg[plen + mlen] = '\0';
	memcpy(err->msg, prefix, plen - 2);
	if (plen >= 2) {
		err->msg[plen - 2] = ':';
		err->msg[plen - 1] = ' ';
	}
	return -1;
}
