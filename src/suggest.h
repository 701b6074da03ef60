/* suggest.h: the nearest of some names to a mistyped one, for "did you
 * mean ...?" in error messages. */
#ifndef AVANIM_SUGGEST_H
#define AVANIM_SUGGEST_H

#include <stddef.h>

/* The longest name considered; longer ones are never suggested. */
#define SUGGEST_MAX 255

/* The nearest candidate offered so far to word. */
struct suggest {
	const char *word;		/* borrowed */
	char best[SUGGEST_MAX + 1];	/* "" while none is near enough */
	size_t dist;
};

/* The edit distance of a and b: insertions, deletions, substitutions and
 * swaps of two neighbours each count 1 (SIZE_MAX when either is longer
 * than SUGGEST_MAX). */
size_t suggest_distance(const char *a, const char *b);

/* Start looking for the name nearest to word. */
void suggest_init(struct suggest *s, const char *word);

/* Consider candidate: kept when it is nearer to the word than those
 * before and near enough to be what was meant (a distance of at most a
 * third of the word's length, at least 1, or one of the two begins the
 * other and is at least 3 characters long). */
void suggest_offer(struct suggest *s, const char *candidate);

/* The nearest candidate, or NULL when none was near enough. */
const char *suggest_best(const struct suggest *s);

#endif
