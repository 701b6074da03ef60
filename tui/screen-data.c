/* screen-data.c: the Data screen: feature sets and faces, and the details
 * of one: its segments, its tracks, the face with its mesh. */
#include "config.h"

#include <curses.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "catalog.h"
#include "colour.h"
#include "draw.h"
#include "face.h"
#include "featureset.h"
#include "fileio.h"
#include "keys.h"
#include "list.h"
#include "workbench.h"

enum {
	ACT_LEFT = TUI_ACT_OWN,
	ACT_RIGHT,
	ACT_ZOOM_IN,
	ACT_ZOOM_OUT,
	ACT_PREVIEW
};

static const struct tui_key data_keys[] = {
	TUI_LIST_KEYS,
	{ { 'h', KEY_LEFT }, ACT_LEFT, "details: scroll the tracks left" },
	{ { 'l', KEY_RIGHT }, ACT_RIGHT, "details: scroll the tracks right" },
	{ { 'z' }, ACT_ZOOM_IN, "details: zoom the tracks in" },
	{ { 'Z' }, ACT_ZOOM_OUT, "details: zoom the tracks out" },
	{ { 'p' }, ACT_PREVIEW, "preview the selected set or face" },
	{ { 0 }, 0, NULL }
};

enum detail { DETAIL_NONE, DETAIL_SET };

static struct {
	struct set_summary *sets;
	size_t nsets;
	struct face_summary *faces;
	size_t nfaces;
	struct tui_list list;
	enum detail detail;
	struct featureset fs;
	size_t view_first;	/* tracks: the first frame shown */
	size_t view_count;	/* frames shown; 0 = all */
	int list_rows;		/* rows of the list as last drawn */
	int face_head;		/* the list row of the faces' heading as
				 * last drawn, -1 when it is not shown */
	struct tui_list segs;
	int segs_row;		/* body row of the first utterance drawn */
	int segs_rows;		/* and how many rows of them there are */
	int loaded;
	int64_t mark;		/* the store's change mark when last read */
} d;

static const char *
row_name(void *ctx, int i)
{
	(void)ctx;
	if ((size_t)i < d.nsets)
		return d.sets[i].name;
	return d.faces[(size_t)i - d.nsets].name;
}

static const char *
seg_name(void *ctx, int i)
{
	(void)ctx;
	return d.fs.segs[i].label;
}

static void
free_lists(void)
{
	if (d.sets != NULL)
		app_sets_free(d.sets, d.nsets);
	if (d.faces != NULL)
		app_faces_free(d.faces, d.nfaces);
	d.sets = NULL;
	d.faces = NULL;
	d.nsets = d.nfaces = 0;
}

static void
reload(struct tui *t)
{
	struct averr err;

	free_lists();
	if (app_sets(t->st, &d.sets, &d.nsets, &err) != 0 ||
	    app_faces(t->st, &d.faces, &d.nfaces, &err) != 0) {
		tui_error(t, "%s", err.msg);
		free_lists();
	}
	list_update(&d.list, (int)(d.nsets + d.nfaces), row_name, NULL);
	d.loaded = 1;
	d.mark = t->store_mark;
}

static void
close_detail(void)
{
	featureset_free(&d.fs);
	list_free(&d.segs);
	d.detail = DETAIL_NONE;
}

static void
data_enter(struct tui *t)
{
	reload(t);
}

static void
data_leave(struct tui *t)
{
	(void)t;
	close_detail();
	free_lists();
	list_free(&d.list);
	d.loaded = 0;
}

static void
remember_selection(struct tui *t)
{
	int i = list_selected(&d.list);

	if (i < 0)
		return;
	if ((size_t)i < d.nsets)
		snprintf(t->sel.set, sizeof t->sel.set, "%s", d.sets[i].name);
	else
		snprintf(t->sel.face, sizeof t->sel.face, "%s",
		    d.faces[(size_t)i - d.nsets].name);
}

static void
open_detail(struct tui *t)
{
	int i = list_selected(&d.list);
	struct averr err;

	if (i < 0)
		return;
	close_detail();
	if ((size_t)i < d.nsets) {
		featureset_init(&d.fs);
		if (app_set_by_id(t->st, d.sets[i].id, &d.fs, &err) != 0) {
			tui_error(t, "%s", err.msg);
			featureset_free(&d.fs);
			return;
		}
		list_init(&d.segs);
		list_update(&d.segs, d.fs.nsegs, seg_name, NULL);
		d.view_first = 0;
		d.view_count = 0;
		d.detail = DETAIL_SET;
	} else {
		/* A face opens in the Face view, where its mesh is edited. */
		tui_switch(t, SCREEN_FACE);
	}
}

static const char *
labels_word(const struct set_summary *s)
{
	if (s->utterances == 0)
		return "-";
	if (s->labelled == s->utterances)
		return "yes";
	return s->labelled == 0 ? "no" : "some";
}

/* The width of the name column: the longest name, 8 to 24. */
static int
name_width(void)
{
	int w = 8;

	for (size_t k = 0; k < d.nsets; k++)
		if ((int)strlen(d.sets[k].name) > w)
			w = (int)strlen(d.sets[k].name);
	for (size_t k = 0; k < d.nfaces; k++)
		if ((int)strlen(d.faces[k].name) > w)
			w = (int)strlen(d.faces[k].name);
	return w < 24 ? w : 24;
}

static void
draw_list(struct tui *t, int top, int rows, int cols)
{
	int y = top, body, nw = name_width();
	char foot[256];

	snprintf(foot, sizeof foot, "%zu set%s, then %zu face%s; Enter shows "
	    "the tracks and utterances of a set, edits a face", d.nsets,
	    d.nsets == 1 ? "" : "s", d.nfaces, d.nfaces == 1 ? "" : "s");
	draw_text(y++, 1, cols - 2, COLOR_HEADING, "%-*s %7s %5s %7s %7s %5s "
	    "%-6s %s", nw, "SET", "FRAMES", "DIMS", "VISUAL", "SPEECH", "UTTS",
	    "LABELS", "SOURCE");
	/* The heading, the list, one blank line, the footer (and the filter
	 * under the list when there is one). */
	body = rows - 2 - draw_wrap_rows(cols - 2, foot) -
	    (d.list.filter[0] != '\0');
	list_scroll(&d.list, body);
	/* The faces have a heading of their own, which takes a row when
	 * both kinds are listed and it falls among the rows shown. */
	if (d.nsets > 0 && d.nfaces > 0) {
		int first_face = d.list.nvis;

		for (int k = 0; k < d.list.nvis; k++)
			if ((size_t)d.list.vis[k] >= d.nsets) {
				first_face = k;
				break;
			}
		if (first_face >= d.list.top &&
		    first_face < d.list.top + body) {
			body--;
			list_scroll(&d.list, body);
		}
	}
	d.list_rows = body;
	d.face_head = -1;
	for (int r = 0; r < body && d.list.top + r < d.list.nvis; r++) {
		int i = d.list.vis[d.list.top + r];
		int selected = d.list.top + r == d.list.sel;
		enum colour_role role = selected ? COLOR_SELECTED :
		    COLOR_NORMAL;

		if ((size_t)i >= d.nsets && d.face_head < 0) {
			if (r > 0 || d.nsets > 0) {
				d.face_head = r;
				draw_text(y++, 1, cols - 2, COLOR_HEADING,
				    "%-*s %-9s %-6s %8s %9s %-6s %s", nw,
				    "FACE", "SIZE", "COLOUR", "VERTICES",
				    "TRIANGLES", "RIG", "SOURCE");
			} else {
				d.face_head = -2;
			}
		}
		if (selected)
			draw_fill(y, 0, cols, COLOR_SELECTED);
		if ((size_t)i < d.nsets) {
			const struct set_summary *s = &d.sets[i];

			draw_text(y, 1, cols - 2, role, "%-*s %7zu %5zu %7s "
			    "%7zu %5d %-6s %s", nw, s->name, s->frames,
			    s->audio_dims, s->visual_dims == 0 ? "-" :
			    s->track_kind ? "derived" : "w,h1,h2",
			    s->speech_frames, s->utterances, labels_word(s),
			    s->source ? path_basename(s->source) : "-");
		} else {
			const struct face_summary *f =
			    &d.faces[(size_t)i - d.nsets];

			char size[24];

			snprintf(size, sizeof size, "%dx%d", f->width,
			    f->height);
			draw_text(y, 1, cols - 2, role, "%-*s %-9s %-6s %8d "
			    "%9d %-6s %s", nw, f->name, size, f->channels ==
			    1 ? "gray" : "RGB", f->vertices, f->triangles,
			    f->rig, f->source ? path_basename(f->source) : "-");
		}
		y++;
	}
	if (d.list.nvis == 0)
		draw_text(y, 1, cols - 2, COLOR_DIM, d.list.n == 0 ?
		    "The store holds no sets or faces: import some with "
		    "'avanim import'." : "Nothing matches the filter.");
	if (d.list.filter[0] != '\0')
		draw_text(top + body + 1, 1, cols - 2, COLOR_DIM, "filter: %s "
		    "(%d of %d)", d.list.filter, d.list.nvis, d.list.n);
	y = top + rows - draw_wrap_rows(cols - 2, foot);
	draw_wrap(y, 1, cols - 2, top + rows - y, COLOR_DIM, foot);
	(void)t;
}

/* The audio column that follows the frame's energy: the centre frame's
 * first cepstral coefficient for the 5 x 12 layout, else column 0. */
static size_t
energy_col(const struct featureset *fs)
{
	return fs->audio.cols == 60 ? 24 : 0;
}

static void
draw_set_detail(int top, int rows, int cols)
{
	const struct featureset *fs = &d.fs;
	size_t n = fs->audio.rows;
	size_t first = d.view_first, count = d.view_count ? d.view_count : n;
	int th = (rows - 10) / 5, y = top, plotw = cols - 12;
	static const char *const track_names[VIS_DIMS] = { "w", "h1", "h2" };
	static const enum colour_role track_roles[VIS_DIMS] = {
		COLOR_TRACK_W, COLOR_TRACK_H1, COLOR_TRACK_H2
	};
	double lo, hi;

	if (th < 2)
		th = 2;
	if (th > 6)
		th = 6;
	if (first + count > n)
		first = n > count ? n - count : 0;
	/* A derived track says so first, where a long heading cannot cut
	 * it off. */
	draw_text(y++, 1, cols - 2, COLOR_HEADING, "%s%s%s%s  %zu frames at "
	    "%g fps (%.2f s), %zu speech, %d utterances", fs->name,
	    fs->track_kind ? " (" : "", fs->track_kind ? fs->track_kind : "",
	    fs->track_kind ? " track)" : "", n, fs->fps,
	    fs->fps > 0 ? (double)n / fs->fps : 0.0,
	    featureset_speech_frames(fs), fs->nsegs);
	for (int k = 0; k < VIS_DIMS; k++) {
		if (fs->visual.rows == 0) {
			if (k == 0)
				draw_text(y, 1, cols - 2, COLOR_DIM, "no visual "
				    "track");
			continue;
		}
		draw_range(fs->visual.data + k, VIS_DIMS, n, &lo, &hi);
		draw_text(y, 1, 10, COLOR_NORMAL, "%-3s%6.1f", track_names[k],
		    hi);
		draw_text(y + th - 1, 4, 7, COLOR_DIM, "%6.1f", lo);
		draw_track(y, 11, plotw, th, fs->visual.data + k, VIS_DIMS,
		    first, count, lo, hi, track_roles[k]);
		y += th;
	}
	if (fs->visual.rows == 0)
		y += 1;
	if (fs->audio.cols > 0) {
		size_t c = energy_col(fs);

		draw_range(fs->audio.data + c, fs->audio.cols, n, &lo, &hi);
		draw_text(y, 1, 10, COLOR_NORMAL, "energy");
		draw_track(y, 11, plotw, th, fs->audio.data + c, fs->audio.cols,
		    first, count, lo, hi, COLOR_TRACK_AUDIO);
		y += th;
	}
	/* The utterances as marks under the tracks, the selected one bold. */
	draw_text(y, 1, 10, COLOR_DIM, "utts");
	for (int s = 0; s < fs->nsegs && count > 0; s++) {
		long a = ((long)fs->segs[s].first - (long)first) * plotw /
		    (long)count;
		long b = ((long)fs->segs[s].last - (long)first) * plotw /
		    (long)count;
		int sel = s == list_selected(&d.segs);

		for (long c = a; c <= b; c++)
			if (c >= 0 && c < plotw)
				draw_text(y, 11 + (int)c, 1, sel ?
				    COLOR_SELECTED : COLOR_GOOD, "%s",
				    sel ? "^" : "=");
	}
	y += 1;
	draw_text(y, 1, cols - 2, COLOR_HEADING, "%-5s %6s %6s %6s  %s",
	    "UTT", "FIRST", "LAST", "FRAMES", "LABEL");
	/* The frames the tracks show, where a long name cannot push
	 * them off the line. */
	draw_text(y++, 40, cols - 41, COLOR_DIM, "tracks: frames %zu-%zu",
	    first, first + count - (count > 0));
	list_scroll(&d.segs, top + rows - y);
	d.segs_row = y - top;
	d.segs_rows = top + rows - y;
	for (int r = 0; y < top + rows && d.segs.top + r < d.segs.nvis; r++) {
		int s = d.segs.vis[d.segs.top + r];
		int selected = d.segs.top + r == d.segs.sel;
		const struct segment *g = &fs->segs[s];

		if (selected)
			draw_fill(y, 0, cols, COLOR_SELECTED);
		draw_text(y++, 1, cols - 2, selected ? COLOR_SELECTED :
		    COLOR_NORMAL, "%5d %6d %6d %6d  %s", s, g->first, g->last,
		    g->last - g->first + 1, g->label[0] ? g->label : "-");
	}
}

static void
data_draw(struct tui *t, int top, int rows, int cols)
{
	if (!d.loaded)
		reload(t);
	switch (d.detail) {
	case DETAIL_SET:
		draw_set_detail(top, rows, cols);
		break;
	default:
		draw_list(t, top, rows, cols);
		break;
	}
}

static void
zoom(double factor)
{
	size_t n = d.fs.audio.rows;
	size_t count = d.view_count ? d.view_count : n;
	size_t centre = d.view_first + count / 2;

	count = (size_t)((double)count * factor);
	if (count < 20)
		count = 20;
	if (count >= n) {
		d.view_first = 0;
		d.view_count = 0;
		return;
	}
	d.view_count = count;
	d.view_first = centre > count / 2 ? centre - count / 2 : 0;
	if (d.view_first + count > n)
		d.view_first = n - count;
}

static void
pan(int dir)
{
	size_t n = d.fs.audio.rows;
	size_t count = d.view_count ? d.view_count : n;
	size_t step = count / 4 + 1;

	if (dir < 0)
		d.view_first = d.view_first > step ? d.view_first - step : 0;
	else
		d.view_first = d.view_first + step + count <= n ?
		    d.view_first + step : n - count;
}

static int
set_detail_key(struct tui *t, int action)
{
	int s;

	switch (action) {
	case ACT_LEFT:
		pan(-1);
		return 1;
	case ACT_RIGHT:
		pan(1);
		return 1;
	case ACT_ZOOM_IN:
		zoom(0.5);
		return 1;
	case ACT_ZOOM_OUT:
		zoom(2);
		return 1;
	case TUI_ACT_CLICK:
		return list_click(&d.segs, t->click_row - d.segs_row,
		    d.segs_rows);
	case TUI_ACT_OPEN:
		/* Zoom on the selected utterance. */
		s = list_selected(&d.segs);
		if (s >= 0) {
			int pad = 15;
			int a = d.fs.segs[s].first - pad;

			d.view_first = a > 0 ? (size_t)a : 0;
			d.view_count = (size_t)(d.fs.segs[s].last -
			    d.fs.segs[s].first + 1 + 2 * pad);
			if (d.view_count >= d.fs.audio.rows)
				d.view_count = 0, d.view_first = 0;
		}
		return 1;
	default:
		return list_key(&d.segs, action, t->rows / 2);
	}
}

static int
data_key(struct tui *t, int action, int ch)
{
	if (d.detail != DETAIL_NONE && (ch == 'q' || ch == 27)) {
		close_detail();
		return 1;
	}
	if (action == ACT_PREVIEW) {
		remember_selection(t);
		tui_switch(t, SCREEN_PREVIEW);
		return 1;
	}
	if (d.detail == DETAIL_SET)
		return set_detail_key(t, action);
	if (tui_list_filter_key(t, &d.list, action, ch, row_name, NULL))
		return 1;
	switch (action) {
	case TUI_ACT_OPEN:
		remember_selection(t);
		open_detail(t);
		return 1;
	case TUI_ACT_CLICK: {
		int row = t->click_row - 1;

		/* The faces' heading is no row of the list. */
		if (d.face_head >= 0 && row == d.face_head)
			return 1;
		if (d.face_head >= 0 && row > d.face_head)
			row--;
		if (list_click(&d.list, row, d.list_rows))
			remember_selection(t);
		return 1;
	}
	default:
		if (list_key(&d.list, action, t->rows - 4)) {
			remember_selection(t);
			return 1;
		}
		return 0;
	}
}

static int
data_tick(struct tui *t)
{
	static int polls;

	/* Sets and faces made, deleted or replaced by other processes
	 * show within a couple of seconds: the lists are read again when
	 * the store has changed since they were (a replaced set leaves
	 * the counts as they were). */
	if (d.detail != DETAIL_NONE || ++polls % 8 != 0)
		return 0;
	if (t->store_mark == d.mark)
		return 0;
	reload(t);
	return 1;
}

/* A set's details have keys of their own: the list's are not theirs. */
static const char *
data_hints_now(struct tui *t)
{
	(void)t;
	if (d.detail == DETAIL_SET)
		return "j/k utterance  Enter zoom in  h/l scroll  z/Z zoom  "
		    "p preview  q back";
	return NULL;
}

const struct screen_ops screen_data_ops = {
	.name = "Data",
	.keys = data_keys,
	.enter = data_enter,
	.draw = data_draw,
	.key = data_key,
	.tick = data_tick,
	.leave = data_leave,
	.hints = "Enter open  / filter  p preview  Tab screens",
	.hints_now = data_hints_now,
};
