/* metrics.c: how close a predicted visual track is to the true one. */
#include "config.h"

#include "metrics.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "utterance.h"
#include "vec.h"

void
metrics_init(struct metrics *m)
{
	memset(m, 0, sizeof *m);
}

void
metrics_free(struct metrics *m)
{
	free(m->by_label);
	free(m->labels);
	metrics_init(m);
}

/* One frame into the sums (a bivariate Welford update per dimension). */
static void
sums_add(struct metrics_sums *s, const double *t, const double *p)
{
	s->frames++;
	s->n += 1;
	for (int d = 0; d < VIS_DIMS; d++) {
		double dt = t[d] - s->mean_t[d];
		double dp = p[d] - s->mean_p[d];
		double e = p[d] - t[d];

		s->mean_t[d] += dt / s->n;
		s->mean_p[d] += dp / s->n;
		s->m2_t[d] += dt * (t[d] - s->mean_t[d]);
		s->m2_p[d] += dp * (p[d] - s->mean_p[d]);
		s->c_tp[d] += dt * (p[d] - s->mean_p[d]);
		s->sse[d] += e * e;
		s->ssn[d] += t[d] * t[d];
	}
}

/* The group of label, made when it is new; -1 when out of memory. */
static int
label_group(struct metrics *m, const char *label)
{
	for (int g = 0; g < m->nlabels; g++)
		if (strcmp(m->labels[g], label) == 0)
			return g;
	if (VEC_GROW(m->by_label, (size_t)m->nlabels + 1, m->cap) != 0 ||
	    VEC_GROW(m->labels, (size_t)m->nlabels + 1, m->label_cap) != 0)
		return -1;
	memset(&m->by_label[m->nlabels], 0, sizeof m->by_label[0]);
	snprintf(m->labels[m->nlabels], SEGMENT_LABEL_MAX, "%s", label);
	return m->nlabels++;
}

int
metrics_add(struct metrics *m, const struct matrix *truth,
    const struct matrix *pred, const unsigned char *speech,
    const struct segment *segs, int nsegs, struct averr *err)
{
	size_t n = truth->rows;

	if (truth->cols != VIS_DIMS || pred->cols != VIS_DIMS)
		return averr_set(err, "metrics need %d visual values a frame",
		    VIS_DIMS);
	if (pred->rows != n)
		return averr_set(err, "%zu predicted frames but %zu true "
		    "frames", pred->rows, n);
	/* Frames before the first utterance: overall only. */
	for (size_t t = 0; t < n && (nsegs == 0 ||
	    t < (size_t)segs[0].first); t++)
		if (speech == NULL || speech[t])
			sums_add(&m->all, &MATRIX_AT(truth, t, 0),
			    &MATRIX_AT(pred, t, 0));
	for (int k = 0; k < nsegs; k++) {
		char label[SEGMENT_LABEL_MAX];
		size_t begin, end;
		int g;

		utterance_label(segs, k, label);
		if ((g = label_group(m, label)) < 0)
			return averr_set(err, "out of memory");
		utterance_span(segs, nsegs, k, n, &begin, &end);
		for (size_t t = begin; t < end; t++) {
			if (speech != NULL && !speech[t])
				continue;
			sums_add(&m->all, &MATRIX_AT(truth, t, 0),
			    &MATRIX_AT(pred, t, 0));
			sums_add(&m->by_label[g], &MATRIX_AT(truth, t, 0),
			    &MATRIX_AT(pred, t, 0));
		}
	}
	return 0;
}

static void
sums_row(const struct metrics_sums *s, const char *label,
    struct metrics_row *r)
{
	double sse = 0, ssn = 0, corr = 0;

	memset(r, 0, sizeof *r);
	snprintf(r->label, sizeof r->label, "%s", label);
	r->frames = s->frames;
	for (int d = 0; d < VIS_DIMS; d++) {
		double den = sqrt(s->m2_t[d] * s->m2_p[d]);

		r->rmse[d] = s->n > 0 ? sqrt(s->sse[d] / s->n) : NAN;
		r->neutral_rmse[d] = s->n > 0 ? sqrt(s->ssn[d] / s->n) : NAN;
		r->corr[d] = den > 0 ? s->c_tp[d] / den : NAN;
		sse += s->sse[d];
		ssn += s->ssn[d];
		corr += r->corr[d];
	}
	r->rmse[METRIC_ALL] = s->n > 0 ? sqrt(sse / (VIS_DIMS * s->n)) : NAN;
	r->neutral_rmse[METRIC_ALL] = s->n > 0 ?
	    sqrt(ssn / (VIS_DIMS * s->n)) : NAN;
	r->corr[METRIC_ALL] = corr / VIS_DIMS;
}

int
metrics_finish(const struct metrics *m, struct metrics_result *out,
    struct averr *err)
{
	memset(out, 0, sizeof *out);
	sums_row(&m->all, "", &out->overall);
	if (m->nlabels == 0)
		return 0;
	out->digits = calloc((size_t)m->nlabels, sizeof *out->digits);
	if (out->digits == NULL)
		return averr_set(err, "out of memory");
	for (int g = 0; g < m->nlabels; g++)
		sums_row(&m->by_label[g], m->labels[g], &out->digits[g]);
	out->ndigits = m->nlabels;
	return 0;
}

void
metrics_result_free(struct metrics_result *r)
{
	free(r->digits);
	memset(r, 0, sizeof *r);
}
