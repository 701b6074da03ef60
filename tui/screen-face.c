/* screen-face.c: the Face view: a face's image with its mesh, a vertex
 * selected and moved by the pixel, the rig previewed at chosen (w, h1,
 * h2), and the edited mesh saved as a new face. */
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
#include "frame.h"
#include "keys.h"
#include "mesh.h"
#include "meshfit.h"
#include "rig.h"
#include "strlist.h"
#include "view.h"
#include "workbench.h"

enum {
	ACT_NEXT_VERTEX = TUI_ACT_OWN,
	ACT_PREV_VERTEX,
	ACT_LEFT,
	ACT_RIGHT,
	ACT_UP,
	ACT_DOWN,
	ACT_LEFT10,
	ACT_RIGHT10,
	ACT_UP10,
	ACT_DOWN10,
	ACT_PREVIEW,
	ACT_W_DOWN,
	ACT_W_UP,
	ACT_H1_DOWN,
	ACT_H1_UP,
	ACT_H2_DOWN,
	ACT_H2_UP,
	ACT_NEUTRAL,
	ACT_NEXT_FACE,
	ACT_SAVE,
	ACT_ZOOM_IN,
	ACT_ZOOM_OUT,
	ACT_ZOOM_FIT,
	ACT_ZOOM_MOUTH,
	ACT_PAN
};

static const struct tui_key face_keys[] = {
	{ { 'n' }, ACT_NEXT_VERTEX, "select the next vertex (or click one)" },
	{ { 'p' }, ACT_PREV_VERTEX, "select the previous vertex" },
	{ { 'h', KEY_LEFT }, ACT_LEFT, "move the vertex a pixel left" },
	{ { 'l', KEY_RIGHT }, ACT_RIGHT, "move the vertex a pixel right" },
	{ { 'k', KEY_UP }, ACT_UP, "move the vertex a pixel up" },
	{ { 'j', KEY_DOWN }, ACT_DOWN, "move the vertex a pixel down" },
	{ { 'H' }, ACT_LEFT10, "move the vertex ten pixels left" },
	{ { 'L' }, ACT_RIGHT10, "move the vertex ten pixels right" },
	{ { 'K' }, ACT_UP10, "move the vertex ten pixels up" },
	{ { 'J' }, ACT_DOWN10, "move the vertex ten pixels down" },
	{ { 'v' }, ACT_PREVIEW, "preview the rig at (w, h1, h2), or the "
	    "neutral mesh again" },
	{ { 'w' }, ACT_W_DOWN, "preview: w one pixel less" },
	{ { 'W' }, ACT_W_UP, "preview: w one pixel more" },
	{ { 'u' }, ACT_H1_DOWN, "preview: h1 one pixel less" },
	{ { 'U' }, ACT_H1_UP, "preview: h1 one pixel more" },
	{ { 'o' }, ACT_H2_DOWN, "preview: h2 one pixel less" },
	{ { 'O' }, ACT_H2_UP, "preview: h2 one pixel more (open)" },
	{ { 'z' }, ACT_NEUTRAL, "preview: back to (0, 0, 0)" },
	{ { '+', '=' }, ACT_ZOOM_IN, "zoom in, twice as large, about the "
	    "selected vertex" },
	{ { '-' }, ACT_ZOOM_OUT, "zoom out, half as large" },
	{ { '0' }, ACT_ZOOM_FIT, "the whole image (zoom to fit)" },
	{ { 'm' }, ACT_ZOOM_MOUTH, "zoom to the mouth (as the view opens on a "
	    "large photo)" },
	{ { 'g' }, ACT_PAN, "pan mode: hjkl and the arrows move the view, not "
	    "the vertex, until g again" },
	{ { 'f' }, ACT_NEXT_FACE, "the next face" },
	{ { 's' }, ACT_SAVE, "save the edited mesh as a new face (the "
	    "original stays)" },
	{ { 0 }, 0, NULL }
};

static struct {
	struct strlist faces;
	int face;
	struct face fc;		/* as stored */
	int loaded;		/* fc and rig are set up */
	struct rig rig;
	struct mesh mesh;	/* the mesh being edited */
	int vertex;		/* the selected vertex, 0-based */
	int bad_tri;		/* the triangle the last move would flip */
	int edited;
	int preview;
	double vis[RIG_PARAMS];	/* the previewed parameters */
	struct frame_maker fm;	/* for the preview, over mesh */
	int fm_ready;
	char save_name[TUI_NAME_MAX];
	int saving;		/* the name is being typed */
	int img_y, img_x, img_cols, img_rows;	/* where the image is */
	struct tui_view view;	/* the part of the image shown */
} fv;

#define NFACES ((int)fv.faces.n)

static void
drop_preview(void)
{
	if (fv.fm_ready)
		frame_free(&fv.fm);
	fv.fm_ready = 0;
}

static void
unload(void)
{
	drop_preview();
	if (fv.loaded) {
		rig_free(&fv.rig);
		mesh_free(&fv.mesh);
		face_free(&fv.fc);
	}
	fv.loaded = 0;
}

/* Load face k and a copy of its mesh to edit. */
static void
load(struct tui *t, int k)
{
	struct averr err;

	unload();
	fv.face = k;
	fv.vertex = 0;
	fv.bad_tri = -1;
	fv.edited = 0;
	memset(fv.vis, 0, sizeof fv.vis);
	if (app_face_load(t->st, fv.faces.v[k], 0, &fv.fc, &fv.rig,
	    &err) != 0 || mesh_copy(&fv.mesh, &fv.fc.mesh, &err) != 0) {
		rig_free(&fv.rig);
		face_free(&fv.fc);
		tui_error(t, "%s", err.msg);
		return;
	}
	fv.loaded = 1;
	/* A large photo opens on its mouth, which would be a few cells
	 * of the whole. */
	view_mouth(&fv.view, &fv.mesh, &fv.rig, fv.fc.image.width,
	    fv.fc.image.height, 3);
	fv.view.panning = 0;
	snprintf(t->sel.face, sizeof t->sel.face, "%s", fv.fc.name);
}

static void
face_enter(struct tui *t)
{
	struct face_summary *list;
	size_t n;
	struct averr err;
	int k, rc = 0;

	unload();
	strlist_clear(&fv.faces);
	if (app_faces(t->st, &list, &n, &err) != 0) {
		tui_error(t, "%s", err.msg);
		return;
	}
	for (size_t i = 0; rc == 0 && i < n; i++)
		rc = strlist_add(&fv.faces, list[i].name);
	app_faces_free(list, n);
	if (rc != 0) {
		strlist_clear(&fv.faces);
		tui_error(t, "out of memory");
		return;
	}
	k = strlist_find(&fv.faces, t->sel.face);
	if (NFACES > 0)
		load(t, k >= 0 ? k : 0);
}

static void
face_leave(struct tui *t)
{
	(void)t;
	unload();
	strlist_clear(&fv.faces);
}

/* The image shown: the neutral image, or the rig's frame at vis over the
 * edited mesh (with the mouth's inside); *xy the vertices drawn. */
static const struct image *
shown_image(struct tui *t, const double **xy)
{
	struct frame_opts o;
	struct averr err;
	const struct image *img;

	*xy = fv.mesh.xy;
	if (!fv.preview)
		return &fv.fc.image;
	if (!fv.fm_ready) {
		memset(&o, 0, sizeof o);
		o.interior = frame_default_interior(&fv.rig);
		if (frame_init(&fv.fm, &fv.fc.image, &fv.mesh, &fv.rig, &o,
		    fv.fc.name, &err) != 0) {
			tui_error(t, "%s", err.msg);
			fv.preview = 0;
			return &fv.fc.image;
		}
		fv.fm_ready = 1;
	}
	img = frame_make(&fv.fm, fv.vis);
	*xy = frame_vertices(&fv.fm);
	return img;
}

/* The cell where pixel (px, py) of the image shows. */
static void
cell_of(double px, double py, int *row, int *col)
{
	view_cell(&fv.view, fv.img_y, fv.img_x, fv.img_cols, fv.img_rows, px,
	    py, row, col);
}

static void
mark(double px, double py, enum colour_role role, const char *glyph)
{
	int r, c;

	cell_of(px, py, &r, &c);
	if (r >= fv.img_y && r < fv.img_y + fv.img_rows && c >= fv.img_x &&
	    c < fv.img_x + fv.img_cols)
		draw_text(r, c, 1, role, "%s", glyph);
}

static void
face_draw(struct tui *t, int top, int rows, int cols)
{
	const struct image *img;
	const double *xy;
	int v = fv.vertex;

	if (!fv.loaded) {
		draw_text(top + 1, 1, cols - 2, COLOR_DIM, NFACES == 0 ?
		    "No faces: import one with 'avanim import face'." :
		    "The face cannot be shown.");
		return;
	}
	img = shown_image(t, &xy);
	draw_text(top, 1, cols - 2, COLOR_HEADING, "%s%s  %dx%d %s  scale %g  "
	    "rig %s", fv.fc.name, fv.edited ? " (edited)" : "",
	    fv.fc.image.width, fv.fc.image.height, fv.fc.image.channels == 1 ?
	    "gray" : "RGB", fv.fc.scale, face_rig_kind(&fv.fc));
	draw_text(top + 1, 1, cols - 2, COLOR_NORMAL, "vertex %d of %d (%s) "
	    "at x %.1f, y %.1f", v + 1, fv.mesh.nverts,
	    rig_vertex_role(&fv.rig, v), fv.mesh.xy[2 * v],
	    fv.mesh.xy[2 * v + 1]);
	{
		char mode[96], view[64] = "";

		if (fv.preview)
			snprintf(mode, sizeof mode, "preview: w %g  h1 %g  h2 %g"
			    "  (v back)", fv.vis[0], fv.vis[1], fv.vis[2]);
		else
			snprintf(mode, sizeof mode, "neutral mesh  (v previews "
			    "the rig)");
		if (view_zoomed(&fv.view) || fv.view.panning)
			view_describe(&fv.view, view, sizeof view);
		draw_text(top + 2, 1, cols - 2, fv.preview ? COLOR_BUSY :
		    COLOR_DIM, "%s", mode);
		if (view[0] != '\0')
			draw_text(top + 2, (int)strlen(mode) + 3,
			    cols - 4 - (int)strlen(mode), fv.view.panning ?
			    COLOR_BUSY : COLOR_NORMAL, "%s", view);
	}
	draw_fit(fv.view.box[2], fv.view.box[3], cols - 2, rows - 3,
	    &fv.img_cols, &fv.img_rows);
	fv.img_y = top + 3;
	fv.img_x = (cols - fv.img_cols) / 2;
	if (view_draw(&fv.view, fv.img_y, fv.img_x, fv.img_cols, fv.img_rows,
	    img, &fv.mesh, xy) != 0)
		tui_error(t, "out of memory");
	/* The half-block rows are two pixels: cell_of works in cells. */
	if (fv.bad_tri >= 0)
		for (int k = 0; k < 3; k++) {
			int u = fv.mesh.tri[3 * fv.bad_tri + k];

			mark(xy[2 * u], xy[2 * u + 1], COLOR_BAD, "x");
		}
	mark(xy[2 * v], xy[2 * v + 1], COLOR_SELECTED, "+");
}

/* Keep the selected vertex in the view. */
static void
follow_vertex(void)
{
	view_follow(&fv.view, fv.mesh.xy[2 * fv.vertex],
	    fv.mesh.xy[2 * fv.vertex + 1]);
}

/* Move the selected vertex by (dx, dy) pixels, unless that leaves the
 * image or flips a triangle (which is then shown). */
static void
move_vertex(struct tui *t, double dx, double dy)
{
	int v = fv.vertex, bad;
	double ox = fv.mesh.xy[2 * v], oy = fv.mesh.xy[2 * v + 1];
	double nx = ox + dx, ny = oy + dy;
	struct averr err;

	if (nx < 0 || ny < 0 || nx > fv.fc.image.width - 1 ||
	    ny > fv.fc.image.height - 1) {
		tui_error(t, "vertex %d would leave the image", v + 1);
		return;
	}
	fv.mesh.xy[2 * v] = nx;
	fv.mesh.xy[2 * v + 1] = ny;
	bad = meshfit_bad_triangle(&fv.mesh, fv.fc.mesh.xy, fv.mesh.xy);
	if (bad < 0 && rig_check_mesh(&fv.rig, &fv.mesh, fv.fc.name,
	    &err) != 0) {
		fv.mesh.xy[2 * v] = ox;
		fv.mesh.xy[2 * v + 1] = oy;
		tui_error(t, "%s", err.msg);
		return;
	}
	if (bad >= 0) {
		fv.mesh.xy[2 * v] = ox;
		fv.mesh.xy[2 * v + 1] = oy;
		fv.bad_tri = bad;
		tui_error(t, "not moved: vertex %d would flip triangle %d "
		    "(vertices %d, %d, %d)", v + 1, bad + 1,
		    fv.mesh.tri[3 * bad] + 1, fv.mesh.tri[3 * bad + 1] + 1,
		    fv.mesh.tri[3 * bad + 2] + 1);
		return;
	}
	fv.bad_tri = -1;
	fv.edited = 1;
	drop_preview();
	follow_vertex();
}


/* Select the vertex nearest the clicked cell. */
static void
click_vertex(struct tui *t)
{
	int row = t->body_top + t->click_row, col = t->click_col, best = -1;
	double far = 1e30;

	for (int v = 0; v < fv.mesh.nverts; v++) {
		int r, c;
		double d;

		cell_of(fv.mesh.xy[2 * v], fv.mesh.xy[2 * v + 1], &r, &c);
		d = (r - row) * (r - row) * 4.0 + (c - col) * (c - col);
		if (d < far) {
			far = d;
			best = v;
		}
	}
	/* At a high zoom a vertex spans many cells: within three cells of
	 * its own, or of its pixel's area. */
	if (best >= 0 && far <= 9 + (double)fv.img_cols / fv.view.box[2] *
	    fv.img_cols / fv.view.box[2])
		fv.vertex = best;
}

/* Whether a face named name is in the store (1), not (0), or the list
 * cannot be read (-1, the reason in err). */
static int
face_exists(struct tui *t, const char *name, struct averr *err)
{
	struct face_summary *list;
	size_t n;
	int found = 0;

	if (app_faces(t->st, &list, &n, err) != 0)
		return -1;
	for (size_t k = 0; k < n && !found; k++)
		found = strcmp(list[k].name, name) == 0;
	app_faces_free(list, n);
	return found;
}

/* Store the edited mesh as the face fv.save_name, in one transaction. */
static void
save_face(struct tui *t)
{
	struct face nf;
	struct averr err;
	char from[TUI_NAME_MAX + 64];
	int exists = face_exists(t, fv.save_name, &err);

	/* the workbench never replaces a face: the store's own refusal
	 * speaks of import's --replace */
	if (exists != 0) {
		if (exists > 0)
			tui_error(t, "not saved: a face named %s exists "
			    "already; s again with another name",
			    fv.save_name);
		else
			tui_error(t, "not saved: %s", err.msg);
		return;
	}
	face_init(&nf);
	snprintf(from, sizeof from, "the workbench, from face %s",
	    fv.fc.name);
	nf.name = strdup(fv.save_name);
	nf.rig = strdup(fv.fc.rig);
	nf.source = fv.fc.source != NULL ? strdup(fv.fc.source) : NULL;
	nf.mesh_source = strdup(from);
	nf.scale = fv.fc.scale;
	memcpy(nf.sha256, fv.fc.sha256, sizeof nf.sha256);
	nf.image = fv.fc.image;		/* borrowed, given back below */
	nf.mesh = fv.mesh;
	if (nf.name == NULL || nf.rig == NULL || nf.mesh_source == NULL)
		averr_set(&err, "out of memory");
	else if (app_face_save(t->st, &nf, &err) == 0) {
		tui_status(t, "saved as face %s", nf.name);
		snprintf(t->sel.face, sizeof t->sel.face, "%s", nf.name);
	}
	memset(&nf.image, 0, sizeof nf.image);
	memset(&nf.mesh, 0, sizeof nf.mesh);
	if (nf.id == 0)
		tui_error(t, "not saved: %s", err.msg);
	face_free(&nf);
	if (t->sel.face[0] != '\0' && strcmp(t->sel.face, fv.fc.name) != 0)
		face_enter(t);
}

/* The name typed after 's': saved on Enter, nothing on Esc. */
static int
save_key(struct tui *t)
{
	if (t->edit != NULL)
		return 1;
	fv.saving = 0;
	if (fv.save_name[0] == '\0') {
		tui_status(t, "not saved");
		return 1;
	}
	save_face(t);
	return 1;
}

static void
change(struct tui *t, int k, double by)
{
	(void)t;
	fv.preview = 1;
	fv.vis[k] += by;
}

static int
face_key(struct tui *t, int action, int ch)
{
	if (fv.saving && action == TUI_ACT_FILTER)
		return save_key(t);
	/* The Face view opens from Data: Esc and q go back there. */
	if (ch == 27 || ch == 'q') {
		tui_switch(t, SCREEN_DATA);
		return 1;
	}
	if (!fv.loaded)
		return action == ACT_NEXT_FACE;
	if (fv.view.panning)
		switch (action) {
		case ACT_LEFT: view_pan(&fv.view, -0.125, 0); return 1;
		case ACT_RIGHT: view_pan(&fv.view, 0.125, 0); return 1;
		case ACT_UP: view_pan(&fv.view, 0, -0.125); return 1;
		case ACT_DOWN: view_pan(&fv.view, 0, 0.125); return 1;
		case ACT_LEFT10: view_pan(&fv.view, -0.5, 0); return 1;
		case ACT_RIGHT10: view_pan(&fv.view, 0.5, 0); return 1;
		case ACT_UP10: view_pan(&fv.view, 0, -0.5); return 1;
		case ACT_DOWN10: view_pan(&fv.view, 0, 0.5); return 1;
		default: break;
		}
	switch (action) {
	case ACT_NEXT_VERTEX:
		fv.vertex = (fv.vertex + 1) % fv.mesh.nverts;
		follow_vertex();
		return 1;
	case ACT_PREV_VERTEX:
		fv.vertex = (fv.vertex + fv.mesh.nverts - 1) % fv.mesh.nverts;
		follow_vertex();
		return 1;
	case ACT_ZOOM_IN:
	case ACT_ZOOM_OUT:
		view_zoom(&fv.view, action == ACT_ZOOM_IN ? 2 : 0.5,
		    fv.mesh.xy[2 * fv.vertex], fv.mesh.xy[2 * fv.vertex + 1]);
		return 1;
	case ACT_ZOOM_FIT:
		view_fit(&fv.view, fv.fc.image.width, fv.fc.image.height);
		return 1;
	case ACT_ZOOM_MOUTH:
		view_mouth(&fv.view, &fv.mesh, &fv.rig, fv.fc.image.width,
		    fv.fc.image.height, 1);
		return 1;
	case ACT_PAN:
		fv.view.panning = !fv.view.panning;
		tui_status(t, fv.view.panning ? "pan: hjkl move the view; g to move "
		    "vertices again" : "hjkl move the vertex");
		return 1;
	case ACT_LEFT: move_vertex(t, -1, 0); return 1;
	case ACT_RIGHT: move_vertex(t, 1, 0); return 1;
	case ACT_UP: move_vertex(t, 0, -1); return 1;
	case ACT_DOWN: move_vertex(t, 0, 1); return 1;
	case ACT_LEFT10: move_vertex(t, -10, 0); return 1;
	case ACT_RIGHT10: move_vertex(t, 10, 0); return 1;
	case ACT_UP10: move_vertex(t, 0, -10); return 1;
	case ACT_DOWN10: move_vertex(t, 0, 10); return 1;
	case ACT_PREVIEW:
		fv.preview = !fv.preview;
		return 1;
	case ACT_W_DOWN: change(t, 0, -1); return 1;
	case ACT_W_UP: change(t, 0, 1); return 1;
	case ACT_H1_DOWN: change(t, 1, -1); return 1;
	case ACT_H1_UP: change(t, 1, 1); return 1;
	case ACT_H2_DOWN: change(t, 2, -1); return 1;
	case ACT_H2_UP: change(t, 2, 1); return 1;
	case ACT_NEUTRAL:
		memset(fv.vis, 0, sizeof fv.vis);
		return 1;
	case ACT_NEXT_FACE:
		if (NFACES > 0)
			load(t, (fv.face + 1) % NFACES);
		return 1;
	case ACT_SAVE:
		fv.save_name[0] = '\0';
		fv.saving = 1;
		tui_edit_begin(t, "save as face: ", fv.save_name,
		    sizeof fv.save_name);
		return 1;
	case TUI_ACT_CLICK:
		click_vertex(t);
		return 1;
	default:
		return 0;
	}
}

const struct screen_ops screen_face_ops = {
	.name = "Face",
	.keys = face_keys,
	.enter = face_enter,
	.draw = face_draw,
	.key = face_key,
	.leave = face_leave,
	.hints = "n/p vertex  hjkl move  +/- zoom  0 fit  g pan  v preview  "
	    "s save",
};
