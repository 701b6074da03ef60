/* strlist.h: a growing list of owned strings. */
#ifndef AVANIM_STRLIST_H
#define AVANIM_STRLIST_H

#include <stddef.h>

/* The strings v[0..n-1], each malloc'd and owned by the list, or NULL
 * where an entry holds no name; v is NULL while the list is empty. Zero
 * it (STRLIST_INIT) before the first use. */
struct strlist {
	char **v;
	size_t n, cap;
};

#define STRLIST_INIT { NULL, 0, 0 }

/* Append a copy of s, or a NULL entry ("no name") when s is NULL, so
 * that lists kept side by side stay aligned; 0, or -1 when out of memory
 * (the list unchanged). */
int strlist_add(struct strlist *l, const char *s);

/* The index of the first string equal to s (not NULL), or -1; NULL
 * entries never match. */
int strlist_find(const struct strlist *l, const char *s);

/* Free every string and the array; the list is empty again. */
void strlist_clear(struct strlist *l);

#endif
