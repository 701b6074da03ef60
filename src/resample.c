/* resample.c: images scaled to another size, area or bilinear. */
#include "config.h"

#include "resample.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

/* The weights' fixed point: they sum to 1 << RS_BITS. */
#define RS_BITS 14
#define RS_ONE (1 << RS_BITS)

static void
axis_free(struct resample_axis *a)
{
	free(a->first);
	free(a->count);
	free(a->offset);
	free(a->weight);
	memset(a, 0, sizeof *a);
}

/* Quantise the k weights w (summing to 1) to fixed point summing to
 * exactly RS_ONE: the rounding's remainder goes to the largest. */
static void
quantise(const double *w, int k, int16_t *out)
{
	int sum = 0, big = 0;

	for (int j = 0; j < k; j++) {
		out[j] = (int16_t)lround(w[j] * RS_ONE);
		sum += out[j];
		if (w[j] > w[big])
			big = j;
	}
	out[big] = (int16_t)(out[big] + RS_ONE - sum);
}

/* The taps of output pixel i, s source pixels to d output pixels:
 * their first index in *first, weights in w, their count returned. */
static int
taps(int i, int s, int d, int *first, double *w)
{
	if (d == s) {
		*first = i;
		w[0] = 1;
		return 1;
	}
	if (d > s) {
		/* Bilinear between the source pixel centres. */
		double c = (i + 0.5) * s / d - 0.5;
		int j;

		c = c < 0 ? 0 : c > s - 1 ? s - 1 : c;
		j = (int)floor(c);
		*first = j;
		if (j + 1 >= s || c == j) {
			w[0] = 1;
			return 1;
		}
		w[0] = 1 - (c - j);
		w[1] = c - j;
		return 2;
	} else {
		/* Area: the part of each source pixel that [a, b) covers. */
		double f = (double)s / d, a = i * f, b = (i + 1) * f;
		int j0 = (int)floor(a), j1 = (int)ceil(b), k = 0;

		if (j1 > s)
			j1 = s;
		*first = j0;
		for (int j = j0; j < j1; j++) {
			double lo = j > a ? j : a, hi = j + 1 < b ? j + 1 : b;

			w[k++] = (hi - lo) / f;
		}
		return k;
	}
}

static int
axis_init(struct resample_axis *a, int s, int d, struct averr *err)
{
	int maxtaps = d >= s ? 2 : (s + d - 1) / d + 2, total = 0;
	double *w = malloc((size_t)maxtaps * sizeof *w);

	memset(a, 0, sizeof *a);
	a->n = d;
	a->first = malloc((size_t)d * sizeof *a->first);
	a->count = malloc((size_t)d * sizeof *a->count);
	a->offset = malloc((size_t)d * sizeof *a->offset);
	a->weight = malloc((size_t)d * (size_t)maxtaps * sizeof *a->weight);
	if (w == NULL || a->first == NULL || a->count == NULL ||
	    a->offset == NULL || a->weight == NULL) {
		free(w);
		axis_free(a);
		return averr_set(err, "out of memory for resampling");
	}
	for (int i = 0; i < d; i++) {
		int k = taps(i, s, d, &a->first[i], w);

		a->count[i] = k;
		a->offset[i] = total;
		quantise(w, k, a->weight + total);
		total += k;
	}
	free(w);
	return 0;
}

int
resample_init(struct resampler *r, int sw, int sh, int dw, int dh,
    int channels, struct averr *err)
{
	memset(r, 0, sizeof *r);
	if (sw < 1 || sh < 1 || dw < 1 || dh < 1 || sw > IMAGE_MAX_SIDE ||
	    sh > IMAGE_MAX_SIDE || dw > IMAGE_MAX_SIDE ||
	    dh > IMAGE_MAX_SIDE || (size_t)dw * (size_t)dh > IMAGE_MAX_PIXELS)
		return averr_set(err, "cannot scale %d x %d to %d x %d (each "
		    "side 1 to %d pixels, %zu pixels in all)", sw, sh, dw, dh,
		    IMAGE_MAX_SIDE, IMAGE_MAX_PIXELS);
	r->sw = sw;
	r->sh = sh;
	r->dw = dw;
	r->dh = dh;
	r->channels = channels;
	if (axis_init(&r->x, sw, dw, err) != 0)
		return -1;
	if (axis_init(&r->y, sh, dh, err) != 0) {
		axis_free(&r->x);
		return -1;
	}
	r->tmp = malloc((size_t)dw * (size_t)sh * (size_t)channels *
	    sizeof *r->tmp);
	if (r->tmp == NULL) {
		resample_free(r);
		return averr_set(err, "out of memory for resampling");
	}
	return 0;
}

/* Along rows: src into tmp, the values times 128. */
static void
pass_rows(const struct resampler *r, const uint8_t *src)
{
	int c = r->channels;

	for (int y = 0; y < r->sh; y++) {
		const uint8_t *row = src + (size_t)y * r->sw * c;
		uint16_t *out = r->tmp + (size_t)y * r->dw * c;

		for (int x = 0; x < r->dw; x++) {
			const int16_t *w = r->x.weight + r->x.offset[x];
			const uint8_t *p = row + (size_t)r->x.first[x] * c;

			for (int k = 0; k < c; k++) {
				int32_t acc = 0;

				for (int j = 0; j < r->x.count[x]; j++)
					acc += w[j] * p[j * c + k];
				out[x * c + k] = (uint16_t)((acc + 64) >> 7);
			}
		}
	}
}

/* Along columns: tmp into dst. */
static void
pass_cols(const struct resampler *r, uint8_t *dst)
{
	size_t stride = (size_t)r->dw * r->channels;

	for (int y = 0; y < r->dh; y++) {
		const int16_t *w = r->y.weight + r->y.offset[y];
		const uint16_t *col = r->tmp + (size_t)r->y.first[y] * stride;
		uint8_t *out = dst + (size_t)y * stride;

		for (size_t i = 0; i < stride; i++) {
			int32_t acc = 0;

			for (int j = 0; j < r->y.count[y]; j++)
				acc += w[j] * col[(size_t)j * stride + i];
			acc = (acc + (1 << 20)) >> 21;
			out[i] = (uint8_t)(acc > 255 ? 255 : acc);
		}
	}
}

void
resample_run(struct resampler *r, const struct image *src,
    struct image *dst)
{
	if (r->sw == r->dw && r->sh == r->dh) {
		memcpy(dst->px, src->px, (size_t)r->dw * r->dh * r->channels);
		return;
	}
	pass_rows(r, src->px);
	pass_cols(r, dst->px);
}

void
resample_free(struct resampler *r)
{
	axis_free(&r->x);
	axis_free(&r->y);
	free(r->tmp);
	r->tmp = NULL;
}
