/* optdef.c: the values of declared options. */
#include "config.h"

#include "optdef.h"

#include <errno.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

int
optdef_parse_double(const char *opt, const char *arg, double *out,
    struct averr *err)
{
	char *end;

	errno = 0;
	*out = strtod(arg, &end);
	/* decimal only: strtod also reads hexadecimal ("0x10" as 16) */
	if (end == arg || *end != '\0' || errno == ERANGE ||
	    !isfinite(*out) || strpbrk(arg, "xX") != NULL)
		return averr_set(err, "%s: '%s' is not a number", opt, arg);
	return 0;
}

int
optdef_parse_long(const char *opt, const char *arg, long lo, long hi,
    long *out, struct averr *err)
{
	char *end;

	errno = 0;
	*out = strtol(arg, &end, 10);
	if (end == arg || *end != '\0' || errno == ERANGE || *out < lo ||
	    *out > hi)
		return averr_set(err, "%s: '%s' is not a whole number from %ld "
		    "to %ld", opt, arg, lo, hi);
	return 0;
}

/* "1-3,7" into r: numbers from lo to hi, each range's ends in order. */
static int
parse_ranges(const struct optdef *o, const char *arg,
    struct optdef_ranges *r, struct averr *err)
{
	const char *p = arg;

	r->n = 0;
	while (*p != '\0') {
		char *end;
		long a, b;

		errno = 0;
		a = strtol(p, &end, 10);
		if (end == p || errno == ERANGE)
			break;
		b = a;
		p = end;
		if (*p == '-') {
			const char *q = p + 1;

			b = strtol(q, &end, 10);
			if (end == q || errno == ERANGE)
				break;
			p = end;
		}
		if (a < o->lo || b > o->hi || b < a || r->n == OPTDEF_RANGES_MAX)
			break;
		r->from[r->n] = (int)a;
		r->to[r->n++] = (int)b;
		if (*p == '\0')
			return 0;
		if (*p++ != ',')
			break;
	}
	r->n = 0;
	return averr_set(err, "--%s: '%s' is not a list of numbers or ranges "
	    "A-B from %ld to %ld, split by commas (at most %d)", o->name, arg,
	    o->lo, o->hi, OPTDEF_RANGES_MAX);
}

/* The index of arg in o->words; -1 with "--NAME is A, B or C". */
static int
parse_word(const struct optdef *o, const char *arg, int *out,
    struct averr *err)
{
	char list[256] = "";
	size_t len = 0;
	int n = 0;

	for (int k = 0; o->words[k] != NULL; k++, n++)
		if (strcmp(o->words[k], arg) == 0) {
			*out = k;
			return 0;
		}
	for (int k = 0; k < n && len < sizeof list; k++)
		len += (size_t)snprintf(list + len, sizeof list - len, "%s%s",
		    k == 0 ? "" : k + 1 == n ? " or " : ", ", o->words[k]);
	return averr_set(err, "--%s is %s", o->name, list);
}

int
optdef_apply(const struct optdef *o, void *request, const char *arg,
    struct averr *err)
{
	char *dest = (char *)request + o->offset;
	char opt[80];
	double d;
	long v;

	snprintf(opt, sizeof opt, "--%s", o->name);
	switch (o->parser) {
	default:
		return averr_set(err, "%s has no parser", opt);
	case OPTDEF_FLAG:
		*(int *)dest = 1;
		break;
	case OPTDEF_STRING:
		*(const char **)dest = arg;
		break;
	case OPTDEF_NAME:
		if (arg[0] == '\0' || strlen(arg) > 200 ||
		    strpbrk(arg, " \t\n:") != NULL)
			return averr_set(err, "%s must be 1 to 200 characters "
			    "without spaces or ':'", opt);
		*(const char **)dest = arg;
		break;
	case OPTDEF_INT:
		if (optdef_parse_long(opt, arg, o->lo, o->hi, &v, err) != 0)
			return -1;
		*(int *)dest = (int)v;
		break;
	case OPTDEF_NUMBER:
		if (optdef_parse_double(opt, arg, &d, err) != 0)
			return -1;
		if (d > (double)o->hi || d < (double)o->lo ||
		    (d == (double)o->lo && !(o->flags & OPTDEF_FROM_LO)))
			return averr_set(err, o->flags & OPTDEF_FROM_LO ?
			    "%s must be from %ld to %ld" :
			    "%s must be above %ld and at most %ld", opt, o->lo,
			    o->hi);
		*(double *)dest = d;
		break;
	case OPTDEF_WORDS:
		if (parse_word(o, arg, (int *)dest, err) != 0)
			return -1;
		break;
	case OPTDEF_RANGES:
		if (parse_ranges(o, arg, (struct optdef_ranges *)dest,
		    err) != 0)
			return -1;
		break;
	case OPTDEF_CALLBACK:
		if (o->callback(dest, o, arg, err) != 0)
			return -1;
		break;
	}
	if (o->seen != 0)
		*(int *)((char *)request + o->seen - 1) = 1;
	return 0;
}
