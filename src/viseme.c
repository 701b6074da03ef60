/* viseme.c: lip-shape targets for phonemes, and a coarticulated track from them. */
#include "config.h"

#include "viseme.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "audio.h"
#include "vec.h"

/*
 * Targets in pixels of the ECE417 mouth, chosen from the shapes its data
 * shows (w -10..5, h1 -10..3, h2 -7..22) and the usual viseme classes of
 * English. The man page avanim-demo(1) lists the same table.
 */
const struct viseme viseme_table[] = {
	{ "rest",		 0.0,  0.0,  0.0, 1.0 },
	{ "bilabial",		-1.0, -3.0, -4.0, 4.0 },
	{ "labiodental",	 0.0,  0.0, -2.0, 3.0 },
	{ "dental",		 1.0,  1.0,  5.0, 0.6 },
	{ "alveolar",		 2.0,  0.5,  3.0, 0.4 },
	{ "postalveolar",	-4.0, -2.0,  4.0, 1.5 },
	{ "velar",		 1.0,  0.5,  6.0, 0.4 },
	{ "glottal",		 0.0,  1.0,  8.0, 0.3 },
	{ "rhotic",		-5.0, -3.0,  4.0, 1.5 },
	{ "labial-glide",	-9.0, -6.0,  1.0, 2.0 },
	{ "palatal-glide",	 3.0,  0.5,  3.0, 0.8 },
	{ "open",		 1.0,  2.5, 20.0, 1.0 },
	{ "open-mid-front",	 3.0,  2.0, 12.0, 1.0 },
	{ "mid-central",	 1.0,  1.0,  8.0, 0.7 },
	{ "open-mid-back",	-5.0, -2.0, 13.0, 1.0 },
	{ "close-front",	 4.0,  1.0,  5.0, 1.0 },
	{ "close-back",		-8.0, -5.0,  4.0, 1.2 },
	{ "neutral-vowel",	 1.0,  1.0,  9.0, 0.8 },
};
const size_t viseme_count = sizeof viseme_table / sizeof viseme_table[0];

enum { V_REST, V_BILABIAL, V_LABIODENTAL, V_DENTAL, V_ALVEOLAR,
    V_POSTALVEOLAR, V_VELAR, V_GLOTTAL, V_RHOTIC, V_LABIAL_GLIDE,
    V_PALATAL_GLIDE, V_OPEN, V_OPEN_MID_FRONT, V_MID_CENTRAL,
    V_OPEN_MID_BACK, V_CLOSE_FRONT, V_CLOSE_BACK, V_NEUTRAL_VOWEL,
    V_NONE = -1 };

/* eSpeak NG's phoneme names, English's and those other languages add
 * (German, Finnish, Hungarian, French, Spanish, ...; avanim(5) lists them
 * with their IPA); a name matches when the phoneme equals it or equals
 * it followed by eSpeak's variant, length and nasal marks (a digit,
 * '[', '#', ';', '\'', ':', '~', '-', '"'), so "aI2" is "aI", "t[" is
 * "t", "y:" is "y" and "A~" is "A". */
static const struct {
	const char *ph;
	int first, second;
} phoneme_map[] = {
	{ "_:", V_REST, V_NONE }, { "_", V_REST, V_NONE },
	{ "p", V_BILABIAL, V_NONE }, { "b", V_BILABIAL, V_NONE },
	{ "m", V_BILABIAL, V_NONE },
	{ "f", V_LABIODENTAL, V_NONE }, { "v", V_LABIODENTAL, V_NONE },
	{ "T", V_DENTAL, V_NONE }, { "D", V_DENTAL, V_NONE },
	{ "tS", V_POSTALVEOLAR, V_NONE }, { "dZ", V_POSTALVEOLAR, V_NONE },
	{ "S", V_POSTALVEOLAR, V_NONE }, { "Z", V_POSTALVEOLAR, V_NONE },
	{ "t", V_ALVEOLAR, V_NONE }, { "d", V_ALVEOLAR, V_NONE },
	{ "n", V_ALVEOLAR, V_NONE }, { "l", V_ALVEOLAR, V_NONE },
	{ "s", V_ALVEOLAR, V_NONE }, { "z", V_ALVEOLAR, V_NONE },
	{ "k", V_VELAR, V_NONE }, { "g", V_VELAR, V_NONE },
	{ "N", V_VELAR, V_NONE }, { "x", V_VELAR, V_NONE },
	{ "h", V_GLOTTAL, V_NONE }, { "?", V_GLOTTAL, V_NONE },
	{ "r", V_RHOTIC, V_NONE }, { "w", V_LABIAL_GLIDE, V_NONE },
	{ "j", V_PALATAL_GLIDE, V_NONE },
	/* Other languages' consonants. */
	{ "pf", V_BILABIAL, V_NONE }, { "ts", V_ALVEOLAR, V_NONE },
	{ "dz", V_ALVEOLAR, V_NONE }, { "tC", V_POSTALVEOLAR, V_NONE },
	{ "ts.", V_POSTALVEOLAR, V_NONE }, { "s.", V_POSTALVEOLAR, V_NONE },
	{ "C", V_VELAR, V_NONE }, { "c", V_VELAR, V_NONE },
	{ "J", V_PALATAL_GLIDE, V_NONE }, { "n^", V_ALVEOLAR, V_NONE },
	{ "l^", V_ALVEOLAR, V_NONE }, { "R", V_VELAR, V_NONE },
	{ "Q", V_VELAR, V_NONE }, { "X", V_VELAR, V_NONE },
	{ "B", V_BILABIAL, V_NONE }, { "F", V_LABIODENTAL, V_NONE },
	{ "pF", V_BILABIAL, V_NONE }, { "p\\", V_BILABIAL, V_NONE },
	{ "d.", V_ALVEOLAR, V_NONE }, { "t.", V_ALVEOLAR, V_NONE },
	{ "n.", V_ALVEOLAR, V_NONE }, { "dH", V_ALVEOLAR, V_NONE },
	{ "t_s\\", V_POSTALVEOLAR, V_NONE }, { "t_s", V_ALVEOLAR, V_NONE },
	{ "d_z\\", V_POSTALVEOLAR, V_NONE }, { "s\\", V_POSTALVEOLAR, V_NONE },
	{ "ts.h", V_POSTALVEOLAR, V_NONE }, { "r`", V_ALVEOLAR, V_NONE },
	{ "**", V_ALVEOLAR, V_NONE }, { "*", V_ALVEOLAR, V_NONE },
	{ "gH", V_VELAR, V_NONE }, { "q", V_VELAR, V_NONE },
	{ "N\\", V_VELAR, V_NONE }, { "H", V_GLOTTAL, V_NONE },
	{ "J^", V_PALATAL_GLIDE, V_NONE }, { ";", V_PALATAL_GLIDE, V_NONE },
	{ "@r", V_RHOTIC, V_NONE },
	{ "ph", V_BILABIAL, V_NONE }, { "th", V_ALVEOLAR, V_NONE },
	{ "kh", V_VELAR, V_NONE }, { "tsh", V_ALVEOLAR, V_NONE },
	{ "tS;h", V_POSTALVEOLAR, V_NONE }, { "l.", V_ALVEOLAR, V_NONE },
	{ "r.", V_ALVEOLAR, V_NONE }, { "z.", V_POSTALVEOLAR, V_NONE },
	{ "n_", V_ALVEOLAR, V_NONE }, { "L", V_ALVEOLAR, V_NONE },
	{ "l/", V_ALVEOLAR, V_NONE }, { "r/", V_RHOTIC, V_NONE },
	{ "j.", V_PALATAL_GLIDE, V_NONE }, { "j/", V_PALATAL_GLIDE, V_NONE },
	{ "w/", V_LABIAL_GLIDE, V_NONE }, { "Q^", V_GLOTTAL, V_NONE },
	{ "L/", V_ALVEOLAR, V_NONE },
	/* Diphthongs glide from the first viseme to the second. */
	{ "aI@", V_OPEN, V_MID_CENTRAL }, { "aU@", V_OPEN, V_MID_CENTRAL },
	{ "aI", V_OPEN, V_CLOSE_FRONT }, { "aU", V_OPEN, V_CLOSE_BACK },
	{ "eI", V_OPEN_MID_FRONT, V_CLOSE_FRONT },
	{ "e@", V_OPEN_MID_FRONT, V_MID_CENTRAL },
	{ "oU", V_OPEN_MID_BACK, V_CLOSE_BACK },
	{ "OI", V_OPEN_MID_BACK, V_CLOSE_FRONT },
	{ "o@", V_OPEN_MID_BACK, V_MID_CENTRAL },
	{ "O@", V_OPEN_MID_BACK, V_MID_CENTRAL },
	{ "i@", V_CLOSE_FRONT, V_MID_CENTRAL },
	{ "U@", V_CLOSE_BACK, V_MID_CENTRAL },
	{ "ai", V_OPEN, V_CLOSE_FRONT }, { "au", V_OPEN, V_CLOSE_BACK },
	{ "ei", V_OPEN_MID_FRONT, V_CLOSE_FRONT },
	{ "&i", V_OPEN_MID_FRONT, V_CLOSE_FRONT },
	{ "oi", V_OPEN_MID_BACK, V_CLOSE_FRONT },
	{ "ou", V_OPEN_MID_BACK, V_CLOSE_BACK },
	{ "ui", V_CLOSE_BACK, V_CLOSE_FRONT },
	{ "uo", V_CLOSE_BACK, V_OPEN_MID_BACK },
	{ "ie", V_CLOSE_FRONT, V_OPEN_MID_FRONT },
	{ "yi", V_CLOSE_BACK, V_CLOSE_FRONT },
	{ "y2", V_CLOSE_BACK, V_OPEN_MID_BACK },
	{ "OY", V_OPEN_MID_BACK, V_CLOSE_BACK },
	{ "UR", V_CLOSE_BACK, V_MID_CENTRAL },
	{ "eU", V_OPEN_MID_FRONT, V_CLOSE_BACK },
	{ "oI", V_OPEN_MID_BACK, V_CLOSE_FRONT },
	{ "yE", V_CLOSE_BACK, V_OPEN_MID_FRONT },
	{ "ja", V_PALATAL_GLIDE, V_OPEN },
	{ "ju", V_PALATAL_GLIDE, V_CLOSE_BACK },
	{ "jo", V_PALATAL_GLIDE, V_OPEN_MID_BACK },
	{ "je", V_PALATAL_GLIDE, V_OPEN_MID_FRONT },
	{ "ong", V_CLOSE_BACK, V_VELAR },
	{ "&y", V_OPEN_MID_FRONT, V_CLOSE_BACK },
	{ "Au", V_OPEN, V_CLOSE_BACK },
	{ "EI", V_OPEN_MID_FRONT, V_CLOSE_FRONT },
	{ "Yi", V_CLOSE_BACK, V_CLOSE_FRONT },
	{ "eu", V_OPEN_MID_FRONT, V_CLOSE_BACK },
	{ "ey", V_OPEN_MID_FRONT, V_CLOSE_BACK },
	{ "iAu", V_CLOSE_FRONT, V_OPEN }, { "iA", V_CLOSE_FRONT, V_OPEN },
	{ "iE", V_CLOSE_FRONT, V_OPEN_MID_FRONT },
	{ "iR", V_CLOSE_FRONT, V_MID_CENTRAL },
	{ "iU", V_CLOSE_FRONT, V_CLOSE_BACK },
	{ "iou", V_CLOSE_FRONT, V_CLOSE_BACK },
	{ "io", V_CLOSE_FRONT, V_OPEN_MID_BACK },
	{ "iu", V_CLOSE_FRONT, V_CLOSE_BACK },
	{ "iy", V_CLOSE_FRONT, V_CLOSE_BACK },
	{ "u@", V_CLOSE_BACK, V_MID_CENTRAL }, { "uA", V_CLOSE_BACK, V_OPEN },
	{ "uI", V_CLOSE_BACK, V_CLOSE_FRONT }, { "uai", V_CLOSE_BACK, V_OPEN },
	{ "ua", V_CLOSE_BACK, V_OPEN }, { "uei", V_CLOSE_BACK, V_CLOSE_FRONT },
	{ "y&", V_CLOSE_BACK, V_OPEN_MID_FRONT },
	{ "y@", V_CLOSE_BACK, V_MID_CENTRAL },
	/* Monophthongs. */
	{ "a", V_OPEN, V_NONE }, { "A:", V_OPEN, V_NONE },
	{ "A@", V_OPEN, V_NONE }, { "0", V_OPEN, V_NONE },
	{ "V", V_OPEN, V_NONE },
	{ "E", V_OPEN_MID_FRONT, V_NONE }, { "e", V_OPEN_MID_FRONT, V_NONE },
	{ "@", V_MID_CENTRAL, V_NONE }, { "3:", V_MID_CENTRAL, V_NONE },
	{ "3", V_MID_CENTRAL, V_NONE }, { "@L", V_MID_CENTRAL, V_NONE },
	{ "O:", V_OPEN_MID_BACK, V_NONE }, { "O", V_OPEN_MID_BACK, V_NONE },
	{ "o", V_OPEN_MID_BACK, V_NONE },
	{ "i:", V_CLOSE_FRONT, V_NONE }, { "i", V_CLOSE_FRONT, V_NONE },
	{ "I", V_CLOSE_FRONT, V_NONE },
	{ "u:", V_CLOSE_BACK, V_NONE }, { "U", V_CLOSE_BACK, V_NONE },
	{ "u", V_CLOSE_BACK, V_NONE },
	/* Other languages' vowels: the front rounded ones round the lips
	 * as their back partners do. */
	{ "&", V_OPEN_MID_FRONT, V_NONE }, { "A", V_OPEN, V_NONE },
	{ "y", V_CLOSE_BACK, V_NONE }, { "Y", V_CLOSE_BACK, V_NONE },
	{ "2", V_OPEN_MID_BACK, V_NONE }, { "9", V_OPEN_MID_BACK, V_NONE },
	{ "W", V_OPEN_MID_BACK, V_NONE }, { "1", V_MID_CENTRAL, V_NONE },
	{ "Yy", V_CLOSE_BACK, V_NONE }, { "yY", V_CLOSE_BACK, V_NONE },
	{ "8", V_MID_CENTRAL, V_NONE }, { "i.", V_MID_CENTRAL, V_NONE },
	{ "E%", V_OPEN_MID_FRONT, V_NONE }, { "I^", V_CLOSE_FRONT, V_NONE },
	{ "a.", V_OPEN, V_NONE }, { "u.", V_CLOSE_BACK, V_NONE },
	{ "a/", V_OPEN, V_NONE }, { "e/", V_OPEN_MID_FRONT, V_NONE },
	{ "o/", V_OPEN_MID_BACK, V_NONE }, { "yu", V_CLOSE_BACK, V_NONE },
};

/* Whether name is ph followed only by variant marks. */
static int
phoneme_matches(const char *name, const char *ph)
{
	size_t n = strlen(ph);

	if (strncmp(name, ph, n) != 0)
		return 0;
	for (const char *p = name + n; *p != '\0'; p++)
		if (!((*p >= '0' && *p <= '9') || *p == '[' || *p == '#' ||
		    *p == ';' || *p == '\'' || *p == ':' || *p == '~' ||
		    *p == '-' || *p == '"'))
			return 0;
	return 1;
}

const struct viseme *
viseme_of(const char *phoneme, const struct viseme **second)
{
	*second = NULL;
	/* Every pause ("_", "_:", "_!", "_|") rests the lips. */
	if (phoneme[0] == '_')
		return &viseme_table[V_REST];
	/* Longest names first: the table lists "aI@" before "aI", "tS"
	 * before "t". */
	for (size_t k = 0; k < sizeof phoneme_map / sizeof phoneme_map[0];
	    k++) {
		if (!phoneme_matches(phoneme, phoneme_map[k].ph))
			continue;
		if (phoneme_map[k].second != V_NONE)
			*second = &viseme_table[phoneme_map[k].second];
		return &viseme_table[phoneme_map[k].first];
	}
	return &viseme_table[V_NEUTRAL_VOWEL];
}

/* CMU's ARPAbet (the 39 phones of cmudict) in eSpeak's names. AH is
 * both the stressed vowel of "but" and the schwa; PocketSphinx's
 * dictionary marks no stress, so it is the mid-open "V". */
static const struct {
	const char *arpa, *espeak;
} arpabet_map[] = {
	{ "SIL", "_" },
	{ "AA", "A:" }, { "AE", "a" }, { "AH", "V" }, { "AO", "O:" },
	{ "AW", "aU" }, { "AY", "aI" }, { "EH", "E" }, { "ER", "3:" },
	{ "EY", "eI" }, { "IH", "I" }, { "IY", "i:" }, { "OW", "oU" },
	{ "OY", "OI" }, { "UH", "U" }, { "UW", "u:" },
	{ "B", "b" }, { "CH", "tS" }, { "D", "d" }, { "DH", "D" },
	{ "F", "f" }, { "G", "g" }, { "HH", "h" }, { "JH", "dZ" },
	{ "K", "k" }, { "L", "l" }, { "M", "m" }, { "N", "n" },
	{ "NG", "N" }, { "P", "p" }, { "R", "r" }, { "S", "s" },
	{ "SH", "S" }, { "T", "t" }, { "TH", "T" }, { "V", "v" },
	{ "W", "w" }, { "Y", "j" }, { "Z", "z" }, { "ZH", "Z" },
};

const char *
viseme_arpabet(const char *phone)
{
	char base[8];
	size_t n = 0;

	/* Stress marks ("AH0", "EY1") are dropped. */
	while (phone[n] != '\0' && !(phone[n] >= '0' && phone[n] <= '9') &&
	    n + 1 < sizeof base) {
		base[n] = phone[n];
		n++;
	}
	base[n] = '\0';
	for (size_t k = 0; k < sizeof arpabet_map / sizeof arpabet_map[0];
	    k++)
		if (strcmp(base, arpabet_map[k].arpa) == 0)
			return arpabet_map[k].espeak;
	return NULL;
}

/* Whether v is one of the table's vowels (its entries from "open" on). */
static int
viseme_is_vowel(const struct viseme *v)
{
	return v >= &viseme_table[V_OPEN];
}

int
viseme_phoneme_is_vowel(const char *phoneme)
{
	const struct viseme *second;

	return viseme_is_vowel(viseme_of(phoneme, &second));
}

double
viseme_effort(double rms, double loud)
{
	double e;

	if (!(loud > 0))
		return 1;
	e = sqrt(rms / loud);
	return e < 0.5 ? 0.5 : e > 1 ? 1 : e;
}

/* The RMS amplitude of sig over [start, end) seconds, 0 outside it. */
static double
span_rms(const struct audio_signal *sig, double start, double end)
{
	double a = start * sig->rate, b = end * sig->rate, ss = 0;
	size_t i0, i1;

	if (a < 0)
		a = 0;
	if (b > (double)sig->n)
		b = (double)sig->n;
	if (!(b > a))
		return 0;
	i0 = (size_t)a;
	i1 = (size_t)b;
	for (size_t i = i0; i < i1; i++)
		ss += sig->x[i] * sig->x[i];
	return i1 > i0 ? sqrt(ss / (double)(i1 - i0)) : 0;
}

int
viseme_loudness(struct viseme_span *spans, size_t n,
    const struct audio_signal *sig, struct averr *err)
{
	double *amp = malloc((n ? n : 1) * sizeof *amp), loud;
	size_t nv = 0;

	if (amp == NULL)
		return averr_set(err, "out of memory");
	for (size_t k = 0; k < n; k++) {
		const struct viseme *second;

		spans[k].effort = 1;
		if (viseme_is_vowel(viseme_of(spans[k].phoneme, &second)))
			amp[nv++] = span_rms(sig, spans[k].start, spans[k].end);
	}
	if (nv == 0) {
		free(amp);
		return 0;
	}
	qsort(amp, nv, sizeof *amp, vec_cmp_double);
	/* the 90th percentile by nearest rank */
	loud = amp[(size_t)ceil(0.9 * (double)nv) - 1];
	free(amp);
	if (!(loud > 0))
		return 0;
	for (size_t k = 0; k < n; k++) {
		const struct viseme *second;

		if (!viseme_is_vowel(viseme_of(spans[k].phoneme, &second)))
			continue;
		spans[k].effort = viseme_effort(span_rms(sig, spans[k].start,
		    spans[k].end), loud);
	}
	return 0;
}

/* One target with its span and weight. */
struct target {
	double start, end;
	const struct viseme *v;
	double effort;
};

/* The coarticulation's decay length, s, and the neutral mouth's weight. */
#define DECAY_S 0.035
#define REST_WEIGHT 0.02

/* The targets of spans[0..n-1] into tg (room for 2 n): a diphthong is
 * two, 55 % and 45 % of its span. Returns how many. */
static size_t
span_targets(const struct viseme_span *spans, size_t n, struct target *tg)
{
	size_t nt = 0;

	for (size_t k = 0; k < n; k++) {
		const struct viseme *second, *v = viseme_of(spans[k].phoneme,
		    &second);
		double mid = spans[k].start + 0.55 * (spans[k].end -
		    spans[k].start);
		double e = spans[k].effort;

		if (second == NULL) {
			tg[nt++] = (struct target){ spans[k].start,
			    spans[k].end, v, e };
		} else {
			tg[nt++] = (struct target){ spans[k].start, mid, v, e };
			tg[nt++] = (struct target){ mid, spans[k].end, second,
			    e };
		}
	}
	return nt;
}

/* The lips at time (s) from the targets tg[*first..nt-1], in time
 * order, into p (scaled); *first moves past the targets too early to
 * matter at this time or later ones. */
static void
targets_at(const struct target *tg, size_t nt, size_t *first, double time,
    double scale, double p[3])
{
	double sw = REST_WEIGHT, sx[3] = { 0, 0, 0 };

	/* Targets more than 12 decay lengths away weigh < 1e-5 of their
	 * dominance: skip them (spans are in time order). */
	while (*first < nt && tg[*first].end < time - 12 * DECAY_S)
		(*first)++;
	for (size_t k = *first; k < nt; k++) {
		double len = tg[k].end - tg[k].start;
		double c = 0.5 * (tg[k].start + tg[k].end);
		double d = fabs(time - c) - 0.25 * len;
		double wgt;

		if (tg[k].start > time + 12 * DECAY_S)
			break;
		wgt = tg[k].v->dominance * (d > 0 ? exp(-d / DECAY_S) : 1.0);
		sw += wgt;
		sx[0] += wgt * tg[k].effort * tg[k].v->w;
		sx[1] += wgt * tg[k].effort * tg[k].v->h1;
		sx[2] += wgt * tg[k].effort * tg[k].v->h2;
	}
	for (int j = 0; j < 3; j++)
		p[j] = scale * sx[j] / sw;
}

int
viseme_track(const struct viseme_span *spans, size_t n, size_t frames,
    double fps, double scale, struct matrix *out, struct averr *err)
{
	struct target *tg;
	size_t nt, first = 0;

	if (matrix_init(out, frames, 3, err) != 0)
		return -1;
	tg = malloc((2 * n + 1) * sizeof *tg);
	if (tg == NULL) {
		matrix_free(out);
		return averr_set(err, "out of memory");
	}
	nt = span_targets(spans, n, tg);
	for (size_t t = 0; t < frames; t++)
		targets_at(tg, nt, &first, ((double)t + 0.5) / fps, scale,
		    &MATRIX_AT(out, t, 0));
	free(tg);
	return 0;
}

void
viseme_window(const struct viseme_span *spans, size_t n, double time,
    size_t *first, size_t *last)
{
	size_t lo = 0, hi = n;

	/* the first span that can reach time: ends are in time order */
	while (lo < hi) {
		size_t mid = lo + (hi - lo) / 2;

		if (spans[mid].end < time - 12 * DECAY_S)
			lo = mid + 1;
		else
			hi = mid;
	}
	hi = lo;
	while (hi < n && spans[hi].start <= time + 12 * DECAY_S)
		hi++;
	*first = lo;
	*last = hi;
}

int
viseme_at(const struct viseme_span *spans, size_t n, double time,
    double scale, double p[3], struct averr *err)
{
	size_t lo, hi, nt, first = 0;
	struct target *tg;

	if (n == 0) {
		/* nothing heard yet: the neutral mouth */
		p[0] = p[1] = p[2] = 0;
		return 0;
	}
	viseme_window(spans, n, time, &lo, &hi);
	tg = malloc((2 * (hi - lo) + 1) * sizeof *tg);
	if (tg == NULL)
		return averr_set(err, "out of memory");
	nt = span_targets(spans + lo, hi - lo, tg);
	targets_at(tg, nt, &first, time, scale, p);
	free(tg);
	return 0;
}
