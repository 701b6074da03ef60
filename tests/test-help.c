/* test-help.c: every command's help fits an 80-column terminal, its
 * summary and each option's help wrapped at spaces with every word kept. */
#include "config.h"

#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include <cmocka.h>

#include "cmd.h"

/* The column an option's help starts in, on each of its lines. */
#define HELP_COLUMN 22

/* What f printed into a malloc'd string. */
struct printed {
	char *text;
	size_t len;
	FILE *fp;
};

static void
printed_begin(struct printed *p)
{
	p->text = NULL;
	p->len = 0;
	p->fp = open_memstream(&p->text, &p->len);
	assert_non_null(p->fp);
}

static char *
printed_end(struct printed *p)
{
	assert_int_equal(fclose(p->fp), 0);
	return p->text;
}

/* The columns (UTF-8 characters) of the n bytes at s. */
static int
columns(const char *s, size_t n)
{
	int c = 0;

	for (size_t k = 0; k < n; k++)
		if (((unsigned char)s[k] & 0xC0) != 0x80)
			c++;
	return c;
}

/* The next line of *p (without its newline) into line (size n); 0 at
 * the end of the text. */
static int
next_line(const char **p, char *line, size_t n)
{
	size_t len;

	if (**p == '\0')
		return 0;
	len = strcspn(*p, "\n");
	assert_true(len < n);
	memcpy(line, *p, len);
	line[len] = '\0';
	*p += len;
	if (**p == '\n')
		(*p)++;
	return 1;
}

/* Every line of text is within CMD_WIDTH columns, but for one that holds
 * a single word (what is too long is printed whole, not cut). */
static void
assert_narrow(const char *what, const char *text)
{
	const char *p = text;
	char line[4096];

	while (next_line(&p, line, sizeof line)) {
		const char *w = line + strspn(line, " ");

		if (columns(line, strlen(line)) > CMD_WIDTH &&
		    strchr(w, ' ') != NULL)
			fail_msg("%s: a line of %d columns: %s", what,
			    columns(line, strlen(line)), line);
	}
}

/* Append the words of s (leading spaces gone) to joined, one space
 * apart. */
static void
join(char *joined, size_t size, const char *s)
{
	size_t len = strlen(joined);

	s += strspn(s, " ");
	snprintf(joined + len, size - len, "%s%s", len ? " " : "", s);
}

/* An option's words as the help's left column shows them. */
static void
words_of(const struct optdef *o, char *buf, size_t size)
{
	char letter[8] = "";

	if (o->key > 0 && o->key < OPTDEF_LONG_ONLY)
		snprintf(letter, sizeof letter, "-%c, ", o->key);
	snprintf(buf, size, "%s--%s%s%s", letter, o->name,
	    o->arg != NULL ? " " : "", o->arg != NULL ? o->arg : "");
}

/* Whether line is a further line of an option's help: its text starts
 * at HELP_COLUMN. */
static int
continues(const char *line)
{
	return strspn(line, " ") == HELP_COLUMN && line[HELP_COLUMN] != '\0';
}

/*
 * cmd's help: within CMD_WIDTH; the summary's lines joined are the
 * summary; each option, in the table's order, its words in the left
 * column and its help's lines, starting at HELP_COLUMN, joined the row's
 * help.
 */
static void
check_help(const struct cmd_entry *cmd)
{
	struct printed out;
	const char *p;
	char *text, line[4096], joined[8192], words[256];
	const struct optdef *o;

	printed_begin(&out);
	cmd_print_help(cmd, out.fp);
	text = printed_end(&out);
	assert_narrow(cmd->name, text);
	p = text;
	/* the usage, to the first empty line */
	while (next_line(&p, line, sizeof line) && line[0] != '\0')
		;
	joined[0] = '\0';
	while (next_line(&p, line, sizeof line) && line[0] != '\0')
		join(joined, sizeof joined, line);
	if (strcmp(joined, cmd->summary) != 0)
		fail_msg("%s: the summary's lines are '%s', not '%s'",
		    cmd->name, joined, cmd->summary);
	if (cmd->options == NULL || cmd->options[0].name == NULL) {
		free(text);
		return;
	}
	assert_true(next_line(&p, line, sizeof line));
	assert_string_equal(line, "options:");
	assert_true(next_line(&p, line, sizeof line));
	for (o = cmd->options; o->name != NULL; o++) {
		size_t n;

		words_of(o, words, sizeof words);
		n = strlen(words);
		if (strncmp(line, "  ", 2) != 0 ||
		    strncmp(line + 2, words, n) != 0)
			fail_msg("%s: '%s' where --%s was due", cmd->name, line,
			    o->name);
		joined[0] = '\0';
		if (line[2 + n] == '\0') {
			/* words too wide for the column: the help below */
			assert_true(n + 3 > HELP_COLUMN);
		} else {
			if (strspn(line + 2 + n, " ") < 2 ||
			    columns(line, strlen(line)) <= HELP_COLUMN ||
			    line[HELP_COLUMN - 1] != ' ' ||
			    line[HELP_COLUMN] == ' ')
				fail_msg("%s: --%s's help is not in its "
				    "column: '%s'", cmd->name, o->name, line);
			join(joined, sizeof joined, line + HELP_COLUMN);
		}
		while (next_line(&p, line, sizeof line) && continues(line))
			join(joined, sizeof joined, line);
		if (strcmp(joined, o->help) != 0)
			fail_msg("%s: --%s's help's lines are '%s', not '%s'",
			    cmd->name, o->name, joined, o->help);
	}
	/* the options are done: an empty line */
	assert_string_equal(line, "");
	free(text);
}

/* Every command of the table. */
static void
test_every_command(void **state)
{
	int n = 0;

	(void)state;
	for (int k = 0; cmd_table[k] != NULL; k++, n++)
		check_help(cmd_table[k]);
	assert_true(n > 20);
}

/* A request for the made-up command's rows. */
struct made_up {
	const char *text;
	int flag;
};

static int
made_up_run(struct cmd_ctx *ctx, void *request, int nargs, char **args)
{
	(void)ctx;
	(void)request;
	(void)nargs;
	(void)args;
	return CMD_OK;
}

#define WORD70 "aaaaaaaaaabbbbbbbbbbccccccccccddddddddddeeeeeeeeeeffffffffff" \
	"gggggggggg"

static const struct optdef made_up_options[] = {
	/* a word longer than the room: printed whole on a line of its own */
	OPT_STRING('t', "text", "T", struct made_up, text,
	    "before " WORD70 " after"),
	/* words wider than the column: the help on the lines below */
	OPT_STRING(0, "a-very-long-option", "VALUES", struct made_up, text,
	    "the help of an option whose words are too wide for their "
	    "column, and long enough to wrap"),
	/* 57 columns: the room exactly */
	OPT_FLAG(0, "exact", struct made_up, flag,
	    "xxxxxxxxx xxxxxxxxx xxxxxxxxx xxxxxxxxx xxxxxxxxx xxxxxxx"),
	/* 58 columns: one word wraps */
	OPT_FLAG(0, "over", struct made_up, flag,
	    "xxxxxxxxx xxxxxxxxx xxxxxxxxx xxxxxxxxx xxxxxxxxx xxxxxxxx"),
	OPT_END
};

static const struct cmd_entry made_up_entry = {
	.name = "made-up",
	.operands = "FILE",
	.summary = "A command whose summary holds a word longer than a line: "
	    WORD70 WORD70 " and more words after it, to wrap again.",
	.options = made_up_options,
	.request_size = sizeof(struct made_up),
	.run = made_up_run,
};

/* Long words are kept whole; the room is used to its last column. */
static void
test_edges(void **state)
{
	struct printed out;
	char *text;

	(void)state;
	check_help(&made_up_entry);
	printed_begin(&out);
	cmd_print_help(&made_up_entry, out.fp);
	text = printed_end(&out);
	/* the long words alone on their lines, uncut */
	assert_non_null(strstr(text, "\n" WORD70 WORD70 "\n"));
	assert_non_null(strstr(text, "  -t, --text T        before\n"
	    "                      " WORD70 "\n"
	    "                      after\n"));
	assert_non_null(strstr(text, "  --a-very-long-option VALUES\n"
	    "                      the help of"));
	assert_non_null(strstr(text, "  --exact             xxxxxxxxx "
	    "xxxxxxxxx xxxxxxxxx xxxxxxxxx xxxxxxxxx xxxxxxx\n"));
	assert_non_null(strstr(text, "  --over              xxxxxxxxx "
	    "xxxxxxxxx xxxxxxxxx xxxxxxxxx xxxxxxxxx\n"
	    "                      xxxxxxxx\n"));
	free(text);
}

/* cmd_print_wrapped: from a column, under an indent, in characters. */
static void
test_wrapped(void **state)
{
	struct printed out;
	char *text;
	char accents[256] = "";

	(void)state;
	printed_begin(&out);
	cmd_print_wrapped(out.fp, "aaa bbb", CMD_WIDTH - 4, 4);
	cmd_print_wrapped(out.fp, "  two  spaces   collapse ", 0, 0);
	cmd_print_wrapped(out.fp, "", 10, 10);
	text = printed_end(&out);
	assert_string_equal(text, "aaa\n    bbb\ntwo spaces collapse\n\n");
	free(text);

	/* 40 two-byte characters and 38 more: 79 columns, one line */
	for (int k = 0; k < 40; k++)
		strcat(accents, "\xc3\xa9");
	strcat(accents, " xxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxx");
	printed_begin(&out);
	cmd_print_wrapped(out.fp, accents, 0, 0);
	text = printed_end(&out);
	assert_int_equal(strchr(text, '\n') - text, (long)strlen(accents));
	free(text);
}

int
main(void)
{
	const struct CMUnitTest tests[] = {
		cmocka_unit_test(test_every_command),
		cmocka_unit_test(test_edges),
		cmocka_unit_test(test_wrapped),
	};

	return cmocka_run_group_tests(tests, NULL, NULL);
}
