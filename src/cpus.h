/* cpus.h: the processors this process may run on. */
#ifndef AVANIM_CPUS_H
#define AVANIM_CPUS_H

/* How many processors this process may run on: those its affinity mask
 * allows (taskset, a container's share), else those online; at least 1. */
int cpus_usable(void);

#endif
