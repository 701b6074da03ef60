/* mouth.c: the demo's neutral mouth, drawn by avanim, and its lip mesh. */
#include "config.h"

#include "mouth.h"

#include <math.h>
#include <stdint.h>
#include <stdlib.h>
#include <string.h>

/* The mouth's geometry, in 0-based pixels: the centre of the lip line,
 * half the mouth's width, and the lip contours as heights above and
 * below the lip line at u = (x - cx) / half, u in (-1, 1). */
static const double cx = MOUTH_WIDTH / 2.0;
static const double liney = 84.0;
static const double half = 76.0;

static const double PI = 3.14159265358979323846;

/* Outer edge of the upper lip: a Cupid's bow, highest at u = +-0.3. */
static double
upper_outer(double u)
{
	double bow = 3.0 * exp(-((fabs(u) - 0.28) / 0.14) *
	    ((fabs(u) - 0.28) / 0.14));

	return (23.0 + bow) * pow(1 - u * u, 0.75) *
	    (1 - 0.2 * exp(-(u / 0.11) * (u / 0.11)));
}

/* Outer edge of the lower lip. */
static double
lower_outer(double u)
{
	return 28.0 * pow(1 - u * u, 0.7);
}

/* The inner edges: the lips meet along a thin dark line. */
static double
upper_inner(double u)
{
	return 1.3 * (1 - u * u);
}

static double
lower_inner(double u)
{
	return 1.5 * (1 - u * u);
}

static double
sq(double v)
{
	return v * v;
}

/* The tone of the skin at (x, y), before the lips are laid on it. */
static double
skin_tone(double x, double y)
{
	double u = (x - cx) / half, cu = fabs(u) < 1 ? 1 - u * u : 0;
	double tone = 192 - 110 * sq((x - cx) / MOUTH_WIDTH) -
	    18 * (y / MOUTH_HEIGHT) - 8 * sq((y - liney) / MOUTH_HEIGHT);
	double top = liney - upper_outer(fabs(u) < 1 ? u : 0.999);
	double bottom = liney + lower_outer(fabs(u) < 1 ? u : 0.999);

	/* The philtrum: a groove above the middle of the upper lip between
	 * two soft ridges, fading upwards. */
	if (y < top) {
		double up = exp(-(top - y) / 22);

		tone += up * (6 * exp(-sq((fabs(x - cx) - 10) / 4)) -
		    10 * exp(-sq((x - cx) / 5.5)));
		/* The light rim along the edge of the upper lip. */
		tone += 10 * cu * exp(-sq((top - y) / 1.6));
	}
	/* The shadow under the lower lip, and the chin below it. */
	if (y > bottom && cu > 0) {
		double d = y - bottom;

		tone -= 48 * sqrt(cu) * exp(-d / 7);
		tone += 9 * exp(-sq((d - 40) / 16)) * sqrt(cu);
	}
	/* The corners of the mouth fold in. */
	for (int s = -1; s <= 1; s += 2) {
		double kx = cx + s * (half + 3);

		tone -= 38 * exp(-(sq((x - kx) / 6) + sq((y - liney) / 3.5)));
		tone -= 10 * exp(-(sq((x - kx) / 14) + sq((y - liney - 6) / 10)));
	}
	return tone;
}

/* The tone at (x, y): skin, an upper lip, the line between the lips, or
 * a lower lip. */
static double
mouth_tone(double x, double y)
{
	double u = (x - cx) / half;
	double yu, yiu, yil, yl, v, cu;

	if (fabs(u) >= 1)
		return skin_tone(x, y);
	cu = 1 - u * u;
	yu = liney - upper_outer(u);
	yiu = liney - upper_inner(u);
	yil = liney + lower_inner(u);
	yl = liney + lower_outer(u);
	if (y < yu || y > yl)
		return skin_tone(x, y);
	if (y >= yiu && y <= yil)
		return 22 + 40 * u * u;
	if (y < yiu) {
		v = (y - yu) / (yiu - yu);
		return 96 + 22 * sin(PI * v) * cu - 24 * v * v * v -
		    16 * (1 - cu);
	}
	v = (y - yil) / (yl - yil);
	return 108 + 58 * exp(-sq((v - 0.38) / 0.2)) * pow(cu, 1.5) -
	    30 * v * v * v - 30 * pow(1 - v, 8) - 16 * (1 - cu);
}

/* A fixed pattern of fine noise for the skin's texture, in [-1, 1]. */
static double
texture(int x, int y)
{
	uint32_t h = (uint32_t)x * 73856093u ^ (uint32_t)y * 19349663u;

	h ^= h >> 13;
	h *= 0x5bd1e995u;
	h ^= h >> 15;
	return (double)(h & 0xffff) / 32767.5 - 1;
}

int
mouth_draw(struct image *img, struct averr *err)
{
	enum { SS = 4 };	/* samples a side per pixel, for smooth edges */

	if (image_init(img, MOUTH_WIDTH, MOUTH_HEIGHT, 1, err) != 0)
		return -1;
	for (int y = 0; y < MOUTH_HEIGHT; y++) {
		for (int x = 0; x < MOUTH_WIDTH; x++) {
			double sum = 0, g;

			for (int j = 0; j < SS; j++)
				for (int i = 0; i < SS; i++)
					sum += mouth_tone(x + (i + 0.5) / SS -
					    0.5, y + (j + 0.5) / SS - 0.5);
			g = sum / (SS * SS) + 2.5 * texture(x, y);
			img->px[y * MOUTH_WIDTH + x] = (uint8_t)(g < 0 ? 0 :
			    g > 255 ? 255 : g + 0.5);
		}
	}
	return 0;
}

/* The triangles of the ECE417 mouth mesh (1-based vertex numbers), whose
 * topology the drawn mouth's mesh shares. */
static const int mouth_triangles[42][3] = {
	{ 12, 13, 1 }, { 12, 1, 2 }, { 20, 12, 2 }, { 20, 2, 3 },
	{ 21, 20, 3 }, { 3, 4, 21 }, { 4, 5, 21 }, { 22, 21, 5 },
	{ 6, 22, 5 }, { 6, 19, 22 }, { 6, 7, 19 }, { 7, 18, 19 },
	{ 7, 17, 18 }, { 7, 11, 17 }, { 11, 16, 17 }, { 11, 10, 16 },
	{ 10, 23, 16 }, { 10, 9, 23 }, { 9, 15, 23 }, { 9, 8, 15 },
	{ 1, 13, 14 }, { 8, 1, 14 }, { 14, 15, 8 }, { 1, 24, 2 },
	{ 24, 3, 2 }, { 24, 25, 3 }, { 25, 4, 3 }, { 25, 26, 4 },
	{ 26, 27, 4 }, { 27, 5, 4 }, { 27, 28, 5 }, { 28, 6, 5 },
	{ 28, 7, 6 }, { 1, 8, 29 }, { 8, 9, 29 }, { 29, 9, 30 },
	{ 9, 31, 30 }, { 9, 10, 31 }, { 31, 10, 32 }, { 11, 33, 7 },
	{ 10, 33, 11 }, { 32, 10, 33 },
};

int
mouth_mesh(struct mesh *m, struct averr *err)
{
	static const double outer_up[5] = { -0.70, -0.30, 0, 0.30, 0.70 };
	static const double outer_low[4] = { -0.62, -0.26, 0.26, 0.62 };
	static const double inner[5] = { -0.58, -0.29, 0, 0.29, 0.58 };
	const double right = MOUTH_WIDTH - 1, bottom = MOUTH_HEIGHT - 1;
	/* The fixed frame, vertices 12-23, on the image border. */
	const double frame[12][2] = {
		{ 0, 0 }, { 0, liney }, { 0, bottom }, { cx - 56, bottom },
		{ cx + 52, bottom }, { right, bottom }, { right, liney },
		{ right, 0 }, { cx - 62, 0 }, { cx, 0 }, { cx + 52, 0 },
		{ cx, bottom },
	};
	double *xy;

	memset(m, 0, sizeof *m);
	m->nverts = 33;
	m->ntris = 42;
	m->xy = calloc(66, sizeof *m->xy);
	m->tri = calloc(126, sizeof *m->tri);
	if (m->xy == NULL || m->tri == NULL) {
		mesh_free(m);
		return averr_set(err, "out of memory for a mesh");
	}
	xy = m->xy;
	/* 1 and 7: the corners. */
	xy[0] = cx - half;
	xy[1] = liney;
	xy[12] = cx + half;
	xy[13] = liney;
	for (int k = 0; k < 5; k++) {	/* 2-6: the outer upper lip */
		xy[2 * (1 + k)] = cx + half * outer_up[k];
		xy[2 * (1 + k) + 1] = liney - upper_outer(outer_up[k]);
	}
	for (int k = 0; k < 4; k++) {	/* 8-11: the outer lower lip */
		xy[2 * (7 + k)] = cx + half * outer_low[k];
		xy[2 * (7 + k) + 1] = liney + lower_outer(outer_low[k]);
	}
	for (int k = 0; k < 12; k++) {	/* 12-23: the fixed frame */
		xy[2 * (11 + k)] = frame[k][0];
		xy[2 * (11 + k) + 1] = frame[k][1];
	}
	for (int k = 0; k < 5; k++) {	/* 24-28 and 29-33: inner edges */
		xy[2 * (23 + k)] = cx + half * inner[k];
		xy[2 * (23 + k) + 1] = liney - upper_inner(inner[k]);
		xy[2 * (28 + k)] = cx + half * inner[k];
		xy[2 * (28 + k) + 1] = liney + lower_inner(inner[k]);
	}
	for (int t = 0; t < 42; t++)
		for (int c = 0; c < 3; c++)
			m->tri[3 * t + c] = mouth_triangles[t][c] - 1;
	return 0;
}

int
mouth_mesh_write(const struct mesh *m, FILE *fp)
{
	fprintf(fp, "%d\n", m->nverts);
	for (int v = 0; v < m->nverts; v++)
		fprintf(fp, "%.17g\t%.17g\n", m->xy[2 * v] + 1,
		    m->xy[2 * v + 1] + 1);
	fprintf(fp, "%d\n", m->ntris);
	for (int t = 0; t < m->ntris; t++)
		fprintf(fp, "%d\t%d\t%d\n", m->tri[3 * t] + 1,
		    m->tri[3 * t + 1] + 1, m->tri[3 * t + 2] + 1);
	return ferror(fp) ? -1 : 0;
}

void
mouth_inner_box(int *x0, int *ytop, int *x1, int *ybottom)
{
	*x0 = (int)(cx - 24);
	*x1 = (int)(cx + 24);
	*ytop = (int)(liney - 2);
	*ybottom = (int)(liney + 14);
}
