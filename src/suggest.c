/* suggest.c: the nearest of some names to a mistyped one. */
#include "config.h"

#include "suggest.h"

#include <stdint.h>
#include <stdio.h>
#include <string.h>

size_t
suggest_distance(const char *a, const char *b)
{
	/* three rows of the optimal-string-alignment table */
	size_t row[3][SUGGEST_MAX + 2];
	size_t la = strlen(a), lb = strlen(b);

	if (la > SUGGEST_MAX || lb > SUGGEST_MAX)
		return SIZE_MAX;
	for (size_t j = 0; j <= lb; j++)
		row[0][j] = j;
	for (size_t i = 1; i <= la; i++) {
		size_t *cur = row[i % 3], *up = row[(i - 1) % 3];
		size_t *up2 = row[(i + 1) % 3];

		cur[0] = i;
		for (size_t j = 1; j <= lb; j++) {
			size_t cost = a[i - 1] != b[j - 1];
			size_t d = up[j - 1] + cost;

			if (up[j] + 1 < d)
				d = up[j] + 1;
			if (cur[j - 1] + 1 < d)
				d = cur[j - 1] + 1;
			if (i > 1 && j > 1 && a[i - 1] == b[j - 2] &&
			    a[i - 2] == b[j - 1] && up2[j - 2] + 1 < d)
				d = up2[j - 2] + 1;
			cur[j] = d;
		}
	}
	return row[la % 3][lb];
}

void
suggest_init(struct suggest *s, const char *word)
{
	s->word = word;
	s->best[0] = '\0';
	s->dist = SIZE_MAX;
}

/* One of a and b begins the other, and the shorter is 3 or more long. */
static int
prefix_of(const char *a, const char *b)
{
	size_t la = strlen(a), lb = strlen(b);
	size_t n = la < lb ? la : lb;

	return n >= 3 && strncmp(a, b, n) == 0;
}

void
suggest_offer(struct suggest *s, const char *candidate)
{
	size_t len = strlen(s->word);
	size_t most = len / 3 > 1 ? len / 3 : 1;
	size_t d;

	if (strcmp(candidate, s->word) == 0 || strlen(candidate) > SUGGEST_MAX)
		return;
	d = suggest_distance(s->word, candidate);
	if (d > most && prefix_of(s->word, candidate))
		d = most;
	if (d > most || d >= s->dist)
		return;
	s->dist = d;
	snprintf(s->best, sizeof s->best, "%s", candidate);
}

const char *
suggest_best(const struct suggest *s)
{
	return s->best[0] != '\0' ? s->best : NULL;
}
