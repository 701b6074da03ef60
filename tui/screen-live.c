/* screen-live.c: the Live screen: the mouth of the run chosen on Runs, or
 * of the phones recognised, while sound comes from the sound card or a
 * file at its pace, drawn as live's terminal view draws it; a take kept
 * in the store on request, as live --record keeps it. */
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
#include "text.h"
#include "vmc.h"
#include "workbench.h"

enum {
	ACT_START = TUI_ACT_OWN,
	ACT_STOP,
	ACT_INPUT,
	ACT_SOUND_CARD,
	ACT_PHONES,
	ACT_RECORD,
	ACT_VMC,
	ACT_VMC_NAMES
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
	{ { 'R' }, ACT_RECORD, "keep the next take in the store: type the "
	    "set's name (an earlier take of that name is replaced; Esc: none)" },
	{ { 'o' }, ACT_VMC, "send each take's mouth to a VMC receiver too (a "
	    "VRM avatar), as live --out vmc: type its HOST[:PORT] (default "
	    "port " VMC_PORT "; empty: none)" },
	{ { 'n' }, ACT_VMC_NAMES, "the blendshapes sent: vrm0 (A I U E O), "
	    "vrm1 (aa ih ou ee oh) or arkit (ARKit's mouth)" },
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
	char record[NAME_MAX_BYTES + 1];	/* the set to keep the next
						 * take as, or "" */
	int record_editing;		/* record is being typed */
	char vmc[VMC_HOST_MAX + VMC_PORT_MAX + 4];	/* the VMC receiver
						 * takes go to too, or "" */
	int vmc_names;			/* an enum vmc_names */
	int vmc_editing;		/* vmc is being typed */
} lv = { .input = "alsa" };

static const char *const running_keys = "x stops";

/* err from live's --to said as the VMC receiver's, the option's name
 * not being the workbench's. */
static void
vmc_error(struct averr *err)
{
	char msg[AVERR_MAX];

	if (strncmp(err->msg, "--to ", 5) != 0)
		return;
	snprintf(msg, sizeof msg, "the VMC receiver %s", err->msg + 5);
	snprintf(err->msg, sizeof err->msg, "%s", msg);
}

/* The VMC receiver lv.vmc names, checked as live's --to is: 0, or -1
 * with what is wrong in err, said as the receiver's. */
static int
vmc_check(struct averr *err)
{
	char host[VMC_HOST_MAX], port[VMC_PORT_MAX];

	if (vmc_dest_parse(lv.vmc, host, port, err) == 0)
		return 0;
	vmc_error(err);
	return -1;
}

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
	char name[sizeof lv.record];
	int rc, n;

	if (!lv.phones && t->sel.run[0] == '\0') {
		tui_error(t, "no run chosen: choose one on Runs (v on a run), "
		    "or p for the phones");
		return;
	}
	/* before any sound, as live does: a name the store refuses would
	 * lose the take */
	if (lv.record[0] != '\0' && name_check(lv.record, "the take's set "
	    "name", &err) != 0) {
		tui_error(t, "%s (R to change it)", err.msg);
		return;
	}
	if (lv.vmc[0] != '\0' && vmc_check(&err) != 0) {
		if (snprintf(lv.ended, sizeof lv.ended, "%s (o to change it)",
		    err.msg) >= (int)sizeof lv.ended)
			snprintf(lv.ended, sizeof lv.ended, "%s", err.msg);
		lv.refused = 1;
		tui_error(t, "%s", lv.ended);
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
	if (lv.vmc[0] != '\0') {
		o.vmc_too = 1;
		o.vmc_to = lv.vmc;
		o.vmc_names = (enum vmc_names)lv.vmc_names;
	}
	/* the name, kept for the end's line: lv.record is for one take */
	snprintf(name, sizeof name, "%s", lv.record);
	o.record = name[0] != '\0' ? name : NULL;
	lv.running = 1;
	/* the last take's status goes; its picture stays until a frame */
	lv.have_status = 0;
	lv.ended[0] = '\0';
	lv.refused = 0;
	tui_status(t, "%s live from %s%s%s: x stops", mapping_name(t),
	    o.source == LIVE_FILE ? o.file : "the sound card", o.record !=
	    NULL ? ", kept as the set " : "", o.record != NULL ? o.record : "");
	tui_draw_now(t);
	timeout(0);
	rc = app_live(t->db_path, &o, &res, &err);
	lv.running = 0;
	if (lv.have_status)
		lv.st.keys = "s starts again";
	if (o.record != NULL) {
		struct store_counts c;
		struct averr cerr;

		/* the set is in the store now: the header counts it */
		if (app_store_counts(t->st, &c, &cerr) == 0)
			t->counts = c;
		/* the name is for one take; one refused before any frame
		 * stays for the next */
		if (rc == 0 || res.frames > 0)
			lv.record[0] = '\0';
	}
	if (rc != 0) {
		/* the whole line in the body, its start in the status line */
		if (o.vmc_too)
			vmc_error(&err);
		snprintf(lv.ended, sizeof lv.ended, "%s", err.msg);
		lv.refused = 1;
		tui_error(t, "%s", err.msg);
		return;
	}
	/* ended as live's last line says it; a take x, q or Esc ended is
	 * "stopped" */
	live_end_line(&o, &res, "stopped", lv.ended, sizeof lv.ended);
	n = (int)strlen(lv.ended);
	if (o.record != NULL && n > 0 && (size_t)n < sizeof lv.ended) {
		if (res.kept > 0)
			snprintf(lv.ended + n, sizeof lv.ended - (size_t)n,
			    "; %zu frame%s kept in the set %s", res.kept,
			    text_plural((long long)res.kept), name);
		else
			snprintf(lv.ended + n, sizeof lv.ended - (size_t)n,
			    "; no take kept as %s: no frame was made", name);
	}
	if (o.vmc_too) {
		/* the avatar's counts first in the status line, which is one
		 * row; the whole end in the body */
		char sent[sizeof res.vmc_dest + 160];

		snprintf(sent, sizeof sent, "%zu sent to %s as %s, %zu "
		    "refused%s", res.sent, res.vmc_dest,
		    vmc_names_words[lv.vmc_names], res.refused, res.refused >
		    0 ? " (is a receiver listening there?)" : "");
		tui_status(t, "%s: %s; %s", mapping_name(t), sent, lv.ended);
		n = (int)strlen(lv.ended);
		if ((size_t)n < sizeof lv.ended)
			snprintf(lv.ended + n, sizeof lv.ended - (size_t)n,
			    "; %s", sent);
		return;
	}
	tui_status(t, "%s: %s", mapping_name(t), lv.ended);
}

/* The most rows the message over the picture takes (a take kept
 * beside the store names its file and the command to bring it in). */
#define MESSAGE_ROWS_MAX 5

static void
live_draw(struct tui *t, int top, int rows, int cols)
{
	char level[TERMVIEW_LINE_MAX], info[TERMVIEW_LINE_MAX];
	char playing[NAME_MAX_BYTES + 64];
	const char *msg;
	/* the run, the message (the take to keep, the VMC receiver, a
	 * line of two rows or more), the picture, two status lines */
	int keep = !lv.running && lv.record[0] != '\0', mrows, prow;
	int vmc = lv.vmc[0] != '\0', extra = keep + vmc;
	unsigned char *rgb;

	draw_text(top, 0, cols, COLOR_HEADING, "%s %s   input %s   face %s",
	    lv.phones ? "Phones" : "Run", lv.phones ? "(PocketSphinx)" :
	    mapping_name(t), lv.input[0] != '\0' ? lv.input : "alsa",
	    t->sel.face[0] != '\0' ? t->sel.face : "the drawn mouth");
	if (lv.running && lv.record[0] != '\0')
		snprintf(playing, sizeof playing, "playing, kept as the set "
		    "%s: x stops", lv.record);
	else
		snprintf(playing, sizeof playing, "playing: x stops");
	msg = lv.running ? playing : lv.ended[0] != '\0' ? lv.ended :
	    "s starts a take, i sets the input, R keeps the next take";
	mrows = draw_wrap_rows(cols, msg);
	if (mrows > MESSAGE_ROWS_MAX - extra)
		mrows = MESSAGE_ROWS_MAX - extra;
	if (mrows < 2 - extra)
		mrows = 2 - extra;
	if (keep) {
		struct averr err;

		if (name_check(lv.record, "the take's set name", &err) != 0)
			draw_text(top + 1, 0, cols, COLOR_BAD, "no take can be "
			    "kept as %s: %s (R to change it)", lv.record,
			    err.msg);
		else
			draw_text(top + 1, 0, cols, COLOR_BUSY, "the next take "
			    "is kept as the set %s (R: another name)",
			    lv.record);
	}
	if (vmc) {
		struct averr err;

		if (vmc_check(&err) != 0)
			draw_text(top + 1 + keep, 0, cols, COLOR_BAD, "%s (o "
			    "to change it)", err.msg);
		else
			draw_text(top + 1 + keep, 0, cols, lv.running ?
			    COLOR_BUSY : COLOR_NORMAL, "the mouth goes to the "
			    "VMC receiver %s too, as %s (o, n)", lv.vmc,
			    vmc_names_words[lv.vmc_names]);
	}
	draw_wrap(top + 1 + extra, 0, cols, mrows, lv.running ? COLOR_BUSY :
	    lv.refused ? COLOR_BAD : COLOR_DIM, msg);
	mrows += extra;
	prow = rows - 3 - mrows;
	if (prow < 1 || lv.pic.px == NULL)
		return;
	rgb = malloc((size_t)cols * (size_t)prow * 2 * 3);
	if (rgb == NULL)
		return;
	/* the terminal view's picture, as live draws it, in curses cells */
	termview_pixels(&lv.pic, cols, 2 * prow, rgb);
	draw_cells(top + 1 + mrows, 0, cols, prow, rgb, lv.pic.channels == 3);
	free(rgb);
	if (!lv.have_status)
		return;
	termview_lines(&lv.st, cols, level, info);
	draw_text(top + 1 + mrows + prow, 0, cols, COLOR_NORMAL, "%s", level);
	draw_text(top + 2 + mrows + prow, 0, cols, COLOR_NORMAL, "%s", info);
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
		/* the sound card is what an empty input reads: a file's
		 * path is typed from the start, not after "alsa" */
		if (strcmp(lv.input, "alsa") == 0)
			lv.input[0] = '\0';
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
	case ACT_RECORD:
		lv.record_editing = 1;
		tui_edit_begin(t, "keep the next take as the set (Esc: none): ",
		    lv.record, sizeof lv.record);
		return 1;
	case ACT_VMC:
		lv.vmc_editing = 1;
		tui_edit_begin(t, "send the mouth to the VMC receiver too, "
		    "HOST[:PORT] (empty: none): ", lv.vmc, sizeof lv.vmc);
		return 1;
	case ACT_VMC_NAMES:
		lv.vmc_names = vmc_names_words[lv.vmc_names + 1] != NULL ?
		    lv.vmc_names + 1 : 0;
		tui_status(t, "the blendshapes sent: %s%s",
		    vmc_names_words[lv.vmc_names], lv.vmc[0] != '\0' ? "" :
		    " (o: the VMC receiver to send them to)");
		return 1;
	case TUI_ACT_FILTER:
		/* the input or the take's name as it is typed; the name
		 * checked once typed, as live checks --record */
		if (t->edit == NULL && lv.vmc_editing) {
			struct averr err;

			lv.vmc_editing = 0;
			if (lv.vmc[0] == '\0')
				tui_status(t, "takes go to no VMC receiver");
			else if (vmc_check(&err) != 0)
				tui_error(t, "%s (o to change it)", err.msg);
			else
				tui_status(t, "takes go to the VMC receiver %s "
				    "too, as %s", lv.vmc,
				    vmc_names_words[lv.vmc_names]);
		}
		if (t->edit == NULL && lv.record_editing) {
			struct averr err;

			lv.record_editing = 0;
			if (lv.record[0] == '\0')
				tui_status(t, "the next take is not kept");
			else if (name_check(lv.record, "the take's set name",
			    &err) != 0)
				tui_error(t, "%s (R to change it)", err.msg);
			else
				tui_status(t, "the next take is kept as the "
				    "set %s", lv.record);
		}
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
	.hints = "s start  x stop  i input  a card  p phones/run  R keep  o VMC",
};
