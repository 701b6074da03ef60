/* child.c: child processes in avanim's control. */
#include "config.h"

#include "child.h"

#include <errno.h>
#include <stdio.h>
#include <stdlib.h>
#include <fcntl.h>
#include <signal.h>
#include <string.h>
#include <sys/prctl.h>
#include <sys/wait.h>
#include <unistd.h>

#include "fileio.h"

pid_t
child_fork(int death_sig, const sigset_t *mask)
{
	pid_t parent = getpid(), pid;
	sigset_t none;

	fflush(NULL);
	pid = fork();
	if (pid > 0)
		setpgid(pid, pid);	/* set on both sides: no race */
	if (pid != 0)
		return pid;
	/* The handlers avanim set for itself mean nothing here: the child
	 * stops the way a fresh process does. */
	signal(SIGINT, SIG_DFL);
	signal(SIGTERM, SIG_DFL);
	signal(SIGPIPE, SIG_DFL);
	sigemptyset(&none);
	sigprocmask(SIG_SETMASK, mask != NULL ? mask : &none, NULL);
	setpgid(0, 0);
	prctl(PR_SET_PDEATHSIG, death_sig);
	/* avanim may have died before the prctl: then nobody would send
	 * the signal, and the child goes now. */
	if (getppid() != parent)
		_exit(127);
	return 0;
}

/* In the child: fd onto target, or /dev/null opened with flags. */
static int
child_redirect(int fd, int target, int flags)
{
	int nul;

	if (fd >= 0)
		return dup2(fd, target) < 0 ? -1 : 0;
	nul = open("/dev/null", flags);
	if (nul < 0 || dup2(nul, target) < 0)
		return -1;
	if (nul != target)
		close(nul);
	return 0;
}

int
child_spawn(pid_t *pid, const char *path, char *const argv[], int in_fd,
    int out_fd, int errfd, const char *errpath, int death_sig,
    const sigset_t *mask, struct averr *err)
{
	int report[2], code = 0, status;
	ssize_t got;

	/* The child tells through a pipe closed by a successful exec why
	 * it could not run the program. */
	if (pipe(report) != 0)
		return averr_set(err, "cannot start %s: %s", path,
		    strerror(errno));
	fcntl(report[0], F_SETFD, FD_CLOEXEC);
	fcntl(report[1], F_SETFD, FD_CLOEXEC);
	*pid = child_fork(death_sig, mask);
	if (*pid < 0) {
		code = errno;
		close(report[0]);
		close(report[1]);
		errno = code;
		return averr_set(err, "cannot start %s: %s", path,
		    strerror(code));
	}
	if (*pid == 0) {
		close(report[0]);
		if (errfd < 0 && errpath != NULL)
			errfd = open(errpath, O_WRONLY | O_CREAT | O_TRUNC |
			    O_NOFOLLOW, 0644);
		if (child_redirect(in_fd, 0, O_RDONLY) == 0 &&
		    child_redirect(out_fd, 1, O_WRONLY) == 0 &&
		    (errpath == NULL || errfd >= 0) &&
		    child_redirect(errfd, 2, O_WRONLY) == 0)
			execv(path, argv);
		code = errno;
		fd_write_all(report[1], &code, sizeof code);
		_exit(127);
	}
	close(report[1]);
	while ((got = read(report[0], &code, sizeof code)) < 0 &&
	    errno == EINTR)
		;
	close(report[0]);
	if (got == (ssize_t)sizeof code) {
		while (waitpid(*pid, &status, 0) < 0 && errno == EINTR)
			;
		*pid = -1;
		errno = code;
		return averr_set(err, "cannot start %s: %s", path,
		    strerror(code));
	}
	return 0;
}

void
child_kill_wait(pid_t pid, int *status)
{
	int st = 0;

	if (pid <= 0)
		return;
	kill(-pid, SIGKILL);
	kill(pid, SIGKILL);
	while (waitpid(pid, &st, 0) < 0 && errno == EINTR)
		;
	if (status != NULL)
		*status = st;
}

int
process_start_ticks(pid_t pid, long long *ticks)
{
	char path[64], buf[1024], *p, *end;
	FILE *f;
	size_t n;
	int field;

	*ticks = 0;
	snprintf(path, sizeof path, "/proc/%lld/stat", (long long)pid);
	if ((f = fopen(path, "r")) == NULL)
		return -1;
	n = fread(buf, 1, sizeof buf - 1, f);
	fclose(f);
	buf[n] = '\0';
	/* The name (field 2) is in parentheses and may hold anything, ')'
	 * and spaces too: count from the last ')', which ends field 2. */
	if ((p = strrchr(buf, ')')) == NULL)
		return -1;
	for (field = 2; field < 22 && p != NULL; field++)
		p = strchr(p + 1, ' ');
	if (p == NULL)
		return -1;
	errno = 0;
	*ticks = strtoll(p + 1, &end, 10);
	if (errno != 0 || end == p + 1 || *ticks <= 0)
		return -1;
	return 0;
}

int
process_is(pid_t pid, long long start)
{
	long long now;

	if (pid <= 0)
		return 0;
	if (start > 0 && process_start_ticks(pid, &now) == 0)
		return now == start;
	/* no start time to compare, or /proc hides the process (another
	 * user's, under hidepid): only whether some process has the pid */
	return kill(pid, 0) == 0 || errno != ESRCH;
}
