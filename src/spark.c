/* spark.c: a sparkline: a series as one line of text. */
#include "config.h"

#include "spark.h"

#include <math.h>
#include <stdio.h>
#include <string.h>

/* The marks, lowest first: UTF-8 blocks and their ASCII stand-ins. */
static const char *const blocks[8] = {
	"\u2581", "\u2582", "\u2583", "\u2584", "\u2585", "\u2586", "\u2587",
	"\u2588"
};
static const char ascii[8] = { '_', '.', '-', '~', '=', '+', '*', '#' };

/* The mean of the values of v[a .. b-1] that are not NaN (NaN if none). */
static double
mean_of(const double *v, size_t a, size_t b)
{
	double sum = 0;
	size_t k = 0;

	for (size_t i = a; i < b; i++)
		if (!isnan(v[i]))
			sum += v[i], k++;
	return k ? sum / (double)k : NAN;
}

void
spark_line(const double *v, size_t n, int width, int unicode, char *buf,
    size_t size)
{
	double col[256], lo = INFINITY, hi = -INFINITY;
	size_t len = 0;
	int w = width < 256 ? width : 256;

	if (size == 0)
		return;
	buf[0] = '\0';
	if (n == 0 || w <= 0)
		return;
	if ((size_t)w > n)
		w = (int)n;
	for (int c = 0; c < w; c++) {
		col[c] = mean_of(v, n * (size_t)c / (size_t)w,
		    n * (size_t)(c + 1) / (size_t)w);
		if (!isnan(col[c])) {
			lo = fmin(lo, col[c]);
			hi = fmax(hi, col[c]);
		}
	}
	for (int c = 0; c < w; c++) {
		int k = 0;
		const char *mark;
		char one[2];

		if (isnan(col[c]))
			k = -1;
		else if (hi > lo)
			k = (int)lround((col[c] - lo) / (hi - lo) * 7);
		one[0] = k < 0 ? ' ' : ascii[k];
		one[1] = '\0';
		mark = k < 0 || !unicode ? one : blocks[k];
		if (len + strlen(mark) + 1 > size)
			break;
		memcpy(buf + len, mark, strlen(mark) + 1);
		len += strlen(mark);
	}
}
