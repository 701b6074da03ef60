/* langguess.h: which Latin-script language a transcript reads as, by
 * its most frequent function words. */
#ifndef AVANIM_LANGGUESS_H
#define AVANIM_LANGGUESS_H

#include <stddef.h>

/* A transcript of fewer words is never said to be in another language. */
#define LANGGUESS_MIN_WORDS 4
/* The least words of the other language's list (and not of the given
 * one's) for a guess. */
#define LANGGUESS_MIN_HITS 3

/* A language of the lists: its ISO 639-1 code ("nb" for Norwegian,
 * as eSpeak NG names its voice), its English name and its function
 * words (articles, prepositions, pronouns, conjunctions, the commonest
 * forms of "to be"), lower-case NFC UTF-8, each its own fold
 * (langguess_fold), NULL-terminated. */
struct langguess_lang {
	const char *code;
	const char *name;
	const char *const *words;
};

/* What langguess_other found: the language the transcript reads as
 * (other; also another as likely, or all NULL) and the given
 * one, the transcript's words, how many of them are on the other's
 * list and not on the given one's (hits) and the reverse (given_hits),
 * and the first three distinct such words of the other language, each
 * quoted, comma-separated, " ..." after when there are more ("'el',
 * 'que', 'la' ..."). */
struct langguess {
	struct langguess_lang other, also, given;
	size_t words, hits, given_hits;
	char sample[200];
};

/*
 * The language of the lists eSpeak NG's voice (a code as "de",
 * "pt-br", "en-us+m3", or a voice's name as "German") speaks, or NULL
 * when the lists have none for it (a script other than Latin, or a
 * language they lack). The strings are static.
 */
const struct langguess_lang *langguess_voice(const char *voice);

/* The k-th language of the lists (from 0), static, or NULL past the
 * last. */
const struct langguess_lang *langguess_language(size_t k);

/*
 * The n bytes at s as the lists' words are written, into out (size
 * bytes, NUL-terminated): lower case, a Latin letter and a combining
 * accent as the one accented letter, S and T with a cedilla as
 * Romanian's with a comma, U+2019 and U+02BC as the ASCII apostrophe.
 * 1, or 0 when it does not fit.
 */
int langguess_fold(const char *s, size_t n, char *out, size_t size);

/*
 * Whether text (UTF-8, NUL-terminated), given as in the language of
 * voice, reads as another: its words are lower-cased, put in NFC for
 * the Latin letters of the lists (a letter and a combining accent as
 * the one accented letter) and looked up whole, each part between
 * hyphens, and the parts before and after an elision's apostrophe
 * ("l'" and "homme" of "l'homme"; U+2019 is an apostrophe). Another
 * language X is the guess when, of the transcript's words, at least
 * LANGGUESS_MIN_WORDS in all, at least LANGGUESS_MIN_HITS are on X's
 * list and not on the given language's, as many distinct ones, and
 * more than twice as many as the reverse; of several, the one with the
 * most such words, then with the most words on its list at all, and
 * the next such as also on a tie. 1 and *out filled when so; 0 when
 * not, or when langguess_voice knows no language for voice. Allocates
 * nothing.
 */
int langguess_other(const char *text, const char *voice,
    struct langguess *out);

#endif
