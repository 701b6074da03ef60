/* cpus.c: the processors this process may run on. */
#define _GNU_SOURCE	/* sched_getaffinity and CPU_COUNT */
#include "config.h"

#include "cpus.h"

#include <sched.h>
#include <unistd.h>

int
cpus_usable(void)
{
	cpu_set_t set;
	long online;

	CPU_ZERO(&set);
	if (sched_getaffinity(0, sizeof set, &set) == 0 && CPU_COUNT(&set) > 0)
		return CPU_COUNT(&set);
	online = sysconf(_SC_NPROCESSORS_ONLN);
	return online > 1 ? (int)online : 1;
}
