/* showing.c: one object of the store in full, as avanim show prints it. */
#include "config.h"

#include "showing.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "face.h"
#include "featureset.h"
#include "json.h"
#include "meshdraw.h"
#include "outfile.h"
#include "present.h"
#include "rig.h"
#include "store.h"
#include "store-export.h"
#include "store-face.h"
#include "store-set.h"
#include "table.h"
#include "text.h"
#include "utterance.h"

/* "LABEL        VALUE" with the value's control characters escaped, as
 * list shows them (a file name may hold any byte); "-" for NULL. -1
 * with "out of memory" in err, the line not printed, when the escaped
 * value cannot be made. */
static int
print_escaped(const char *label, const char *value, struct averr *err)
{
	char *safe;

	if (value == NULL) {
		printf("%-12s -\n", label);
		return 0;
	}
	if ((safe = text_escape(value)) == NULL)
		return averr_set(err, "out of memory");
	printf("%-12s %s\n", label, safe);
	free(safe);
	return 0;
}

static void
json_shape(struct json *j, const char *key, size_t rows, size_t cols)
{
	json_key(j, key);
	if (rows == 0) {
		json_null(j);
		return;
	}
	json_object_begin(j);
	json_kv_int(j, "rows", (int64_t)rows);
	json_kv_int(j, "cols", (int64_t)cols);
	json_object_end(j);
}

static void
show_set_json(const struct featureset *fs, const struct set_shape *sh)
{
	struct json j;
	struct frontend fe;
	char fet[FRONTEND_TEXT_MAX];

	json_init(&j, stdout);
	json_object_begin(&j);
	json_kv_string(&j, "kind", "set");
	json_kv_string(&j, "name", fs->name);
	json_kv_int(&j, "frames", (int64_t)sh->frames);
	json_shape(&j, "audio", sh->frames, sh->audio_cols);
	json_shape(&j, "visual", sh->visual_rows, sh->visual_cols);
	json_kv_double(&j, "fps", fs->fps);
	json_key(&j, "silence");
	if (fs->has_silence) {
		json_array_begin(&j);
		json_double(&j, fs->silence[0]);
		json_double(&j, fs->silence[1]);
		json_array_end(&j);
	} else {
		json_null(&j);
	}
	json_kv_int(&j, "speech_frames", (int64_t)sh->speech_frames);
	featureset_frontend(fs, &fe);
	json_kv_string(&j, "frontend", frontend_text(&fe, fet));
	json_key(&j, "energy_floor_dbfs");
	if (fs->energy.rows > 0)
		json_double(&j, fe.floor_dbfs);
	else
		json_null(&j);
	json_kv_int(&j, "quiet_frames",
	    (int64_t)featureset_energy_quiet(&fs->energy, &fe));
	json_key(&j, "sound");
	if (fs->sound_set != 0) {
		json_object_begin(&j);
		json_kv_int(&j, "set_id", fs->sound_set);
		json_kv_int(&j, "first_frame", fs->sound_frame);
		json_object_end(&j);
	} else {
		json_null(&j);
	}
	json_kv_string(&j, "source", fs->source);
	json_kv_string(&j, "sha256", fs->sha256[0] ? fs->sha256 : NULL);
	json_kv_string(&j, "parent", fs->parent);
	json_kv_string(&j, "provenance", fs->provenance);
	json_key(&j, "visual_track");
	if (sh->visual_rows == 0) {
		json_null(&j);
	} else {
		json_object_begin(&j);
		json_kv_string(&j, "kind", fs->track_kind ? fs->track_kind :
		    "given");
		json_key(&j, "derived");
		json_bool(&j, fs->track_kind != NULL);
		if (fs->track_kind != NULL) {
			json_key(&j, "settings");
			json_raw(&j, fs->track_settings);
			json_key(&j, "phones");
			json_raw(&j, fs->track_phones);
		}
		json_object_end(&j);
	}
	json_kv_string(&j, "created", fs->created);
	json_kv_int(&j, "utterances", fs->nsegs);
	json_key(&j, "segments");
	json_array_begin(&j);
	for (int k = 0; k < fs->nsegs; k++) {
		json_object_begin(&j);
		json_kv_int(&j, "index", k);
		json_kv_int(&j, "first", fs->segs[k].first);
		json_kv_int(&j, "last", fs->segs[k].last);
		json_kv_int(&j, "frames",
		    fs->segs[k].last - fs->segs[k].first + 1);
		json_kv_string(&j, "label", fs->segs[k].label[0] ?
		    fs->segs[k].label : NULL);
		json_object_end(&j);
	}
	json_array_end(&j);
	json_object_end(&j);
	json_finish(&j);
}

/* The set in text on stdout; -1 with "out of memory" in err when a
 * line or its table of utterances cannot be made, the output then cut
 * short. */
static int
show_set_text(const struct featureset *fs, const struct set_shape *sh,
    struct averr *err)
{
	struct frontend fe;
	char fet[FRONTEND_TEXT_MAX];
	struct table t;
	static const char *const head[] = { ">UTT", ">FIRST", ">LAST",
	    ">FRAMES", "LABEL" };

	printf("set          %s\n", fs->name);
	printf("frames       %zu at %g fps (%.2f s)\n", sh->frames,
	    fs->fps, (double)sh->frames / fs->fps);
	printf("audio        %zu x %zu\n", sh->frames, sh->audio_cols);
	if (sh->visual_rows && fs->track_kind != NULL)
		printf("visual       %zu x %zu (w, h1, h2), derived: %s "
		    "track from the sound (show --json lists its phones)\n",
		    sh->visual_rows, sh->visual_cols, fs->track_kind);
	else if (sh->visual_rows)
		printf("visual       %zu x %zu (w, h1, h2)\n",
		    sh->visual_rows, sh->visual_cols);
	else
		printf("visual       none\n");
	if (fs->has_silence)
		printf("silence      speech when audio 1 > %.8g and audio 2 > "
		    "%.8g\n", fs->silence[0], fs->silence[1]);
	else if (fs->energy.rows > 0 && fs->fe.kind == FRONTEND_AVANIM)
		printf("silence      no model (speech: energy above the "
		    "floor)\n");
	else
		printf("silence      none (every frame is speech)\n");
	featureset_frontend(fs, &fe);
	printf("front end    %s\n", frontend_text(&fe, fet));
	if (fs->energy.rows > 0) {
		size_t quiet = featureset_energy_quiet(&fs->energy, &fe);

		printf("energy       %zu frame%s at or under the floor of %g "
		    "dBFS (silence)\n", quiet, text_plural(quiet),
		    fe.floor_dbfs);
	}
	printf("speech       %zu frame%s\n", sh->speech_frames,
	    text_plural(sh->speech_frames));
	if (fs->sound_set != 0)
		printf("sound        kept in the store (set:%lld from frame "
		    "%lld); videos carry it\n", (long long)fs->sound_set,
		    (long long)fs->sound_frame);
	if (print_escaped("source", fs->source, err) != 0)
		return -1;
	if (fs->sha256[0])
		printf("sha256       %s\n", fs->sha256);
	if (fs->parent)
		printf("parent       %s\n", fs->parent);
	if (fs->provenance &&
	    print_escaped("provenance", fs->provenance, err) != 0)
		return -1;
	printf("created      %s UTC\n", fs->created);
	printf("utterances   %d\n", fs->nsegs);
	if (fs->nsegs == 0)
		return 0;
	putchar('\n');
	table_init(&t, 5, head);
	for (int k = 0; k < fs->nsegs; k++) {
		char label[SEGMENT_LABEL_MAX];

		/* Unlabelled: "#i", the index within its repetition. */
		utterance_label(fs->segs, k, label);
		table_addf(&t, "%d\t%d\t%d\t%d\t%s", k, fs->segs[k].first,
		    fs->segs[k].last, fs->segs[k].last - fs->segs[k].first + 1,
		    label);
	}
	return present_table(&t, err);
}

static int
show_set(struct store *st, int64_t id, int as_json, struct averr *err)
{
	struct featureset fs;
	struct set_shape shape;
	int rc = 0;

	/* Without the frames: a set of any length is described at once. */
	if (store_set_get_id_head(st, id, &fs, &shape, err) != 0)
		return -1;
	if (as_json)
		show_set_json(&fs, &shape);
	else
		rc = show_set_text(&fs, &shape, err);
	featureset_free(&fs);
	return rc;
}

/* The mesh and the rig in a face's JSON: "mesh" with "vertices" (number
 * from 1, x and y in 0-based pixels, role) and "triangles" (three vertex
 * numbers each), "rig_text" (the rig file's text or "ece417") and
 * "inner_contour" (vertex numbers, or empty). */
static void
show_face_mesh_json(struct json *j, const struct face *f)
{
	struct rig rig;
	struct averr err;
	int has_rig = rig_from_text(&rig, f->rig, f->name, &err) == 0 &&
	    rig.nverts == f->mesh.nverts;

	json_key(j, "mesh");
	json_object_begin(j);
	json_key(j, "vertices");
	json_array_begin(j);
	for (int v = 0; v < f->mesh.nverts; v++) {
		json_object_begin(j);
		json_kv_int(j, "n", v + 1);
		json_kv_double(j, "x", f->mesh.xy[2 * v]);
		json_kv_double(j, "y", f->mesh.xy[2 * v + 1]);
		json_kv_string(j, "role", has_rig ? rig_vertex_role(&rig, v) :
		    NULL);
		json_object_end(j);
	}
	json_array_end(j);
	json_key(j, "triangles");
	json_array_begin(j);
	for (int t = 0; t < f->mesh.ntris; t++) {
		json_array_begin(j);
		for (int k = 0; k < 3; k++)
			json_int(j, f->mesh.tri[3 * t + k] + 1);
		json_array_end(j);
	}
	json_array_end(j);
	json_object_end(j);
	json_kv_string(j, "rig_text", f->rig);
	json_key(j, "inner_contour");
	json_array_begin(j);
	for (int k = 0; has_rig && k < rig.ninner; k++)
		json_int(j, rig.inner[k] + 1);
	json_array_end(j);
	if (has_rig)
		rig_free(&rig);
}

/* show FACE --sheet FILE: the mesh drawn over the image. */
static int
show_face_sheet(struct store *st, int64_t id, const char *path,
    const char *crop, struct averr *err)
{
	struct face f;
	struct rig rig;
	struct image pic;
	struct outguard guard;
	int rc = -1, box[4], is_mouth = 0;

	memset(&rig, 0, sizeof rig);
	memset(&pic, 0, sizeof pic);
	if (store_output_guard(st, &guard, err) != 0 ||
	    store_face_get_id(st, id, &f, err) != 0)
		return -1;
	if (crop != NULL && meshdraw_parse_crop(crop, box, &is_mouth) != 0)
		averr_set(err, "--crop takes mouth or X,Y,W,H, not '%s'", crop);
	else if (face_rig(&f, f.name, &rig, err) == 0) {
		if (is_mouth)
			meshdraw_mouth_box(&f.mesh, &rig, f.image.width,
			    f.image.height, box);
		if ((crop != NULL ? meshdraw_sheet_crop(&f.image, &f.mesh, &rig,
		    box, &pic, NULL, err) : meshdraw_sheet(&f.image, &f.mesh,
		    &rig, &pic, err)) == 0 &&
		    image_save_png(&pic, path, 6, &guard, err) == 0)
			rc = 0;
	}
	image_free(&pic);
	rig_free(&rig);
	face_free(&f);
	return rc;
}

/* The face f in text on stdout (the sheet line when sheet is not
 * NULL); -1 with "out of memory" in err when a line cannot be made, the
 * output then cut short. */
static int
print_face_text(const struct face *f, const char *sheet, struct averr *err)
{
	printf("face         %s\n", f->name);
	printf("image        %d x %d %s\n", f->image.width,
	    f->image.height, f->image.channels == 1 ? "gray" : "RGB");
	printf("mesh         %d vertices, %d triangle%s\n",
	    f->mesh.nverts, f->mesh.ntris, text_plural(f->mesh.ntris));
	printf("rig          %s\n", face_rig_kind(f));
	printf("scale        %g\n", f->scale);
	if (print_escaped("source", f->source, err) != 0)
		return -1;
	printf("sha256       %s\n", f->sha256);
	if (print_escaped("mesh source", f->mesh_source, err) != 0)
		return -1;
	printf("created      %s UTC\n", f->created);
	if (sheet != NULL && print_escaped("sheet", sheet, err) != 0)
		return -1;
	return 0;
}

/* The face id, as text or JSON; with sheet (NULL: none), the contact
 * sheet drawn there named too, as render names its sheet. */
static int
print_face(struct store *st, int64_t id, int as_json, const char *sheet,
    struct averr *err)
{
	struct face f;
	struct json j;
	int rc = 0;

	if (store_face_get_id(st, id, &f, err) != 0)
		return -1;
	if (as_json) {
		json_init(&j, stdout);
		json_object_begin(&j);
		json_kv_string(&j, "kind", "face");
		json_kv_string(&j, "name", f.name);
		json_kv_int(&j, "width", f.image.width);
		json_kv_int(&j, "height", f.image.height);
		json_kv_int(&j, "channels", f.image.channels);
		json_kv_int(&j, "vertices", f.mesh.nverts);
		json_kv_int(&j, "triangles", f.mesh.ntris);
		json_kv_string(&j, "rig", face_rig_kind(&f));
		json_kv_double(&j, "scale", f.scale);
		json_kv_string(&j, "source", f.source);
		json_kv_string(&j, "sha256", f.sha256);
		json_kv_string(&j, "mesh_source", f.mesh_source);
		json_kv_string(&j, "mesh_sha256", f.mesh_sha256);
		json_kv_string(&j, "created", f.created);
		show_face_mesh_json(&j, &f);
		if (sheet != NULL)
			json_kv_string(&j, "sheet", sheet);
		json_object_end(&j);
		json_finish(&j);
	} else {
		rc = print_face_text(&f, sheet, err);
	}
	face_free(&f);
	return rc;
}

static int
show_face(struct store *st, int64_t id, int as_json, struct averr *err)
{
	return print_face(st, id, as_json, NULL, err);
}

static int
show_export(struct store *st, int64_t id, int as_json, struct averr *err)
{
	struct export_record e;
	struct json j;
	char name[40];

	if (store_export_get(st, id, &e, err) != 0)
		return -1;
	snprintf(name, sizeof name, "export-%lld", (long long)e.id);
	if (as_json) {
		json_init(&j, stdout);
		json_object_begin(&j);
		json_kv_string(&j, "kind", "export");
		json_kv_string(&j, "name", name);
		json_kv_string(&j, "status", e.status);
		json_kv_string(&j, "format", e.format);
		json_kv_int(&j, "frames", e.frames);
		json_kv_int(&j, "width", e.width);
		json_kv_int(&j, "height", e.height);
		json_kv_double(&j, "fps", e.fps);
		json_kv_string(&j, "face", e.face_name);
		json_kv_string(&j, "track", e.track);
		json_kv_string(&j, "path", e.path);
		json_kv_int(&j, "pid", e.pid);
		json_kv_string(&j, "host", e.host);
		json_kv_string(&j, "created", e.created);
		json_kv_string(&j, "finished", e.finished[0] ? e.finished :
		    NULL);
		json_object_end(&j);
		json_finish(&j);
	} else {
		printf("export       %s\n", name);
		printf("status       %s\n", e.status);
		printf("format       %s\n", e.format);
		printf("frames       %lld, %d x %d at %g fps\n",
		    (long long)e.frames, e.width, e.height, e.fps);
		printf("face         %s\n", e.face_name ? e.face_name : "-");
		if (print_escaped("track", e.track, err) != 0 ||
		    print_escaped("path", e.path, err) != 0) {
			store_export_free(&e);
			return -1;
		}
		printf("process      %lld on %s\n", (long long)e.pid,
		    e.host ? e.host : "-");
		printf("created      %s UTC\n", e.created);
		if (e.finished[0])
			printf("finished     %s UTC\n", e.finished);
	}
	store_export_free(&e);
	return 0;
}

/* What "show" does for each kind of object. */
static const struct {
	enum store_kind kind;
	int (*show)(struct store *, int64_t, int, struct averr *);
} show_kinds[] = {
	{ STORE_SET, show_set },
	{ STORE_FACE, show_face },
	{ STORE_RUN, show_run },
	{ STORE_EVAL, show_eval },
	/* --- show kinds: runs, evals, exports --- */
	{ STORE_EXPORT, show_export },
};

int
app_show(const char *db_path, const char *name, int as_json,
    const char *sheet, const char *crop, struct averr *err)
{
	struct store *st;
	enum store_kind kind;
	int64_t id;
	int rc = -1;

	if (store_open(&st, db_path, STORE_OPEN_EXISTING, err) != 0)
		return -1;
	/* One snapshot: a run that is training is shown as it was at one
	 * moment, its row and its curves together. */
	if (store_read_begin(st, err) == 0 &&
	    store_resolve(st, name, &kind, &id, err) == 0) {
		/* the sheet first: refused or failed, nothing is printed */
		if (sheet != NULL && kind != STORE_FACE)
			averr_set(err, "%s: --sheet draws a face's mesh, and "
			    "this is a %s", name, store_kind_name(kind));
		else if (sheet != NULL) {
			if (show_face_sheet(st, id, sheet, crop, err) == 0)
				rc = print_face(st, id, as_json, sheet, err);
		} else {
			averr_set(err, "cannot show a %s yet",
			    store_kind_name(kind));
			for (size_t k = 0; k < sizeof show_kinds /
			    sizeof show_kinds[0]; k++)
				if (show_kinds[k].kind == kind)
					rc = show_kinds[k].show(st, id, as_json,
					    err);
		}
	}
	store_read_end(st);
	store_close(st);
	return rc;
}
