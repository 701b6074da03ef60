/* outfile.c: files written under a temporary name and renamed into place;
 * output folders locked and cleaned up. */
#include "config.h"

#include "outfile.h"

#include <dirent.h>
#include <errno.h>
#include <fcntl.h>
#include <signal.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

#include "vec.h"

#define LOCK_NAME ".avanim-lock"

/* Open the folder of path (without following a symlink in its last
 * part) and split off the file name. */
static int
open_parent(const char *path, char *name, size_t n, struct averr *err)
{
	const char *slash = strrchr(path, '/');
	char dir[4096];
	int fd;

	if (slash == NULL) {
		snprintf(dir, sizeof dir, ".");
		slash = path - 1;
	} else if (slash == path) {
		snprintf(dir, sizeof dir, "/");
	} else if (snprintf(dir, sizeof dir, "%.*s", (int)(slash - path),
	    path) >= (int)sizeof dir) {
		return averr_set(err, "%s: path too long", path);
	}
	if (slash[1] == '\0' || strlen(slash + 1) >= n)
		return averr_set(err, "%s: not a file name", path);
	snprintf(name, n, "%s", slash + 1);
	fd = open(dir, O_RDONLY | O_DIRECTORY | O_CLOEXEC);
	if (fd < 0)
		return averr_set(err, "%s: cannot open its folder: %s", path,
		    strerror(errno));
	return fd;
}

/* The separator between folder dir (as shown, "" for the current one)
 * and a name in it. */
static const char *
dir_sep(const char *dir)
{
	size_t n = strlen(dir);

	return n > 0 && dir[n - 1] != '/' ? "/" : "";
}

/* Make the temporary file of f in f->dirfd and open f->fp on it. */
static int
make_temp(struct outfile *f, const char *shown_dir, struct averr *err)
{
	const char *sep = dir_sep(shown_dir);
	int fd = -1;

	snprintf(f->path, sizeof f->path, "%s%s%s", shown_dir, sep, f->name);
	for (int k = 0; fd < 0 && k < 100; k++) {
		snprintf(f->tmp, sizeof f->tmp, ".avanim-tmp-%ld-%d-%s",
		    (long)getpid(), k, f->name);
		fd = openat(f->dirfd, f->tmp, O_WRONLY | O_CREAT | O_EXCL |
		    O_NOFOLLOW | O_CLOEXEC, 0666);
		if (fd < 0 && errno != EEXIST)
			break;
	}
	if (fd < 0) {
		f->tmp[0] = '\0';
		return averr_set(err, "%s: cannot create: %s", f->path,
		    strerror(errno));
	}
	snprintf(f->tmp_path, sizeof f->tmp_path, "%s%s%s", shown_dir, sep,
	    f->tmp);
	f->fp = fdopen(fd, "wb");
	if (f->fp == NULL) {
		close(fd);
		unlinkat(f->dirfd, f->tmp, 0);
		f->tmp[0] = '\0';
		return averr_set(err, "%s: out of memory", f->path);
	}
	return 0;
}

static void
release_dirfd(struct outfile *f)
{
	if (f->own_dirfd && f->dirfd >= 0)
		close(f->dirfd);
	f->own_dirfd = 0;
	f->dirfd = -1;
}

/* When f's name is a character device or a FIFO (/dev/null, a pipe),
 * open f->fp on it to write straight into it: renaming a file over it
 * would replace the device. Anything else that is not a regular file
 * or a symlink (a folder, a block device, a socket) is refused. 1 when
 * f is such a stream, 0 when its name is a file to replace or make, -1
 * with err set. */
static int
open_stream(struct outfile *f, struct averr *err)
{
	struct stat st;
	int fd;

	if (fstatat(f->dirfd, f->name, &st, AT_SYMLINK_NOFOLLOW) != 0 ||
	    S_ISREG(st.st_mode) || S_ISLNK(st.st_mode))
		return 0;
	if (!S_ISCHR(st.st_mode) && !S_ISFIFO(st.st_mode))
		return averr_set(err, "%s: not a file avanim can write: %s",
		    f->path, S_ISDIR(st.st_mode) ? "a folder" :
		    S_ISBLK(st.st_mode) ? "a block device" : "a socket");
	fd = openat(f->dirfd, f->name, O_WRONLY | O_NOFOLLOW | O_NOCTTY |
	    O_CLOEXEC);
	if (fd < 0)
		return averr_set(err, "%s: cannot open: %s", f->path,
		    strerror(errno));
	if ((f->fp = fdopen(fd, "wb")) == NULL) {
		close(fd);
		return averr_set(err, "%s: out of memory", f->path);
	}
	f->stream = 1;
	snprintf(f->tmp_path, sizeof f->tmp_path, "%s", f->path);
	return 1;
}

int
outfile_open(struct outfile *f, const char *path, struct averr *err)
{
	char dir[4096];
	const char *slash = strrchr(path, '/');
	int rc;

	memset(f, 0, sizeof *f);
	f->dirfd = open_parent(path, f->name, sizeof f->name, err);
	if (f->dirfd < 0)
		return -1;
	f->own_dirfd = 1;
	snprintf(dir, sizeof dir, "%.*s", slash != NULL ?
	    (int)(slash - path) : 0, path);
	if (slash == path)
		snprintf(dir, sizeof dir, "/");
	/* make_temp names it again the same way */
	snprintf(f->path, sizeof f->path, "%s%s%s", dir, dir_sep(dir), f->name);
	rc = open_stream(f, err);
	if (rc != 0) {
		if (rc < 0)
			release_dirfd(f);
		return rc < 0 ? -1 : 0;
	}
	if (make_temp(f, dir, err) != 0) {
		close(f->dirfd);
		f->dirfd = -1;
		f->own_dirfd = 0;
		return -1;
	}
	return 0;
}

/* Rename the temporary file into place. */
static int
rename_into_place(struct outfile *f, struct averr *err)
{
	if (renameat(f->dirfd, f->tmp, f->dirfd, f->name) != 0) {
		int e = errno;

		unlinkat(f->dirfd, f->tmp, 0);
		f->tmp[0] = '\0';
		return averr_set(err, "%s: cannot put the file in place: %s",
		    f->path, strerror(e));
	}
	f->tmp[0] = '\0';
	return 0;
}

int
outfile_commit(struct outfile *f, int durable, struct averr *err)
{
	int bad = 0, e = 0;

	if (f->fp != NULL) {
		if (fflush(f->fp) != 0 || ferror(f->fp))
			bad = 1, e = errno;
		if (!bad && durable && !f->stream &&
		    fsync(fileno(f->fp)) != 0)
			bad = 1, e = errno;
		if (fclose(f->fp) != 0 && !bad)
			bad = 1, e = errno;
		f->fp = NULL;
	}
	if (bad) {
		outfile_abandon(f);
		return averr_set(err, "%s: cannot write: %s (nothing was "
		    "written in its place)", f->path, strerror(e != 0 ? e :
		    EIO));
	}
	if (!f->stream && rename_into_place(f, err) != 0) {
		release_dirfd(f);
		return -1;
	}
	release_dirfd(f);
	return 0;
}

void
outfile_abandon(struct outfile *f)
{
	if (f->fp != NULL)
		fclose(f->fp);
	f->fp = NULL;
	if (f->tmp[0] != '\0' && f->dirfd >= 0)
		unlinkat(f->dirfd, f->tmp, 0);
	f->tmp[0] = '\0';
	release_dirfd(f);
}

int
outfile_write_all(const char *path, const void *data, size_t size,
    struct averr *err)
{
	struct outfile f;

	if (outfile_open(&f, path, err) != 0)
		return -1;
	if (size > 0 && fwrite(data, 1, size, f.fp) != size) {
		int e = errno;

		outfile_abandon(&f);
		return averr_set(err, "%s: cannot write: %s (the old file is "
		    "as it was)", path, strerror(e));
	}
	return outfile_commit(&f, 1, err);
}

/* --- output folders ------------------------------------------------- */

int
path_absolute(const char *path, char *out, size_t n)
{
	char buf[8192];
	size_t len = 0;
	const char *p;

	if (path[0] == '/')
		snprintf(buf, sizeof buf, "%s", path);
	else if (getcwd(buf, sizeof buf / 2) == NULL)
		return -1;
	else if (snprintf(buf + strlen(buf), sizeof buf - strlen(buf), "/%s",
	    path) >= (int)(sizeof buf - strlen(buf)))
		return -1;
	/* Drop empty and "." parts, and a ".." with the part before it. */
	for (p = buf; *p != '\0';) {
		size_t k = strcspn(p, "/");

		if (k == 0 || (k == 1 && p[0] == '.')) {
			/* nothing */
		} else if (k == 2 && p[0] == '.' && p[1] == '.') {
			while (len > 0 && out[len - 1] != '/')
				len--;
			if (len > 0)
				len--;
		} else {
			if (len + 1 + k + 1 > n)
				return -1;
			out[len++] = '/';
			memcpy(out + len, p, k);
			len += k;
		}
		p += k;
		if (*p == '/')
			p++;
	}
	if (len == 0) {
		if (n < 2)
			return -1;
		out[len++] = '/';
	}
	out[len] = '\0';
	return 0;
}

/* Take the folder's lock file, making sure the one locked is the one
 * that is there (another writer may remove it as it finishes). */
static int
take_lock(struct outdir *d, struct averr *err)
{
	for (int tries = 0; tries < 8; tries++) {
		struct stat a, b;
		int fd = openat(d->fd, LOCK_NAME, O_RDWR | O_CREAT | O_NOFOLLOW |
		    O_CLOEXEC, 0666);

		if (fd < 0)
			return averr_set(err, "%s: cannot make its lock file: "
			    "%s", d->path, strerror(errno));
		struct flock fl;

		memset(&fl, 0, sizeof fl);
		fl.l_type = F_WRLCK;
		fl.l_whence = SEEK_SET;
		if (fcntl(fd, F_SETLK, &fl) != 0) {
			int e = errno;

			close(fd);
			if (e == EACCES || e == EAGAIN)
				return averr_set(err, "%s: another avanim is "
				    "writing into this folder; wait for it or "
				    "choose another", d->path);
			return averr_set(err, "%s: cannot lock: %s", d->path,
			    strerror(e));
		}
		if (fstat(fd, &a) == 0 && fstatat(d->fd, LOCK_NAME, &b,
		    AT_SYMLINK_NOFOLLOW) == 0 && a.st_ino == b.st_ino &&
		    a.st_dev == b.st_dev) {
			d->lockfd = fd;
			return 0;
		}
		close(fd);
	}
	return averr_set(err, "%s: cannot lock: the lock file keeps changing",
	    d->path);
}

/* Remove the temporary files that a killed avanim left in the folder
 * (".avanim-tmp-PID-..." of a process that is gone). */
static void
remove_stale_temps(struct outdir *d)
{
	int fd = dup(d->fd);
	DIR *dir = fd >= 0 ? fdopendir(fd) : NULL;
	struct dirent *de;

	if (dir == NULL) {
		if (fd >= 0)
			close(fd);
		return;
	}
	while ((de = readdir(dir)) != NULL) {
		char *end;
		long pid;

		if (strncmp(de->d_name, ".avanim-tmp-", 12) != 0)
			continue;
		pid = strtol(de->d_name + 12, &end, 10);
		if (end == de->d_name + 12 || *end != '-' || pid <= 0)
			continue;
		if (kill((pid_t)pid, 0) != 0 && errno == ESRCH)
			unlinkat(d->fd, de->d_name, 0);
	}
	closedir(dir);
}

int
outdir_open(struct outdir *d, const char *path, struct averr *err)
{
	memset(d, 0, sizeof *d);
	d->fd = d->lockfd = -1;
	if (mkdir(path, 0777) == 0)
		d->made = 1;
	else if (errno != EEXIST)
		return averr_set(err, "%s: cannot make the folder: %s", path,
		    strerror(errno));
	d->fd = open(path, O_RDONLY | O_DIRECTORY | O_CLOEXEC);
	if (d->fd < 0)
		return averr_set(err, "%s: %s", path, errno == ENOTDIR ?
		    "exists and is not a folder" : strerror(errno));
	if (path_absolute(path, d->path, sizeof d->path) != 0) {
		outdir_close(d);
		return averr_set(err, "%s: path too long", path);
	}
	if (take_lock(d, err) != 0) {
		snprintf(d->path, sizeof d->path, "%s", path);
		close(d->fd);
		d->fd = -1;
		return -1;
	}
	remove_stale_temps(d);
	return 0;
}

int
outdir_file(struct outdir *d, const char *name, struct outfile *f,
    struct averr *err)
{
	memset(f, 0, sizeof *f);
	if (strlen(name) > OUTFILE_NAME_MAX || strchr(name, '/') != NULL)
		return averr_set(err, "%s: not a file name", name);
	f->dirfd = d->fd;
	snprintf(f->name, sizeof f->name, "%s", name);
	return make_temp(f, d->path, err);
}

/* Remember name among the files written. */
static int
remember(struct outdir *d, const char *name, struct averr *err)
{
	char *copy;

	if (VEC_GROW_FROM(d->written, d->nwritten + 1, d->cap, 64) != 0)
		return averr_set(err, "out of memory");
	copy = strdup(name);
	if (copy == NULL)
		return averr_set(err, "out of memory");
	d->written[d->nwritten++] = copy;
	return 0;
}

int
outdir_commit(struct outdir *d, struct outfile *f, struct averr *err)
{
	char name[sizeof f->name];

	snprintf(name, sizeof name, "%s", f->name);
	if (outfile_commit(f, 0, err) != 0)
		return -1;
	if (remember(d, name, err) != 0) {
		unlinkat(d->fd, name, 0);
		return -1;
	}
	return 0;
}

int
outdir_commit_written(struct outdir *d, struct outfile *f,
    struct averr *err)
{
	if (f->fp != NULL) {
		fclose(f->fp);
		f->fp = NULL;
	}
	return outdir_commit(d, f, err);
}

int
outdir_write_all(struct outdir *d, const char *name, const void *data,
    size_t size, struct averr *err)
{
	struct outfile f;

	if (outdir_file(d, name, &f, err) != 0)
		return -1;
	if (size > 0 && fwrite(data, 1, size, f.fp) != size) {
		int e = errno;

		outfile_abandon(&f);
		return averr_set(err, "%s/%s: cannot write: %s", d->path, name,
		    strerror(e));
	}
	return outdir_commit(d, &f, err);
}

/* Whether name is one avanim writes into an output folder. */
static int
is_output_name(const char *name)
{
	size_t n = strlen(name), k = 6;

	if (strcmp(name, "video.y4m") == 0 || strcmp(name, "video.mp4") == 0 ||
	    strcmp(name, "sheet.png") == 0 || strcmp(name, "cues.tsv") == 0 ||
	    strcmp(name, "cues.json") == 0 || strcmp(name, "track.json") == 0)
		return 1;
	if (strncmp(name, "frame_", 6) != 0 || n < 11 ||
	    strcmp(name + n - 4, ".png") != 0)
		return 0;
	for (; k < n - 4; k++)
		if (name[k] < '0' || name[k] > '9')
			return 0;
	return 1;
}

/* Call fn for every output name in the folder; stops at fn's -1. */
static int
each_output(struct outdir *d, int (*fn)(struct outdir *, const char *,
    void *), void *arg, struct averr *err)
{
	int fd = dup(d->fd), count = 0;
	DIR *dir;
	struct dirent *de;

	if (fd < 0 || (dir = fdopendir(fd)) == NULL) {
		if (fd >= 0)
			close(fd);
		return averr_set(err, "%s: cannot read the folder: %s",
		    d->path, strerror(errno));
	}
	rewinddir(dir);
	while ((de = readdir(dir)) != NULL) {
		if (!is_output_name(de->d_name))
			continue;
		count++;
		if (fn(d, de->d_name, arg) != 0) {
			closedir(dir);
			return -1;
		}
	}
	closedir(dir);
	return count;
}

struct first_name {
	char *buf;
	size_t n;
	int found;
};

static int
keep_first(struct outdir *d, const char *name, void *arg)
{
	struct first_name *f = arg;

	(void)d;
	if (!f->found || strcmp(name, f->buf) < 0)
		snprintf(f->buf, f->n, "%s", name);
	f->found = 1;
	return 0;
}

int
outdir_find_outputs(struct outdir *d, char *first, size_t n,
    struct averr *err)
{
	struct first_name f = { first, n, 0 };

	if (n > 0)
		first[0] = '\0';
	return each_output(d, keep_first, &f, err);
}

static int
remove_one(struct outdir *d, const char *name, void *arg)
{
	struct averr *err = arg;

	if (unlinkat(d->fd, name, 0) != 0 && errno != ENOENT)
		return averr_set(err, "%s/%s: cannot remove: %s", d->path,
		    name, strerror(errno));
	return 0;
}

int
outdir_remove_outputs(struct outdir *d, struct averr *err)
{
	return each_output(d, remove_one, err, err) < 0 ? -1 : 0;
}

size_t
outdir_undo(struct outdir *d)
{
	size_t removed = 0;

	for (size_t k = 0; k < d->nwritten; k++) {
		if (d->fd >= 0 && unlinkat(d->fd, d->written[k], 0) == 0)
			removed++;
		free(d->written[k]);
	}
	d->nwritten = 0;
	if (d->made && d->fd >= 0) {
		if (d->lockfd >= 0) {
			unlinkat(d->fd, LOCK_NAME, 0);
			close(d->lockfd);
			d->lockfd = -1;
		}
		rmdir(d->path);	/* only when empty */
		d->made = 0;
	}
	return removed;
}

void
outdir_close(struct outdir *d)
{
	if (d->lockfd >= 0) {
		unlinkat(d->fd, LOCK_NAME, 0);
		close(d->lockfd);
	}
	d->lockfd = -1;
	if (d->fd >= 0)
		close(d->fd);
	d->fd = -1;
	for (size_t k = 0; k < d->nwritten; k++)
		free(d->written[k]);
	free(d->written);
	d->written = NULL;
	d->nwritten = d->cap = 0;
}
