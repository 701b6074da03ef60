/* test-store.c: the store: schema, sets, faces, names, rollback. */
#include "config.h"

#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include <cmocka.h>
#include <sqlite3.h>

#include "featureset.h"
#include "store.h"
#include "store-face.h"
#include "store-set.h"
#include "strbuf.h"

struct fixture {
	char dir[64];
	char path[128];
	struct store *st;
};

static int
setup(void **state)
{
	struct fixture *fx = calloc(1, sizeof *fx);
	struct averr err;

	snprintf(fx->dir, sizeof fx->dir, "/tmp/avanim-store.XXXXXX");
	if (mkdtemp(fx->dir) == NULL)
		return -1;
	snprintf(fx->path, sizeof fx->path, "%s/t.db", fx->dir);
	if (store_open(&fx->st, fx->path, STORE_OPEN_CREATE, &err) != 0) {
		fprintf(stderr, "%s\n", err.msg);
		return -1;
	}
	*state = fx;
	return 0;
}

static int
teardown(void **state)
{
	struct fixture *fx = *state;
	char cmd[200];

	store_close(fx->st);
	snprintf(cmd, sizeof cmd, "rm -rf '%s'", fx->dir);
	if (system(cmd) != 0)
		return -1;
	free(fx);
	return 0;
}

/* A small set with known values and a silence model: frames 0 and 3 are
 * silent, and the one-frame gap at 3 is merged, so one utterance 1-5. */
static void
make_set(struct featureset *fs, const char *name)
{
	struct averr err;

	featureset_init(fs);
	fs->name = strdup(name);
	assert_int_equal(matrix_init(&fs->audio, 6, 2, &err), 0);
	assert_int_equal(matrix_init(&fs->visual, 6, 3, &err), 0);
	for (int t = 0; t < 6; t++) {
		MATRIX_AT(&fs->audio, t, 0) = t % 3 == 0 ? -5 : 1 + t * 0.1;
		MATRIX_AT(&fs->audio, t, 1) = 1.0 / (t + 1);
		for (int d = 0; d < 3; d++)
			MATRIX_AT(&fs->visual, t, d) = t - d * 0.25;
	}
	fs->fps = 30;
	fs->has_silence = 1;
	fs->silence[0] = -2.35628879;
	fs->silence[1] = 0.1;
	fs->source = strdup("made.csv");
	strcpy(fs->sha256, "ab");
	assert_int_equal(featureset_segment_default(fs, &err), 0);
}

static void
test_schema_version(void **state)
{
	struct fixture *fx = *state;
	sqlite3 *db;
	sqlite3_stmt *stmt;

	assert_int_equal(sqlite3_open(fx->path, &db), SQLITE_OK);
	sqlite3_prepare_v2(db, "PRAGMA user_version", -1, &stmt, NULL);
	assert_int_equal(sqlite3_step(stmt), SQLITE_ROW);
	assert_int_equal(sqlite3_column_int(stmt, 0), store_schema_version());
	sqlite3_finalize(stmt);
	sqlite3_prepare_v2(db, "PRAGMA journal_mode", -1, &stmt, NULL);
	assert_int_equal(sqlite3_step(stmt), SQLITE_ROW);
	assert_string_equal((const char *)sqlite3_column_text(stmt, 0), "wal");
	sqlite3_finalize(stmt);
	sqlite3_close(db);
}

static void
test_newer_schema_refused(void **state)
{
	struct fixture *fx = *state;
	struct store *st;
	struct averr err;
	sqlite3 *db;

	assert_int_equal(sqlite3_open(fx->path, &db), SQLITE_OK);
	sqlite3_exec(db, "PRAGMA user_version = 99", NULL, NULL, NULL);
	sqlite3_close(db);
	assert_int_equal(store_open(&st, fx->path, STORE_OPEN_EXISTING, &err),
	    -1);
	assert_non_null(strstr(err.msg, "newer"));
}

static void
test_set_round_trip(void **state)
{
	struct fixture *fx = *state;
	struct featureset fs, back;
	struct averr err;

	make_set(&fs, "s/one");
	assert_int_equal(fs.nsegs, 1);
	assert_int_equal(store_begin(fx->st, &err), 0);
	assert_int_equal(store_set_put(fx->st, &fs, 0, &err), 0);
	assert_int_equal(store_commit(fx->st, &err), 0);
	assert_int_equal(store_set_get(fx->st, "s/one", &back, &err), 0);
	assert_int_equal(back.audio.rows, 6);
	assert_int_equal(back.audio.cols, 2);
	assert_memory_equal(back.audio.data, fs.audio.data, 12 * sizeof(double));
	assert_memory_equal(back.visual.data, fs.visual.data,
	    18 * sizeof(double));
	assert_true(back.silence[0] == fs.silence[0]);
	assert_int_equal(back.nsegs, 1);
	assert_int_equal(back.segs[0].first, 1);
	assert_int_equal(back.segs[0].last, 5);
	assert_string_equal(back.source, "made.csv");
	featureset_free(&back);
	featureset_free(&fs);
}

static void
test_duplicate_and_replace(void **state)
{
	struct fixture *fx = *state;
	struct featureset fs;
	struct averr err;

	make_set(&fs, "dup");
	assert_int_equal(store_begin(fx->st, &err), 0);
	assert_int_equal(store_set_put(fx->st, &fs, 0, &err), 0);
	assert_int_equal(store_set_put(fx->st, &fs, 0, &err), -1);
	assert_non_null(strstr(err.msg, "already imported"));
	strcpy(fs.sha256, "cd");
	assert_int_equal(store_set_put(fx->st, &fs, 0, &err), -1);
	assert_non_null(strstr(err.msg, "exists already"));
	assert_int_equal(store_set_put(fx->st, &fs, 1, &err), 0);
	assert_int_equal(store_commit(fx->st, &err), 0);
	featureset_free(&fs);
}

static void
test_rollback_leaves_nothing(void **state)
{
	struct fixture *fx = *state;
	struct featureset fs;
	struct averr err;
	char *before, *after;

	assert_int_equal(store_dump(fx->st, &before, &err), 0);
	make_set(&fs, "gone");
	assert_int_equal(store_begin(fx->st, &err), 0);
	assert_int_equal(store_set_put(fx->st, &fs, 0, &err), 0);
	store_rollback(fx->st);
	assert_int_equal(store_set_exists(fx->st, "gone", &err), 0);
	assert_int_equal(store_dump(fx->st, &after, &err), 0);
	assert_string_equal(before, after);
	free(before);
	free(after);
	featureset_free(&fs);
}

static void
test_resolve_and_delete(void **state)
{
	struct fixture *fx = *state;
	struct featureset fs;
	struct face f;
	struct averr err;
	enum store_kind kind;
	int64_t id;
	static const char mesh[] = "3\n1 1\n4 1\n1 4\n1\n1 2 3\n";

	make_set(&fs, "both");
	face_init(&f);
	f.name = strdup("both");
	assert_int_equal(image_init(&f.image, 5, 5, 1, &err), 0);
	assert_int_equal(mesh_parse(&f.mesh, mesh, strlen(mesh), "m", &err), 0);
	f.rig = strdup("file");
	assert_int_equal(store_begin(fx->st, &err), 0);
	assert_int_equal(store_set_put(fx->st, &fs, 0, &err), 0);
	assert_int_equal(store_face_put(fx->st, &f, 0, &err), 0);
	assert_int_equal(store_commit(fx->st, &err), 0);
	assert_int_equal(store_resolve(fx->st, "both", &kind, &id, &err), -1);
	assert_non_null(strstr(err.msg, "say set:both or face:both"));
	assert_int_equal(store_resolve(fx->st, "face:both", &kind, &id, &err),
	    0);
	assert_int_equal(kind, STORE_FACE);
	assert_int_equal(store_begin(fx->st, &err), 0);
	assert_int_equal(store_delete(fx->st, kind, id, &err), 0);
	assert_int_equal(store_commit(fx->st, &err), 0);
	assert_int_equal(store_resolve(fx->st, "both", &kind, &id, &err), 0);
	assert_int_equal(kind, STORE_SET);
	assert_int_equal(store_resolve(fx->st, "nothing", &kind, &id, &err),
	    -1);
	featureset_free(&fs);
	face_free(&f);
}

static void
test_face_round_trip(void **state)
{
	struct fixture *fx = *state;
	struct face f, back;
	struct averr err;
	static const char mesh[] = "4\n1 1\n8 1\n8 6\n1 6\n2\n1 2 3\n1 3 4\n";

	face_init(&f);
	f.name = strdup("sq");
	assert_int_equal(image_init(&f.image, 8, 6, 3, &err), 0);
	for (int k = 0; k < 8 * 6 * 3; k++)
		f.image.px[k] = (uint8_t)(k * 7);
	assert_int_equal(mesh_parse(&f.mesh, mesh, strlen(mesh), "m", &err), 0);
	f.rig = strdup("ece417");
	assert_int_equal(store_begin(fx->st, &err), 0);
	assert_int_equal(store_face_put(fx->st, &f, 0, &err), 0);
	assert_int_equal(store_commit(fx->st, &err), 0);
	assert_int_equal(store_face_get(fx->st, "sq", &back, &err), 0);
	assert_int_equal(back.image.channels, 3);
	assert_memory_equal(back.image.px, f.image.px, 8 * 6 * 3);
	assert_memory_equal(back.mesh.xy, f.mesh.xy, 8 * sizeof(double));
	assert_memory_equal(back.mesh.tri, f.mesh.tri, 6 * sizeof(int));
	assert_string_equal(back.rig, "ece417");
	face_free(&f);
	face_free(&back);
}

static void
test_missing_store(void **state)
{
	struct store *st;
	struct averr err;

	(void)state;
	assert_int_equal(store_open(&st, "/nonexistent/dir/x.db",
	    STORE_OPEN_EXISTING, &err), -1);
	assert_non_null(strstr(err.msg, "avanim init"));
}

/* The change mark stays while nothing is written, and moves on a commit
 * by another connection and on one through the store itself. */
static void
test_change_mark(void **state)
{
	struct fixture *fx = *state;
	struct store *other;
	struct featureset fs;
	struct averr err;
	int64_t a, b, c, d;

	assert_int_equal(store_change_mark(fx->st, &a, &err), 0);
	assert_int_equal(store_change_mark(fx->st, &b, &err), 0);
	assert_true(a == b);
	assert_int_equal(store_open(&other, fx->path, STORE_OPEN_EXISTING,
	    &err), 0);
	make_set(&fs, "s/other");
	assert_int_equal(store_begin(other, &err), 0);
	assert_int_equal(store_set_put(other, &fs, 0, &err), 0);
	assert_int_equal(store_commit(other, &err), 0);
	featureset_free(&fs);
	store_close(other);
	assert_int_equal(store_change_mark(fx->st, &c, &err), 0);
	assert_true(c != b);
	make_set(&fs, "s/own");
	assert_int_equal(store_begin(fx->st, &err), 0);
	assert_int_equal(store_set_put(fx->st, &fs, 0, &err), 0);
	assert_int_equal(store_commit(fx->st, &err), 0);
	featureset_free(&fs);
	assert_int_equal(store_change_mark(fx->st, &d, &err), 0);
	assert_true(d != c);
}

/* Count the problems store_check_storage reports (its report function). */
static void
count_report(void *arg, const char *msg)
{
	(void)msg;
	(*(int *)arg)++;
}

/* The dump and the storage check reach every table, however many there
 * are (no cap cuts them short): 70 tables beside the store's own, each
 * with a text where its integer belongs. */
static void
test_dump_and_check_every_table(void **state)
{
	struct fixture *fx = *state;
	struct averr err;
	sqlite3 *db;
	char sql[160], *dump, *at;
	int problems = 0;

	assert_int_equal(sqlite3_open(fx->path, &db), SQLITE_OK);
	for (int k = 0; k < 70; k++) {
		snprintf(sql, sizeof sql, "CREATE TABLE extra%02d (n INTEGER); "
		    "INSERT INTO extra%02d VALUES ('text %d')", k, k, k);
		assert_int_equal(sqlite3_exec(db, sql, NULL, NULL, NULL),
		    SQLITE_OK);
	}
	sqlite3_close(db);
	assert_int_equal(store_dump(fx->st, &dump, &err), 0);
	at = strstr(dump, "table extra69\ntext 69\n");
	assert_non_null(at);
	assert_non_null(strstr(dump, "table run\n"));
	free(dump);
	assert_int_equal(store_check_storage(fx->st, count_report, &problems,
	    &err), 0);
	assert_int_equal(problems, 70);
}

/* The string builder appends bytes, strings and formats, and hands over
 * a string even when nothing was added. */
static void
test_strbuf(void **state)
{
	struct strbuf b = STRBUF_INIT;
	char *s;

	(void)state;
	s = strbuf_detach(&b);
	assert_string_equal(s, "");
	free(s);
	for (int k = 0; k < 1000; k++)
		assert_int_equal(strbuf_addf(&b, "%d,", k), 0);
	assert_int_equal(strbuf_add(&b, "xyz", 2), 0);
	assert_int_equal(strbuf_adds(&b, "!"), 0);
	assert_int_equal(b.n, strlen(b.s));
	assert_non_null(strstr(b.s, ",998,999,xy!"));
	assert_int_equal(strncmp(b.s, "0,1,2,", 6), 0);
	s = strbuf_detach(&b);
	assert_null(b.s);
	free(s);
	assert_int_equal(strbuf_adds(&b, "again"), 0);
	strbuf_release(&b);
	assert_null(b.s);
}

int
main(void)
{
	const struct CMUnitTest tests[] = {
		cmocka_unit_test_setup_teardown(test_schema_version, setup,
		    teardown),
		cmocka_unit_test_setup_teardown(test_newer_schema_refused,
		    setup, teardown),
		cmocka_unit_test_setup_teardown(test_set_round_trip, setup,
		    teardown),
		cmocka_unit_test_setup_teardown(test_duplicate_and_replace,
		    setup, teardown),
		cmocka_unit_test_setup_teardown(test_rollback_leaves_nothing,
		    setup, teardown),
		cmocka_unit_test_setup_teardown(test_resolve_and_delete, setup,
		    teardown),
		cmocka_unit_test_setup_teardown(test_face_round_trip, setup,
		    teardown),
		cmocka_unit_test(test_missing_store),
		cmocka_unit_test_setup_teardown(test_change_mark, setup,
		    teardown),
		cmocka_unit_test_setup_teardown(test_dump_and_check_every_table,
		    setup, teardown),
		cmocka_unit_test(test_strbuf),
	};

	return cmocka_run_group_tests(tests, NULL, NULL);
}
