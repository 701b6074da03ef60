/* ffaudio.c: sound libsndfile does not read, decoded by ffmpeg into a
 * WAV in memory. */
#include "config.h"

#include "ffaudio.h"

#include <errno.h>
#include <fcntl.h>
#include <poll.h>
#include <signal.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <strings.h>
#include <sys/wait.h>
#include <unistd.h>

#include "audio.h"
#include "child.h"
#include "fileio.h"
#include "mp4.h"
#include "vec.h"

/* The kinds libsndfile reads, as the messages name them. */
#define KINDS "not a sound file avanim can read (WAV, FLAC, OGG or MP3)"

/* What ffmpeg says when the file has no stream -map 0:a:0 matches. */
#define NO_STREAM "matches no streams"

/* The little-endian number of n (2 or 4) bytes at p. */
static uint32_t
get_le(const unsigned char *p, int n)
{
	uint32_t v = 0;

	for (int k = n - 1; k >= 0; k--)
		v = v << 8 | p[k];
	return v;
}

static void
put_le32(unsigned char *p, uint32_t v)
{
	for (int k = 0; k < 4; k++)
		p[k] = (unsigned char)(v >> (8 * k));
}

/* The format chunk's body (len bytes at f) as asked for: PCM (plain or
 * extensible), 16 bits, channels and rate within avanim's limits. */
static int
check_fmt(const unsigned char *f, uint32_t len, const char *name,
    int *block, struct averr *err)
{
	uint32_t tag, ch, rate, align, bits;

	if (len < 16)
		return averr_set(err, "%s: ffmpeg did not give the WAV asked "
		    "for (a format chunk of %lu bytes)", name,
		    (unsigned long)len);
	tag = get_le(f, 2);
	ch = get_le(f + 2, 2);
	rate = get_le(f + 4, 4);
	align = get_le(f + 12, 2);
	bits = get_le(f + 14, 2);
	/* WAVE_FORMAT_EXTENSIBLE (more than two channels) names PCM in the
	 * first two bytes of its subformat */
	if (tag == 0xFFFE && len >= 40 && get_le(f + 24, 2) == 1)
		tag = 1;
	if (tag != 1 || bits != 16)
		return averr_set(err, "%s: ffmpeg did not give the 16-bit PCM "
		    "WAV asked for (format %#lx, %lu bits)", name,
		    (unsigned long)tag, (unsigned long)bits);
	if (ch < 1 || ch > AUDIO_MAX_CHANNELS)
		return averr_set(err, "%s: %lu channels, expected 1 to %d", name,
		    (unsigned long)ch, AUDIO_MAX_CHANNELS);
	if (rate < AUDIO_MIN_RATE || rate > AUDIO_MAX_RATE)
		return averr_set(err, "%s: sample rate %lu Hz, expected %d to %d",
		    name, (unsigned long)rate, AUDIO_MIN_RATE, AUDIO_MAX_RATE);
	if (align != 2 * ch)
		return averr_set(err, "%s: ffmpeg did not give the WAV asked "
		    "for (blocks of %lu bytes for %lu channels)", name,
		    (unsigned long)align, (unsigned long)ch);
	*block = (int)align;
	return 0;
}

int
ffaudio_check_wav(unsigned char *w, size_t n, const char *name,
    struct averr *err)
{
	size_t at = 12;
	int block = 0;

	if (n < 12 || memcmp(w, "RIFF", 4) != 0 || memcmp(w + 8, "WAVE",
	    4) != 0)
		return averr_set(err, "%s: ffmpeg did not give the WAV asked "
		    "for (%s)", name, n == 0 ? "nothing came" : "no RIFF WAVE "
		    "header");
	while (at + 8 <= n) {
		uint32_t len = get_le(w + at + 4, 4);
		size_t have = n - (at + 8), bytes;

		if (memcmp(w + at, "data", 4) == 0) {
			if (block == 0)
				return averr_set(err, "%s: ffmpeg did not give "
				    "the WAV asked for (its sound comes before "
				    "its format)", name);
			/* on a pipe ffmpeg cannot go back to write the
			 * size: it leaves the largest there is */
			if (len != UINT32_MAX && len != have)
				return averr_set(err, "%s: ffmpeg's WAV says %lu "
				    "bytes of sound, and %zu came", name,
				    (unsigned long)len, have);
			bytes = have;
			if (bytes == 0)
				return averr_set(err, "%s: no samples in its "
				    "audio stream", name);
			if (bytes % (size_t)block != 0)
				return averr_set(err, "%s: ffmpeg's sound ends "
				    "inside a sample frame (%zu bytes, frames of "
				    "%d)", name, bytes, block);
			if (bytes / (size_t)block > AUDIO_MAX_SAMPLES)
				return averr_set(err, "%s: %zu samples, more than "
				    "the %zu avanim reads", name,
				    bytes / (size_t)block, AUDIO_MAX_SAMPLES);
			if (n - 8 > UINT32_MAX)
				return averr_set(err, "%s: %zu bytes of sound, "
				    "more than a WAV holds", name, bytes);
			put_le32(w + 4, (uint32_t)(n - 8));
			put_le32(w + at + 4, (uint32_t)bytes);
			return 0;
		}
		if (len > have)
			break;
		if (memcmp(w + at, "fmt ", 4) == 0 && check_fmt(w + at + 8, len,
		    name, &block, err) != 0)
			return -1;
		at += 8 + (size_t)len + (len & 1);
	}
	return averr_set(err, "%s: ffmpeg did not give the WAV asked for (no "
	    "sound chunk)", name);
}

/*
 * ffmpeg's reason, from the messages in log: the first line, without
 * the "[demuxer @ 0x...] " it may begin with nor the file's name, control
 * characters made '?', into out. Empty when there is none.
 */
static void
first_reason(const char *log, const char *url, const char *path, char *out,
    size_t outsz)
{
	const char *p = log, *end;
	size_t n, k = 0;

	out[0] = '\0';
	while (*p == '\n' || *p == '\r' || *p == ' ' || *p == '\t')
		p++;
	if (*p == '\0')
		return;
	end = p + strcspn(p, "\r\n");
	if (*p == '[') {
		const char *q = strstr(p, " @ ");
		const char *r = q != NULL && q < end ? strstr(q, "] ") : NULL;

		if (r != NULL && r < end)
			p = r + 2;
	}
	n = strlen(url);
	if ((size_t)(end - p) > n + 2 && strncmp(p, url, n) == 0 &&
	    p[n] == ':' && p[n + 1] == ' ')
		p += n + 2;
	n = strlen(path);
	if ((size_t)(end - p) > n + 2 && strncmp(p, path, n) == 0 &&
	    p[n] == ':' && p[n + 1] == ' ')
		p += n + 2;
	for (; p < end && k + 1 < outsz && k < 300; p++)
		out[k++] = (unsigned char)*p < 0x20 || *p == 0x7f ? '?' : *p;
	out[k] = '\0';
}

/* Read ffmpeg's standard output (into *w, *n bytes, *cap room) and its
 * messages (the first logsz - 1 bytes into log) until both end, asking
 * stop (may be NULL) every 100 ms. 0, or -1 saying why (the caller kills
 * ffmpeg). */
static int
drain(int out_fd, int log_fd, progress_fn stop, void *stop_ctx,
    unsigned char **w, size_t *n, size_t *cap, char *log, size_t logsz,
    const char *path, struct averr *err)
{
	enum { CHUNK = 65536 };
	struct pollfd p[2] = { { out_fd, POLLIN, 0 }, { log_fd, POLLIN, 0 } };
	size_t logn = 0;

	log[0] = '\0';
	while (p[0].fd >= 0 || p[1].fd >= 0) {
		int ready = poll(p, 2, stop != NULL ? 100 : -1);

		/* a signal's handler only sets a flag: stop asks for it */
		if (stop != NULL && stop(stop_ctx, 0, 0, "decoding") != 0)
			return averr_set(err, "%s: stopped by a signal while "
			    "ffmpeg decoded it", path);
		if (ready == 0)
			continue;
		if (ready < 0) {
			if (errno == EINTR)
				continue;
			return averr_set(err, "%s: reading ffmpeg: %s", path,
			    strerror(errno));
		}
		if (p[0].fd >= 0 && p[0].revents != 0) {
			ssize_t got;

			if (*n >= FILE_MAX_BYTES)
				return averr_set(err, "%s: its sound decodes to "
				    "more than the %zu MiB avanim reads", path,
				    FILE_MAX_BYTES >> 20);
			if (VEC_GROW_FROM(*w, *n + CHUNK, *cap, CHUNK) != 0)
				return averr_set(err, "%s: out of memory for its "
				    "sound", path);
			got = read(p[0].fd, *w + *n, *cap - *n);
			if (got < 0 && errno != EINTR && errno != EAGAIN)
				return averr_set(err, "%s: reading ffmpeg: %s",
				    path, strerror(errno));
			if (got == 0)
				p[0].fd = -1;
			if (got > 0)
				*n += (size_t)got;
		}
		if (p[1].fd >= 0 && p[1].revents != 0) {
			char buf[4096];
			ssize_t got = read(p[1].fd, buf, sizeof buf);

			if (got < 0 && errno != EINTR && errno != EAGAIN)
				return averr_set(err, "%s: reading ffmpeg: %s",
				    path, strerror(errno));
			if (got == 0)
				p[1].fd = -1;
			for (ssize_t k = 0; k < got && logn + 1 < logsz; k++)
				log[logn++] = buf[k];
			log[logn] = '\0';
		}
	}
	return 0;
}

/* Whether path is named as samples without a header are (.raw, .pcm),
 * which ffmpeg cannot tell from anything else. */
static int
headerless_name(const char *path)
{
	size_t n = strlen(path);

	return n >= 4 && (strcasecmp(path + n - 4, ".raw") == 0 ||
	    strcasecmp(path + n - 4, ".pcm") == 0);
}

/* What went wrong, from ffmpeg's wait status and its first message. */
static int
failed(const char *path, int status, const char *reason, struct averr *err)
{
	if (strstr(reason, NO_STREAM) != NULL &&
	    strncmp(reason, "Stream map", 10) == 0)
		return averr_set(err, "%s: has no audio stream", path);
	if (headerless_name(path))
		return averr_set(err, "%s: samples without a header, it seems "
		    "(ffmpeg cannot decode it: %s); give their rate, format "
		    "and channels with --raw, as 16000,s16,1", path,
		    reason[0] != '\0' ? reason : "no message");
	if (reason[0] != '\0')
		return averr_set(err, "%s: " KINDS ", and ffmpeg cannot decode "
		    "it: %s", path, reason);
	if (WIFSIGNALED(status))
		return averr_set(err, "%s: " KINDS ", and ffmpeg died of signal "
		    "%d decoding it", path, WTERMSIG(status));
	return averr_set(err, "%s: " KINDS ", and ffmpeg cannot decode it "
	    "(exit status %d)", path, WIFEXITED(status) ?
	    WEXITSTATUS(status) : -1);
}

int
ffaudio_wav(const char *path, progress_fn stop, void *stop_ctx,
    unsigned char **wav, size_t *size, struct averr *err)
{
	char ffmpeg[4096], log[4096], reason[320];
	char *url, *argv[40];
	unsigned char *w = NULL;
	size_t n = 0, cap = 0, ulen = strlen(path) + 6;
	int out[2], msg[2], status = 0, k = 0, rc;
	pid_t pid;
	struct averr none;

	*wav = NULL;
	*size = 0;
	if (mp4_find_ffmpeg(ffmpeg, sizeof ffmpeg, &none) != 0 &&
	    headerless_name(path))
		return averr_set(err, "%s: samples without a header, it seems; "
		    "give their rate, format and channels with --raw, as "
		    "16000,s16,1", path);
	if (mp4_find_ffmpeg(ffmpeg, sizeof ffmpeg, &none) != 0)
		return averr_set(err, "%s: " KINDS "; reading M4A, WebM or the "
		    "sound of a video needs ffmpeg (apt-get install ffmpeg)",
		    path);
	/* file: keeps a name that looks like a protocol (http:, pipe:) or
	 * an option a file's */
	if ((url = malloc(ulen)) == NULL)
		return averr_set(err, "%s: out of memory", path);
	snprintf(url, ulen, "file:%s", path);
	argv[k++] = ffmpeg;
	argv[k++] = "-nostdin";
	argv[k++] = "-hide_banner";
	argv[k++] = "-loglevel";
	argv[k++] = "error";
	argv[k++] = "-xerror";
	/* a playlist posing as a recording reads no other file or URL */
	argv[k++] = "-protocol_whitelist";
	argv[k++] = "file";
	argv[k++] = "-i";
	argv[k++] = url;
	argv[k++] = "-map";
	argv[k++] = "0:a:0";
	argv[k++] = "-vn";
	argv[k++] = "-sn";
	argv[k++] = "-dn";
	argv[k++] = "-map_metadata";
	argv[k++] = "-1";
	argv[k++] = "-fflags";
	argv[k++] = "+bitexact";
	argv[k++] = "-flags:a";
	argv[k++] = "+bitexact";
	argv[k++] = "-c:a";
	argv[k++] = "pcm_s16le";
	argv[k++] = "-f";
	argv[k++] = "wav";
	argv[k++] = "pipe:1";
	argv[k] = NULL;
	if (pipe(out) != 0) {
		free(url);
		return averr_set(err, "%s: cannot make a pipe: %s", path,
		    strerror(errno));
	}
	if (pipe(msg) != 0) {
		close(out[0]);
		close(out[1]);
		free(url);
		return averr_set(err, "%s: cannot make a pipe: %s", path,
		    strerror(errno));
	}
	for (int j = 0; j < 2; j++) {
		fcntl(out[j], F_SETFD, FD_CLOEXEC);
		fcntl(msg[j], F_SETFD, FD_CLOEXEC);
	}
	rc = child_spawn(&pid, ffmpeg, argv, -1, out[1], msg[1], NULL, SIGKILL,
	    NULL, err);
	close(out[1]);
	close(msg[1]);
	if (rc != 0) {
		close(out[0]);
		close(msg[0]);
		free(url);
		return averr_prefix(err, path);
	}
	rc = drain(out[0], msg[0], stop, stop_ctx, &w, &n, &cap, log,
	    sizeof log, path, err);
	close(out[0]);
	close(msg[0]);
	if (rc != 0) {
		child_kill_wait(pid, NULL);
		free(w);
		free(url);
		return -1;
	}
	while (waitpid(pid, &status, 0) < 0 && errno == EINTR)
		;
	/* the name ffmpeg gives the file is the URL it was given */
	first_reason(log, url, path, reason, sizeof reason);
	free(url);
	if (!WIFEXITED(status) || WEXITSTATUS(status) != 0 ||
	    reason[0] != '\0') {
		free(w);
		return failed(path, status, reason, err);
	}
	if (ffaudio_check_wav(w, n, path, err) != 0) {
		free(w);
		return -1;
	}
	*wav = w;
	*size = n;
	return 0;
}
