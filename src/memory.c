/* memory.c: how much memory this process may still take. */
#define _DEFAULT_SOURCE	/* madvise, MADV_HUGEPAGE */
#include "config.h"

#include "memory.h"

#include <stdint.h>
#include <stdio.h>
#include <string.h>
#include <sys/mman.h>
#include <sys/resource.h>

/* MemAvailable of /proc/meminfo in bytes, or 0. */
static double
meminfo_available(void)
{
	char line[256];
	double kb = 0;
	FILE *fp = fopen("/proc/meminfo", "r");

	if (fp == NULL)
		return 0;
	while (fgets(line, sizeof line, fp) != NULL)
		if (sscanf(line, "MemAvailable: %lf kB", &kb) == 1)
			break;
	fclose(fp);
	return kb * 1024;
}

/* The soft limit of resource res in bytes, or 0 when there is none. */
static double
limit_of(int res)
{
	struct rlimit rl;

	if (getrlimit(res, &rl) != 0 || rl.rlim_cur == RLIM_INFINITY)
		return 0;
	return (double)rl.rlim_cur;
}

double
memory_available(void)
{
	double avail = meminfo_available();
	const int res[] = { RLIMIT_AS, RLIMIT_DATA };

	for (size_t k = 0; k < sizeof res / sizeof res[0]; k++) {
		double lim = limit_of(res[k]);

		/* what is mapped already counts against the limit, but
		 * is not known here: the limit itself is the bound */
		if (lim > 0 && (avail == 0 || lim < avail))
			avail = lim;
	}
	return avail;
}

/* The huge page size of x86-64 and arm64 kernels, and the least block
 * worth the advice. */
#define HUGE_PAGE ((uintptr_t)2 << 20)
#define HUGE_LEAST ((size_t)32 << 20)

void
memory_advise_huge(void *p, size_t bytes)
{
	uintptr_t a = (uintptr_t)p, lo, hi;

	if (p == NULL || bytes < HUGE_LEAST)
		return;
	lo = (a + HUGE_PAGE - 1) & ~(HUGE_PAGE - 1);
	hi = (a + bytes) & ~(HUGE_PAGE - 1);
	if (hi > lo)
		(void)madvise((void *)lo, hi - lo, MADV_HUGEPAGE);
}
