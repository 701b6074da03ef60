/* test-matfile.c: the ECE417 MAT-file goes into the store and reads back
 * bit-identical to what libmatio itself reads from the file. */
#include "config.h"

#include <math.h>
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include <cmocka.h>
#include <matio.h>

#include "featureset.h"
#include "matfile.h"
#include "store.h"
#include "store-set.h"

static char mat_path[4096];

/* Compare the stored frames x dims matrix with the file's dims x frames
 * matrix element by element, bit for bit. */
static void
assert_same_as_file(const struct matrix *m, matvar_t *v)
{
	const double *d = v->data;

	assert_int_equal(v->class_type, MAT_C_DOUBLE);
	assert_int_equal(m->rows, v->dims[1]);
	assert_int_equal(m->cols, v->dims[0]);
	for (size_t t = 0; t < m->rows; t++)
		for (size_t i = 0; i < m->cols; i++)
			if (memcmp(&MATRIX_AT(m, t, i),
			    &d[t * v->dims[0] + i], sizeof(double)) != 0)
				fail_msg("frame %zu value %zu differs", t, i);
}

static void
test_store_matches_matio(void **state)
{
	struct matfile_av av;
	struct featureset fs[3], back;
	struct store *st;
	struct averr err;
	char dir[] = "/tmp/avanim-mat.XXXXXX", db[128], cmd[160];
	static const char *const names[3] = { "m/train", "m/validate",
	    "m/test" };
	mat_t *mat;
	matvar_t *v, *field;

	(void)state;
	assert_non_null(mkdtemp(dir));
	snprintf(db, sizeof db, "%s/t.db", dir);
	assert_int_equal(matfile_read_av(mat_path, &av, &err), 0);
	/* DATA.md gives the thresholds to 8 decimals. */
	assert_true(fabs(av.silence[0] - -2.35628879) < 5e-9);
	assert_true(fabs(av.silence[1] - 0.37764942) < 5e-9);
	for (int k = 0; k < 3; k++) {
		featureset_init(&fs[k]);
		fs[k].name = strdup(names[k]);
		fs[k].fps = 30;
		fs[k].has_silence = 1;
		memcpy(fs[k].silence, av.silence, sizeof av.silence);
	}
	fs[0].audio = av.train_audio;
	fs[0].visual = av.train_visual;
	fs[1].audio = av.valid_audio;
	fs[1].visual = av.valid_visual;
	fs[2].audio = av.test_audio;
	assert_int_equal(store_open(&st, db, STORE_OPEN_CREATE, &err), 0);
	assert_int_equal(store_begin(st, &err), 0);
	for (int k = 0; k < 3; k++)
		assert_int_equal(store_set_put(st, &fs[k], 0, &err), 0);
	assert_int_equal(store_commit(st, &err), 0);

	mat = Mat_Open(mat_path, MAT_ACC_RDONLY);
	assert_non_null(mat);
	static const char *const vars[2] = { "av_train", "av_validate" };
	for (int k = 0; k < 2; k++) {
		assert_int_equal(store_set_get(st, names[k], &back, &err), 0);
		v = Mat_VarRead(mat, vars[k]);
		assert_non_null(v);
		field = Mat_VarGetStructFieldByName(v, "audio", 0);
		assert_same_as_file(&back.audio, field);
		field = Mat_VarGetStructFieldByName(v, "visual", 0);
		assert_same_as_file(&back.visual, field);
		Mat_VarFree(v);
		featureset_free(&back);
	}
	assert_int_equal(store_set_get(st, "m/test", &back, &err), 0);
	assert_int_equal(back.visual.rows, 0);
	v = Mat_VarRead(mat, "testAudio");
	assert_same_as_file(&back.audio, v);
	Mat_VarFree(v);
	featureset_free(&back);
	Mat_Close(mat);
	store_close(st);
	for (int k = 0; k < 3; k++)
		featureset_free(&fs[k]);
	snprintf(cmd, sizeof cmd, "rm -rf '%s'", dir);
	assert_int_equal(system(cmd), 0);
}

int
main(void)
{
	const struct CMUnitTest tests[] = {
		cmocka_unit_test(test_store_matches_matio),
	};
	const char *dir = getenv("ECE417_DIR");

	snprintf(mat_path, sizeof mat_path, "%s/ECE417_MP5_AV_Data.mat",
	    dir != NULL ? dir : "");
	if (dir == NULL || access(mat_path, R_OK) != 0) {
		printf("SKIP: the ECE417 data is not at %s\n", mat_path);
		return 77;
	}
	return cmocka_run_group_tests(tests, NULL, NULL);
}
