/* live.c: a run's mouth from sound as it comes. */
#define _GNU_SOURCE	/* F_SETPIPE_SZ */
#include "config.h"

#include "live.h"

#include <errno.h>
#include <fcntl.h>
#include <limits.h>
#include <math.h>
#include <poll.h>
#include <pthread.h>
#include <signal.h>
#include <stdarg.h>
#include <stdatomic.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/ioctl.h>
#include <sys/stat.h>
#include <termios.h>
#include <unistd.h>

#include "audio.h"
#include "cues.h"
#include "face-load.h"
#include "face.h"
#include "featureset.h"
#include "frame.h"
#include "fileio.h"
#include "import.h"
#include "livephones.h"
#include "livetrack.h"
#include "model.h"
#include "mouth.h"
#include "outfile.h"
#include "phonetic.h"
#include "progress.h"
#include "rig.h"
#include "run.h"
#include "store.h"
#include "store-face.h"
#include "store-set.h"
#include "stream.h"
#include "termview.h"
#include "text.h"
#include "vec.h"
#include "vmc.h"
#include "y4m.h"

/* Latency histogram: bins of 0.1 ms up to 2 s, then of 10 ms up to
 * 302 s (the rest in the last), as long as the queue and the pipe can
 * keep a frame from a reader. */
#define LAT_FINE 20000
#define LAT_BINS (LAT_FINE + 30000)

/* How often the end of a take looks at what a reader has read, ms. */
#define LIVE_CHECK_MS 10

/* How long the end of a take waits for a reader that stalls, s. */
#define LIVE_DRAIN_S 3.0
/* A sound card that gives no sound this long is warned of (once, until
 * sound comes again); the take goes on. */
#define LIVE_SILENT_S 3.0

/* The store is written at most this often during a take, s. */
#define RECORD_EVERY 1.0

/* Bytes waiting for standard output: up to OUTQ_MAX (with at least one
 * frame). A frame that does not fit is dropped, so a slow reader costs
 * frames, never more memory. */
#define OUTQ_MAX ((size_t)2 << 20)
struct outq {
	int fd;
	char *buf;
	size_t len, off, cap;
	int nonblock, old_flags;
	size_t last;		/* the last frame's bytes */
	int lines;		/* a frame is a line */
	/* a pipe tells how much of what was written its reader has not
	 * read (FIONREAD): a frame counts once it is read, else once it
	 * is written */
	int reads;
	double seen;		/* ms: when the pipe was last looked at */
	/* the frames queued, each counted into lat once it is read */
	size_t *lat;		/* the take's histogram (borrowed) */
	uint64_t put, sent;	/* bytes queued, bytes written, ever */
	struct qframe {
		uint64_t end;	/* put once its last byte was queued */
		double base;	/* latency ms less progress_now() ms */
		double out;	/* ms: when its last byte was written */
	} *fr;
	size_t fr_head, fr_n, fr_cap;
	size_t fr_out;		/* of them, the first fr_out are written */
};

/* How a take's provenance begins: what tells a take live recorded,
 * which a take of the same name replaces, from any other set. */
#define TAKE_PROVENANCE "live take: "

/* What a write of the take keeps: the first frames of the take, and
 * the buffers that hold them (read only while the write runs). */
struct rec_snap {
	size_t frames;		/* frames made */
	size_t n;		/* samples read */
	const unsigned char *pcm;
	const double *rows, *energy, *track;
};

/* Buffers outgrown while a write reads them, freed once it is done. */
#define REC_RETIRED 64

/* A take being kept in the store. Each write is made by a thread of its
 * own, so that a store that is slow to write (a long take is written
 * whole each time) or locked by another writer never holds up the
 * sound and the frames; while it runs the take goes on growing, into
 * new buffers when it must, the old ones kept for the write. */
struct recorder {
	struct store *st;
	const char *name;
	double rate;		/* of the samples */
	unsigned char *pcm;	/* every sample so far, 16-bit little-endian */
	size_t n, cap;		/* samples, and the room for them */
	double *rows, *energy, *track;
	size_t frames, rows_cap, energy_cap, track_cap;
	double last;		/* progress_now() of the last write's start */
	size_t stored;		/* frames in the store */
	/* the write running, if any */
	int writing;
	pthread_t thread;
	struct rec_snap snap;
	atomic_int done;
	int job_rc;
	size_t job_stored;
	struct averr job_err;
	void *retired[REC_RETIRED];
	int nretired;
	int existed;		/* a set of the name was in the store */
	/* the stop signals a write waiting on a locked store outlasts:
	 * -1 during the take, then the one that ended it (1) or none */
	atomic_int cancel_past;
};

/* When a piece of sound came: the samples read up to its end, and the
 * time. The ring reaches back past any frame still to be made: the
 * resampler holds tens of milliseconds, a piece is about ten. */
#define PIECE_RING 1024
struct piece_time {
	size_t end;
	double at;
};

/* Everything a take holds. */
struct take {
	const struct live_opts *o;
	struct store *st;
	struct model model;
	struct audio_opts ao;
	struct livein in;
	int in_open;
	struct stream_fe fe;
	int fe_open;
	struct live_track lt;
	int lt_open;
	/* with o->phones, the recogniser instead of lt */
	struct live_phones lp;
	int lp_open;
	size_t rows_made;	/* rows the stream made */
	size_t next_frame;	/* the next frame to give out */
	double input_s;		/* seconds of sound read */
	int dims;		/* values a row */
	double heard;		/* progress_now() when the card last gave
				 * sound (or capture began) */
	int silent_warned;	/* since then */
	struct frontend fe_desc;	/* how the rows are made */
	struct outq q;
	/* drawing: Y4M and the terminal */
	struct face face;
	struct rig rig;
	struct frame_maker fm;
	int fm_open;
	struct y4m_writer y4m;
	FILE *y4m_fp;
	char *y4m_mem;
	size_t y4m_cap;
	char *term;
	int term_clear;		/* the screen to clear before the next frame */
	size_t frame_bytes;	/* a frame's bytes out, at most */
	size_t missed;		/* Y4M frames dropped, not yet made up for */
	int cols, rows;
	int tty;		/* /dev/tty for keys, or -1 */
	struct termios tty_old;
	int tty_raw;
	/* measures */
	struct piece_time pieces[PIECE_RING];	/* the newest pieces read */
	size_t npieces;		/* pieces read */
	size_t *lat;
	double lookahead_ms;
	double fps;
	double *row;
	struct recorder rec;
	int recording;
	size_t samples;
	size_t frames;
	char cue;
	double cue_scale;	/* the shapes', visemes' and Live2D's scale */
	char *line;		/* a JSON line being made */
	size_t line_cap;
	double level;
	/* with LIVE_OUT_VMC, the receiver's socket */
	struct vmc_sender vmc;
	int vmc_open;
};

/* --- standard output ------------------------------------------------- */

/* A frame's latency (ms) into the histogram lat. */
static void
hist_add(size_t *lat, double ms)
{
	long b = ms < LAT_FINE / 10 ? lround(ms * 10) :
	    LAT_FINE + lround((ms - LAT_FINE / 10) / 10);

	if (b < 0)
		b = 0;
	if (b >= LAT_BINS)
		b = LAT_BINS - 1;
	lat[b]++;
}

/* A bin's latency, ms. */
static double
hist_ms(size_t b)
{
	return b < LAT_FINE ? (double)b / 10 :
	    LAT_FINE / 10 + (double)(b - LAT_FINE) * 10;
}

/* Of the bytes written, how many the reader has read: all, unless the
 * pipe says some wait in it. Bytes that were in the pipe before live's
 * are read first, so those of live's read are those written less those
 * waiting (another writer's bytes written since count as live's). */
static uint64_t
outq_got(struct outq *q)
{
	int waiting;

	if (!q->reads)
		return q->sent;
	if (ioctl(q->fd, FIONREAD, &waiting) != 0 || waiting < 0) {
		/* the pipe no longer says: as written, from now on */
		q->reads = 0;
		return q->sent;
	}
	return (uint64_t)waiting < q->sent ? q->sent - (uint64_t)waiting : 0;
}

/* The frames whose last byte has just been written: when. */
static void
outq_stamp(struct outq *q)
{
	double now = -1;

	while (q->fr_out < q->fr_n &&
	    q->fr[(q->fr_head + q->fr_out) % q->fr_cap].end <= q->sent) {
		if (now < 0)
			now = progress_now() * 1000;
		q->fr[(q->fr_head + q->fr_out) % q->fr_cap].out = now;
		q->fr_out++;
	}
}

/* The frames queued that the reader has read by now (all: every one,
 * those not read counted as late as now), into the histogram. A frame
 * read counts as late as the last time it was seen unread: when it was
 * written, or the last look at the pipe since, which is at most one
 * look (one pass of live's loop) before the reader read it. */
static void
outq_count(struct outq *q, int all)
{
	double now = progress_now() * 1000;
	uint64_t got = 0;

	if (!all && q->fr_out > 0)
		got = outq_got(q);
	while (q->fr_n > 0 && (all || (q->fr_out > 0 &&
	    q->fr[q->fr_head].end <= got))) {
		const struct qframe *f = &q->fr[q->fr_head];

		hist_add(q->lat, f->base + (all ? now : f->out > q->seen ?
		    f->out : q->seen));
		q->fr_head = (q->fr_head + 1) % q->fr_cap;
		q->fr_n--;
		if (q->fr_out > 0)
			q->fr_out--;
	}
	q->seen = now;
}

/* How much of what waits one write gives: for lines, whole lines of at
 * most PIPE_BUF bytes together (a line longer alone), which a pipe takes
 * whole or not at all, so that a reader never holds part of a line when
 * live gives up on it; else all. */
static size_t
outq_piece(const struct outq *q)
{
	size_t n = q->len - q->off, cut = 0;

	if (!q->lines)
		return n;
	for (size_t i = 0; i < n && (i < PIPE_BUF || cut == 0); i++)
		if (q->buf[q->off + i] == '\n')
			cut = i + 1;
	return cut > 0 ? cut : n;
}

/* Write what waits, and count the frames read; 0 (all or some
 * written), 1 the reader is gone (EPIPE), -1 an error. */
static int
outq_flush(struct outq *q, struct averr *err)
{
	while (q->off < q->len) {
		ssize_t w = write(q->fd, q->buf + q->off, outq_piece(q));

		if (w < 0 && (errno == EAGAIN || errno == EWOULDBLOCK))
			break;
		if (w < 0 && errno == EINTR)
			continue;
		if (w < 0 && errno == EPIPE)
			return 1;
		if (w < 0)
			return averr_set(err, "standard output: %s",
			    strerror(errno));
		q->off += (size_t)w;
		q->sent += (uint64_t)w;
		outq_stamp(q);
	}
	if (q->off == q->len)
		q->off = q->len = 0;
	outq_count(q, 0);
	return 0;
}

/* Whether a frame of n bytes fits behind what waits. */
static int
outq_fits(const struct outq *q, size_t n)
{
	return q->off == q->len || q->len - q->off + n <= OUTQ_MAX;
}

/* Queue one frame's bytes unless they do not fit (then *dropped grows);
 * its latency lat ms as it is made (< 0: bytes that are no frame of
 * their own) goes into the histogram once the frame is written, later by
 * the time it waited, or now when it is dropped. 0, 1 for EPIPE, -1. */
static int
outq_put(struct outq *q, const char *b, size_t n, double lat,
    size_t *dropped, struct averr *err)
{
	int r;

	if (q->off < q->len && (r = outq_flush(q, err)) != 0)
		return r;
	if (!outq_fits(q, n)) {
		(*dropped)++;
		if (lat >= 0)
			hist_add(q->lat, lat);
		return 0;
	}
	if (lat >= 0 && q->fr_n == q->fr_cap) {
		/* the ring, unrolled into a larger one */
		size_t cap = q->fr_cap ? q->fr_cap * 2 : 64;
		struct qframe *fr = malloc(cap * sizeof *fr);

		if (fr == NULL)
			return averr_set(err, "out of memory");
		for (size_t i = 0; i < q->fr_n; i++)
			fr[i] = q->fr[(q->fr_head + i) % q->fr_cap];
		free(q->fr);
		q->fr = fr;
		q->fr_cap = cap;
		q->fr_head = 0;
	}
	if (q->off > 0) {
		memmove(q->buf, q->buf + q->off, q->len - q->off);
		q->len -= q->off;
		q->off = 0;
	}
	if (VEC_GROW(q->buf, q->len + n, q->cap) != 0)
		return averr_set(err, "out of memory");
	memcpy(q->buf + q->len, b, n);
	q->len += n;
	q->last = n;
	q->put += n;
	if (lat >= 0) {
		q->fr[(q->fr_head + q->fr_n) % q->fr_cap] = (struct qframe){
		    q->put, lat - progress_now() * 1000, -1 };
		q->fr_n++;
	}
	return outq_flush(q, err);
}

/* The frames still queued: lines of JSON, else whole frames of the
 * last frame's size. */
static size_t
outq_frames(const struct outq *q)
{
	size_t n = 0;

	if (q->off == q->len)
		return 0;
	if (q->lines || q->last == 0) {
		for (size_t i = q->off; i < q->len; i++)
			n += q->buf[i] == '\n';
		return n;
	}
	return (q->len - q->off + q->last - 1) / q->last;
}

/* Wait until everything queued is written and, where the pipe tells,
 * read, stop says so, the reader is gone, or wait seconds have passed:
 * then what is not written counts as dropped, and what is not read as
 * late as then. */
static int
outq_drain(struct outq *q, int (*stopped)(void), double wait,
    size_t *dropped, struct averr *err)
{
	double until = progress_now() + wait;

	while (q->off < q->len || (q->reads && q->fr_n > 0)) {
		/* room for more, or the reader gone; else a look at what
		 * it has read every LIVE_CHECK_MS */
		struct pollfd p = { q->fd, q->off < q->len ? POLLOUT : 0, 0 };
		int r;

		if ((stopped != NULL && stopped()) || progress_now() > until) {
			*dropped += outq_frames(q);
			q->off = q->len = 0;
			outq_count(q, 1);
			return 0;
		}
		if ((r = poll(&p, 1, LIVE_CHECK_MS)) < 0 && errno != EINTR)
			return averr_set(err, "standard output: %s",
			    strerror(errno));
		if (r > 0 && q->off == q->len &&
		    (p.revents & (POLLERR | POLLHUP))) {
			/* the reader has gone: what it left is as late as
			 * now */
			outq_count(q, 1);
			return 0;
		}
		if ((r = outq_flush(q, err)) != 0)
			return r;
	}
	return 0;
}

/* --- the terminal ----------------------------------------------------- */

static void
term_size(struct take *t)
{
	struct winsize ws;

	t->cols = 80;
	t->rows = 24;
	if (ioctl(STDOUT_FILENO, TIOCGWINSZ, &ws) == 0 && ws.ws_col > 0 &&
	    ws.ws_row > 0) {
		t->cols = ws.ws_col;
		t->rows = ws.ws_row;
	}
}

/* Clearing the screen, before the first frame of a new size. */
#define TERM_CLEAR "\033[2J"

/* The terminal's size now: a frame's room for it, and the screen
 * cleared before the next frame when it has changed, so that the view
 * follows a resized window (a frame of the old width would wrap). */
static int
term_follow(struct take *t, struct averr *err)
{
	int cols = t->cols, rows = t->rows, first = t->term == NULL;
	size_t need;
	char *b;

	term_size(t);
	if (!first && t->cols == cols && t->rows == rows)
		return 0;
	need = termview_max(t->cols, t->rows) + sizeof TERM_CLEAR;
	if ((b = realloc(t->term, need)) == NULL)
		return averr_set(err, "out of memory");
	t->term = b;
	t->frame_bytes = need;
	/* the first frame's screen is cleared as the view opens */
	t->term_clear = !first;
	return 0;
}

/* Keys from /dev/tty, without echo or waiting for a line. */
static void
term_keys_begin(struct take *t)
{
	struct termios raw;

	t->tty = open("/dev/tty", O_RDONLY | O_NONBLOCK | O_CLOEXEC);
	if (t->tty < 0 || tcgetattr(t->tty, &t->tty_old) != 0)
		return;
	raw = t->tty_old;
	raw.c_lflag &= ~(tcflag_t)(ICANON | ECHO);
	raw.c_cc[VMIN] = 0;
	raw.c_cc[VTIME] = 0;
	if (tcsetattr(t->tty, TCSANOW, &raw) == 0)
		t->tty_raw = 1;
}

static void
term_keys_end(struct take *t)
{
	if (t->tty_raw)
		tcsetattr(t->tty, TCSANOW, &t->tty_old);
	if (t->tty >= 0)
		close(t->tty);
	t->tty = -1;
	t->tty_raw = 0;
}

/* Whether q was pressed. */
static int
term_quit(struct take *t)
{
	char c;

	while (t->tty >= 0 && read(t->tty, &c, 1) == 1)
		if (c == 'q' || c == 'Q')
			return 1;
	return 0;
}

/* --- the take in the store ------------------------------------------- */

/* The header of a 16-bit mono WAV of n samples at rate Hz. */
#define WAV_HEADER 44
static void
wav_header(unsigned char *b, size_t n, double rate)
{
	size_t bytes = WAV_HEADER + 2 * n;
	uint32_t r = (uint32_t)rate;

#define PUT32(at, v) do { uint32_t v_ = (v); (at)[0] = (unsigned char)v_; \
	(at)[1] = (unsigned char)(v_ >> 8); (at)[2] = (unsigned char)(v_ >> 16); \
	(at)[3] = (unsigned char)(v_ >> 24); } while (0)
#define PUT16(at, v) do { unsigned v_ = (v); (at)[0] = (unsigned char)v_; \
	(at)[1] = (unsigned char)(v_ >> 8); } while (0)
	memcpy(b, "RIFF", 4);
	PUT32(b + 4, (uint32_t)(bytes - 8));
	memcpy(b + 8, "WAVEfmt ", 8);
	PUT32(b + 16, 16);
	PUT16(b + 20, 1);
	PUT16(b + 22, 1);
	PUT32(b + 24, r);
	PUT32(b + 28, r * 2);
	PUT16(b + 32, 2);
	PUT16(b + 34, 16);
	memcpy(b + 36, "data", 4);
	PUT32(b + 40, (uint32_t)(2 * n));
#undef PUT32
#undef PUT16
}

/* The 16-bit mono WAV of the n samples pcm holds at rate Hz, malloc'd. */
static unsigned char *
wav_bytes(const unsigned char *pcm, size_t n, double rate, size_t *size)
{
	unsigned char *b = malloc(WAV_HEADER + 2 * n);

	if (b == NULL)
		return NULL;
	wav_header(b, n, rate);
	memcpy(b + WAV_HEADER, pcm, 2 * n);
	*size = WAV_HEADER + 2 * n;
	return b;
}

/* The samples of the sound a set of the take's first made frames keeps
 * (of the have read): those of whole frames only, so that it makes as
 * many: the fewest samples that do (rounded up, a third of a hop at
 * 8 kHz and 30 fps would make one frame more); *frames the frames they
 * make. */
static size_t
record_extent(const struct take *t, size_t made, size_t have,
    size_t *frames)
{
	double rate = t->rec.rate;
	size_t n = (size_t)floor((double)made * rate / t->fps + 1e-9);

	if (n > have)
		n = have;
	*frames = audio_frame_count(n, rate, t->fps);
	return n;
}

/* Keep the take as far as snap has it: its frames with their rows,
 * energies and track, and the sound of those frames, in one
 * transaction; *stored the frames kept. Reads only what is constant
 * during a take, so that it can run beside it. */
static int
record_store(const struct take *t, const struct rec_snap *snap,
    size_t *stored, struct averr *err)
{
	const struct recorder *r = &t->rec;
	struct featureset fs;
	struct set_sound snd;
	size_t dims = (size_t)t->dims, n, frames;
	char prov[512];
	int rc = -1;

	if (snap->frames == 0)
		return 0;
	featureset_init(&fs);
	memset(&snd, 0, sizeof snd);
	n = record_extent(t, snap->frames, snap->n, &frames);
	if (frames == 0 || frames > snap->frames)
		return 0;
	fs.name = (char *)r->name;
	fs.fps = t->fps;
	fs.fe = t->fe_desc;
	fs.audio.rows = frames;
	fs.audio.cols = dims;
	fs.audio.data = (double *)snap->rows;
	fs.energy.rows = frames;
	fs.energy.cols = 1;
	fs.energy.data = (double *)snap->energy;
	fs.visual.rows = frames;
	fs.visual.cols = 3;
	fs.visual.data = (double *)snap->track;
	if (t->o->phones)
		snprintf(prov, sizeof prov, TAKE_PROVENANCE "%s at %g Hz; "
		    "visual track from the phones PocketSphinx recognised live, "
		    "%.0f ms of sound past each frame", t->in.name, r->rate,
		    t->lookahead_ms);
	else
		snprintf(prov, sizeof prov, TAKE_PROVENANCE "%s at %g Hz; "
		    "visual track predicted live by run %s", t->in.name, r->rate,
		    t->o->run);
	fs.provenance = prov;
	fs.source = (char *)t->in.name;
	snd.name = (char *)"live.wav";
	snd.frames = (int64_t)frames;
	snd.data = wav_bytes(snap->pcm, n, r->rate, &snd.size);
	if (snd.data == NULL) {
		averr_set(err, "out of memory");
		goto out;
	}
	sha256_hex(snd.data, snd.size, snd.sha256);
	memcpy(fs.sha256, snd.sha256, sizeof fs.sha256);
	if (featureset_segment_default(&fs, err) != 0 ||
	    featureset_validate(&fs, r->name, err) != 0)
		goto out;
	if (store_begin(r->st, err) != 0)
		goto out;
	if (store_set_put(r->st, &fs, 1, err) != 0 ||
	    store_set_put_sounds(r->st, fs.id, &snd, 1, err) != 0) {
		store_rollback(r->st);
		goto out;
	}
	if (store_commit(r->st, err) != 0)
		goto out;
	*stored = frames;
	rc = 0;
out:
	free(snd.data);
	free(fs.segs);
	return rc;
}

/* Before any sound: a set named as the take must be an earlier take,
 * never one imported or made otherwise, which the take would replace;
 * *existed whether there is one. */
static int
record_check(struct store *st, const char *name, int *existed,
    struct averr *err)
{
	struct featureset fs;
	int r = store_set_exists(st, name, err), take;

	*existed = r > 0;
	if (r <= 0)
		return r;
	featureset_init(&fs);
	if (store_set_get(st, name, &fs, err) != 0) {
		featureset_free(&fs);
		return -1;
	}
	take = fs.provenance != NULL && strncmp(fs.provenance,
	    TAKE_PROVENANCE, strlen(TAKE_PROVENANCE)) == 0;
	if (!take)
		averr_set(err, "--record %s: a set of that name exists and is "
		    "no earlier take (%s%s); choose another name, or delete "
		    "the set first", name, fs.source != NULL ? "from " :
		    "made by avanim", fs.source != NULL ? fs.source : "");
	featureset_free(&fs);
	return take ? 0 : -1;
}

/* What the take holds now, for a write. */
static struct rec_snap
record_snap(const struct recorder *r)
{
	struct rec_snap s = { r->frames, r->n, r->pcm, r->rows, r->energy,
	    r->track };

	return s;
}

/* A write of the take, beside it. */
static void *
record_thread(void *arg)
{
	struct take *t = arg;
	struct recorder *r = &t->rec;

	r->job_rc = record_store(t, &r->snap, &r->job_stored, &r->job_err);
	atomic_store(&r->done, 1);
	return NULL;
}

/* Wait for the write running, if any, and take what it kept. A write
 * that failed (the store busy past its timeout) is no error here: the
 * next one writes the take again, and the last one, at its end, says
 * what is wrong. */
static void
record_join(struct recorder *r)
{
	if (!r->writing)
		return;
	pthread_join(r->thread, NULL);
	r->writing = 0;
	if (r->job_rc == 0 && r->job_stored > r->stored)
		r->stored = r->job_stored;
	for (int i = 0; i < r->nretired; i++)
		free(r->retired[i]);
	r->nretired = 0;
}

/* Once a second, a write of the take as far as it has come, unless the
 * one before is still running. */
static int
record_tick(struct take *t, struct averr *err)
{
	struct recorder *r = &t->rec;

	if (r->writing && atomic_load(&r->done))
		record_join(r);
	if (r->writing || r->frames == r->stored ||
	    progress_now() - r->last < RECORD_EVERY)
		return 0;
	r->last = progress_now();
	r->snap = record_snap(r);
	atomic_store(&r->done, 0);
	r->job_rc = -1;
	r->job_stored = 0;
	if (pthread_create(&r->thread, NULL, record_thread, t) == 0) {
		r->writing = 1;
		return 0;
	}
	/* no thread to be had: the write here and now */
	return record_store(t, &r->snap, &r->stored, err);
}

/* Room for need elements of size in *p (of *cap): as VEC_GROW, but while
 * a write reads *p the old buffer is kept for it, the new one a copy. */
static int
record_grow(struct recorder *r, void *p, size_t need, size_t *cap,
    size_t size)
{
	void **pp = p, *bigger;
	size_t want = *cap > 0 ? *cap : 1024;

	if (need <= *cap)
		return 0;
	while (want < need) {
		if (want > SIZE_MAX / 2 / size)
			return -1;
		want *= 2;
	}
	if (!r->writing) {
		if ((bigger = realloc(*pp, want * size)) == NULL)
			return -1;
	} else {
		if (r->nretired == REC_RETIRED)
			record_join(r);
		if ((bigger = malloc(want * size)) == NULL)
			return -1;
		if (*pp != NULL)
			memcpy(bigger, *pp, *cap * size);
		if (r->writing)
			r->retired[r->nretired++] = *pp;
		else
			free(*pp);
	}
	*pp = bigger;
	*cap = want;
	return 0;
}

/* Keep the samples x (n) of the take, as the WAV keeps them. */
static int
record_samples(struct recorder *r, const double *x, size_t n,
    struct averr *err)
{
	if (record_grow(r, &r->pcm, 2 * (r->n + n), &r->cap, 1) != 0)
		return averr_set(err, "out of memory for the take");
	for (size_t i = 0; i < n; i++) {
		double v = x[i] * 32767;
		long s = lround(v > 32767 ? 32767 : v < -32768 ? -32768 : v);
		unsigned char *at = r->pcm + 2 * (r->n + i);

		at[0] = (unsigned char)(s & 0xFF);
		at[1] = (unsigned char)((s >> 8) & 0xFF);
	}
	r->n += n;
	return 0;
}

/* Keep frame f: its row, energy and track. */
static int
record_frame(struct take *t, const double *row, double energy,
    const double p[3], struct averr *err)
{
	struct recorder *r = &t->rec;
	size_t dims = (size_t)t->dims;

	if (record_grow(r, &r->rows, (r->frames + 1) * dims, &r->rows_cap,
	    sizeof *r->rows) != 0 ||
	    record_grow(r, &r->energy, r->frames + 1, &r->energy_cap,
	    sizeof *r->energy) != 0 ||
	    record_grow(r, &r->track, (r->frames + 1) * 3, &r->track_cap,
	    sizeof *r->track) != 0)
		return averr_set(err, "out of memory for the take");
	memcpy(r->rows + r->frames * dims, row, dims * sizeof *row);
	r->energy[r->frames] = energy;
	memcpy(r->track + r->frames * 3, p, 3 * sizeof *p);
	r->frames++;
	return record_tick(t, err);
}

/* Whether a write of the take is to stop waiting for a store another
 * writer has locked: a stop signal came after the take's end (after the
 * one that ended it, if one did). */
static int
record_cancelled(void *arg)
{
	const struct take *t = arg;
	int past = atomic_load(&t->rec.cancel_past);

	return past >= 0 && t->o->stops() > past;
}

/* s into out (size n) as one word for a POSIX shell: as it is when it
 * holds nothing the shell reads, else in single quotes. */
static void
shell_word(const char *s, char *out, size_t n)
{
	size_t k = 0;

	if (s[0] != '\0' && strspn(s, "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklm"
	    "nopqrstuvwxyz0123456789_-+=.,/@%") == strlen(s)) {
		snprintf(out, n, "%s", s);
		return;
	}
	out[k++] = '\'';
	for (const char *p = s; *p != '\0' && k + 6 < n; p++) {
		if (*p == '\'') {
			memcpy(out + k, "'\\''", 4);
			k += 4;
		} else {
			out[k++] = *p;
		}
	}
	out[k++] = '\'';
	out[k] = '\0';
}

/* Tries at a free name for the take's sound beside the store. */
#define KEEP_TRIES 100

/* When the store cannot keep the take: its sound, as the set would hold
 * it, in a new file beside the store named after it (NAME.take.wav, a
 * '/' in NAME as '-'; NAME.take-2.wav ... when that is taken), written
 * under a temporary name and never over a file; its path into path. */
static int
record_keep(const struct take *t, char *path, size_t size, struct averr *err)
{
	const struct recorder *r = &t->rec;
	const char *db = store_path(r->st), *slash = strrchr(db, '/');
	int dir = slash != NULL ? (int)(slash - db + 1) : 0, rc;
	unsigned char head[WAV_HEADER];
	struct outguard guard;
	struct outfile f;
	size_t frames, n = record_extent(t, r->frames, r->n, &frames);
	char name[512], num[16] = "";

	snprintf(name, sizeof name, "%s", r->name);
	for (char *c = name; *c != '\0'; c++)
		if (*c == '/')
			*c = '-';
	wav_header(head, n, r->rate);
	if (store_output_guard(r->st, &guard, err) != 0)
		return -1;
	for (int k = 1; k <= KEEP_TRIES; k++) {
		if (k > 1)
			snprintf(num, sizeof num, "-%d", k);
		if (snprintf(path, size, "%.*s%s.take%s.wav", dir, db, name,
		    num) >= (int)size)
			return averr_set(err, "%.*s%s.take.wav: path too long",
			    dir, db, name);
		if ((rc = outfile_open_new(&f, path, &guard, err)) == 1)
			continue;
		if (rc != 0)
			return -1;
		if (fwrite(head, 1, sizeof head, f.fp) != sizeof head ||
		    fwrite(r->pcm, 1, 2 * n, f.fp) != 2 * n) {
			int e = errno;

			outfile_abandon(&f);
			return averr_set(err, "%s: cannot write: %s", path,
			    strerror(e));
		}
		if ((rc = outfile_commit(&f, 1, err)) != 1)
			return rc;
	}
	return averr_set(err, "%.*s%s.take.wav to %s: all taken", dir, db,
	    name, path);
}

/* Append printf(fmt, ...) to out (size n) at *at, cut at n. */
static void __attribute__((format(printf, 4, 5)))
add_text(char *out, size_t n, size_t *at, const char *fmt, ...)
{
	va_list ap;
	int k;

	if (*at >= n)
		return;
	va_start(ap, fmt);
	k = vsnprintf(out + *at, n - *at, fmt, ap);
	va_end(ap);
	*at = k < 0 ? n : *at + (size_t)k < n ? *at + (size_t)k : n;
}

/* The options import wav needs to make the features the take was made
 * with (fe, at fps frames a second) from its sound, " --cmn causal ..."
 * into out (size n); "" when its defaults make them. */
static void
import_options(const struct frontend *fe, double fps, char *out, size_t n)
{
	struct import_opts o;
	struct frontend d;
	size_t at = 0;

	out[0] = '\0';
	if (fe->kind != FRONTEND_AVANIM)
		return;
	import_opts_default(&o);
	frontend_avanim(&d, fps, 0, o.coeffs, o.context,
	    FRONTEND_CMN_RECORDING);
	if (fps != o.fps)
		add_text(out, n, &at, " --fps %.17g", fps);
	/* a run's settings come from text of 6 digits */
	if (fabs(fe->window - d.window) > 1e-6 * d.window)
		add_text(out, n, &at, " --window %.17g", fe->window);
	if (fe->coeffs != d.coeffs)
		add_text(out, n, &at, " --coeffs %d", fe->coeffs);
	if (fe->context != d.context)
		add_text(out, n, &at, " --context %d", fe->context);
	if (fe->cmn != d.cmn)
		add_text(out, n, &at, " --cmn %s", frontend_cmn_name(fe->cmn));
	if (fe->floor_dbfs != d.floor_dbfs)
		add_text(out, n, &at, " --floor %.17g", fe->floor_dbfs);
}

/* The take's last write, once the sound has ended or live is stopped
 * (by_signal: by a stop signal): everything, after the write running.
 * When it fails, the take's sound is kept beside the store, and err
 * says where and how to bring it in. */
static int
record_end(struct take *t, int by_signal, struct averr *err)
{
	struct recorder *r = &t->rec;
	struct rec_snap snap;
	struct averr why, keep;
	char path[4096 + 600], held[64] = "", db[8192], word[8192], name[1100];
	char opts[256];

	why.msg[0] = '\0';
	atomic_store(&r->cancel_past, by_signal ? 1 : 0);
	record_join(r);
	if (r->frames == r->stored)
		return 0;
	snap = record_snap(r);
	store_wait_cut(r->st);
	if (record_store(t, &snap, &r->stored, &why) == 0)
		return 0;
	if (store_wait_cut(r->st))
		snprintf(why.msg + strlen(why.msg), sizeof why.msg -
		    strlen(why.msg), " (the wait cut short by a signal)");
	if (r->stored > 0)
		snprintf(held, sizeof held, "; its first %zu frames are in it",
		    r->stored);
	if (record_keep(t, path, sizeof path, &keep) != 0)
		return averr_set(err, "--record %s: the take could not be kept "
		    "in the store: %s%s; nor could its sound be kept beside "
		    "it: %s", r->name, why.msg, held, keep.msg);
	shell_word(store_path(r->st), db, sizeof db);
	shell_word(path, word, sizeof word);
	shell_word(r->name, name, sizeof name);
	import_options(&t->fe_desc, t->fps, opts, sizeof opts);
	return averr_set(err, "--record %s: the take could not be kept in "
	    "the store: %s%s; its sound is kept in %s; bring it in with: "
	    "avanim -d %s import wav %s --name %s%s%s", r->name, why.msg, held,
	    path, db, word, name, opts, r->existed || r->stored > 0 ?
	    " --replace" : "");
}

static void
record_free(struct recorder *r)
{
	record_join(r);
	free(r->pcm);
	free(r->rows);
	free(r->energy);
	free(r->track);
}

/* --- frames out ------------------------------------------------------- */

/* The rows the stream made, kept until their frames come out: the track
 * gives frame t after row t + wait, so the rows wait in a ring. */
struct rowring {
	double *rows, *energy;
	size_t n, dims;
	double *track;		/* with phones: frames given out before
				 * their rows came, 3 each */
};

/* The face: drawn for Y4M and the terminal, its scale for the cues.
 * Loaded as render and animate load it, so that it moves as much. */
static int
load_face(struct take *t, struct averr *err)
{
	return app_face_load(t->st, t->o->face, 0, &t->face, &t->rig, err);
}

/* The face drawn for Y4M and the terminal. */
static int
draw_face_init(struct take *t, struct averr *err)
{
	struct frame_opts fo;

	memset(&fo, 0, sizeof fo);
	fo.outside = WARP_OUTSIDE_SOURCE;
	fo.interior = frame_default_interior(&t->rig);
	if (frame_init(&t->fm, &t->face.image, &t->face.mesh, &t->rig, &fo,
	    "face", err) != 0)
		return -1;
	t->fm_open = 1;
	return 0;
}

/* The scale of the mouth shapes, the visemes and Live2D's parameters:
 * animate's on the face (--face, or the drawn mouth): cues_face_scale
 * over the face's own scale. */
static int
set_cue_scale(struct take *t, struct averr *err)
{
	double s;

	t->cue_scale = 1;
	if (cues_face_scale(&t->face.mesh, &s, err) != 0)
		return -1;
	if (t->face.scale > 0)
		t->cue_scale = s / t->face.scale;
	return 0;
}

/* Append printf(fmt, ...) to the JSON line, at *at in t->line, growing
 * it to fit; 0, or -1. */
static int line_addf(struct take *t, size_t *at, struct averr *err,
    const char *fmt, ...) __attribute__((format(printf, 4, 5)));

static int
line_addf(struct take *t, size_t *at, struct averr *err, const char *fmt,
    ...)
{
	va_list ap;
	int n;

	if (VEC_GROW_FROM(t->line, *at + 1, t->line_cap, 512) != 0)
		return averr_set(err, "out of memory");
	for (;;) {
		va_start(ap, fmt);
		n = vsnprintf(t->line + *at, t->line_cap - *at, fmt, ap);
		va_end(ap);
		if (n < 0)
			return averr_set(err, "a JSON line: %s",
			    strerror(errno));
		if ((size_t)n < t->line_cap - *at)
			break;
		if (VEC_GROW(t->line, *at + (size_t)n + 1, t->line_cap) != 0)
			return averr_set(err, "out of memory");
	}
	*at += (size_t)n;
	return 0;
}

/* Frame f's JSON line (track p, latency in ms) into t->line, its length
 * into *n: the track, the cue, the visemes' weights, Live2D's mouth. */
static int
json_line(struct take *t, size_t f, const double p[3], double latency,
    size_t *n, struct averr *err)
{
	double wt[CUES_VISEMES], open, form;

	cues_viseme_weights(p, t->cue_scale, wt);
	cues_live2d_params(p, t->cue_scale, &open, &form);
	*n = 0;
	if (line_addf(t, n, err, "{\"frame\": %zu, \"time\": %.6f, "
	    "\"w\": %.9g, \"h1\": %.9g, \"h2\": %.9g, \"cue\": \"%c\", "
	    "\"visemes\": [", f, (double)f / t->fps, p[0], p[1], p[2],
	    t->cue) != 0)
		return -1;
	for (size_t k = 0; k < CUES_VISEMES; k++)
		if (line_addf(t, n, err, "%s%.9g", k ? ", " : "", wt[k]) != 0)
			return -1;
	return line_addf(t, n, err, "], \"live2d\": {\"ParamMouthOpenY\": "
	    "%.9g, \"ParamMouthForm\": %.9g}, \"latency_ms\": %.3f}\n",
	    open, form, latency);
}

/* Frame p's mouth to the VMC receiver: the visemes' weights as json
 * gives them, as the five vowels, or ARKit's mouth blendshapes
 * (vmc_shape_weights), in one bundle. Its latency (ms, as
 * the frame was made) counts when the datagram is sent, later by the
 * time that took; a frame the socket has no room for is dropped. 0,
 * -1. */
static int
vmc_frame(struct take *t, const double p[3], double latency,
    struct live_result *res, struct averr *err)
{
	double v[VMC_SHAPES_MAX], t0 = progress_now();
	unsigned char b[VMC_BUNDLE_MAX];
	size_t n;
	int r;

	vmc_shape_weights(t->o->vmc_names, p, t->cue_scale, v);
	if ((n = vmc_bundle(v, t->o->vmc_names, b, sizeof b)) == 0)
		return averr_set(err, "a VMC bundle: over %zu bytes",
		    sizeof b);
	if ((r = vmc_send(&t->vmc, b, n, err)) < 0)
		return -1;
	if (r == 1)
		res->dropped++;
	else
		res->sent++;
	hist_add(t->lat, latency + (progress_now() - t0) * 1000);
	return 0;
}

/* Write frame f (track p, energy e) as the output says; latency in ms.
 * 0, 1 for EPIPE, 2 when the view hook ends the take, -1. */
static int
emit(struct take *t, size_t f, const double p[3], double e, double latency,
    struct live_result *res, struct averr *err)
{
	const struct image *img;
	size_t n;

	t->cue = cues_shape(p, t->cue_scale);
	t->level = e;
	if (t->o->out == LIVE_OUT_JSON) {
		if (json_line(t, f, p, latency, &n, err) != 0)
			return -1;
		return outq_put(&t->q, t->line, n, latency, &res->dropped,
		    err);
	}
	if (t->o->out == LIVE_OUT_NONE) {
		hist_add(t->lat, latency);
		return 0;
	}
	if (t->o->out == LIVE_OUT_VMC)
		return vmc_frame(t, p, latency, res, err);
	if (t->o->out == LIVE_OUT_TERM && term_follow(t, err) != 0)
		return -1;
	if (t->q.off < t->q.len) {
		/* no room for a frame: drop it before drawing it */
		int r = outq_flush(&t->q, err);

		if (r != 0)
			return r;
		if (!outq_fits(&t->q, t->frame_bytes)) {
			res->dropped++;
			t->missed++;
			hist_add(t->lat, latency);
			return 0;
		}
	}
	img = frame_make(&t->fm, p);
	if (t->o->out == LIVE_OUT_VIEW) {
		/* to the avatar too: the latency counts once it is sent */
		if (t->vmc_open) {
			if (vmc_frame(t, p, latency, res, err) != 0)
				return -1;
		} else {
			hist_add(t->lat, latency);
		}
		struct termview_status st = { (double)f / t->fps, e, t->cue,
		    latency, res->dropped, t->in.name, NULL };

		/* 2: the view ends the take */
		return t->o->view(t->o->view_ctx, img, &st) != 0 ? 2 : 0;
	}
	if (t->o->out == LIVE_OUT_Y4M) {
		long at;
		int r;

		rewind(t->y4m_fp);
		if (y4m_write_frame(&t->y4m, img, err) != 0)
			return -1;
		fflush(t->y4m_fp);
		at = ftell(t->y4m_fp);
		if ((r = outq_put(&t->q, t->y4m_mem, (size_t)at, latency,
		    &res->dropped, err)) != 0)
			return r;
		/* the video keeps its time: the frames dropped become this
		 * one again, as far as there is room */
		while (t->missed > 0 && outq_fits(&t->q, (size_t)at)) {
			size_t none = 0;

			if ((r = outq_put(&t->q, t->y4m_mem, (size_t)at, -1,
			    &none, err)) != 0)
				return r;
			t->missed--;
		}
		return 0;
	} else {
		struct termview_status st = { (double)f / t->fps, e, t->cue,
		    latency, res->dropped, t->in.name, NULL };
		size_t at = 0;

		if (t->term_clear) {
			/* a new size: nothing left of the old frames */
			memcpy(t->term, TERM_CLEAR, sizeof TERM_CLEAR - 1);
			at = sizeof TERM_CLEAR - 1;
			t->term_clear = 0;
		}
		n = at + termview_draw(img, t->cols, t->rows, &st, t->term + at);
		return outq_put(&t->q, t->term, n, latency, &res->dropped,
		    err);
	}
}

/* Open the output: the Y4M header, the terminal's screen. */
static int
open_output(struct take *t, struct averr *err)
{
	int w, h;

	t->q.fd = STDOUT_FILENO;
	t->q.lat = t->lat;
	t->q.lines = t->o->out == LIVE_OUT_JSON;
	{
		/* a pipe (or FIFO) that says what waits in it: frames count
		 * once read (a socket, a file, a terminal: once written) */
		struct stat sb;
		int waiting;

		t->q.reads = fstat(STDOUT_FILENO, &sb) == 0 &&
		    S_ISFIFO(sb.st_mode) &&
		    ioctl(STDOUT_FILENO, FIONREAD, &waiting) == 0;
	}
	if (t->o->out == LIVE_OUT_JSON || t->o->out == LIVE_OUT_NONE ||
	    t->o->out == LIVE_OUT_VMC) {
		/* no drawing: the face only for the scale */
		if (load_face(t, err) != 0 || set_cue_scale(t, err) != 0)
			return -1;
		/* VMC: nothing goes to standard output */
		if (t->o->out == LIVE_OUT_VMC)
			return 0;
		goto nonblock;
	}
	if (load_face(t, err) != 0 || set_cue_scale(t, err) != 0 ||
	    draw_face_init(t, err) != 0)
		return -1;
	if (t->o->out == LIVE_OUT_VIEW)
		return 0;
	w = t->fm.scaled ? t->fm.out.width : t->face.image.width;
	h = t->fm.scaled ? t->fm.out.height : t->face.image.height;
	if (t->o->out == LIVE_OUT_Y4M) {
		/* a frame's bytes: Y, Cb and Cr, with its header line */
		t->y4m_cap = (size_t)w * (size_t)h * 3 + 4096;
		t->y4m_mem = malloc(t->y4m_cap);
		if (t->y4m_mem == NULL)
			return averr_set(err, "out of memory");
		t->frame_bytes = t->y4m_cap;
		t->y4m_fp = fmemopen(t->y4m_mem, t->y4m_cap, "w");
		if (t->y4m_fp == NULL)
			return averr_set(err, "out of memory");
		if (y4m_open(&t->y4m, t->y4m_fp, "standard output", w, h,
		    t->face.image.channels, t->fps, err) != 0)
			return -1;
		fflush(t->y4m_fp);
		/* the header goes out whole, whatever the reader's pace */
		{
			long at = ftell(t->y4m_fp);
			size_t none = 0;
			int r;

			if ((r = outq_put(&t->q, t->y4m_mem, (size_t)at, -1,
			    &none, err)) < 0)
				return -1;
			if (r == 0 && outq_drain(&t->q, t->o->stopped, 1e9,
			    &none, err) < 0)
				return -1;
			t->q.last = 0;
		}
	} else {
		if (term_follow(t, err) != 0)
			return -1;
		term_keys_begin(t);
		/* the alternate screen, the cursor hidden */
		if (write(STDOUT_FILENO, "\033[?1049h\033[?25l\033[2J", 18) < 0)
			return averr_set(err, "standard output: %s",
			    strerror(errno));
	}
nonblock:
	/* a pipe or a file: never wait for the reader (a terminal is left
	 * as it is, shared as it is with the shell) */
	if (!isatty(STDOUT_FILENO)) {
#ifdef F_SETPIPE_SZ
		/* room for a few video frames in a pipe, so that a reader's
		 * hiccup costs none (the kernel's memory, bounded) */
		if (t->o->out == LIVE_OUT_Y4M)
			(void)fcntl(STDOUT_FILENO, F_SETPIPE_SZ, 1 << 20);
#endif
		t->q.old_flags = fcntl(STDOUT_FILENO, F_GETFL);
		if (t->q.old_flags >= 0 && fcntl(STDOUT_FILENO, F_SETFL,
		    t->q.old_flags | O_NONBLOCK) == 0)
			t->q.nonblock = 1;
	}
	return 0;
}

static void
close_output(struct take *t)
{
	if (t->o->out == LIVE_OUT_TERM && t->term != NULL) {
		if (write(STDOUT_FILENO, "\033[0m\033[?25h\033[?1049l", 19) < 0)
			(void)0;	/* the terminal is gone: nothing to undo */
		term_keys_end(t);
	}
	if (t->q.nonblock)
		fcntl(STDOUT_FILENO, F_SETFL, t->q.old_flags);
	free(t->q.buf);
	free(t->q.fr);
	free(t->term);
	if (t->y4m_fp != NULL) {
		y4m_close(&t->y4m);
		fclose(t->y4m_fp);
	}
	free(t->y4m_mem);
	if (t->fm_open)
		frame_free(&t->fm);
	face_free(&t->face);
	rig_free(&t->rig);
}

/* --- the take ---------------------------------------------------------- */

/* A piece of sound read: when it came. */
static void
piece_came(struct take *t, double at)
{
	t->pieces[t->npieces % PIECE_RING] = (struct piece_time){ t->samples,
	    at };
	t->npieces++;
}

/* When the piece that brought the input sound up to time (s) came: the
 * newest piece if none is known to (the end of a stream), the oldest kept
 * if the ring has let it go. */
static double
sound_came(const struct take *t, double time, double newest)
{
	size_t need = (size_t)ceil(time * t->in.rate - 1e-9), k = t->npieces;
	size_t first = t->npieces > PIECE_RING ? t->npieces - PIECE_RING : 0;
	double at = newest;

	while (k > first && t->pieces[(k - 1) % PIECE_RING].end >= need) {
		at = t->pieces[(k - 1) % PIECE_RING].at;
		k--;
	}
	return at;
}

/* The q-quantile of the histogram, ms. */
static double
lat_quantile(const struct take *t, double q)
{
	size_t n = 0, want, seen = 0;

	for (size_t b = 0; b < LAT_BINS; b++)
		n += t->lat[b];
	want = (size_t)ceil(q * (double)n);
	if (n == 0)
		return 0;
	if (want < 1)
		want = 1;
	for (size_t b = 0; b < LAT_BINS; b++) {
		seen += t->lat[b];
		if (seen >= want)
			return hist_ms(b);
	}
	return hist_ms(LAT_BINS - 1);
}

/* The track's frames that are ready, out; arrived is when the samples
 * that completed them came. 0, 1 for EPIPE, 2 (emit), -1. */
static int
drain_track(struct take *t, struct rowring *rr, double arrived,
    struct live_result *res, struct averr *err)
{
	double p[3];
	size_t f;
	int r;

	while (live_track_next(&t->lt, p, &f)) {
		const double *row = rr->rows + (f % rr->n) * rr->dims;
		double e = rr->energy[f % rr->n];
		/* the last sample the frame rests on ends the window of the
		 * frame lookahead past it; through the resampler it may have
		 * come pieces before the one that let the frame be made */
		double end = stream_fe_frame_end_s(&t->fe, f + (size_t)(
		    stream_fe_ahead(&t->fe) + live_track_wait(&t->lt)));
		double lat = (progress_now() - sound_came(t, end, arrived)) *
		    1000 + t->lookahead_ms;

		res->frames++;
		if (t->recording && record_frame(t, row, e, p, err) != 0)
			return -1;
		if ((r = emit(t, f, p, e, lat, res, err)) != 0)
			return r;
	}
	return 0;
}

/* The rows the stream made, into the track, and the frames they make
 * ready, out (before the next row, so that the ring still holds their
 * rows); arrived as for drain_track. 0, 1, 2, -1. */
static int
drain_rows(struct take *t, struct rowring *rr, double arrived,
    struct live_result *res, struct averr *err)
{
	double e;
	size_t f;
	int r;

	while (stream_fe_next(&t->fe, t->row, &e, &f)) {
		memcpy(rr->rows + (f % rr->n) * rr->dims, t->row, rr->dims *
		    sizeof *t->row);
		rr->energy[f % rr->n] = e;
		if (t->o->phones) {
			/* a frame given out before its row: kept now */
			t->rows_made = f + 1;
			if (f < t->next_frame && t->recording &&
			    record_frame(t, t->row, e, rr->track + (f % rr->n) *
			    3, err) != 0)
				return -1;
			continue;
		}
		if (live_track_push(&t->lt, t->row, e, err) != 0)
			return -1;
		if ((r = drain_track(t, rr, arrived, res, err)) != 0)
			return r;
	}
	return 0;
}

/* With phones: the frames whose time the recogniser has heard lookahead
 * past (all: every frame of the take, at its end), out; arrived as for
 * drain_track. A frame's row (needed only to keep the take) may come
 * before or after it; its level is its own energy when the row has
 * come, else the newest there is. 0, 1, 2, -1. */
static int
drain_phones(struct take *t, struct rowring *rr, double arrived, int all,
    struct live_result *res, struct averr *err)
{
	double heard = live_phones_heard(&t->lp), p[3];
	size_t frames = all ? t->rows_made : audio_frame_count(t->samples,
	    t->in.rate, t->fps);
	int r;

	while (t->next_frame < frames) {
		size_t f = t->next_frame;
		double at = ((double)f + 0.5) / t->fps, lat, e;
		int has_row = f < t->rows_made;

		if (!all && heard < at + t->lookahead_ms / 1000)
			break;
		if (t->rows_made > f + rr->n || f >= t->rows_made + rr->n)
			return averr_set(err, "frame %zu: its row is gone", f);
		if (live_phones_lips(&t->lp, at, MOUTH_SCALE, p, err) != 0)
			return -1;
		t->next_frame++;
		e = has_row ? rr->energy[f % rr->n] : t->rows_made > 0 ?
		    rr->energy[(t->rows_made - 1) % rr->n] : -120;
		/* behind the sound read by the wait since it came and by
		 * how far that sound is past the frame: nothing when the
		 * sound ended before the frame's middle (the last frame) */
		lat = (progress_now() - arrived) * 1000 + (t->input_s > at ?
		    t->input_s - at : 0) * 1000;
		res->frames++;
		memcpy(rr->track + (f % rr->n) * 3, p, sizeof p);
		if (has_row && t->recording && record_frame(t, rr->rows +
		    (f % rr->n) * rr->dims, e, p, err) != 0)
			return -1;
		if ((r = emit(t, f, p, e, lat, res, err)) != 0)
			return r;
	}
	return 0;
}

/* The time one frame of the track takes to make, ms: the median of a
 * few frames of a throwaway track on silence at full scale noise. */
static double
computation_ms(const struct model *m, int dims, struct averr *err)
{
	struct live_track lt;
	double *row = calloc((size_t)dims, sizeof *row), best = 1e9, p[3];
	size_t f;

	if (row == NULL || live_track_init(&lt, m, err) != 0) {
		free(row);
		return -1;
	}
	for (int k = 0; k < 16 + live_track_wait(&lt); k++) {
		double t0 = progress_now();

		for (int j = 0; j < dims; j++)
			row[j] = (double)((k * 7 + j * 3) % 11) / 11 - 0.5;
		if (live_track_push(&lt, row, 0, err) != 0)
			break;
		while (live_track_next(&lt, p, &f))
			;
		if (k >= live_track_wait(&lt) && progress_now() - t0 < best)
			best = progress_now() - t0;
	}
	live_track_free(&lt);
	free(row);
	return best * 1000;
}

/* 0, 1 when a stop came before a stream's header, -1. */
static int
open_input(struct take *t, struct averr *err)
{
	const struct live_opts *o = t->o;
	/* the analysis rate: no resampling between card and model (with
	 * phones the recogniser's, the one that matters); a file at its
	 * pace comes as the card would give it */
	double rate = o->phones ? PHONETIC_RATE : t->ao.rate > 0 ? t->ao.rate :
	    16000;
	int rc;

	if (o->source == LIVE_FILE)
		rc = livein_open_paced(&t->in, o->file, rate, err);
	else if (o->source == LIVE_ALSA)
		rc = livein_open_alsa(&t->in, o->device, rate, err);
	else
		rc = livein_open_fd(&t->in, STDIN_FILENO, "standard input",
		    o->raw, o->stopped, err);
	t->in_open = rc == 0;
	return rc;
}

/* With phones: the lookahead asked for, or the default, against the
 * bound of latency; with the input open (opened set), with what the
 * recogniser's resampler holds of sound at another rate too (in pieces
 * of 10 ms, as in check_latency). Before, a lookahead over the bound
 * is refused before any sound is opened. */
#define PHONES_SLACK_MS 20.0
static int
check_phones_latency(struct take *t, int opened, struct averr *err)
{
	double bound = t->o->max_latency_ms, held_s = 0, held_ms;
	char resampled[96] = "";

	if (opened && live_phones_resample_wait(t->in.rate,
	    (size_t)ceil(t->in.rate / 100), &held_s, err) != 0)
		return -1;
	held_ms = held_s * 1000;
	if (held_s > 0)
		snprintf(resampled, sizeof resampled, ", %.0f ms in the "
		    "resampler from %g Hz", held_ms, t->in.rate);
	t->lookahead_ms = t->o->lookahead_ms >= 0 ? t->o->lookahead_ms :
	    floor((bound - PHONES_SLACK_MS - held_ms) / 10) * 10;
	if (t->lookahead_ms < 0 ||
	    t->lookahead_ms + PHONES_SLACK_MS + held_ms > bound) {
		double la = t->lookahead_ms < 0 ? 0 : t->lookahead_ms;
		double most = floor(bound - PHONES_SLACK_MS - held_ms);
		char fit[96];

		/* what would fit: the bound this needs, or the lookahead
		 * this bound leaves, whole ms */
		if (most >= 0 && t->o->lookahead_ms >= 0)
			snprintf(fit, sizeof fit, " (allow --max-latency %.0f "
			    "or more, or give --lookahead %.0f or less)", ceil(la +
			    PHONES_SLACK_MS + held_ms), most);
		else
			snprintf(fit, sizeof fit, " (allow --max-latency %.0f "
			    "or more)", ceil(la + PHONES_SLACK_MS + held_ms));
		return averr_set(err, "--phones: %.0f ms of sound past each "
		    "frame, %.0f ms for the recogniser and the pieces of "
		    "sound%s are over --max-latency %g ms%s", la,
		    PHONES_SLACK_MS, resampled, bound, fit);
	}
	return 0;
}

/* Check the run against the bound of latency. */
static int
check_latency(struct take *t, struct averr *err)
{
	double frame_ms = (t->ao.window > 0 ? t->ao.window : 2 / t->fps) *
	    1000 / 2 - 500 / t->fps, comp;
	int wait = stream_fe_ahead(&t->fe) + live_track_wait(&t->lt);
	double held_s, sum;
	char resampled[96] = "", rate_note[80];

	t->lookahead_ms = wait * 1000 / t->fps;
	comp = computation_ms(&t->model, model_inputs(&t->model), err);
	if (comp < 0)
		return -1;
	if (frame_ms < 0)
		frame_ms = 0;
	/* sound at another rate waits in the resampler: as long as it
	 * does for pieces of 10 ms, as a sound card's periods and a paced
	 * file's come */
	if (stream_fe_resample_wait(&t->fe, (size_t)ceil(t->in.rate / 100),
	    &held_s, err) != 0)
		return -1;
	if (held_s > 0)
		snprintf(resampled, sizeof resampled, ", the resampler from "
		    "%g Hz holds %.0f ms", t->in.rate, held_s * 1000);
	/* the rate to feed named, as --raw takes it */
	snprintf(rate_note, sizeof rate_note, " (sound at the run's %g Hz "
	    "would be within it)", t->ao.rate > 0 ? t->ao.rate : 16000);
	sum = t->lookahead_ms + frame_ms + comp + held_s * 1000;
	if (sum > t->o->max_latency_ms)
		return averr_set(err, "run %s looks %.0f ms ahead (%d frames), "
		    "its window %.0f ms more%s and a frame takes %.1f ms to "
		    "compute: %.0f ms, over --max-latency %g ms%s", t->o->run,
		    t->lookahead_ms, wait, frame_ms, resampled, comp, sum,
		    t->o->max_latency_ms, sum - held_s * 1000 <=
		    t->o->max_latency_ms ? rate_note : "");
	return 0;
}

/* At the end of a Y4M take, the frames dropped made up for by the last
 * one, as the reader makes room within wait seconds. 0, 1, -1. */
static int
make_up(struct take *t, double wait, struct averr *err)
{
	double until = progress_now() + wait;
	long at;
	int r;

	if (t->o->out != LIVE_OUT_Y4M || t->missed == 0 || t->y4m_fp == NULL)
		return 0;
	at = ftell(t->y4m_fp);
	while (t->missed > 0 && progress_now() < until) {
		struct pollfd p = { t->q.fd, POLLOUT, 0 };
		size_t none = 0;

		if (t->o->stopped != NULL && t->o->stopped())
			return 0;
		if ((r = outq_flush(&t->q, err)) != 0)
			return r;
		if (!outq_fits(&t->q, (size_t)at)) {
			if (poll(&p, 1, LIVE_CHECK_MS) < 0 && errno != EINTR)
				return averr_set(err, "standard output: %s",
				    strerror(errno));
			continue;
		}
		if ((r = outq_put(&t->q, t->y4m_mem, (size_t)at, -1, &none,
		    err)) != 0)
			return r;
		t->missed--;
	}
	return 0;
}

/* A sound card that has given nothing for LIVE_SILENT_S (a device that
 * stopped, a USB microphone pulled out) is said once on standard error,
 * naming it, unless the workbench's view owns the terminal; the take
 * goes on, and SIGINT still ends it. */
static void
silent_card(struct take *t, double now)
{
	if (t->o->source != LIVE_ALSA || t->silent_warned ||
	    now - t->heard < LIVE_SILENT_S)
		return;
	t->silent_warned = 1;
	if (t->o->out != LIVE_OUT_VIEW)
		fprintf(stderr, "avanim: live: warning: alsa:%s has given no "
		    "sound for %.0f s; the take goes on (Ctrl-C ends it)\n",
		    t->in.name, now - t->heard);
}

/* Read, analyse and give out until the sound ends or live is stopped. */
static int
run_take(struct take *t, struct rowring *rr, struct live_result *res,
    struct averr *err)
{
	double buf[LIVEIN_CHUNK], arrived = progress_now(), until;
	size_t limit = t->o->seconds > 0 ? (size_t)llround(t->o->seconds *
	    t->in.rate) : SIZE_MAX;
	int r;

	t->heard = arrived;
	for (;;) {
		size_t n;
		int sig;

		if (t->o->stopped != NULL && (sig = t->o->stopped()) != 0) {
			res->end = LIVE_END_SIGNAL;
			res->signal = sig;
			return 0;
		}
		if ((t->o->out == LIVE_OUT_TERM && term_quit(t)) ||
		    (t->o->out == LIVE_OUT_VIEW &&
		    t->o->view(t->o->view_ctx, NULL, NULL) != 0)) {
			res->end = LIVE_END_QUIT;
			return 0;
		}
		if (t->samples >= limit)
			break;
		/* a frame the reader has not had room for yet goes on as
		 * soon as there is, not at the next samples */
		livein_wake_on_write(&t->in, t->q.off < t->q.len ? t->q.fd :
		    -1);
		r = livein_read(&t->in, buf, LIVEIN_CHUNK, &n, err);
		arrived = livein_came(&t->in, progress_now());
		if (r == LIVEIN_ERROR)
			return -1;
		/* what the reader has read by now: a look every pass, some
		 * 10 ms as the sound comes */
		outq_count(&t->q, 0);
		if (r == LIVEIN_AGAIN) {
			silent_card(t, arrived);
			if ((r = outq_flush(&t->q, err)) != 0)
				goto out;
			continue;
		}
		if (r == LIVEIN_END)
			break;
		t->heard = arrived;
		t->silent_warned = 0;
		if (n > limit - t->samples)
			n = limit - t->samples;
		t->samples += n;
		piece_came(t, arrived);
		if (t->recording && record_samples(&t->rec, buf, n, err) != 0)
			return -1;
		t->input_s = (double)t->samples / t->in.rate;
		if (stream_fe_push(&t->fe, buf, n, err) != 0)
			return -1;
		if ((r = drain_rows(t, rr, arrived, res, err)) != 0)
			goto out;
		if (t->o->phones && (live_phones_push(&t->lp, buf, n, err) != 0 ||
		    (r = drain_phones(t, rr, arrived, 0, res, err)) != 0)) {
			if (r == 0)
				return -1;
			goto out;
		}
	}
	res->end = LIVE_END_STREAM;
	res->limited = t->samples >= limit;
	if (t->samples == 0)
		return averr_set(err, "%s: no samples", t->in.name);
	arrived = progress_now();
	if (stream_fe_end(&t->fe, err) != 0)
		return -1;
	if ((r = drain_rows(t, rr, arrived, res, err)) != 0)
		goto out;
	if (t->o->phones) {
		if (live_phones_end(&t->lp, err) != 0)
			return -1;
		if ((r = drain_phones(t, rr, arrived, 1, res, err)) != 0)
			goto out;
	} else {
		if (live_track_end(&t->lt, err) != 0)
			return -1;
		if ((r = drain_track(t, rr, arrived, res, err)) != 0)
			goto out;
	}
	/* a reader that stalls keeps live no longer than the slack it had */
	until = progress_now() + LIVE_DRAIN_S;
	r = make_up(t, LIVE_DRAIN_S, err);
	if (r == 0)
		r = outq_drain(&t->q, t->o->stopped, until - progress_now(),
		    &res->dropped, err);
out:
	if (r == 1) {
		res->end = LIVE_END_PIPE;
		return 0;
	}
	if (r == 2) {
		res->end = LIVE_END_QUIT;
		return 0;
	}
	return r;
}

static void
take_free(struct take *t)
{
	/* a write of the take reads the input's name and the store */
	record_join(&t->rec);
	close_output(t);
	if (t->lt_open)
		live_track_free(&t->lt);
	if (t->lp_open)
		live_phones_close(&t->lp);
	if (t->fe_open)
		stream_fe_free(&t->fe);
	if (t->in_open)
		livein_close(&t->in);
	record_free(&t->rec);
	if (t->vmc_open)
		vmc_close(&t->vmc);
	model_free(&t->model);
	free(t->lat);
	free(t->row);
	free(t->line);
	if (t->st != NULL)
		store_close(t->st);
}

int
live_input_check(const struct live_opts *o, struct averr *err)
{
	static const char *const plain[] = { "default", "sysdefault", "pulse",
		"pipewire", "jack", "dsnoop", "hw", "plughw", "null", NULL };
	const char *name = o->file;
	int named = 0;

	if (o->source != LIVE_FILE || name == NULL ||
	    strchr(name, '/') != NULL || access(name, F_OK) == 0 ||
	    errno != ENOENT)
		return 0;
	named = strchr(name, ':') != NULL;
	for (size_t i = 0; !named && plain[i] != NULL; i++)
		named = strcmp(name, plain[i]) == 0;
	if (!named)
		return 0;
	return averr_set(err, "%s: no such file (an ALSA device is named "
	    "alsa:%s)", name, name);
}

int
app_live(const char *db_path, const struct live_opts *o,
    struct live_result *res, struct averr *err)
{
	struct take t;
	struct rowring rr = { NULL, NULL, 0, 0, NULL };
	struct averr end;
	int rc = -1;

	memset(res, 0, sizeof *res);
	if (live_input_check(o, err) != 0)
		return -1;
	memset(&t, 0, sizeof t);
	t.o = o;
	t.tty = -1;
	t.cue_scale = 1;
	model_init(&t.model);
	/* the phones on the drawn mouth, kept nowhere, read nothing of a
	 * store: they run where there is none, and make none */
	if ((!o->phones || o->record != NULL || o->face != NULL) &&
	    store_open(&t.st, db_path, STORE_OPEN_EXISTING, err) != 0)
		return -1;
	if (o->record != NULL && record_check(t.st, o->record,
	    &t.rec.existed, err) != 0)
		goto out;
	if (o->out == LIVE_OUT_VMC || (o->out == LIVE_OUT_VIEW &&
	    o->vmc_too)) {
		/* the receiver resolved before the take: a name that is
		 * wrong is said before any sound */
		if (vmc_open(&t.vmc, o->vmc_to != NULL ? o->vmc_to :
		    "127.0.0.1:" VMC_PORT, err) != 0)
			goto out;
		t.vmc_open = 1;
		snprintf(res->vmc_dest, sizeof res->vmc_dest, t.vmc.addr[0] !=
		    '\0' ? "%s (%s)" : "%s", t.vmc.dest, t.vmc.addr);
	}
	if (o->phones) {
		/* the rows a live set keeps: the default front end, causal */
		audio_opts_default(&t.ao);
		t.ao.cmn = FRONTEND_CMN_CAUSAL;
		audio_frontend(&t.ao, &t.fe_desc);
		t.dims = (int)audio_feature_dims(&t.ao);
	} else {
		if (run_load_model(t.st, o->run, &t.model, res->note,
		    sizeof res->note, err) != 0)
			goto out;
		if (live_model_opts(&t.model, &t.ao, err) != 0) {
			averr_prefix(err, o->run);
			goto out;
		}
		t.dims = model_inputs(&t.model);
		t.fe_desc = t.model.fe;
	}
	t.fps = t.ao.fps;
	t.lat = calloc(LAT_BINS, sizeof *t.lat);
	t.row = malloc((size_t)t.dims * sizeof *t.row);
	if (t.lat == NULL || t.row == NULL) {
		averr_set(err, "out of memory");
		goto out;
	}
	if (!o->phones) {
		if (live_track_init(&t.lt, &t.model, err) != 0)
			goto out;
		t.lt_open = 1;
	} else if (check_phones_latency(&t, 0, err) != 0) {
		goto out;
	}
	if ((rc = open_input(&t, err)) != 0) {
		if (rc == 1) {
			/* stopped while a stream's header was awaited */
			res->end = LIVE_END_SIGNAL;
			res->signal = o->stopped();
			rc = 0;
		}
		goto out;
	}
	rc = -1;
	if (o->phones && check_phones_latency(&t, 1, err) != 0)
		goto out;
	if (stream_fe_init(&t.fe, &t.ao, t.in.rate, err) != 0) {
		averr_prefix(err, t.in.name);
		goto out;
	}
	t.fe_open = 1;
	if (o->phones) {
		if (live_phones_open(&t.lp, o->ps_model, t.in.rate, err) != 0)
			goto out;
		t.lp_open = 1;
	} else if (check_latency(&t, err) != 0) {
		goto out;
	}
	res->lookahead_ms = t.lookahead_ms;
	rr.dims = (size_t)t.dims;
	rr.n = (size_t)(stream_fe_ahead(&t.fe) + (o->phones ?
	    (int)ceil(t.lookahead_ms * t.fps / 1000) + 16 :
	    live_track_wait(&t.lt))) + 2;
	rr.rows = malloc(rr.n * rr.dims * sizeof *rr.rows);
	rr.energy = malloc(rr.n * sizeof *rr.energy);
	rr.track = malloc(rr.n * 3 * sizeof *rr.track);
	if (rr.rows == NULL || rr.energy == NULL || rr.track == NULL) {
		averr_set(err, "out of memory");
		goto out;
	}
	if (o->record != NULL) {
		t.recording = 1;
		t.rec.st = t.st;
		t.rec.name = o->record;
		t.rec.rate = t.in.rate;
		t.rec.last = progress_now();
		atomic_init(&t.rec.cancel_past, -1);
		if (o->stops != NULL)
			store_set_cancel(t.st, record_cancelled, &t);
	}
	if (open_output(&t, err) != 0)
		goto out;
	rc = run_take(&t, &rr, res, err);
	if (t.recording && record_end(&t, res->end == LIVE_END_SIGNAL,
	    rc == 0 ? err : &end) != 0) {
		/* after another error, what became of the take too */
		if (rc != 0)
			snprintf(err->msg + strlen(err->msg), sizeof err->msg -
			    strlen(err->msg), "; %s", end.msg);
		rc = -1;
	}
	res->kept = t.rec.stored;
	/* the frames a reader has left waiting: as late as now */
	outq_count(&t.q, 1);
	res->median_ms = lat_quantile(&t, 0.5);
	res->p95_ms = lat_quantile(&t, 0.95);
	res->seconds = (double)t.samples / t.in.rate;
	res->refused = t.vmc.refused;
out:
	free(rr.rows);
	free(rr.energy);
	free(rr.track);
	take_free(&t);
	return rc;
}

void
live_end_line(const struct live_opts *o, const struct live_result *res,
    const char *quit, char *buf, size_t size)
{
	char how[64];

	if (res->end == LIVE_END_STREAM && res->limited)
		snprintf(how, sizeof how, "--seconds %g reached", o->seconds);
	else
		snprintf(how, sizeof how, "%s", res->end == LIVE_END_STREAM ?
		    "the sound ended" : quit);
	snprintf(buf, size, "%s after %zu frame%s (%.1f s): latency median "
	    "%.1f ms, 95%% %.1f ms (lookahead %.0f ms), %zu dropped", how,
	    res->frames, text_plural((long long)res->frames), res->seconds,
	    res->median_ms, res->p95_ms, res->lookahead_ms, res->dropped);
}
