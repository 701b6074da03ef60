/* live.h: a run's mouth from sound as it comes: a microphone, a stream
 * or a file at its pace, to JSON lines, Y4M video or the terminal. */
#ifndef AVANIM_APP_LIVE_H
#define AVANIM_APP_LIVE_H

#include <stddef.h>

#include "error.h"
#include "image.h"
#include "livein.h"
#include "termview.h"
#include "vmc.h"

/* Where the sound comes from. */
enum live_source { LIVE_STDIN, LIVE_FILE, LIVE_ALSA };

/* What goes to standard output (LIVE_OUT_VMC: nothing; each frame
 * goes to a VMC receiver over UDP instead; LIVE_OUT_VIEW: nothing; each
 * frame goes to the caller's view hook instead). */
enum live_out { LIVE_OUT_JSON, LIVE_OUT_Y4M, LIVE_OUT_TERM, LIVE_OUT_NONE,
	LIVE_OUT_VMC, LIVE_OUT_VIEW };

/*
 * With LIVE_OUT_VIEW, called with each frame as it is made: the picture
 * (the face drawn with the frame's mouth) and what the terminal view's
 * status lines say, both app_live's, valid during the call. Also called
 * with img and st NULL before each piece of sound is read (10 ms of it,
 * or what a stream gives at a time), so that the caller can read its
 * keys. Returns 0 to go on, 1 to end the
 * take (LIVE_END_QUIT).
 */
typedef int (*live_view_fn)(void *ctx, const struct image *img,
    const struct termview_status *st);

/* The default bound of a run's latency, ms. */
#define LIVE_MAX_LATENCY_MS 100.0

/*
 * What to do. run: the stored run to apply (trained for live use). file:
 * with LIVE_FILE, the sound file, fed at its pace. device: with
 * LIVE_ALSA, the ALSA device (NULL for "default"). raw: with LIVE_STDIN,
 * what a stream without a header is (NULL: a WAV stream). face: the
 * face Y4M and the terminal draw (NULL: the drawn mouth). record: keep
 * the take in the store as a set of this name (NULL: none). seconds:
 * stop after this much sound (0: at the end). stopped: asked between
 * pieces of sound, the signal that asks live to stop or 0. stops: the
 * stop signals so far (may be NULL): one after the one that ended the
 * take, if one did, cuts short the take's last write while it waits
 * for a store another writer has locked. view and
 * view_ctx: with LIVE_OUT_VIEW, the hook each frame goes to.
 * vmc_to and vmc_names: with LIVE_OUT_VMC, the receiver, "HOST[:PORT]"
 * (NULL: 127.0.0.1 and VMC_PORT), resolved before any sound is opened,
 * and which blendshapes each frame's bundle sets, by which names.
 * vmc_too: with LIVE_OUT_VIEW, each frame also goes to that receiver,
 * as with LIVE_OUT_VMC, before the view hook has it (0: none).
 * phones: instead of a run, the phones PocketSphinx recognises as the
 * sound comes (ps_model its model, NULL the Debian package's), a frame
 * made once the recogniser has heard lookahead_ms past it (below 0:
 * as far as max_latency_ms leaves room for, less the recogniser's time).
 */
struct live_opts {
	const char *run;
	int phones;
	const char *ps_model;
	double lookahead_ms;
	enum live_source source;
	const char *file;
	const char *device;
	const struct audio_raw *raw;
	enum live_out out;
	const char *face;
	const char *record;
	double max_latency_ms;
	double seconds;
	int (*stopped)(void);
	int (*stops)(void);
	live_view_fn view;
	void *view_ctx;
	const char *vmc_to;
	enum vmc_names vmc_names;
	int vmc_too;
};

/* How a take ended. */
enum live_end {
	LIVE_END_STREAM,	/* the sound ended, or o->seconds did
				 * (then limited is 1) */
	LIVE_END_QUIT,		/* q in the terminal view, or the view hook */
	LIVE_END_SIGNAL,	/* SIGINT or SIGTERM */
	LIVE_END_PIPE		/* standard output was closed */
};

/* What a take did. */
struct live_result {
	enum live_end end;
	int signal;		/* with LIVE_END_SIGNAL */
	int limited;		/* with LIVE_END_STREAM: the take stopped at
				 * o->seconds of sound */
	size_t frames;		/* frames made */
	size_t dropped;		/* frames not written: the reader was slow
				 * (with LIVE_OUT_VMC: the socket was full) */
	size_t sent;		/* with LIVE_OUT_VMC or vmc_too: the frames'
				 * datagrams sent */
	size_t refused;		/* with LIVE_OUT_VMC or vmc_too: datagrams
				 * refused (no receiver listening) or
				 * unreachable */
	char vmc_dest[340];	/* with LIVE_OUT_VMC or vmc_too: where they
				 * went, "HOST:PORT", "HOST:PORT (ADDRESS)"
				 * when HOST is a name ("" when none) */
	double lookahead_ms;	/* of the run, front end's context included;
				 * with phones, what the recogniser hears
				 * past a frame before it is made */
	double median_ms, p95_ms;	/* latency over the frames */
	double seconds;		/* of sound */
	size_t kept;		/* with record: the frames of the take in
				 * the store (0: no set was written) */
	char note[400];		/* a stopped run's warning, or "" */
};

/*
 * Apply the run in db_path (or, with o->phones, the phones recognised)
 * to the sound o says, frame by frame, writing
 * each frame of the track to standard output as it is made. Refuses, in
 * err, a run whose lookahead with the frame's reach and the
 * computation is above o->max_latency_ms, or whose features live cannot
 * make (see live_model_opts). With o->record the take is stored, and
 * kept as far as it has come once a second, so that a take cut short
 * keeps its frames. When its last write fails (or is cut short, see
 * stops), its sound is kept in a new file beside the store instead
 * (NAME.take.wav), and err says so and how to bring it in.
 */
int app_live(const char *db_path, const struct live_opts *o,
    struct live_result *res, struct averr *err);

/*
 * 0 when o's input can be what it names; -1 with err when it is a FILE
 * that is not there and is named as an ALSA device is (a ':' and no '/',
 * as hw:1,0, or default, pulse, pipewire, ...), the message saying to
 * name it alsa:DEVICE. app_live checks it first; the command line calls
 * it to make the refusal bad usage.
 */
int live_input_check(const struct live_opts *o, struct averr *err);

/*
 * How the take o made and res tells of ended, as live's last line says
 * it, into buf (size bytes, cut to fit): "the sound ended", "--seconds S
 * reached", or quit (what to call a take that q or the view hook ended)
 * when neither, then "after N frame(s) (S s)", the latency median and
 * 95th percentile (ms), the lookahead (ms) and the frames dropped.
 */
void live_end_line(const struct live_opts *o, const struct live_result *res,
    const char *quit, char *buf, size_t size);

#endif
