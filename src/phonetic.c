/* phonetic.c: phones recognised in speech with PocketSphinx, and a lip track from them. */
#define _DEFAULT_SOURCE	/* MAP_ANONYMOUS */
#include "config.h"

#include "phonetic.h"

#include <ctype.h>
#include <errno.h>
#include <math.h>
#include <poll.h>
#include <pthread.h>
#include <signal.h>
#include <stdatomic.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <strings.h>
#include <sys/mman.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <time.h>
#include <unistd.h>

#include <pocketsphinx.h>
#include <sphinxbase/err.h>
#include <sphinxbase/fsg_model.h>

#include "child.h"
#include "phonetic-ps.h"
#include "fileio.h"
#include "libload.h"
#include "json.h"
#include "strlist.h"
#include "text.h"
#include "vec.h"
#include "viseme.h"


/* The model's files under the model directory. */
int
phonetic_model_paths(const char *dir, char *hmm, char *dict, char *lm,
    size_t size, struct averr *err)
{
	char mdef[4200];
	struct stat sb;

	snprintf(hmm, size, "%s/en-us", dir);
	snprintf(dict, size, "%s/cmudict-en-us.dict", dir);
	snprintf(lm, size, "%s/en-us-phone.lm.bin", dir);
	snprintf(mdef, sizeof mdef, "%s/mdef", hmm);
	if (stat(mdef, &sb) != 0 || !S_ISREG(sb.st_mode) ||
	    stat(dict, &sb) != 0 || !S_ISREG(sb.st_mode) ||
	    stat(lm, &sb) != 0 || !S_ISREG(sb.st_mode))
		return averr_set(err, "%s: not a PocketSphinx model (needs "
		    "en-us/mdef, cmudict-en-us.dict and en-us-phone.lm.bin, "
		    "as in the Debian package pocketsphinx-en-us)", dir);
	return 0;
}

/* sig as 16-bit samples at PHONETIC_RATE (resampled when it is not,
 * with the front end's resampler). *out is owned by the caller. */
static int
to_pcm16(const struct audio_signal *sig, short **out, size_t *n,
    struct averr *err)
{
	struct audio_signal rs = { 0, 0, NULL };
	const struct audio_signal *src = sig;
	short *pcm;

	/* At the recogniser's rate already: no copy of the signal in
	 * doubles (8 bytes a sample, 77 MB for 10 minutes) */
	if (sig->rate != PHONETIC_RATE) {
		if (audio_resample(sig, PHONETIC_RATE, &rs, err) != 0)
			return -1;
		src = &rs;
	}
	pcm = malloc((src->n ? src->n : 1) * sizeof *pcm);
	if (pcm == NULL) {
		audio_signal_free(&rs);
		return averr_set(err, "out of memory for %zu samples", src->n);
	}
	for (size_t i = 0; i < src->n; i++) {
		double v = src->x[i] * 32767.0;

		pcm[i] = (short)(v > 32767 ? 32767 : v < -32768 ? -32768 :
		    lrint(v));
	}
	*out = pcm;
	*n = src->n;
	audio_signal_free(&rs);
	return 0;
}

/* Whether c is part of a word of a transcript for the dictionary:
 * letters and digits, the apostrophes, and every other character but
 * the punctuation, spaces and hyphens of every script. */
static int
in_word(uint32_t c)
{
	if (c == '\'' || c == 0x2019 || c == 0x2bc)
		return 1;
	if (c < 0x80)
		return isalnum((int)c) != 0;
	return !text_separates_words(c) && !text_joins_words(c);
}

/* The transcript's words: letters and digits kept, the apostrophes
 * (', U+2019, U+02BC) as the dictionary's ', the other punctuation
 * and spaces of every script (text_separates_words) and the hyphens
 * separators, any other character (UTF-8) kept whole; ASCII letters in
 * lower case when lower is set (for the dictionary), else as typed
 * (for messages). words[k] point into buf, which is rewritten (never
 * longer). */
static size_t
split_words(char *buf, char **words, size_t max, int lower)
{
	size_t n = 0, len;
	char *p = buf, *to = buf;

	for (const char *q = buf; *q != '\0'; q += len) {
		uint32_t c = utf8_next((const unsigned char *)q, &len);

		if (!in_word(c))
			*to++ = ' ';
		else if (c == 0x2019 || c == 0x2bc)
			*to++ = '\'';
		else if (c < 0x80)
			*to++ = lower ? (char)tolower((int)c) : (char)c;
		else {
			memmove(to, q, len);
			to += len;
		}
	}
	*to = '\0';
	while (*p != '\0' && n < max + 1) {
		while (*p == ' ')
			p++;
		if (*p == '\0')
			break;
		words[n < max ? n : max - 1] = p;
		n++;
		while (*p != '\0' && *p != ' ')
			p++;
		if (*p == ' ')
			*p++ = '\0';
	}
	return n;
}

/* A growing array of phones. */
static int
push_phone(struct phonetic_result *r, size_t *cap, double start, double end,
    const char *name, int word, struct averr *err)
{
	struct phonetic_phone *p;

	if (VEC_GROW_FROM(r->phones, r->nphones + 1, *cap, 64) != 0)
		return averr_set(err, "out of memory");
	p = &r->phones[r->nphones++];
	memset(p, 0, sizeof *p);
	p->start = start;
	p->end = end;
	snprintf(p->name, sizeof p->name, "%s", name);
	p->word = word;
	return 0;
}

/* Whether a recogniser token is silence or noise: SIL, <sil>, <s>,
 * </s>, or a filler such as +NSN+. */
int
phonetic_is_pause(const char *w)
{
	return strcmp(w, "SIL") == 0 || w[0] == '<' || w[0] == '+' ||
	    w[0] == '[';
}

/* The most pronunciations of one word the aligner considers (the
 * dictionary's "word", "word(2)", ...). */
#define ALIGN_MAX_PRONS 8

/* Whether a phone of the pronunciation pron starts at p. */
static int
token_start(const char *pron, const char *p)
{
	return !isspace((unsigned char)*p) && (p == pron ||
	    isspace((unsigned char)p[-1]));
}

/* The number of phones of the pronunciation pron. */
static size_t
pron_phones(const char *pron)
{
	size_t n = 0;

	for (const char *p = pron; *p != '\0'; p++)
		n += (size_t)token_start(pron, p);
	return n;
}

/*
 * Every pronunciation the dictionary has for word, in its order ("an",
 * then "an(2)", ...), without repeats, appended to prons. A word that
 * is not in the dictionary adds none.
 */
static int
word_prons(ps_decoder_t *ps, const char *word, struct strlist *prons)
{
	size_t first = prons->n;

	for (int v = 1; v <= ALIGN_MAX_PRONS; v++) {
		char name[1024];
		char *pron;
		int dup = 0;

		if (v > 1 && (size_t)snprintf(name, sizeof name, "%s(%d)",
		    word, v) >= sizeof name)
			break;
		pron = ps_lookup_word(ps, v == 1 ? word : name);
		if (pron == NULL)
			break;
		for (size_t k = first; k < prons->n; k++)
			dup |= strcmp(prons->v[k], pron) == 0;
		if (!dup && strlist_add(prons, pron) != 0) {
			ckd_free(pron);
			return -1;
		}
		ckd_free(pron);
	}
	return 0;
}

/* The dictionary word that stands for phone ph of transcript word k in
 * the grammar, "ph_P_k", added to the dictionary when new. */
static int
phone_word(ps_decoder_t *ps, const char *ph, size_t k, char *w, size_t size,
    struct averr *err)
{
	char *known;

	snprintf(w, size, "ph_%s_%zu", ph, k);
	known = ps_lookup_word(ps, w);
	if (known == NULL && ps_add_word(ps, w, ph, FALSE) < 0)
		return averr_set(err, "the dictionary's phone '%s' is not in "
		    "the acoustic model", ph);
	ckd_free(known);
	return 0;
}

/* Every transcript word's pronunciations into prons[k] (words[k] as
 * the dictionary spells it, typed[k] as typed, for messages); -1 naming
 * the first word the dictionary lacks. */
static int
transcript_prons(ps_decoder_t *ps, char **words, char **typed, size_t nw,
    struct strlist *prons, const char *dict, struct averr *err)
{
	for (size_t k = 0; k < nw; k++) {
		if (word_prons(ps, words[k], &prons[k]) != 0)
			return averr_set(err, "out of memory");
		if (prons[k].n == 0)
			return averr_set(err, "the word '%s' is not in the "
			    "dictionary %s", typed[k], dict);
	}
	return 0;
}

/*
 * Build the alignment grammar for nw transcript words whose
 * pronunciations are prons[0..nw): the words in order, each by any of
 * the dictionary's pronunciations for it (the sound chooses; the
 * transcript says which words were spoken, not how), every phone a
 * dictionary word "ph_P_k" of its own (k the word's index here), with
 * optional silence between words. State k is the boundary before word
 * k; the phones inside a pronunciation get states of their own. With
 * open_end the path may end after any word, or hold none (the sound
 * is a piece of the take, and may end before the words do, or hold
 * none of them).
 */
static int
align_grammar(ps_decoder_t *ps, const struct strlist *prons, size_t nw,
    int open_end, struct averr *err)
{
	size_t nstates = nw + 1, inner = nw + 1;
	fsg_model_t *fsg = NULL;
	int rc = -1;

	for (size_t k = 0; k < nw; k++)
		for (size_t v = 0; v < prons[k].n; v++)
			nstates += pron_phones(prons[k].v[v]) - 1;
	fsg = fsg_model_init("align", ps_get_logmath(ps), 1.0,
	    (int32)nstates);
	if (fsg == NULL)
		return averr_set(err, "out of memory");
	fsg->start_state = 0;
	fsg->final_state = (int32)nw;
	for (size_t k = 0; k < nw; k++) {
		/* Silence may come before a word, never inside one. */
		fsg_model_add_silence(fsg, "<sil>", (int32)k, 1.0);

		for (size_t v = 0; v < prons[k].n; v++) {
			char *pron = strdup(prons[k].v[v]), *save = NULL;
			size_t from = k, left = pron_phones(prons[k].v[v]);

			if (pron == NULL) {
				averr_set(err, "out of memory");
				goto out;
			}
			for (char *t = strtok_r(pron, " \t", &save); t != NULL;
			    t = strtok_r(NULL, " \t", &save)) {
				char w[64];
				size_t to = --left == 0 ? k + 1 : inner++;

				if (phone_word(ps, t, k, w, sizeof w, err) != 0) {
					free(pron);
					goto out;
				}
				fsg_model_trans_add(fsg, (int32)from, (int32)to,
				    0, fsg_model_word_add(fsg, w));
				if (open_end && left == 0 && to != nw)
					fsg_model_trans_add(fsg, (int32)from,
					    (int32)nw, 0, fsg_model_word_add(fsg,
					    w));
				from = to;
			}
			free(pron);
		}
	}
	fsg_model_add_silence(fsg, "<sil>", (int32)nw, 1.0);
	/* a piece may hold no word at all (then there is no hypothesis) */
	if (open_end && nw > 0)
		fsg_model_null_trans_add(fsg, 0, (int32)nw, 0);
	if (ps_set_fsg(ps, "align", fsg) < 0 || ps_set_search(ps,
	    "align") < 0) {
		averr_set(err, "PocketSphinx could not make the alignment "
		    "grammar");
		goto out;
	}
	rc = 0;
out:
	fsg_model_free(fsg);
	return rc;
}

/* The decoder for the options: all-phone search, or none yet (the
 * alignment grammar is set afterwards). */
ps_decoder_t *
phonetic_decoder_new(const char *hmm, const char *dict, const char *lm,
    int allphone)
{
	cmd_ln_t *c;
	ps_decoder_t *ps;

	/* -remove_silence no: PocketSphinx's voice activity detector would
	 * drop the frames it calls silent, and the times of everything after
	 * a pause would move earlier by its length. */
	{
		char *av[] = { "-hmm", (char *)hmm, "-dict", (char *)dict,
		    "-remove_silence", "no", "-fsgusefiller", "no",
		    "-allphone", (char *)lm, "-allphone_ci", "yes", "-beam",
		    ALLPHONE_BEAM, "-pbeam", ALLPHONE_PBEAM, "-lw", ALLPHONE_LW };
		char *align[] = { "-hmm", (char *)hmm, "-dict", (char *)dict,
		    "-remove_silence", "no", "-fsgusefiller", "no", "-beam",
		    ALIGN_BEAM, "-pbeam", ALIGN_BEAM, "-wbeam", ALIGN_BEAM };

		c = allphone ? cmd_ln_parse_r(NULL, ps_args(),
		    (int)(sizeof av / sizeof av[0]), av, TRUE) :
		    cmd_ln_parse_r(NULL, ps_args(),
		    (int)(sizeof align / sizeof align[0]), align, TRUE);
	}
	if (c == NULL)
		return NULL;
	ps = ps_init(c);
	cmd_ln_free_r(c);
	return ps;
}

/* The phone and the transcript word of a grammar word "ph_P_k": P into
 * ph, k as the return value; -1 when w is not one. */
static int
grammar_phone(const char *w, char *ph, size_t size)
{
	const char *us;
	char *end;
	unsigned long k;

	if (strncmp(w, "ph_", 3) != 0 || (us = strrchr(w + 3, '_')) == NULL ||
	    us == w + 3)
		return -1;
	errno = 0;
	k = strtoul(us + 1, &end, 10);
	if (*end != '\0' || end == us + 1 || errno != 0 ||
	    k >= PHONETIC_MAX_WORDS)
		return -1;
	snprintf(ph, size, "%.*s", (int)(us - (w + 3)), w + 3);
	return (int)k;
}

/* Collect the segments of the best path into r; with a transcript
 * (aligning set), each phone with its word. */
static int
collect(ps_decoder_t *ps, int aligning, struct phonetic_result *r,
    struct averr *err)
{
	size_t cap = 0;

	for (ps_seg_t *s = ps_seg_iter(ps); s != NULL; s = ps_seg_next(s)) {
		const char *w = ps_seg_word(s);
		int sf, ef, word = -1;
		char name[sizeof r->phones->name];

		ps_seg_frames(s, &sf, &ef);
		snprintf(name, sizeof name, "%s", phonetic_is_pause(w) ? "SIL" : w);
		if (!phonetic_is_pause(w) && aligning &&
		    (word = grammar_phone(w, name, sizeof name)) < 0) {
			ps_seg_free(s);
			return averr_set(err, "the aligner gave '%s', not a "
			    "phone of the transcript", w);
		}
		/* Two pauses in a row are one. */
		if (word < 0 && strcmp(name, "SIL") == 0 && r->nphones > 0 &&
		    strcmp(r->phones[r->nphones - 1].name, "SIL") == 0) {
			r->phones[r->nphones - 1].end = (double)(ef + 1) /
			    PHONETIC_FRATE;
			continue;
		}
		if (push_phone(r, &cap, (double)sf / PHONETIC_FRATE,
		    (double)(ef + 1) / PHONETIC_FRATE, name, word, err) != 0) {
			ps_seg_free(s);
			return -1;
		}
	}
	return 0;
}

/* Whether the phones r gives word k, from *at on, are one of prons;
 * *at moves past them. */
static int
word_placed(const struct phonetic_result *r, size_t k,
    const struct strlist *prons, size_t *at)
{
	char got[512];
	size_t len = 0;

	got[0] = '\0';
	while (*at < r->nphones && (r->phones[*at].word < 0 ||
	    (size_t)r->phones[*at].word == k)) {
		if (r->phones[*at].word >= 0)
			len += (size_t)snprintf(got + len, len < sizeof got ?
			    sizeof got - len : 0, "%s%s", len ? " " : "",
			    r->phones[*at].name);
		(*at)++;
		if (len >= sizeof got)
			return 0;
	}
	return strlist_find(prons, got) >= 0;
}

/*
 * Whether the path in r spells the transcript: its words in order, each
 * by one whole pronunciation of prons (the decoder gives its best
 * partial path when the grammar's end was not reached). *placed gets
 * the number of words placed before the first that was not.
 */
static int
path_complete(const struct phonetic_result *r, const struct strlist *prons,
    size_t nw, size_t *placed)
{
	size_t at = 0;

	for (*placed = 0; *placed < nw; (*placed)++)
		if (!word_placed(r, *placed, &prons[*placed], &at))
			return 0;
	return at == r->nphones;
}

/* The words' spans from their phones. */
static int
collect_words(struct phonetic_result *r, char **words, size_t nw,
    struct averr *err)
{
	r->words = calloc(nw ? nw : 1, sizeof *r->words);
	if (r->words == NULL)
		return averr_set(err, "out of memory");
	r->nwords = nw;
	for (size_t k = 0; k < nw; k++) {
		r->words[k].text = strdup(words[k]);
		if (r->words[k].text == NULL)
			return averr_set(err, "out of memory");
		r->words[k].start = -1;
	}
	for (size_t p = 0; p < r->nphones; p++) {
		struct phonetic_word *w;

		if (r->phones[p].word < 0)
			continue;
		w = &r->words[r->phones[p].word];
		if (w->start < 0)
			w->start = r->phones[p].start;
		w->end = r->phones[p].end;
	}
	return 0;
}

/* dir as the inside of a JSON string: quotes, backslashes and control
 * characters escaped, cut short to fit out. */
static void
json_inner(const char *dir, char *out, size_t size)
{
	size_t at = 0;

	for (; *dir != '\0' && at + 7 < size; dir++) {
		unsigned char c = (unsigned char)*dir;

		if (c == '"' || c == '\\')
			at += (size_t)snprintf(out + at, size - at, "\\%c", c);
		else if (c < 0x20)
			at += (size_t)snprintf(out + at, size - at, "\\u%04x",
			    c);
		else
			out[at++] = (char)c;
	}
	out[at] = '\0';
}

static void
put_settings(struct phonetic_result *r, const char *path, int allphone,
    size_t nwords, size_t pieces, size_t most)
{
	char dir[512];

	json_inner(path, dir, sizeof dir);
	if (allphone)
		snprintf(r->settings, sizeof r->settings, "{\"recogniser\": "
		    "\"PocketSphinx\", \"search\": \"allphone\", \"remove_silence\": false, \"model\": "
		    "\"%s\", \"hmm\": \"en-us\", \"phone_lm\": "
		    "\"en-us-phone.lm.bin\", \"allphone_ci\": true, \"beam\": "
		    "%s, \"pbeam\": %s, \"lw\": %s, \"rate\": %d, \"frate\": "
		    "%d}", dir, ALLPHONE_BEAM, ALLPHONE_PBEAM, ALLPHONE_LW,
		    PHONETIC_RATE, PHONETIC_FRATE);
	else
		snprintf(r->settings, sizeof r->settings, "{\"recogniser\": "
		    "\"PocketSphinx\", \"search\": \"align\", \"remove_silence\": false, \"model\": "
		    "\"%s\", \"hmm\": \"en-us\", \"dict\": "
		    "\"cmudict-en-us.dict\", \"grammar\": \"the transcript's "
		    "words in order, each by any of the dictionary's "
		    "pronunciations, optional silence between words\", "
		    "\"words\": %zu, \"pieces\": %zu, \"piece_words\": %zu, "
		    "\"piece_s\": %g, \"overlap_s\": %g, \"beam\": %s, "
		    "\"pbeam\": %s, \"wbeam\": %s, \"rate\": %d, "
		    "\"frate\": %d}", dir, nwords, pieces, most, ALIGN_PIECE,
		    ALIGN_OVERLAP, ALIGN_BEAM, ALIGN_BEAM, ALIGN_BEAM,
		    PHONETIC_RATE, PHONETIC_FRATE);
}

/* Whether every sample of sig is a digital zero: no sound at all, which
 * the recogniser would still fill with guessed phones. */
static int
all_zero(const struct audio_signal *sig)
{
	for (size_t k = 0; k < sig->n; k++)
		if (sig->x[k] != 0)
			return 0;
	return 1;
}

/* The phones of a sound with none: one silence over all of it. */
static int
silent_result(const struct audio_signal *sig, struct phonetic_result *out,
    struct averr *err)
{
	out->phones = calloc(1, sizeof *out->phones);
	if (out->phones == NULL)
		return averr_set(err, "out of memory");
	out->nphones = 1;
	out->phones[0].start = 0;
	out->phones[0].end = sig->rate > 0 ? (double)sig->n / sig->rate : 0;
	snprintf(out->phones[0].name, sizeof out->phones[0].name, "SIL");
	out->phones[0].word = -1;
	return 0;
}

/* A phone whose samples are all digital zeros is silence, whatever the
 * recogniser made of it. */
static void
zeros_are_silence(struct phonetic_result *r, const short *pcm, size_t n)
{
	for (size_t k = 0; k < r->nphones; k++) {
		struct phonetic_phone *p = &r->phones[k];
		size_t a = (size_t)(p->start * PHONETIC_RATE);
		size_t b = (size_t)(p->end * PHONETIC_RATE);
		int zero = a < b && b <= n;

		for (size_t i = a; zero && i < b; i++)
			zero = pcm[i] == 0;
		if (zero)
			snprintf(p->name, sizeof p->name, "SIL");
	}
}

/* Whether r has a phone but silence. */
static int
heard(const struct phonetic_result *r)
{
	for (size_t k = 0; k < r->nphones; k++)
		if (strcmp(r->phones[k].name, "SIL") != 0)
			return 1;
	return 0;
}

/*
 * A thread of the recogniser's child that copies, ten times a second,
 * how many frames PocketSphinx's search has placed into the page the
 * parent draws the bar from. The sound is given to the decoder in one
 * call whatever the take's length: in pieces, its cepstral mean would be
 * each piece's running one, not the whole take's, and the phones
 * change. The count is an int that the search only moves on, read while
 * it is written: at worst the bar is a frame behind.
 */
struct watch {
	ps_decoder_t *ps;
	atomic_uint *at_frame;
	pthread_mutex_t lock;
	pthread_cond_t done_cv;
	int done;
};

static void *
watch_frames(void *arg)
{
	struct watch *w = arg;
	struct timespec t;

	pthread_mutex_lock(&w->lock);
	while (!w->done) {
		int n = ps_get_n_frames(w->ps);

		atomic_store(w->at_frame, n > 0 ? (unsigned)n : 0);
		clock_gettime(CLOCK_REALTIME, &t);
		t.tv_nsec += 100000000L;
		if (t.tv_nsec >= 1000000000L) {
			t.tv_sec++;
			t.tv_nsec -= 1000000000L;
		}
		pthread_cond_timedwait(&w->done_cv, &w->lock, &t);
	}
	pthread_mutex_unlock(&w->lock);
	return NULL;
}

/* Decode pcm[0..n) with the search set; its best path (the best partial
 * one when the grammar's end was not reached) into r, which must be
 * empty. *heard_any is 0 when the decoder has no path at all. While it
 * decodes, *at_frame (when not NULL) follows the frames placed. */
static int
decode_piece(ps_decoder_t *ps, const short *pcm, size_t n, int aligning,
    struct phonetic_result *r, int *heard_any, atomic_uint *at_frame,
    const char *name, struct averr *err)
{
	struct watch w = { .ps = ps, .at_frame = at_frame,
	    .lock = PTHREAD_MUTEX_INITIALIZER,
	    .done_cv = PTHREAD_COND_INITIALIZER };
	pthread_t tid;
	int watching, bad;

	if (ps_start_utt(ps) < 0)
		return averr_set(err, "%s: PocketSphinx could not decode the "
		    "sound", name);
	/* no thread, no bar: the sound is decoded all the same */
	watching = at_frame != NULL && pthread_create(&tid, NULL,
	    watch_frames, &w) == 0;
	bad = ps_process_raw(ps, pcm, n, FALSE, TRUE) < 0;
	if (watching) {
		pthread_mutex_lock(&w.lock);
		w.done = 1;
		pthread_cond_signal(&w.done_cv);
		pthread_mutex_unlock(&w.lock);
		pthread_join(tid, NULL);
	}
	if (bad || ps_end_utt(ps) < 0)
		return averr_set(err, "%s: PocketSphinx could not decode the "
		    "sound", name);
	*heard_any = ps_get_hyp(ps, NULL) != NULL;
	if (*heard_any && collect(ps, aligning, r, err) != 0) {
		averr_prefix(err, name);
		return -1;
	}
	return 0;
}

/* Append the phones r->phones[0..n) to out (capacity *cap), their times
 * moved by offset seconds and their words by w0; a pause that follows a
 * pause lengthens it. */
static int
append_phones(struct phonetic_result *out, size_t *cap,
    const struct phonetic_result *r, size_t n, double offset, size_t w0,
    struct averr *err)
{
	for (size_t k = 0; k < n; k++) {
		const struct phonetic_phone *p = &r->phones[k];
		struct phonetic_phone *last = out->nphones > 0 ?
		    &out->phones[out->nphones - 1] : NULL;

		if (p->word < 0 && last != NULL && last->word < 0 &&
		    strcmp(p->name, "SIL") == 0 &&
		    strcmp(last->name, "SIL") == 0) {
			last->end = p->end + offset;
			continue;
		}
		if (push_phone(out, cap, p->start + offset, p->end + offset,
		    p->name, p->word < 0 ? -1 : p->word + (int)w0, err) != 0)
			return -1;
	}
	return 0;
}

/* Whether a phone of a word starts in r by limit (seconds). */
static int
word_by(const struct phonetic_result *r, double limit)
{
	for (size_t i = 0; i < r->nphones && r->phones[i].start <= limit; i++)
		if (r->phones[i].word >= 0)
			return 1;
	return 0;
}

/* Whether the last word r places is word k. */
static int
placed_word(const struct phonetic_result *r, size_t k)
{
	for (size_t i = r->nphones; i-- > 0;)
		if (r->phones[i].word >= 0)
			return (size_t)r->phones[i].word == k;
	return 0;
}

/*
 * Where to end an aligned piece r of a longer take: the index of the
 * first phone not kept, the time (seconds into the piece) the next piece
 * starts at, and in *words the transcript words kept. The cut is at the
 * last pause between words that starts by limit (at its middle), else at
 * the last boundary between two words by limit; 0 when there is none.
 * A pause is cut ALIGN_PAUSE_KEEP seconds in at most (the rest is heard
 * again: the piece's path may have ended before its sound, and taken
 * the speech after its last word for a pause).
 */
static size_t
piece_cut(const struct phonetic_result *r, double limit, double *at,
    size_t *words)
{
	size_t pause = 0, joint = 0;

	for (size_t i = 1; i < r->nphones && r->phones[i].start <= limit;
	    i++) {
		const struct phonetic_phone *p = &r->phones[i], *q = p - 1;

		if (p->word < 0 && q->word >= 0)
			pause = i;
		else if (p->word >= 0 && q->word >= 0 && p->word != q->word)
			joint = i;
	}
	if (pause > 0) {
		const struct phonetic_phone *p = &r->phones[pause];
		double mid = (p->start + p->end) / 2;

		/* on the recogniser's frames */
		if (mid > p->start + ALIGN_PAUSE_KEEP)
			mid = p->start + ALIGN_PAUSE_KEEP;
		mid = floor(mid * PHONETIC_FRATE) / PHONETIC_FRATE;
		*at = mid < p->start ? p->start : mid;
		*words = (size_t)r->phones[pause - 1].word + 1;
		return pause;
	}
	if (joint > 0) {
		*at = r->phones[joint].start;
		*words = (size_t)r->phones[joint - 1].word + 1;
	}
	return joint;
}

/*
 * Align the transcript (nw words, their pronunciations prons) to
 * pcm[0..npcm) into out, piece by piece: PocketSphinx's grammar search
 * costs each frame time in proportion to the grammar's size, so one
 * grammar of a whole chapter over the whole take grows as the square of
 * its length. Each piece hears ALIGN_PIECE seconds with the words that
 * may be said in them (half as many again as the take's rate gives, and
 * more while the grammar runs out) and keeps its path up to a pause by
 * its last ALIGN_OVERLAP seconds, which the next piece hears again; the
 * last piece, up to 1.5 ALIGN_PIECE, is the rest of the take with the
 * rest of the words, to the grammar's end. *pieces and *most get the
 * number of pieces and the most words a grammar had; *at_frame (when not
 * NULL), the samples placed so far, in recogniser frames.
 */
static int
align_pieces(ps_decoder_t *ps, const struct strlist *prons, size_t nw,
    const short *pcm, size_t npcm, const char *name,
    struct phonetic_result *out, size_t *pieces, size_t *most,
    atomic_uint *at_frame, struct averr *err)
{
	const size_t piece = (size_t)(ALIGN_PIECE * PHONETIC_RATE);
	size_t w0 = 0, s0 = 0, cap = 0;

	*pieces = 0;
	*most = 0;
	for (;;) {
		size_t rw = nw - w0, rs = npcm - s0, kw = rw, keep, kept = 0;
		struct phonetic_result r;
		double at = 0;
		int heard_any, last = rs <= piece + piece / 2;

		if (!last)
			kw = (size_t)(1.5 * (double)rw * (double)piece /
			    (double)rs) + 30;
		for (;;) {
			int all = kw >= rw;

			if (all)
				kw = rw;
			memset(&r, 0, sizeof r);
			(*pieces)++;
			if (kw > *most)
				*most = kw;
			if (align_grammar(ps, prons + w0, kw, !last,
			    err) != 0 ||
			    decode_piece(ps, pcm + s0, last ? rs : piece, 1,
			    &r, &heard_any, NULL, name, err) != 0) {
				phonetic_result_free(&r);
				return -1;
			}
			if (last || !placed_word(&r, kw - 1))
				break;
			/* the grammar ran out inside the piece: more words,
			 * or, when it had them all, the rest of the take with
			 * them to the grammar's end */
			phonetic_result_free(&r);
			if (all)
				last = 1;
			kw *= 2;
		}
		if (!heard_any && last) {
			phonetic_result_free(&r);
			return averr_set(err, "%s: the transcript could not be "
			    "aligned to the sound", name);
		}
		if (last) {
			int rc = append_phones(out, &cap, &r, r.nphones,
			    (double)s0 / PHONETIC_RATE, w0, err);

			phonetic_result_free(&r);
			return rc;
		}
		keep = piece_cut(&r, ALIGN_PIECE - ALIGN_OVERLAP, &at, &kept);
		/* no word by the cut, or no path (a long pause, music, which
		 * no word ends): silence up to the cut */
		if (keep == 0 && !word_by(&r, ALIGN_PIECE - ALIGN_OVERLAP)) {
			struct phonetic_phone sil = { 0, ALIGN_PIECE -
			    ALIGN_OVERLAP, "SIL", -1 };
			struct phonetic_result one = { .phones = &sil,
			    .nphones = 1 };

			phonetic_result_free(&r);
			if (append_phones(out, &cap, &one, 1, (double)s0 /
			    PHONETIC_RATE, w0, err) != 0)
				return -1;
			s0 += (size_t)((ALIGN_PIECE - ALIGN_OVERLAP) *
			    PHONETIC_RATE);
			continue;
		}
		if (keep == 0 || kept == 0 || at <= 0) {
			phonetic_result_free(&r);
			return averr_set(err, "%s: the transcript could not be "
			    "aligned to the sound (%zu of its %zu words placed)",
			    name, w0, nw);
		}
		if (append_phones(out, &cap, &r, keep, (double)s0 /
		    PHONETIC_RATE, w0, err) != 0) {
			phonetic_result_free(&r);
			return -1;
		}
		/* the pause cut at its middle: its first half is kept */
		if (r.phones[keep].word < 0 && r.phones[keep].start < at) {
			struct phonetic_result half = r;

			half.phones = &r.phones[keep];
			half.phones->end = at;
			if (append_phones(out, &cap, &half, 1, (double)s0 /
			    PHONETIC_RATE, w0, err) != 0) {
				phonetic_result_free(&r);
				return -1;
			}
		}
		phonetic_result_free(&r);
		s0 += (size_t)lround(at * PHONETIC_FRATE) *
		    (PHONETIC_RATE / PHONETIC_FRATE);
		w0 += kept;
		if (at_frame != NULL)
			atomic_store(at_frame, (unsigned)(s0 /
			    (PHONETIC_RATE / PHONETIC_FRATE)));
	}
}


/* Recognise in this process (the child of phonetic_recognise). */
static int
recognise_here(const struct audio_signal *sig,
    const struct phonetic_opts *o, const char *name,
    struct phonetic_result *out, atomic_uint *at_frame, struct averr *err)
{
	const char *dir = o->model_dir ? o->model_dir : PHONETIC_MODEL_DIR;
	char hmm[4096], dict[4096], lm[4096];
	char *text = NULL, **words = NULL, *typed_text = NULL, **typed = NULL;
	struct strlist *prons = NULL;
	size_t nw = 0, npcm = 0, placed, pieces = 0, most = 0;
	short *pcm = NULL;
	ps_decoder_t *ps = NULL;
	int rc = -1;

	memset(out, 0, sizeof *out);
	if (phonetic_model_paths(dir, hmm, dict, lm, sizeof hmm, err) != 0)
		return -1;
	/* digital silence has no phones to find (a transcript is still
	 * aligned, and fails) */
	if (o->text == NULL && all_zero(sig)) {
		if (silent_result(sig, out, err) != 0)
			return -1;
		put_settings(out, dir, 1, 0, 0, 0);
		return 0;
	}
	if (o->text != NULL) {
		if (strlen(o->text) > PHONETIC_MAX_TEXT)
			return averr_set(err, "the transcript is longer than "
			    "%d bytes", PHONETIC_MAX_TEXT);
		text = strdup(o->text);
		typed_text = strdup(o->text);
		words = calloc(PHONETIC_MAX_WORDS, sizeof *words);
		typed = calloc(PHONETIC_MAX_WORDS, sizeof *typed);
		if (text == NULL || words == NULL || typed_text == NULL ||
		    typed == NULL) {
			averr_set(err, "out of memory");
			goto out;
		}
		nw = split_words(text, words, PHONETIC_MAX_WORDS, 1);
		split_words(typed_text, typed, PHONETIC_MAX_WORDS, 0);
		if (nw == 0 || nw > PHONETIC_MAX_WORDS) {
			averr_set(err, nw ? "the transcript has more than %d "
			    "words" : "the transcript has no words",
			    PHONETIC_MAX_WORDS);
			goto out;
		}
	}
	ps = phonetic_decoder_new(hmm, dict, lm, o->text == NULL);
	if (ps == NULL) {
		averr_set(err, "%s: PocketSphinx could not load the model", dir);
		goto out;
	}
	if (o->text != NULL && (prons = calloc(nw, sizeof *prons)) == NULL) {
		averr_set(err, "out of memory");
		goto out;
	}
	if (o->text != NULL && transcript_prons(ps, words, typed, nw, prons,
	    dict, err) != 0)
		goto out;
	if (to_pcm16(sig, &pcm, &npcm, err) != 0)
		goto out;
	if (o->text != NULL) {
		if (align_pieces(ps, prons, nw, pcm, npcm, name, out, &pieces,
		    &most, at_frame, err) != 0)
			goto out;
	} else {
		int heard_any;

		if (decode_piece(ps, pcm, npcm, 0, out, &heard_any, at_frame,
		    name, err) != 0)
			goto out;
		/* nothing recognised in a take without a transcript (room
		 * tone, noise): the mouth at rest, as for digital silence */
		if (!heard_any) {
			rc = silent_result(sig, out, err);
			goto settle;
		}
	}
	if (o->text != NULL && !path_complete(out, prons, nw, &placed)) {
		averr_set(err, "%s: the transcript could not be aligned to the "
		    "sound (%zu of its %zu words placed)", name, placed, nw);
		goto out;
	}
	zeros_are_silence(out, pcm, npcm);
	if (!heard(out) && o->text != NULL) {
		averr_set(err, "%s: no speech recognised: the transcript's "
		    "words could not be placed", name);
		goto out;
	}
	if (!heard(out)) {
		phonetic_result_free(out);
		rc = silent_result(sig, out, err);
		goto settle;
	}
	if (o->text != NULL && collect_words(out, words, nw, err) != 0)
		goto out;
	rc = 0;
settle:
	if (rc == 0)
		put_settings(out, dir, o->text == NULL, nw, pieces,
		    most);
out:
	if (ps != NULL)
		ps_free(ps);
	free(pcm);
	for (size_t k = 0; prons != NULL && k < nw; k++)
		strlist_clear(&prons[k]);
	free(prons);
	free(words);
	free(text);
	free(typed);
	free(typed_text);
	if (rc != 0)
		phonetic_result_free(out);
	return rc;
}

/* The child's answer: a status (0 result, 1 message), then the result
 * (settings, phones, words with their text) or the message. */
static int
send_answer(int fd, int rc, const struct phonetic_result *r,
    const struct averr *err)
{
	int status = rc == 0 ? 0 : 1;

	if (fd_write_all(fd, &status, sizeof status) != 0)
		return -1;
	if (status != 0)
		return fd_write_all(fd, err->msg, sizeof err->msg);
	if (fd_write_all(fd, r->settings, sizeof r->settings) != 0 ||
	    fd_write_all(fd, &r->nphones, sizeof r->nphones) != 0 ||
	    fd_write_all(fd, r->phones, r->nphones * sizeof *r->phones) != 0 ||
	    fd_write_all(fd, &r->nwords, sizeof r->nwords) != 0)
		return -1;
	for (size_t k = 0; k < r->nwords; k++) {
		size_t len = strlen(r->words[k].text);

		if (fd_write_all(fd, &r->words[k].start, sizeof(double)) != 0 ||
		    fd_write_all(fd, &r->words[k].end, sizeof(double)) != 0 ||
		    fd_write_all(fd, &len, sizeof len) != 0 ||
		    fd_write_all(fd, r->words[k].text, len) != 0)
			return -1;
	}
	return 0;
}

/* Read the child's answer; 1 when it ended without one. */
static int
get_answer(int fd, struct phonetic_result *r, struct averr *err)
{
	int status;

	if (fd_read_all(fd, &status, sizeof status) != 0)
		return 1;
	if (status != 0) {
		if (fd_read_all(fd, err->msg, sizeof err->msg) != 0)
			return 1;
		err->msg[sizeof err->msg - 1] = '\0';
		return -1;
	}
	if (fd_read_all(fd, r->settings, sizeof r->settings) != 0 ||
	    fd_read_all(fd, &r->nphones, sizeof r->nphones) != 0 ||
	    r->nphones > (size_t)1 << 26)
		return 1;
	r->phones = malloc((r->nphones ? r->nphones : 1) * sizeof *r->phones);
	if (r->phones == NULL)
		return averr_set(err, "out of memory");
	if (fd_read_all(fd, r->phones, r->nphones * sizeof *r->phones) != 0 ||
	    fd_read_all(fd, &r->nwords, sizeof r->nwords) != 0 ||
	    r->nwords > PHONETIC_MAX_WORDS)
		return 1;
	r->words = calloc(r->nwords ? r->nwords : 1, sizeof *r->words);
	if (r->words == NULL)
		return averr_set(err, "out of memory");
	for (size_t k = 0; k < r->nwords; k++) {
		size_t len;

		if (fd_read_all(fd, &r->words[k].start, sizeof(double)) != 0 ||
		    fd_read_all(fd, &r->words[k].end, sizeof(double)) != 0 ||
		    fd_read_all(fd, &len, sizeof len) != 0 ||
		    len > PHONETIC_MAX_TEXT)
			return 1;
		r->words[k].text = malloc(len + 1);
		if (r->words[k].text == NULL)
			return averr_set(err, "out of memory");
		if (fd_read_all(fd, r->words[k].text, len) != 0)
			return 1;
		r->words[k].text[len] = '\0';
	}
	return 0;
}

/* The last line of PocketSphinx's log that says what failed, from
 * "FATAL" or "ERROR" on, without its source position. */
void
phonetic_log_reason(FILE *log, char *out, size_t size)
{
	char line[512];

	out[0] = '\0';
	rewind(log);
	while (fgets(line, sizeof line, log) != NULL) {
		char *p = line, *q;

		if (strncmp(line, "FATAL", 5) != 0 &&
		    strncmp(line, "ERROR", 5) != 0)
			continue;
		/* 'ERROR: "file.c", line 12: what' becomes 'what'. */
		q = strstr(p, ": ");
		if (q != NULL && (q = strstr(q + 2, ": ")) != NULL)
			p = q + 2;
		p[strcspn(p, "\n")] = '\0';
		for (q = p; *q != '\0'; q++)
			if ((unsigned char)*q < 0x20 || (unsigned char)*q >= 0x7f)
				*q = '?';
		snprintf(out, size, "%.80s", p);
	}
}

/* Wait until the child's answer begins (or it ended), asking o's progress
 * function a few times a second whether to stop: 1 when it says so. It
 * is told the recogniser frames placed (*heard, which the child moves
 * on; NULL: none yet) of the sound's frames. */
static int
await_answer(int fd, const struct phonetic_opts *o, atomic_uint *heard,
    double frames)
{
	struct pollfd p = { .fd = fd, .events = POLLIN };

	for (;;) {
		/* poll is never restarted after a signal handler, so a stop
		 * signal ends the wait at once, whatever SA_RESTART says */
		int n = poll(&p, 1, 200);

		double done = heard != NULL ? atomic_load(heard) : 0;

		/* in seconds of the sound */
		if (o->progress != NULL && o->progress(o->progress_ctx,
		    frames > 0 ? done / PHONETIC_FRATE : 0, frames > 0 ?
		    frames / PHONETIC_FRATE : 1, "phones") != 0)
			return 1;
		if (n > 0 || (n < 0 && errno != EINTR))
			return 0;
	}
}

int
phonetic_recognise(const struct audio_signal *sig,
    const struct phonetic_opts *o, const char *name,
    struct phonetic_result *out, struct averr *err)
{
	const char *dir = o->model_dir ? o->model_dir : PHONETIC_MODEL_DIR;
	char hmm[4096], dict[4096], lm[4096], why[256];
	FILE *log;
	int fd[2], rc, status;
	pid_t pid;
	atomic_uint *heard;
	double frames = sig->rate > 0 ? (double)sig->n / sig->rate *
	    PHONETIC_FRATE : 0;

	/*
	 * PocketSphinx ends the process on a model it cannot read (its
	 * E_FATAL calls exit), so it runs in a child of its own that sends
	 * the result back through a pipe; its log goes to a temporary file
	 * that only a failure reads.
	 */
	memset(out, 0, sizeof *out);
	if (phonetic_model_paths(dir, hmm, dict, lm, sizeof hmm, err) != 0)
		return -1;
	log = tmpfile();
	if (log == NULL || pipe(fd) != 0) {
		if (log != NULL)
			fclose(log);
		return averr_set(err, "cannot start the recogniser: %s",
		    strerror(errno));
	}
	/* how far the child got, for the progress bar (none without) */
	heard = mmap(NULL, sizeof *heard, PROT_READ | PROT_WRITE, MAP_SHARED |
	    MAP_ANONYMOUS, -1, 0);
	if (heard == MAP_FAILED)
		heard = NULL;
	else
		atomic_init(heard, 0);
	pid = child_fork(SIGKILL, NULL);
	if (pid < 0) {
		close(fd[0]);
		close(fd[1]);
		fclose(log);
		if (heard != NULL)
			munmap(heard, sizeof *heard);
		return averr_set(err, "cannot start the recogniser: %s",
		    strerror(errno));
	}
	if (pid == 0) {
		struct phonetic_result r;
		struct averr e;

		close(fd[0]);
		memset(&e, 0, sizeof e);
		memset(&r, 0, sizeof r);
		rc = libload_pocketsphinx(&e);
		if (rc == 0) {
			err_set_logfp(log);
			rc = recognise_here(sig, o, name, &r, heard,
			    &e);
		}
		rc = send_answer(fd[1], rc, &r, &e);
		phonetic_result_free(&r);
		_exit(rc == 0 ? 0 : 1);
	}
	close(fd[1]);
	rc = await_answer(fd[0], o, heard, frames);
	if (heard != NULL)
		munmap(heard, sizeof *heard);
	if (rc != 0) {
		close(fd[0]);
		child_kill_wait(pid, NULL);
		fclose(log);
		return averr_set(err, "%s: stopped by a signal while the "
		    "recogniser listened; nothing was stored", name);
	}
	rc = get_answer(fd[0], out, err);
	close(fd[0]);
	while (waitpid(pid, &status, 0) < 0 && errno == EINTR)
		;
	if (rc == 1) {
		phonetic_log_reason(log, why, sizeof why);
		averr_set(err, "%s: PocketSphinx could not use the model%s%s",
		    dir, why[0] ? ": " : "", why);
		rc = -1;
	}
	fclose(log);
	if (rc != 0)
		phonetic_result_free(out);
	return rc;
}

void
phonetic_result_free(struct phonetic_result *r)
{
	for (size_t k = 0; k < r->nwords; k++)
		free(r->words[k].text);
	free(r->words);
	free(r->phones);
	strlist_clear(&r->warnings);
	memset(r, 0, sizeof *r);
}

int
phonetic_result_append(struct phonetic_result *dst,
    const struct phonetic_result *src, double offset, struct averr *err)
{
	size_t np = dst->nphones + src->nphones, nw = dst->nwords + src->nwords;
	/* the arrays hold exactly their elements: that is their capacity */
	size_t pcap = dst->nphones, wcap = dst->nwords;
	struct phonetic_phone *p;
	struct phonetic_word *w;

	if (VEC_GROW(dst->phones, np, pcap) != 0 ||
	    VEC_GROW(dst->words, nw, wcap) != 0)
		return averr_set(err, "out of memory");
	p = dst->phones;
	w = dst->words;
	for (size_t k = 0; k < src->nphones; k++) {
		p[dst->nphones + k] = src->phones[k];
		p[dst->nphones + k].start += offset;
		p[dst->nphones + k].end += offset;
		if (src->phones[k].word >= 0)
			p[dst->nphones + k].word += (int)dst->nwords;
	}
	for (size_t k = 0; k < src->nwords; k++) {
		w[dst->nwords + k] = src->words[k];
		w[dst->nwords + k].start += offset;
		w[dst->nwords + k].end += offset;
		w[dst->nwords + k].text = strdup(src->words[k].text);
		if (w[dst->nwords + k].text == NULL) {
			dst->nphones = np;
			dst->nwords += k;
			return averr_set(err, "out of memory");
		}
	}
	dst->nphones = np;
	dst->nwords = nw;
	if (dst->settings[0] == '\0')
		memcpy(dst->settings, src->settings, sizeof dst->settings);
	return 0;
}

/* Whether an ARPAbet phone is a vowel. */
static int
is_vowel(const char *name)
{
	static const char *const vowels[] = { "AA", "AE", "AH", "AO", "AW",
	    "AY", "EH", "ER", "EY", "IH", "IY", "OW", "OY", "UH", "UW" };

	for (size_t v = 0; v < sizeof vowels / sizeof vowels[0]; v++)
		if (strcmp(name, vowels[v]) == 0)
			return 1;
	return 0;
}

/* Whether phone k follows another vowel of the same transcript word. */
static int
later_vowel(const struct phonetic_result *r, size_t k)
{
	int w = r->phones[k].word;

	for (size_t j = k; w >= 0 && j-- > 0 && r->phones[j].word == w;)
		if (is_vowel(r->phones[j].name))
			return 1;
	return 0;
}

/*
 * English words said in their weak form when unstressed, as they mostly
 * are in running speech: the function words of Roach's list (English
 * Phonetics and Phonology, ch. 12, with the few Gimson adds).
 */
static const char *const weak_words[] = {
	"a", "am", "an", "and", "are", "as", "at", "but", "can", "could",
	"do", "does", "for", "from", "had", "has", "have", "her", "his",
	"just", "must", "of", "or", "nor", "shall", "should", "sir", "some",
	"than", "that", "the", "them", "there", "to", "us", "was", "were",
	"would", "your",
};

/* Whether phone k is an open vowel (one opening wider than the schwa)
 * of a transcript word of the weak-form list: its weak form has the
 * schwa ("was" W AA Z is w@z, "and" AE N D @nd); close vowels stay
 * ("his" is Iz, "to" before a vowel tu). */
static int
weak_vowel(const struct phonetic_result *r, size_t k)
{
	static const char *const open_vowels[] = { "AA", "AE", "AH", "AO",
	    "EH", "ER" };
	int w = r->phones[k].word;
	int open = 0;

	if (w < 0 || (size_t)w >= r->nwords || r->words[w].text == NULL)
		return 0;
	for (size_t v = 0; v < sizeof open_vowels / sizeof open_vowels[0]; v++)
		if (strcmp(r->phones[k].name, open_vowels[v]) == 0)
			open = 1;
	if (!open)
		return 0;
	for (size_t j = 0; j < sizeof weak_words / sizeof weak_words[0]; j++)
		if (strcasecmp(r->words[w].text, weak_words[j]) == 0)
			return 1;
	return 0;
}

/* Whether phone k is an R that follows a vowel and comes before none
 * (a pause, a consonant or the end). */
static int
rhotic_glide(const struct phonetic_result *r, size_t k)
{
	return strcmp(r->phones[k].name, "R") == 0 && k > 0 &&
	    is_vowel(r->phones[k - 1].name) && (k + 1 == r->nphones ||
	    !is_vowel(r->phones[k + 1].name));
}

/* r's phones as viseme spans in eSpeak's names, at full effort; *out
 * is malloc'd. */
static int
phone_spans(const struct phonetic_result *r, struct viseme_span **out,
    struct averr *err)
{
	struct viseme_span *spans = malloc((r->nphones ? r->nphones : 1) *
	    sizeof *spans);

	*out = spans;
	if (spans == NULL)
		return averr_set(err, "out of memory");
	for (size_t k = 0; k < r->nphones; k++) {
		const char *ph = viseme_arpabet(r->phones[k].name);

		/* AH after another vowel of its word is a schwa ("seven"). */
		if (strcmp(r->phones[k].name, "AH") == 0 &&
		    later_vowel(r, k))
			ph = "@";
		/* A function word of the transcript is weak, its vowel
		 * the schwa. */
		if (weak_vowel(r, k))
			ph = "@";
		/* An R after a vowel and before none colours that vowel:
		 * a centring glide, as eSpeak writes it ("four" fo@, "rear"
		 * ri@), the jaw still open; before a vowel it is the
		 * consonant ("four of" linking, "right"). */
		if (rhotic_glide(r, k))
			ph = "@";

		if (ph == NULL) {
			free(spans);
			*out = NULL;
			return averr_set(err, "the phone '%s' at %.2f s is not "
			    "in the viseme table", r->phones[k].name,
			    r->phones[k].start);
		}
		spans[k] = (struct viseme_span){ r->phones[k].start,
		    r->phones[k].end, ph, 1.0 };
	}
	return 0;
}

int
phonetic_track(const struct phonetic_result *r, const double *effort,
    size_t frames, double fps, double scale, struct matrix *out,
    struct averr *err)
{
	struct viseme_span *spans;
	int rc;

	if (phone_spans(r, &spans, err) != 0)
		return -1;
	for (size_t k = 0; effort != NULL && k < r->nphones; k++)
		spans[k].effort = effort[k];
	rc = viseme_track(spans, r->nphones, frames, fps, scale, out, err);
	free(spans);
	return rc;
}

/* The efforts of r's phones (one a phone into eff) from sig's loudness
 * (viseme_loudness). */
static int
phone_efforts(const struct phonetic_result *r, const struct audio_signal *sig,
    double *eff, struct averr *err)
{
	struct viseme_span *spans;

	if (phone_spans(r, &spans, err) != 0)
		return -1;
	if (viseme_loudness(spans, r->nphones, sig, err) != 0) {
		free(spans);
		return -1;
	}
	for (size_t k = 0; k < r->nphones; k++)
		eff[k] = spans[k].effort;
	free(spans);
	return 0;
}

char *
phonetic_phones_json(const struct phonetic_result *r)
{
	char *buf = NULL;
	size_t size = 0;
	FILE *fp = open_memstream(&buf, &size);

	if (fp == NULL)
		return NULL;
	fputc('[', fp);
	for (size_t k = 0; k < r->nphones; k++) {
		const struct phonetic_phone *p = &r->phones[k];

		fprintf(fp, "%s{\"phone\": ", k ? ", " : "");
		json_write_string(fp, p->name);
		fprintf(fp, ", \"start\": %.3f, \"end\": %.3f", p->start,
		    p->end);
		if (p->word >= 0 && (size_t)p->word < r->nwords) {
			fputs(", \"word\": ", fp);
			json_write_string(fp, r->words[p->word].text);
		}
		fputc('}', fp);
	}
	fputc(']', fp);
	if (fclose(fp) != 0) {
		free(buf);
		return NULL;
	}
	return buf;
}

/* Into warning (size bytes), or "": the files of the names unheard
 * (nunheard of them) in which nothing was recognised, on one line,
 * those past what the line holds counted. */
static void
unheard_warning(char *warning, size_t size, const char *const *names,
    const size_t *unheard, size_t nunheard)
{
	size_t len = 0, k;

	warning[0] = '\0';
	for (k = 0; k < nunheard && len < size / 2; k++)
		len += (size_t)snprintf(warning + len, size - len, "%s%s",
		    k ? ", " : "", names[unheard[k]]);
	if (nunheard == 0 || len >= size)
		return;
	if (k < nunheard)
		len += (size_t)snprintf(warning + len, size - len, " and %zu "
		    "other files", nunheard - k);
	if (len < size)
		snprintf(warning + len, size - len, ": no speech recognised; "
		    "the mouth rests throughout");
}

int
phonetic_signals(const struct audio_signal *sig, size_t n,
    const size_t *counts, const char *const *names, const char *const *texts,
    const char *model_dir, double fps, double scale, progress_fn progress,
    void *progress_ctx, struct phonetic_result *all, struct matrix *track,
    struct averr *err)
{
	size_t frames = 0, len, ecap = 0, nunheard = 0, *unheard;
	double *eff = NULL;
	char line[AVERR_MAX];
	int rc;

	memset(all, 0, sizeof *all);
	if ((unheard = calloc(n > 0 ? n : 1, sizeof *unheard)) == NULL)
		return averr_set(err, "out of memory");
	for (size_t k = 0; k < n; k++) {
		struct phonetic_opts o = { model_dir, texts ? texts[k] : NULL,
		    progress, progress_ctx };
		struct phonetic_result r;

		if (phonetic_recognise(&sig[k], &o, names[k], &r, err) != 0) {
			free(unheard);
			phonetic_result_free(all);
			return -1;
		}
		/* nothing recognised, no transcript: the mouth at rest, said */
		if (o.text == NULL && !heard(&r))
			unheard[nunheard++] = k;
		if (VEC_GROW(eff, all->nphones + r.nphones, ecap) != 0)
			rc = averr_set(err, "out of memory");
		else if (r.nphones == 0)
			rc = 0;
		else
			rc = phone_efforts(&r, &sig[k], eff + all->nphones,
			    err);
		if (rc == 0)
			rc = phonetic_result_append(all, &r,
			    (double)frames / fps, err);
		phonetic_result_free(&r);
		if (rc != 0) {
			free(unheard);
			free(eff);
			phonetic_result_free(all);
			return -1;
		}
		frames += counts[k];
	}
	unheard_warning(line, sizeof line, names, unheard, nunheard);
	free(unheard);
	rc = line[0] != '\0' && strlist_add(&all->warnings, line) != 0 ?
	    averr_set(err, "out of memory") : 0;
	if (rc == 0)
		rc = phonetic_track(all, eff, frames, fps, scale, track, err);
	free(eff);
	if (rc != 0) {
		phonetic_result_free(all);
		return -1;
	}
	/* The track's own settings join the recogniser's. */
	len = strlen(all->settings);
	if (len > 0 && all->settings[len - 1] == '}')
		snprintf(all->settings + len - 1, sizeof all->settings - len + 1,
		    ", \"fps\": %g, \"scale\": %g, \"visemes\": "
		    "\"avanim-demo(1)\", \"effort\": \"loudness\"}", fps,
		    scale);
	return 0;
}

/* Whether s has a word as split_words finds them. */
static int
has_word(const char *s)
{
	size_t len;

	for (; *s != '\0'; s += len)
		if (in_word(utf8_next((const unsigned char *)s, &len)))
			return 1;
	return 0;
}

int
phonetic_load_texts(const char *text, const char *text_file, int nfiles,
    char ***texts, char **buf, struct averr *err)
{
	struct filebuf fb;
	int n = 0;

	*texts = NULL;
	*buf = NULL;
	if (text == NULL && text_file == NULL)
		return 0;
	*texts = calloc((size_t)nfiles, sizeof **texts);
	if (*texts == NULL)
		return averr_set(err, "out of memory");
	if (text != NULL) {
		if (!has_word(text))
			return averr_set(err, "--text: the transcript has no "
			    "words");
		(*texts)[0] = (char *)text;
		return 0;
	}
	if (filebuf_read(&fb, text_file, PHONETIC_MAX_TEXT, err) != 0)
		return -1;
	*buf = fb.data;
	if (nfiles == 1) {
		if (!has_word(fb.data))
			return averr_set(err, "%s: the transcript has no words",
			    text_file);
		(*texts)[0] = fb.data;
		return 0;
	}
	for (char *save = NULL, *line = strtok_r(fb.data, "\n", &save);
	    line != NULL; line = strtok_r(NULL, "\n", &save)) {
		if (strspn(line, " \t\r") == strlen(line))
			continue;
		if (n < nfiles && !has_word(line))
			return averr_set(err, "%s: the transcript for sound "
			    "file %d has no words", text_file, n + 1);
		if (n < nfiles)
			(*texts)[n] = line;
		n++;
	}
	if (n != nfiles)
		return averr_set(err, "%s: %d %s of words, expected one for "
		    "each of the %d sound files", text_file, n, n == 1 ?
		    "line" : "lines", nfiles);
	return 0;
}

