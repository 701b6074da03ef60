/* mkdata.c: writes the test inputs that need a library to make: MAT-files
 * good and bad (libmatio) and small PNGs.
 *
 *   mkdata mat KIND OUT.mat    KIND is one of the names in mat_kinds
 *   mkdata png W H CHANNELS OUT.png
 *   mkdata jpg W H CHANNELS OUT.jpg
 *   mkdata mouth OUT.png OUT-mesh.txt   the demo's drawn mouth and mesh
 */
#include "config.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include <jpeglib.h>
#include <matio.h>

#include "image.h"
#include "mouth.h"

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
	mat_t *mat = Mat_CreateVer(out, NULL, MAT_FT_MAT5);
	double *sil = malloc(3 * sizeof *sil);
	int ok = 1;

	if (mat == NULL)
		return 1;
	compress_vars = strcmp(kind, "zlib") == 0;
	sil[0] = -2.0;
	sil[1] = 0.5;
	sil[2] = 0.0;
	if (strcmp(kind, "no-train") != 0)
		write_var(mat, av_struct("av_train", DIMS, FRAMES,
		    strcmp(kind, "visual-rows") == 0 ? 4 : 3,
		    strcmp(kind, "frames-mismatch") == 0 ? FRAMES - 1 : FRAMES,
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

/* The demo's drawn mouth as a PNG and its mesh as a mesh file. */
static int
write_mouth(const char *png, const char *meshfile)
{
	struct image img;
	struct mesh m;
	struct averr err;
	FILE *fp;
	int rc;

	if (mouth_draw(&img, &err) != 0 || mouth_mesh(&m, &err) != 0 ||
	    image_save_png(&img, png, 6, &err) != 0) {
		fprintf(stderr, "mkdata: %s\n", err.msg);
		return 1;
	}
	image_free(&img);
	if ((fp = fopen(meshfile, "w")) == NULL)
		return 1;
	rc = mouth_mesh_write(&m, fp) != 0;
	mesh_free(&m);
	return fclose(fp) != 0 || rc;
}

int
main(int argc, char **argv)
{
	if (argc == 4 && strcmp(argv[1], "mat") == 0)
		return write_mat(argv[2], argv[3]);
	if (argc == 4 && strcmp(argv[1], "mouth") == 0)
		return write_mouth(argv[2], argv[3]);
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
		if (image_save_png(&img, argv[5], 6, &err) != 0) {
			fprintf(stderr, "mkdata: %s\n", err.msg);
			return 1;
		}
		image_free(&img);
		return 0;
	}
	fprintf(stderr, "usage: mkdata mat KIND OUT | mkdata png|jpg W H C OUT | "
	    "mkdata mouth OUT.png MESH\n");
	return 2;
}
