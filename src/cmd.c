/* cmd.c: the command table and what every command shares. */
#include "config.h"

#include "cmd.h"

#include <errno.h>
#include <getopt.h>
#include <math.h>
#include <stdarg.h>
#include <stdlib.h>
#include <string.h>

extern const struct cmd_entry cmd_init_entry;
extern const struct cmd_entry cmd_import_entry;
extern const struct cmd_entry cmd_list_entry;
extern const struct cmd_entry cmd_show_entry;
extern const struct cmd_entry cmd_delete_entry;
extern const struct cmd_entry cmd_help_entry;
extern const struct cmd_entry cmd_check_entry;
extern const struct cmd_entry cmd_train_entry;
extern const struct cmd_entry cmd_predict_entry;
extern const struct cmd_entry cmd_weights_entry;
extern const struct cmd_entry cmd_segment_entry;
extern const struct cmd_entry cmd_split_entry;
extern const struct cmd_entry cmd_eval_entry;
extern const struct cmd_entry cmd_compare_entry;
extern const struct cmd_entry cmd_cv_entry;
extern const struct cmd_entry cmd_demo_entry;
extern const struct cmd_entry cmd_tui_entry;
extern const struct cmd_entry cmd_render_entry;
extern const struct cmd_entry cmd_animate_entry;

const struct cmd_entry *const cmd_table[] = {
	&cmd_init_entry,
	&cmd_import_entry,
	&cmd_list_entry,
	&cmd_show_entry,
	&cmd_delete_entry,
	&cmd_check_entry,
	&cmd_help_entry,
	&cmd_train_entry,
	&cmd_predict_entry,
	&cmd_weights_entry,
	&cmd_segment_entry,
	&cmd_split_entry,
	&cmd_eval_entry,
	&cmd_compare_entry,
	&cmd_cv_entry,
	&cmd_demo_entry,
	&cmd_tui_entry,
	&cmd_render_entry,
	&cmd_animate_entry,
	NULL
};

const struct cmd_entry *
cmd_find(const char *name)
{
	for (int i = 0; cmd_table[i] != NULL; i++)
		if (strcmp(cmd_table[i]->name, name) == 0)
			return cmd_table[i];
	return NULL;
}

int
cmd_error(const struct cmd_entry *cmd, const struct averr *err)
{
	fprintf(stderr, "avanim: %s: %s\n", cmd->name, err->msg);
	return CMD_FAIL;
}

int
cmd_errorf(const struct cmd_entry *cmd, const char *fmt, ...)
{
	va_list ap;

	fprintf(stderr, "avanim: %s: ", cmd->name);
	va_start(ap, fmt);
	vfprintf(stderr, fmt, ap);
	va_end(ap);
	fputc('\n', stderr);
	return CMD_FAIL;
}

static void
print_usage_lines(const struct cmd_entry *cmd, FILE *fp, const char *first)
{
	const char *p = cmd->usage;
	int line = 0;

	while (*p != '\0') {
		size_t n = strcspn(p, "\n");

		fprintf(fp, "%s avanim %s %.*s\n", line == 0 ? first :
		    "      ", cmd->name, (int)n, p);
		p += n;
		if (*p == '\n')
			p++;
		line++;
	}
	if (line == 0)
		fprintf(fp, "%s avanim %s\n", first, cmd->name);
}

int
cmd_usage(const struct cmd_entry *cmd, const char *why)
{
	if (why != NULL)
		fprintf(stderr, "avanim: %s: %s\n", cmd->name, why);
	print_usage_lines(cmd, stderr, "usage:");
	return CMD_USAGE;
}

void
cmd_print_help(const struct cmd_entry *cmd, FILE *fp)
{
	print_usage_lines(cmd, fp, "usage:");
	fprintf(fp, "\n%s\n", cmd->summary);
	if (cmd->options != NULL)
		fprintf(fp, "\noptions:\n%s", cmd->options);
	fprintf(fp, "\nSee man avanim-%s for the whole story.\n", cmd->name);
}

int
cmd_getopt(const struct cmd_entry *cmd, int argc, char **argv,
    const char *shortopts, const struct option *longopts)
{
	int c;

	opterr = 0;
	c = getopt_long(argc, argv, shortopts, longopts, NULL);
	if (c == '?' || c == ':') {
		char why[128];

		/* optopt is a short option's letter, or the code of a
		 * long option missing its value (from 256 on) */
		if (optopt > 0 && optopt < 256 && c == ':')
			snprintf(why, sizeof why, "option -%c needs a value",
			    optopt);
		else if (optopt > 0 && optopt < 256)
			snprintf(why, sizeof why, "unknown option -%c", optopt);
		else
			snprintf(why, sizeof why, "unknown option or missing "
			    "value: %s", argv[optind - 1]);
		cmd_usage(cmd, why);
		return '?';
	}
	return c;
}

int
cmd_parse_double(const struct cmd_entry *cmd, const char *opt,
    const char *arg, double *out)
{
	char *end;
	char why[160];

	errno = 0;
	*out = strtod(arg, &end);
	if (end == arg || *end != '\0' || errno == ERANGE || !isfinite(*out)) {
		snprintf(why, sizeof why, "%s: '%s' is not a number", opt, arg);
		cmd_usage(cmd, why);
		return -1;
	}
	return 0;
}

int
cmd_parse_long(const struct cmd_entry *cmd, const char *opt, const char *arg,
    long lo, long hi, long *out)
{
	char *end;
	char why[160];

	errno = 0;
	*out = strtol(arg, &end, 10);
	if (end == arg || *end != '\0' || errno == ERANGE || *out < lo ||
	    *out > hi) {
		snprintf(why, sizeof why, "%s: '%s' is not a whole number "
		    "from %ld to %ld", opt, arg, lo, hi);
		cmd_usage(cmd, why);
		return -1;
	}
	return 0;
}
