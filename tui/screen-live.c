/* screen-live.c: the Live screen: the mouth of the run chosen on Runs, or
 * of the phones recognised, while sound comes from the sound card or a
 * file at its pace, drawn as live's terminal view draws it. */
#include "config.h"

#include <curses.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "colour.h"
#include "draw.h"
#include "face-load.h"
#include "face.h"
#include "image.h"
#include "keys.h"
#include "live.h"
#include "rig.h"
#include "termview.h"
#include "workbench.h"

enum {
	ACT_START = TUI_ACT_OWN,
	ACT_STOP,
	ACT_INPUT,
	ACT_SOUND_CARD,
	ACT_PHONES
};

static const struct tui_key live_keys[] = {
	{ { 's', '\n', '\r', KEY_ENTER }, ACT_START, "start a take: the run "
	    "chosen on Runs, from the input" },
	{ { 'x', ' ' }, ACT_STOP, "stop the take (q and Esc stop it too)" },
	{ { 'i' }, ACT_INPUT, "type the input: a sound file, fed at its pace, "
	    "or alsa[:DEVICE]" },
	{ { 'a' }, ACT_SOUND_CARD, "the input: the sound card (ALSA's default "
	    "device)" },
	{ { 'p' }, ACT_PHONES, "switch between the run chosen on Runs and the "
	    "phones PocketSphinx recognises as the sound comes (no run)" },
	{ { 0 }, 0, NULL }
};

/* The input a take reads, as live's --input spells it. */
#define INPUT_MAX 1024

/* What the screen shows: the last frame of a take (or the face at rest
 * before the first), its status lines, and the last take's end. */
static struct {
	char input[INPUT_MAX];
	struct image pic;		/* a copy of the frame drawn */
	struct termview_status st;
	char source[INPUT_MAX];
	int have_status;
	int running;
	char face_for[TUI_NAME_MAX];	/* the face pic is at rest of */
	char ended[AVERR_MAX];		/* how the last take ended, or "" */
	int refused;			/* ended is why it could not start */
	int phones;			/* the phones instead of a run */
} lv = { .input = "alsa" };

static const char *const running_keys = "x stops";

/* The face chosen (or the drawn mouth) at rest, as the picture, unless
 * it is that already. */
static void
load_rest(struct tui *t)
{
	struct face f;
	struct rig rig;
	struct averr err;

	if (lv.pic.px != NULL && strcmp(lv.face_for, t->sel.face) == 0)
		return;
	face_init(&f);
	memset(&rig, 0, sizeof rig);
	if (app_face_load(t->st, t->sel.face[0] != '\0' ? t->sel.face : NULL,
	    0, &f, &rig, &err) != 0) {
		tui_error(t, "%s", err.msg);
	} else {
		image_free(&lv.pic);
		lv.pic = f.image;
		memset(&f.image, 0, sizeof f.image);
		lv.have_status = 0;
		snprintf(lv.face_for, sizeof lv.face_for, "%s", t->sel.face);
	}
	face_free(&f);
	rig_free(&rig);
}

static void
live_enter(struct tui *t)
{
	load_rest(t);
}

static void
live_leave(struct tui *t)
{
	(void)t;
	image_free(&lv.pic);
	lv.face_for[0] = '\0';
}

/* Keep a copy of the frame img: the screen draws from it, also once the
 * take is over. */
static int
keep_picture(const struct image *img)
{
	size_t n = (size_t)img->width * (size_t)img->height *
	    (size_t)img->channels;

	if (lv.pic.px == NULL || lv.pic.width != img->width ||
	    lv.pic.height != img->height || lv.pic.channels != img->channels) {
		struct averr err;

		image_free(&lv.pic);
		if (image_init(&lv.pic, img->width, img->height, img->channels,
		    &err) != 0)
			return -1;
	}
	memcpy(lv.pic.px, img->px, n);
	return 0;
}

/* The keys while a take plays: 1 to stop it. */
static int
take_keys(struct tui *t)
{
	int ch;

	while ((ch = getch()) != ERR) {
		if (ch == KEY_RESIZE) {
			tui_draw_now(t);
			continue;
		}
		if (tui_key_lookup(live_keys, ch) == ACT_STOP || ch == 'q' ||
		    ch == 27)
			return 1;
	}
	return 0;
}

/* live's view hook: each frame into the picture and the status lines,
 * drawn at once; keys between. */
static int
take_view(void *ctx, const struct image *img, const struct termview_status *st)
{
	struct tui *t = ctx;

	if (img != NULL) {
		if (keep_picture(img) != 0) {
			tui_error(t, "out of memory for the frame");
			return 1;
		}
		lv.st = *st;
		snprintf(lv.source, sizeof lv.source, "%s", st->source);
		lv.st.source = lv.source;
		lv.st.keys = running_keys;
		lv.have_status = 1;
		tui_draw_now(t);
	}
	return take_keys(t);
}

/* What moves the mouth, for the header and the status line. */
static const char *
mapping_name(const struct tui *t)
{
	if (lv.phones)
		return "phones";
	return t->sel.run[0] != '\0' ? t->sel.run : "(none: v on Runs)";
}

/* Run a take from the input until it ends or is stopped, drawing as it
 * goes; its end in the status line. */
static void
start_take(struct tui *t)
{
	struct live_opts o;
	struct live_result res;
	struct averr err;
	const char *in = lv.input;
	int rc;

	if (!lv.phones && t->sel.run[0] == '\0') {
		tui_error(t, "no run chosen: choose one on Runs (v on a run), "
		    "or p for the phones");
		return;
	}
	memset(&o, 0, sizeof o);
	o.run = lv.phones ? NULL : t->sel.run;
	o.phones = lv.phones;
	o.lookahead_ms = -1;
	if (in[0] == '\0' || strcmp(in, "alsa") == 0) {
		o.source = LIVE_ALSA;
	} else if (strncmp(in, "alsa:", 5) == 0) {
		o.source = LIVE_ALSA;
		o.device = in + 5;
	} else {
		o.source = LIVE_FILE;
		o.file = in;
	}
	o.out = LIVE_OUT_VIEW;
	o.face = t->sel.face[0] != '\0' ? t->sel.face : NULL;
	o.max_latency_ms = LIVE_MAX_LATENCY_MS;
	o.stopped = tui_signalled;
	o.view = take_view;
	o.view_ctx = t;
	lv.running = 1;
	/* the last take's status goes; its picture stays until a frame */
	lv.have_status = 0;
	lv.ended[0] = '\0';
	lv.refused = 0;
	tui_status(t, "%s live from %s: x stops", mapping_name(t),
	    o.source == LIVE_FILE ? o.file : "the sound card");
	tui_draw_now(t);
	timeout(0);
	rc = app_live(t->db_path, &o, &res, &err);
	lv.running = 0;
	if (lv.have_status)
		lv.st.keys = "s starts again";
	if (rc != 0) {
		/* the whole line in the body, its start in the status line */
		snprintf(lv.ended, sizeof lv.ended, "%s", err.msg);
		lv.refused = 1;
		tui_error(t, "%s", err.msg);
		return;
	}
	snprintf(lv.ended, sizeof lv.ended, "%s after %zu frames (%.1f s): "
	    "latency median %.1f ms, 95%% %.1f ms (lookahead %.0f ms), %zu "
	    "dropped", res.end == LIVE_END_STREAM ? "the sound ended" :
	    "stopped", res.frames, res.seconds, res.median_ms, res.p95_ms,
	    res.lookahead_ms, res.dropped);
	tui_status(t, "%s: %s", mapping_name(t), lv.ended);
}

static void
live_draw(struct tui *t, int top, int rows, int cols)
{
	char level[TERMVIEW_LINE_MAX], info[TERMVIEW_LINE_MAX];
	/* the run, a message of two rows, the picture, two status lines */
	int prow = rows - 5;
	unsigned char *rgb;

	draw_text(top, 0, cols, COLOR_HEADING, "%s %s   input %s   face %s",
	    lv.phones ? "Phones" : "Run", lv.phones ? "(PocketSphinx)" :
	    mapping_name(t), lv.input[0] != '\0' ? lv.input : "alsa",
	    t->sel.face[0] != '\0' ? t->sel.face : "the drawn mouth");
	draw_wrap(top + 1, 0, cols, 2, lv.running ? COLOR_BUSY :
	    lv.refused ? COLOR_BAD : COLOR_DIM, lv.running ? "playing: x "
	    "stops" : lv.ended[0] != '\0' ? lv.ended : "s starts a take, i "
	    "sets the input");
	if (prow < 1 || lv.pic.px == NULL)
		return;
	rgb = malloc((size_t)cols * (size_t)prow * 2 * 3);
	if (rgb == NULL)
		return;
	/* the terminal view's picture, as live draws it, in curses cells */
	termview_pixels(&lv.pic, cols, 2 * prow, rgb);
	draw_cells(top + 3, 0, cols, prow, rgb, lv.pic.channels == 3);
	free(rgb);
	if (!lv.have_status)
		return;
	termview_lines(&lv.st, cols, level, info);
	draw_text(top + 3 + prow, 0, cols, COLOR_NORMAL, "%s", level);
	draw_text(top + 4 + prow, 0, cols, COLOR_NORMAL, "%s", info);
}

static int
live_key(struct tui *t, int action, int ch)
{
	(void)ch;
	switch (action) {
	case ACT_START:
		start_take(t);
		return 1;
	case ACT_STOP:
		tui_status(t, "no take is playing");
		return 1;
	case ACT_INPUT:
		tui_edit_begin(t, "input (a sound file or alsa[:DEVICE]): ",
		    lv.input, sizeof lv.input);
		return 1;
	case ACT_SOUND_CARD:
		snprintf(lv.input, sizeof lv.input, "alsa");
		return 1;
	case ACT_PHONES:
		lv.phones = !lv.phones;
		tui_status(t, lv.phones ? "takes use the phones PocketSphinx "
		    "recognises: p for the run again" : "takes use the run "
		    "chosen on Runs");
		return 1;
	case TUI_ACT_FILTER:
		/* the input as it is typed */
		return 1;
	default:
		return 0;
	}
}

const struct screen_ops screen_live_ops = {
	.name = "Live",
	.keys = live_keys,
	.enter = live_enter,
	.draw = live_draw,
	.key = live_key,
	.leave = live_leave,
	.hints = "s start  x stop  i input  a sound card  p phones/run",
};
