/* mkdata.c: writes the test inputs that need a library to make: MAT-files
 * good and bad (libmatio) and small PNGs.
 *
 *   mkdata mat KIND OUT.mat    KIND is one of the names in mat_kinds
 *   mkdata png W H CHANNELS OUT.png
 *   mkdata jpg W H CHANNELS OUT.jpg
 *   mkdata course DIR          DIR/made_course_av_data.mat, mouth.png, mouth.jpg, mesh.txt
 *
 * "course" is data shaped as the ECE417 set is (60 audio features of 12
 * cepstra in 5 frames of context, 3 visual, 30 frames a second, the ten
 * digits spoken 8 times for training and once each for validation and
 * test, as many frames as each ECE417 set, a silence model on the first
 * two features), made from a hidden
 * lip track that the cepstra depend on, so a mapping can be learned;
 * with the demo's drawn mouth and its mesh, shrunk to the course's
 * 130 x 79, as the face. The same bytes
 * every time.
 */
#include "config.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include <jpeglib.h>
#include <matio.h>

#include "image.h"
#include "mesh.h"
#include "mouth.h"
#include "rng.h"

#define FRAMES 40
#define DIMS 60

/* A deterministic dims x frames matrix with a speech pattern: frames
 * 5-14 and 25-34 are above the silence thresholds. */
static double *
audio_data(size_t dims, size_t frames)
{
	double *d = calloc(dims * frames, sizeof *d);

	for (size_t t = 0; t < frames; t++) {
		int speech = (t >= 5 && t < 15) || (t >= 25 && t < 35);

		for (size_t i = 0; i < dims; i++)
			d[t * dims + i] = (speech ? 1.0 : -4.0) +
			    0.01 * (double)((t * 7 + i * 3) % 11);
	}
	return d;
}

static double *
visual_data(size_t rows, size_t frames)
{
	double *d = calloc(rows * frames, sizeof *d);

	for (size_t k = 0; k < rows * frames; k++)
		d[k] = sin((double)k * 0.3);
	return d;
}

static matvar_t *
matrix_var(const char *name, size_t rows, size_t cols, double *data,
    enum matio_classes cls)
{
	size_t dims[2] = { rows, cols };
	matvar_t *v;

	/* matio copies the data; the copy goes with Mat_VarFree. */
	v = Mat_VarCreate(name, cls, cls == MAT_C_INT32 ? MAT_T_INT32 :
	    MAT_T_DOUBLE, 2, dims, data, 0);
	free(data);
	return v;
}

static matvar_t *
av_struct(const char *name, size_t arows, size_t frames, size_t vrows,
    size_t vframes, const char *visual_field)
{
	const char *fields[2] = { "audio", visual_field };
	size_t dims[2] = { 1, 1 };
	matvar_t *s = Mat_VarCreateStruct(name, 2, dims, fields, 2);

	Mat_VarSetStructFieldByName(s, "audio", 0, matrix_var("audio", arows,
	    frames, audio_data(arows, frames), MAT_C_DOUBLE));
	Mat_VarSetStructFieldByName(s, visual_field, 0, matrix_var(
	    visual_field, vrows, vframes, visual_data(vrows, vframes),
	    MAT_C_DOUBLE));
	return s;
}

/* Kind "zlib" writes every variable compressed, as MATLAB's -v7 does. */
static int compress_vars;

static void
write_var(mat_t *mat, matvar_t *v)
{
	Mat_VarWrite(mat, v, compress_vars ? MAT_COMPRESSION_ZLIB :
	    MAT_COMPRESSION_NONE);
	Mat_VarFree(v);
}

static int
write_mat(const char *kind, const char *out)
{
	/* Kind "v73" is the good file in MATLAB's -v7.3 format (HDF5), as
	 * libmatio writes it. */
	mat_t *mat = Mat_CreateVer(out, NULL, strcmp(kind, "v73") == 0 ?
	    MAT_FT_MAT73 : MAT_FT_MAT5);
	double *sil;
	int ok = 1;

	if (mat == NULL)
		return 1;
	if ((sil = malloc(3 * sizeof *sil)) == NULL) {
		Mat_Close(mat);
		return 1;
	}
	compress_vars = strcmp(kind, "zlib") == 0;
	sil[0] = -2.0;
	sil[1] = 0.5;
	sil[2] = 0.0;
	/* Kind "big": a training set of 390,000 frames (the benchmark of
	 * describing a long set). */
	size_t frames = strcmp(kind, "big") == 0 ? 390000 : FRAMES;

	if (strcmp(kind, "no-train") != 0)
		write_var(mat, av_struct("av_train", DIMS, frames,
		    strcmp(kind, "visual-rows") == 0 ? 4 : 3,
		    strcmp(kind, "frames-mismatch") == 0 ? frames - 1 : frames,
		    "visual"));
	if (strcmp(kind, "no-validate") != 0)
		write_var(mat, av_struct("av_validate",
		    strcmp(kind, "valid-dims") == 0 ? 59 : DIMS, 20, 3, 20,
		    strcmp(kind, "no-visual-field") == 0 ? "video" : "visual"));
	if (strcmp(kind, "test-int") == 0) {
		int32_t *d = calloc(DIMS * 10, sizeof *d);

		write_var(mat, matrix_var("testAudio", DIMS, 10, (double *)d,
		    MAT_C_INT32));
	} else if (strcmp(kind, "test-nan") == 0) {
		double *d = audio_data(DIMS, 10);

		d[17] = NAN;
		write_var(mat, matrix_var("testAudio", DIMS, 10, d,
		    MAT_C_DOUBLE));
	} else {
		write_var(mat, matrix_var("testAudio", DIMS, 10,
		    audio_data(DIMS, 10), MAT_C_DOUBLE));
	}
	if (strcmp(kind, "no-silence") != 0)
		write_var(mat, matrix_var("silenceModel", 1,
		    strcmp(kind, "silence-3") == 0 ? 3 : 2, sil, MAT_C_DOUBLE));
	else
		free(sil);
	Mat_Close(mat);
	return ok ? 0 : 1;
}

static int write_jpeg(const struct image *img, const char *out);

/* --- a course-shaped corpus ------------------------------------------ */

#define COURSE_PI 3.14159265358979323846
#define COURSE_CEPS 12
#define COURSE_CONTEXT 2	/* frames each side */
#define COURSE_MAX_FRAMES 8192

/* One set being made: frames x 12 cepstra and frames x 3 lip values. */
struct course_set {
	size_t n;
	double ceps[COURSE_MAX_FRAMES][COURSE_CEPS];
	double lips[COURSE_MAX_FRAMES][3];
};

/* Append one spoken digit d: a few frames of silence, then the digit's
 * lip gesture (its own opening, scaled and stretched per repetition),
 * with cepstra that follow the lips through a fixed mixing, plus noise. */
static void
course_utterance(struct course_set *cs, int d, struct rng *r)
{
	static const double open[10] = { 6, 4, 5, 3, 5, 9, 4, 6, 4, 9 };
	static const double wide[10] = { -3, 2, 4, 4, -2, 3, 2, 3, 1, 4 };
	size_t gap = 12 + (size_t)(rng_uniform(r) * 8);
	size_t len = 18 + (size_t)d + (size_t)(rng_uniform(r) * 8);
	double amp = rng_range(r, 0.8, 1.2);

	for (size_t k = 0; k < gap + len && cs->n < COURSE_MAX_FRAMES; k++) {
		double *c = cs->ceps[cs->n], *v = cs->lips[cs->n];
		int speech = k >= gap;
		double ph = speech ? (double)(k - gap) / (double)len : 0;
		double env = speech ? sin(COURSE_PI * ph) : 0;

		v[0] = amp * wide[d] * env;
		v[1] = -amp * 0.3 * open[d] * env * env;
		v[2] = amp * open[d] * env * (0.7 + 0.3 * sin(3 * COURSE_PI * ph));
		/* c0, c1: energy, which the silence model reads. */
		c[0] = speech ? 1.0 + env + 0.1 * rng_uniform(r) :
		    -4.0 + 0.3 * rng_uniform(r);
		c[1] = speech ? 0.8 + 0.2 * rng_uniform(r) :
		    -1.0 + 0.2 * rng_uniform(r);
		for (int i = 2; i < COURSE_CEPS; i++)
			c[i] = 0.08 * (v[0] * cos(i) + v[1] * sin(2.0 * i) +
			    v[2] * cos(0.7 * i)) + 0.15 * (d % 3 == i % 3) *
			    speech + 0.05 * (rng_uniform(r) - 0.5);
		cs->n++;
	}
}

/* The set as the MAT-file holds it: 60 x frames audio (the cepstra of
 * frames t-2 .. t+2, clamped at the ends), 3 x frames visual. */
static void
course_matrices(const struct course_set *cs, double **audio,
    double **visual)
{
	size_t n = cs->n, dims = COURSE_CEPS * (2 * COURSE_CONTEXT + 1);

	*audio = calloc(dims * n, sizeof **audio);
	*visual = calloc(3 * n, sizeof **visual);
	if (*audio == NULL || *visual == NULL)
		return;
	/* Column-major as MATLAB stores it: element (i, t) at t * rows + i. */
	for (size_t t = 0; t < n; t++) {
		for (int j = -COURSE_CONTEXT; j <= COURSE_CONTEXT; j++) {
			long u = (long)t + j;

			u = u < 0 ? 0 : u >= (long)n ? (long)n - 1 : u;
			for (int i = 0; i < COURSE_CEPS; i++)
				(*audio)[t * dims + (size_t)((j +
				    COURSE_CONTEXT) * COURSE_CEPS + i)] =
				    cs->ceps[u][i];
		}
		for (int i = 0; i < 3; i++)
			(*visual)[t * 3 + (size_t)i] = cs->lips[t][i];
	}
}

static matvar_t *
course_var(const char *name, size_t rows, size_t cols, double *data)
{
	size_t dims[2] = { rows, cols };
	matvar_t *v = Mat_VarCreate(name, MAT_C_DOUBLE, MAT_T_DOUBLE, 2, dims,
	    data, 0);

	free(data);
	return v;
}

/* Write the sets of reps repetitions of the ten digits as a struct with
 * audio and visual fields (or, without vname, the audio alone). */
static void
course_write(mat_t *mat, const char *name, int reps, size_t frames,
    int with_visual, struct rng *r)
{
	struct course_set *cs = calloc(1, sizeof *cs);
	size_t dims = COURSE_CEPS * (2 * COURSE_CONTEXT + 1);
	double *audio = NULL, *visual = NULL;

	if (cs == NULL)
		return;
	for (int k = 0; k < reps; k++)
		for (int d = 0; d < 10; d++)
			course_utterance(cs, (d + 1) % 10, r);
	/* Silence at the end, as a recording has, up to the ECE417 set's
	 * frame count. */
	for (; cs->n < frames && cs->n < COURSE_MAX_FRAMES; cs->n++) {
		cs->ceps[cs->n][0] = -4.0 + 0.3 * rng_uniform(r);
		cs->ceps[cs->n][1] = -1.0;
	}
	course_matrices(cs, &audio, &visual);
	if (with_visual) {
		const char *fields[2] = { "audio", "visual" };
		size_t one[2] = { 1, 1 };
		matvar_t *s = Mat_VarCreateStruct(name, 2, one, fields, 2);

		Mat_VarSetStructFieldByName(s, "audio", 0,
		    course_var("audio", dims, cs->n, audio));
		Mat_VarSetStructFieldByName(s, "visual", 0,
		    course_var("visual", 3, cs->n, visual));
		write_var(mat, s);
	} else {
		free(visual);
		write_var(mat, course_var(name, dims, cs->n, audio));
	}
	free(cs);
}

/* The course's face size, 130 x 79: the drawn mouth shrunk to it (each
 * pixel the mean of the drawn pixels it covers) and its mesh with it. */
#define COURSE_FACE_W 130
#define COURSE_FACE_H 79

static int
course_face(const struct image *big, struct mesh *m, struct image *out,
    struct averr *err)
{
	double sx = (double)big->width / COURSE_FACE_W;
	double sy = (double)big->height / COURSE_FACE_H;

	if (image_init(out, COURSE_FACE_W, COURSE_FACE_H, 1, err) != 0)
		return -1;
	for (int y = 0; y < COURSE_FACE_H; y++)
		for (int x = 0; x < COURSE_FACE_W; x++) {
			int x0 = (int)(x * sx), x1 = (int)((x + 1) * sx);
			int y0 = (int)(y * sy), y1 = (int)((y + 1) * sy);
			double sum = 0;
			int n = 0;

			for (int v = y0; v < y1 && v < big->height; v++)
				for (int u = x0; u < x1 && u < big->width; u++) {
					sum += big->px[v * big->width + u];
					n++;
				}
			out->px[y * COURSE_FACE_W + x] =
			    (uint8_t)(n ? sum / n + 0.5 : 0);
		}
	/* Border vertices stay on the border: scale 0 .. size-1. */
	for (int k = 0; k < m->nverts; k++) {
		m->xy[2 * k] *= (COURSE_FACE_W - 1.0) / (big->width - 1.0);
		m->xy[2 * k + 1] *= (COURSE_FACE_H - 1.0) /
		    (big->height - 1.0);
	}
	return 0;
}

static int
write_course(const char *dir)
{
	struct image small;
	char path[4096];
	struct rng r;
	struct image img;
	struct mesh m;
	struct averr err;
	mat_t *mat;
	double *sil = malloc(2 * sizeof *sil);
	FILE *fp;

	if (sil == NULL)
		return 1;
	rng_seed(&r, 417, 0);
	snprintf(path, sizeof path, "%s/made_course_av_data.mat", dir);
	if ((mat = Mat_CreateVer(path, NULL, MAT_FT_MAT5)) == NULL) {
		free(sil);
		return 1;
	}
	compress_vars = 0;
	course_write(mat, "av_train", 8, 3904, 1, &r);
	course_write(mat, "av_validate", 1, 480, 1, &r);
	course_write(mat, "testAudio", 1, 456, 0, &r);
	sil[0] = -1.5;
	sil[1] = 0.0;
	write_var(mat, course_var("silenceModel", 1, 2, sil));
	Mat_Close(mat);
	if (mouth_draw(&img, &err) != 0 || mouth_mesh(&m, &err) != 0 ||
	    course_face(&img, &m, &small, &err) != 0) {
		fprintf(stderr, "mkdata: %s\n", err.msg);
		return 1;
	}
	snprintf(path, sizeof path, "%s/mouth.png", dir);
	if (image_save_png(&small, path, 6, NULL, &err) != 0) {
		fprintf(stderr, "mkdata: %s\n", err.msg);
		return 1;
	}
	snprintf(path, sizeof path, "%s/mouth.jpg", dir);
	if (write_jpeg(&small, path) != 0)
		return 1;
	snprintf(path, sizeof path, "%s/mesh.txt", dir);
	if ((fp = fopen(path, "w")) == NULL)
		return 1;
	mouth_mesh_write(&m, fp);
	image_free(&img);
	image_free(&small);
	mesh_free(&m);
	return fclose(fp) == 0 ? 0 : 1;
}

static int
write_jpeg(const struct image *img, const char *out)
{
	struct jpeg_compress_struct c;
	struct jpeg_error_mgr jerr;
	FILE *fp = fopen(out, "wb");

	if (fp == NULL)
		return 1;
	c.err = jpeg_std_error(&jerr);
	jpeg_create_compress(&c);
	jpeg_stdio_dest(&c, fp);
	c.image_width = (JDIMENSION)img->width;
	c.image_height = (JDIMENSION)img->height;
	c.input_components = img->channels;
	c.in_color_space = img->channels == 1 ? JCS_GRAYSCALE : JCS_RGB;
	jpeg_set_defaults(&c);
	jpeg_set_quality(&c, 90, TRUE);
	jpeg_start_compress(&c, TRUE);
	while (c.next_scanline < c.image_height) {
		JSAMPROW row = img->px + (size_t)c.next_scanline *
		    (size_t)img->width * (size_t)img->channels;

		jpeg_write_scanlines(&c, &row, 1);
	}
	jpeg_finish_compress(&c);
	jpeg_destroy_compress(&c);
	return fclose(fp) == 0 ? 0 : 1;
}

int
main(int argc, char **argv)
{
	if (argc == 3 && strcmp(argv[1], "course") == 0)
		return write_course(argv[2]);
	if (argc == 4 && strcmp(argv[1], "mat") == 0)
		return write_mat(argv[2], argv[3]);
	if (argc == 6 && (strcmp(argv[1], "png") == 0 ||
	    strcmp(argv[1], "jpg") == 0)) {
		struct image img;
		struct averr err;

		if (image_init(&img, atoi(argv[2]), atoi(argv[3]),
		    atoi(argv[4]), &err) != 0) {
			fprintf(stderr, "mkdata: %s\n", err.msg);
			return 1;
		}
		for (size_t k = 0; k < (size_t)img.width * (size_t)img.height *
		    (size_t)img.channels; k++)
			img.px[k] = (uint8_t)(k * 13 % 251);
		if (strcmp(argv[1], "jpg") == 0) {
			int rc = write_jpeg(&img, argv[5]);

			image_free(&img);
			return rc;
		}
		if (image_save_png(&img, argv[5], 6, NULL, &err) != 0) {
			fprintf(stderr, "mkdata: %s\n", err.msg);
			return 1;
		}
		image_free(&img);
		return 0;
	}
	fprintf(stderr, "usage: mkdata mat KIND OUT | mkdata png|jpg W H C OUT\n");
	return 2;
}
