/* strlist.c: a growing list of owned strings. */
#include "config.h"

#include "strlist.h"

#include <stdlib.h>
#include <string.h>

#include "vec.h"

int
strlist_add(struct strlist *l, const char *s)
{
	char *copy;

	if (VEC_GROW(l->v, l->n + 1, l->cap) != 0)
		return -1;
	if ((copy = strdup(s)) == NULL)
		return -1;
	l->v[l->n++] = copy;
	return 0;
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
