/* model.c: trained mappings and their weights text. */
#include "config.h"

#include "model.h"

#include <errno.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "text.h"

#define WEIGHTS_MAGIC "avanim-weights"
#define WEIGHTS_VERSION 4
/* The version a model without a bounded future is written in: the same
 * text older avanims read. */
#define WEIGHTS_VERSION_OPEN 3

void
model_init(struct model *m)
{
	memset(m, 0, sizeof *m);
	m->smooth = 1;
	m->lookahead = -1;
}

/* Whether any network's future is bounded, or the model's. */
static int
bounded(const struct model *m)
{
	if (m->lookahead >= 0)
		return 1;
	for (int k = 0; k < m->nnets; k++)
		if (m->in[k].ahead >= 0)
			return 1;
	return 0;
}

int
model_future(const struct model *m)
{
	int most = 0;

	for (int k = 0; k < m->nnets; k++) {
		const struct inputs *in = &m->in[k];
		int f = inputs_future(in);

		/* raw columns, or own columns that are not the frame's
		 * alone, bring the front end's context with them */
		if (in->context == 0 || in->own_first != m->fe.own ||
		    in->own_n != m->fe.coeffs)
			f += m->fe.context;
		if (f > most)
			most = f;
	}
	return most + (m->smooth - 1) / 2;
}

void
model_free(struct model *m)
{
	for (int k = 0; k < MODEL_MAX_NETS; k++)
		mlp_free(&m->net[k]);
	model_init(m);
}

int
model_inputs(const struct model *m)
{
	return m->nnets > 0 ? m->in[0].raw : 0;
}

void
model_net_plain(struct model *m, int k)
{
	const struct mlp *n = &m->net[k];

	inputs_plain(&m->in[k], n->size[0]);
	m->use[k] = ((1u << n->size[n->nlayers]) - 1) << m->first_dim[k];
}

int
model_uses(const struct model *m, int k, int d)
{
	return (m->use[k] >> d) & 1u;
}

/* Whether count values of one kind are finite, within
 * +-MODEL_VALUE_MAX, and (for ranges) min <= max. */
static int
check_array(const double *v, const double *hi, int count, int net,
    const char *what, struct averr *err)
{
	for (int i = 0; i < count; i++) {
		if (!isfinite(v[i]) || fabs(v[i]) > MODEL_VALUE_MAX)
			return averr_set(err, "network %d: %s %d is %g: values "
			    "beyond +-%g cannot give finite outputs", net + 1,
			    what, i + 1, v[i], MODEL_VALUE_MAX);
		if (hi != NULL && (!isfinite(hi[i]) ||
		    fabs(hi[i]) > MODEL_VALUE_MAX || hi[i] < v[i]))
			return averr_set(err, "network %d: the range of %s %d "
			    "is [%g, %g]: a range must be finite, within +-%g, "
			    "and its max at least its min", net + 1, what,
			    i + 1, v[i], hi[i], MODEL_VALUE_MAX);
	}
	return 0;
}

/* The weights and scaling ranges of network k are all usable. */
static int
check_values(const struct mlp *n, int k, struct averr *err)
{
	if (check_array(n->w, NULL, (int)n->nparams, k, "weight", err) != 0 ||
	    check_array(n->in_min, n->in_max, n->size[0], k, "input",
	    err) != 0 ||
	    check_array(n->out_min, n->out_max, n->size[n->nlayers], k,
	    "output", err) != 0)
		return -1;
	return 0;
}

int
model_check(const struct model *m, struct averr *err)
{
	int covered[VIS_DIMS] = { 0 };

	if (m->nnets < 1 || m->nnets > MODEL_MAX_NETS)
		return averr_set(err, "%d networks: 1 to %d allowed",
		    m->nnets, MODEL_MAX_NETS);
	if (m->smooth < 1 || m->smooth % 2 == 0)
		return averr_set(err, "smoothing window %d: it must be odd and "
		    "at least 1", m->smooth);
	for (int k = 0; k < m->nnets; k++) {
		const struct mlp *n = &m->net[k];
		int nout = n->size[n->nlayers];

		if (inputs_check(&m->in[k], err) != 0)
			return -1;
		if (m->in[k].raw != m->in[0].raw)
			return averr_set(err, "network %d takes %d audio "
			    "dimensions, network 1 %d", k + 1, m->in[k].raw,
			    m->in[0].raw);
		if (n->size[0] != inputs_width(&m->in[k]))
			return averr_set(err, "network %d has %d inputs, its "
			    "input recipe makes %d", k + 1, n->size[0],
			    inputs_width(&m->in[k]));
		if (m->first_dim[k] < 0 || m->first_dim[k] + nout > VIS_DIMS)
			return averr_set(err, "network %d predicts dimensions "
			    "%d to %d: only 0 to 2 exist", k + 1,
			    m->first_dim[k], m->first_dim[k] + nout - 1);
		for (int d = 0; d < VIS_DIMS; d++)
			if (model_uses(m, k, d) && (d < m->first_dim[k] ||
			    d >= m->first_dim[k] + nout))
				return averr_set(err, "network %d speaks for "
				    "dimension %d, which it does not predict",
				    k + 1, d);
			else if (model_uses(m, k, d))
				covered[d]++;
	}
	for (int k = 0; k < m->nnets; k++)
		if (check_values(&m->net[k], k, err) != 0)
			return -1;
	for (int d = 0; d < VIS_DIMS; d++)
		if (covered[d] == 0)
			return averr_set(err, "no network predicts visual "
			    "dimension %d", d);
	return 0;
}

void
model_net_text(const struct model *m, int k, char *buf, size_t size)
{
	size_t len = 0;

	buf[0] = '\0';
	for (int d = 0; d < VIS_DIMS && len < size; d++)
		if (model_uses(m, k, d))
			len += (size_t)snprintf(buf + len, size - len, "%s%s",
			    len ? "," : "", vis_dim_name(d));
	if (m->in[k].center > 0 && len < size)
		snprintf(buf + len, size - len, "+cmn");
}

int
model_dim_nets(const struct model *m, int d)
{
	int n = 0;

	for (int k = 0; k < m->nnets; k++)
		n += model_uses(m, k, d);
	return n;
}

/* --- writing --------------------------------------------------------- */

static void
put_values(FILE *fp, const char *word, const double *v, int n)
{
	fputs(word, fp);
	for (int i = 0; i < n; i++)
		fprintf(fp, " %.17g", v[i]);
	fputc('\n', fp);
}

int
model_format(const struct model *m, char **text, struct averr *err)
{
	FILE *fp;
	size_t len;
	struct frontend fe = m->fe;
	char fet[FRONTEND_TEXT_MAX];

	*text = NULL;
	if (model_check(m, err) != 0)
		return -1;
	if (fe.dims == 0)
		frontend_external(&fe, model_inputs(m));
	fp = open_memstream(text, &len);
	if (fp == NULL)
		return averr_set(err, "out of memory for the weights text");
	fprintf(fp, "%s %d\n", WEIGHTS_MAGIC, bounded(m) ? WEIGHTS_VERSION :
	    WEIGHTS_VERSION_OPEN);
	fprintf(fp, "frontend %s\n", frontend_text(&fe, fet));
	fprintf(fp, "nets %d\nsmooth %d\n", m->nnets, m->smooth);
	if (bounded(m))
		fprintf(fp, "lookahead %d\n", m->lookahead);
	for (int k = 0; k < m->nnets; k++) {
		const struct mlp *n = &m->net[k];
		int nout = n->size[n->nlayers];

		const struct inputs *in = &m->in[k];

		fprintf(fp, "net %d\noutputs %d %d\n", k + 1,
		    m->first_dim[k], nout);
		fprintf(fp, "inputs %d %d %d %d %d %d %d", in->raw,
		    in->own_first, in->own_n, in->context, in->step,
		    in->deltas, in->center);
		if (bounded(m))
			fprintf(fp, " %d", in->ahead);
		fputs("\nuses", fp);
		for (int d = 0; d < VIS_DIMS; d++)
			if (model_uses(m, k, d))
				fprintf(fp, " %d", d);
		fputs("\nlayers", fp);
		for (int l = 0; l <= n->nlayers; l++)
			fprintf(fp, " %d", n->size[l]);
		fputc('\n', fp);
		put_values(fp, "in_min", n->in_min, n->size[0]);
		put_values(fp, "in_max", n->in_max, n->size[0]);
		put_values(fp, "out_min", n->out_min, nout);
		put_values(fp, "out_max", n->out_max, nout);
		for (int l = 1; l <= n->nlayers; l++) {
			int nu = n->size[l], ni = n->size[l - 1];
			const double *w = n->w + mlp_layer_offset(n, l);

			fprintf(fp, "layer %d\n", l);
			/* one line a unit: its weights, then its bias */
			for (int j = 0; j < nu; j++) {
				for (int i = 0; i < ni; i++)
					fprintf(fp, "%.17g ",
					    w[(size_t)j * (size_t)ni +
					    (size_t)i]);
				fprintf(fp, "%.17g\n",
				    w[(size_t)nu * (size_t)ni + (size_t)j]);
			}
		}
	}
	fputs("end\n", fp);
	if (fclose(fp) != 0 || *text == NULL) {
		free(*text);
		*text = NULL;
		return averr_set(err, "out of memory for the weights text");
	}
	return 0;
}

/* --- reading --------------------------------------------------------- */

struct reader {
	const char *name;
	char *buf;		/* a NUL-terminated copy of the text */
	char *next;		/* the start of the next line */
	char *line;		/* the current line, NUL-terminated */
	int lineno;
	char *pos;		/* where the next token starts */
	struct averr *err;
};

static int
rd_fail(struct reader *r, const char *what)
{
	return averr_set(r->err, "%s: line %d: %s", r->name, r->lineno, what);
}

/* Advance to the next line; fails at the end of the text. */
static int
rd_line(struct reader *r, const char *expect)
{
	char *nl;

	if (r->next == NULL || *r->next == '\0') {
		r->lineno++;
		return averr_set(r->err, "%s: line %d: the text ends where %s "
		    "was expected", r->name, r->lineno, expect);
	}
	r->line = r->next;
	nl = strchr(r->line, '\n');
	if (nl != NULL) {
		*nl = '\0';
		if (nl > r->line && nl[-1] == '\r')
			nl[-1] = '\0';
		r->next = nl + 1;
	} else {
		r->next = NULL;
	}
	r->lineno++;
	r->pos = r->line;
	return 0;
}

/* The next space-separated token of the line, or NULL at its end. */
static char *
rd_token(struct reader *r)
{
	char *s = r->pos, *e;

	while (*s == ' ' || *s == '\t')
		s++;
	if (*s == '\0') {
		r->pos = s;
		return NULL;
	}
	e = s;
	while (*e != '\0' && *e != ' ' && *e != '\t')
		e++;
	if (*e != '\0')
		*e++ = '\0';
	r->pos = e;
	return s;
}

static int
rd_end_of_line(struct reader *r)
{
	char msg[96];
	char *t = rd_token(r);

	if (t == NULL)
		return 0;
	snprintf(msg, sizeof msg, "unexpected '%.40s' after the values", t);
	return rd_fail(r, msg);
}

/* Parse the token t (NULL when missing) as an int in [lo, hi]. */
static int
rd_int_token(struct reader *r, const char *t, const char *what, long lo,
    long hi, int *out)
{
	char msg[160], *end;
	long v;

	if (t == NULL) {
		snprintf(msg, sizeof msg, "%s is missing", what);
		return rd_fail(r, msg);
	}
	errno = 0;
	v = strtol(t, &end, 10);
	if (*end != '\0' || errno != 0 || v < lo || v > hi) {
		snprintf(msg, sizeof msg, "%s '%.40s' is not a whole number "
		    "from %ld to %ld", what, t, lo, hi);
		return rd_fail(r, msg);
	}
	*out = (int)v;
	return 0;
}

static int
rd_int(struct reader *r, const char *what, long lo, long hi, int *out)
{
	return rd_int_token(r, rd_token(r), what, lo, hi, out);
}

static int
rd_double(struct reader *r, const char *what, int idx, double *out)
{
	char msg[160], *end, *t = rd_token(r);

	if (t == NULL) {
		snprintf(msg, sizeof msg, "%s: value %d is missing", what,
		    idx + 1);
		return rd_fail(r, msg);
	}
	errno = 0;
	*out = strtod(t, &end);
	if (*end != '\0' || end == t || !isfinite(*out)) {
		snprintf(msg, sizeof msg, "%s: value %d '%.40s' is not a "
		    "finite number", what, idx + 1, t);
		return rd_fail(r, msg);
	}
	return 0;
}

/* A line "WORD" followed by nothing, or by one or more ints. */
static int
rd_word(struct reader *r, const char *word)
{
	char msg[160], *t;

	if (rd_line(r, word) != 0)
		return -1;
	t = rd_token(r);
	if (t == NULL || strcmp(t, word) != 0) {
		snprintf(msg, sizeof msg, "expected '%s', found '%.40s'", word,
		    t != NULL ? t : "");
		return rd_fail(r, msg);
	}
	return 0;
}

static int
rd_values(struct reader *r, const char *word, double *v, int n)
{
	if (rd_word(r, word) != 0)
		return -1;
	for (int i = 0; i < n; i++)
		if (rd_double(r, word, i, &v[i]) != 0)
			return -1;
	return rd_end_of_line(r);
}

static int
rd_range(struct reader *r, const char *what, const double *lo,
    const double *hi, int n)
{
	char msg[160];

	for (int i = 0; i < n; i++)
		if (lo[i] > hi[i]) {
			snprintf(msg, sizeof msg, "%s %d: minimum above "
			    "maximum", what, i + 1);
			return rd_fail(r, msg);
		}
	return 0;
}

/* The "inputs RAW OWN_FIRST OWN_N CONTEXT STEP DELTAS CENTER AHEAD"
 * (version 4; version 3 has no AHEAD, version 2 no CENTER) and "uses D..." lines of network k. */
static int
rd_inputs(struct reader *r, struct model *m, int k, int version)
{
	struct inputs *in = &m->in[k];
	int d, last = -1;
	char *t;

	in->ahead = -1;

	if (rd_word(r, "inputs") != 0 ||
	    rd_int(r, "the audio dimensions", 1, MLP_MAX_UNITS,
	    &in->raw) != 0 ||
	    rd_int(r, "the first own coefficient", 0, MLP_MAX_UNITS,
	    &in->own_first) != 0 ||
	    rd_int(r, "the own coefficients", 1, MLP_MAX_UNITS,
	    &in->own_n) != 0 ||
	    rd_int(r, "the context", 0, INPUTS_MAX_CONTEXT,
	    &in->context) != 0 ||
	    rd_int(r, "the context step", 1, INPUTS_MAX_CONTEXT,
	    &in->step) != 0 ||
	    rd_int(r, "deltas", 0, 1, &in->deltas) != 0 ||
	    (version >= 3 && rd_int(r, "the utterances centred as one", 0,
	    INPUTS_MAX_CENTER, &in->center) != 0) ||
	    (version >= 4 && rd_int(r, "the frames ahead", -1,
	    INPUTS_MAX_CONTEXT, &in->ahead) != 0) ||
	    rd_end_of_line(r) != 0)
		return -1;
	if (inputs_check(in, r->err) != 0) {
		char where[64];

		snprintf(where, sizeof where, "line %d", r->lineno);
		averr_prefix(r->err, where);
		return averr_prefix(r->err, r->name);
	}
	if (rd_word(r, "uses") != 0)
		return -1;
	m->use[k] = 0;
	while ((t = rd_token(r)) != NULL) {
		if (rd_int_token(r, t, "a dimension", 0, VIS_DIMS - 1,
		    &d) != 0)
			return -1;
		if (d <= last)
			return rd_fail(r, "dimensions must be in order, each "
			    "once");
		m->use[k] |= 1u << d;
		last = d;
	}
	if (m->use[k] == 0)
		return rd_fail(r, "a network that speaks for no dimension");
	return 0;
}

static int
rd_net(struct reader *r, struct model *m, int k, int version)
{
	struct mlp *n = &m->net[k];
	int num, first, nout, sizes[MLP_MAX_LAYERS + 1], ns = 0;
	char msg[160], *t;

	if (rd_word(r, "net") != 0 || rd_int(r, "the network number", 1,
	    MODEL_MAX_NETS, &num) != 0 || rd_end_of_line(r) != 0)
		return -1;
	if (num != k + 1) {
		snprintf(msg, sizeof msg, "network %d where %d was expected",
		    num, k + 1);
		return rd_fail(r, msg);
	}
	if (rd_word(r, "outputs") != 0 || rd_int(r, "the first dimension", 0,
	    VIS_DIMS - 1, &first) != 0 || rd_int(r, "the output count", 1,
	    VIS_DIMS, &nout) != 0 || rd_end_of_line(r) != 0)
		return -1;
	if (version >= 2 && rd_inputs(r, m, k, version) != 0)
		return -1;
	if (rd_word(r, "layers") != 0)
		return -1;
	while ((t = rd_token(r)) != NULL) {
		if (ns == MLP_MAX_LAYERS + 1)
			return rd_fail(r, "too many layers");
		if (rd_int_token(r, t, "a layer size", 1, MLP_MAX_UNITS,
		    &sizes[ns]) != 0)
			return -1;
		ns++;
	}
	if (ns < 2)
		return rd_fail(r, "layers needs the inputs and the outputs");
	if (sizes[ns - 1] != nout) {
		snprintf(msg, sizeof msg, "%d outputs in layers, %d in "
		    "outputs", sizes[ns - 1], nout);
		return rd_fail(r, msg);
	}
	if (mlp_init(n, sizes[0], sizes + 1, ns - 2, nout, r->err) != 0)
		return averr_prefix(r->err, r->name);
	m->first_dim[k] = first;
	if (version < 2)
		model_net_plain(m, k);
	if (rd_values(r, "in_min", n->in_min, sizes[0]) != 0 ||
	    rd_values(r, "in_max", n->in_max, sizes[0]) != 0 ||
	    rd_range(r, "input", n->in_min, n->in_max, sizes[0]) != 0 ||
	    rd_values(r, "out_min", n->out_min, nout) != 0 ||
	    rd_values(r, "out_max", n->out_max, nout) != 0 ||
	    rd_range(r, "output", n->out_min, n->out_max, nout) != 0)
		return -1;
	for (int l = 1; l <= n->nlayers; l++) {
		int nu = n->size[l], ni = n->size[l - 1], num_l;
		double *w = n->w + mlp_layer_offset(n, l);

		if (rd_word(r, "layer") != 0 || rd_int(r, "the layer number",
		    1, n->nlayers, &num_l) != 0 || rd_end_of_line(r) != 0)
			return -1;
		if (num_l != l) {
			snprintf(msg, sizeof msg, "layer %d where %d was "
			    "expected", num_l, l);
			return rd_fail(r, msg);
		}
		for (int j = 0; j < nu; j++) {
			snprintf(msg, sizeof msg, "unit %d of layer %d", j + 1,
			    l);
			if (rd_line(r, msg) != 0)
				return -1;
			for (int i = 0; i < ni; i++)
				if (rd_double(r, msg, i,
				    &w[(size_t)j * (size_t)ni + (size_t)i]) != 0)
					return -1;
			if (rd_double(r, msg, ni, &w[(size_t)nu * (size_t)ni +
			    (size_t)j]) != 0 || rd_end_of_line(r) != 0)
				return -1;
		}
	}
	return 0;
}

/* The line "frontend TEXT" (see frontend_text). */
static int
rd_frontend(struct reader *r, struct model *m)
{
	struct averr e;

	if (rd_word(r, "frontend") != 0)
		return -1;
	while (*r->pos == ' ')
		r->pos++;
	if (frontend_parse(r->pos, "weights", &m->fe, &e) != 0)
		return rd_fail(r, e.msg);
	return 0;
}

static int
parse_all(struct reader *r, struct model *m)
{
	int version;

	if (rd_word(r, WEIGHTS_MAGIC) != 0)
		return averr_set(r->err, "%s: not an avanim weights file (it "
		    "must begin with '%s N', a version N from 1 to %d)",
		    r->name, WEIGHTS_MAGIC, WEIGHTS_VERSION);
	if (rd_int(r, "the version", 1, 1000, &version) != 0 ||
	    rd_end_of_line(r) != 0)
		return -1;
	if (version > WEIGHTS_VERSION)
		return rd_fail(r, "a weights file of a newer version: upgrade "
		    "avanim");
	if (version >= 2 && rd_frontend(r, m) != 0)
		return -1;
	if (rd_word(r, "nets") != 0 || rd_int(r, "the network count", 1,
	    MODEL_MAX_NETS, &m->nnets) != 0 || rd_end_of_line(r) != 0)
		return -1;
	if (rd_word(r, "smooth") != 0 || rd_int(r, "the smoothing window", 1,
	    1001, &m->smooth) != 0 || rd_end_of_line(r) != 0)
		return -1;
	if (version >= 4 && (rd_word(r, "lookahead") != 0 || rd_int(r,
	    "the lookahead", -1, 1000, &m->lookahead) != 0 ||
	    rd_end_of_line(r) != 0))
		return -1;
	for (int k = 0; k < m->nnets; k++)
		if (rd_net(r, m, k, version) != 0)
			return -1;
	if (rd_word(r, "end") != 0 || rd_end_of_line(r) != 0)
		return -1;
	while (r->next != NULL && *r->next != '\0') {
		if (rd_line(r, "nothing") != 0)
			return -1;
		if (rd_token(r) != NULL)
			return rd_fail(r, "text after 'end'");
	}
	if (model_check(m, r->err) != 0)
		return averr_prefix(r->err, r->name);
	if (m->fe.dims == 0)
		frontend_external(&m->fe, model_inputs(m));
	if (m->fe.dims != model_inputs(m))
		return averr_set(r->err, "%s: the front end makes %d values a "
		    "frame, the networks take %d", r->name, m->fe.dims,
		    model_inputs(m));
	return 0;
}

int
model_parse(const char *text, size_t size, const char *name, struct model *m,
    struct averr *err)
{
	struct reader r = { .name = name, .err = err };
	int rc;

	model_init(m);
	if (size > MODEL_MAX_TEXT)
		return averr_set(err, "%s: %zu bytes: weights files are at "
		    "most %zu", name, size, MODEL_MAX_TEXT);
	if (memchr(text, '\0', size) != NULL)
		return averr_set(err, "%s: a NUL byte: not a text file", name);
	r.buf = malloc(size + 1);
	if (r.buf == NULL)
		return averr_set(err, "%s: out of memory", name);
	memcpy(r.buf, text, size);
	r.buf[size] = '\0';
	r.next = r.buf;
	/* an editor's UTF-8 byte order mark is no part of the first line */
	r.next += text_bom_len(r.buf, size);
	rc = parse_all(&r, m);
	free(r.buf);
	if (rc != 0)
		model_free(m);
	return rc;
}
