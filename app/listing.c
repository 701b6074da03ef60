/* listing.c: the store's objects listed, as avanim list prints them. */
#include "config.h"

#include "listing.h"

#include <stdio.h>
#include <string.h>

#include "fileio.h"
#include "json.h"
#include "present.h"
#include "store.h"
#include "store-export.h"
#include "store-face.h"
#include "store-set.h"
#include "table.h"

static int
list_sets(struct store *st, struct json *j, struct averr *err)
{
	struct set_summary *s;
	size_t n;
	struct table t;
	int rc = 0;
	static const char *const head[] = { "SET", ">FRAMES", ">AUDIO",
	    ">VISUAL", ">SPEECH", ">UTTS", "LABELS", "SOURCE" };

	if (store_set_list(st, &s, &n, err) != 0)
		return -1;
	if (j != NULL) {
		json_array_begin(j);
		for (size_t k = 0; k < n; k++) {
			json_object_begin(j);
			json_kv_string(j, "name", s[k].name);
			json_kv_int(j, "frames", (int64_t)s[k].frames);
			json_kv_int(j, "audio_dims", (int64_t)s[k].audio_dims);
			json_kv_int(j, "visual_dims",
			    (int64_t)s[k].visual_dims);
			json_kv_string(j, "visual_track", s[k].visual_dims == 0 ?
			    NULL : s[k].track_kind ? s[k].track_kind :
			    "given");
			json_kv_int(j, "speech_frames",
			    (int64_t)s[k].speech_frames);
			json_kv_int(j, "utterances", s[k].utterances);
			json_kv_int(j, "labelled", s[k].labelled);
			json_kv_double(j, "fps", s[k].fps);
			json_kv_string(j, "source", s[k].source);
			json_kv_string(j, "created", s[k].created);
			json_object_end(j);
		}
		json_array_end(j);
	} else {
		table_init(&t, 8, head);
		/* 80 columns: a long source's name is cut (show has it) */
		table_fit(&t, 80);
		for (size_t k = 0; k < n; k++)
			table_addf(&t, "%s\t%zu\t%zu\t%s\t%zu\t%d\t%s\t%s",
			    s[k].name, s[k].frames, s[k].audio_dims,
			    s[k].visual_dims == 0 ? "-" : s[k].track_kind ?
			    s[k].track_kind : "3", s[k].speech_frames,
			    s[k].utterances, s[k].utterances == 0 ? "-" :
			    s[k].labelled == s[k].utterances ? "yes" :
			    s[k].labelled == 0 ? "no" : "some",
			    s[k].source ? path_basename(s[k].source) : "-");
		rc = present_table(&t, err);
	}
	store_set_summaries_free(s, n);
	return rc;
}

static int
list_faces(struct store *st, struct json *j, struct averr *err)
{
	struct face_summary *f;
	size_t n;
	struct table t;
	int rc = 0;
	/* The image's size as WIDTHxHEIGHT, as the workbench and the
	 * exports' table give it: the table fits 80 columns. */
	static const char *const head[] = { "FACE", ">SIZE", "COLOUR",
	    ">VERTICES", ">TRIANGLES", "RIG", "SOURCE" };

	if (store_face_list(st, &f, &n, err) != 0)
		return -1;
	if (j != NULL) {
		json_array_begin(j);
		for (size_t k = 0; k < n; k++) {
			json_object_begin(j);
			json_kv_string(j, "name", f[k].name);
			json_kv_int(j, "width", f[k].width);
			json_kv_int(j, "height", f[k].height);
			json_kv_int(j, "channels", f[k].channels);
			json_kv_int(j, "vertices", f[k].vertices);
			json_kv_int(j, "triangles", f[k].triangles);
			json_kv_string(j, "rig", f[k].rig);
			json_kv_string(j, "source", f[k].source);
			json_kv_string(j, "created", f[k].created);
			json_object_end(j);
		}
		json_array_end(j);
	} else {
		table_init(&t, 7, head);
		table_fit(&t, 80);
		for (size_t k = 0; k < n; k++)
			table_addf(&t, "%s\t%dx%d\t%s\t%d\t%d\t%s\t%s",
			    f[k].name, f[k].width, f[k].height,
			    f[k].channels == 1 ? "gray" : "RGB", f[k].vertices,
			    f[k].triangles, f[k].rig,
			    f[k].source ? path_basename(f[k].source) : "-");
		rc = present_table(&t, err);
	}
	store_face_summaries_free(f, n);
	return rc;
}

static int
list_exports(struct store *st, struct json *j, struct averr *err)
{
	struct export_record *e;
	size_t n;
	struct table t;
	int rc = 0;
	/* What was made and where, the path last and whole: its frames,
	 * size and rate are in show, so that the rest leaves the path
	 * room within 80 columns. */
	static const char *const head[] = { "EXPORT", "STATUS", "FORMAT",
	    "FACE", "TRACK", "PATH" };

	if (store_export_list(st, &e, &n, err) != 0)
		return -1;
	if (j != NULL) {
		json_array_begin(j);
		for (size_t k = 0; k < n; k++) {
			char name[40];

			snprintf(name, sizeof name, "export-%lld",
			    (long long)e[k].id);
			json_object_begin(j);
			json_kv_string(j, "name", name);
			json_kv_string(j, "status", e[k].status);
			json_kv_string(j, "format", e[k].format);
			json_kv_int(j, "frames", e[k].frames);
			json_kv_int(j, "width", e[k].width);
			json_kv_int(j, "height", e[k].height);
			json_kv_double(j, "fps", e[k].fps);
			json_kv_string(j, "face", e[k].face_name);
			json_kv_string(j, "track", e[k].track);
			json_kv_string(j, "path", e[k].path);
			json_kv_string(j, "created", e[k].created);
			json_object_end(j);
		}
		json_array_end(j);
	} else {
		/* The path whole, to copy; the track ("RUN on SET", the
		 * track file, animate's sound) cut in its middle where the
		 * line would pass 80 columns: show has it whole. */
		table_init(&t, 6, head);
		table_fit_middle(&t, 80, 4);
		for (size_t k = 0; k < n; k++)
			table_addf(&t, "export-%lld\t%s\t%s\t%s\t%s\t%s",
			    (long long)e[k].id, e[k].status, e[k].format,
			    e[k].face_name ? e[k].face_name : "-",
			    e[k].track ? e[k].track : "-", e[k].path);
		rc = present_table(&t, err);
	}
	store_export_list_free(e, n);
	return rc;
}

/* Each kind of object "list" knows: its word and its lister. */
static const struct {
	const char *word;
	int (*list)(struct store *, struct json *, struct averr *);
} list_kinds[] = {
	{ "sets", list_sets },
	{ "faces", list_faces },
	{ "runs", list_runs },
	{ "evals", list_evals },
	/* --- list kinds: runs, evals, exports --- */
	{ "exports", list_exports },
};
#define NLIST ((int)(sizeof list_kinds / sizeof list_kinds[0]))

int
app_list_known(const char *word)
{
	for (int c = 0; c < NLIST; c++)
		if (strcmp(list_kinds[c].word, word) == 0)
			return 1;
	return 0;
}

int
app_list(const char *db_path, const char *only, int as_json,
    struct averr *err)
{
	struct store *st;
	struct json j;
	int c, rc = 0, shown = 0;

	if (store_open(&st, db_path, STORE_OPEN_EXISTING, err) != 0)
		return -1;
	if (store_migrated_from(st) > 0)
		fprintf(stderr, "avanim: list: %s: upgraded the store from "
		    "schema version %d to %d\n", db_path,
		    store_migrated_from(st), store_schema_version());
	json_init(&j, stdout);
	/* Every kind from one snapshot of the store. */
	if (store_read_begin(st, err) != 0) {
		store_close(st);
		return -1;
	}
	if (as_json && only == NULL)
		json_object_begin(&j);
	for (c = 0; c < NLIST && rc == 0; c++) {
		if (only != NULL && strcmp(list_kinds[c].word, only) != 0)
			continue;
		if (as_json && only == NULL)
			json_key(&j, list_kinds[c].word);
		else if (!as_json && only == NULL)
			printf("%s%s:\n", shown++ ? "\n" : "",
			    list_kinds[c].word);
		rc = list_kinds[c].list(st, as_json ? &j : NULL, err);
	}
	if (as_json && only == NULL)
		json_object_end(&j);
	if (as_json && rc == 0)
		json_finish(&j);
	store_read_end(st);
	store_close(st);
	return rc;
}
