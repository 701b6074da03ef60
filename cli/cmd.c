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
#include "table.h"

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

/* One option of the usage into buf: "[-o DIR]", "[--format png|y4m]",
 * "[--json]"; without brackets when required. */
static void
usage_word(const struct optdef *o, char *buf, size_t size)
{
	char name[80], value[256] = "";
	int required = (o->flags & OPTDEF_REQUIRED) != 0;

	if (o->key > 0 && o->key < OPTDEF_LONG_ONLY)
		snprintf(name, sizeof name, "-%c", o->key);
	else
		snprintf(name, sizeof name, "--%s", o->name);
	if (o->parser == OPTDEF_WORDS && o->words != NULL) {
		size_t len = 0;

		value[len++] = ' ';
		for (int k = 0; o->words[k] != NULL && len < sizeof value; k++)
			len += (size_t)snprintf(value + len, sizeof value - len,
			    "%s%s", k ? "|" : "", o->words[k]);
	} else if (o->arg != NULL) {
		snprintf(value, sizeof value, " %s", o->arg);
	}
	snprintf(buf, size, "%s%s%s%s", required ? "" : "[", name, value,
	    required ? "" : "]");
}

/* The usage made from the rows: the operands' lines, the options after
 * the last, wrapped under it. */
static void
print_usage_lines(const struct cmd_entry *cmd, FILE *fp, const char *first)
{
	const char *p = cmd->operands != NULL ? cmd->operands : "";
	char lead[64], word[400];
	int col, indent;

	snprintf(lead, sizeof lead, "%s avanim %s", first, cmd->name);
	indent = (int)strlen(lead) + 1;
	/* every line of the operands but the last: other forms */
	while (strchr(p, '\n') != NULL) {
		size_t n = strcspn(p, "\n");

		fprintf(fp, "%s %.*s\n", lead, (int)n, p);
		p += n + 1;
		memset(lead, ' ', strlen(first));
	}
	col = fprintf(fp, "%s%s%s", lead, *p ? " " : "", p);
	for (const struct optdef *o = cmd->options; o != NULL &&
	    o->name != NULL; o++) {
		int len;

		usage_word(o, word, sizeof word);
		len = (int)strlen(word);
		if (col + 1 + len > CMD_WIDTH && col > indent) {
			fprintf(fp, "\n%*s", indent - 1, "");
			col = indent - 1;
		}
		col += fprintf(fp, " %s", word);
	}
	fputc('\n', fp);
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
cmd_print_wrapped(FILE *fp, const char *text, int col, int indent)
{
	table_print_wrapped(fp, text, CMD_WIDTH, (size_t)col, (size_t)indent);
}

/* The width of the option column of the help, less the space after it. */
#define HELP_WORDS 19
/* The column the options' help starts in (0-based), on every line. */
#define HELP_COLUMN (2 + HELP_WORDS + 1)

/* An option's left column in the help: "-o, --output FILE". */
static void
option_words(const struct optdef *o, char *buf, size_t size)
{
	char letter[8] = "";

	if (o->key > 0 && o->key < OPTDEF_LONG_ONLY)
		snprintf(letter, sizeof letter, "-%c, ", o->key);
	snprintf(buf, size, "%s--%s%s%s", letter, o->name,
	    o->arg != NULL ? " " : "", o->arg != NULL ? o->arg : "");
}

void
cmd_print_help(const struct cmd_entry *cmd, FILE *fp)
{
	char words[128];

	print_usage_lines(cmd, fp, "usage:");
	fputc('\n', fp);
	cmd_print_wrapped(fp, cmd->summary, 0, 0);
	if (cmd->options != NULL && cmd->options[0].name != NULL) {
		fprintf(fp, "\noptions:\n");
		for (const struct optdef *o = cmd->options; o->name != NULL;
		    o++) {
			/* the words and the help are at least two spaces
			 * apart, so that scripts can tell them apart; the
			 * help's further lines start in its column */
			option_words(o, words, sizeof words);
			if (strlen(words) >= HELP_WORDS)
				fprintf(fp, "  %s\n%*s", words, HELP_COLUMN, "");
			else
				fprintf(fp, "  %-*s ", HELP_WORDS, words);
			cmd_print_wrapped(fp, o->help, HELP_COLUMN,
			    HELP_COLUMN);
		}
	}
	fprintf(fp, "\nSee man avanim-%s for the whole story.\n", cmd->name);
}

/*
 * The state of parsing one command line: the getopt_long tables made
 * from the command's rows, the value of the option just read, and the
 * operands once the options are done.
 */
struct cmd_parse {
	const struct cmd_entry *cmd;
	int argc;
	char **argv;
	const char *arg;	/* the value of the option just returned */
	int nargs;		/* the operands, once parsing is done */
	char **args;
	int started;
	int status;		/* after '?': CMD_OK for help, else CMD_USAGE
				 * or CMD_FAIL */
	struct option *longopts;
	char *shortopts;
};

/* The value getopt_long returns for row k of a table: its letter, or
 * CMD_ROW_BASE + k. */
#define CMD_ROW_BASE 0x10000

static int
row_value(const struct cmd_entry *cmd, const struct optdef *o)
{
	if (o->key > 0 && o->key < OPTDEF_LONG_ONLY)
		return o->key;
	return CMD_ROW_BASE + (int)(o - cmd->options);
}

/* The rows of cmd's table. */
static size_t
count_rows(const struct cmd_entry *cmd)
{
	size_t n = 0;

	while (cmd->options != NULL && cmd->options[n].name != NULL)
		n++;
	return n;
}

/* Make the getopt_long tables of cmd's options into p, with -h and
 * --help, which every command takes; -1 when memory runs out. */
static int
build_tables(struct cmd_parse *p)
{
	size_t rows = count_rows(p->cmd), n = 0, s = 0;

	p->longopts = calloc(rows + 2, sizeof *p->longopts);
	p->shortopts = calloc(3 * rows + 4, 1);
	if (p->longopts == NULL || p->shortopts == NULL)
		return -1;
	p->shortopts[s++] = ':';
	p->shortopts[s++] = 'h';
	p->longopts[n].name = "help";
	p->longopts[n].has_arg = no_argument;
	p->longopts[n].flag = NULL;
	p->longopts[n++].val = 'h';
	for (const struct optdef *o = p->cmd->options; o != NULL &&
	    o->name != NULL; o++) {
		/* a row without a parser is a table made by hand, not with
		 * the OPT_* macros: no command runs with one */
		if (o->parser < OPTDEF_FLAG || o->parser > OPTDEF_CALLBACK) {
			fprintf(stderr, "avanim: %s: option --%s has no "
			    "parser\n", p->cmd->name, o->name);
			return -1;
		}
		if (o->key == 'h' || strcmp(o->name, "help") == 0)
			continue;
		p->longopts[n].name = o->name;
		p->longopts[n].has_arg = o->arg != NULL ? required_argument :
		    no_argument;
		p->longopts[n].flag = NULL;
		p->longopts[n++].val = row_value(p->cmd, o);
		if (o->key > 0 && o->key < OPTDEF_LONG_ONLY) {
			p->shortopts[s++] = (char)o->key;
			if (o->arg != NULL)
				p->shortopts[s++] = ':';
		}
	}
	p->shortopts[s] = '\0';
	return 0;
}

static void
cmd_parse_init(struct cmd_parse *p, const struct cmd_entry *cmd, int argc,
    char **argv)
{
	memset(p, 0, sizeof *p);
	p->cmd = cmd;
	p->argc = argc;
	p->argv = argv;
	if (build_tables(p) != 0) {
		p->status = CMD_FAIL;
		if (p->longopts == NULL || p->shortopts == NULL) {
			free(p->longopts);
			free(p->shortopts);
			p->longopts = NULL;
			p->shortopts = NULL;
		}
	}
}

static void
cmd_parse_free(struct cmd_parse *p)
{
	free(p->longopts);
	free(p->shortopts);
	p->longopts = NULL;
	p->shortopts = NULL;
}

/* The declared option getopt_long returned as c, or NULL. */
static const struct optdef *
option_by_key(const struct cmd_entry *cmd, int c)
{
	for (const struct optdef *o = cmd->options; o != NULL &&
	    o->name != NULL; o++)
		if (row_value(cmd, o) == c)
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

	/* optopt is a short option's letter, or the row_value of a long
	 * option missing its value (CMD_ROW_BASE on); 0 for an unknown
	 * long option */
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

/*
 * The next option of p as the value of its row (row_value), with its
 * value in p->arg; -1 when the options are done (operands in p->args);
 * '?' after printing a usage error for an unknown option (with the
 * nearest one, "did you mean --valid?") or a missing value, or after
 * printing the help for -h or --help, which every command takes.
 */
static int
cmd_getopt(struct cmd_parse *p)
{
	int c;

	if (p->longopts == NULL || p->status == CMD_FAIL) {
		if (p->longopts == NULL)
			fprintf(stderr, "avanim: %s: out of memory\n",
			    p->cmd->name);
		p->status = CMD_FAIL;
		return '?';
	}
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
	struct averr err;
	void *req;
	int c, rc;

	req = calloc(1, cmd->request_size > 0 ? cmd->request_size : 1);
	if (req == NULL) {
		fprintf(stderr, "avanim: %s: out of memory\n", cmd->name);
		return CMD_FAIL;
	}
	if (cmd->request_init != NULL)
		cmd->request_init(req);
	cmd_parse_init(&p, cmd, argc, argv);
	while ((c = cmd_getopt(&p)) != -1) {
		const struct optdef *o;

		if (c == '?') {
			rc = p.status;
			goto out;
		}
		/* every row has its parser and destination: the table is
		 * the only place an option is handled */
		o = option_by_key(cmd, c);
		if (o == NULL || optdef_apply(o, req, p.arg, &err) != 0) {
			rc = cmd_usage(cmd, o == NULL ? "unknown option" :
			    err.msg);
			goto out;
		}
	}
	rc = cmd->run(ctx, req, p.nargs, p.args);
out:
	cmd_parse_free(&p);
	free(req);
	return rc;
}

void
cmd_warn(const struct cmd_entry *cmd, const char *warning)
{
	if (warning[0] != '\0')
		fprintf(stderr, "avanim: %s: warning: %s\n", cmd->name,
		    warning);
}

/* The most runs of bad frames the warning lists one by one. */
#define BAD_FRAME_RUNS 12

void
cmd_warn_bad_frames(const struct cmd_entry *cmd, const int *frames, size_t n)
{
	int runs = 0;

	if (n == 0)
		return;
	fprintf(stderr, "avanim: %s: warning: flipped or degenerate "
	    "triangles in %zu frame%s: ", cmd->name, n, n == 1 ? "" : "s");
	for (size_t k = 0; k < n;) {
		size_t e = k;

		while (e + 1 < n && frames[e + 1] == frames[e] + 1)
			e++;
		if (runs == BAD_FRAME_RUNS) {
			fputs(", ...", stderr);
			break;
		}
		fprintf(stderr, "%s%d", runs ? ", " : "", frames[k]);
		if (e > k)
			fprintf(stderr, "-%d", frames[e]);
		runs++;
		k = e + 1;
	}
	fputc('\n', stderr);
}

/* The signal that asked the command to stop, and how many came (the
 * handler is never interrupted by another): the only state of the
 * process the signal handler may touch. */
static volatile sig_atomic_t stop_signal;
static volatile sig_atomic_t stop_count;

static void
on_stop_signal(int sig)
{
	stop_signal = sig;
	stop_count++;
}

void
cmd_stop_begin(struct cmd_stop *s)
{
	struct sigaction sa;

	stop_signal = 0;
	stop_count = 0;
	s->waiting = 0;
	memset(&sa, 0, sizeof sa);
	sa.sa_handler = on_stop_signal;
	sigemptyset(&sa.sa_mask);
	sigaddset(&sa.sa_mask, SIGINT);
	sigaddset(&sa.sa_mask, SIGTERM);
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
cmd_stop_count(void)
{
	return stop_count;
}

int
cmd_progress(void *bar, double done, double total, const char *what)
{
	if (stop_signal != 0)
		return 1;
	return progress_bar_update(bar, done, total, what);
}
