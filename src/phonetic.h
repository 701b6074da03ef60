/* phonetic.h: phones recognised in speech with PocketSphinx, and a lip track from them. */
#ifndef AVANIM_PHONETIC_H
#define AVANIM_PHONETIC_H

#include <stddef.h>

#include "audio.h"
#include "error.h"
#include "matrix.h"
#include "progress.h"
#include "strlist.h"

/* The rate PocketSphinx's en-us model listens at; other rates are
 * resampled to it (libsamplerate, best sinc) before recognition. */
#define PHONETIC_RATE 16000
/* PocketSphinx's frames a second (its -frate). */
#define PHONETIC_FRATE 100
/* The longest transcript, in bytes, and the most words in it. */
#define PHONETIC_MAX_TEXT (4 << 20)
#define PHONETIC_MAX_WORDS 500000

/*
 * How to recognise. model_dir holds the pocketsphinx-en-us layout: the
 * acoustic model en-us/, the dictionary cmudict-en-us.dict and the phone
 * language model en-us-phone.lm.bin; NULL means PHONETIC_MODEL_DIR, the
 * Debian package's. text, when not NULL, is the transcript: its words'
 * pronunciations from the dictionary are aligned to the sound instead
 * of recognising phones freely. progress, when not NULL, is asked a few
 * times a second while the recogniser listens (stage "phones"); when it
 * returns non-zero the recogniser is killed at once and the call fails.
 */
struct phonetic_opts {
	const char *model_dir;
	const char *text;
	progress_fn progress;
	void *progress_ctx;
};

/* One recognised phone: ARPAbet as the dictionary spells it ("AH",
 * "SIL"), [start, end) in seconds from the start of the sound, and the
 * transcript word it belongs to (an index into words, -1 for none). */
struct phonetic_phone {
	double start, end;
	char name[12];
	int word;
};

/* One aligned transcript word, [start, end) in seconds. */
struct phonetic_word {
	double start, end;
	char *text;
};

/*
 * What was recognised, in time order. settings is a JSON object naming
 * the search and every recogniser option that shaped the result;
 * warnings the lines the caller should say, none when the list is
 * empty. The struct owns everything (phonetic_result_free).
 */
struct phonetic_result {
	struct phonetic_phone *phones;
	size_t nphones;
	struct phonetic_word *words;
	size_t nwords;
	char settings[1024];
	struct strlist warnings;
};

/*
 * Recognise the phones of sig. name is the file it came from, for
 * messages. A sound in which nothing is recognised without a transcript
 * (digital silence, room tone) gives one "SIL" over all of it. Fails
 * with a one-line message when the model cannot be loaded, a transcript
 * word is not in the dictionary, the transcript cannot be aligned (no
 * speech is recognised to place its words in), or o->progress asked to
 * stop. PocketSphinx runs in a child process (child_fork: its own
 * process group, killed when avanim dies). Its log goes to a temporary
 * file. out is the caller's to free.
 */
int phonetic_recognise(const struct audio_signal *sig,
    const struct phonetic_opts *o, const char *name,
    struct phonetic_result *out, struct averr *err);

/* Free what r owns and leave it empty. */
void phonetic_result_free(struct phonetic_result *r);

/*
 * Append src to dst with its times moved on by offset seconds and its
 * word indices by dst's word count (one result for several files).
 */
int phonetic_result_append(struct phonetic_result *dst,
    const struct phonetic_result *src, double offset, struct averr *err);

/*
 * The visual track (frames x 3: w, h1, h2) of r at fps, through the
 * viseme table and the coarticulation of viseme_track, scaled by scale
 * (pixels of the target mouth per ECE417 pixel). effort is NULL (every
 * vowel as the table has it) or one factor a phone (viseme_loudness).
 * A vowel of a transcript word of English's weak forms ("and", "was",
 * "of", ...) that opens wider than the schwa is drawn as the schwa.
 * Fails naming a phone the viseme table does not know. out is the
 * caller's.
 */
int phonetic_track(const struct phonetic_result *r, const double *effort,
    size_t frames, double fps, double scale, struct matrix *out,
    struct averr *err);

/*
 * The phonetic track of n signals one after the other, as import wav
 * frames them: signal k's frame count is counts[k] at fps, so its times
 * start at the sum of the counts before it over fps. texts is NULL or
 * one transcript (or NULL) a signal; names name the signals in
 * messages. *all gets every phone, track the frames x 3 track (sum of
 * counts rows) scaled by scale. progress may be NULL (stage "phones"); it
 * can stop the recogniser, as in struct phonetic_opts. The signals
 * without a transcript in which nothing was recognised are the mouth at
 * rest, and all->warnings names them on one line ("a.wav: no speech
 * recognised; the mouth rests throughout"), else it is empty.
 */
int phonetic_signals(const struct audio_signal *sig, size_t n,
    const size_t *counts, const char *const *names, const char *const *texts,
    const char *model_dir, double fps, double scale, progress_fn progress,
    void *progress_ctx, struct phonetic_result *all, struct matrix *track,
    struct averr *err);

/*
 * The transcripts for nfiles sound files from text (one file only) or
 * the file text_file (for one sound file its whole text, for several a
 * line each, in order, blank lines skipped); both NULL gives *texts
 * NULL. (*texts)[k] point into text or *buf; the caller frees *texts
 * and *buf.
 */
int phonetic_load_texts(const char *text, const char *text_file, int nfiles,
    char ***texts, char **buf, struct averr *err);

/* r's phones and words as a JSON array text ("[{...},...]" of objects
 * with phone, start, end and word), malloc'ed; NULL when out of memory. */
char *phonetic_phones_json(const struct phonetic_result *r);

#endif
