/* text.h: the rule for object names, and text from the store made safe
 * for a terminal and for JSON. */
#ifndef AVANIM_TEXT_H
#define AVANIM_TEXT_H

#include <stddef.h>
#include <stdint.h>

#include "error.h"

/* The longest name of a set, face, run or evaluation, in bytes. */
#define NAME_MAX_BYTES 200

/*
 * The name rule, the same for every object: 1 to NAME_MAX_BYTES bytes of
 * valid UTF-8 with no control character (U+0000-U+001F, U+007F-U+009F),
 * no space and no ':' (which "show" reads as a kind: prefix). 0 when name keeps it; else -1 with a
 * message naming what (e.g. "set name") and the first offence.
 */
int name_check(const char *name, const char *what, struct averr *err);

/*
 * A name that others are made from ("NAME/train"): every part between
 * '/'s is not empty (no '/' at its start or end, no "//"). 0 when so;
 * else -1 with a message naming what and the name with the empty parts
 * dropped, as the name likely meant.
 */
int name_parts_check(const char *name, const char *what, struct averr *err);

/*
 * The UTF-8 sequence at p (at most n bytes): its length (1-4) and code
 * point, or 0 when it is not valid UTF-8 (overlong, a surrogate, beyond
 * U+10FFFF, cut short).
 */
size_t utf8_decode(const unsigned char *p, size_t n, uint32_t *cp);

/*
 * The code point at p in a NUL-terminated string and its bytes in
 * *len (at least 1): a byte that starts no well-formed UTF-8 sequence
 * is one character of its own, U+FFFD; the NUL is 0.
 */
uint32_t utf8_next(const unsigned char *p, size_t *len);

/* Code point cp (at most U+10FFFF) as UTF-8 at out, which has room
 * for 4 bytes; the bytes written (1-4), no NUL. */
size_t utf8_put(uint32_t cp, char *out);

/*
 * How a transcript's words are split, in every script eSpeak NG and
 * PocketSphinx read. text_separates_words: whether cp separates words
 * (ASCII space and punctuation, the punctuation, quotation marks and
 * spaces of the other scripts, the bidirectional marks, the byte order
 * mark; not the joiners). text_joins_words: whether cp joins the parts
 * of a word (l'été, dit-il, l’été): the apostrophes (ASCII, U+2019,
 * U+02BC) and hyphens (ASCII, U+2010, U+2011); before and after a word,
 * and alone, they separate. text_is_han: whether cp is a Han character,
 * a word of its own (Chinese and Japanese write no spaces).
 */
int text_separates_words(uint32_t cp);
int text_joins_words(uint32_t cp);
int text_is_han(uint32_t cp);

/* Whether cp is a control character (C0, DEL or C1). */
int text_is_control(uint32_t cp);

/* How many bytes of the n at p are a UTF-8 byte order mark, which an
 * editor may put at the start of a text file: 3, or 0 for none. */
size_t text_bom_len(const char *p, size_t n);

/*
 * s made safe for a terminal: control characters and bytes that are not
 * UTF-8 written as \xNN. malloc'd (NULL on out of memory), owned by the
 * caller; NULL for NULL.
 */
char *text_escape(const char *s);

/* The same into out (size n, n > 0), cut short (at a whole escape) when
 * it does not fit; the length written. */
size_t text_escape_into(const char *s, char *out, size_t n);

/* The ending of an English plural for a count of n: "" for 1, "s" for
 * any other, as in printf("%zu frame%s", n, text_plural(n)). A static
 * string. */
const char *text_plural(long long n);

#endif
