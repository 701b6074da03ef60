/* diskspace.c: disk space held ahead (Linux fallocate). */
#define _GNU_SOURCE	/* fallocate and FALLOC_FL_KEEP_SIZE */
#include "config.h"

#include "diskspace.h"

#include <errno.h>
#include <fcntl.h>

int
disk_reserve(int fd, long long bytes)
{
	if (fallocate(fd, FALLOC_FL_KEEP_SIZE, 0, (off_t)bytes) == 0)
		return 0;
	/* a file system that cannot allocate ahead promises nothing, and
	 * is no reason to fail */
	if (errno == EOPNOTSUPP || errno == ENOSYS)
		return 0;
	return -1;
}
