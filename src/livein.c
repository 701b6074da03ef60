/* livein.c: where live sound comes from. */
#include "config.h"

#include "livein.h"

#include <errno.h>
#include <math.h>
#include <poll.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>
#include <unistd.h>

#ifdef HAVE_ALSA
#include <alsa/asoundlib.h>
#endif

#include "libload.h"
#include "progress.h"

/* Read n bytes, across short reads and signals, into buf; *got says
 * how many came, fewer only at the stream's end. 0, 2 when stopped says
 * so first (asked every 100 ms while nothing comes: a signal handler
 * with SA_RESTART would restart a read that waits), -1 on an error. */
static int
read_upto(int fd, void *buf, size_t n, size_t *got, const char *name,
    int (*stopped)(void), struct averr *err)
{
	*got = 0;
	while (*got < n) {
		struct pollfd pfd = { fd, POLLIN, 0 };
		ssize_t r;
		int ready;

		if (stopped != NULL && stopped())
			return 2;
		ready = poll(&pfd, 1, 100);
		if (ready == 0 || (ready < 0 && errno == EINTR))
			continue;
		r = read(fd, (char *)buf + *got, n - *got);
		if (r < 0 && (errno == EINTR || errno == EAGAIN))
			continue;
		if (r < 0)
			return averr_set(err, "%s: cannot read: %s", name,
			    strerror(errno));
		if (r == 0)
			break;
		*got += (size_t)r;
	}
	return 0;
}

/* Read exactly n bytes (a header's): 0, 1 at the end before any byte,
 * 2 when stopped says so first, -1 on an error or a cut. */
static int
read_exact(int fd, void *buf, size_t n, const char *name,
    int (*stopped)(void), struct averr *err)
{
	size_t got;
	int r = read_upto(fd, buf, n, &got, name, stopped, err);

	if (r != 0 || got == n)
		return r;
	return got == 0 ? 1 : averr_set(err, "%s: the stream ends inside its "
	    "WAV header", name);
}

static uint32_t
le32(const unsigned char *p)
{
	return (uint32_t)p[0] | (uint32_t)p[1] << 8 | (uint32_t)p[2] << 16 |
	    (uint32_t)p[3] << 24;
}

static unsigned
le16(const unsigned char *p)
{
	return (unsigned)p[0] | (unsigned)p[1] << 8;
}

/* The "fmt " chunk of size bytes in c, into f. */
static int
wav_format(const unsigned char *c, uint32_t size, const char *name,
    struct audio_raw *f, struct averr *err)
{
	unsigned tag, bits;

	if (size < 16)
		return averr_set(err, "%s: a WAV format chunk of %u bytes",
		    name, (unsigned)size);
	tag = le16(c);
	f->channels = (int)le16(c + 2);
	f->rate = le32(c + 4);
	bits = le16(c + 14);
	if (tag == 0xFFFE && size >= 26)
		tag = le16(c + 24);	/* WAVE_FORMAT_EXTENSIBLE's sub-format */
	if (f->channels < 1 || f->channels > 64)
		return averr_set(err, "%s: %d channels, expected 1 to 64", name,
		    f->channels);
	if (!(f->rate >= AUDIO_MIN_RATE && f->rate <= AUDIO_MAX_RATE))
		return averr_set(err, "%s: sample rate %g Hz, expected %d to %d",
		    name, f->rate, AUDIO_MIN_RATE, AUDIO_MAX_RATE);
	if (tag == 1 && (bits == 8 || bits == 16 || bits == 24 || bits == 32))
		f->format = bits == 8 ? AUDIO_PCM_U8 : bits == 16 ? AUDIO_PCM_S16 :
		    bits == 24 ? AUDIO_PCM_S24 : AUDIO_PCM_S32;
	else if (tag == 3 && (bits == 32 || bits == 64))
		f->format = bits == 32 ? AUDIO_PCM_F32 : AUDIO_PCM_F64;
	else
		return averr_set(err, "%s: WAV format %u of %u bits: live reads "
		    "PCM of 8 to 32 bits and float", name, tag, bits);
	return 0;
}

/* What wav_header returns for read_exact's r inside a chunk: 1 when
 * stopped, -1 with err set, also when the stream ended at the chunk's
 * first byte (read_exact's 1, which leaves err alone). */
static int
header_cut(const struct livein *in, int r, struct averr *err)
{
	if (r == 2)
		return 1;
	if (r == 1)
		averr_set(err, "%s: the stream ends inside its WAV header",
		    in->name);
	return -1;
}

/* Read the WAV header from in->fd up to the first byte of the data;
 * 0, 1 when stopped says so first, -1. */
static int
wav_header(struct livein *in, int (*stopped)(void), struct averr *err)
{
	unsigned char h[12], c[8], body[64];
	int have_fmt = 0, r;

	if ((r = read_exact(in->fd, h, 12, in->name, stopped, err)) == 2)
		return 1;
	if (r != 0)
		return r > 0 ? averr_set(err, "%s: no samples", in->name) : -1;
	if (memcmp(h, "RIFF", 4) != 0 || memcmp(h + 8, "WAVE", 4) != 0)
		return averr_set(err, "%s: not a WAV stream (for raw PCM give "
		    "--raw RATE,FORMAT,CHANNELS)", in->name);
	for (;;) {
		uint32_t size;

		if ((r = read_exact(in->fd, c, 8, in->name, stopped, err)) == 2)
			return 1;
		if (r != 0)
			return r > 0 ? averr_set(err, "%s: no data chunk",
			    in->name) : -1;
		size = le32(c + 4);
		if (memcmp(c, "data", 4) == 0) {
			if (!have_fmt)
				return averr_set(err, "%s: data before the WAV "
				    "format", in->name);
			/* 0 and 0xFFFFFFFF: a stream's header, whose size
			 * nobody knew when it was written */
			in->sized = size != 0 && size != 0xFFFFFFFFu;
			in->data_left = size;
			return 0;
		}
		if (memcmp(c, "fmt ", 4) == 0) {
			if (size > sizeof body)
				return averr_set(err, "%s: a WAV format chunk "
				    "of %u bytes", in->name, (unsigned)size);
			if ((r = read_exact(in->fd, body, size + (size & 1),
			    in->name, stopped, err)) != 0)
				return header_cut(in, r, err);
			if (wav_format(body, size, in->name, &in->fmt, err) != 0)
				return -1;
			have_fmt = 1;
			continue;
		}
		/* any other chunk is skipped */
		for (uint64_t left = (uint64_t)size + (size & 1); left > 0;) {
			size_t n = left > sizeof body ? sizeof body :
			    (size_t)left;

			if ((r = read_exact(in->fd, body, n, in->name, stopped,
			    err)) != 0)
				return header_cut(in, r, err);
			left -= n;
		}
	}
}

int
livein_open_fd(struct livein *in, int fd, const char *name,
    const struct audio_raw *raw, int (*stopped)(void), struct averr *err)
{
	int r;

	memset(in, 0, sizeof *in);
	in->kind = LIVEIN_FD;
	in->fd = fd;
	in->name = name;
	if (raw != NULL) {
		/* the first bytes, kept as the first samples, unless they
		 * are a sound file's header (audio_raw_check) */
		size_t got;

		in->fmt = *raw;
		if ((r = read_upto(fd, in->carry, 12, &got, name, stopped,
		    err)) != 0)
			return r == 2 ? 1 : -1;
		in->carry_n = got;
		if (audio_raw_check(in->carry, got, name, err) != 0)
			return -1;
	} else if ((r = wav_header(in, stopped, err)) != 0)
		return r;
	in->rate = in->fmt.rate;
	return 0;
}

int
livein_open_paced(struct livein *in, const char *path, double rate,
    struct averr *err)
{
	memset(in, 0, sizeof *in);
	in->kind = LIVEIN_PACED;
	in->name = path;
	if (audio_load(path, &in->sig, err) != 0)
		return -1;
	if (rate > 0 && rate != in->sig.rate) {
		struct audio_signal at;

		if (audio_resample(&in->sig, rate, &at, err) != 0) {
			averr_prefix(err, path);
			audio_signal_free(&in->sig);
			return -1;
		}
		audio_signal_free(&in->sig);
		in->sig = at;
	}
	in->rate = in->sig.rate;
	/* the clock starts at the first read, as a sound card's capture
	 * does: what live sets up after opening (the run's measures, the
	 * recogniser) does not make the first frames late */
	in->start = -1;
	return 0;
}

/* One sample of f at p, in [-1, 1]. */
static double
sample_at(const unsigned char *p, enum audio_pcm f)
{
	switch (f) {
	case AUDIO_PCM_U8:
		return ((double)p[0] - 128) / 128;
	case AUDIO_PCM_S16:
		return (double)(int16_t)le16(p) / 32768;
	case AUDIO_PCM_S24: {
		uint32_t v = (uint32_t)p[0] | (uint32_t)p[1] << 8 |
		    (uint32_t)p[2] << 16;

		if (v & 0x800000u)
			v |= 0xFF000000u;
		return (double)(int32_t)v / 8388608;
	}
	case AUDIO_PCM_S32:
		return (double)(int32_t)le32(p) / 2147483648.0;
	case AUDIO_PCM_F32: {
		uint32_t v = le32(p);
		float x;

		memcpy(&x, &v, sizeof x);
		return x;
	}
	default: {
		uint64_t v = (uint64_t)le32(p) | (uint64_t)le32(p + 4) << 32;
		double x;

		memcpy(&x, &v, sizeof x);
		return x;
	}
	}
}

void
livein_wake_on_write(struct livein *in, int fd)
{
	in->waking = fd >= 0;
	in->wake_fd = fd;
}

/* poll the n descriptors of the source (n < 16) for ms, and the one to
 * wake on when set: the count of the source's that are ready, 0 when
 * none is (the time passed, or the one to wake on can be written to),
 * -1 on a signal or an error. A signal ends the wait: poll is never
 * restarted. */
static int
wait_input(const struct livein *in, struct pollfd *pfd, int n, int ms)
{
	struct pollfd all[16];
	int ready = 0;

	memcpy(all, pfd, (size_t)n * sizeof *pfd);
	if (in->waking)
		all[n] = (struct pollfd){ in->wake_fd, POLLOUT, 0 };
	if (poll(all, (nfds_t)(n + in->waking), ms) < 0)
		return -1;
	for (int k = 0; k < n; k++) {
		pfd[k].revents = all[k].revents;
		ready += all[k].revents != 0;
	}
	return ready;
}

/* Samples from the descriptor: whole sample frames, the rest kept. */
static int
read_fd(struct livein *in, double *x, size_t max, size_t *n,
    struct averr *err)
{
	size_t bs = audio_pcm_bytes(in->fmt.format), fb = bs *
	    (size_t)in->fmt.channels, frames;
	unsigned char buf[LIVEIN_CHUNK * 8 * 4];
	size_t want = max < LIVEIN_CHUNK ? max : LIVEIN_CHUNK, have, ask;
	ssize_t r = 0;

	struct pollfd pfd = { in->fd, POLLIN, 0 };

	if (want * fb > sizeof buf)
		want = sizeof buf / fb;
	if (want == 0)
		return LIVEIN_AGAIN;
	/* the data's end, when the header gave its size: what follows is
	 * another chunk, not sound */
	if (in->sized && in->data_left == 0)
		return LIVEIN_END;
	memcpy(buf, in->carry, in->carry_n);
	/* whole sample frames kept back (a raw stream's first bytes) go
	 * out before anything more is read */
	if (in->carry_n < fb) {
		/* a signal handler with SA_RESTART would restart a read:
		 * poll, which never is, lets a stop be seen within 100 ms */
		if (wait_input(in, &pfd, 1, 100) <= 0)
			return LIVEIN_AGAIN;
		ask = want * fb - in->carry_n;
		if (in->sized && ask > in->data_left)
			ask = (size_t)in->data_left;
		r = read(in->fd, buf + in->carry_n, ask);
		if (r < 0 && errno == EINTR)
			return LIVEIN_AGAIN;
		if (r < 0)
			return averr_set(err, "%s: cannot read: %s", in->name,
			    strerror(errno));
		if (r == 0)
			return LIVEIN_END;
		if (in->sized)
			in->data_left -= (uint64_t)r;
	}
	have = in->carry_n + (size_t)r;
	frames = have / fb;
	if (frames > want)
		frames = want;
	for (size_t i = 0; i < frames; i++) {
		double sum = 0;

		for (int c = 0; c < in->fmt.channels; c++)
			sum += sample_at(buf + i * fb + (size_t)c * bs,
			    in->fmt.format);
		sum /= in->fmt.channels;
		if (!isfinite(sum))
			return averr_set(err, "%s: a sample is not finite",
			    in->name);
		x[i] = sum;
	}
	in->carry_n = have - frames * fb;
	memcpy(in->carry, buf + frames * fb, in->carry_n);
	*n = frames;
	return frames > 0 ? LIVEIN_DATA : LIVEIN_AGAIN;
}

double
livein_due(const struct livein *in)
{
	size_t chunk = (size_t)(in->rate / 100);

	if (in->kind != LIVEIN_PACED)
		return 0;
	if (in->start < 0)
		return progress_now();
	if (chunk < 1)
		chunk = 1;
	return in->start + (double)(in->pos + chunk) / in->rate;
}

double
livein_came(const struct livein *in, double now)
{
	double due;

	if (in->kind != LIVEIN_PACED || in->start < 0)
		return now;
	due = in->start + (double)in->pos / in->rate;
	return due < now ? due : now;
}

/* A paced file: the next 10 ms once their last sample is due. */
static int
read_paced(struct livein *in, double *x, size_t max, size_t *n)
{
	size_t chunk = (size_t)(in->rate / 100), left = in->sig.n - in->pos;
	double due, now = progress_now();

	if (in->start < 0)
		in->start = now;
	due = livein_due(in);

	if (left == 0)
		return LIVEIN_END;
	if (due > now && in->waking) {
		/* the whole milliseconds to wait, never past the due time
		 * (the rest below), unless the descriptor to wake on can be
		 * written to first (or a signal comes) */
		struct pollfd w = { in->wake_fd, POLLOUT, 0 };
		int ms = (int)((due - now) * 1000);

		if (ms > 0 && poll(&w, 1, ms) != 0)
			return LIVEIN_AGAIN;
		now = progress_now();
	}
	if (due > now) {
		struct timespec ts;
		double d = due - now;

		ts.tv_sec = (time_t)d;
		ts.tv_nsec = (long)((d - (double)ts.tv_sec) * 1e9);
		if (nanosleep(&ts, NULL) != 0)
			return LIVEIN_AGAIN;
	}
	if (chunk < 1)
		chunk = 1;
	if (chunk > max)
		chunk = max;
	if (chunk > left)
		chunk = left;
	memcpy(x, in->sig.x + in->pos, chunk * sizeof *x);
	in->pos += chunk;
	*n = chunk;
	return LIVEIN_DATA;
}

#ifdef HAVE_ALSA
/* ALSA's own messages would make a second line after avanim's. */
static void
alsa_quiet(const char *file, int line, const char *function, int err,
    const char *fmt, ...)
{
	(void)file;
	(void)line;
	(void)function;
	(void)err;
	(void)fmt;
}

int
livein_open_alsa(struct livein *in, const char *device, double rate,
    struct averr *err)
{
	snd_pcm_t *pcm;
	int e;

	memset(in, 0, sizeof *in);
	in->kind = LIVEIN_ALSA;
	in->name = device != NULL ? device : "default";
	in->rate = rate;
	if (libload_alsa(err) != 0)
		return -1;
	snd_lib_error_set_handler(alsa_quiet);
	/* non-blocking: a read that waits for the card would wait on
	 * through SIGINT (ALSA restarts its poll), so that a card that
	 * stops giving sound would hold live for good; read_alsa waits
	 * itself, 100 ms at a time. A device another program holds is
	 * refused at once rather than waited for. */
	if ((e = snd_pcm_open(&pcm, in->name, SND_PCM_STREAM_CAPTURE,
	    SND_PCM_NONBLOCK)) < 0)
		return averr_set(err, "alsa:%s: cannot open it for capture: %s",
		    in->name, e == -ENOENT ? "no such device ('arecord -L' "
		    "lists the devices there are)" : snd_strerror(e));
	/* 30 ms of buffer: a period of about 10 ms reaches us at a time */
	if ((e = snd_pcm_set_params(pcm, SND_PCM_FORMAT_S16_LE,
	    SND_PCM_ACCESS_RW_INTERLEAVED, 1, (unsigned)rate, 1, 30000)) < 0) {
		snd_pcm_close(pcm);
		return averr_set(err, "alsa:%s: cannot capture mono 16-bit at "
		    "%g Hz: %s", in->name, rate, snd_strerror(e));
	}
	in->pcm_buf = malloc(LIVEIN_CHUNK * sizeof *in->pcm_buf);
	if (in->pcm_buf == NULL) {
		snd_pcm_close(pcm);
		return averr_set(err, "out of memory");
	}
	in->pcm = pcm;
	return 0;
}

/* Wait at most ms for the card to have samples (or an error to
 * report); 0 either way, -1 when its descriptors cannot be had. A
 * signal ends the wait: poll is never restarted. */
static int
wait_alsa(struct livein *in, int ms, struct averr *err)
{
	struct pollfd pfd[16];
	unsigned short revents;
	int count = snd_pcm_poll_descriptors_count(in->pcm), got;

	/* one place is kept for the descriptor to wake on */
	if (count < 1 || count > (int)(sizeof pfd / sizeof pfd[0]) - 1)
		return averr_set(err, "alsa:%s: %d poll descriptors", in->name,
		    count);
	if ((got = snd_pcm_poll_descriptors(in->pcm, pfd, (unsigned)count)) < 0)
		return averr_set(err, "alsa:%s: %s", in->name,
		    snd_strerror(got));
	if (wait_input(in, pfd, got, ms) > 0)
		/* what the descriptors say, for the plugins that must see
		 * it (PulseAudio's runs its main loop here); the read
		 * that follows says what it means */
		(void)snd_pcm_poll_descriptors_revents(in->pcm, pfd,
		    (unsigned)got, &revents);
	return 0;
}

static int
read_alsa(struct livein *in, double *x, size_t max, size_t *n,
    struct averr *err)
{
	size_t want = (size_t)(in->rate / 100);
	snd_pcm_sframes_t r;

	if (want > max)
		want = max;
	if (want > LIVEIN_CHUNK)
		want = LIVEIN_CHUNK;
	/* the first read starts capture; after that, what has come (up
	 * to want), or -EAGAIN when nothing has */
	r = snd_pcm_readi(in->pcm, in->pcm_buf, (snd_pcm_uframes_t)want);
	if (r == -EAGAIN) {
		/* nothing yet: back to the caller within 100 ms, so that a
		 * stop is seen while the card gives nothing */
		if (wait_alsa(in, 100, err) != 0)
			return LIVEIN_ERROR;
		return LIVEIN_AGAIN;
	}
	if (r == -EINTR)
		return LIVEIN_AGAIN;
	if (r < 0) {
		/* an overrun: the samples lost are lost, capture goes on */
		int e = snd_pcm_recover(in->pcm, (int)r, 1);

		if (e < 0)
			return averr_set(err, "alsa:%s: %s", in->name,
			    snd_strerror(e));
		return LIVEIN_AGAIN;
	}
	if (r == 0)
		return LIVEIN_AGAIN;
	for (snd_pcm_sframes_t i = 0; i < r; i++)
		x[i] = (double)in->pcm_buf[i] / 32768;
	*n = (size_t)r;
	return LIVEIN_DATA;
}
#else
int
livein_open_alsa(struct livein *in, const char *device, double rate,
    struct averr *err)
{
	memset(in, 0, sizeof *in);
	(void)device;
	(void)rate;
	return libload_alsa(err);
}

static int
read_alsa(struct livein *in, double *x, size_t max, size_t *n,
    struct averr *err)
{
	(void)in;
	(void)x;
	(void)max;
	(void)n;
	return averr_set(err, "no ALSA");
}
#endif

int
livein_read(struct livein *in, double *x, size_t max, size_t *n,
    struct averr *err)
{
	*n = 0;
	switch (in->kind) {
	case LIVEIN_FD:
		return read_fd(in, x, max, n, err);
	case LIVEIN_PACED:
		return read_paced(in, x, max, n);
	default:
		return read_alsa(in, x, max, n, err);
	}
}

void
livein_close(struct livein *in)
{
#ifdef HAVE_ALSA
	if (in->pcm != NULL)
		snd_pcm_close(in->pcm);
#endif
	free(in->pcm_buf);
	audio_signal_free(&in->sig);
	memset(in, 0, sizeof *in);
}
