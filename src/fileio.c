/* fileio.c: reading a user's file whole, safely, and its sha256. */
#include "config.h"

#include "fileio.h"

#include <errno.h>
#include <fcntl.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/socket.h>
#include <sys/stat.h>
#include <unistd.h>

#include <nettle/sha2.h>

/* Open path for reading and check it is a regular file; returns the fd. */
static int
open_regular(const char *path, struct stat *st, struct averr *err)
{
	int fd;

	fd = open(path, O_RDONLY | O_NONBLOCK | O_CLOEXEC);
	if (fd < 0)
		return averr_set(err, "%s: %s", path, strerror(errno));
	if (fstat(fd, st) != 0) {
		averr_set(err, "%s: %s", path, strerror(errno));
		close(fd);
		return -1;
	}
	if (!S_ISREG(st->st_mode)) {
		averr_set(err, "%s: not a regular file (%s)", path,
		    S_ISDIR(st->st_mode) ? "a directory" :
		    S_ISFIFO(st->st_mode) ? "a FIFO" : "a device or socket");
		close(fd);
		return -1;
	}
	/* Reads of a regular file never block; clear the flag anyway. */
	fcntl(fd, F_SETFL, fcntl(fd, F_GETFL) & ~O_NONBLOCK);
	return fd;
}

int
file_check_regular(const char *path, struct averr *err)
{
	struct stat st;
	int fd = open_regular(path, &st, err);

	if (fd < 0)
		return -1;
	close(fd);
	return 0;
}

int
filebuf_read(struct filebuf *buf, const char *path, size_t max,
    struct averr *err)
{
	struct stat st;
	size_t got = 0;
	int fd;

	buf->data = NULL;
	buf->size = 0;
	fd = open_regular(path, &st, err);
	if (fd < 0)
		return -1;
	if ((unsigned long long)st.st_size > max) {
		close(fd);
		return averr_set(err, "%s: file of %lld bytes is larger than "
		    "the limit of %zu", path, (long long)st.st_size, max);
	}
	buf->data = malloc((size_t)st.st_size + 1);
	if (buf->data == NULL) {
		close(fd);
		return averr_set(err, "%s: out of memory", path);
	}
	while (got < (size_t)st.st_size) {
		ssize_t n = read(fd, buf->data + got, (size_t)st.st_size - got);

		if (n < 0 && errno == EINTR)
			continue;
		if (n < 0) {
			averr_set(err, "%s: %s", path, strerror(errno));
			close(fd);
			filebuf_free(buf);
			return -1;
		}
		if (n == 0)
			break;	/* the file shrank while we read it */
		got += (size_t)n;
	}
	close(fd);
	buf->data[got] = '\0';
	buf->size = got;
	return 0;
}

FILE *
file_open_stream(const char *path, size_t max, struct averr *err)
{
	struct stat st;
	FILE *fp;
	int fd = open_regular(path, &st, err);

	if (fd < 0)
		return NULL;
	if ((unsigned long long)st.st_size > max) {
		close(fd);
		averr_set(err, "%s: file of %lld bytes is larger than the limit "
		    "of %zu", path, (long long)st.st_size, max);
		return NULL;
	}
	fp = fdopen(fd, "r");
	if (fp == NULL) {
		averr_set(err, "%s: %s", path, strerror(errno));
		close(fd);
	}
	return fp;
}

void
filebuf_free(struct filebuf *buf)
{
	free(buf->data);
	buf->data = NULL;
	buf->size = 0;
}

static void
hex_digest(const unsigned char *d, char out[65])
{
	static const char hex[] = "0123456789abcdef";

	for (int i = 0; i < 32; i++) {
		out[2 * i] = hex[d[i] >> 4];
		out[2 * i + 1] = hex[d[i] & 15];
	}
	out[64] = '\0';
}

void
sha256_hex(const void *data, size_t size, char out[65])
{
	struct sha256_ctx ctx;
	unsigned char d[SHA256_DIGEST_SIZE];

	sha256_init(&ctx);
	sha256_update(&ctx, size, data);
	sha256_digest(&ctx, sizeof d, d);
	hex_digest(d, out);
}

int
sha256_file(const char *path, char out[65], struct averr *err)
{
	struct sha256_ctx ctx;
	unsigned char d[SHA256_DIGEST_SIZE];
	unsigned char chunk[65536];
	struct stat st;
	int fd;

	fd = open_regular(path, &st, err);
	if (fd < 0)
		return -1;
	sha256_init(&ctx);
	for (;;) {
		ssize_t n = read(fd, chunk, sizeof chunk);

		if (n < 0 && errno == EINTR)
			continue;
		if (n < 0) {
			averr_set(err, "%s: %s", path, strerror(errno));
			close(fd);
			return -1;
		}
		if (n == 0)
			break;
		sha256_update(&ctx, (size_t)n, chunk);
	}
	close(fd);
	sha256_digest(&ctx, sizeof d, d);
	hex_digest(d, out);
	return 0;
}

const char *
path_basename(const char *path)
{
	const char *slash = strrchr(path, '/');

	return slash != NULL ? slash + 1 : path;
}

int
file_write_atomic(const char *path, const void *data, size_t size,
    struct averr *err)
{
	char tmp[4200];
	int fd;

	if (snprintf(tmp, sizeof tmp, "%s.tmp.%ld", path, (long)getpid()) >=
	    (int)sizeof tmp)
		return averr_set(err, "%s: path too long", path);
	fd = open(tmp, O_WRONLY | O_CREAT | O_EXCL | O_NOFOLLOW | O_CLOEXEC,
	    0644);
	if (fd < 0)
		return averr_set(err, "%s: %s", tmp, strerror(errno));
	if (fd_write_all(fd, data, size) != 0) {
		averr_set(err, "%s: %s", path, strerror(errno));
		close(fd);
		unlink(tmp);
		return -1;
	}
	if (close(fd) != 0 || rename(tmp, path) != 0) {
		averr_set(err, "%s: %s", path, strerror(errno));
		unlink(tmp);
		return -1;
	}
	return 0;
}

/* Write all of buf: with write, or to a socket with send and no
 * SIGPIPE. */
static int
write_loop(int fd, const void *buf, size_t n, int socket)
{
	const char *p = buf;

	while (n > 0) {
		ssize_t w = socket ? send(fd, p, n, MSG_NOSIGNAL) :
		    write(fd, p, n);

		if (w < 0 && errno == EINTR)
			continue;
		if (w <= 0)
			return -1;
		p += w;
		n -= (size_t)w;
	}
	return 0;
}

int
fd_write_all(int fd, const void *buf, size_t n)
{
	return write_loop(fd, buf, n, 0);
}

int
sock_send_all(int fd, const void *buf, size_t n)
{
	return write_loop(fd, buf, n, 1);
}

int
fd_read_all(int fd, void *buf, size_t n)
{
	char *p = buf;

	while (n > 0) {
		ssize_t r = read(fd, p, n);

		if (r < 0 && errno == EINTR)
			continue;
		if (r <= 0)
			return -1;
		p += r;
		n -= (size_t)r;
	}
	return 0;
}
