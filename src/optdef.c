/* optdef.c: the values of declared options. */
#include "config.h"

#include "optdef.h"

#include <errno.h>
#include <math.h>
#include <stdlib.h>

int
optdef_parse_double(const char *opt, const char *arg, double *out,
    struct averr *err)
{
	char *end;

	errno = 0;
	*out = strtod(arg, &end);
	if (end == arg || *end != '\0' || errno == ERANGE || !isfinite(*out))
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
