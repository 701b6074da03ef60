/* optdef.h: how a command's options are declared, once, in a table. */
#ifndef AVANIM_OPTDEF_H
#define AVANIM_OPTDEF_H

#include "error.h"

/* The first key of an option that has no short letter. */
#define OPTDEF_LONG_ONLY 256

/*
 * One option of a command. A table of them ends with an entry whose name
 * is NULL; from it the parser, the help text and the man-page check are
 * made.
 */
struct optdef {
	const char *name;	/* the long name, "output" for --output */
	int key;		/* its short letter ('o'), or a code from
				 * OPTDEF_LONG_ONLY up when it has none; the
				 * parser returns it */
	const char *arg;	/* the value's name ("FILE"); NULL: a flag */
	const char *help;	/* one line of help */
};

/* Parse arg, the value of option opt ("--fps"), as a finite number into
 * *out; -1 with "OPT: 'ARG' is not a number" in err. */
int optdef_parse_double(const char *opt, const char *arg, double *out,
    struct averr *err);

/* Parse arg as a whole number from lo to hi into *out; -1 with
 * "OPT: 'ARG' is not a whole number from LO to HI" in err. */
int optdef_parse_long(const char *opt, const char *arg, long lo, long hi,
    long *out, struct averr *err);

#endif
