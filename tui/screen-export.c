/* screen-export.c: the Export screen: render the previewed track to PNG
 * frames, a Y4M, an MP4 or mouth cues in the background with a progress
 * bar, then say where it went; the exports in the store. */
#include "config.h"

#include <curses.h>
#include <dirent.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>

#include "catalog.h"
#include "colour.h"
#include "cue-opts.h"
#include "draw.h"
#include "keys.h"
#include "list.h"
#include "progress.h"
#include "render.h"
#include "workbench.h"

enum {
	ACT_RENDER = TUI_ACT_OWN,
	ACT_FORMAT_NEXT,
	ACT_FORMAT_PREV,
	ACT_OUTPUT,
	ACT_SHEET,
	ACT_SOUND,
	ACT_ZOOM,
	ACT_INTERIOR,
	ACT_HOLD,
	ACT_INBETWEENS
};

static const struct tui_key export_keys[] = {
	{ { '\n', '\r', KEY_ENTER }, ACT_RENDER,
	    "render the track in the background" },
	{ { 'l', KEY_RIGHT }, ACT_FORMAT_NEXT, "the next format: png, y4m, mp4, "
	    "or mouth cues: cues, moho, visemes, live2d, blender, arkit" },
	{ { 'h', KEY_LEFT }, ACT_FORMAT_PREV, "the previous format" },
	{ { 'o' }, ACT_OUTPUT, "type the output: a folder, or the file itself "
	    "(a video's .mp4 or .y4m, or cues' .tsv, .json, .dat or .csv, "
	    "that is not a folder)" },
	{ { 'c' }, ACT_SHEET, "a contact sheet too, or not" },
	{ { 'a' }, ACT_SOUND,
	    "mp4 sound: the set's, none, or a file (then type its path)" },
	{ { 'z' }, ACT_ZOOM, "frames 1, 2, 3 or 4 times the face's size" },
	{ { 'i' }, ACT_INTERIOR,
	    "the open mouth's inside: the rig's, drawn, black or source" },
	{ { 'm' }, ACT_HOLD, "cues: the shortest hold, none or 2 to 4 frames" },
	{ { 'b' }, ACT_INBETWEENS, "cues: the in-betweens G and H, or not" },
	{ { 'j', KEY_DOWN }, TUI_ACT_DOWN, "select the next export" },
	{ { 'k', KEY_UP }, TUI_ACT_UP, "select the previous export" },
	{ { KEY_NPAGE }, TUI_ACT_PGDN, "one page of exports down" },
	{ { KEY_PPAGE }, TUI_ACT_PGUP, "one page of exports up" },
	{ { 0 }, 0, NULL }
};

/* Frames first, then the cue formats (as render's --format names
 * them). */
static const char *const formats[] = { "png", "y4m", "mp4", "cues", "moho",
    "visemes", "live2d", "blender", "arkit" };
#define NFORMATS ((int)(sizeof formats / sizeof formats[0]))
#define FORMAT_Y4M 1
#define FORMAT_MP4 2
#define FORMAT_FIRST_CUES 3

/* The insides --interior takes; 0 is the rig's own (no option). */
static const char *const interiors[] = { "the rig's", "drawn", "black",
    "source" };
#define NINTERIORS ((int)(sizeof interiors / sizeof interiors[0]))

/* The sound of an MP4: the set's own, none, or a file typed in. */
enum { SOUND_SET, SOUND_NONE, SOUND_FILE, NSOUNDS };

static struct {
	struct export_record *list;
	size_t n;
	struct tui_list rows;
	int format;
	int sheet;
	int zoom;		/* 1 to 4 */
	int interior;		/* an index in interiors */
	int hold;		/* cues: --min-hold, 0 for none */
	int no_inbetweens;	/* cues: --no-inbetweens */
	int sound;		/* SOUND_SET, ... */
	char sound_file[512];
	char out[512];
	int out_typed;		/* out was typed, not made from the track */
	int out_editing;	/* out is being typed in the status line */
	char face[TUI_NAME_MAX];
	size_t frames;		/* of the track to render */
	int width, height;	/* of the face */
	pid_t pid;		/* the last render started from here, or 0 */
	int running;		/* and whether it still runs */
	double started;		/* monotonic s */
	int rows_row;		/* body row of the first export drawn */
	int rows_shown;		/* and how many rows the list has */
	int loaded;
} x;

static const char *
export_name(void *ctx, int i)
{
	(void)ctx;
	return x.list[i].path;
}

static int
reload(struct tui *t)
{
	struct averr err;
	struct export_record *list;
	size_t n;

	if (app_exports(t->st, &list, &n, &err) != 0) {
		tui_error(t, "%s", err.msg);
		return 0;
	}
	if (x.list != NULL)
		app_exports_free(x.list, x.n);
	x.list = list;
	x.n = n;
	list_update(&x.rows, (int)n, export_name, NULL);
	return 1;
}

/* The track and face the render would use, from the other screens. */
static void
pick(struct tui *t)
{
	struct averr err;
	struct set_summary *s;
	struct face_summary *f;
	size_t ns, nf;

	x.frames = 0;
	x.face[0] = '\0';
	if (app_sets(t->st, &s, &ns, &err) == 0) {
		for (size_t k = 0; k < ns; k++)
			if (strcmp(s[k].name, t->sel.set) == 0)
				x.frames = s[k].frames;
		app_sets_free(s, ns);
	}
	if (app_faces(t->st, &f, &nf, &err) == 0) {
		for (size_t k = 0; k < nf; k++)
			if (k == 0 || strcmp(f[k].name, t->sel.face) == 0) {
				snprintf(x.face, sizeof x.face, "%s",
				    f[k].name);
				x.width = f[k].width;
				x.height = f[k].height;
			}
		app_faces_free(f, nf);
	}
	if (x.out[0] == '\0')
		x.out_typed = 0;	/* emptied (Esc): made from the track */
	if (!x.out_typed && t->sel.set[0] != '\0') {
		/* export-RUN-SET, with the set's slashes as dashes. */
		snprintf(x.out, sizeof x.out, "export-%s%s%s",
		    t->sel.run, t->sel.run[0] ? "-" : "", t->sel.set);
		for (char *c = x.out; *c != '\0'; c++)
			if (*c == '/')
				*c = '-';
	}
}

static void
export_enter(struct tui *t)
{
	if (x.zoom < 1)
		x.zoom = 1;
	pick(t);
	reload(t);
	x.loaded = 1;
}

static void
export_leave(struct tui *t)
{
	(void)t;
	if (x.list != NULL)
		app_exports_free(x.list, x.n);
	x.list = NULL;
	x.n = 0;
	list_free(&x.rows);
	x.loaded = 0;
}

/* Whether the shortest hold and the in-betweens apply to the format
 * chosen: the cue formats of mouth shapes (cues, moho, blender); png,
 * y4m and mp4 are frames, and visemes, live2d and arkit each frame's
 * weights, which they would not change (render refuses them there). */
static int
timing_applies(void)
{
	enum cue_format f;

	return x.format >= FORMAT_FIRST_CUES &&
	    cue_format_parse(formats[x.format], &f) == 0 &&
	    cue_format_has_shapes(f);
}

/* What the output names: a folder (0), the video file itself (1), or
 * one file of the cue format chosen (2), as render decides it for its
 * -o; or -1 when it cannot hold what is asked (the app's reason in
 * err). */
static int
output_kind(struct averr *err)
{
	struct cue_format_choice c = { CUE_NONE, RENDER_PNG, 1 };
	enum render_format ext;
	int to_file = render_output_file(x.out, &ext), kind;

	if (cue_format_arg(formats[x.format], &c.cues, &c.format, err) != 0 ||
	    cue_output_check(x.out, to_file, c.cues != CUE_NONE, x.sheet,
	    c.format, err) != 0 ||
	    (kind = cue_format_for_output(&c, x.out, err)) < 0)
		return -1;
	return to_file ? 1 : kind == 1 ? 2 : 0;
}

/* The format a file's name tells (talk.mp4, take.dat), as the
 * format's index; -1 for a folder or a name that tells none. */
static int
format_of_output(void)
{
	enum render_format ext;
	enum cue_format told = CUE_NONE;
	struct stat sb;

	if (x.out[0] == '\0' || (stat(x.out, &sb) == 0 && S_ISDIR(sb.st_mode)))
		return -1;
	if (render_output_file(x.out, &ext))
		return ext == RENDER_MP4 ? FORMAT_MP4 : FORMAT_Y4M;
	if (cue_file_ext(x.out))
		cue_file_part(CUE_NONE, x.out, &told);
	for (int k = FORMAT_FIRST_CUES; told != CUE_NONE && k < NFORMATS; k++)
		if (strcmp(formats[k], cue_format_name(told)) == 0)
			return k;
	return -1;
}

static void
start_render(struct tui *t)
{
	char zoom[16], hold[16];
	char *argv[28];
	int a = 0, timing = timing_applies(), kind;
	struct averr err;
	pid_t pid;

	if (x.running) {
		tui_error(t, "a render from here is still running");
		return;
	}
	if (t->sel.set[0] == '\0' || x.face[0] == '\0' || x.out[0] == '\0') {
		tui_error(t, "choose a set (and a run) on Preview, and have a "
		    "face");
		return;
	}
	if ((kind = output_kind(&err)) < 0) {
		tui_error(t, "%s", err.msg);
		return;
	}
	argv[a++] = "render";
	if (t->sel.run[0] != '\0') {
		argv[a++] = t->sel.run;
		argv[a++] = "--on";
		argv[a++] = t->sel.set;
	} else {
		/* The set's own track: render reads it from the set, as
		 * 'render --on SET' does, so that an MP4 has the set's sound
		 * and cues end where it does. */
		argv[a++] = "--on";
		argv[a++] = t->sel.set;
	}
	argv[a++] = "--face";
	argv[a++] = x.face;
	argv[a++] = "-o";
	argv[a++] = x.out;
	argv[a++] = "--format";
	argv[a++] = (char *)formats[x.format];
	if (x.sheet)
		argv[a++] = "--sheet";
	if (x.zoom > 1) {
		snprintf(zoom, sizeof zoom, "%d", x.zoom);
		argv[a++] = "--zoom";
		argv[a++] = zoom;
	}
	if (x.interior > 0) {
		argv[a++] = "--interior";
		argv[a++] = (char *)interiors[x.interior];
	}
	if (timing && x.hold > 0) {
		snprintf(hold, sizeof hold, "%d", x.hold);
		argv[a++] = "--min-hold";
		argv[a++] = hold;
	}
	if (timing && x.no_inbetweens)
		argv[a++] = "--no-inbetweens";
	if (x.format == FORMAT_MP4 && x.sound == SOUND_NONE)
		argv[a++] = "--no-audio";
	if (x.format == FORMAT_MP4 && x.sound == SOUND_FILE) {
		if (x.sound_file[0] == '\0') {
			tui_error(t, "type the sound file's path (a)");
			return;
		}
		argv[a++] = "--audio";
		argv[a++] = x.sound_file;
	}
	argv[a] = NULL;
	pid = tui_spawn(t, argv);
	if (pid > 0) {
		x.pid = pid;
		x.running = 1;
		x.started = progress_now();
		tui_status(t, "rendering %s %s", kind == 1 ? "the video file" :
		    kind == 2 ? "the cue file" : "into", x.out);
	}
}

/* name, or the file name a temporary file of the running render
 * (".avanim-tmp-PID-N-NAME") will have; NULL for another's. */
static const char *
final_name(const char *name)
{
	char mark[64];
	const char *p;
	int n = snprintf(mark, sizeof mark, ".avanim-tmp-%ld-", (long)x.pid);

	if (strncmp(name, ".avanim-tmp-", 12) != 0)
		return name;
	if (strncmp(name, mark, (size_t)n) != 0 ||
	    (p = strchr(name + n, '-')) == NULL)
		return NULL;
	return p + 1;
}

/* How many frames of the running render are written: PNG files in the
 * folder, or the Y4M's frames by its size (the folder's video.y4m, or
 * the video file itself), counting the files under their temporary
 * names; -1 when it cannot tell. */
static long
frames_written(void)
{
	char dir[sizeof x.out];
	const char *file = "video.y4m", *name, *slash;
	enum render_format ext;
	struct dirent *de;
	struct stat sb;
	long n = 0;
	DIR *d;

	snprintf(dir, sizeof dir, "%s", x.out);
	if (render_output_file(x.out, &ext)) {
		/* the file's folder, where its temporary file is */
		slash = strrchr(x.out, '/');
		file = slash != NULL ? slash + 1 : x.out;
		if (slash == NULL)
			snprintf(dir, sizeof dir, ".");
		else
			dir[slash == x.out ? 1 : slash - x.out] = '\0';
	}
	if ((x.format != 0 && x.format != FORMAT_Y4M) ||
	    (x.format == FORMAT_Y4M && x.width <= 0))
		return -1;
	if ((d = opendir(dir)) == NULL)
		return 0;
	while ((de = readdir(d)) != NULL) {
		char path[sizeof dir + 300];

		if ((name = final_name(de->d_name)) == NULL)
			continue;
		if (x.format == 0) {
			n += strncmp(name, "frame_", 6) == 0;
			continue;
		}
		snprintf(path, sizeof path, "%s/%s", dir, de->d_name);
		if (strcmp(name, file) != 0 || stat(path, &sb) != 0)
			continue;
		/* 4:2:0 frames (chroma planes of half the size, rounded
		 * up) after a "FRAME\n" each. */
		n = (long)(sb.st_size / ((long)x.width * x.height + 2L *
		    ((x.width + 1) / 2) * ((x.height + 1) / 2) + 6));
		break;
	}
	closedir(d);
	return n;
}

/* The export the running render recorded, or NULL. */
static const struct export_record *
mine(void)
{
	for (size_t k = 0; k < x.n; k++)
		if (x.pid != 0 && x.list[k].pid == x.pid)
			return &x.list[k];
	return NULL;
}

/* The sound row: what an MP4 gets. */
static void
draw_sound(int y, int cols)
{
	int c = x.format == FORMAT_MP4 ? COLOR_NORMAL : COLOR_DIM;

	if (x.sound == SOUND_SET)
		draw_text(y, 3, cols - 4, c, "sound   the set's own (kept in "
		    "the store)%s", x.format == FORMAT_MP4 ? "" : ", mp4 only");
	else if (x.sound == SOUND_NONE)
		draw_text(y, 3, cols - 4, c, "sound   none");
	else
		draw_text(y, 3, cols - 4, c, "sound   file %s", x.sound_file[0] ?
		    x.sound_file : "(type it: a)");
}

/* The most rows the reason a render failed takes. */
#define FAILED_ROWS_MAX 4

static void
export_draw(struct tui *t, int top, int rows, int cols)
{
	const struct export_record *m;
	const char *failed;
	char note[32];
	int y = top, body;

	if (!x.loaded)
		export_enter(t);
	draw_text(y++, 1, cols - 2, COLOR_HEADING, "Render");
	if (t->sel.run[0] != '\0')
		draw_text(y++, 3, cols - 4, COLOR_NORMAL, "track   %s on %s "
		    "(%zu frames)", t->sel.run, t->sel.set, x.frames);
	else if (t->sel.set[0] != '\0')
		draw_text(y++, 3, cols - 4, COLOR_NORMAL, "track   the own "
		    "track of %s (%zu frames)", t->sel.set, x.frames);
	else
		draw_text(y++, 3, cols - 4, COLOR_DIM, "track   none: choose "
		    "one on the Preview screen");
	draw_text(y++, 3, cols - 4, COLOR_NORMAL, "face    %s", x.face[0] ?
	    x.face : "(none)");
	draw_text(y, 3, 8, COLOR_NORMAL, "format");
	for (int k = 0, cx = 11; k < NFORMATS && cx < cols - 2; k++) {
		int w = (int)strlen(formats[k]) + 2;

		draw_text(y, cx, w, k == x.format ? COLOR_SELECTED :
		    COLOR_NORMAL, " %s ", formats[k]);
		cx += w + 1;
	}
	y++;
	draw_text(y++, 3, cols - 4, COLOR_NORMAL, "look    %s sheet, zoom %d, "
	    "inside %s", x.sheet ? "a" : "no", x.zoom, interiors[x.interior]);
	/* dimmed, and said, where render would not take them */
	if (timing_applies())
		note[0] = '\0';
	else if (x.format < FORMAT_FIRST_CUES)
		snprintf(note, sizeof note, " (cue formats only)");
	else
		snprintf(note, sizeof note, " (not for %s)", formats[x.format]);
	draw_text(y++, 3, cols - 4, note[0] ? COLOR_DIM : COLOR_NORMAL,
	    "cues    shortest hold %s, in-betweens %s%s", x.hold > 0 ?
	    (x.hold == 2 ? "2 frames" : x.hold == 3 ? "3 frames" :
	    "4 frames") : "none", x.no_inbetweens ? "no" : "yes", note);
	{
		enum render_format ext;
		struct averr err;
		int kind = x.out[0] != '\0' ? output_kind(&err) : 0;

		/* a file refused for the format: still the file it names */
		if ((kind < 0 || kind == 1) && x.out[0] != '\0')
			kind = render_output_file(x.out, &ext);
		draw_text(y++, 3, cols - 4, COLOR_NORMAL, "output  %s  (%s)",
		    x.out, kind == 2 ? "a file of cues" : kind != 1 ?
		    "a folder" : ext == RENDER_MP4 ? "the MP4 video file" :
		    "the Y4M video file");
	}
	draw_sound(y++, cols);
	if (((m = mine()) != NULL && strcmp(m->status, "running") != 0) ||
	    (x.running && !tui_job_alive(x.pid)))
		x.running = 0;
	if (x.running) {
		long done = frames_written();

		if (done >= 0 && x.frames > 0) {
			draw_bar(y, 3, cols - 20, (double)done / x.frames,
			    COLOR_BUSY);
			draw_text(y, cols - 16, 15, COLOR_BUSY, " %ld/%zu", done,
			    x.frames);
		} else {
			draw_text(y, 3, cols - 4, COLOR_BUSY, "rendering, %.0f s",
			    progress_now() - x.started);
		}
		t->wake_ms = 100;
	} else if ((failed = tui_job_failed(x.pid)) != NULL) {
		/* why the render failed, whole: the status line has a row */
		int n = draw_wrap_rows(cols - 4, failed);

		n = n < 1 ? 1 : n > FAILED_ROWS_MAX ? FAILED_ROWS_MAX : n;
		draw_wrap(y, 3, cols - 4, n, COLOR_BAD, failed);
		y += n - 1;
	} else if (m != NULL) {
		draw_text(y, 3, cols - 4, strcmp(m->status, "done") == 0 ?
		    COLOR_GOOD : COLOR_BAD, "%s: %lld frames in %s", m->status,
		    (long long)m->frames, m->path);
	}
	y += 2;
	draw_text(y++, 1, cols - 2, COLOR_HEADING, "%-11s %-10s %-6s %6s %-9s "
	    "%s", "EXPORT", "STATUS", "FORMAT", "FRAMES", "SIZE", "PATH");
	body = top + rows - y;
	x.rows_row = y - top;
	x.rows_shown = body;
	list_scroll(&x.rows, body);
	for (int r = 0; r < body && x.rows.top + r < x.rows.nvis; r++) {
		const struct export_record *e =
		    &x.list[x.rows.vis[x.rows.top + r]];
		int sel = x.rows.top + r == x.rows.sel;
		char size[32];

		/* The size starts under its heading, whatever its digits. */
		snprintf(size, sizeof size, "%dx%d", e->width, e->height);
		if (sel)
			draw_fill(y, 0, cols, COLOR_SELECTED);
		draw_text(y++, 1, cols - 2, sel ? COLOR_SELECTED : COLOR_NORMAL,
		    "export-%-4lld %-10s %-6s %6lld %-9s %s",
		    (long long)e->id, e->status, e->format,
		    (long long)e->frames, size, e->path);
	}
	if (x.n == 0)
		draw_text(y, 1, cols - 2, COLOR_DIM, "No exports yet.");
}

static int
export_key(struct tui *t, int action, int ch)
{
	(void)ch;
	switch (action) {
	case ACT_RENDER:
		start_render(t);
		return 1;
	case ACT_FORMAT_NEXT:
	case ACT_FORMAT_PREV:
		x.format = (x.format + (action == ACT_FORMAT_NEXT ? 1 :
		    NFORMATS - 1)) % NFORMATS;
		return 1;
	case ACT_OUTPUT:
		tui_edit_begin(t, "output (a folder, or a video's or cues' file): ",
		    x.out, sizeof x.out);
		x.out_typed = 1;
		x.out_editing = 1;
		return 1;
	case ACT_SHEET:
		x.sheet = !x.sheet;
		return 1;
	case ACT_ZOOM:
		x.zoom = x.zoom % 4 + 1;
		return 1;
	case ACT_INTERIOR:
		x.interior = (x.interior + 1) % NINTERIORS;
		return 1;
	case ACT_HOLD:
	case ACT_INBETWEENS:
		if (action == ACT_HOLD)
			x.hold = x.hold == 0 ? 2 : x.hold == 4 ? 0 :
			    x.hold + 1;
		else
			x.no_inbetweens = !x.no_inbetweens;
		/* kept for the shape formats, said not to apply here */
		if (x.format >= FORMAT_FIRST_CUES && !timing_applies())
			tui_status(t, "the hold and in-betweens are for cues, "
			    "moho and blender, not %s", formats[x.format]);
		return 1;
	case ACT_SOUND:
		x.sound = (x.sound + 1) % NSOUNDS;
		if (x.sound == SOUND_FILE)
			tui_edit_begin(t, "sound file: ", x.sound_file,
			    sizeof x.sound_file);
		return 1;
	case TUI_ACT_CLICK:
		list_click(&x.rows, t->click_row - x.rows_row, x.rows_shown);
		return 1;
	case TUI_ACT_FILTER:
		/* The output typed in the status line changed; an emptied
		 * one goes back to the default when typing ends, and a
		 * video file's format is its extension's, as render's -o. */
		if (t->edit == NULL && x.out_editing) {
			int f;

			x.out_editing = 0;
			if (x.out[0] == '\0')
				pick(t);
			else if ((f = format_of_output()) >= 0)
				x.format = f;
		}
		return 1;
	default:
		return list_key(&x.rows, action, t->rows / 2);
	}
}

static int
export_tick(struct tui *t)
{
	static int polls;

	if (!x.running && ++polls % 4 != 0)
		return 0;
	return reload(t);
}

const struct screen_ops screen_export_ops = {
	.name = "Export",
	.keys = export_keys,
	.enter = export_enter,
	.draw = export_draw,
	.key = export_key,
	.tick = export_tick,
	.tick_always = 1,	/* the elapsed time of a render */
	.leave = export_leave,
	.hints = "Enter render  h/l format  o output  c sheet  a sound  z/i look",
};
