/* livephones.c: phones recognised while someone speaks, and their lips. */
#include "config.h"

#include "livephones.h"

#include <errno.h>
#include <math.h>
#include <signal.h>
#include <stdint.h>
#include <stdlib.h>
#include <string.h>
#include <sys/socket.h>
#include <sys/wait.h>
#include <unistd.h>

#include <soxr.h>
#include <sphinxbase/err.h>

#include "child.h"
#include "fileio.h"
#include "libload.h"
#include "phonetic.h"
#include "phonetic-ps.h"
#include "stream.h"
#include "vec.h"

/* PocketSphinx's samples a frame (10 ms at 16 kHz). */
#define FRAME_SAMPLES (PHONETIC_RATE / PHONETIC_FRATE)
/* The most samples one message carries. */
#define MAX_PIECE (1 << 20)

/* A segment as the child sends it: frames from the take's start,
 * [sf, ef] inclusive, and the phone ("SIL" for a pause). */
struct seg_rec {
	int64_t sf, ef;
	char name[12];
};

/* The child's reply: a status (0, or 1 and a message of REPLY_MSG bytes),
 * the samples it has heard, then nfirm new firm segments and ntent
 * tentative ones. */
#define REPLY_MSG 256
struct reply_head {
	int32_t status;
	int32_t nfirm, ntent;
	int64_t heard;
};

/* --- the child: PocketSphinx fed piece by piece ----------------------- */

struct listener {
	ps_decoder_t *ps;
	int out_fd;
	int64_t utt_first;	/* the utterance's first frame in the take */
	int64_t utt_samples;	/* samples of this utterance decoded */
	int64_t firm_end;	/* the last firm segment's last frame, or -1 */
	struct seg_rec *recs;
	size_t cap;
};

static int
reply_error(int fd, const char *msg)
{
	struct reply_head h;
	char m[REPLY_MSG] = "";

	memset(&h, 0, sizeof h);
	h.status = 1;
	snprintf(m, sizeof m, "%s", msg);
	return fd_write_all(fd, &h, sizeof h) != 0 ||
	    fd_write_all(fd, m, sizeof m) != 0 ? -1 : 0;
}

/* The segments after the firm ones into l->recs: the firm ones first
 * (*nfirm, those ending before cutoff, or all when every one is final),
 * the rest after them (*ntent). */
static int
listener_segments(struct listener *l, int64_t cutoff, int final,
    size_t *nfirm, size_t *ntent)
{
	size_t n = 0;
	int64_t firm_end = l->firm_end;

	*nfirm = *ntent = 0;
	for (ps_seg_t *s = ps_seg_iter(l->ps); s != NULL; s = ps_seg_next(s)) {
		const char *w = ps_seg_word(s);
		int sf, ef;
		struct seg_rec *r;

		ps_seg_frames(s, &sf, &ef);
		if (l->utt_first + ef <= l->firm_end)
			continue;
		if (VEC_GROW(l->recs, n + 1, l->cap) != 0) {
			ps_seg_free(s);
			return -1;
		}
		r = &l->recs[n++];
		/* every byte set: the record goes through a pipe whole */
		memset(r, 0, sizeof *r);
		r->sf = l->utt_first + sf;
		r->ef = l->utt_first + ef;
		snprintf(r->name, sizeof r->name, "%s", phonetic_is_pause(w) ?
		    "SIL" : w);
		/* firm ones come first: a segment is firm only when every
		 * one before it is */
		if ((final || r->ef < cutoff) && *ntent == 0) {
			(*nfirm)++;
			firm_end = r->ef;
		} else {
			(*ntent)++;
		}
	}
	l->firm_end = firm_end;
	return 0;
}

static int
listener_reply(struct listener *l, int final)
{
	int64_t heard = l->utt_first * FRAME_SAMPLES + l->utt_samples;
	int64_t cutoff = heard / FRAME_SAMPLES - (int64_t)(LIVE_PHONES_FIRM_S *
	    PHONETIC_FRATE);
	size_t nfirm, ntent;
	struct reply_head h;

	memset(&h, 0, sizeof h);
	if (listener_segments(l, cutoff, final, &nfirm, &ntent) != 0)
		return reply_error(l->out_fd, "out of memory");
	h.status = 0;
	h.nfirm = (int32_t)nfirm;
	h.ntent = (int32_t)ntent;
	h.heard = heard;
	if (fd_write_all(l->out_fd, &h, sizeof h) != 0 ||
	    fd_write_all(l->out_fd, l->recs, (nfirm + ntent) *
	    sizeof *l->recs) != 0)
		return -1;
	return 0;
}

/* Whether the search's newest segment is a pause. */
static int
listener_in_pause(struct listener *l)
{
	int pause = 0;

	for (ps_seg_t *s = ps_seg_iter(l->ps); s != NULL; s = ps_seg_next(s))
		pause = phonetic_is_pause(ps_seg_word(s));
	return pause;
}

static void
child_listen(int in_fd, int out_fd, const char *hmm, const char *dict,
    const char *lm, FILE *log)
{
	struct listener l = { NULL, out_fd, 0, 0, -1, NULL, 0 };
	struct averr e;
	short *buf = NULL;
	size_t cap = 0, carry = 0;
	int32_t n;

	if (libload_pocketsphinx(&e) != 0) {
		reply_error(out_fd, e.msg);
		_exit(1);
	}
	err_set_logfp(log);
	l.ps = phonetic_decoder_new(hmm, dict, lm, 1);
	if (l.ps == NULL || ps_start_utt(l.ps) < 0) {
		reply_error(out_fd, "PocketSphinx could not load the model");
		_exit(1);
	}
	if (listener_reply(&l, 0) != 0)
		_exit(1);
	while (fd_read_all(in_fd, &n, sizeof n) == 0) {
		size_t whole;
		int restart;

		if (n < 0 || n > MAX_PIECE ||
		    VEC_GROW(buf, carry + (size_t)n + 1, cap) != 0) {
			reply_error(out_fd, "out of memory");
			_exit(1);
		}
		if (n > 0 && fd_read_all(in_fd, buf + carry, (size_t)n *
		    sizeof *buf) != 0)
			_exit(1);
		carry += (size_t)n;
		/* whole frames only, so that an utterance begins on one */
		whole = n == 0 ? carry : carry - carry % FRAME_SAMPLES;
		if (whole > 0 && ps_process_raw(l.ps, buf, whole, FALSE,
		    FALSE) < 0) {
			reply_error(out_fd, "PocketSphinx could not decode the "
			    "sound");
			_exit(1);
		}
		l.utt_samples += (int64_t)whole;
		memmove(buf, buf + whole, (carry - whole) * sizeof *buf);
		carry -= whole;
		restart = l.utt_samples >= (int64_t)(2 * LIVE_PHONES_UTT_S *
		    PHONETIC_RATE) || (l.utt_samples >=
		    (int64_t)(LIVE_PHONES_UTT_S * PHONETIC_RATE) &&
		    listener_in_pause(&l));
		if (n > 0 && !restart) {
			if (listener_reply(&l, 0) != 0)
				_exit(1);
			continue;
		}
		/* the end, or a new utterance: this one's phones are final */
		if (ps_end_utt(l.ps) < 0 || listener_reply(&l, 1) != 0)
			_exit(1);
		if (n == 0)
			_exit(0);
		if (ps_start_utt(l.ps) < 0)
			_exit(1);
		l.utt_first += l.utt_samples / FRAME_SAMPLES;
		l.utt_samples = 0;
	}
	_exit(0);
}

/* --- the parent: the phones as spans --------------------------------- */

/* Append one segment to the spans: a pause after a pause lengthens it, a
 * segment that begins inside the last span begins at its end. */
static int
add_span(struct live_phones *lp, const struct seg_rec *r, struct averr *err)
{
	double start = (double)r->sf / PHONETIC_FRATE;
	double end = (double)(r->ef + 1) / PHONETIC_FRATE;
	const char *ph = strcmp(r->name, "SIL") == 0 ? "_" :
	    viseme_arpabet(r->name);
	struct viseme_span *last = lp->nspans > 0 ?
	    &lp->spans[lp->nspans - 1] : NULL;

	if (ph == NULL)
		return averr_set(err, "the recogniser gave '%s', not a phone "
		    "of the viseme table", r->name);
	if (last != NULL && start < last->end)
		start = last->end;
	if (!(end > start))
		return 0;
	if (last != NULL && strcmp(ph, "_") == 0 &&
	    strcmp(last->phoneme, "_") == 0) {
		last->end = end;
		return 0;
	}
	if (VEC_GROW(lp->spans, lp->nspans + 1, lp->spans_cap) != 0)
		return averr_set(err, "out of memory");
	lp->spans[lp->nspans++] = (struct viseme_span){ start, end, ph, 1.0 };
	return 0;
}

/* The RMS amplitude of the spans from first on, from the frames' sums
 * of squares (frames not yet pushed count as silence). */
static int
span_amps(struct live_phones *lp, size_t first, struct averr *err)
{
	size_t frames = lp->pushed / FRAME_SAMPLES;

	if (VEC_GROW(lp->amp, lp->nspans, lp->amp_cap) != 0)
		return averr_set(err, "out of memory");
	for (size_t k = first; k < lp->nspans; k++) {
		size_t a = (size_t)llround(lp->spans[k].start * PHONETIC_FRATE);
		size_t b = (size_t)llround(lp->spans[k].end * PHONETIC_FRATE);
		double ss = 0;

		for (size_t f = a; f < b && f < frames; f++)
			ss += lp->frame_ss[f];
		lp->amp[k] = b > a ? sqrt(ss / (double)((b - a) *
		    FRAME_SAMPLES)) : 0;
	}
	return 0;
}

/* Read the child's reply and bring the spans up to date. */
static int
take_reply(struct live_phones *lp, struct averr *err)
{
	struct reply_head h;
	struct seg_rec r;
	char why[REPLY_MSG];
	size_t first_new;

	if (fd_read_all(lp->from_fd, &h, sizeof h) != 0) {
		phonetic_log_reason(lp->log, why, sizeof why);
		return averr_set(err, "%s: the recogniser stopped%s%s",
		    lp->dir, why[0] ? ": " : "", why);
	}
	if (h.status != 0) {
		if (fd_read_all(lp->from_fd, why, sizeof why) != 0)
			why[0] = '\0';
		why[sizeof why - 1] = '\0';
		return averr_set(err, "%s: %s", lp->dir, why);
	}
	if (h.nfirm < 0 || h.ntent < 0 || h.heard < 0)
		return averr_set(err, "the recogniser's reply is damaged");
	/* back to the firm spans, as they were; the last of them may grow */
	first_new = lp->nfirm > 0 ? lp->nfirm - 1 : 0;
	lp->nspans = lp->nfirm;
	if (lp->nfirm > 0)
		lp->spans[lp->nfirm - 1].end = lp->firm_end;
	for (int32_t k = 0; k < h.nfirm + h.ntent; k++) {
		/* a reply cut short is the recogniser gone in the middle
		 * of it: the same end as between two, its log says why */
		if (fd_read_all(lp->from_fd, &r, sizeof r) != 0) {
			phonetic_log_reason(lp->log, why, sizeof why);
			return averr_set(err, "%s: the recogniser stopped in "
			    "the middle of a reply%s%s", lp->dir, why[0] ?
			    ": " : "", why);
		}
		r.name[sizeof r.name - 1] = '\0';
		if (add_span(lp, &r, err) != 0)
			return -1;
		if (k + 1 == h.nfirm) {
			lp->nfirm = lp->nspans;
			lp->firm_end = lp->nspans > 0 ?
			    lp->spans[lp->nspans - 1].end : 0;
		}
	}
	lp->sent = (size_t)h.heard;
	return span_amps(lp, first_new, err);
}

/*
 * The recogniser's resampler from in_rate to rate Hz into *made. The
 * filter's delay is latency here: minimum phase, and 16-bit quality, as
 * much as the recogniser's 16-bit samples hold (measured from 44.1 kHz:
 * 14 ms of delay, where very high quality's linear phase holds 59).
 */
static int
phones_resampler(double in_rate, double rate, void **made,
    struct averr *err)
{
	return resampler_new(in_rate, rate, SOXR_LQ | SOXR_MINIMUM_PHASE, 0,
	    made, err);
}

int
live_phones_resample_wait(double in_rate, size_t piece, double *median_s,
    struct averr *err)
{
	*median_s = 0;
	if (in_rate == PHONETIC_RATE)
		return 0;
	if (libload_soxr(err) != 0)
		return -1;
	return resampler_piece_wait(phones_resampler, in_rate, PHONETIC_RATE,
	    piece, median_s, err);
}

int
live_phones_open(struct live_phones *lp, const char *model_dir,
    double in_rate, struct averr *err)
{
	char hmm[4096], dict[4096], lm[4096];
	int down[2], up[2];

	memset(lp, 0, sizeof *lp);
	lp->to_fd = lp->from_fd = -1;
	lp->pid = -1;
	lp->in_rate = in_rate;
	snprintf(lp->dir, sizeof lp->dir, "%s", model_dir != NULL ?
	    model_dir : PHONETIC_MODEL_DIR);
	if (phonetic_model_paths(lp->dir, hmm, dict, lm, sizeof hmm, err) != 0)
		return -1;
	if (in_rate != PHONETIC_RATE && (libload_soxr(err) != 0 ||
	    phones_resampler(in_rate, PHONETIC_RATE, &lp->rs, err) != 0))
		return -1;
	lp->log = tmpfile();
	/* a socket down, so that a recogniser gone is an error to write to,
	 * not a SIGPIPE */
	if (lp->log == NULL || socketpair(AF_UNIX, SOCK_STREAM, 0, down) != 0) {
		live_phones_close(lp);
		return averr_set(err, "cannot start the recogniser: %s",
		    strerror(errno));
	}
	if (pipe(up) != 0) {
		close(down[0]);
		close(down[1]);
		live_phones_close(lp);
		return averr_set(err, "cannot start the recogniser: %s",
		    strerror(errno));
	}
	lp->pid = child_fork(SIGKILL, NULL);
	if (lp->pid == 0) {
		close(down[1]);
		close(up[0]);
		child_listen(down[0], up[1], hmm, dict, lm, lp->log);
	}
	close(down[0]);
	close(up[1]);
	lp->to_fd = down[1];
	lp->from_fd = up[0];
	if (lp->pid < 0) {
		averr_set(err, "cannot start the recogniser: %s",
		    strerror(errno));
		live_phones_close(lp);
		return -1;
	}
	/* the model loaded, before the take begins */
	if (take_reply(lp, err) != 0) {
		live_phones_close(lp);
		return -1;
	}
	return 0;
}

/* Send n samples at 16 kHz (n 0: the end) and take the reply. */
static int
send_piece(struct live_phones *lp, const double *x, size_t n,
    struct averr *err)
{
	int32_t len = (int32_t)n;

	if (VEC_GROW(lp->pcm, n + 1, lp->pcm_cap) != 0 ||
	    VEC_GROW(lp->frame_ss, (lp->pushed + n) / FRAME_SAMPLES + 1,
	    lp->frame_ss_cap) != 0)
		return averr_set(err, "out of memory");
	for (size_t i = 0; i < n; i++) {
		size_t f = (lp->pushed + i) / FRAME_SAMPLES;

		if ((lp->pushed + i) % FRAME_SAMPLES == 0)
			lp->frame_ss[f] = 0;
		lp->frame_ss[f] += x[i] * x[i];
	}
	lp->pushed += n;
	for (size_t i = 0; i < n; i++) {
		double v = x[i] * 32767;

		lp->pcm[i] = (short)lround(v > 32767 ? 32767 : v < -32768 ?
		    -32768 : v);
	}
	if (sock_send_all(lp->to_fd, &len, sizeof len) != 0 ||
	    sock_send_all(lp->to_fd, lp->pcm, n * sizeof *lp->pcm) != 0) {
		/* gone: its log says why */
		if (take_reply(lp, err) == 0)
			averr_set(err, "%s: the recogniser stopped", lp->dir);
		return -1;
	}
	return take_reply(lp, err);
}

/* The samples x (NULL: the resampler's tail) at 16 kHz into lp->tmp;
 * their count into *out. */
static int
resample_piece(struct live_phones *lp, const double *x, size_t n,
    size_t *out, struct averr *err)
{
	size_t want = (size_t)ceil((double)n * PHONETIC_RATE / lp->in_rate) +
	    1024, used = 0, got = 0;

	*out = 0;
	for (;;) {
		size_t idone = 0, odone = 0;
		soxr_error_t e;

		if (VEC_GROW(lp->tmp, got + want, lp->tmp_cap) != 0)
			return averr_set(err, "out of memory");
		e = soxr_process(lp->rs, x != NULL ? x + used : NULL, n - used,
		    x != NULL ? &idone : NULL, lp->tmp + got, lp->tmp_cap - got,
		    &odone);
		if (e != NULL)
			return averr_set(err, "cannot resample: %s",
			    soxr_strerror(e));
		used += idone;
		got += odone;
		if ((x != NULL && used >= n && odone < lp->tmp_cap - (got -
		    odone)) || (x == NULL && odone == 0))
			break;
	}
	*out = got;
	return 0;
}

int
live_phones_push(struct live_phones *lp, const double *x, size_t n,
    struct averr *err)
{
	size_t m;

	if (n == 0 || lp->ended)
		return 0;
	if (lp->rs == NULL)
		return send_piece(lp, x, n, err);
	if (resample_piece(lp, x, n, &m, err) != 0)
		return -1;
	return m > 0 ? send_piece(lp, lp->tmp, m, err) : 0;
}

int
live_phones_end(struct live_phones *lp, struct averr *err)
{
	size_t m = 0;

	if (lp->ended)
		return 0;
	lp->ended = 1;
	if (lp->rs != NULL && resample_piece(lp, NULL, 0, &m, err) != 0)
		return -1;
	if (m > 0 && send_piece(lp, lp->tmp, m, err) != 0)
		return -1;
	return send_piece(lp, NULL, 0, err);
}

double
live_phones_heard(const struct live_phones *lp)
{
	return (double)lp->sent / PHONETIC_RATE;
}

int
live_phones_lips(struct live_phones *lp, double time, double scale,
    double p[3], struct averr *err)
{
	size_t lo, hi, nl = 0;
	double loud = 0;

	viseme_window(lp->spans, lp->nspans, time, &lo, &hi);
	if (hi == lo) {
		p[0] = p[1] = p[2] = 0;
		return 0;
	}
	if (VEC_GROW(lp->loud, LIVE_PHONES_LOUD_VOWELS, lp->loud_cap) != 0 ||
	    VEC_GROW(lp->win, hi - lo, lp->win_cap) != 0)
		return averr_set(err, "out of memory");
	/* the loud vowels of the take up to time */
	for (size_t k = hi; k-- > 0 && nl < LIVE_PHONES_LOUD_VOWELS;)
		if (lp->spans[k].end <= time &&
		    viseme_phoneme_is_vowel(lp->spans[k].phoneme))
			lp->loud[nl++] = lp->amp[k];
	if (nl > 0) {
		qsort(lp->loud, nl, sizeof *lp->loud, vec_cmp_double);
		loud = lp->loud[(size_t)ceil(0.9 * (double)nl) - 1];
	}
	for (size_t k = lo; k < hi; k++) {
		lp->win[k - lo] = lp->spans[k];
		if (viseme_phoneme_is_vowel(lp->spans[k].phoneme))
			lp->win[k - lo].effort = viseme_effort(lp->amp[k], loud);
	}
	return viseme_at(lp->win, hi - lo, time, scale, p, err);
}

void
live_phones_close(struct live_phones *lp)
{
	if (lp->to_fd >= 0)
		close(lp->to_fd);
	if (lp->from_fd >= 0)
		close(lp->from_fd);
	if (lp->pid > 0)
		child_kill_wait(lp->pid, NULL);
	if (lp->log != NULL)
		fclose(lp->log);
	if (lp->rs != NULL)
		soxr_delete(lp->rs);
	free(lp->tmp);
	free(lp->pcm);
	free(lp->spans);
	free(lp->frame_ss);
	free(lp->amp);
	free(lp->win);
	free(lp->loud);
	memset(lp, 0, sizeof *lp);
	lp->to_fd = lp->from_fd = -1;
	lp->pid = -1;
}
