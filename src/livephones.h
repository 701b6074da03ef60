/* livephones.h: phones recognised while someone speaks (PocketSphinx's
 * all-phone search fed as the sound comes), and the lip track they give
 * a frame at a time. */
#ifndef AVANIM_LIVEPHONES_H
#define AVANIM_LIVEPHONES_H

#include <stddef.h>
#include <stdio.h>
#include <sys/types.h>

#include "error.h"
#include "viseme.h"

/* Phones that ended this long before the newest sound the recogniser
 * heard are taken as they are: later sound no longer changes them. */
#define LIVE_PHONES_FIRM_S 1.0

/* An utterance is ended, and a new one begun, at a pause once it is this
 * long, and wherever it is once it is twice as long, so that the
 * recogniser's memory stays bounded however long a take. */
#define LIVE_PHONES_UTT_S 30.0

/* The vowels, the latest, whose loudness sets a take's loud vowels. */
#define LIVE_PHONES_LOUD_VOWELS 200

/*
 * A recogniser listening to one take. The samples go to a child process
 * running PocketSphinx (its own process group, dying with avanim; its
 * log in a temporary file a failure reads) at the model's 16 kHz, each
 * piece answered before the next is sent, so the phones depend on the
 * samples alone, never on timing. spans are the phones as viseme spans
 * (pauses in a row one pause, every effort 1): the firm ones first
 * (nfirm of them), then the search's best guess for the newest second.
 */
struct live_phones {
	pid_t pid;
	int to_fd, from_fd;
	FILE *log;
	char dir[1024];		/* the model, for messages */
	void *rs;		/* soxr to 16 kHz, NULL when the input is */
	double in_rate;
	double *tmp;
	size_t tmp_cap;
	short *pcm;
	size_t pcm_cap;
	struct viseme_span *spans;
	size_t nspans, spans_cap;
	size_t nfirm;		/* spans that are firm */
	double firm_end;	/* the last firm span's own end, s */
	size_t sent;		/* samples at 16 kHz the recogniser has had */
	int ended;
	/* loudness: each 10 ms frame's sum of squares, each span's RMS */
	double *frame_ss;
	size_t frame_ss_cap, pushed;
	double *amp;
	size_t amp_cap;
	/* lips' working copies */
	struct viseme_span *win;
	size_t win_cap;
	double *loud;
	size_t loud_cap;
};

/* How long the recogniser's resampler keeps sound at in_rate Hz that
 * comes in pieces of piece samples (resampler_piece_wait), into
 * *median_s: 0 at the recogniser's own rate. */
int live_phones_resample_wait(double in_rate, size_t piece, double *median_s,
    struct averr *err);

/*
 * Start the recogniser with the model in model_dir (NULL: the Debian
 * package's, as phonetic_recognise) for samples at in_rate Hz; returns
 * once the model is loaded, or -1 saying why it could not be.
 */
int live_phones_open(struct live_phones *lp, const char *model_dir,
    double in_rate, struct averr *err);

/* The next n mono samples (full scale [-1, 1]): heard, and the phones
 * brought up to date. */
int live_phones_push(struct live_phones *lp, const double *x, size_t n,
    struct averr *err);

/* The take ended: the rest of the sound heard and every phone final. */
int live_phones_end(struct live_phones *lp, struct averr *err);

/* Seconds of the take the phones have heard (the input's time less what
 * the resampler still holds). */
double live_phones_heard(const struct live_phones *lp);

/*
 * The lips at time (seconds from the take's start) from the phones as
 * they are now, scaled by scale, into p: the viseme table and the
 * coarticulation of the phonetic track (viseme_at), each vowel opening by
 * its loudness as the phonetic track's do (viseme_effort), against the
 * loud vowels of the take so far: the 90th percentile of the RMS of the
 * last LIVE_PHONES_LOUD_VOWELS vowels that ended by time (none yet: as
 * the table has it).
 */
int live_phones_lips(struct live_phones *lp, double time, double scale,
    double p[3], struct averr *err);

/* Stop the recogniser and free what lp holds. */
void live_phones_close(struct live_phones *lp);

#endif
