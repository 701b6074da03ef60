/* main.c: the avanim command: global options, then one command. */
#include "config.h"

#include <locale.h>
#include <signal.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "cmd.h"

static void
usage(FILE *fp)
{
	fprintf(fp, "usage: avanim [-d DB] COMMAND [ARG...]\n"
	    "       avanim help [COMMAND]\n"
	    "       avanim --version\n");
}

int
main(int argc, char **argv)
{
	struct cmd_ctx ctx;
	const struct cmd_entry *cmd;
	const char *env = getenv("AVANIM_DB");
	int i = 1;

	setlocale(LC_ALL, "");
	/* Numbers are always read and written with a '.', whatever the
	 * user's locale says. */
	setlocale(LC_NUMERIC, "C");
	/* Past a file-size limit a write fails with EFBIG, which the
	 * command reports and rolls back, instead of killing it midway. */
	signal(SIGXFSZ, SIG_IGN);
	ctx.db_path = env != NULL && env[0] != '\0' ? env : "avanim.db";
	ctx.argv0 = "avanim";
	while (i < argc && argv[i][0] == '-') {
		if (strcmp(argv[i], "-d") == 0 || strcmp(argv[i], "--db") == 0) {
			if (i + 1 >= argc) {
				fprintf(stderr, "avanim: -d needs a file\n");
				usage(stderr);
				return CMD_USAGE;
			}
			ctx.db_path = argv[i + 1];
			i += 2;
		} else if (strncmp(argv[i], "--db=", 5) == 0) {
			ctx.db_path = argv[i] + 5;
			i++;
		} else if (strcmp(argv[i], "--version") == 0 ||
		    strcmp(argv[i], "-V") == 0) {
			printf("avanim %s\n", PACKAGE_VERSION);
			return CMD_OK;
		} else if (strcmp(argv[i], "-h") == 0 ||
		    strcmp(argv[i], "--help") == 0) {
			i = argc;
			cmd = cmd_find("help");
			return cmd_run(cmd, &ctx, 1, (char *[]){ "help", NULL });
		} else {
			fprintf(stderr, "avanim: unknown option %s\n", argv[i]);
			usage(stderr);
			return CMD_USAGE;
		}
	}
	if (i >= argc) {
		/* A bare avanim on a terminal opens the workbench. */
		cmd = cmd_find("tui");
		if (cmd != NULL && isatty(STDIN_FILENO) &&
		    isatty(STDOUT_FILENO))
			return cmd_run(cmd, &ctx, 1, (char *[]){ "tui", NULL });
		usage(stderr);
		return CMD_USAGE;
	}
	cmd = cmd_find(argv[i]);
	if (cmd == NULL) {
		fprintf(stderr, "avanim: unknown command '%s' (avanim help "
		    "lists them)\n", argv[i]);
		return CMD_USAGE;
	}
	return cmd_run(cmd, &ctx, argc - i, argv + i);
}
