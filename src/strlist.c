/* strlist.c: a growing list of owned strings. */
#include "config.h"

#include "strlist.h"

#include <stdlib.h>
#include <string.h>

#include "vec.h"

int
strlist_add(struct strlist *l, const char *s)
{
	char *copy = NULL;

	if (VEC_GROW(l->v, l->n + 1, l->cap) != 0)
		return -1;
	if (s != NULL && (copy = strdup(s)) == NULL)
		return -1;
	l->v[l->n++] = copy;
	return 0;
}

int
strlist_find(const struct strlist *l, const char *s)
{
	for (size_t k = 0; k < l->n; k++)
		if (l->v[k] != NULL && strcmp(l->v[k], s) == 0)
			return (int)k;
	return -1;
}

void
strlist_clear(struct strlist *l)
{
	for (size_t k = 0; k < l->n; k++)
		free(l->v[k]);
	free(l->v);
	l->v = NULL;
	l->n = l->cap = 0;
}
