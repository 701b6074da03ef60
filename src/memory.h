/* memory.h: how much memory this process may still take. */
#ifndef AVANIM_MEMORY_H
#define AVANIM_MEMORY_H

/* The bytes this process may still allocate, as far as can be told:
 * the system's available memory (MemAvailable of /proc/meminfo), or
 * less when an address-space or data limit (setrlimit) leaves less;
 * 0 when none of them can be read (nothing known). */
double memory_available(void);

#endif
