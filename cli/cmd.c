/* cmd.c: the command table and what every command shares. */
#include "config.h"

#include "cmd.h"

#include <getopt.h>
#include <stdarg.h>
#include <stdlib.h>
#include <string.h>
#include <sys/wait.h>

#include "progress.h"
#include "suggest.h"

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
extern const struct cmd_entry cmd_sweep_entry;
extern const struct cmd_entry cmd_merge_entry;
extern const struct cmd_entry cmd_demo_entry;
extern const struct cmd_entry cmd_tui_entry;
extern const struct cmd_entry cmd_render_entry;
extern const struct cmd_entry cmd_animate_entry;
extern const struct cmd_entry cmd_live_entry;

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
	&cmd_sweep_entry,
	&cmd_merge_entry,
	&cmd_demo_entry,
	&cmd_tui_entry,
	&cmd_render_entry,
	&cmd_animate_entry,
	&cmd_live_entry,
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

/* The width of the option column of the help, less the space after it. */
#define HELP_WORDS 19

/* An option's left column in the help: "-o, --output FILE". */
static void
option_words(const struct optdef *o, char *buf, size_t size)
{
	char letter[8] = "";

	if (o->key < OPTDEF_LONG_ONLY)
		snprintf(letter, sizeof letter, "-%c, ", o->key);
	snprintf(buf, size, "%s--%s%s%s", letter, o->name,
	    o->arg != NULL ? " " : "", o->arg != NULL ? o->arg : "");
}

void
cmd_print_help(const struct cmd_entry *cmd, FILE *fp)
{
	char words[128];

	print_usage_lines(cmd, fp, "usage:");
	fprintf(fp, "\n%s\n", cmd->summary);
	if (cmd->options != NULL && cmd->options[0].name != NULL) {
		fprintf(fp, "\noptions:\n");
		for (const struct optdef *o = cmd->options; o->name != NULL;
		    o++) {
			/* the words and the help are at least two spaces
			 * apart, so that scripts can tell them apart */
			option_words(o, words, sizeof words);
			if (strlen(words) >= HELP_WORDS)
				fprintf(fp, "  %s\n  %-*s %s\n", words,
				    HELP_WORDS, "", o->help);
			else
				fprintf(fp, "  %-*s %s\n", HELP_WORDS, words,
				    o->help);
		}
	}
	fprintf(fp, "\nSee man avanim-%s for the whole story.\n", cmd->name);
}

/* Make the getopt_long tables of cmd's options into p, with -h and
 * --help, which every command takes. */
static void
build_tables(struct cmd_parse *p)
{
	size_t n = 0, s = 0;

	p->shortopts[s++] = ':';
	p->shortopts[s++] = 'h';
	p->longopts[n].name = "help";
	p->longopts[n].has_arg = no_argument;
	p->longopts[n].flag = NULL;
	p->longopts[n++].val = 'h';
	for (const struct optdef *o = p->cmd->options; o != NULL &&
	    o->name != NULL && n < CMD_MAX_OPTIONS; o++, n++) {
		if (o->key == 'h' || strcmp(o->name, "help") == 0)
			continue;
		p->longopts[n].name = o->name;
		p->longopts[n].has_arg = o->arg != NULL ? required_argument :
		    no_argument;
		p->longopts[n].flag = NULL;
		p->longopts[n].val = o->key;
		if (o->key < OPTDEF_LONG_ONLY) {
			p->shortopts[s++] = (char)o->key;
			if (o->arg != NULL)
				p->shortopts[s++] = ':';
		}
	}
	memset(&p->longopts[n], 0, sizeof p->longopts[n]);
	p->shortopts[s] = '\0';
}

void
cmd_parse_init(struct cmd_parse *p, const struct cmd_entry *cmd, int argc,
    char **argv)
{
	memset(p, 0, sizeof *p);
	p->cmd = cmd;
	p->argc = argc;
	p->argv = argv;
	build_tables(p);
}

/* The declared option whose key is key, or NULL. */
static const struct optdef *
option_by_key(const struct cmd_entry *cmd, int key)
{
	for (const struct optdef *o = cmd->options; o != NULL &&
	    o->name != NULL; o++)
		if (o->key == key)
			return o;
	return NULL;
}

/* "unknown option --WORD", and the nearest option when one is near. */
static void
unknown_long(struct cmd_parse *p, const char *text, char *why, size_t size)
{
	char word[SUGGEST_MAX + 1];
	struct suggest s;

	snprintf(word, sizeof word, "%.*s", (int)strcspn(text + 2, "="),
	    text + 2);
	suggest_init(&s, word);
	suggest_offer(&s, "help");
	for (const struct optdef *o = p->cmd->options; o != NULL &&
	    o->name != NULL; o++)
		suggest_offer(&s, o->name);
	if (suggest_best(&s) != NULL)
		snprintf(why, size, "unknown option --%s; did you mean --%s?",
		    word, suggest_best(&s));
	else
		snprintf(why, size, "unknown option --%s", word);
}

/* The usage error of the option getopt_long refused. */
static void
option_error(struct cmd_parse *p, int c)
{
	const char *text = p->argv[optind - 1];
	const struct optdef *o;
	char why[SUGGEST_MAX * 2 + 64];

	/* optopt is a short option's letter, or the key of a long
	 * option missing its value (from OPTDEF_LONG_ONLY on); 0 for an
	 * unknown long option */
	if (c == ':' && (o = option_by_key(p->cmd, optopt)) != NULL &&
	    strncmp(text, "--", 2) == 0)
		snprintf(why, sizeof why, "option --%s needs a value",
		    o->name);
	else if (c == '?' && (o = option_by_key(p->cmd, optopt)) != NULL &&
	    strncmp(text, "--", 2) == 0)
		snprintf(why, sizeof why, "option --%s takes no value", o->name);
	else if (c == ':' && optopt > 0 && optopt < OPTDEF_LONG_ONLY)
		snprintf(why, sizeof why, "option -%c needs a value", optopt);
	else if (optopt > 0 && optopt < OPTDEF_LONG_ONLY)
		snprintf(why, sizeof why, "unknown option -%c", optopt);
	else if (strncmp(text, "--", 2) == 0)
		unknown_long(p, text, why, sizeof why);
	else
		snprintf(why, sizeof why, "unknown option %s", text);
	cmd_usage(p->cmd, why);
}

int
cmd_getopt(struct cmd_parse *p)
{
	int c;

	if (!p->started) {
		/* 0, not 1: glibc then forgets a half-read "-abc" too */
		optind = 0;
		p->started = 1;
	}
	opterr = 0;
	c = getopt_long(p->argc, p->argv, p->shortopts, p->longopts, NULL);
	p->arg = optarg;
	if (c == '?' || c == ':') {
		option_error(p, c);
		p->status = CMD_USAGE;
		return '?';
	}
	if (c == 'h' && option_by_key(p->cmd, 'h') == NULL) {
		cmd_print_help(p->cmd, stdout);
		p->status = CMD_OK;
		return '?';
	}
	if (c == -1) {
		p->nargs = p->argc - optind;
		p->args = p->argv + optind;
	}
	return c;
}

int
cmd_run(const struct cmd_entry *cmd, struct cmd_ctx *ctx, int argc,
    char **argv)
{
	struct cmd_parse p;
	char **copy;
	int c;

	/* A first pass over a copy (getopt_long reorders what it reads),
	 * so that -h, --help and a wrong option are answered alike for
	 * every command before it runs. */
	copy = malloc(((size_t)argc + 1) * sizeof *copy);
	if (copy == NULL) {
		fprintf(stderr, "avanim: %s: out of memory\n", cmd->name);
		return CMD_FAIL;
	}
	memcpy(copy, argv, ((size_t)argc + 1) * sizeof *copy);
	cmd_parse_init(&p, cmd, argc, copy);
	while ((c = cmd_getopt(&p)) != -1 && c != '?')
		;
	free(copy);
	if (c == '?')
		return p.status;
	return cmd->exec(ctx, argc, argv);
}

int
cmd_parse_double(const struct cmd_entry *cmd, const char *opt,
    const char *arg, double *out)
{
	struct averr err;

	if (optdef_parse_double(opt, arg, out, &err) != 0) {
		cmd_usage(cmd, err.msg);
		return -1;
	}
	return 0;
}

int
cmd_parse_long(const struct cmd_entry *cmd, const char *opt, const char *arg,
    long lo, long hi, long *out)
{
	struct averr err;

	if (optdef_parse_long(opt, arg, lo, hi, out, &err) != 0) {
		cmd_usage(cmd, err.msg);
		return -1;
	}
	return 0;
}

/* The signal that asked the command to stop: the one piece of state of
 * the process the signal handler may touch. */
static volatile sig_atomic_t stop_signal;

static void
on_stop_signal(int sig)
{
	stop_signal = sig;
}

void
cmd_stop_begin(struct cmd_stop *s)
{
	struct sigaction sa;

	stop_signal = 0;
	s->waiting = 0;
	memset(&sa, 0, sizeof sa);
	sa.sa_handler = on_stop_signal;
	sigemptyset(&sa.sa_mask);
	sa.sa_flags = SA_RESTART;
	sigaction(SIGINT, &sa, &s->old_int);
	sigaction(SIGTERM, &sa, &s->old_term);
}

/* SIGCHLD needs a handler of its own: with none, its default action
 * (ignore) would not end a sigsuspend. */
static void
on_child_signal(int sig)
{
	(void)sig;
}

void
cmd_stop_begin_waiting(struct cmd_stop *s)
{
	struct sigaction sa;
	sigset_t block;

	/* sigsuspend is never restarted: SA_RESTART does not matter here */
	cmd_stop_begin(s);
	memset(&sa, 0, sizeof sa);
	sa.sa_handler = on_child_signal;
	sigemptyset(&sa.sa_mask);
	sa.sa_flags = SA_NOCLDSTOP;
	sigaction(SIGCHLD, &sa, &s->old_chld);
	sigemptyset(&block);
	sigaddset(&block, SIGINT);
	sigaddset(&block, SIGTERM);
	sigaddset(&block, SIGCHLD);
	sigprocmask(SIG_BLOCK, &block, &s->old_mask);
	s->waiting = 1;
}

void
cmd_stop_end(struct cmd_stop *s)
{
	/* Unblocked first: a signal still pending reaches the handler
	 * here, not the action restored after. */
	if (s->waiting) {
		sigprocmask(SIG_SETMASK, &s->old_mask, NULL);
		sigaction(SIGCHLD, &s->old_chld, NULL);
		s->waiting = 0;
	}
	sigaction(SIGINT, &s->old_int, NULL);
	sigaction(SIGTERM, &s->old_term, NULL);
}

pid_t
cmd_wait_child(const struct cmd_stop *s, int *status, int stop_wakes)
{
	sigset_t unblocked = s->old_mask;

	sigdelset(&unblocked, SIGINT);
	sigdelset(&unblocked, SIGTERM);
	sigdelset(&unblocked, SIGCHLD);
	for (;;) {
		pid_t pid = waitpid(-1, status, WNOHANG);

		if (pid != 0)
			return pid;
		if (stop_wakes && stop_signal != 0)
			return 0;
		/* Atomically unblocks and sleeps: whatever comes after
		 * the two checks above ends it. */
		sigsuspend(&unblocked);
	}
}

int
cmd_stopped(void)
{
	return stop_signal;
}

int
cmd_progress(void *bar, double done, double total, const char *what)
{
	if (stop_signal != 0)
		return 1;
	return progress_bar_update(bar, done, total, what);
}
