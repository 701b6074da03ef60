/* matfile.c: reading the ECE417 MAT-file layout (libmatio). */
#include "config.h"

#include "matfile.h"

#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <string.h>

#include <matio.h>

#include "fileio.h"
#include "mat5check.h"
#include "libload.h"

static const char *
class_name(enum matio_classes c)
{
	switch (c) {
	case MAT_C_CELL: return "a cell array";
	case MAT_C_STRUCT: return "a struct";
	case MAT_C_CHAR: return "text";
	case MAT_C_SPARSE: return "sparse";
	case MAT_C_DOUBLE: return "double";
	case MAT_C_SINGLE: return "single";
	case MAT_C_INT8: case MAT_C_UINT8: case MAT_C_INT16:
	case MAT_C_UINT16: case MAT_C_INT32: case MAT_C_UINT32:
	case MAT_C_INT64: case MAT_C_UINT64: return "an integer type";
	case MAT_C_FUNCTION: return "a function handle";
	default: return "of an unknown type";
	}
}

/*
 * Check that v (named what) is a real 2-D double matrix of at most
 * MATRIX_MAX_ELEMS elements; rows/cols (0 = any) are the shape wanted.
 */
static int
check_double(const char *path, const char *what, const matvar_t *v,
    size_t rows, size_t cols, struct averr *err)
{
	if (v->class_type != MAT_C_DOUBLE || v->isComplex)
		return averr_set(err, "%s: variable '%s' is %s%s, expected a "
		    "real double matrix", path, what,
		    v->isComplex ? "complex " : "", class_name(v->class_type));
	if (v->rank != 2)
		return averr_set(err, "%s: variable '%s' has %d dimensions, "
		    "expected 2", path, what, v->rank);
	if (v->dims[0] != 0 && v->dims[1] > MATRIX_MAX_ELEMS / v->dims[0])
		return averr_set(err, "%s: variable '%s' claims %zu x %zu "
		    "elements, more than the limit of %zu", path, what,
		    v->dims[0], v->dims[1], MATRIX_MAX_ELEMS);
	if ((rows != 0 && v->dims[0] != rows) ||
	    (cols != 0 && v->dims[1] != cols)) {
		char want_r[32] = "N", want_c[32] = "N";

		if (rows != 0)
			snprintf(want_r, sizeof want_r, "%zu", rows);
		if (cols != 0)
			snprintf(want_c, sizeof want_c, "%zu", cols);
		return averr_set(err, "%s: variable '%s' is %zu x %zu, "
		    "expected %s x %s", path, what, v->dims[0], v->dims[1],
		    want_r, want_c);
	}
	if (v->dims[0] == 0 || v->dims[1] == 0)
		return averr_set(err, "%s: variable '%s' is empty", path, what);
	if (v->data == NULL)
		return averr_set(err, "%s: variable '%s' has no data (the file "
		    "is damaged)", path, what);
	return 0;
}

/* Copy a dims[0] x dims[1] column-major MATLAB matrix, transposed, into
 * a dims[1] x dims[0] row-major matrix (one row per MATLAB column). */
static int
transpose_in(const char *path, const char *what, const matvar_t *v,
    struct matrix *m, struct averr *err)
{
	const double *src = v->data;
	size_t r = v->dims[0], c = v->dims[1];

	if (v->nbytes / 8 < r * c)
		return averr_set(err, "%s: variable '%s' is truncated", path,
		    what);
	if (matrix_init(m, c, r, err) != 0)
		return averr_prefix(err, path);
	for (size_t j = 0; j < c; j++)
		for (size_t i = 0; i < r; i++)
			MATRIX_AT(m, j, i) = src[j * r + i];
	if (!matrix_all_finite(m, &r, &c)) {
		matrix_free(m);
		return averr_set(err, "%s: variable '%s' has a NaN or infinite "
		    "value (frame %zu, row %zu)", path, what, r + 1, c + 1);
	}
	return 0;
}

/* Read the header of name first, refuse what is too large, then read it. */
static matvar_t *
read_var(mat_t *mat, const char *path, const char *name, struct averr *err)
{
	matvar_t *info, *v;

	info = Mat_VarReadInfo(mat, name);
	if (info == NULL) {
		averr_set(err, "%s: variable '%s' missing", path, name);
		return NULL;
	}
	/* A struct's fields are checked one by one after reading; a plain
	 * matrix is checked here, before its data is read. */
	if (info->class_type != MAT_C_STRUCT &&
	    info->rank == 2 && info->dims[0] != 0 &&
	    info->dims[1] > MATRIX_MAX_ELEMS / info->dims[0]) {
		averr_set(err, "%s: variable '%s' claims %zu x %zu elements, "
		    "more than the limit of %zu", path, name, info->dims[0],
		    info->dims[1], MATRIX_MAX_ELEMS);
		Mat_VarFree(info);
		return NULL;
	}
	Mat_VarFree(info);
	v = Mat_VarRead(mat, name);
	if (v == NULL)
		averr_set(err, "%s: variable '%s' cannot be read (the file is "
		    "truncated or damaged)", path, name);
	return v;
}

/* Read struct variable name with fields audio and visual. */
static int
read_av_struct(mat_t *mat, const char *path, const char *name,
    struct matrix *audio, struct matrix *visual, size_t audio_rows,
    struct averr *err)
{
	char what[64];
	matvar_t *v, *fa, *fv;
	int rc = -1;

	v = read_var(mat, path, name, err);
	if (v == NULL)
		return -1;
	if (v->class_type != MAT_C_STRUCT) {
		averr_set(err, "%s: variable '%s' is %s, expected a struct "
		    "with fields audio and visual", path, name,
		    class_name(v->class_type));
		goto out;
	}
	fa = Mat_VarGetStructFieldByName(v, "audio", 0);
	fv = Mat_VarGetStructFieldByName(v, "visual", 0);
	if (fa == NULL || fv == NULL) {
		averr_set(err, "%s: variable '%s' has no field '%s'", path,
		    name, fa == NULL ? "audio" : "visual");
		goto out;
	}
	snprintf(what, sizeof what, "%s.audio", name);
	if (check_double(path, what, fa, audio_rows, 0, err) != 0)
		goto out;
	if (fa->dims[0] < 2) {
		averr_set(err, "%s: variable '%s' has %zu values a frame, "
		    "expected at least 2", path, what, fa->dims[0]);
		goto out;
	}
	if (transpose_in(path, what, fa, audio, err) != 0)
		goto out;
	snprintf(what, sizeof what, "%s.visual", name);
	if (check_double(path, what, fv, 3, fa->dims[1], err) != 0 ||
	    transpose_in(path, what, fv, visual, err) != 0) {
		matrix_free(audio);
		goto out;
	}
	rc = 0;
out:
	Mat_VarFree(v);
	return rc;
}

static int
read_av(mat_t *mat, const char *path, struct matfile_av *out,
    struct averr *err)
{
	matvar_t *v;
	const double *s;

	if (read_av_struct(mat, path, "av_train", &out->train_audio,
	    &out->train_visual, 0, err) != 0)
		return -1;
	if (read_av_struct(mat, path, "av_validate", &out->valid_audio,
	    &out->valid_visual, out->train_audio.cols, err) != 0)
		return -1;
	v = read_var(mat, path, "testAudio", err);
	if (v == NULL)
		return -1;
	if (check_double(path, "testAudio", v, out->train_audio.cols, 0,
	    err) != 0 || transpose_in(path, "testAudio", v, &out->test_audio,
	    err) != 0) {
		Mat_VarFree(v);
		return -1;
	}
	Mat_VarFree(v);
	v = read_var(mat, path, "silenceModel", err);
	if (v == NULL)
		return -1;
	if (check_double(path, "silenceModel", v, 0, 0, err) != 0 ||
	    v->dims[0] * v->dims[1] != 2 || v->nbytes < 16) {
		if (err != NULL && v->class_type == MAT_C_DOUBLE &&
		    v->rank == 2 && v->data != NULL)
			averr_set(err, "%s: variable 'silenceModel' is %zu x "
			    "%zu, expected 2 thresholds", path, v->dims[0],
			    v->dims[1]);
		Mat_VarFree(v);
		return -1;
	}
	s = v->data;
	out->silence[0] = s[0];
	out->silence[1] = s[1];
	Mat_VarFree(v);
	if (!isfinite(out->silence[0]) || !isfinite(out->silence[1]))
		return averr_set(err, "%s: variable 'silenceModel' is not "
		    "finite", path);
	return 0;
}

/* Check the file's layout before libmatio reads it (see mat5check.h). */
static int
check_layout(const char *path, struct averr *err)
{
	struct filebuf buf;
	int rc;

	if (filebuf_read(&buf, path, FILE_MAX_BYTES, err) != 0)
		return -1;
	rc = mat5_check((const unsigned char *)buf.data, buf.size, path, err);
	filebuf_free(&buf);
	return rc;
}

/* libmatio prints its own complaints to stderr; avanim prints one line
 * of its own instead. */
static void
quiet_logger(int level, char *message)
{
	(void)level;
	(void)message;
}

int
matfile_read_av(const char *path, struct matfile_av *out, struct averr *err)
{
	mat_t *mat;
	int rc;

	memset(out, 0, sizeof *out);
	if (check_layout(path, err) != 0 || libload_matio(err) != 0)
		return -1;
	Mat_LogInitFunc("avanim", quiet_logger);
	mat = Mat_Open(path, MAT_ACC_RDONLY);
	if (mat == NULL)
		return averr_set(err, "%s: not a readable MAT-file", path);
	rc = read_av(mat, path, out, err);
	Mat_Close(mat);
	if (rc != 0)
		matfile_free(out);
	return rc;
}

void
matfile_free(struct matfile_av *av)
{
	matrix_free(&av->train_audio);
	matrix_free(&av->train_visual);
	matrix_free(&av->valid_audio);
	matrix_free(&av->valid_visual);
	matrix_free(&av->test_audio);
}
