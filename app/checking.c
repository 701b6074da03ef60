/* checking.c: is the store sound? What avanim check prints. */
#include "config.h"

#include "checking.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "export.h"
#include "face.h"
#include "featureset.h"
#include "fileio.h"
#include "model.h"
#include "outfile.h"
#include "store.h"
#include "store-export.h"
#include "store-face.h"
#include "store-run.h"
#include "store-set.h"
#include "text.h"

/* One problem found: printed at once, counted. An allocation that
 * failed on the way is no problem of the store: the first one is kept
 * in oom and ends the check with an error. */
struct check_report {
	int problems;
	int checked;
	int failed;
	struct averr oom;
};

/* 1 when msg tells of an allocation that failed ("out of memory",
 * "FILE: out of memory", "out of memory for ..."), not of the store. */
static int
alloc_failure(const char *msg)
{
	const char *p = strstr(msg, "out of memory");

	return p != NULL && (p == msg || (p - msg >= 2 && p[-2] == ':' &&
	    p[-1] == ' '));
}

/* Keep the first allocation failure; 1 once there is one. */
static int
check_failed(struct check_report *r, const char *msg)
{
	if (!r->failed)
		averr_set(&r->oom, "%s", msg);
	r->failed = 1;
	return 1;
}

/* Print and count one problem of what the store holds: a line of its
 * own. */
static void
report_problem(struct check_report *r, const char *line)
{
	char *safe;

	if (alloc_failure(line)) {
		check_failed(r, line);
		return;
	}
	safe = text_escape(line);
	if (safe == NULL) {
		check_failed(r, "out of memory");
		return;
	}
	printf("problem: %s\n", safe);
	free(safe);
	r->problems++;
}

/* A problem of the object what NAME. */
static void
problem(struct check_report *r, const char *what, const char *name,
    const char *msg)
{
	size_t wl = strlen(what), nl = strlen(name);
	char *safe_name, *safe_msg;

	/* Messages from the store often name the object already. */
	if (alloc_failure(msg) || (strncmp(msg, what, wl) == 0 &&
	    msg[wl] == ' ' && strncmp(msg + wl + 1, name, nl) == 0)) {
		report_problem(r, msg);
		return;
	}
	safe_name = text_escape(name);
	safe_msg = text_escape(msg);
	if (safe_name == NULL || safe_msg == NULL) {
		check_failed(r, "out of memory");
	} else {
		printf("problem: %s %s: %s\n", what, safe_name, safe_msg);
		r->problems++;
	}
	free(safe_name);
	free(safe_msg);
}

/* A name that breaks the name rule (one stored by an older avanim or
 * another client). */
static void
check_name(struct check_report *r, const char *what, const char *name)
{
	struct averr err;

	if (name_check(name, "the name", &err) != 0)
		problem(r, what, name, err.msg);
}

/* The set's sound: its own stored files still have their sha256 and
 * make as many frames as the set has; another set's cover its frames. */
static void
check_sound(struct store *st, const struct featureset *fs,
    struct check_report *r)
{
	struct set_sound *snd;
	struct averr err;
	int64_t frames = 0;
	int n;

	if (fs->sound_set == 0)
		return;
	if (store_set_sounds(st, fs->sound_set, &snd, &n, &err) != 0) {
		problem(r, "set", fs->name, err.msg);
		return;
	}
	/* a set cut from another plays a stretch of that one's sound,
	 * which must be there and long enough */
	if (fs->sound_set != fs->id) {
		for (int k = 0; k < n; k++)
			frames += snd[k].frames;
		if (frames < fs->sound_frame + (int64_t)fs->audio.rows)
			problem(r, "set", fs->name, n == 0 ? "the set that "
			    "holds its sound has no sound stored" : "the "
			    "sound it plays is shorter than its frames");
		store_set_sounds_free(snd, n);
		return;
	}
	if (n == 0)
		problem(r, "set", fs->name, "its sound is its own, but none is "
		    "stored");
	for (int k = 0; k < n; k++) {
		char sha[65], msg[160];

		sha256_hex(snd[k].data, snd[k].size, sha);
		frames += snd[k].frames;
		if (strcmp(sha, snd[k].sha256) != 0) {
			snprintf(msg, sizeof msg, "the stored sound %.100s "
			    "does not have its sha256", snd[k].name);
			problem(r, "set", fs->name, msg);
		}
	}
	if (n > 0 && frames != (int64_t)fs->audio.rows)
		problem(r, "set", fs->name, "its sound makes another number of "
		    "frames than it has");
	store_set_sounds_free(snd, n);
}

static void
check_set(struct store *st, const struct set_summary *s,
    struct check_report *r)
{
	struct featureset fs;
	struct averr err;

	r->checked++;
	check_name(r, "set", s->name);
	if (store_set_get_id(st, s->id, &fs, &err) != 0) {
		problem(r, "set", s->name, err.msg);
		return;
	}
	if (featureset_validate(&fs, fs.name, &err) != 0)
		problem(r, "set", s->name, err.msg);
	if (fs.audio.rows != s->frames)
		problem(r, "set", s->name, "frame count differs from its "
		    "matrix");
	for (int k = 0; k < fs.nsegs; k++) {
		const struct segment *g = &fs.segs[k];

		if (g->first < 0 || g->last < g->first ||
		    (size_t)g->last >= fs.audio.rows ||
		    (k > 0 && g->first <= fs.segs[k - 1].last)) {
			char msg[96];

			snprintf(msg, sizeof msg, "utterance %d (%d-%d) is "
			    "outside the set or overlaps the one before", k,
			    g->first, g->last);
			problem(r, "set", s->name, msg);
			break;
		}
	}
	check_sound(st, &fs, r);
	featureset_free(&fs);
}

static void
check_face(struct store *st, const struct face_summary *s,
    struct check_report *r)
{
	struct face f;
	struct averr err;

	r->checked++;
	check_name(r, "face", s->name);
	if (store_face_get(st, s->name, &f, &err) != 0) {
		problem(r, "face", s->name, err.msg);
		return;
	}
	if (mesh_check_fits(&f.mesh, f.image.width, f.image.height, f.name,
	    &err) != 0)
		problem(r, "face", s->name, err.msg);
	for (int t = 0; t < f.mesh.ntris; t++)
		if (mesh_triangle_area2(&f.mesh, f.mesh.xy, t) == 0) {
			problem(r, "face", s->name, "a degenerate triangle");
			break;
		}
	face_free(&f);
}

/* A run that has weights must decode to a sound model; a finished run
 * (done or stopped) must have them. */
static void
check_run(struct store *st, const struct run_info *ri,
    struct check_report *r)
{
	struct model m;
	struct averr err;

	r->checked++;
	check_name(r, "run", ri->name);
	if (!ri->has_weights) {
		if (strcmp(ri->status, "done") == 0)
			problem(r, "run", ri->name, "done but has no weights");
		return;
	}
	if (store_run_model(st, ri->name, &m, &err) != 0) {
		problem(r, "run", ri->name, err.msg);
		return;
	}
	if (model_check(&m, &err) != 0)
		problem(r, "run", ri->name, err.msg);
	model_free(&m);
}

/* Old files a --replace into the export's place kept aside, left there
 * when it was cut short before the store's commit: the files at the
 * export's path may be that render's, not the export's. */
static void
check_kept_aside(const struct export_record *e, const char *name,
    struct check_report *r)
{
	char first[4096 + OUTFILE_NAME_MAX + 2], msg[sizeof first + 200];
	struct averr why;
	int n;

	if (strcmp(e->status, "done") != 0 || e->path == NULL)
		return;
	n = outfile_kept_aside(e->path, first, sizeof first, &why);
	if (n < 0) {
		problem(r, "export", name, why.msg);
		return;
	}
	if (n == 0)
		return;
	snprintf(msg, sizeof msg, "%s: an old file kept aside by a --replace "
	    "cut short%s (what is at %s may be that render's); rename it "
	    "back or remove it", first, n > 1 ? " (and others)" : "",
	    e->path);
	problem(r, "export", name, msg);
}

/* A finished export names its files; they should still be there, and
 * whole. */
static void
check_export(const struct export_record *e, struct check_report *r)
{
	char name[32];
	struct averr why;

	r->checked++;
	snprintf(name, sizeof name, "export-%lld", (long long)e->id);
	if (app_export_verify(e, &why) != 0)
		problem(r, "export", name, why.msg);
	else
		check_kept_aside(e, name, r);
}

static void
storage_problem(void *arg, const char *msg)
{
	struct check_report *r = arg;

	report_problem(r, msg);
}

/* What "check" checks beyond SQLite's own check, kind by kind. */
static int
check_objects(struct store *st, struct check_report *r, struct averr *err)
{
	struct set_summary *sets;
	struct face_summary *faces;
	size_t n;

	if (store_check_storage(st, storage_problem, r, err) != 0)
		return -1;
	if (store_set_list(st, &sets, &n, err) != 0)
		return -1;
	for (size_t k = 0; k < n && !r->failed; k++)
		check_set(st, &sets[k], r);
	store_set_summaries_free(sets, n);
	if (store_face_list(st, &faces, &n, err) != 0)
		return -1;
	for (size_t k = 0; k < n && !r->failed; k++)
		check_face(st, &faces[k], r);
	store_face_summaries_free(faces, n);
	{
		struct run_info *runs;
		struct export_record *exports;

		if (store_run_list(st, &runs, &n, err) != 0)
			return -1;
		for (size_t k = 0; k < n && !r->failed; k++)
			check_run(st, &runs[k], r);
		store_run_list_free(runs, n);
		if (store_export_list(st, &exports, &n, err) != 0)
			return -1;
		for (size_t k = 0; k < n && !r->failed; k++)
			check_export(&exports[k], r);
		store_export_list_free(exports, n);
	}
	return 0;
}

int
app_check(const char *db_path, int quiet, int *problems, struct averr *err)
{
	struct check_report r = { 0, 0, 0, { "" } };
	struct store *st;

	*problems = 0;
	if (store_open(&st, db_path, STORE_OPEN_EXISTING, err) != 0)
		return -1;
	if (store_integrity_check(st, err) != 0)
		report_problem(&r, err->msg);
	else if (!quiet)
		printf("integrity_check: ok\n");
	if (!r.failed && check_objects(st, &r, err) != 0)
		report_problem(&r, err->msg);
	/* a store that failed under the checks, or an allocation that
	 * failed, is an error, not a problem of what the store holds */
	if (store_failure(st) != NULL || r.failed) {
		if (store_failure(st) != NULL)
			averr_set(err, "%s", store_failure(st));
		else
			*err = r.oom;
		store_close(st);
		return -1;
	}
	store_close(st);
	if (!quiet || r.problems > 0)
		printf("%d objects checked, %d problem%s\n", r.checked,
		    r.problems, r.problems == 1 ? "" : "s");
	*problems = r.problems;
	return 0;
}
