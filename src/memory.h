/* memory.h: how much memory this process may still take. */
#ifndef AVANIM_MEMORY_H
#define AVANIM_MEMORY_H

#include <stddef.h>

/* The bytes this process may still allocate, as far as can be told:
 * the system's available memory (MemAvailable of /proc/meminfo), or
 * less when an address-space or data limit (setrlimit) leaves less;
 * 0 when none of them can be read (nothing known). */
double memory_available(void);

/* Ask the kernel to back the large block at p (bytes long, not yet
 * touched) with huge pages where it can: a block of hundreds of MB then
 * faults in 2 MiB at a time, not 4 KiB. Only advice; small blocks are
 * left as they are. */
void memory_advise_huge(void *p, size_t bytes);

#endif
