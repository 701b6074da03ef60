/* fileio.h: reading a user's file whole, safely, and its sha256. */
#ifndef AVANIM_FILEIO_H
#define AVANIM_FILEIO_H

#include <stddef.h>
#include <stdio.h>

#include "error.h"

/* The largest input file of any kind avanim reads, in bytes (1 GiB). */
#define FILE_MAX_BYTES ((size_t)1024 * 1024 * 1024)

/* A file's bytes, NUL-terminated one past size; the struct owns data. */
struct filebuf {
	char *data;
	size_t size;
};

/*
 * Read the regular file at path whole. A directory, FIFO, device or a
 * file over max bytes is refused with a message naming path, without
 * reading it (a FIFO is opened non-blocking, so it never hangs).
 */
int filebuf_read(struct filebuf *buf, const char *path, size_t max,
    struct averr *err);

/* Open the regular file at path for streamed reading, refused as
 * filebuf_read refuses (a FIFO, a device, a file over max bytes). The
 * caller closes the stream. */
FILE *file_open_stream(const char *path, size_t max, struct averr *err);

/* Free the bytes; safe on an empty buffer. */
void filebuf_free(struct filebuf *buf);

/* Check that path is a regular, readable file, without reading it. */
int file_check_regular(const char *path, struct averr *err);

/* The sha256 of size bytes as 64 lowercase hex digits and a NUL. */
void sha256_hex(const void *data, size_t size, char out[65]);

/* The sha256 of the file at path (streamed); fails like filebuf_read. */
int sha256_file(const char *path, char out[65], struct averr *err);

/*
 * Write size bytes to path through a temporary file beside it (created
 * exclusively, never through a symlink) renamed into place, so a reader
 * sees the old file or the whole new one. Errors name path.
 */
int file_write_atomic(const char *path, const void *data, size_t size,
    struct averr *err);

/* Write all n bytes of buf to fd, retrying after a signal; -1 when it
 * fails or writes nothing. */
int fd_write_all(int fd, const void *buf, size_t n);

/* The same to a socket, never raising SIGPIPE: a reader gone is -1
 * (EPIPE), not a signal. */
int sock_send_all(int fd, const void *buf, size_t n);

/* Read exactly n bytes from fd into buf, retrying after a signal; -1 on
 * failure or an early end. */
int fd_read_all(int fd, void *buf, size_t n);

/* The last component of path (a pointer into path). */
const char *path_basename(const char *path);

#endif
