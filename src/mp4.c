/* mp4.c: MP4 video (H.264 when it can) made by ffmpeg from a Y4M pipe. */
#include "config.h"

#include "mp4.h"

#include <errno.h>
#include <fcntl.h>
#include <signal.h>
#include <stdint.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include "child.h"

extern char **environ;

int
mp4_find_ffmpeg(char *out, size_t outsz, struct averr *err)
{
	const char *path = getenv("PATH");

	while (path != NULL && *path != '\0') {
		size_t n = strcspn(path, ":");
		struct stat sb;

		if (n > 0 && (size_t)snprintf(out, outsz, "%.*s/ffmpeg",
		    (int)n, path) < outsz && stat(out, &sb) == 0 &&
		    S_ISREG(sb.st_mode) && access(out, X_OK) == 0)
			return 0;
		path += n;
		if (*path == ':')
			path++;
	}
	return averr_set(err, "ffmpeg is not on the PATH, and MP4 needs it: "
	    "install ffmpeg (apt-get install ffmpeg) or use --format y4m or "
	    "png");
}

/* Start argv[0] with its standard input from in_fd (or /dev/null when
 * -1), standard output to out_fd (or /dev/null) and standard error to
 * the file errpath (or /dev/null): in a process group of its own, killed
 * when avanim dies (child_spawn). */
static int
spawn(pid_t *pid, char *const argv[], int in_fd, int out_fd,
    const char *errpath)
{
	struct averr err;

	return child_spawn(pid, argv[0], argv, in_fd, out_fd, -1, errpath,
	    SIGKILL, NULL, &err);
}

static int
wait_exit(pid_t pid)
{
	int status;

	while (waitpid(pid, &status, 0) < 0)
		if (errno != EINTR)
			return -1;
	return WIFEXITED(status) ? WEXITSTATUS(status) : 128 +
	    (WIFSIGNALED(status) ? WTERMSIG(status) : 0);
}

void
mp4_coded_size(int width, int height, int *cw, int *ch)
{
	*cw = width + (width & 1);
	*ch = height + (height & 1);
}

int
mp4_open(struct mp4_writer *m, const char *path, int width, int height,
    int channels, double fps, const char *audio, struct averr *err)
{
	char ffmpeg[4096];
	char *argv[40];
	int fds[2], k = 0, cw, ch;

	memset(m, 0, sizeof *m);
	m->pid = -1;
	if (mp4_find_ffmpeg(ffmpeg, sizeof ffmpeg, err) != 0)
		return -1;
	if (snprintf(m->path, sizeof m->path, "%s", path) >=
	    (int)sizeof m->path || snprintf(m->shown, sizeof m->shown, "%s",
	    path) >= (int)sizeof m->shown || snprintf(m->log, sizeof m->log, "%s.log",
	    path) >= (int)sizeof m->log)
		return averr_set(err, "%s: path too long", path);
	argv[k++] = ffmpeg;
	argv[k++] = "-hide_banner";
	argv[k++] = "-loglevel";
	argv[k++] = "error";
	argv[k++] = "-y";
	argv[k++] = "-f";
	argv[k++] = "yuv4mpegpipe";
	argv[k++] = "-i";
	argv[k++] = "pipe:0";
	if (audio != NULL) {
		argv[k++] = "-i";
		argv[k++] = (char *)audio;
	}
	argv[k++] = "-map";
	argv[k++] = "0:v:0";
	if (audio != NULL) {
		argv[k++] = "-map";
		argv[k++] = "1:a:0";
		argv[k++] = "-c:a";
		argv[k++] = "aac";
		argv[k++] = "-b:a";
		argv[k++] = "128k";
	}
	/*
	 * No -c:v: ffmpeg's MP4 muxer takes H.264 (libx264) when ffmpeg
	 * was built with it and MPEG-4 part 2 otherwise, which is the choice
	 * wanted, made without starting ffmpeg a second time to list its
	 * encoders (that costs as much as a short video). Each encoder
	 * takes the options it knows: -preset and -crf are libx264's,
	 * -q:v is MPEG-4's (libx264 ignores it when -crf is given); ffmpeg
	 * warns of the unused ones below the log level asked for.
	 */
	argv[k++] = "-preset";
	argv[k++] = "veryfast";
	argv[k++] = "-crf";
	argv[k++] = "18";
	argv[k++] = "-q:v";
	argv[k++] = "3";
	argv[k++] = "-pix_fmt";
	argv[k++] = "yuv420p";
	argv[k++] = "-movflags";
	argv[k++] = "+faststart";
	argv[k++] = (char *)path;
	argv[k] = NULL;
	if (pipe(fds) != 0)
		return averr_set(err, "%s: cannot make a pipe: %s", path,
		    strerror(errno));
	fcntl(fds[0], F_SETFD, FD_CLOEXEC);
	fcntl(fds[1], F_SETFD, FD_CLOEXEC);
	if (spawn(&m->pid, argv, fds[0], -1, m->log) != 0) {
		int e = errno;

		close(fds[0]);
		close(fds[1]);
		return averr_set(err, "%s: cannot start ffmpeg: %s", path,
		    strerror(e));
	}
	close(fds[0]);
	m->pipe = fdopen(fds[1], "wb");
	if (m->pipe == NULL) {
		close(fds[1]);
		wait_exit(m->pid);
		return averr_set(err, "%s: out of memory", path);
	}
	/* H.264 in 4:2:0 needs even sides: ffmpeg's pad filter would drop
	 * an odd last column, so the frames come padded. */
	mp4_coded_size(width, height, &cw, &ch);
	if ((cw != width || ch != height) &&
	    image_init(&m->pad, cw, ch, channels, err) != 0) {
		mp4_close(m, 1, NULL);
		return averr_prefix(err, path);
	}
	if (y4m_open(&m->y4m, m->pipe, path, cw, ch, channels, fps,
	    err) != 0) {
		mp4_close(m, 1, NULL);
		return -1;
	}
	return 0;
}

/* img into pad (one pixel wider or taller, or both), the last column
 * and row copied into the extra ones. */
static void
pad_frame(struct image *pad, const struct image *img)
{
	size_t c = (size_t)img->channels, row = (size_t)img->width * c;
	size_t prow = (size_t)pad->width * c;

	for (int y = 0; y < pad->height; y++) {
		int sy = y < img->height ? y : img->height - 1;
		uint8_t *d = pad->px + (size_t)y * prow;

		memcpy(d, img->px + (size_t)sy * row, row);
		if (pad->width > img->width)
			memcpy(d + row, d + row - c, c);
	}
}

int
mp4_write_frame(struct mp4_writer *m, const struct image *img,
    struct averr *err)
{
	if (m->pad.px == NULL)
		return y4m_write_frame(&m->y4m, img, err);
	if (img->width + (img->width & 1) != m->pad.width ||
	    img->height + (img->height & 1) != m->pad.height ||
	    img->channels != m->pad.channels)
		return averr_set(err, "%s: frame %zu is %d x %d, the video "
		    "%d x %d", m->path, m->y4m.frames, img->width,
		    img->height, m->pad.width, m->pad.height);
	pad_frame(&m->pad, img);
	return y4m_write_frame(&m->y4m, &m->pad, err);
}

/* The last non-blank line of the log, for a message. */
static void
last_log_line(const char *log, char *out, size_t outsz)
{
	char line[512];
	FILE *fp = fopen(log, "r");

	snprintf(out, outsz, "no message");
	if (fp == NULL)
		return;
	while (fgets(line, sizeof line, fp) != NULL) {
		line[strcspn(line, "\r\n")] = '\0';
		if (line[0] != '\0')
			snprintf(out, outsz, "%s", line);
	}
	fclose(fp);
}

/* The big-endian number of n bytes at p. */
static uint64_t
be_number(const unsigned char *p, int n)
{
	uint64_t v = 0;

	for (int k = 0; k < n; k++)
		v = v << 8 | p[k];
	return v;
}

int
mp4_verify(const char *path, const char *shown, struct averr *err)
{
	unsigned char head[16];
	uint64_t at = 0, size;
	int fd, moov = 0;
	struct stat sb;

	if (shown == NULL)
		shown = path;
	fd = open(path, O_RDONLY | O_CLOEXEC);
	if (fd < 0)
		return averr_set(err, "%s: cannot open: %s", shown,
		    strerror(errno));
	if (fstat(fd, &sb) != 0 || !S_ISREG(sb.st_mode)) {
		close(fd);
		return averr_set(err, "%s: not a file", shown);
	}
	size = (uint64_t)sb.st_size;
	while (at < size) {
		uint64_t box;
		unsigned hlen = 8;

		if (size - at < 8 || pread(fd, head, 16, (off_t)at) < 8)
			break;
		box = be_number(head, 4);
		if (box == 1) {
			if (size - at < 16)
				break;
			box = be_number(head + 8, 8);
			hlen = 16;
		} else if (box == 0) {
			box = size - at;	/* to the end of the file */
		}
		if (box < hlen || box > size - at)
			break;
		if (memcmp(head + 4, "moov", 4) == 0)
			moov = 1;
		at += box;
	}
	close(fd);
	if (at != size)
		return averr_set(err, "%s: not a whole MP4: its boxes stop at "
		    "byte %llu of %llu (cut short: a full disk?)", shown,
		    (unsigned long long)at, (unsigned long long)size);
	if (!moov)
		return averr_set(err, "%s: not a whole MP4: it has no movie "
		    "box (moov), so no player can read it", shown);
	return 0;
}

int
mp4_close(struct mp4_writer *m, int abandon, struct averr *err)
{
	char why[512];
	struct averr bad;
	int closed = 0, status;

	if (m->pid <= 0)
		return 0;
	if (abandon)
		kill(m->pid, SIGTERM);
	if (m->pipe != NULL)
		closed = fclose(m->pipe);
	m->pipe = NULL;
	y4m_close(&m->y4m);
	image_free(&m->pad);
	status = wait_exit(m->pid);
	m->pid = -1;
	if (abandon) {
		unlink(m->path);
		unlink(m->log);
		return 0;
	}
	if (status != 0 || closed != 0) {
		last_log_line(m->log, why, sizeof why);
		return averr_set(err, "%s: ffmpeg failed (exit %d): %s (see "
		    "%s)", m->shown, status, why, m->log);
	}
	if (mp4_verify(m->path, m->shown, &bad) != 0) {
		/* ffmpeg said all went well: its last message may say not */
		size_t len = strlen(bad.msg);

		last_log_line(m->log, why, sizeof why);
		if (strcmp(why, "no message") != 0)
			snprintf(bad.msg + len, sizeof bad.msg - len,
			    "; ffmpeg exited 0 but said: %s", why);
		unlink(m->log);
		if (err != NULL)
			*err = bad;
		return -1;
	}
	unlink(m->log);
	return 0;
}
