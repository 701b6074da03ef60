/* langguess.c: which Latin-script language a transcript reads as, by
 * the function words of each (articles, prepositions, pronouns,
 * conjunctions and the commonest forms of "to be"). */
#include "config.h"

#include "langguess.h"

#include <stdint.h>
#include <stdio.h>
#include <string.h>
#include <strings.h>

#include "text.h"

/* The longest word looked up, in bytes: a longer one is on no list. */
#define WORD_MAX 48

/* A language of the lists and another code eSpeak NG may be given. */
struct lang_list {
	struct langguess_lang lang;
	const char *alias;
};

static const char *const en_words[] = { "the", "a", "an", "and", "or", "but",
	"of", "to", "in", "on", "at", "for", "with", "from", "by", "is", "are",
	"was", "were", "be", "been", "it", "it's", "this", "that", "these",
	"those", "he", "she", "they", "we", "you", "i", "his", "her", "their",
	"our", "not", "what", "which", "who", "while", "over", "have", "has",
	"will", "would", "there", "if", "don't", "as", "do", "no", "so", "my",
	"me", "can", "all", NULL };
static const char *const de_words[] = { "der", "die", "das", "den", "dem",
	"des", "ein", "eine", "einen", "einem", "einer", "und", "oder", "aber",
	"in", "im", "an", "am", "auf", "aus", "mit", "von", "vom", "zu", "zum",
	"zur", "für", "über", "unter", "bei", "nach", "ist", "sind", "war",
	"es", "ich", "du", "er", "sie", "wir", "ihr", "nicht", "auch", "wie",
	"was", "dass", "sich", "noch", "so", "nur", "wenn", "als", NULL };
static const char *const es_words[] = { "el", "la", "los", "las", "un", "una",
	"unos", "unas", "y", "o", "pero", "de", "del", "a", "al", "en", "con",
	"por", "para", "sin", "sobre", "que", "es", "está", "son", "se", "no",
	"lo", "le", "su", "sus", "mi", "yo", "tú", "él", "ella", "nosotros",
	"como", "más", "muy", "este", "esta", "cada", "hay", "también",
	"dónde", "qué", "ya", "me", "te", "si", "porque", "cuando", NULL };
static const char *const fr_words[] = { "le", "la", "les", "l'", "un", "une",
	"des", "du", "de", "d'", "et", "ou", "mais", "à", "au", "aux", "en",
	"dans", "sur", "avec", "pour", "par", "sans", "que", "qu'", "qui",
	"ne", "n'", "pas", "est", "sont", "il", "elle", "ils", "nous", "vous",
	"je", "j'", "on", "ce", "c'", "cette", "son", "sa", "ses", "leur",
	"leurs", "se", "s'", "très", "plus", "lui", "si", "me", "te", "tout",
	"comme", "mon", "ma", NULL };
static const char *const it_words[] = { "il", "lo", "la", "i", "gli", "le",
	"un", "uno", "una", "un'", "l'", "e", "ed", "o", "ma", "di", "del",
	"della", "dei", "degli", "dell'", "da", "dal", "dalla", "a", "al",
	"alla", "all'", "in", "nel", "nella", "sul", "sulla", "con", "per",
	"su", "che", "non", "è", "sono", "si", "mi", "ti", "ci", "io", "lui",
	"lei", "noi", "questo", "questa", "come", "anche", "molto", "più",
	"se", "ne", NULL };
static const char *const pt_words[] = { "o", "a", "os", "as", "um", "uma", "e",
	"ou", "mas", "de", "do", "da", "dos", "das", "em", "no", "na", "nos",
	"nas", "por", "para", "com", "sem", "que", "não", "é", "são", "está",
	"sobre", "se", "ele", "ela", "eu", "nós", "seu", "sua", "muito",
	"mais", "também", "como", "este", "esta", "isso", "ao", "pelo", "pela",
	"me", "te", "já", "quando", "porque", NULL };
static const char *const nl_words[] = { "de", "het", "een", "en", "of", "maar",
	"van", "in", "op", "aan", "met", "voor", "naar", "bij", "uit", "over",
	"door", "om", "is", "zijn", "was", "niet", "ook", "dat", "die", "dit",
	"deze", "ik", "je", "jij", "hij", "zij", "ze", "wij", "we", "er",
	"wat", "als", "nog", "wel", "geen", "heeft", "hebben", "te", NULL };
static const char *const pl_words[] = { "i", "w", "we", "z", "ze", "na", "do",
	"od", "o", "u", "za", "po", "przez", "dla", "bez", "pod", "nad",
	"przy", "że", "się", "nie", "to", "jest", "są", "był", "była", "a",
	"ale", "lub", "czy", "jak", "co", "ten", "ta", "tak", "już", "jego",
	"jej", "ich", "ja", "ty", "on", "ona", "my", "wy", "oni", "mnie",
	"też", "jeszcze", "tylko", NULL };
static const char *const sv_words[] = { "och", "i", "att", "det", "som", "en",
	"ett", "på", "är", "av", "för", "med", "till", "den", "inte", "har",
	"de", "om", "men", "var", "han", "hon", "jag", "du", "vi", "ni", "sig",
	"så", "från", "när", "kan", "ska", "eller", "också", "bara", "vad",
	"hur", "nu", "där", "här", "efter", "vid", "mot", "mig", "dig", "man",
	NULL };
static const char *const fi_words[] = { "ja", "on", "ei", "se", "että", "oli",
	"ovat", "olen", "olet", "hän", "minä", "sinä", "me", "te", "he",
	"tämä", "tuo", "mutta", "tai", "kun", "jos", "niin", "kuin", "myös",
	"vain", "mitä", "mikä", "joka", "jo", "nyt", "sitten", "vielä",
	"kanssa", "ole", "en", "et", "koko", "sen", "sitä", "siitä", "hyvin",
	NULL };
static const char *const cs_words[] = { "a", "i", "v", "ve", "na", "do", "z",
	"ze", "s", "se", "o", "u", "k", "po", "za", "od", "pro", "při", "bez",
	"že", "je", "jsou", "byl", "byla", "to", "ten", "ta", "tak", "jak",
	"ale", "nebo", "co", "když", "jsem", "jsi", "není", "už", "jen",
	"také", "který", "která", "které", "jeho", "její", "já", "ty", "on",
	"ona", "my", "vy", "oni", "jako", "by", NULL };
static const char *const ro_words[] = { "și", "în", "de", "la", "pe", "cu",
	"din", "a", "al", "ale", "o", "un", "nu", "să", "se", "că", "ce",
	"care", "pentru", "este", "sunt", "era", "mai", "dar", "sau", "el",
	"ea", "ei", "ele", "eu", "noi", "voi", "lui", "lor", "acest",
	"această", "foarte", "fost", "au", "am", "ai", "prin", "după", "până",
	"fără", "despre", "doar", NULL };
static const char *const tr_words[] = { "ve", "bir", "bu", "da", "de", "ile",
	"için", "ama", "çok", "daha", "gibi", "kadar", "sonra", "ne", "mi",
	"ki", "o", "ben", "sen", "biz", "siz", "onlar", "var", "yok", "değil",
	"olarak", "olan", "her", "en", "hiç", "ya", "veya", "ise", "bunu",
	"bunun", "onun", "benim", "diye", "göre", "önce", "kendi", NULL };
static const char *const hu_words[] = { "a", "az", "és", "egy", "hogy", "nem",
	"is", "van", "volt", "meg", "de", "ha", "mint", "már", "csak", "még",
	"vagy", "ez", "azt", "ezt", "én", "te", "ő", "mi", "ti", "ők", "ki",
	"minden", "nagyon", "lesz", "sem", "pedig", "után", "alatt", "között",
	"mert", "amikor", "amely", "aki", "itt", "ott", "így", NULL };
static const char *const da_words[] = { "og", "i", "at", "det", "en", "et",
	"den", "er", "på", "til", "med", "som", "af", "for", "de", "ikke",
	"har", "var", "han", "hun", "jeg", "du", "vi", "mig", "dig", "sig",
	"men", "fra", "eller", "hvad", "hvor", "nu", "så", "også", "kan",
	"skal", "vil", "ud", "meget", "noget", "efter", "om", "der", "her",
	NULL };
static const char *const nb_words[] = { "og", "i", "å", "at", "det", "en",
	"et", "ei", "den", "er", "på", "til", "med", "som", "av", "for", "de",
	"ikke", "har", "var", "han", "hun", "jeg", "du", "vi", "meg", "deg",
	"seg", "men", "fra", "eller", "hva", "hvor", "nå", "så", "også", "kan",
	"skal", "vil", "ut", "mye", "noe", "etter", "om", "der", "her", "når",
	NULL };

static const struct lang_list lists[] = {
	{ { "en", "English", en_words }, NULL },
	{ { "de", "German", de_words }, NULL },
	{ { "es", "Spanish", es_words }, NULL },
	{ { "fr", "French", fr_words }, NULL },
	{ { "it", "Italian", it_words }, NULL },
	{ { "pt", "Portuguese", pt_words }, NULL },
	{ { "nl", "Dutch", nl_words }, NULL },
	{ { "pl", "Polish", pl_words }, NULL },
	{ { "sv", "Swedish", sv_words }, NULL },
	{ { "fi", "Finnish", fi_words }, NULL },
	{ { "cs", "Czech", cs_words }, NULL },
	{ { "ro", "Romanian", ro_words }, NULL },
	{ { "tr", "Turkish", tr_words }, NULL },
	{ { "hu", "Hungarian", hu_words }, NULL },
	{ { "da", "Danish", da_words }, NULL },
	{ { "nb", "Norwegian", nb_words }, "no" },
};
#define NLISTS (sizeof lists / sizeof lists[0])

/* The lower-case accented Latin letters as a letter and one combining
 * accent (their canonical decompositions), by accent. */
static const struct {
	uint32_t mark;
	const char *bases;
	uint32_t composed[17];
} compositions[] = {
	{ 0x300, "aeioun", { 0xe0, 0xe8, 0xec, 0xf2, 0xf9, 0x1f9 } },
	{ 0x301, "aeiouyclnrszg", { 0xe1, 0xe9, 0xed, 0xf3, 0xfa, 0xfd,
	    0x107, 0x13a, 0x144, 0x155, 0x15b, 0x17a, 0x1f5 } },
	{ 0x302, "aeioucghjswy", { 0xe2, 0xea, 0xee, 0xf4, 0xfb, 0x109,
	    0x11d, 0x125, 0x135, 0x15d, 0x175, 0x177 } },
	{ 0x303, "anoiu", { 0xe3, 0xf1, 0xf5, 0x129, 0x169 } },
	{ 0x306, "aegiou", { 0x103, 0x115, 0x11f, 0x12d, 0x14f, 0x16d } },
	{ 0x307, "cegzao", { 0x10b, 0x117, 0x121, 0x17c, 0x227, 0x22f } },
	{ 0x308, "aeiouy", { 0xe4, 0xeb, 0xef, 0xf6, 0xfc, 0xff } },
	{ 0x30a, "au", { 0xe5, 0x16f } },
	{ 0x30b, "ou", { 0x151, 0x171 } },
	{ 0x30c, "cdelnrstzaiougkjh", { 0x10d, 0x10f, 0x11b, 0x13e, 0x148,
	    0x159, 0x161, 0x165, 0x17e, 0x1ce, 0x1d0, 0x1d2, 0x1d4, 0x1e7,
	    0x1e9, 0x1f0, 0x21f } },
	{ 0x326, "st", { 0x219, 0x21b } },
	{ 0x327, "cgklnrste", { 0xe7, 0x123, 0x137, 0x13c, 0x146, 0x157,
	    0x15f, 0x163, 0x229 } },
	{ 0x328, "aeiuo", { 0x105, 0x119, 0x12f, 0x173, 0x1eb } },
};

/* The lower case of the Latin letter c (ASCII, Latin-1, Latin
 * Extended-A, Romanian's S and T with a comma); others as they are. */
static uint32_t
lower(uint32_t c)
{
	if ((c >= 'A' && c <= 'Z') || (c >= 0xc0 && c <= 0xde && c != 0xd7))
		return c + 0x20;
	if (c == 0x130)
		return 'i';
	if (c == 0x178)
		return 0xff;
	if (((c >= 0x100 && c <= 0x137) || (c >= 0x14a && c <= 0x177) ||
	    (c >= 0x218 && c <= 0x21b)) && c % 2 == 0)
		return c + 1;
	if (((c >= 0x139 && c <= 0x148) || (c >= 0x179 && c <= 0x17e)) &&
	    c % 2 == 1)
		return c + 1;
	return c;
}

/* The one letter of base (lower case) and the combining accent mark,
 * or 0 when there is none. */
static uint32_t
compose(uint32_t base, uint32_t mark)
{
	for (size_t k = 0; k < sizeof compositions / sizeof compositions[0];
	    k++) {
		const char *at;

		if (compositions[k].mark != mark || base >= 0x80 || base == 0)
			continue;
		at = strchr(compositions[k].bases, (int)base);
		return at != NULL ? compositions[k].composed[at -
		    compositions[k].bases] : 0;
	}
	return 0;
}

int
langguess_fold(const char *s, size_t n, char *out, size_t size)
{
	const unsigned char *p = (const unsigned char *)s;
	size_t at = 0, len, last = 0;
	uint32_t prev = 0;

	while (p < (const unsigned char *)s + n) {
		uint32_t c = lower(utf8_next(p, &len)), one;

		p += len;
		if (c == 0x15f || c == 0x163)
			c = c == 0x15f ? 0x219 : 0x21b;
		if (c == 0x2019 || c == 0x2bc)
			c = '\'';
		if (c >= 0x300 && c <= 0x36f &&
		    (one = compose(prev, c)) != 0) {
			at = last;
			c = one;
		}
		if (at + 4 >= size)
			return 0;
		last = at;
		at += utf8_put(c, out + at);
		prev = c;
	}
	out[at] = '\0';
	return 1;
}

/* Whether the folded word w is on list l. */
static int
on_list(const struct lang_list *l, const char *w)
{
	for (const char *const *p = l->lang.words; *p != NULL; p++)
		if (strcmp(*p, w) == 0)
			return 1;
	return 0;
}

/* Whether the word (folded, w) is on list l: whole, a part between
 * hyphens or after an apostrophe, or a part before an apostrophe with
 * it (the elision "l'" of "l'homme", not "o" of "o'clock"). */
static int
word_on_list(const struct lang_list *l, const char *w)
{
	char part[WORD_MAX + 1];
	const char *p = w;
	size_t all = strlen(w);

	if (on_list(l, w))
		return 1;
	while (*p != '\0') {
		size_t n = strcspn(p, "-'");
		size_t keep = n + (p[n] == '\'');

		memcpy(part, p, keep);
		part[keep] = '\0';
		if (n > 0 && keep < all && on_list(l, part))
			return 1;
		p += n + (p[n] != '\0');
	}
	return 0;
}

/* The next word of text from *p on, folded into w (WORD_MAX + 1
 * bytes; "" when too long to be on a list), *p after it; 0 at the
 * end. Joiners before and after a word separate. */
static int
next_word(const unsigned char **p, char *w)
{
	const unsigned char *start, *end;
	size_t len;

	while (**p != '\0') {
		uint32_t c = utf8_next(*p, &len);

		if (!text_separates_words(c) && !text_joins_words(c))
			break;
		*p += len;
	}
	if (**p == '\0')
		return 0;
	start = end = *p;
	while (**p != '\0') {
		uint32_t c = utf8_next(*p, &len);

		if (text_separates_words(c))
			break;
		*p += len;
		if (!text_joins_words(c))
			end = *p;
	}
	if (!langguess_fold((const char *)start, (size_t)(end - start), w,
	    WORD_MAX + 1))
		w[0] = '\0';
	return 1;
}

/* The list of language code or English name s (its n bytes), or NULL. */
static const struct lang_list *
list_named(const char *s, size_t n)
{
	for (size_t k = 0; k < NLISTS; k++) {
		const struct lang_list *l = &lists[k];

		if ((strlen(l->lang.code) == n &&
		    strncasecmp(l->lang.code, s, n) == 0) ||
		    (l->alias != NULL && strlen(l->alias) == n &&
		    strncasecmp(l->alias, s, n) == 0) ||
		    (strlen(l->lang.name) == n &&
		    strncasecmp(l->lang.name, s, n) == 0))
			return l;
	}
	return NULL;
}

/* The list of eSpeak NG's voice (its language: what comes before a
 * region, a variant or a voice name's qualifier), or NULL. */
static const struct lang_list *
voice_list(const char *voice)
{
	return voice != NULL ? list_named(voice, strcspn(voice, "+-_(")) :
	    NULL;
}

const struct langguess_lang *
langguess_voice(const char *voice)
{
	const struct lang_list *l = voice_list(voice);

	return l != NULL ? &l->lang : NULL;
}

const struct langguess_lang *
langguess_language(size_t k)
{
	return k < NLISTS ? &lists[k].lang : NULL;
}

/* Into sample (size bytes), the first three distinct words of text on
 * list x and not on g, quoted, " ..." after when there are more; how
 * many distinct there are, 4 for more than three. */
static size_t
sample_words(const char *text, const struct lang_list *x,
    const struct lang_list *g, char *sample, size_t size)
{
	const unsigned char *p = (const unsigned char *)text;
	char w[WORD_MAX + 1], seen[3][WORD_MAX + 1];
	size_t n = 0, at = 0;

	sample[0] = '\0';
	while (next_word(&p, w)) {
		size_t k;

		if (w[0] == '\0' || !word_on_list(x, w) || word_on_list(g, w))
			continue;
		for (k = 0; k < n && strcmp(seen[k], w) != 0; k++)
			;
		if (k < n)
			continue;
		if (n == 3) {
			snprintf(sample + at, size - at, " ...");
			return 4;
		}
		memcpy(seen[n++], w, sizeof w);
		at += (size_t)snprintf(sample + at, size - at, "%s'%s'",
		    n > 1 ? ", " : "", w);
	}
	return n;
}

int
langguess_other(const char *text, const char *voice, struct langguess *out)
{
	const struct lang_list *g = voice_list(voice);
	const unsigned char *p = (const unsigned char *)text;
	size_t hits[NLISTS] = { 0 }, back[NLISTS] = { 0 };
	size_t all[NLISTS] = { 0 }, words = 0, best = NLISTS, tie = NLISTS;
	char w[WORD_MAX + 1];

	if (g == NULL || text == NULL)
		return 0;
	while (next_word(&p, w)) {
		int in_g;

		words++;
		if (w[0] == '\0')
			continue;
		in_g = word_on_list(g, w);
		for (size_t k = 0; k < NLISTS; k++) {
			int in_k = &lists[k] != g && word_on_list(&lists[k], w);

			all[k] += (size_t)in_k;
			hits[k] += (size_t)(in_k && !in_g);
			back[k] += (size_t)(in_g && !in_k && &lists[k] != g);
		}
	}
	if (words < LANGGUESS_MIN_WORDS)
		return 0;
	/* The most such words, then the most on the list at all. */
	for (size_t k = 0; k < NLISTS; k++) {
		if (hits[k] < LANGGUESS_MIN_HITS || hits[k] <= 2 * back[k] ||
		    sample_words(text, &lists[k], g, out->sample,
		    sizeof out->sample) < LANGGUESS_MIN_HITS)
			continue;
		if (best == NLISTS || hits[k] > hits[best] || (hits[k] ==
		    hits[best] && all[k] > all[best])) {
			best = k;
			tie = NLISTS;
		} else if (hits[k] == hits[best] && all[k] == all[best] &&
		    tie == NLISTS)
			tie = k;
	}
	if (best == NLISTS)
		return 0;
	out->other = lists[best].lang;
	out->also = tie < NLISTS ? lists[tie].lang :
	    (struct langguess_lang){ NULL, NULL, NULL };
	out->given = g->lang;
	out->words = words;
	out->hits = hits[best];
	out->given_hits = back[best];
	sample_words(text, &lists[best], g, out->sample, sizeof out->sample);
	return 1;
}
