/* fault.c: named fault points for crash tests (--enable-fault-injection). */
#include "config.h"

#include "fault.h"

#ifdef AVANIM_FAULT_INJECTION
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

/* How often each point has been passed. A test build's only global
 * state: the count must outlive the calls, as SQLite's fault counters do. */
#define FAULT_POINTS 16
static struct {
	char name[32];
	long passes;
} fault_seen[FAULT_POINTS];

/* The pass count of name, after this pass. */
static long
fault_pass(const char *name)
{
	for (int k = 0; k < FAULT_POINTS; k++) {
		if (fault_seen[k].name[0] == '\0') {
			strncpy(fault_seen[k].name, name,
			    sizeof fault_seen[k].name - 1);
			return ++fault_seen[k].passes;
		}
		if (strcmp(fault_seen[k].name, name) == 0)
			return ++fault_seen[k].passes;
	}
	return 0;
}

void
fault_point(const char *name)
{
	const char *want = getenv("AVANIM_FAULT");
	size_t len = strlen(name);
	long at = 1, n;

	if (want == NULL || strncmp(want, name, len) != 0 ||
	    (want[len] != '\0' && want[len] != ':'))
		return;
	if (want[len] == ':') {
		char *end;

		at = strtol(want + len + 1, &end, 10);
		if (*end != '\0' || at < 1)
			return;
	}
	n = fault_pass(name);
	if (n == at)
		_exit(FAULT_EXIT_STATUS);
}
#endif
