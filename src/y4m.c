/* y4m.c: YUV4MPEG2 video files (what ffmpeg and players read as .y4m). */
#include "config.h"

#include "y4m.h"

#include <errno.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

static int
gcd(int a, int b)
{
	while (b != 0) {
		int t = a % b;

		a = b;
		b = t;
	}
	return a;
}

void
y4m_rate(double fps, int *num, int *den)
{
	double ntsc = fps * 1.001;

	if (fabs(fps - round(fps)) < 1e-9) {
		*num = (int)round(fps);
		*den = 1;
	} else if (fabs(ntsc - round(ntsc)) < 1e-6) {
		*num = (int)round(ntsc) * 1000;
		*den = 1001;
	} else {
		int a = (int)round(fps * 1000), g = gcd(a, 1000);

		*num = a / g;
		*den = 1000 / g;
	}
}

int
y4m_rate_check(double fps, struct averr *err)
{
	int num, den;

	if (!(fps >= Y4M_FPS_MIN && fps <= Y4M_FPS_MAX))
		return averr_set(err, "%g fps is outside the rates a video is "
		    "made at (%g to %g frames a second)", fps, Y4M_FPS_MIN,
		    (double)Y4M_FPS_MAX);
	y4m_rate(fps, &num, &den);
	if (fabs((double)num / den - fps) > 1e-3 * fps)
		return averr_set(err, "%g fps cannot be written as a video's "
		    "rate (to 1/1000 of a frame a second)", fps);
	return 0;
}

/* BT.601 in studio range, in the usual 8-bit integer form. */
static inline int
luma(int r, int g, int b)
{
	return ((66 * r + 129 * g + 25 * b + 128) >> 8) + 16;
}

static inline int
chroma_b(int r, int g, int b)
{
	return ((-38 * r - 74 * g + 112 * b + 128) >> 8) + 128;
}

static inline int
chroma_r(int r, int g, int b)
{
	return ((112 * r - 94 * g - 18 * b + 128) >> 8) + 128;
}

int
y4m_open(struct y4m_writer *y, FILE *fp, const char *name, int width,
    int height, int channels, double fps, struct averr *err)
{
	size_t cw = ((size_t)width + 1) / 2, ch = ((size_t)height + 1) / 2;
	int num, den;

	memset(y, 0, sizeof *y);
	if (y4m_rate_check(fps, err) != 0)
		return averr_prefix(err, name);
	if (channels != 1 && channels != 3)
		return averr_set(err, "%s: %d channels (1 or 3)", name,
		    channels);
	y->planes = malloc((size_t)width * (size_t)height + 2 * cw * ch);
	if (y->planes == NULL)
		return averr_set(err, "%s: out of memory", name);
	y->fp = fp;
	y->name = name;
	y->width = width;
	y->height = height;
	y->channels = channels;
	if (channels == 1) {
		for (int v = 0; v < 256; v++)
			y->gray_luma[v] = (uint8_t)luma(v, v, v);
		memset(y->planes + (size_t)width * (size_t)height, 128,
		    2 * cw * ch);
	}
	y4m_rate(fps, &num, &den);
	if (fprintf(fp, "YUV4MPEG2 W%d H%d F%d:%d Ip A1:1 C420jpeg "
	    "XYSCSS=420JPEG\n", width, height, num, den) < 0) {
		y4m_close(y);
		return averr_set(err, "%s: %s", name, strerror(errno));
	}
	return 0;
}

/*
 * Gray: for R = G = B = v, luma() is ((220 v + 128) >> 8) + 16, which
 * 16-bit lanes hold (220 * 255 + 128 < 65536): 16 pixels at a time in
 * the vector extensions of GCC and Clang, the rest by the table. The
 * chroma planes hold 128 from y4m_open.
 */
typedef uint8_t gray_v8 __attribute__((vector_size(16)));
typedef uint16_t gray_v16 __attribute__((vector_size(32)));

static void
planes_gray(struct y4m_writer *y, const struct image *img)
{
	size_t n = (size_t)y->width * (size_t)y->height, i = 0;

	for (; i + 16 <= n; i += 16) {
		gray_v8 v;
		gray_v16 w;

		memcpy(&v, img->px + i, sizeof v);
		w = __builtin_convertvector(v, gray_v16);
		w = ((w * 220 + 128) >> 8) + 16;
		v = __builtin_convertvector(w, gray_v8);
		memcpy(y->planes + i, &v, sizeof v);
	}
	for (; i < n; i++)
		y->planes[i] = y->gray_luma[img->px[i]];
}

/* Any frame: Y per pixel, chroma from the means of 2 x 2 pixels. */
static void
planes_convert(struct y4m_writer *y, const struct image *img)
{
	int w = y->width, h = y->height, c = y->channels;
	size_t cw = ((size_t)w + 1) / 2, chh = ((size_t)h + 1) / 2;
	uint8_t *py = y->planes, *pu = py + (size_t)w * h, *pv = pu + cw * chh;

	for (size_t i = 0; i < (size_t)w * h; i++) {
		const uint8_t *p = img->px + i * c;

		py[i] = (uint8_t)(c == 1 ? luma(p[0], p[0], p[0]) :
		    luma(p[0], p[1], p[2]));
	}
	for (size_t by = 0; by < chh; by++)
		for (size_t bx = 0; bx < cw; bx++) {
			int sr = 0, sg = 0, sb = 0, n = 0;

			for (size_t yy = 2 * by; yy < 2 * by + 2 &&
			    yy < (size_t)h; yy++)
				for (size_t xx = 2 * bx; xx < 2 * bx + 2 &&
				    xx < (size_t)w; xx++) {
					const uint8_t *p = img->px +
					    (yy * w + xx) * c;

					sr += p[0];
					sg += p[c == 1 ? 0 : 1];
					sb += p[c == 1 ? 0 : 2];
					n++;
				}
			sr = (sr + n / 2) / n;
			sg = (sg + n / 2) / n;
			sb = (sb + n / 2) / n;
			pu[by * cw + bx] = (uint8_t)chroma_b(sr, sg, sb);
			pv[by * cw + bx] = (uint8_t)chroma_r(sr, sg, sb);
		}
}

int
y4m_write_frame(struct y4m_writer *y, const struct image *img,
    struct averr *err)
{
	int w = y->width, h = y->height, c = y->channels;
	size_t cw = ((size_t)w + 1) / 2, chh = ((size_t)h + 1) / 2;

	if (img->width != w || img->height != h || img->channels != c)
		return averr_set(err, "%s: frame %zu is %d x %d, the video "
		    "%d x %d", y->name, y->frames, img->width, img->height, w,
		    h);
	if (c == 1)
		planes_gray(y, img);
	else
		planes_convert(y, img);
	if (fputs("FRAME\n", y->fp) == EOF ||
	    fwrite(y->planes, 1, (size_t)w * h + 2 * cw * chh, y->fp) !=
	    (size_t)w * h + 2 * cw * chh)
		return averr_set(err, "%s: %s", y->name,
		    errno ? strerror(errno) : "write failed");
	y->frames++;
	return 0;
}

void
y4m_close(struct y4m_writer *y)
{
	free(y->planes);
	y->planes = NULL;
}
