/* optdef.h: how a command's options are declared, once, in a table. */
#ifndef AVANIM_OPTDEF_H
#define AVANIM_OPTDEF_H

#include <stddef.h>

#include "error.h"

/* The first key of an option that has no short letter. */
#define OPTDEF_LONG_ONLY 256

/* How a row's value is parsed and where it goes (struct optdef). */
enum optdef_parser {
	OPTDEF_FLAG = 1,	/* int: set to 1 (0 is no parser: a row
				 * made without the OPT_* macros) */
	OPTDEF_STRING,		/* const char *: the value */
	OPTDEF_NAME,		/* const char *: a store name, 1 to 200
				 * characters without spaces or ':' */
	OPTDEF_INT,		/* int: a whole number from lo to hi */
	OPTDEF_NUMBER,		/* double: above lo (or from lo with
				 * OPTDEF_FROM_LO) and at most hi */
	OPTDEF_WORDS,		/* int: the index of the value in words */
	OPTDEF_RANGES,		/* struct optdef_ranges: "1-3,7" */
	OPTDEF_CALLBACK		/* callback(request, row, value) */
};

/* A row's flags. */
#define OPTDEF_FROM_LO 1	/* OPTDEF_NUMBER: lo itself is allowed */
#define OPTDEF_REQUIRED 2	/* the usage shows it without brackets (the
				 * command says when it is missing) */

/* OPTDEF_RANGES's destination: whole numbers from lo to hi, as ranges
 * "A-B" or single numbers "A" split by commas, in the order given. */
#define OPTDEF_RANGES_MAX 64
struct optdef_ranges {
	int n;			/* ranges given; 0: the option was not */
	int from[OPTDEF_RANGES_MAX], to[OPTDEF_RANGES_MAX];
};

struct optdef;

/* A row's own parser: store arg into request (the command's request
 * struct, or the member at the row's offset; see struct optdef); -1 with
 * err set when arg is bad. */
typedef int (*optdef_callback)(void *dest, const struct optdef *o,
    const char *arg, struct averr *err);

/*
 * One option of a command. A table of them ends with an entry whose name
 * is NULL; from it the parser, the usage, the help text and the man-page
 * check are made. A row with a parser names its destination by offset
 * in the command's request (struct cmd_entry): the parser fills it, and
 * the command reads nothing but the request.
 */
struct optdef {
	const char *name;	/* the long name, "output" for --output */
	int key;		/* its short letter ('o'), or 0 (or a code
				 * from OPTDEF_LONG_ONLY up that its
				 * callback or a reader of the table knows
				 * it by) when it has none */
	const char *arg;	/* the value's name ("FILE"); NULL: a flag */
	const char *help;	/* one line of help */
	enum optdef_parser parser;
	size_t offset;		/* the destination in the request */
	size_t seen;		/* when not 0: 1 + the offset of an int set
				 * to 1 when the option is given */
	long lo, hi;		/* OPTDEF_INT and OPTDEF_RANGES: the range;
				 * OPTDEF_NUMBER: its bounds */
	int flags;		/* OPTDEF_FROM_LO, OPTDEF_REQUIRED */
	const char *const *words;	/* OPTDEF_WORDS, NULL-terminated */
	optdef_callback callback;	/* OPTDEF_CALLBACK: gets the member
					 * at offset */
	int id;			/* the callback's: which option it is */
};

/*
 * The rows, one macro a parser. T is the request's type and M its
 * member; L the short letter or 0; A the value's name; H the help;
 * after it, more fields of the row (.flags = OPTDEF_REQUIRED).
 */
#define OPT_FLAG(L, N, T, M, H, ...) \
	{ .name = (N), .key = (L), .help = (H), .parser = OPTDEF_FLAG, \
	  .offset = offsetof(T, M), __VA_ARGS__ }
#define OPT_STRING(L, N, A, T, M, H, ...) \
	{ .name = (N), .key = (L), .arg = (A), .help = (H), \
	  .parser = OPTDEF_STRING, .offset = offsetof(T, M), __VA_ARGS__ }
#define OPT_NAME(L, N, A, T, M, H, ...) \
	{ .name = (N), .key = (L), .arg = (A), .help = (H), \
	  .parser = OPTDEF_NAME, .offset = offsetof(T, M), __VA_ARGS__ }
#define OPT_INT(L, N, A, T, M, LO, HI, H, ...) \
	{ .name = (N), .key = (L), .arg = (A), .help = (H), \
	  .parser = OPTDEF_INT, .offset = offsetof(T, M), .lo = (LO), \
	  .hi = (HI), __VA_ARGS__ }
#define OPT_NUMBER(L, N, A, T, M, LO, HI, H, ...) \
	{ .name = (N), .key = (L), .arg = (A), .help = (H), \
	  .parser = OPTDEF_NUMBER, .offset = offsetof(T, M), .lo = (LO), \
	  .hi = (HI), __VA_ARGS__ }
#define OPT_NUMBER_SEEN(L, N, A, T, M, S, LO, HI, H, ...) \
	{ .name = (N), .key = (L), .arg = (A), .help = (H), \
	  .parser = OPTDEF_NUMBER, .offset = offsetof(T, M), \
	  .seen = 1 + offsetof(T, S), .lo = (LO), .hi = (HI), __VA_ARGS__ }
#define OPT_WORDS(L, N, A, T, M, W, H, ...) \
	{ .name = (N), .key = (L), .arg = (A), .help = (H), \
	  .parser = OPTDEF_WORDS, .offset = offsetof(T, M), .words = (W), \
	  __VA_ARGS__ }
#define OPT_RANGES(L, N, A, T, M, LO, HI, H, ...) \
	{ .name = (N), .key = (L), .arg = (A), .help = (H), \
	  .parser = OPTDEF_RANGES, .offset = offsetof(T, M), .lo = (LO), \
	  .hi = (HI), __VA_ARGS__ }
#define OPT_CALLBACK(L, N, A, T, M, F, ID, H, ...) \
	{ .name = (N), .key = (L), .arg = (A), .help = (H), \
	  .parser = OPTDEF_CALLBACK, .offset = offsetof(T, M), \
	  .callback = (F), .id = (ID), __VA_ARGS__ }
#define OPT_END { .name = NULL }

/*
 * Parse arg, the value of row o, into its destination in request (and
 * set its seen flag): 0, or -1 with "--NAME: what is wrong" in err.
 */
int optdef_apply(const struct optdef *o, void *request, const char *arg,
    struct averr *err);

/* Parse arg, the value of option opt ("--fps"), as a finite number into
 * *out; -1 with "OPT: 'ARG' is not a number" in err. */
int optdef_parse_double(const char *opt, const char *arg, double *out,
    struct averr *err);

/* Parse arg as a whole number from lo to hi into *out; -1 with
 * "OPT: 'ARG' is not a whole number from LO to HI" in err. */
int optdef_parse_long(const char *opt, const char *arg, long lo, long hi,
    long *out, struct averr *err);

#endif
