/* warp.c: piecewise-affine warping of a neutral image by a deformed mesh. */
#include "config.h"

#include "warp.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

#if defined(__x86_64__) && defined(__GNUC__) && !defined(WARP_NO_SIMD)
#include <immintrin.h>
#define WARP_HAVE_AVX2 1
#endif

/*
 * Coverage is decided in exact integer arithmetic: vertices are rounded
 * to 1/4096 pixel, and the edge functions of a triangle are int64, so the
 * two triangles on each side of an edge see exactly opposite values and
 * the top-left rule gives every pixel centre on the edge to one of them.
 * Source coordinates are 32.32 fixed point, stepped by one addition per
 * row and per block of pixels (see block_start), with no division in
 * any row; gray samples are made eight at a time with AVX2 when the CPU
 * has it, by integer sums that the plain C loop repeats exactly, so a
 * frame is the same on every machine. A triangle whose vertices did not
 * move is copied (or, over the neutral image, skipped).
 */
#define SUB_BITS 12
#define SUB ((int64_t)1 << SUB_BITS)
#define FIX_BITS 32
#define FIX_ONE ((int64_t)1 << FIX_BITS)
/* Limits on a span's start and step (pixels) that keep 32.32 sums of up
 * to IMAGE_MAX_SIDE steps inside int64, and the 16.16 steps of a block
 * of WARP_LANES pixels inside int32. */
#define FIX_POS_MAX 1048576.0
#define FIX_STEP_MAX 256.0

/*
 * One triangle being rasterised, row by row. Each edge function e (at
 * the box's left column) is inside when e + k a >= need at the k-th
 * pixel of the row; its bound on k is floor((e - need) / |a|), kept
 * exactly from row to row by a quotient and a remainder (e grows by b
 * a row), so no row needs a division.
 */
struct raster {
	int xs, xe, ys, ye;	/* its bounding box in the image, inclusive */
	int kind[3];		/* a > 0: a left bound; a < 0: right; 0 flat */
	int64_t kk[3];		/* floor((e - need) / |a|); flat: e - need */
	int64_t rem[3];		/* e - need - kk |a|, in [0, |a|) */
	int64_t q[3], r[3];	/* b = q |a| + r, r in [0, |a|) */
	int64_t absa[3];
	int64_t b[3];
};

/* x rounded to the nearest integer, halves away from zero (as llround,
 * without the call); |x| must be well inside int64. */
static inline int64_t
round64(double x)
{
	return (int64_t)(x < 0 ? x - 0.5 : x + 0.5);
}

static int64_t
floor_div(int64_t a, int64_t b)
{
	int64_t q = a / b;

	return (a % b != 0 && (a < 0) != (b < 0)) ? q - 1 : q;
}

/* Set up the triangle p0 p1 p2 (pixels) over a width x height image;
 * 0 when it covers no pixel centre of the image. */
static int
raster_begin(struct raster *r, const double *p[3], int width, int height)
{
	int64_t x[3], y[3], area, minx, maxx, miny, maxy;
	int ord[3] = { 0, 1, 2 };

	for (int k = 0; k < 3; k++) {
		if (!(fabs(p[k][0]) <= WARP_COORD_MAX &&
		    fabs(p[k][1]) <= WARP_COORD_MAX))
			return 0;
		x[k] = round64(p[k][0] * (double)SUB);
		y[k] = round64(p[k][1] * (double)SUB);
	}
	area = (x[1] - x[0]) * (y[2] - y[0]) - (y[1] - y[0]) * (x[2] - x[0]);
	if (area == 0)
		return 0;
	if (area < 0) {		/* make the inside the positive side */
		ord[1] = 2;
		ord[2] = 1;
	}
	minx = maxx = x[0];
	miny = maxy = y[0];
	for (int k = 1; k < 3; k++) {
		minx = x[k] < minx ? x[k] : minx;
		maxx = x[k] > maxx ? x[k] : maxx;
		miny = y[k] < miny ? y[k] : miny;
		maxy = y[k] > maxy ? y[k] : maxy;
	}
	minx = -floor_div(-minx, SUB);
	miny = -floor_div(-miny, SUB);
	maxx = floor_div(maxx, SUB);
	maxy = floor_div(maxy, SUB);
	r->xs = minx < 0 ? 0 : (int)minx;
	r->ys = miny < 0 ? 0 : (int)miny;
	r->xe = maxx > width - 1 ? width - 1 : (int)maxx;
	r->ye = maxy > height - 1 ? height - 1 : (int)maxy;
	if (r->xs > r->xe || r->ys > r->ye)
		return 0;
	for (int i = 0; i < 3; i++) {
		int va = ord[i], vb = ord[(i + 1) % 3];
		int64_t dx = x[vb] - x[va], dy = y[vb] - y[va];
		int64_t a = -dy * SUB, e, m;
		/* y grows down: a top edge is flat with the inside below,
		 * a left edge runs upwards; only they own their pixels. */
		int64_t need = (dy < 0 || (dy == 0 && dx > 0)) ? 0 : 1;

		e = dx * ((int64_t)r->ys * SUB - y[va]) -
		    dy * ((int64_t)r->xs * SUB - x[va]);
		m = e - need;
		r->b[i] = dx * SUB;
		r->kind[i] = a > 0 ? 1 : a < 0 ? -1 : 0;
		if (a == 0) {
			r->kk[i] = m;
			continue;
		}
		r->absa[i] = a > 0 ? a : -a;
		r->kk[i] = floor_div(m, r->absa[i]);
		r->rem[i] = m - r->kk[i] * r->absa[i];
		r->q[i] = floor_div(r->b[i], r->absa[i]);
		r->r[i] = r->b[i] - r->q[i] * r->absa[i];
	}
	return 1;
}

/* The pixels [*x0, *x1] of the current row inside the triangle (0 when
 * there are none), and a step to the next row. */
static inline int
raster_row(struct raster *r, int *x0, int *x1)
{
	int64_t lo = 0, hi = r->xe - r->xs;
	int empty = 0;

	for (int i = 0; i < 3; i++) {
		int64_t carry;

		if (r->kind[i] > 0) {
			lo = -r->kk[i] > lo ? -r->kk[i] : lo;
		} else if (r->kind[i] < 0) {
			hi = r->kk[i] < hi ? r->kk[i] : hi;
		} else {
			empty |= r->kk[i] < 0;
			r->kk[i] += r->b[i];
			continue;
		}
		/* Without a branch: the carry is unpredictable. */
		r->rem[i] += r->r[i];
		carry = r->rem[i] >= r->absa[i];
		r->kk[i] += r->q[i] + carry;
		r->rem[i] -= r->absa[i] & -carry;
	}
	if (empty || lo > hi)
		return 0;
	*x0 = r->xs + (int)lo;
	*x1 = r->xs + (int)hi;
	return 1;
}

/* --- the warper ----------------------------------------------------- */

int
warp_init(struct warp *w, const struct image *src, const struct mesh *m,
    enum warp_outside outside, struct averr *err)
{
	int ch = src->channels, wd = src->width, ht = src->height;
	size_t row = (size_t)wd * (size_t)ch;
	size_t prow = row + (size_t)ch;

	memset(w, 0, sizeof *w);
	w->src = malloc(row * (size_t)ht);
	if (ch == 1)
		w->quad = malloc((size_t)wd * (size_t)ht * sizeof *w->quad);
	else
		w->pad = malloc(prow * ((size_t)ht + 1));
	if (w->src == NULL || (w->quad == NULL && w->pad == NULL)) {
		warp_free(w);
		return averr_set(err, "out of memory for a %d x %d image",
		    wd, ht);
	}
	memcpy(w->src, src->px, row * (size_t)ht);
	for (int y = 0; y < ht && ch == 1; y++) {
		const uint8_t *r0 = src->px + (size_t)y * row;
		const uint8_t *r1 = y + 1 < ht ? r0 + row : r0;

		for (int x = 0; x < wd; x++) {
			int x1 = x + 1 < wd ? x + 1 : x;

			w->quad[(size_t)y * wd + x] = (uint32_t)r0[x] |
			    (uint32_t)r0[x1] << 8 | (uint32_t)r1[x] << 16 |
			    (uint32_t)r1[x1] << 24;
		}
	}
	for (int y = 0; y <= ht && ch == 3; y++) {
		int sy = y < ht ? y : ht - 1;
		uint8_t *d = w->pad + (size_t)y * prow;

		memcpy(d, src->px + (size_t)sy * row, row);
		memcpy(d + row, d + row - ch, (size_t)ch);
	}
	w->mesh = m;
	w->width = wd;
	w->height = ht;
	w->channels = ch;
	w->outside = outside;
	return 0;
}

void
warp_free(struct warp *w)
{
	free(w->src);
	free(w->quad);
	free(w->pad);
	w->src = w->pad = NULL;
	w->quad = NULL;
}

/* The affine map from a deformed triangle back to its neutral one:
 * source = s0 + A (p - d0), with A = [ux uy; vx vy]. */
struct affine {
	double d0x, d0y, s0x, s0y;
	double ux, uy, vx, vy;
};

static int
affine_setup(struct affine *f, const double *d[3], const double *s[3])
{
	double e1x = d[1][0] - d[0][0], e1y = d[1][1] - d[0][1];
	double e2x = d[2][0] - d[0][0], e2y = d[2][1] - d[0][1];
	double det = e1x * e2y - e2x * e1y;
	double s1x = s[1][0] - s[0][0], s1y = s[1][1] - s[0][1];
	double s2x = s[2][0] - s[0][0], s2y = s[2][1] - s[0][1];
	double l1x, l1y, l2x, l2y;

	if (det == 0)
		return 0;
	/* The barycentric coordinates' gradients. */
	l1x = e2y / det;
	l1y = -e2x / det;
	l2x = -e1y / det;
	l2y = e1x / det;
	f->ux = l1x * s1x + l2x * s2x;
	f->uy = l1y * s1x + l2y * s2x;
	f->vx = l1x * s1y + l2x * s2y;
	f->vy = l1y * s1y + l2y * s2y;
	f->d0x = d[0][0];
	f->d0y = d[0][1];
	f->s0x = s[0][0];
	f->s0y = s[0][1];
	return 1;
}

/*
 * A triangle's rows as the samplers walk them: the raster, and the
 * 32.32 source position at the box's left column of the current row,
 * stepped by one addition per row and per pixel.
 */
struct walk {
	struct raster r;
	int64_t u, v;		/* at (xs, current row) */
	int64_t du, dv;		/* step per pixel */
	int64_t du_row, dv_row;	/* step per row */
};

/* The current row's span (its first pixel *x0, *n pixels, the source
 * position *u, *v there), then a step to the next row; 0 when the row
 * has none. */
static inline int
walk_row(struct walk *k, int *x0, int *n, int64_t *u, int64_t *v)
{
	int a, b, got = raster_row(&k->r, &a, &b);

	if (got) {
		*x0 = a;
		*n = b - a + 1;
		*u = k->u + (int64_t)(a - k->r.xs) * k->du;
		*v = k->v + (int64_t)(a - k->r.xs) * k->dv;
	}
	k->u += k->du_row;
	k->v += k->dv_row;
	return got;
}

/*
 * A gray sample from the packed neighbours q (see struct warp) at the
 * 16.16 position (u, v), in int32: 14-bit weights across (16384 - f and
 * f), the two results kept with 7 fraction bits, then 14-bit weights
 * down. Every partial sum is a convex combination, so none overflows,
 * and at a whole pixel the sample is that pixel exactly. These are the
 * sums pmaddwd makes, so the vector loop computes the same numbers.
 */
static inline uint8_t
bilinear_quad(uint32_t q, int32_t u, int32_t v)
{
	int32_t fx = (u & 0xffff) >> 2, fy = (v & 0xffff) >> 2;
	int32_t p00 = (int32_t)(q & 0xff), p01 = (int32_t)(q >> 8 & 0xff);
	int32_t p10 = (int32_t)(q >> 16 & 0xff), p11 = (int32_t)(q >> 24);
	int32_t top = (p00 * (16384 - fx) + p01 * fx) >> 7;
	int32_t bot = (p10 * (16384 - fx) + p11 * fx) >> 7;

	return (uint8_t)((top * (16384 - fy) + bot * fy + (1 << 20)) >> 21);
}

static inline uint8_t
bilinear3(const uint8_t *p, size_t stride, int32_t fx, int32_t fy)
{
	int32_t top = ((int32_t)p[0] << 16) + ((int32_t)p[3] - p[0]) * fx;
	int32_t bot = ((int32_t)p[stride] << 16) +
	    ((int32_t)p[stride + 3] - p[stride]) * fx;
	int64_t val = ((int64_t)top << 16) + (int64_t)(bot - top) * fy;

	return (uint8_t)((val + ((int64_t)1 << 31)) >> 32);
}

static inline int64_t
clamp64(int64_t x, int64_t lo, int64_t hi)
{
	return x < lo ? lo : x > hi ? hi : x;
}

static inline int32_t
clamp32(int32_t x, int32_t hi)
{
	return x < 0 ? 0 : x > hi ? hi : x;
}

/*
 * Gray spans go in blocks of WARP_LANES pixels: each block starts from
 * the exact 32.32 position turned to 16.16 (limited to WARP_MARGIN
 * pixels outside the image, which changes no sample, so that it fits
 * int32), and its pixels step from there by the 16.16 step; each is
 * clamped to the image. The vector and the plain loop compute the same
 * numbers, so frames are the same on every machine.
 */
#define WARP_LANES 8
#define WARP_MARGIN 8192

static inline int32_t
block_start(int64_t u, int size)
{
	return (int32_t)clamp64(u >> 16, -((int64_t)WARP_MARGIN << 16),
	    (int64_t)(size - 1 + WARP_MARGIN) << 16);
}

#ifdef WARP_HAVE_AVX2
/* The low m bytes of a word set, for m = 0 to 8. */
static const uint64_t lane_bytes[WARP_LANES + 1] = {
	0, 0xff, 0xffff, 0xffffff, 0xffffffff, 0xffffffffffULL,
	0xffffffffffffULL, 0xffffffffffffffULL, 0xffffffffffffffffULL
};

/* The gray triangle's rows, eight pixels at a time (see above). */
__attribute__((target("avx2"))) static void
walk_gray_avx2(const struct warp *w, struct walk *k, struct image *out)
{
	const __m256i lane = _mm256_setr_epi32(0, 1, 2, 3, 4, 5, 6, 7);
	const __m256i zero = _mm256_setzero_si256();
	const __m256i mask16 = _mm256_set1_epi32(0xffff);
	const __m256i one14 = _mm256_set1_epi32(16384);
	const __m256i umax = _mm256_set1_epi32((w->width - 1) << 16);
	const __m256i vmax = _mm256_set1_epi32((w->height - 1) << 16);
	const __m256i xy1 = _mm256_set1_epi32(w->width << 16 | 1);
	const __m256i round = _mm256_set1_epi32(1 << 20);
	/* Bytes 0, 1 (and 2, 3) of each word to the low bytes of its two
	 * 16-bit halves; -128 clears a byte. */
	const __m256i pick_top = _mm256_setr_epi8(0, -128, 1, -128, 4, -128,
	    5, -128, 8, -128, 9, -128, 12, -128, 13, -128, 0, -128, 1, -128,
	    4, -128, 5, -128, 8, -128, 9, -128, 12, -128, 13, -128);
	const __m256i pick_bot = _mm256_setr_epi8(2, -128, 3, -128, 6, -128,
	    7, -128, 10, -128, 11, -128, 14, -128, 15, -128, 2, -128, 3, -128,
	    6, -128, 7, -128, 10, -128, 11, -128, 14, -128, 15, -128);
	const __m256i du16 = _mm256_mullo_epi32(lane,
	    _mm256_set1_epi32((int32_t)(k->du >> 16)));
	const __m256i dv16 = _mm256_mullo_epi32(lane,
	    _mm256_set1_epi32((int32_t)(k->dv >> 16)));
	const int *quad = (const int *)w->quad;
	const uint8_t *end = out->px + (size_t)w->width * w->height;
	int64_t u, v;
	int x0, n;

	for (int y = k->r.ys; y <= k->r.ye; y++) {
		uint8_t *o;

		if (!walk_row(k, &x0, &n, &u, &v))
			continue;
		o = out->px + (size_t)y * w->width + x0;
		for (int i = 0; i < n; i += WARP_LANES, u += WARP_LANES * k->du,
		    v += WARP_LANES * k->dv, o += WARP_LANES) {
			/* Lanes past the span's end read pixel 0 and are
			 * not stored. */
			__m256i live = _mm256_cmpgt_epi32(_mm256_set1_epi32(
			    n - i), lane);
			__m256i uu = _mm256_min_epi32(umax, _mm256_max_epi32(
			    zero, _mm256_add_epi32(_mm256_set1_epi32(
			    block_start(u, w->width)), du16)));
			__m256i vv = _mm256_min_epi32(vmax, _mm256_max_epi32(
			    zero, _mm256_add_epi32(_mm256_set1_epi32(
			    block_start(v, w->height)), dv16)));
			/* iy width + ix by pmaddwd on the pairs (ix, iy). */
			__m256i off = _mm256_and_si256(live, _mm256_madd_epi16(
			    _mm256_blend_epi16(_mm256_srli_epi32(uu, 16), vv,
			    0xaa), xy1));
			__m256i q = _mm256_i32gather_epi32(quad, off, 4);
			/* Weights (16384 - f, f) as 16-bit pairs. */
			__m256i fx = _mm256_srli_epi32(_mm256_and_si256(uu,
			    mask16), 2);
			__m256i fy = _mm256_srli_epi32(_mm256_and_si256(vv,
			    mask16), 2);
			__m256i wx = _mm256_or_si256(_mm256_sub_epi32(one14, fx),
			    _mm256_slli_epi32(fx, 16));
			__m256i wy = _mm256_or_si256(_mm256_sub_epi32(one14, fy),
			    _mm256_slli_epi32(fy, 16));
			/* (p00, p01) and (p10, p11) as 16-bit pairs. */
			__m256i top = _mm256_srli_epi32(_mm256_madd_epi16(
			    _mm256_shuffle_epi8(q, pick_top), wx), 7);
			__m256i bot = _mm256_srli_epi32(_mm256_madd_epi16(
			    _mm256_shuffle_epi8(q, pick_bot), wx), 7);
			__m256i val = _mm256_srli_epi32(_mm256_add_epi32(
			    _mm256_madd_epi16(_mm256_or_si256(top,
			    _mm256_slli_epi32(bot, 16)), wy), round), 21);
			__m256i w16 = _mm256_packs_epi32(val, val);
			__m256i w8 = _mm256_packus_epi16(w16, w16);
			uint64_t px = (uint64_t)(uint32_t)_mm_cvtsi128_si32(
			    _mm256_castsi256_si128(w8)) |
			    (uint64_t)(uint32_t)_mm_cvtsi128_si32(
			    _mm256_extracti128_si256(w8, 1)) << 32;
			int m = n - i < WARP_LANES ? n - i : WARP_LANES;

			if (o + 8 <= end) {
				/* Merge the m new bytes into the 8 there,
				 * without a branch on m (x86 is
				 * little-endian: byte j is bits 8j..8j+7). */
				uint64_t old;

				memcpy(&old, o, 8);
				old = (old & ~lane_bytes[m]) |
				    (px & lane_bytes[m]);
				memcpy(o, &old, 8);
			} else {
				memcpy(o, &px, (size_t)m);
			}
		}
	}
}

/* Whether this CPU has AVX2 (a read of what the runtime found at start,
 * so it is safe from any thread). */
static int
have_avx2(void)
{
	return __builtin_cpu_supports("avx2") != 0;
}
#endif

static void
walk_gray(const struct warp *w, struct walk *k, struct image *out)
{
	const uint32_t *restrict quad = w->quad;
	int32_t umax = (w->width - 1) << 16, vmax = (w->height - 1) << 16;
	int32_t du16 = (int32_t)(k->du >> 16), dv16 = (int32_t)(k->dv >> 16);
	int64_t u, v;
	int x0, n;

#ifdef WARP_HAVE_AVX2
	if (have_avx2()) {
		walk_gray_avx2(w, k, out);
		return;
	}
#endif
	for (int y = k->r.ys; y <= k->r.ye; y++) {
		uint8_t *restrict o;

		if (!walk_row(k, &x0, &n, &u, &v))
			continue;
		o = out->px + (size_t)y * w->width + x0;
		for (int i = 0; i < n; i += WARP_LANES, u += WARP_LANES * k->du,
		    v += WARP_LANES * k->dv) {
			int32_t ub = block_start(u, w->width);
			int32_t vb = block_start(v, w->height);
			int m = n - i < WARP_LANES ? n - i : WARP_LANES;

			for (int l = 0; l < m; l++) {
				int32_t uu = clamp32(ub + l * du16, umax);
				int32_t vv = clamp32(vb + l * dv16, vmax);
				size_t at = (size_t)(vv >> 16) *
				    (size_t)w->width + (size_t)(uu >> 16);

				o[i + l] = bilinear_quad(quad[at], uu, vv);
			}
		}
	}
}

static void
walk_rgb(const struct warp *w, struct walk *k, struct image *out)
{
	const uint8_t *restrict pad = w->pad;
	size_t stride = ((size_t)w->width + 1) * 3;
	int64_t umax = (int64_t)(w->width - 1) << FIX_BITS;
	int64_t vmax = (int64_t)(w->height - 1) << FIX_BITS;
	int64_t u, v;
	int x0, n;

	for (int y = k->r.ys; y <= k->r.ye; y++) {
		uint8_t *restrict o;

		if (!walk_row(k, &x0, &n, &u, &v))
			continue;
		o = out->px + ((size_t)y * w->width + x0) * 3;
		for (int i = 0; i < n; i++, u += k->du, v += k->dv, o += 3) {
			int64_t cu = clamp64(u, 0, umax);
			int64_t cv = clamp64(v, 0, vmax);
			int32_t fx = (int32_t)((cu >> 16) & 0xffff);
			int32_t fy = (int32_t)((cv >> 16) & 0xffff);
			const uint8_t *p = pad + (size_t)(cv >> FIX_BITS) *
			    stride + (size_t)(cu >> FIX_BITS) * 3;

			o[0] = bilinear3(p, stride, fx, fy);
			o[1] = bilinear3(p + 1, stride, fx, fy);
			o[2] = bilinear3(p + 2, stride, fx, fy);
		}
	}
}

/* An unmoved triangle's rows: the neutral pixels. */
static void
walk_copy(const struct warp *w, struct walk *k, struct image *out)
{
	size_t row = (size_t)w->width * (size_t)w->channels;
	int64_t u, v;
	int x0, n;

	for (int y = k->r.ys; y <= k->r.ye; y++)
		if (walk_row(k, &x0, &n, &u, &v))
			memcpy(out->px + (size_t)y * row + (size_t)x0 *
			    w->channels, w->src + (size_t)y * row +
			    (size_t)x0 * w->channels, (size_t)n * w->channels);
}

/* x pixels in 32.32 fixed point, first limited to +-lim pixels so that a
 * nearly degenerate triangle cannot overflow the stepping. */
static int64_t
to_fix(double x, double lim)
{
	x = x < -lim ? -lim : x > lim ? lim : x;
	return round64(x * (double)FIX_ONE);
}

void
warp_frame(const struct warp *w, const double *xy, struct image *out)
{
	const struct mesh *m = w->mesh;
	int ch = w->channels;
	size_t row = (size_t)w->width * (size_t)ch;

	if (w->outside == WARP_OUTSIDE_SOURCE)
		memcpy(out->px, w->src, row * (size_t)w->height);
	else
		memset(out->px, 0, row * (size_t)w->height);
	for (int t = 0; t < m->ntris; t++) {
		const int *tv = &m->tri[3 * t];
		const double *d[3], *s[3];
		struct walk k;
		struct affine f;
		int same = 1;

		for (int i = 0; i < 3; i++) {
			d[i] = &xy[2 * tv[i]];
			s[i] = &m->xy[2 * tv[i]];
			same &= d[i][0] == s[i][0] && d[i][1] == s[i][1];
		}
		/* An unmoved triangle over the neutral image is already
		 * there. */
		if (same && w->outside == WARP_OUTSIDE_SOURCE)
			continue;
		if (!raster_begin(&k.r, d, w->width, w->height) ||
		    !affine_setup(&f, d, s))
			continue;
		k.du = to_fix(f.ux, FIX_STEP_MAX);
		k.dv = to_fix(f.vx, FIX_STEP_MAX);
		k.du_row = to_fix(f.uy, FIX_STEP_MAX);
		k.dv_row = to_fix(f.vy, FIX_STEP_MAX);
		k.u = to_fix(f.s0x + f.ux * (k.r.xs - f.d0x) +
		    f.uy * (k.r.ys - f.d0y), FIX_POS_MAX);
		k.v = to_fix(f.s0y + f.vx * (k.r.xs - f.d0x) +
		    f.vy * (k.r.ys - f.d0y), FIX_POS_MAX);
		if (same)
			walk_copy(w, &k, out);
		else if (ch == 1)
			walk_gray(w, &k, out);
		else
			walk_rgb(w, &k, out);
	}
}

void
warp_coverage(const struct mesh *m, const double *xy, int width, int height,
    uint8_t *count)
{
	memset(count, 0, (size_t)width * (size_t)height);
	for (int t = 0; t < m->ntris; t++) {
		const double *d[3];
		struct raster r;
		int x0, x1;

		for (int k = 0; k < 3; k++)
			d[k] = &xy[2 * m->tri[3 * t + k]];
		if (!raster_begin(&r, d, width, height))
			continue;
		for (int y = r.ys; y <= r.ye; y++) {
			if (!raster_row(&r, &x0, &x1))
				continue;
			for (int x = x0; x <= x1; x++) {
				uint8_t *c = &count[(size_t)y * width + x];

				if (*c < 255)
					(*c)++;
			}
		}
	}
}
