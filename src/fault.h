/* fault.h: named fault points for crash tests. */
#ifndef AVANIM_FAULT_H
#define AVANIM_FAULT_H

/*
 * With ./configure --enable-fault-injection, fault_point(NAME) ends the
 * process at once with _exit(FAULT_EXIT_STATUS), as a crash would, when
 * the environment variable AVANIM_FAULT is "NAME" (its first pass) or
 * "NAME:N" (its N-th pass, 1-based). Nothing is flushed and no handler
 * runs, so an open transaction is left for SQLite's recovery. Without the
 * option it compiles to nothing.
 *
 * The points: "commit" (inside a write transaction, before COMMIT),
 * "committed" (right after a COMMIT), "render-frame" (after a frame is
 * written, before the next is warped).
 */
#define FAULT_EXIT_STATUS 86

#ifdef AVANIM_FAULT_INJECTION
void fault_point(const char *name);
#else
static inline void
fault_point(const char *name)
{
	(void)name;
}
#endif

#endif
