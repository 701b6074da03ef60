/* diskspace.h: disk space held ahead, so that a full disk shows itself
 * before the writes that need it. */
#ifndef AVANIM_DISKSPACE_H
#define AVANIM_DISKSPACE_H

/*
 * Allocate bytes of disk for the open file fd from offset 0 without
 * changing its size (what is written there later cannot fail for want
 * of space). 0 when done, or when the file system cannot allocate ahead
 * (then nothing is promised); -1 with errno (ENOSPC: the disk is full).
 */
int disk_reserve(int fd, long long bytes);

#endif
