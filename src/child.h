/* child.h: child processes that stay in avanim's control: each in its
 * own process group, dying with avanim, stopped at once on request. */
#ifndef AVANIM_CHILD_H
#define AVANIM_CHILD_H

#include <signal.h>
#include <sys/types.h>

#include "error.h"

/*
 * fork(), with the child made ours before it returns there: its own
 * process group (a terminal's ^C reaches avanim, which stops it), the
 * signal death_sig when avanim dies (PR_SET_PDEATHSIG; at once if avanim
 * died during the fork), SIGINT, SIGTERM and SIGPIPE back to their
 * default actions and mask as its signal mask (NULL: none blocked).
 * Returns the pid in the parent, 0 in the child, -1 with errno.
 */
pid_t child_fork(int death_sig, const sigset_t *mask);

/*
 * Run the program at path with argv as child_fork makes it, with its
 * standard input from in_fd, standard output to out_fd (-1: /dev/null
 * each) and standard error to errfd or else the file errpath (created,
 * truncated; both -1/NULL: /dev/null). *pid is the child. 0, or -1 with
 * errno and err naming what failed.
 */
int child_spawn(pid_t *pid, const char *path, char *const argv[], int in_fd,
    int out_fd, int errfd, const char *errpath, int death_sig,
    const sigset_t *mask, struct averr *err);

/* SIGKILL to the child's whole process group, then wait for it; its
 * wait status into *status when not NULL. */
void child_kill_wait(pid_t pid, int *status);

/*
 * When process pid started, in clock ticks after boot (field 22 of
 * /proc/PID/stat): with the pid it names one process for as long as the
 * host runs, where a pid alone is reused. 0 with *ticks, -1 when there is
 * no such process (or /proc cannot say).
 */
int process_start_ticks(pid_t pid, long long *ticks);

/*
 * Whether pid is still the process that started at start ticks
 * (process_start_ticks): 1 it is, 0 it is gone (no such process, or
 * another that has its pid). A start of 0 or less is unknown, and so is
 * a process /proc does not show: then 1 while any process has the pid, 0
 * when none has.
 */
int process_is(pid_t pid, long long start);

#endif
