/* frontend.c: the settings of a set's audio features and their text. */
#include "config.h"

#include "frontend.h"

#include <errno.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

void
frontend_external(struct frontend *fe, int dims)
{
	memset(fe, 0, sizeof *fe);
	fe->kind = FRONTEND_EXTERNAL;
	fe->dims = dims;
	if (dims == 60) {
		fe->coeffs = 12;
		fe->context = 2;
	} else {
		fe->coeffs = dims;
		fe->context = 0;
	}
	fe->own = fe->coeffs * fe->context;
}

void
frontend_avanim(struct frontend *fe, double fps, double window, int coeffs,
    int context, enum frontend_cmn cmn)
{
	memset(fe, 0, sizeof *fe);
	fe->kind = FRONTEND_AVANIM;
	fe->version = FRONTEND_VERSION;
	fe->rate = FRONTEND_RATE;
	fe->hop = 1 / fps;
	fe->window = window > 0 ? window : 2 / fps;
	fe->coeffs = coeffs;
	fe->context = context;
	fe->dims = coeffs * (2 * context + 1);
	fe->own = coeffs * context;
	fe->cmn = cmn;
	fe->floor_dbfs = FRONTEND_FLOOR_DBFS;
}

const char *
frontend_cmn_name(enum frontend_cmn cmn)
{
	if (cmn == FRONTEND_CMN_CAUSAL)
		return "causal";
	return cmn == FRONTEND_CMN_RECORDING ? "recording" : "none";
}

int
frontend_cmn_parse(const char *word)
{
	if (strcmp(word, "none") == 0)
		return FRONTEND_CMN_NONE;
	if (strcmp(word, "recording") == 0)
		return FRONTEND_CMN_RECORDING;
	if (strcmp(word, "causal") == 0)
		return FRONTEND_CMN_CAUSAL;
	return -1;
}

const char *
frontend_text(const struct frontend *fe, char *out)
{
	if (fe->kind == FRONTEND_EXTERNAL)
		snprintf(out, FRONTEND_TEXT_MAX, "external dims=%d coeffs=%d "
		    "context=%d own=%d", fe->dims, fe->coeffs, fe->context,
		    fe->own);
	else if (fe->cmn == FRONTEND_CMN_CAUSAL)
		snprintf(out, FRONTEND_TEXT_MAX, "avanim %d rate=%.6g "
		    "window=%.6g hop=%.6g coeffs=%d context=%d dims=%d own=%d "
		    "cmn=%s floor=%.6g tau=%.6g", fe->version, fe->rate,
		    fe->window, fe->hop, fe->coeffs, fe->context, fe->dims,
		    fe->own, frontend_cmn_name(fe->cmn), fe->floor_dbfs,
		    fe->cmn_tau);
	else
		snprintf(out, FRONTEND_TEXT_MAX, "avanim %d rate=%.6g "
		    "window=%.6g hop=%.6g coeffs=%d context=%d dims=%d own=%d "
		    "cmn=%s floor=%.6g", fe->version, fe->rate, fe->window,
		    fe->hop, fe->coeffs, fe->context, fe->dims, fe->own,
		    frontend_cmn_name(fe->cmn), fe->floor_dbfs);
	return out;
}

/* The fields of the text form, in order, and where each goes. */
enum field_type { F_INT, F_DOUBLE, F_CMN };
struct field {
	const char *key;
	enum field_type type;
	size_t offset;
};

static const struct field avanim_fields[] = {
	{ "rate", F_DOUBLE, offsetof(struct frontend, rate) },
	{ "window", F_DOUBLE, offsetof(struct frontend, window) },
	{ "hop", F_DOUBLE, offsetof(struct frontend, hop) },
	{ "coeffs", F_INT, offsetof(struct frontend, coeffs) },
	{ "context", F_INT, offsetof(struct frontend, context) },
	{ "dims", F_INT, offsetof(struct frontend, dims) },
	{ "own", F_INT, offsetof(struct frontend, own) },
	{ "cmn", F_CMN, offsetof(struct frontend, cmn) },
	{ "floor", F_DOUBLE, offsetof(struct frontend, floor_dbfs) },
};

/* The field that follows the others when cmn is causal. */
static const struct field tau_field =
	{ "tau", F_DOUBLE, offsetof(struct frontend, cmn_tau) };

static const struct field external_fields[] = {
	{ "dims", F_INT, offsetof(struct frontend, dims) },
	{ "coeffs", F_INT, offsetof(struct frontend, coeffs) },
	{ "context", F_INT, offsetof(struct frontend, context) },
	{ "own", F_INT, offsetof(struct frontend, own) },
};

/* Read "KEY=VALUE" at *p into fe as f says; advances *p. */
static int
parse_field(const char **p, const struct field *f, const char *name,
    struct frontend *fe, struct averr *err)
{
	size_t klen = strlen(f->key);
	const char *s = *p;
	char *end;
	char *at = (char *)fe + f->offset;

	while (*s == ' ')
		s++;
	if (strncmp(s, f->key, klen) != 0 || s[klen] != '=')
		return averr_set(err, "%s: front end: '%s=' expected at '%.20s'",
		    name, f->key, s);
	s += klen + 1;
	errno = 0;
	if (f->type == F_INT) {
		long v = strtol(s, &end, 10);

		if (end == s || errno != 0 || v < 0 || v > 1000000)
			return averr_set(err, "%s: front end: %s is not a "
			    "whole number", name, f->key);
		*(int *)(void *)at = (int)v;
	} else if (f->type == F_DOUBLE) {
		double v = strtod(s, &end);

		if (end == s || !isfinite(v))
			return averr_set(err, "%s: front end: %s is not a "
			    "number", name, f->key);
		*(double *)(void *)at = v;
	} else {
		char word[16];
		size_t n = strcspn(s, " ");
		int c;

		snprintf(word, sizeof word, "%.*s", (int)(n < 15 ? n : 15), s);
		c = frontend_cmn_parse(word);
		if (c < 0)
			return averr_set(err, "%s: front end: cmn '%s' is "
			    "none or recording", name, word);
		*(enum frontend_cmn *)(void *)at = (enum frontend_cmn)c;
		end = (char *)s + n;
	}
	if (*end != ' ' && *end != '\0')
		return averr_set(err, "%s: front end: %s is followed by '%.10s'",
		    name, f->key, end);
	*p = end;
	return 0;
}

/* The fields agree with one another. */
static int
check_parsed(const struct frontend *fe, const char *name, struct averr *err)
{
	if (fe->coeffs < 1 || fe->dims != fe->coeffs * (2 * fe->context + 1) ||
	    fe->own != fe->coeffs * fe->context)
		return averr_set(err, "%s: front end: %d coefficients with "
		    "context %d do not make %d values with the frame's own at "
		    "%d", name, fe->coeffs, fe->context, fe->dims, fe->own);
	if (fe->kind == FRONTEND_AVANIM && !(fe->rate > 0 && fe->hop > 0 &&
	    fe->window > 0))
		return averr_set(err, "%s: front end: rate, window and hop "
		    "must be above 0", name);
	if (fe->cmn == FRONTEND_CMN_CAUSAL && !(fe->cmn_tau > 0))
		return averr_set(err, "%s: front end: tau must be above 0",
		    name);
	return 0;
}

int
frontend_parse(const char *text, const char *name, struct frontend *fe,
    struct averr *err)
{
	const struct field *fields;
	size_t n;
	const char *p = text;
	char *end;

	memset(fe, 0, sizeof *fe);
	if (strncmp(p, "external", 8) == 0 && (p[8] == ' ' || p[8] == '\0')) {
		fe->kind = FRONTEND_EXTERNAL;
		fields = external_fields;
		n = sizeof external_fields / sizeof external_fields[0];
		p += 8;
	} else if (strncmp(p, "avanim ", 7) == 0) {
		long v;

		fe->kind = FRONTEND_AVANIM;
		fields = avanim_fields;
		n = sizeof avanim_fields / sizeof avanim_fields[0];
		p += 7;
		v = strtol(p, &end, 10);
		if (end == p || v < 1)
			return averr_set(err, "%s: front end: no version after "
			    "'avanim'", name);
		if (v > FRONTEND_VERSION)
			return averr_set(err, "%s: front end version %ld is "
			    "newer than this avanim's %d: upgrade avanim", name,
			    v, FRONTEND_VERSION);
		fe->version = (int)v;
		p = end;
	} else {
		return averr_set(err, "%s: front end '%.40s': expected 'avanim "
		    "N ...' or 'external ...'", name, text);
	}
	for (size_t k = 0; k < n; k++)
		if (parse_field(&p, &fields[k], name, fe, err) != 0)
			return -1;
	if (fe->kind == FRONTEND_AVANIM && fe->cmn == FRONTEND_CMN_CAUSAL &&
	    parse_field(&p, &tau_field, name, fe, err) != 0)
		return -1;
	while (*p == ' ')
		p++;
	if (*p != '\0')
		return averr_set(err, "%s: front end: unexpected '%.20s'", name,
		    p);
	return check_parsed(fe, name, err);
}

/* Equal to the 6 significant digits of the text form. */
static int
close_enough(double a, double b)
{
	return fabs(a - b) <= 1e-5 * fmax(fabs(a), fabs(b));
}

int
frontend_same(const struct frontend *a, const struct frontend *b)
{
	if (a->kind != b->kind || a->dims != b->dims)
		return 0;
	if (a->kind == FRONTEND_EXTERNAL)
		return 1;
	return a->version == b->version && close_enough(a->rate, b->rate) &&
	    close_enough(a->window, b->window) &&
	    close_enough(a->hop, b->hop) && a->coeffs == b->coeffs &&
	    a->context == b->context && a->cmn == b->cmn &&
	    (a->cmn == FRONTEND_CMN_NONE ||
	    close_enough(a->floor_dbfs, b->floor_dbfs)) &&
	    (a->cmn != FRONTEND_CMN_CAUSAL ||
	    close_enough(a->cmn_tau, b->cmn_tau));
}
