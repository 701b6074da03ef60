/* align.c: a transcript aligned to a recording by dynamic time warping of cepstra. */
#include "config.h"

#include "align.h"

#include <float.h>
#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <strings.h>

#include "frontend.h"
#include "langguess.h"
#include "strlist.h"
#include "synth.h"
#include "text.h"
#include "vec.h"
#include "viseme.h"

/* One word of the transcript: where it is in characters (from 1, as
 * eSpeak counts them) and its bytes. */
struct text_word {
	size_t first, last;	/* characters, inclusive */
	const char *at;
	size_t bytes;
	int han;		/* a Han character */
};


/* Whether the byte at p, in a word from start, is the comma or point
 * of a number (3,5 and 1.000 are one word each): between two digits. */
static int
number_mark(const unsigned char *p, const char *start)
{
	return (*p == '.' || *p == ',') && (const char *)p > start &&
	    p[-1] >= '0' && p[-1] <= '9' && p[1] >= '0' && p[1] <= '9';
}

/* The words of text; *out is malloc'd. */
static int
split_words(const char *text, struct text_word **out, size_t *n,
    struct averr *err)
{
	size_t cap = 16, k = 0, ch = 0, len;
	struct text_word *w = malloc(cap * sizeof *w);
	const unsigned char *p = (const unsigned char *)text;
	uint32_t c;

	if (w == NULL)
		return averr_set(err, "out of memory");
	while (*p != '\0') {
		size_t keep_ch;
		const unsigned char *keep;

		c = utf8_next(p, &len);
		if (text_separates_words(c) || text_joins_words(c)) {
			p += len;
			ch++;
			continue;
		}
		if (k == cap) {
			struct text_word *m = realloc(w, 2 * cap * sizeof *w);

			if (m == NULL) {
				free(w);
				return averr_set(err, "out of memory");
			}
			w = m;
			cap *= 2;
		}
		w[k].first = ch + 1;
		w[k].at = (const char *)p;
		w[k].han = 0;
		keep = p;
		keep_ch = ch;
		/* A character of the word at a time, a Han character alone;
		 * the word ends at its last character that is no joiner. */
		do {
			p += len;
			ch++;
			if (!text_joins_words(c)) {
				keep = p;
				keep_ch = ch;
			}
			if (text_is_han(c)) {
				w[k].han = 1;
				break;
			}
			c = utf8_next(p, &len);
		} while (*p != '\0' && (!text_separates_words(c) ||
		    number_mark(p, w[k].at)) && !text_is_han(c));
		w[k].last = keep_ch;
		w[k].bytes = (size_t)((const char *)keep - w[k].at);
		k++;
	}
	*out = w;
	*n = k;
	return 0;
}

/*
 * In silent[] (nf flags), the pauses of the frames of energy en (dB):
 * runs of at least ALIGN_PAUSE_MIN frames quieter than ALIGN_HEARD_DB
 * under the loud frames (the 95th percentile) and than ALIGN_PAUSE_DB
 * over the noise (the quietest ALIGN_PAUSE_MIN frames in a row that
 * are not digital zeros, which a take joined with generated silence
 * has besides its room tone).
 */
static int
find_pauses(const double *en, size_t nf, unsigned char *silent,
    struct averr *err)
{
	double *sorted = malloc((nf ? nf : 1) * sizeof *sorted), floor;
	double noise = DBL_MAX, sum = 0;
	size_t run = 0, zeros = 0;

	if (sorted == NULL)
		return averr_set(err, "out of memory");
	memcpy(sorted, en, nf * sizeof *sorted);
	qsort(sorted, nf, sizeof *sorted, vec_cmp_double);
	floor = nf > 0 ? sorted[(size_t)(0.95 * (double)(nf - 1))] +
	    ALIGN_HEARD_DB : 0;
	free(sorted);
	/* The quietest run: a sum over the last ALIGN_PAUSE_MIN frames,
	 * none of them digital zeros (the front end's -200 dB). */
	for (size_t i = 0; i < nf; i++) {
		sum += en[i];
		zeros += en[i] < -150;
		if (i >= ALIGN_PAUSE_MIN) {
			sum -= en[i - ALIGN_PAUSE_MIN];
			zeros -= en[i - ALIGN_PAUSE_MIN] < -150;
		}
		if (i + 1 >= ALIGN_PAUSE_MIN && zeros == 0 &&
		    sum / ALIGN_PAUSE_MIN < noise)
			noise = sum / ALIGN_PAUSE_MIN;
	}
	if (noise < DBL_MAX && noise + ALIGN_PAUSE_DB > floor)
		floor = noise + ALIGN_PAUSE_DB;
	for (size_t i = 0; i <= nf; i++) {
		if (i < nf && en[i] <= floor) {
			run++;
			continue;
		}
		for (size_t k = i - run; k < i; k++)
			silent[k] = run >= ALIGN_PAUSE_MIN;
		run = 0;
		if (i < nf)
			silent[i] = 0;
	}
	return 0;
}

/*
 * The cepstra of s at ALIGN_FPS into out, and in silent[] (malloc'd, a
 * flag a frame) its pauses (find_pauses). Each column is at unit
 * variance over the frames that are not pauses (the front end takes
 * each recording's mean away), and every frame of a pause is the one
 * frame of silence, ALIGN_SILENCE_C0 on the first column and 0 on the
 * others: a recording's pause, of room tone or of digital zeros, is the
 * same to the warp as eSpeak NG's and the silence put around it.
 */
static int
align_cepstra(const struct audio_signal *s, const char *name,
    struct matrix *out, unsigned char **silent, struct averr *err)
{
	struct audio_opts ao;
	struct matrix en = { 0, 0, NULL };
	size_t nf, speech = 0;

	*silent = NULL;
	audio_opts_default(&ao);
	ao.fps = ALIGN_FPS;
	ao.window = 0.025;
	ao.coeffs = 13;
	ao.context = 0;
	if (audio_opts_check(&ao, s->rate, name, err) != 0 ||
	    audio_analyse(s, &ao, out, &en, err) != 0)
		return -1;
	nf = out->rows;
	*silent = malloc(nf ? nf : 1);
	if (*silent == NULL || find_pauses(en.data, nf, *silent, err) != 0) {
		if (*silent == NULL)
			averr_set(err, "out of memory");
		free(*silent);
		*silent = NULL;
		matrix_free(&en);
		matrix_free(out);
		return -1;
	}
	matrix_free(&en);
	for (size_t i = 0; i < nf; i++)
		speech += !(*silent)[i];
	for (size_t j = 0; j < out->cols; j++) {
		double m = 0, v = 0;

		for (size_t i = 0; i < nf; i++)
			if (speech == 0 || !(*silent)[i])
				m += MATRIX_AT(out, i, j);
		m /= (double)(speech > 0 ? speech : nf);
		for (size_t i = 0; i < nf; i++)
			if (speech == 0 || !(*silent)[i]) {
				double d = MATRIX_AT(out, i, j) - m;

				v += d * d;
			}
		v = sqrt(v / (double)(speech > 0 ? speech : nf));
		for (size_t i = 0; i < nf; i++)
			MATRIX_AT(out, i, j) = speech > 0 && (*silent)[i] ?
			    (j == 0 ? ALIGN_SILENCE_C0 : 0) : v > 0 ?
			    (MATRIX_AT(out, i, j) - m) / v : 0;
	}
	return 0;
}

/*
 * The frames of a (silent[] flags them) with each run of silence longer
 * than ALIGN_PAUSE_FRAMES cut to that many, its first and last: into
 * out (the caller's, matrix_free), and into *keep (malloc'd, out->rows
 * of them) the frame of a each row of out is. A pause is warped as a
 * few frames whatever its length: the pause a speaker makes between
 * sentences pairs with eSpeak NG's at the sentence's end, however much
 * longer, and where eSpeak NG makes none costs the warp those few
 * frames, not the next word's sounds pulled into it.
 */
static int
squeeze_pauses(const struct matrix *a, const unsigned char *silent,
    struct matrix *out, size_t **keep, struct averr *err)
{
	size_t n = 0, run = 0, half = ALIGN_PAUSE_FRAMES / 2;

	*keep = malloc((a->rows ? a->rows : 1) * sizeof **keep);
	if (*keep == NULL)
		return averr_set(err, "out of memory");
	for (size_t i = 0; i <= a->rows; i++) {
		if (i < a->rows && silent[i]) {
			run++;
			continue;
		}
		/* The run of silence before i: run frames to i. */
		for (size_t k = i - run; k < i; k++)
			if (run <= ALIGN_PAUSE_FRAMES || k < i - run + half ||
			    k >= i - (ALIGN_PAUSE_FRAMES - half))
				(*keep)[n++] = k;
		run = 0;
		if (i < a->rows)
			(*keep)[n++] = i;
	}
	if (matrix_init_work(out, n, a->cols, err) != 0) {
		free(*keep);
		*keep = NULL;
		return -1;
	}
	for (size_t r = 0; r < n; r++)
		memcpy(&MATRIX_AT(out, r, 0), &MATRIX_AT(a, (*keep)[r], 0),
		    a->cols * sizeof(double));
	return 0;
}

/* The map of every frame of the synthetic speech (n of them) from
 * that of its squeezed frames: frame keep[r] of it is row r (ns rows),
 * whose map is cmap[r]; a frame cut from a pause is between the rows
 * either side of it. */
static void
unsqueeze_map(const double *cmap, const size_t *keep, size_t ns, size_t n,
    double *map)
{
	size_t r = 0;

	for (size_t i = 0; i < n; i++) {
		while (r + 1 < ns && keep[r + 1] <= i)
			r++;
		map[i] = i <= keep[r] || r + 1 == ns ? cmap[r] : cmap[r] +
		    (double)(i - keep[r]) / (double)(keep[r + 1] - keep[r]) *
		    (cmap[r + 1] - cmap[r]);
	}
}

static double
frame_distance(const struct matrix *a, size_t i, const struct matrix *b,
    size_t j)
{
	double s = 0;

	for (size_t k = 0; k < a->cols; k++) {
		double d = MATRIX_AT(a, i, k) - MATRIX_AT(b, j, k);

		s += d * d;
	}
	return sqrt(s);
}

/* Which frames of the synthetic speech and the recording the rows of
 * the warped matrices are (keep, the recording's, or NULL: the rows
 * themselves), which rows are pauses (find_pauses), and which rows of
 * the synthetic speech are a pause it may make between two words
 * (gap, or NULL for none) and, for the row after such a run, the row
 * before it (skip, SIZE_MAX elsewhere): a warp of squeezed pauses. */
struct warp_rows {
	const size_t *keep;
	const unsigned char *syn_pause, *rec_pause;
	const unsigned char *gap;
	const size_t *skip;
};

/* What pairing row i of syn with row j of rec costs the warp: their
 * distance; for a pause it may make (rows->gap), ALIGN_GAP_COST on a
 * pause of the recording and DBL_MAX (never) elsewhere. */
static double
cell_cost(const struct matrix *syn, size_t i, const struct matrix *rec,
    size_t j, const struct warp_rows *rows)
{
	if (rows != NULL && rows->gap != NULL && rows->gap[i])
		return rows->rec_pause[j] ? ALIGN_GAP_COST : DBL_MAX;
	return frame_distance(syn, i, rec, j);
}

/* The row a path may come to row i from besides i - 1: the row before
 * the run of a pause the warp may make, or SIZE_MAX. */
static size_t
skip_row(const struct warp_rows *rows, size_t i)
{
	return rows != NULL && rows->skip != NULL ? rows->skip[i] : SIZE_MAX;
}

/* Into skip (n), for each row of gap (n flags) after a run of flags,
 * the row before the run; SIZE_MAX elsewhere. */
static void
gap_skips(const unsigned char *gap, size_t n, size_t *skip)
{
	size_t last = SIZE_MAX;

	for (size_t i = 0; i < n; i++) {
		skip[i] = i > 0 && gap[i - 1] && !gap[i] ? last : SIZE_MAX;
		if (!gap[i])
			last = i;
	}
}

/* A cell of a band's accumulated cost, or DBL_MAX outside the band. */
#define BAND_AT(acc, off, lo, hi, i, j) ((j) >= (lo)[i] && (j) <= (hi)[i] ? \
	(acc)[(off)[i] + (j) - (lo)[i]] : DBL_MAX)

/* One step back along a warping path from (i, j): to whichever of the
 * diagonal, the row before and the column before cost least (the
 * diagonal first on a tie, then the row before); the row before is
 * diag_row for the diagonal and up_row for the step up. */
static void
back_step(double diag, double up, double left, size_t diag_row,
    size_t up_row, size_t *i, size_t *j)
{
	if (diag <= up && diag <= left) {
		*i = diag_row;
		(*j)--;
	} else if (up <= left) {
		*i = up_row;
	} else {
		(*j)--;
	}
}

/*
 * The cheapest path of syn (n frames) onto rec (m) through the band
 * lo[i]..hi[i] (the columns, inclusive, of row i; both ascending, each
 * row's reaching the last's next column): the same steps, start and
 * end as warp_path's. *pi and *pj (malloc'd, *np of them) get its
 * cells from the end back. Memory: the band's cells, not n x m.
 */
static int
warp_band(const struct matrix *syn, const struct matrix *rec, size_t pad,
    const struct warp_rows *rows, const size_t *lo, const size_t *hi,
    size_t **pi, size_t **pj, size_t *np, struct averr *err)
{
	size_t n = syn->rows, m = rec->rows, i, j, end = n, k = 0;
	size_t *off = malloc((n + 1) * sizeof *off);
	double *acc = NULL;

	*pi = *pj = NULL;
	if (off == NULL)
		return averr_set(err, "out of memory");
	off[0] = 0;
	for (i = 0; i < n; i++)
		off[i + 1] = off[i] + hi[i] - lo[i] + 1;
	acc = malloc(off[n] * sizeof *acc);
	*pi = malloc((n + m) * sizeof **pi);
	*pj = malloc((n + m) * sizeof **pj);
	if (acc == NULL || *pi == NULL || *pj == NULL) {
		free(off);
		free(acc);
		free(*pi);
		free(*pj);
		*pi = *pj = NULL;
		return averr_set(err, "out of memory");
	}
	for (i = 0; i < n; i++)
		for (j = lo[i]; j <= hi[i]; j++) {
			double best, x, d;
			size_t s = skip_row(rows, i);

			if (j == 0 && i <= pad)
				best = 0;
			else {
				best = DBL_MAX;
				if (i > 0 && (x = BAND_AT(acc, off, lo, hi,
				    i - 1, j)) < best)
					best = x;
				if (j > lo[i] && (x = acc[off[i] + j - 1 -
				    lo[i]]) < best)
					best = x;
				if (i > 0 && j > 0 && (x = BAND_AT(acc, off,
				    lo, hi, i - 1, j - 1)) < best)
					best = x;
				if (s != SIZE_MAX && (x = BAND_AT(acc, off, lo,
				    hi, s, j)) < best)
					best = x;
				if (s != SIZE_MAX && j > 0 && (x = BAND_AT(acc,
				    off, lo, hi, s, j - 1)) < best)
					best = x;
			}
			d = best == DBL_MAX ? DBL_MAX : cell_cost(syn, i, rec,
			    j, rows);
			acc[off[i] + j - lo[i]] = d == DBL_MAX ? DBL_MAX :
			    best + d;
		}
	for (i = n - 1 > pad ? n - 1 - pad : 0; i < n; i++)
		if (BAND_AT(acc, off, lo, hi, i, m - 1) < DBL_MAX && (end ==
		    n || BAND_AT(acc, off, lo, hi, i, m - 1) <
		    BAND_AT(acc, off, lo, hi, end, m - 1)))
			end = i;
	if (end == n) {
		free(off);
		free(acc);
		free(*pi);
		free(*pj);
		*pi = *pj = NULL;
		return averr_set(err, "the warping band has no path");
	}
	i = end;
	j = m - 1;
	for (;;) {
		double a, b, c, x;
		size_t s = skip_row(rows, i), ar = i - 1, br = i - 1;

		(*pi)[k] = i;
		(*pj)[k] = j;
		k++;
		if (j == 0 && i <= pad)
			break;
		a = i > 0 && j > 0 ? BAND_AT(acc, off, lo, hi, i - 1, j - 1) :
		    DBL_MAX;
		b = i > 0 ? BAND_AT(acc, off, lo, hi, i - 1, j) : DBL_MAX;
		c = j > lo[i] ? acc[off[i] + j - 1 - lo[i]] : DBL_MAX;
		/* Past a pause the warp may make, when that costs less. */
		if (s != SIZE_MAX && j > 0 && (x = BAND_AT(acc, off, lo, hi,
		    s, j - 1)) <= a) {
			a = x;
			ar = s;
		}
		if (s != SIZE_MAX && (x = BAND_AT(acc, off, lo, hi, s, j)) <=
		    b) {
			b = x;
			br = s;
		}
		back_step(a, b, c, ar, br, &i, &j);
	}
	*np = k;
	free(off);
	free(acc);
	return 0;
}

/* a with its frames averaged in pairs (the last alone when odd), into
 * out (the caller's, matrix_free). */
static int
halve_frames(const struct matrix *a, struct matrix *out, struct averr *err)
{
	if (matrix_init_work(out, (a->rows + 1) / 2, a->cols, err) != 0)
		return -1;
	for (size_t i = 0; i < out->rows; i++)
		for (size_t k = 0; k < a->cols; k++)
			MATRIX_AT(out, i, k) = 2 * i + 1 < a->rows ?
			    (MATRIX_AT(a, 2 * i, k) + MATRIX_AT(a, 2 * i + 1,
			    k)) / 2 : MATRIX_AT(a, 2 * i, k);
	return 0;
}

static int warp_levels(const struct matrix *syn, const struct matrix *rec,
    size_t pad, const struct warp_rows *rows, size_t **pi, size_t **pj,
    size_t *np, struct averr *err);

/*
 * Into lo and hi (n each), the band around the path of syn (n rows)
 * onto rec (m) at half the frame rate, taken to this rate and widened
 * by ALIGN_RADIUS frames on each side (warp_levels).
 */
static int
coarse_band(const struct matrix *syn, const struct matrix *rec, size_t pad,
    size_t *lo, size_t *hi, struct averr *err)
{
	size_t n = syn->rows, m = rec->rows, r = ALIGN_RADIUS;
	size_t *ci = NULL, *cj = NULL, cn = 0, first = n, last = 0;
	struct matrix cs = { 0, 0, NULL }, cr = { 0, 0, NULL };

	if (halve_frames(syn, &cs, err) != 0 || halve_frames(rec, &cr,
	    err) != 0 || warp_levels(&cs, &cr, pad / 2, NULL, &ci, &cj, &cn,
	    err) != 0) {
		matrix_free(&cs);
		matrix_free(&cr);
		return -1;
	}
	matrix_free(&cs);
	matrix_free(&cr);
	/* The coarse path's cells at this rate: the columns of each row. */
	for (size_t i = 0; i < n; i++) {
		lo[i] = SIZE_MAX;
		hi[i] = 0;
	}
	for (size_t k = 0; k < cn; k++)
		for (size_t d = 0; d < 2 && 2 * ci[k] + d < n; d++) {
			size_t i = 2 * ci[k] + d, j0 = 2 * cj[k];
			size_t j1 = j0 + 1 < m ? j0 + 1 : m - 1;

			if (j0 < lo[i])
				lo[i] = j0;
			if (j1 > hi[i])
				hi[i] = j1;
			if (i < first)
				first = i;
			if (i > last)
				last = i;
		}
	free(ci);
	free(cj);
	/* Rows before the path (silence skipped) at its first column,
	 * after it at its last. */
	for (size_t i = 0; i < n; i++)
		if (i < first)
			lo[i] = hi[i] = 0;
		else if (i > last)
			lo[i] = hi[i] = m - 1;
	/* Widened: row i takes the columns of rows i - r to i + r, and r
	 * more each side; the rows the path may start in reach column 0,
	 * those it may end in the last. Both stay ascending. */
	for (size_t i = n; i-- > 0;) {
		size_t a = lo[i >= r ? i - r : 0];

		lo[i] = a >= r ? a - r : 0;
	}
	for (size_t i = 0; i < n; i++) {
		size_t b = hi[i + r < n ? i + r : n - 1];

		hi[i] = b + r < m ? b + r : m - 1;
	}
	for (size_t i = 0; i < n; i++) {
		if (i <= pad)
			lo[i] = 0;
		if (i + 1 + pad >= n)
			hi[i] = m - 1;
	}
	return 0;
}

/*
 * The path of syn onto rec, found as FastDTW does: whole when the
 * frames are few (ALIGN_COARSE_CELLS), else the path of both at half
 * the frame rate, taken to this rate and widened by ALIGN_RADIUS frames
 * on each side, is the band this level's path is looked for in. The
 * coarse path is that of syn without the pauses the warp may make
 * (rows->gap); a run of them takes the columns of the rows either side.
 * Cells as warp_band; time and memory grow with n + m.
 */
static int
warp_levels(const struct matrix *syn, const struct matrix *rec, size_t pad,
    const struct warp_rows *rows, size_t **pi, size_t **pj, size_t *np,
    struct averr *err)
{
	size_t n = syn->rows, m = rec->rows, nc = 0;
	size_t *lo = malloc(n * sizeof *lo), *hi = malloc(n * sizeof *hi);
	const unsigned char *gap = rows != NULL ? rows->gap : NULL;
	struct matrix c = { 0, 0, NULL };
	int rc;

	if (lo == NULL || hi == NULL) {
		free(lo);
		free(hi);
		return averr_set(err, "out of memory");
	}
	if (n * m <= ALIGN_COARSE_CELLS || n < 4 || m < 4) {
		for (size_t i = 0; i < n; i++) {
			lo[i] = 0;
			hi[i] = m - 1;
		}
		rc = warp_band(syn, rec, pad, rows, lo, hi, pi, pj, np, err);
		free(lo);
		free(hi);
		return rc;
	}
	for (size_t i = 0; i < n; i++)
		nc += gap == NULL || !gap[i];
	rc = matrix_init_work(&c, nc, syn->cols, err);
	for (size_t i = 0, k = 0; rc == 0 && i < n; i++)
		if (gap == NULL || !gap[i])
			memcpy(&MATRIX_AT(&c, k++, 0), &MATRIX_AT(syn, i, 0),
			    syn->cols * sizeof(double));
	if (rc == 0)
		rc = coarse_band(&c, rec, pad, lo, hi, err);
	matrix_free(&c);
	if (rc != 0) {
		free(lo);
		free(hi);
		return -1;
	}
	/* The compact band (nc rows) spread over all n: backwards, a run
	 * of gap rows from the low end of the row before it and the high
	 * end of the row after. */
	for (size_t i = n, k = nc, after = SIZE_MAX; i-- > 0;) {
		if (gap == NULL || !gap[i]) {
			k--;
			lo[i] = lo[k];
			hi[i] = hi[k];
			after = i;
			continue;
		}
		/* k: the compact row after the run. */
		lo[i] = k > 0 ? lo[k - 1] : 0;
		hi[i] = after != SIZE_MAX ? hi[after] : m - 1;
	}
	rc = warp_band(syn, rec, pad, rows, lo, hi, pi, pj, np, err);
	free(lo);
	free(hi);
	return rc;
}

/*
 * From the path pi, pj (np cells, from the end back) of syn (n rows)
 * onto rec (m): map[i] the mean recording frame (rows->keep's, or the
 * row itself when rows is NULL) of the cells of row i, *cost the mean
 * distance of all cells. A row of speech paired with a pause of the
 * recording as well as with its speech goes with its speech alone: a
 * pause eSpeak NG does not make is the warp's to bridge, and does not
 * pull the sounds either side into it. Rows before the path (silence
 * skipped) get its first frame, those after it its last.
 */
static int
path_map(const struct matrix *syn, const struct matrix *rec,
    const size_t *pi, const size_t *pj, size_t np,
    const struct warp_rows *rows, double *map, double *cost,
    struct averr *err)
{
	size_t n = syn->rows, m = rec->rows, end = pi[0];
	size_t *cnt = calloc(2 * (n ? n : 1), sizeof *cnt);
	double *sum = calloc(2 * (n ? n : 1), sizeof *sum), total = 0;

	if (sum == NULL || cnt == NULL) {
		free(sum);
		free(cnt);
		return averr_set(err, "out of memory");
	}
	/* [2i]: all of row i's cells; [2i + 1]: those off the pauses. */
	for (size_t k = 0; k < np; k++) {
		double j = rows != NULL && rows->keep != NULL ?
		    (double)rows->keep[pj[k]] : (double)pj[k];

		sum[2 * pi[k]] += j;
		cnt[2 * pi[k]]++;
		if (rows != NULL && !rows->syn_pause[pi[k]] &&
		    !rows->rec_pause[pj[k]]) {
			sum[2 * pi[k] + 1] += j;
			cnt[2 * pi[k] + 1]++;
		}
		total += frame_distance(syn, pi[k], rec, pj[k]);
	}
	for (size_t i = 0; i < n; i++) {
		size_t w = cnt[2 * i + 1] > 0 ? 2 * i + 1 : 2 * i;

		map[i] = cnt[w] > 0 ? sum[w] / (double)cnt[w] : i > end ?
		    (rows != NULL && rows->keep != NULL ?
		    (double)rows->keep[m - 1] : (double)(m - 1)) : 0;
	}
	*cost = total / (double)np;
	free(sum);
	free(cnt);
	return 0;
}

/* warp_path for a take of more than ALIGN_MAX_CELLS: the path
 * warp_levels finds. */
static int
warp_long(const struct matrix *syn, const struct matrix *rec, size_t pad,
    const struct warp_rows *rows, double *map, double *cost,
    struct averr *err)
{
	size_t *pi, *pj, np;
	int rc;

	if (warp_levels(syn, rec, pad, rows, &pi, &pj, &np, err) != 0)
		return -1;
	rc = path_map(syn, rec, pi, pj, np, rows, map, cost, err);
	free(pi);
	free(pj);
	return rc;
}

/*
 * Warp the synthetic frames syn (n of them) onto the recording's rec (m):
 * map[i] gets the recording frame synthetic frame i goes with
 * (path_map; rows, or NULL, says which frames the rows are), *cost the
 * mean distance of the frames the path pairs. The first and last pad
 * frames of syn are silence the path may skip: it starts at any of the
 * first and ends at any of the last. Up to ALIGN_MAX_CELLS the whole
 * n x m is searched; past it, warp_long.
 */
static int
warp_path(const struct matrix *syn, const struct matrix *rec, size_t pad,
    const struct warp_rows *rows, double *map, double *cost,
    struct averr *err)
{
	size_t n = syn->rows, m = rec->rows, i, j, np = 0, end;
	float *acc;
	size_t *pi, *pj;
	int rc;

	if (n * m > ALIGN_MAX_CELLS)
		return warp_long(syn, rec, pad, rows, map, cost, err);
	acc = malloc(n * m * sizeof *acc);
	pi = malloc((n + m) * sizeof *pi);
	pj = malloc((n + m) * sizeof *pj);
	if (acc == NULL || pi == NULL || pj == NULL) {
		free(acc);
		free(pi);
		free(pj);
		return averr_set(err, "out of memory");
	}
	for (i = 0; i < n; i++)
		for (j = 0; j < m; j++) {
			double d = cell_cost(syn, i, rec, j, rows), best;
			size_t s = skip_row(rows, i);

			if (j == 0 && i <= pad)
				best = 0;
			else {
				best = DBL_MAX;
				if (i > 0 && acc[(i - 1) * m + j] < best)
					best = acc[(i - 1) * m + j];
				if (j > 0 && acc[i * m + j - 1] < best)
					best = acc[i * m + j - 1];
				if (i > 0 && j > 0 &&
				    acc[(i - 1) * m + j - 1] < best)
					best = acc[(i - 1) * m + j - 1];
				if (s != SIZE_MAX && acc[s * m + j] < best)
					best = acc[s * m + j];
				if (s != SIZE_MAX && j > 0 &&
				    acc[s * m + j - 1] < best)
					best = acc[s * m + j - 1];
			}
			acc[i * m + j] = best == DBL_MAX || d == DBL_MAX ?
			    INFINITY : (float)(best + d);
		}
	/* Back from the cheapest end along the cheapest steps. */
	end = n - 1;
	for (i = n - 1 > pad ? n - 1 - pad : 0; i < n; i++)
		if (acc[i * m + m - 1] < acc[end * m + m - 1])
			end = i;
	i = end;
	j = m - 1;
	for (;;) {
		float a, b, c;
		size_t s = skip_row(rows, i), ar = i - 1, br = i - 1;

		pi[np] = i;
		pj[np] = j;
		np++;
		if (j == 0 && i <= pad)
			break;
		a = i > 0 && j > 0 ? acc[(i - 1) * m + j - 1] : INFINITY;
		b = i > 0 ? acc[(i - 1) * m + j] : INFINITY;
		c = j > 0 ? acc[i * m + j - 1] : INFINITY;
		/* Past a pause the warp may make, when that costs less. */
		if (s != SIZE_MAX && j > 0 && acc[s * m + j - 1] <= a) {
			a = acc[s * m + j - 1];
			ar = s;
		}
		if (s != SIZE_MAX && acc[s * m + j] <= b) {
			b = acc[s * m + j];
			br = s;
		}
		back_step(a, b, c, ar, br, &i, &j);
	}
	free(acc);
	rc = path_map(syn, rec, pi, pj, np, rows, map, cost, err);
	free(pi);
	free(pj);
	return rc;
}

/*
 * The cost of the path over that of a null: the same synthetic frames
 * in reverse order warped onto the recording, which match its sounds as
 * well but not their order, with the same pauses it may make between
 * words (rows->gap, reversed too). Near 1 for a text that is not what
 * was said. scratch is n doubles; the first and last pad frames of syn
 * are the silence put around it, left out of the null.
 */
static int
null_cost(const struct matrix *syn, const struct matrix *rec, size_t pad,
    const struct warp_rows *rows, double *scratch, double *cost,
    struct averr *err)
{
	struct matrix r;
	double *keep, null;
	size_t n, *skip;
	unsigned char *flags;
	struct warp_rows rr = { NULL, NULL, rows->rec_pause, NULL, NULL };
	int rc;

	/* The speech without the silence put around it, pinned at both
	 * ends: the null is the one the cost was calibrated with. */
	if (2 * pad >= syn->rows)
		pad = 0;
	n = syn->rows - 2 * pad;
	if (matrix_init(&r, n, syn->cols, err) != 0)
		return -1;
	keep = malloc(syn->rows * sizeof *keep);
	skip = malloc((n ? n : 1) * sizeof *skip);
	flags = malloc(2 * (n ? n : 1));
	if (keep == NULL || skip == NULL || flags == NULL) {
		free(keep);
		free(skip);
		free(flags);
		matrix_free(&r);
		return averr_set(err, "out of memory");
	}
	for (size_t i = 0; i < n; i++) {
		for (size_t j = 0; j < syn->cols; j++)
			MATRIX_AT(&r, i, j) = MATRIX_AT(syn, pad + n - 1 - i, j);
		flags[i] = rows->syn_pause[pad + n - 1 - i];
		flags[n + i] = rows->gap != NULL && rows->gap[pad + n - 1 - i];
	}
	gap_skips(flags + n, n, skip);
	rr.syn_pause = flags;
	rr.gap = flags + n;
	rr.skip = skip;
	/* The path's map is kept; the null's is thrown away. */
	memcpy(keep, scratch, syn->rows * sizeof *keep);
	rc = warp_path(&r, rec, 0, &rr, scratch, &null, err);
	memcpy(scratch, keep, syn->rows * sizeof *keep);
	free(keep);
	free(skip);
	free(flags);
	matrix_free(&r);
	if (rc != 0)
		return -1;
	*cost = null > 0 ? *cost / null : 1;
	return 0;
}

/* Synthetic time t (seconds) on the recording, through map (n frames). */
static double
carry(const double *map, size_t n, double t)
{
	double x = t * ALIGN_FPS;
	size_t i;

	if (x <= 0)
		return map[0] / ALIGN_FPS;
	i = (size_t)x;
	if (i + 1 >= n)
		return map[n - 1] / ALIGN_FPS;
	return (map[i] + (x - (double)i) * (map[i + 1] - map[i])) / ALIGN_FPS;
}

static int
is_pause(const char *ph)
{
	return ph[0] == '_';
}

/* The sounds of sp that are not pauses. */
static size_t
sounds_of(const struct synth_speech *sp)
{
	size_t n = 0;

	for (size_t p = 0; p < sp->nph; p++)
		n += !is_pause(sp->ph[p].name);
	return n;
}

/* Into ev[k], for each of the nw words w (in the text's order), the
 * first of sp's word events inside it (a number eSpeak NG says as
 * several words, "42", has several), or sp->nwords: one pass over the
 * events, each word found by halving. */
static void
own_events(const struct synth_speech *sp, const struct text_word *w,
    size_t nw, size_t *ev)
{
	for (size_t k = 0; k < nw; k++)
		ev[k] = sp->nwords;
	for (size_t x = 0; x < sp->nwords; x++) {
		size_t a = 0, b = nw, pos = sp->words[x].text_pos;

		/* The last word that starts at or before pos. */
		while (b - a > 1) {
			size_t c = a + (b - a) / 2;

			if (w[c].first <= pos)
				a = c;
			else
				b = c;
		}
		if (nw > 0 && pos >= w[a].first && pos <= w[a].last &&
		    ev[a] == sp->nwords)
			ev[a] = x;
	}
}

/* The start (samples) of the sound of sp in [from, to) that is as far
 * into their number as before is into total, or to when there is none
 * left: the sounds of a group's words in turn. */
static size_t
nth_sound(const struct synth_speech *sp, size_t from, size_t to,
    size_t before, size_t total)
{
	size_t n = 0, want, i = 0;

	for (size_t p = 0; p < sp->nph; p++)
		n += sp->ph[p].start >= from && sp->ph[p].start < to &&
		    !is_pause(sp->ph[p].name);
	want = (size_t)((double)n * (double)before / (double)total + 0.5);
	for (size_t p = 0; p < sp->nph; p++) {
		if (!(sp->ph[p].start >= from && sp->ph[p].start < to) ||
		    is_pause(sp->ph[p].name))
			continue;
		if (i++ == want)
			return sp->ph[p].start;
	}
	return to;
}

/*
 * Every transcript word eSpeak says on its own (each[k], the word spoken
 * alone, has a sound that is not a pause), and where each starts in the
 * text's speech sp (samples, in wstart): at the first word event inside
 * it; eSpeak reports one event for a group of words it says as one
 * ("to be", "z.B."), and the words of a group without an event of their
 * own share its sounds in proportion to their sounds spoken alone.
 */
static int
word_starts(const struct text_word *w, size_t nw,
    const struct synth_speech *sp, const struct synth_speech *each,
    const char *name, size_t *wstart, struct averr *err)
{
	size_t k = 0, *ev;

	for (k = 0; k < nw; k++)
		if (sounds_of(&each[k]) == 0)
			return averr_set(err, "%s: eSpeak NG does not say the "
			    "word '%.*s'", name, (int)(w[k].bytes > 60 ? 60 :
			    w[k].bytes), w[k].at);
	ev = malloc((nw ? nw : 1) * sizeof *ev);
	if (ev == NULL)
		return averr_set(err, "out of memory");
	own_events(sp, w, nw, ev);
	k = 0;
	while (k < nw) {
		size_t e = ev[k], g, end, from, to, next;
		size_t total = 0, before = 0;

		/* No event of its own: the group of the last event before. */
		if (e == sp->nwords)
			for (size_t x = 0; x < sp->nwords; x++)
				if (sp->words[x].text_pos < w[k].first)
					e = x;
		from = e < sp->nwords ? sp->words[e].start : 0;
		for (g = k + 1; g < nw; g++)
			if (ev[g] < sp->nwords)
				break;
		end = g;
		next = end < nw ? ev[end] : sp->nwords;
		to = next < sp->nwords ? sp->words[next].start : sp->n;
		if (to < from)
			to = from;
		for (g = k; g < end; g++)
			total += sounds_of(&each[g]);
		for (g = k; g < end; g++) {
			wstart[g] = g == k ? from : nth_sound(sp, from, to,
			    before, total);
			before += sounds_of(&each[g]);
		}
		k = end;
	}
	free(ev);
	return 0;
}

/* The result: phones and words carried onto the recording. */
static int
make_result(const struct synth_speech *sp, const double *map, size_t nmap,
    const struct text_word *w, size_t nw, const size_t *wstart,
    double rec_end, struct phonetic_result *out, struct averr *err)
{
	int ascend = 1;

	out->phones = calloc(sp->nph ? sp->nph : 1, sizeof *out->phones);
	out->words = calloc(nw ? nw : 1, sizeof *out->words);
	if (out->phones == NULL || out->words == NULL)
		return averr_set(err, "out of memory");
	for (size_t k = 1; k < nw; k++)
		if (wstart[k] < wstart[k - 1])
			ascend = 0;
	for (size_t k = 0; k < nw; k++) {
		out->words[k].start = carry(map, nmap, (double)wstart[k] /
		    sp->rate);
		out->words[k].text = strndup(w[k].at, w[k].bytes);
		if (out->words[k].text == NULL)
			return averr_set(err, "out of memory");
		out->nwords++;
	}
	for (size_t p = 0; p < sp->nph; p++) {
		struct phonetic_phone *ph = &out->phones[out->nphones];
		double t = carry(map, nmap, (double)sp->ph[p].start / sp->rate);

		snprintf(ph->name, sizeof ph->name, "%s", sp->ph[p].name);
		ph->start = t;
		ph->word = -1;
		/* The last word that starts at or before the phone: found by
		 * halving when the starts ascend, as they do. */
		if (!is_pause(ph->name) && ascend) {
			size_t a = 0, b = nw;

			while (a < b) {
				size_t c = a + (b - a) / 2;

				if (wstart[c] <= sp->ph[p].start)
					a = c + 1;
				else
					b = c;
			}
			ph->word = (int)a - 1;
		} else if (!is_pause(ph->name))
			for (size_t k = nw; k-- > 0;)
				if (sp->ph[p].start >= wstart[k]) {
					ph->word = (int)k;
					break;
				}
		if (out->nphones > 0)
			out->phones[out->nphones - 1].end = t;
		out->nphones++;
	}
	if (out->nphones > 0)
		out->phones[out->nphones - 1].end = rec_end;
	/* A word ends with its last phone. */
	for (size_t p = 0; p < out->nphones; p++)
		if (out->phones[p].word >= 0)
			out->words[out->phones[p].word].end =
			    out->phones[p].end;
	return 0;
}

/* The seconds of [start, end) in which sig is heard: 10 ms frames
 * louder than floor (RMS, full scale 1). */
static double
heard(const struct audio_signal *sig, double start, double end, double floor)
{
	double t, sum = 0;

	for (t = start; t < end; t += 0.01) {
		size_t i0 = (size_t)(t * sig->rate), i1 = (size_t)((t + 0.01 <
		    end ? t + 0.01 : end) * sig->rate);
		double ss = 0;

		if (i1 > sig->n)
			i1 = sig->n;
		if (i1 <= i0)
			break;
		for (size_t i = i0; i < i1; i++)
			ss += sig->x[i] * sig->x[i];
		if (sqrt(ss / (double)(i1 - i0)) > floor)
			sum += (double)(i1 - i0) / sig->rate;
	}
	return sum;
}

/*
 * Refuse an alignment whose words are stretched or squeezed past what a
 * speaker's rate explains: a word heard for far longer than eSpeak NG
 * says it, against the median word, stands for words missing from the
 * transcript; one squeezed to next to nothing, for words that are not
 * said. A word's time on the recording counts only where the recording
 * is heard (ALIGN_HEARD_DB under its loud frames), so a pause the
 * speaker makes is no stretch.
 */
static int
check_stretch(const struct synth_speech *sp, size_t pad,
    const struct audio_signal *sig, const struct text_word *w, size_t nw,
    const char *name, const struct phonetic_result *r, struct averr *err)
{
	double *sd = calloc(nw, sizeof *sd), *rd = calloc(nw, sizeof *rd);
	double *ratio = calloc(nw, sizeof *ratio), *fr, floor, med, rmed;
	double *raw = calloc(nw, sizeof *raw);
	size_t nr = 0, nf = (size_t)((double)sig->n / sig->rate * 100);
	int rc = 0;

	fr = calloc(nf ? nf : 1, sizeof *fr);
	if (sd == NULL || rd == NULL || ratio == NULL || fr == NULL ||
	    raw == NULL) {
		free(raw);
		free(sd);
		free(rd);
		free(ratio);
		free(fr);
		return averr_set(err, "out of memory");
	}
	/* The floor: ALIGN_HEARD_DB under the 95th percentile of the
	 * recording's 10 ms RMS. */
	for (size_t f = 0; f < nf; f++) {
		size_t i0 = (size_t)((double)f / 100 * sig->rate);
		size_t i1 = (size_t)((double)(f + 1) / 100 * sig->rate);
		double ss = 0;

		if (i1 > sig->n)
			i1 = sig->n;
		for (size_t i = i0; i < i1; i++)
			ss += sig->x[i] * sig->x[i];
		fr[f] = i1 > i0 ? sqrt(ss / (double)(i1 - i0)) : 0;
	}
	qsort(fr, nf, sizeof *fr, vec_cmp_double);
	/* ... and 10 dB over its quiet frames (the 10th percentile), the
	 * noise of a noisy recording. */
	floor = nf > 0 ? fr[(size_t)(0.95 * (double)(nf - 1))] *
	    pow(10, ALIGN_HEARD_DB / 20) : 0;
	if (nf > 0 && fr[(size_t)(0.1 * (double)(nf - 1))] * sqrt(10) > floor)
		floor = fr[(size_t)(0.1 * (double)(nf - 1))] * sqrt(10);
	for (size_t p = 0; p < sp->nph && p < r->nphones; p++) {
		int k = r->phones[p].word;
		double e = p + 1 < sp->nph ? (double)sp->ph[p + 1].start :
		    (double)(sp->n + pad);

		if (k < 0)
			continue;
		sd[k] += (e - (double)sp->ph[p].start) / sp->rate;
		rd[k] += heard(sig, r->phones[p].start, r->phones[p].end,
		    floor);
		raw[k] += r->phones[p].end - r->phones[p].start;
	}
	for (size_t k = 0; k < nw; k++)
		if (sd[k] > 0)
			fr[nr] = ratio[k] = rd[k] / sd[k], nr++;
	qsort(fr, nr, sizeof *fr, vec_cmp_double);
	med = nr > 0 ? fr[nr / 2] : 0;
	/* The same for the words' whole time, pauses and all. */
	nr = 0;
	for (size_t k = 0; k < nw; k++)
		if (sd[k] > 0)
			fr[nr++] = raw[k] / sd[k];
	qsort(fr, nr, sizeof *fr, vec_cmp_double);
	rmed = nr > 0 ? fr[nr / 2] : 0;
	/* Sound where the transcript has none: before its first word, in
	 * its pauses, after its last word. */
	for (size_t p = 0; rc == 0 && p <= r->nphones; p++) {
		double a = p == 0 ? 0 : r->phones[p - 1].start;
		double b = p == 0 ? (r->nphones > 0 ? r->phones[0].start : 0) :
		    r->phones[p - 1].end, h;
		int k;

		if (p > 0 && r->phones[p - 1].word >= 0)
			continue;
		h = heard(sig, a, b, floor);
		if (h <= ALIGN_MAX_UNSAID)
			continue;
		k = -1;
		for (size_t q = p; q-- > 0;)
			if (r->phones[q].word >= 0) {
				k = r->phones[q].word;
				break;
			}
		rc = averr_set(err, "%s: the transcript does not fit the "
		    "sound: %.1f s of sound %s '%.*s' has none of its words: "
		    "are words missing from the transcript?", name, h, k >= 0 ? "after" :
		    "before", (int)w[k >= 0 ? k : 0].bytes,
		    w[k >= 0 ? k : 0].at);
	}
	/* One sound of a word heard for as long: the sound after a
	 * transcript's last word, or before its first, goes to it. */
	for (size_t p = 0; rc == 0 && med > 0 && p < sp->nph &&
	    p < r->nphones; p++) {
		int k = r->phones[p].word;
		double e = p + 1 < sp->nph ? (double)sp->ph[p + 1].start :
		    (double)(sp->n + pad), h;

		if (k < 0)
			continue;
		h = heard(sig, r->phones[p].start, r->phones[p].end, floor);
		if (h - ALIGN_MAX_STRETCH * med * (e - (double)sp->ph[p].start) /
		    sp->rate > ALIGN_MAX_UNSAID)
			rc = averr_set(err, "%s: the transcript does not fit "
			    "the sound: the %s of '%.*s' would be heard for "
			    "%.1f s: are words missing from the transcript?",
			    name, r->phones[p].name, (int)w[k].bytes, w[k].at,
			    h);
	}
	for (size_t k = 0; rc == 0 && med > 0 && k < nw; k++) {
		if (rd[k] - ALIGN_WORD_STRETCH * med * sd[k] >
		    ALIGN_WORD_EXCESS || rd[k] - ALIGN_MAX_STRETCH * med *
		    sd[k] > ALIGN_WORD_EXCESS / 2)
			rc = averr_set(err, "%s: the transcript does not fit "
			    "the sound: '%.*s' would be heard for %.1f s, %.0f "
			    "times longer than the other words: are words "
			    "missing from the transcript?", name,
			    (int)w[k].bytes, w[k].at, rd[k], ratio[k] / med);
		else if (sd[k] > 0.15 && raw[k] / sd[k] < rmed /
		    ALIGN_MAX_STRETCH)
			rc = raw[k] * 1000 < 1 ? averr_set(err, "%s: the "
			    "transcript does not fit the sound: '%.*s' would "
			    "take no time: is it said?", name, (int)w[k].bytes,
			    w[k].at) : averr_set(err, "%s: the transcript "
			    "does not fit the sound: '%.*s' would take %.0f ms, "
			    "%.0f times shorter than the other words: is it "
			    "said?",
			    name, (int)w[k].bytes, w[k].at, 1000 * raw[k],
			    rmed * sd[k] / raw[k]);
	}
	free(raw);
	free(sd);
	free(rd);
	free(ratio);
	free(fr);
	return rc;
}

/* Whether a and b are the same sounds, their pauses left out. */
static int
same_sounds(const struct synth_speech *a, const struct synth_speech *b)
{
	size_t i = 0, j = 0;

	for (;;) {
		while (i < a->nph && is_pause(a->ph[i].name))
			i++;
		while (j < b->nph && is_pause(b->ph[j].name))
			j++;
		if (i == a->nph || j == b->nph)
			return i == a->nph && j == b->nph;
		if (strncmp(a->ph[i].name, b->ph[j].name,
		    sizeof a->ph[i].name) != 0)
			return 0;
		i++;
		j++;
	}
}

/*
 * The script of c, as far as telling a word's parts apart needs: Latin
 * (ASCII letters, the Latin and IPA blocks, the full-width forms),
 * Greek, Cyrillic, Armenian, Arabic, Ethiopic, kana, Hangul, else the
 * 128 code points c is among (each Indic script, Hebrew, Thai); 0 for
 * what belongs to any script (digits, joiners, combining marks, the
 * zero-width joiners, variation selectors, the kana length mark).
 */
static uint32_t
script_of(uint32_t c)
{
	static const struct {
		uint32_t lo, hi, script;
	} range[] = {
		{ '0', '9', 0 }, { 0x300, 0x36f, 0 }, { 0x1ab0, 0x1aff, 0 },
		{ 0x1dc0, 0x1dff, 0 }, { 0x200b, 0x200d, 0 },
		{ 0x2060, 0x2060, 0 }, { 0x20d0, 0x20ff, 0 },
		{ 0x30fc, 0x30fc, 0 }, { 0xfe00, 0xfe0f, 0 },
		{ 0, 0x7f, 1 }, { 0xc0, 0x2ff, 1 }, { 0x1e00, 0x1eff, 1 },
		{ 0xff21, 0xff5a, 1 },
		{ 0x370, 0x3ff, 2 }, { 0x1f00, 0x1fff, 2 },
		{ 0x400, 0x52f, 3 }, { 0x1c80, 0x1c8f, 3 },
		{ 0x3040, 0x30ff, 4 }, { 0x31f0, 0x31ff, 4 },
		{ 0xff65, 0xff9f, 4 },
		{ 0x1100, 0x11ff, 5 }, { 0x3130, 0x318f, 5 },
		{ 0xac00, 0xd7af, 5 },
		{ 0x530, 0x58f, 6 },
		{ 0x600, 0x6ff, 7 }, { 0x750, 0x77f, 7 }, { 0x8a0, 0x8ff, 7 },
		{ 0xfb50, 0xfdff, 7 }, { 0xfe70, 0xfeff, 7 },
		{ 0x1200, 0x139f, 8 }, { 0x2d80, 0x2ddf, 8 },
	};

	if (text_joins_words(c))
		return 0;
	for (size_t k = 0; k < sizeof range / sizeof range[0]; k++)
		if (c >= range[k].lo && c <= range[k].hi)
			return range[k].script;
	return 16 + (c >> 7);
}

/* A part of a transcript's word in one script: its word, bytes and
 * characters (joiners aside). */
struct text_part {
	size_t word;
	const char *at;
	size_t bytes, chars;
};

/* The parts of the nw words w, each word's runs of one script in turn
 * (a word in one script is one part); *out is malloc'd. */
static int
split_parts(const struct text_word *w, size_t nw, struct text_part **out,
    size_t *n, struct averr *err)
{
	size_t cap = nw + 1, k = 0, len;
	struct text_part *pt = malloc(cap * sizeof *pt);

	if (pt == NULL)
		return averr_set(err, "out of memory");
	for (size_t i = 0; i < nw; i++) {
		const unsigned char *p = (const unsigned char *)w[i].at;
		const unsigned char *end = p + w[i].bytes;
		uint32_t cur = 0;

		while (p < end) {
			uint32_t c = utf8_next(p, &len), sc = script_of(c);

			if (k == 0 || pt[k - 1].word != i || (sc != 0 &&
			    cur != 0 && sc != cur)) {
				if (VEC_GROW_FROM(pt, k + 1, cap, 16) != 0) {
					free(pt);
					return averr_set(err, "out of memory");
				}
				pt[k++] = (struct text_part){ i, (const char *)p,
				    0, 0 };
			}
			if (sc != 0)
				cur = sc;
			pt[k - 1].bytes += len;
			pt[k - 1].chars += !text_joins_words(c);
			p += len;
		}
	}
	*out = pt;
	*n = k;
	return 0;
}

/* Whether eSpeak NG reads the word spoken alone, each, in another
 * language from its first sound on ("(en)hello"). */
static int
starts_foreign(const struct synth_speech *each)
{
	return each->switches > 0 && each->switch_sounds == 0;
}

/*
 * What eSpeak NG makes of the words w, each spoken alone (each[k]) by
 * the voice of o, and of each part of a word in another script
 * ("Python" of "きょうはPythonです"), spoken alone too: a part it spells
 * as letter names, as its characters one at a time say them ("hello"
 * under ja, "привет" under el: in another language's names, or in more
 * than ALIGN_SPELL_SOUNDS sounds a character), or gives no sound, is
 * not said; a word it reads in another language from its first sound
 * ("hello" under ru) is foreign (Han characters aside, which
 * foreign_han tells). Fails with one line naming the first when more
 * than ALIGN_MAX_FOREIGN of the characters (joiners aside) are in
 * foreign words or parts not said, or more than ALIGN_MAX_UNSAID_CHARS
 * in parts not said; else warning (size bytes) says so when any part
 * is not said or more than ALIGN_WARN_FOREIGN of the characters are in
 * foreign words, and is left alone otherwise.
 */
static int
check_language(const struct text_word *w, size_t nw,
    const struct synth_speech *each, const struct align_opts *o,
    const char *name, char *warning, size_t size, struct averr *err)
{
	struct text_part *pt = NULL;
	struct synth_request *req = NULL;
	struct synth_speech *got = NULL;
	size_t np = 0, nreq = 0, *alone = NULL, *apart = NULL;
	size_t unsaid = 0, foreign = 0, fu = 0, ff = nw, at = 0, bytes = 0;
	size_t chars = 0, uchars = 0, fchars = 0;
	static const char skips[] = "skips", spells[] = "spells";
	const char *how = skips;
	char *buf = NULL, *bad = NULL, what[200] = "";
	int rc = -1, *mixed = NULL;

	if (split_parts(w, nw, &pt, &np, err) != 0)
		return -1;
	for (size_t k = 0; k < np; k++)
		bytes += 3 * pt[k].bytes + 2;
	req = calloc(2 * np + 1, sizeof *req);
	got = calloc(2 * np + 1, sizeof *got);
	alone = calloc(np + 1, sizeof *alone);
	apart = calloc(np + 1, sizeof *apart);
	mixed = calloc(nw + 1, sizeof *mixed);
	bad = calloc(nw + 1, sizeof *bad);
	buf = malloc(bytes + 1);
	if (req == NULL || got == NULL || alone == NULL || apart == NULL ||
	    mixed == NULL || bad == NULL || buf == NULL) {
		averr_set(err, "out of memory");
		goto out;
	}
	for (size_t k = 1; k < np; k++)
		if (pt[k].word == pt[k - 1].word)
			mixed[pt[k].word] = 1;
	/* Each part of a word in several scripts alone, and each part
	 * that may be spelled as its characters apart; nreq marks none. */
	for (size_t k = 0; k < np; k++) {
		const struct synth_speech *e = &each[pt[k].word];
		const unsigned char *p = (const unsigned char *)pt[k].at;
		size_t len;

		alone[k] = apart[k] = SIZE_MAX;
		if (w[pt[k].word].han || pt[k].chars == 0)
			continue;
		if (mixed[pt[k].word]) {
			req[nreq].text = buf + at;
			memcpy(buf + at, pt[k].at, pt[k].bytes);
			at += pt[k].bytes;
			buf[at++] = '\0';
			alone[k] = nreq++;
		} else if (pt[k].chars < 2 || !(starts_foreign(e) ||
		    sounds_of(e) > ALIGN_SPELL_SOUNDS * pt[k].chars))
			continue;
		if (pt[k].chars < 2)
			continue;
		req[nreq].text = buf + at;
		while (p < (const unsigned char *)pt[k].at + pt[k].bytes) {
			uint32_t c = utf8_next(p, &len);

			if (!text_joins_words(c)) {
				memcpy(buf + at, p, len);
				at += len;
				buf[at++] = ' ';
			}
			p += len;
		}
		buf[at++] = '\0';
		apart[k] = nreq++;
	}
	for (size_t j = 0; j < nreq; j++)
		req[j].voice = (struct synth_voice){ o->lang, o->rate_wpm > 0 ?
		    o->rate_wpm : ALIGN_RATE_WPM, 50 };
	if (synth_batch(req, nreq, got, err) != 0)
		goto out;
	for (size_t k = 0; k < np; k++) {
		const struct synth_speech *e = alone[k] != SIZE_MAX ?
		    &got[alone[k]] : &each[pt[k].word];
		const char *why = NULL;

		if (alone[k] != SIZE_MAX && sounds_of(e) == 0)
			why = skips;
		else if (apart[k] != SIZE_MAX && (starts_foreign(e) ||
		    sounds_of(e) > ALIGN_SPELL_SOUNDS * pt[k].chars) &&
		    same_sounds(e, &got[apart[k]]))
			why = spells;
		if (why == NULL)
			continue;
		uchars += pt[k].chars;
		if (bad[pt[k].word])
			continue;
		bad[pt[k].word] = 1;
		if (unsaid++ == 0) {
			fu = k;
			how = why;
		}
	}
	for (size_t k = 0; k < np; k++) {
		size_t i = pt[k].word;

		chars += pt[k].chars;
		if (bad[i] || w[i].han || mixed[i] || !starts_foreign(&each[i]))
			continue;
		fchars += pt[k].chars;
		if (foreign++ == 0)
			ff = i;
	}
	rc = 0;
	if (unsaid > 0) {
		const struct text_part *f = &pt[fu];
		const struct text_word *fw = &w[f->word];

		snprintf(what, sizeof what, "%s '%.*s'%s", how == skips ?
		    "skips" : "spells", (int)(f->bytes > 60 ? 60 : f->bytes),
		    f->at, how == skips ? "" : " as letter names");
		if (f->bytes != fw->bytes)
			snprintf(what + strlen(what), sizeof what -
			    strlen(what), " in '%.*s'", (int)(fw->bytes > 60 ?
			    60 : fw->bytes), fw->at);
	}
	if (uchars + fchars > ALIGN_MAX_FOREIGN * (double)chars ||
	    uchars > ALIGN_MAX_UNSAID_CHARS * (double)chars) {
		if (uchars >= fchars)
			rc = averr_set(err, "%s: eSpeak NG's voice %s does not "
			    "say %.0f%% of the transcript (it %s): its script "
			    "is not one the voice reads", name, o->lang, 100 *
			    (double)uchars / (double)chars, what);
		else
			rc = averr_set(err, "%s: eSpeak NG's voice %s reads "
			    "%zu of the %zu words in another language (%s, "
			    "the first '%.*s'): is the transcript in %s?",
			    name, o->lang, foreign, nw, each[ff].switch_lang,
			    (int)(w[ff].bytes > 60 ? 60 : w[ff].bytes),
			    w[ff].at, o->lang);
	} else if (unsaid > 0)
		snprintf(warning, size, "eSpeak NG's voice %s does not say %.0f%% "
		    "of the transcript (it %s): the track does not follow the "
		    "speech there", o->lang, 100 * (double)uchars /
		    (double)chars, what);
	else if (fchars > ALIGN_WARN_FOREIGN * (double)chars)
		snprintf(warning, size, "eSpeak NG's voice %s reads %zu of the "
		    "%zu words in another language (%s, the first '%.*s'): "
		    "the track follows that reading", o->lang, foreign, nw,
		    each[ff].switch_lang, (int)(w[ff].bytes > 60 ? 60 :
		    w[ff].bytes), w[ff].at);
out:
	for (size_t j = 0; got != NULL && j < nreq; j++)
		synth_speech_free(&got[j]);
	free(pt);
	free(req);
	free(got);
	free(alone);
	free(apart);
	free(mixed);
	free(bad);
	free(buf);
	return rc;
}

/* Into hint (size bytes), or "": why text reads as another language
 * of the Latin script than voice's (by the function words of each,
 * langguess_other), which eSpeak NG reads by the voice's rules and
 * tells nothing of. */
static void
other_language(const char *text, const char *voice, char *hint, size_t size)
{
	struct langguess g;
	char also[80] = "";

	hint[0] = '\0';
	if (!langguess_other(text, voice, &g))
		return;
	if (g.also.code != NULL)
		snprintf(also, sizeof also, " or %s (%s)", g.also.name,
		    g.also.code);
	snprintf(hint, size, "the transcript reads as %s (%s)%s, not %s "
	    "(%s): %zu of its %zu words are frequent in %s and not in %s "
	    "(%s), %zu the other way round: is --lang right?", g.other.name,
	    g.other.code, also, g.given.name, g.given.code, g.hits, g.words,
	    g.other.name, g.given.name, g.sample, g.given_hits);
}

/* Each of the n strings of line that is not "" as a line of
 * out->warnings. */
static int
add_warnings(struct phonetic_result *out, const char *const *line, size_t n,
    struct averr *err)
{
	for (size_t k = 0; k < n; k++)
		if (line[k][0] != '\0' && strlist_add(&out->warnings,
		    line[k]) != 0)
			return averr_set(err, "out of memory");
	return 0;
}

/* Into warning (size bytes), or "": how many of the Han characters of
 * w eSpeak NG, speaking each alone (each[k]), says partly in another
 * language: eSpeak NG 1.51's Mandarin says the tone number of many in
 * English ("xi3", "zi three"), and the alignment follows that. */
static void
foreign_han(const struct text_word *w, size_t nw,
    const struct synth_speech *each, const char *voice, char *warning,
    size_t size)
{
	size_t han = 0, foreign = 0, first = nw;

	for (size_t k = 0; k < nw; k++) {
		han += w[k].han;
		if (w[k].han && each[k].switches > 0) {
			foreign++;
			if (first == nw)
				first = k;
		}
	}
	warning[0] = '\0';
	if (foreign > 0)
		snprintf(warning, size, "eSpeak NG's voice %s says %zu of the "
		    "%zu Han characters partly in another language (the first "
		    "'%.*s'; its Mandarin says their tone numbers in "
		    "English): the track follows that speech", voice,
		    foreign, han, (int)w[first].bytes, w[first].at);
}

/* Whether voice is eSpeak NG's Japanese ("ja", "ja+f2", "jpx/ja",
 * "Japanese"). */
static int
is_japanese(const char *voice)
{
	size_t n = strcspn(voice, "+");

	return (n == 2 && strncasecmp(voice, "ja", 2) == 0) ||
	    (n >= 3 && strncasecmp(voice + n - 3, "/ja", 3) == 0) ||
	    (n == 8 && strncasecmp(voice, "japanese", 8) == 0);
}

/* The row of keep (n ascending frames) that is frame f, or n. */
static size_t
row_of_frame(const size_t *keep, size_t n, size_t f)
{
	size_t a = 0, b = n;

	while (a < b) {
		size_t c = a + (b - a) / 2;

		if (keep[c] < f)
			a = c + 1;
		else
			b = c;
	}
	return a < n && keep[a] == f ? a : n;
}

/*
 * The squeezed synthetic frames a (keep[r] the frame of row r, pause[r]
 * whether it is a pause) with ALIGN_PAUSE_FRAMES rows of silence
 * before the row of the first frame of each word but the first
 * (wstart, samples at rate) where eSpeak NG makes no pause: into out
 * (the caller's, matrix_free), and into *gap, *gpause, *skip and *real
 * (malloc'd) its rows that are such silence, those that are pauses,
 * the rows a path may come from past each run (gap_skips), and for
 * each row of a its row in out.
 */
static int
gap_rows(const struct matrix *a, const size_t *keep,
    const unsigned char *pause, const size_t *wstart, size_t nw,
    double rate, struct matrix *out, unsigned char **gap,
    unsigned char **gpause, size_t **skip, size_t **real, struct averr *err)
{
	size_t n = a->rows, extra = 0, i = 0;
	unsigned char *before = calloc(n ? n : 1, 1);
	int rc;

	*gap = *gpause = NULL;
	*skip = *real = NULL;
	if (before == NULL)
		return averr_set(err, "out of memory");
	for (size_t k = 1; k < nw; k++) {
		size_t r = row_of_frame(keep, n, (size_t)((double)wstart[k] /
		    rate * ALIGN_FPS));

		if (r < n && r > 0 && !pause[r] && !pause[r - 1] &&
		    !before[r]) {
			before[r] = 1;
			extra += ALIGN_PAUSE_FRAMES;
		}
	}
	*gap = calloc(n + extra + 1, 1);
	*gpause = calloc(n + extra + 1, 1);
	*skip = malloc((n + extra + 1) * sizeof **skip);
	*real = malloc((n ? n : 1) * sizeof **real);
	rc = *gap == NULL || *gpause == NULL || *skip == NULL ||
	    *real == NULL ? averr_set(err, "out of memory") :
	    matrix_init_work(out, n + extra, a->cols, err);
	if (rc != 0) {
		free(before);
		free(*gap);
		free(*gpause);
		free(*skip);
		free(*real);
		*gap = *gpause = NULL;
		*skip = *real = NULL;
		return -1;
	}
	for (size_t r = 0; r < n; r++) {
		for (size_t q = 0; before[r] && q < ALIGN_PAUSE_FRAMES; q++) {
			MATRIX_AT(out, i, 0) = ALIGN_SILENCE_C0;
			(*gap)[i] = (*gpause)[i] = 1;
			i++;
		}
		memcpy(&MATRIX_AT(out, i, 0), &MATRIX_AT(a, r, 0),
		    a->cols * sizeof(double));
		(*gpause)[i] = pause[r];
		(*real)[r] = i++;
	}
	gap_skips(*gap, out->rows, *skip);
	free(before);
	return 0;
}

/*
 * Warp the squeezed synthetic frames a onto the recording's b (rows
 * says which frames their rows are and which are pauses; pad the rows
 * of silence the path may skip at each end), with a pause it may make
 * at each boundary of the words (wstart, samples at rate; gap_rows),
 * ALIGN_GAP_COST a row, on a pause of the recording: cmap[r] the
 * recording frame row r of a goes with, *cost the path's over the
 * null's (null_cost), *cells the cells of the warp (for the settings).
 */
static int
warp_words(const struct matrix *a, const struct matrix *b, size_t pad,
    const size_t *akeep, struct warp_rows *rows, const size_t *wstart,
    size_t nw, double rate, double *cmap, double *cost, size_t *cells,
    struct averr *err)
{
	struct matrix g = { 0, 0, NULL };
	unsigned char *gap, *gpause;
	size_t *skip, *real;
	double *gmap = NULL;
	int rc;

	if (gap_rows(a, akeep, rows->syn_pause, wstart, nw, rate, &g, &gap,
	    &gpause, &skip, &real, err) != 0)
		return -1;
	rows->syn_pause = gpause;
	rows->gap = gap;
	rows->skip = skip;
	*cells = g.rows * b->rows;
	gmap = malloc((g.rows ? g.rows : 1) * sizeof *gmap);
	rc = gmap == NULL ? averr_set(err, "out of memory") : 0;
	if (rc == 0)
		rc = warp_path(&g, b, pad, rows, gmap, cost, err);
	if (rc == 0)
		rc = null_cost(&g, b, pad, rows, gmap, cost, err);
	for (size_t r = 0; rc == 0 && r < a->rows; r++)
		cmap[r] = gmap[real[r]];
	rows->gap = NULL;
	rows->skip = NULL;
	rows->syn_pause = NULL;
	free(gmap);
	free(gap);
	free(gpause);
	free(skip);
	free(real);
	matrix_free(&g);
	return rc;
}

int
align_dtw(const struct audio_signal *sig, const char *text,
    const struct align_opts *o, const char *name,
    struct phonetic_result *out, struct averr *err)
{
	struct synth_request *req = NULL;
	struct synth_speech *said = NULL, sp;
	char *words = NULL;
	struct audio_signal syn;
	struct matrix a = { 0, 0, NULL }, b = { 0, 0, NULL };
	struct matrix fa = { 0, 0, NULL }, fb = { 0, 0, NULL };
	struct text_word *w = NULL;
	size_t nw = 0, *wstart = NULL, *akeep = NULL, *bkeep = NULL;
	unsigned char *sa = NULL, *sb = NULL, *apause = NULL, *bpause = NULL;
	struct warp_rows rows;
	double *map = NULL, *cmap = NULL, cost = 0, *padded = NULL;
	size_t pad, padf, lead = 0, trail = 0, pad_rows, cells = 0;
	double max_cost = o->max_cost > 0 ? o->max_cost : ALIGN_MAX_COST;
	char han[AVERR_MAX] = "", lang_warning[AVERR_MAX] = "";
	char other[AVERR_MAX] = "";
	const char *lines[] = { han, lang_warning, other };
	int rc = -1;

	memset(out, 0, sizeof *out);
	if (split_words(text, &w, &nw, err) != 0)
		return -1;
	if (nw == 0) {
		free(w);
		return averr_set(err, "%s: the transcript has no words", name);
	}
	for (size_t k = 0; is_japanese(o->lang) && k < nw; k++)
		if (w[k].han) {
			averr_set(err, "%s: eSpeak NG's Japanese reads kana, "
			    "not kanji ('%.*s'): write the transcript in kana",
			    name, (int)w[k].bytes, w[k].at);
			free(w);
			return -1;
		}
	/* The text, then each word alone, in one synthesizer. */
	req = calloc(nw + 1, sizeof *req);
	said = calloc(nw + 1, sizeof *said);
	words = malloc(strlen(text) + nw + 1);
	wstart = calloc(nw, sizeof *wstart);
	if (req == NULL || said == NULL || words == NULL || wstart == NULL) {
		averr_set(err, "out of memory");
		goto out;
	}
	for (size_t k = 0, at = 0; k <= nw; k++) {
		req[k].voice.name = o->lang;
		req[k].voice.rate_wpm = o->rate_wpm > 0 ? o->rate_wpm :
		    ALIGN_RATE_WPM;
		req[k].voice.pitch = 50;
		if (k == 0) {
			req[k].text = text;
			continue;
		}
		memcpy(words + at, w[k - 1].at, w[k - 1].bytes);
		words[at + w[k - 1].bytes] = '\0';
		req[k].text = words + at;
		at += w[k - 1].bytes + 1;
	}
	if (synth_batch(req, nw + 1, said, err) != 0)
		goto out;
	/* Of each word alone only its phonemes are needed: a long take's
	 * words would hold as many samples as its speech. */
	for (size_t k = 1; k <= nw; k++) {
		free(said[k].x);
		said[k].x = NULL;
		said[k].n = 0;
	}
	sp = said[0];
	if (word_starts(w, nw, &sp, said + 1, name, wstart, err) != 0 ||
	    check_language(w, nw, said + 1, o, name, lang_warning,
	    sizeof lang_warning, err) != 0)
		goto out;
	other_language(text, o->lang, other, sizeof other);
	/* Silence before and after the synthetic speech, which eSpeak NG
	 * starts and ends almost at once: a recording's silence around
	 * its words pairs with it, not with the first and last sounds. */
	pad = (size_t)(ALIGN_PAD_S * sp.rate);
	padded = calloc(sp.n + 2 * pad, sizeof *padded);
	if (padded == NULL) {
		averr_set(err, "out of memory");
		goto out;
	}
	memcpy(padded + pad, sp.x, sp.n * sizeof *padded);
	free(said[0].x);
	said[0].x = NULL;
	for (size_t p = 0; p < sp.nph; p++)
		sp.ph[p].start += pad;
	for (size_t k = 0; k < nw; k++)
		wstart[k] += pad;
	padf = (size_t)(ALIGN_PAD_S * ALIGN_FPS);
	syn.rate = sp.rate;
	syn.n = sp.n + 2 * pad;
	syn.x = padded;
	if (align_cepstra(&syn, "the synthetic speech", &fa, &sa, err) != 0 ||
	    align_cepstra(sig, name, &fb, &sb, err) != 0 ||
	    squeeze_pauses(&fa, sa, &a, &akeep, err) != 0 ||
	    squeeze_pauses(&fb, sb, &b, &bkeep, err) != 0)
		goto out;
	free(padded);
	padded = NULL;
	/* The silence the path may skip: the squeezed frames of the
	 * silence around the speech, the padding and eSpeak NG's own. */
	while (lead < a.rows && sa[akeep[lead]])
		lead++;
	while (trail < a.rows && sa[akeep[a.rows - 1 - trail]])
		trail++;
	pad_rows = lead < trail ? lead : trail;
	if (pad_rows > padf)
		pad_rows = padf;
	map = malloc(fa.rows * sizeof *map);
	cmap = malloc(a.rows * sizeof *cmap);
	apause = malloc(a.rows);
	bpause = malloc(b.rows);
	if (map == NULL || cmap == NULL || apause == NULL || bpause == NULL) {
		averr_set(err, "out of memory");
		goto out;
	}
	for (size_t r = 0; r < a.rows; r++)
		apause[r] = sa[akeep[r]];
	for (size_t r = 0; r < b.rows; r++)
		bpause[r] = sb[bkeep[r]];
	rows = (struct warp_rows){ bkeep, apause, bpause, NULL, NULL };
	if (warp_words(&a, &b, pad_rows, akeep, &rows, wstart, nw, sp.rate,
	    cmap, &cost, &cells, err) != 0)
		goto out;
	unsqueeze_map(cmap, akeep, a.rows, fa.rows, map);
	if (cost > max_cost) {
		averr_set(err, "%s: the transcript does not fit the sound "
		    "(warping cost %.2f, more than %.2f)%s%s", name, cost,
		    max_cost, other[0] != '\0' ? "; " : "", other);
		goto out;
	}
	if (make_result(&sp, map, fa.rows, w, nw, wstart,
	    (double)sig->n / sig->rate, out, err) != 0)
		goto out;
	foreign_han(w, nw, said + 1, o->lang, han, sizeof han);
	if (add_warnings(out, lines, sizeof lines / sizeof lines[0],
	    err) != 0)
		goto out;
	if (check_stretch(&sp, pad, sig, w, nw, name, out, err) != 0)
		goto out;
	snprintf(out->settings, sizeof out->settings, "{\"aligner\": \"dtw\", "
	    "\"synthesizer\": \"eSpeak NG\", \"lang\": \"%s\", \"rate_wpm\": "
	    "%d, \"warp_fps\": %d, \"coeffs\": 13, \"cost\": %.4f, \"max_cost\": "
	    "%.4g}", o->lang, req[0].voice.rate_wpm, ALIGN_FPS, cost, max_cost);
	/* A long take says the band it was warped in. */
	if (cells > ALIGN_MAX_CELLS) {
		size_t len = strlen(out->settings);

		snprintf(out->settings + len - 1, sizeof out->settings - len + 1,
		    ", \"warp_band\": %d, \"warp_coarse_cells\": %zu}",
		    ALIGN_RADIUS, ALIGN_COARSE_CELLS);
	}
	rc = 0;
out:
	if (rc != 0)
		phonetic_result_free(out);
	free(map);
	free(cmap);
	free(padded);
	free(wstart);
	free(w);
	free(sa);
	free(sb);
	free(apause);
	free(bpause);
	free(akeep);
	free(bkeep);
	matrix_free(&a);
	matrix_free(&b);
	matrix_free(&fa);
	matrix_free(&fb);
	if (said != NULL)
		for (size_t k = 0; k <= nw; k++)
			synth_speech_free(&said[k]);
	free(said);
	free(req);
	free(words);
	return rc;
}

/* "name: line" as a line of all->warnings. */
static int
named_warning(struct phonetic_result *all, const char *name,
    const char *line, struct averr *err)
{
	char *s = malloc(strlen(name) + strlen(line) + 3);
	int rc;

	if (s == NULL)
		return averr_set(err, "out of memory");
	sprintf(s, "%s: %s", name, line);
	rc = strlist_add(&all->warnings, s) != 0 ?
	    averr_set(err, "out of memory") : 0;
	free(s);
	return rc;
}

int
align_signals(const struct audio_signal *sig, size_t n,
    const size_t *counts, const char *const *names, const char *const *texts,
    const struct align_opts *o, double fps, double scale,
    struct phonetic_result *all, struct matrix *track, struct averr *err)
{
	struct viseme_span *spans = NULL;
	size_t frames = 0, len, scap = 0;
	int rc;

	memset(all, 0, sizeof *all);
	for (size_t k = 0; k < n; k++) {
		struct phonetic_result r;

		if (texts == NULL || texts[k] == NULL) {
			free(spans);
			phonetic_result_free(all);
			return averr_set(err, "%s: --lang needs the words said "
			    "(--text or --text-file)", names[k]);
		}
		if (align_dtw(&sig[k], texts[k], o, names[k], &r, err) != 0) {
			free(spans);
			phonetic_result_free(all);
			return -1;
		}
		/* Each recording's vowels open by their loudness in it. */
		rc = VEC_GROW(spans, all->nphones + r.nphones, scap) != 0 ?
		    averr_set(err, "out of memory") : 0;
		for (size_t p = 0; rc == 0 && p < r.nphones; p++)
			spans[all->nphones + p] = (struct viseme_span){
			    r.phones[p].start, r.phones[p].end,
			    r.phones[p].name, 1.0 };
		if (rc == 0 && r.nphones > 0)
			rc = viseme_loudness(spans + all->nphones, r.nphones,
			    &sig[k], err);
		if (rc == 0)
			rc = phonetic_result_append(all, &r,
			    (double)frames / fps, err);
		if (rc == 0 && k == 0)
			memcpy(all->settings, r.settings, sizeof all->settings);
		for (size_t w = 0; rc == 0 && w < r.warnings.n; w++)
			rc = named_warning(all, names[k], r.warnings.v[w], err);
		phonetic_result_free(&r);
		if (rc != 0) {
			free(spans);
			phonetic_result_free(all);
			return -1;
		}
		frames += counts[k];
	}
	/* The same phones on the whole take's clock, names from all. */
	for (size_t k = 0; k < all->nphones; k++) {
		spans[k].start = all->phones[k].start;
		spans[k].end = all->phones[k].end;
		spans[k].phoneme = all->phones[k].name;
	}
	rc = viseme_track(spans, all->nphones, frames, fps, scale, track, err);
	free(spans);
	if (rc != 0) {
		phonetic_result_free(all);
		return -1;
	}
	len = strlen(all->settings);
	if (len > 0 && all->settings[len - 1] == '}')
		snprintf(all->settings + len - 1, sizeof all->settings - len + 1,
		    ", \"fps\": %g, \"scale\": %g, \"visemes\": \"avanim(5)\", "
		    "\"effort\": \"loudness\"}", fps, scale);
	return 0;
}
