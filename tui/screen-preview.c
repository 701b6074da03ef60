/* screen-preview.c: the Preview screen: the face animated in the terminal
 * from a run's prediction on a set, or from the set's own track, with a
 * timeline of the three tracks and the utterance labels. */
#include "config.h"

#include <curses.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "catalog.h"
#include "colour.h"
#include "draw.h"
#include "face-load.h"
#include "face.h"
#include "featureset.h"
#include "frame.h"
#include "keys.h"
#include "matrix.h"
#include "progress.h"
#include "rig.h"
#include "run.h"
#include "strlist.h"
#include "view.h"
#include "workbench.h"

enum {
	ACT_PLAY = TUI_ACT_OWN,
	ACT_STEP_BACK,
	ACT_STEP,
	ACT_FIRST,
	ACT_LAST,
	ACT_UTT_PREV,
	ACT_UTT_NEXT,
	ACT_TRACK,
	ACT_SET,
	ACT_FACE,
	ACT_MESH,
	ACT_EXPORT,
	ACT_ZOOM_IN,
	ACT_ZOOM_OUT,
	ACT_ZOOM_FIT,
	ACT_ZOOM_MOUTH,
	ACT_PAN
};

static const struct tui_key preview_keys[] = {
	{ { ' ' }, ACT_PLAY, "play or pause at the set's frame rate" },
	{ { 'h', KEY_LEFT }, ACT_STEP_BACK, "one frame back" },
	{ { 'l', KEY_RIGHT }, ACT_STEP, "one frame on" },
	{ { KEY_HOME, 'g' }, ACT_FIRST, "the first frame" },
	{ { KEY_END, 'G' }, ACT_LAST, "the last frame" },
	{ { KEY_PPAGE, 'k', KEY_UP }, ACT_UTT_PREV,
	    "the start of the previous utterance" },
	{ { KEY_NPAGE, 'j', KEY_DOWN }, ACT_UTT_NEXT,
	    "the start of the next utterance" },
	{ { 't' }, ACT_TRACK, "the next track: the set's own, then each "
	    "run's prediction" },
	{ { 's' }, ACT_SET, "the next set" },
	{ { 'f' }, ACT_FACE, "the next face" },
	{ { 'm' }, ACT_MESH, "show or hide the mesh over the face" },
	{ { 'x' }, ACT_EXPORT, "export this track (the Export screen)" },
	{ { '+', '=' }, ACT_ZOOM_IN, "zoom in, twice as large" },
	{ { '-' }, ACT_ZOOM_OUT, "zoom out, half as large" },
	{ { '0' }, ACT_ZOOM_FIT, "the whole face (zoom to fit)" },
	{ { 'z' }, ACT_ZOOM_MOUTH, "zoom to the mouth (as a large photo "
	    "opens)" },
	{ { 'p' }, ACT_PAN, "pan mode: hjkl and the arrows move the view, "
	    "not the frame, until p again or Esc" },
	{ { 0 }, 0, NULL }
};

static struct {
	struct strlist sets;
	unsigned char *set_visual;	/* whether set k has its own track */
	struct strlist runs;	/* runs with weights */
	struct strlist faces;
	int set, run, face;	/* run == -1: the set's own track */
	struct featureset fs;
	int fs_loaded;
	struct face fc;
	int face_loaded;
	struct rig rig;		/* the face's rig, */
	struct frame_maker fm;	/* and its frames, when animate is set */
	int animate;
	int mesh_shown;
	struct matrix track;	/* frames x 3 */
	int frame;
	int playing;
	double play_t0;		/* monotonic s when frame play_f0 showed */
	int play_f0;
	int loaded;
	struct tui_view view;	/* the part of the face shown, */
	int view_face;		/* of this face (-1 none yet) */
} p = { .view_face = -1 };

/* How many sets, runs and faces there are to choose from. */
#define NSETS ((int)p.sets.n)
#define NRUNS ((int)p.runs.n)
#define NFACES ((int)p.faces.n)

static void
unload(void)
{
	if (p.fs_loaded)
		featureset_free(&p.fs);
	if (p.animate)
		frame_free(&p.fm);
	rig_free(&p.rig);
	p.animate = 0;
	if (p.face_loaded)
		face_free(&p.fc);
	matrix_free(&p.track);
	p.fs_loaded = p.face_loaded = 0;
	p.playing = 0;
}

static int
load_names(struct tui *t)
{
	struct averr err;
	struct set_summary *s;
	struct run_info *r;
	struct face_summary *f;
	size_t ns, nr, nf;
	int rc;

	if (app_sets(t->st, &s, &ns, &err) != 0)
		goto fail;
	if (app_runs(t->st, &r, &nr, &err) != 0) {
		app_sets_free(s, ns);
		goto fail;
	}
	if (app_faces(t->st, &f, &nf, &err) != 0) {
		app_sets_free(s, ns);
		app_runs_free(r, nr);
		goto fail;
	}
	free(p.set_visual);
	p.set_visual = calloc(ns + 1, 1);
	averr_set(&err, "out of memory");
	rc = p.set_visual == NULL ? -1 : 0;
	for (size_t k = 0; rc == 0 && k < ns; k++) {
		p.set_visual[p.sets.n] = s[k].visual_dims > 0;
		rc = strlist_add(&p.sets, s[k].name);
	}
	for (size_t k = 0; rc == 0 && k < nr; k++)
		if (r[k].has_weights)
			rc = strlist_add(&p.runs, r[k].name);
	for (size_t k = 0; rc == 0 && k < nf; k++)
		rc = strlist_add(&p.faces, f[k].name);
	app_sets_free(s, ns);
	app_runs_free(r, nr);
	app_faces_free(f, nf);
	if (rc == 0)
		return 0;
fail:
	tui_error(t, "%s", err.msg);
	return -1;
}

/* Make the rig and the warper of the loaded face; without them the face
 * shows neutral, and the status line says why. */
static void
setup_animation(struct tui *t)
{
	struct frame_opts o;
	struct averr err;

	/* Another track or set on the same face keeps the view. */
	if (p.view_face != p.face || p.view.w != p.fc.image.width ||
	    p.view.h != p.fc.image.height)
		view_fit(&p.view, p.fc.image.width, p.fc.image.height);
	/* A large photo opens on its mouth. */
	if (p.view_face != p.face)
		view_mouth(&p.view, &p.fc.mesh, &p.rig, p.fc.image.width,
		    p.fc.image.height, 3);
	p.view_face = p.face;
	memset(&o, 0, sizeof o);
	o.interior = frame_default_interior(&p.rig);
	if (frame_init(&p.fm, &p.fc.image, &p.fc.mesh, &p.rig, &o, p.fc.name,
	    &err) != 0) {
		tui_error(t, "%s", err.msg);
		return;
	}
	p.animate = 1;
}

/* Load the chosen set, face and track. */
static void
load(struct tui *t)
{
	struct averr err, err2;
	char note[RUN_WHY_MAX + 256];

	unload();
	p.loaded = 1;
	if (NSETS == 0)
		return;
	featureset_init(&p.fs);
	if (app_set(t->st, p.sets.v[p.set], &p.fs, &err) != 0) {
		featureset_free(&p.fs);
		tui_error(t, "%s", err.msg);
		return;
	}
	p.fs_loaded = 1;
	if (NFACES > 0) {
		if (app_face_load(t->st, p.faces.v[p.face], 0, &p.fc, &p.rig,
		    &err) != 0) {
			tui_error(t, "%s", err.msg);
		} else {
			p.face_loaded = 1;
			setup_animation(t);
		}
	}
	if (app_run_track(t->st, p.run < 0 ? NULL : p.runs.v[p.run], &p.fs,
	    &p.track, NULL, note, sizeof note, &err) != 0) {
		/* A run without usable weights: the set's own track, if it
		 * has one (the heading says so), and why on the status
		 * line. */
		if (p.run >= 0 && p.fs.visual.rows > 0 &&
		    app_run_track(t->st, NULL, &p.fs, &p.track, NULL, note,
		    sizeof note, &err2) == 0)
			p.run = -1;
		tui_status(t, "%s", err.msg);
	} else if (note[0] != '\0') {
		tui_status(t, "%s", note);
	}
	if (p.frame >= (int)p.track.rows)
		p.frame = 0;
	snprintf(t->sel.set, sizeof t->sel.set, "%s", p.sets.v[p.set]);
	if (p.run >= 0)
		snprintf(t->sel.run, sizeof t->sel.run, "%s", p.runs.v[p.run]);
	else
		t->sel.run[0] = '\0';
	if (p.face_loaded)
		snprintf(t->sel.face, sizeof t->sel.face, "%s", p.fc.name);
}

static void
preview_enter(struct tui *t)
{
	int k;

	strlist_clear(&p.sets);
	strlist_clear(&p.runs);
	strlist_clear(&p.faces);
	if (load_names(t) != 0)
		return;
	p.set = p.face = 0;
	p.run = -1;
	/* Without a choice made elsewhere: the first set with a track. */
	for (k = NSETS - 1; k >= 0; k--)
		if (p.set_visual[k])
			p.set = k;
	if ((k = strlist_find(&p.sets, t->sel.set)) >= 0)
		p.set = k;
	if ((k = strlist_find(&p.runs, t->sel.run)) >= 0)
		p.run = k;
	if ((k = strlist_find(&p.faces, t->sel.face)) >= 0)
		p.face = k;
	p.frame = 0;
	load(t);
}

static void
preview_leave(struct tui *t)
{
	(void)t;
	unload();
	strlist_clear(&p.sets);
	strlist_clear(&p.runs);
	strlist_clear(&p.faces);
	free(p.set_visual);
	p.set_visual = NULL;
	p.loaded = 0;
}

/*
 * The face at the visual parameters vis (w, h1, h2): the frame the rig
 * and the warp make, as "avanim render" makes it, and the deformed
 * vertices; the neutral face when the face cannot be animated.
 */
static const struct image *
face_at(const double vis[VIS_DIMS], const double **xy)
{
	const struct image *img;

	if (!p.animate) {
		*xy = p.fc.mesh.xy;
		return &p.fc.image;
	}
	img = frame_make(&p.fm, vis);
	*xy = frame_vertices(&p.fm);
	return img;
}

static void
draw_timeline(int y, int cols, int x0)
{
	static const enum colour_role roles[VIS_DIMS] = {
		COLOR_TRACK_W, COLOR_TRACK_H1, COLOR_TRACK_H2
	};
	static const char *const names[VIS_DIMS] = { "w", "h1", "h2" };
	size_t n = p.track.rows;
	int w = cols - x0 - 1, cur, last_end = -1;

	if (n == 0 || w < 1)
		return;
	cur = (int)((size_t)p.frame * (size_t)w / n);
	for (int d = 0; d < VIS_DIMS; d++) {
		double lo, hi;

		draw_range(p.track.data + d, VIS_DIMS, n, &lo, &hi);
		draw_text(y + d, 1, x0 - 1, COLOR_NORMAL, "%-3s%5.1f", names[d],
		    MATRIX_AT(&p.track, p.frame, d));
		draw_track(y + d, x0, w, 1, p.track.data + d, VIS_DIMS, 0, n,
		    lo, hi, roles[d]);
		draw_text(y + d, x0 + cur, 1, COLOR_SELECTED, "%s", "\u2502");
	}
	/* The utterances under the tracks, then their labels over them
	 * (the next utterance's line does not cut a label short). */
	draw_text(y + 3, 1, x0 - 1, COLOR_DIM, "utts");
	for (int s = 0; s < p.fs.nsegs; s++) {
		int a = (int)((size_t)p.fs.segs[s].first * (size_t)w / n);
		int b = (int)((size_t)p.fs.segs[s].last * (size_t)w / n);

		for (int c = a; c <= b && c < w; c++)
			draw_text(y + 3, x0 + c, 1, COLOR_GOOD, "\u2500");
	}
	for (int s = 0; s < p.fs.nsegs; s++) {
		int a = (int)((size_t)p.fs.segs[s].first * (size_t)w / n);
		char label[SEGMENT_LABEL_MAX + 4];

		if (p.fs.segs[s].label[0] != '\0')
			snprintf(label, sizeof label, "%s", p.fs.segs[s].label);
		else
			snprintf(label, sizeof label, "#%d", s);
		/* A label that would run into the one before is left out. */
		if (a <= last_end)
			continue;
		draw_text(y + 3, x0 + a, w - a, p.frame >= p.fs.segs[s].first &&
		    p.frame <= p.fs.segs[s].last ? COLOR_SELECTED : COLOR_GOOD,
		    "%s", label);
		last_end = a + (int)strlen(label);
	}
	draw_text(y + 4, x0 + cur, 1, COLOR_SELECTED, "\u25b2");
}

static void
preview_draw(struct tui *t, int top, int rows, int cols)
{
	int y = top, iw, ih, tl = 5;
	double fps;

	if (!p.loaded)
		preview_enter(t);
	if (NSETS == 0) {
		draw_text(y + 1, 1, cols - 2, COLOR_DIM, "No sets: import one "
		    "first.");
		return;
	}
	fps = p.fs_loaded ? p.fs.fps : 30;
	draw_text(y++, 1, cols - 2, COLOR_HEADING, "%s on %s, face %s",
	    p.run < 0 ? "own track" : p.runs.v[p.run], p.sets.v[p.set],
	    p.face_loaded ? p.fc.name : "(none)");
	if (p.track.rows > 0)
		draw_text(y, 1, cols - 2, COLOR_NORMAL, "frame %d of %zu  %6.2f s"
		    "  %g fps  %s", p.frame, p.track.rows, p.frame / fps, fps,
		    p.playing ? "playing" : "paused");
	else
		draw_text(y, 1, cols - 2, COLOR_DIM, "no track: the neutral face");
	y++;
	if (p.face_loaded) {
		static const double neutral[VIS_DIMS];
		const double *xy;
		const struct image *img = face_at(p.track.rows > 0 ?
		    &MATRIX_AT(&p.track, p.frame, 0) : neutral, &xy);

		if (view_zoomed(&p.view) || p.view.panning) {
			char view[64];

			view_describe(&p.view, view, sizeof view);
			draw_text(top + 1, cols - 1 - (int)strlen(view) > 45 ?
			    cols - 1 - (int)strlen(view) : 45, cols - 46,
			    p.view.panning ? COLOR_BUSY : COLOR_DIM, "%s", view);
		}
		draw_fit(p.view.box[2], p.view.box[3], cols - 2, rows - tl - 3,
		    &iw, &ih);
		if (view_draw(&p.view, y, (cols - iw) / 2, iw, ih, img,
		    p.mesh_shown ? &p.fc.mesh : NULL, xy) != 0)
			tui_error(t, "out of memory");
	} else if (!p.face_loaded) {
		draw_text(y + 1, 1, cols - 2, COLOR_DIM, "No face: import one "
		    "with 'avanim import face'.");
	}
	draw_timeline(top + rows - tl, cols, 10);
}

static void
go_frame(int f)
{
	int n = (int)p.track.rows;

	if (n == 0)
		return;
	p.frame = f < 0 ? 0 : f >= n ? n - 1 : f;
	p.play_f0 = p.frame;
	p.play_t0 = progress_now();
}

static void
go_utterance(int dir)
{
	int best = dir < 0 ? 0 : p.frame;

	for (int s = 0; s < p.fs.nsegs; s++) {
		int f = p.fs.segs[s].first;

		if (dir > 0 && f > p.frame) {
			best = f;
			break;
		}
		if (dir < 0 && f < p.frame)
			best = f;
	}
	go_frame(best);
}

static int
preview_key(struct tui *t, int action, int ch)
{
	/* Esc leaves pan mode, as p does: the keys step frames again */
	if (p.view.panning && ch == 27) {
		p.view.panning = 0;
		tui_status(t, "hjkl step frames");
		return 1;
	}
	if (p.view.panning && p.face_loaded)
		switch (action) {
		case ACT_STEP_BACK: view_pan(&p.view, -0.125, 0); return 1;
		case ACT_STEP: view_pan(&p.view, 0.125, 0); return 1;
		case ACT_UTT_PREV: view_pan(&p.view, 0, -0.125); return 1;
		case ACT_UTT_NEXT: view_pan(&p.view, 0, 0.125); return 1;
		default: break;
		}
	switch (action) {
	case ACT_ZOOM_IN:
	case ACT_ZOOM_OUT:
		if (p.face_loaded)
			view_zoom(&p.view, action == ACT_ZOOM_IN ? 2 : 0.5,
			    p.view.box[0] + p.view.box[2] / 2.0,
			    p.view.box[1] + p.view.box[3] / 2.0);
		return 1;
	case ACT_ZOOM_FIT:
		if (p.face_loaded)
			view_fit(&p.view, p.fc.image.width, p.fc.image.height);
		return 1;
	case ACT_ZOOM_MOUTH:
		if (p.face_loaded && p.rig.nverts > 0)
			view_mouth(&p.view, &p.fc.mesh, &p.rig,
			    p.fc.image.width, p.fc.image.height, 1);
		return 1;
	case ACT_PAN:
		p.view.panning = !p.view.panning;
		tui_status(t, p.view.panning ? "pan: hjkl move the view; p to "
		    "step frames again" : "hjkl step frames");
		return 1;
	case ACT_PLAY:
		p.playing = !p.playing && p.track.rows > 0;
		if (p.playing && p.frame >= (int)p.track.rows - 1)
			p.frame = 0;
		go_frame(p.frame);
		return 1;
	case ACT_STEP_BACK:
		p.playing = 0;
		go_frame(p.frame - 1);
		return 1;
	case ACT_STEP:
		p.playing = 0;
		go_frame(p.frame + 1);
		return 1;
	case ACT_FIRST:
		go_frame(0);
		return 1;
	case ACT_LAST:
		go_frame((int)p.track.rows - 1);
		return 1;
	case ACT_UTT_PREV:
	case ACT_UTT_NEXT:
		go_utterance(action == ACT_UTT_NEXT ? 1 : -1);
		return 1;
	case ACT_TRACK:
		p.run = p.run + 1 < NRUNS ? p.run + 1 : -1;
		load(t);
		return 1;
	case ACT_SET:
		if (NSETS > 0)
			p.set = (p.set + 1) % NSETS;
		load(t);
		return 1;
	case ACT_FACE:
		if (NFACES > 0)
			p.face = (p.face + 1) % NFACES;
		load(t);
		return 1;
	case ACT_MESH:
		p.mesh_shown = !p.mesh_shown;
		return 1;
	case ACT_EXPORT:
		tui_switch(t, SCREEN_EXPORT);
		return 1;
	default:
		return 0;
	}
}

static int
preview_tick(struct tui *t)
{
	double fps = p.fs_loaded && p.fs.fps > 0 ? p.fs.fps : 30;
	int f;

	if (!p.playing)
		return 0;
	f = p.play_f0 + (int)((progress_now() - p.play_t0) * fps);
	if (f >= (int)p.track.rows) {
		f = (int)p.track.rows - 1;
		p.playing = 0;
	}
	t->wake_ms = (int)(1000 / fps / 2) + 1;
	if (f == p.frame)
		return 0;
	p.frame = f;
	return 1;
}

const struct screen_ops screen_preview_ops = {
	.name = "Preview",
	.keys = preview_keys,
	.enter = preview_enter,
	.draw = preview_draw,
	.key = preview_key,
	.tick = preview_tick,
	.tick_always = 1,
	.leave = preview_leave,
	.hints = "Space play  h/l step  j/k utterance  t track  s set  f face",
};
