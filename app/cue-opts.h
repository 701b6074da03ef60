/* cue-opts.h: how mouth cues are timed (--min-hold, --no-inbetweens,
 * --fps), the options render and animate share. */
#ifndef AVANIM_APP_CUE_OPTS_H
#define AVANIM_APP_CUE_OPTS_H

#include "cues.h"
#include "error.h"
#include "look-opts.h"
#include "optdef.h"
#include "render.h"

/* The keys of the cue options, after the look options; a command's own
 * keys start at CUE_OPT_NEXT. CUE_OPT_FPS is animate's alone (render's
 * --fps is the track's rate, which its cues count in). */
enum {
	CUE_OPT_MIN_HOLD = LOOK_OPT_NEXT, CUE_OPT_NO_INBETWEENS, CUE_OPT_FPS,
	CUE_OPT_NEXT
};

/* The cue options both commands have, for an option table. */
#define CUE_OPTIONS \
	{ "min-hold", CUE_OPT_MIN_HOLD, "FRAMES", "cues: no mouth shape " \
	    "but X shorter than FRAMES frames" }, \
	{ "no-inbetweens", CUE_OPT_NO_INBETWEENS, NULL, "cues: no G or H " \
	    "(G becomes A)" }

/* Their synopsis, for a command's .usage. */
#define CUE_OPTIONS_USAGE "[--min-hold FRAMES] [--no-inbetweens]"

/*
 * Take option key with its value arg into t: 0 when taken, 1 when key
 * is not a cue option, -1 with the reason in err (a usage error).
 */
int cue_args_parse(struct cue_timing *t, int key, const char *arg,
    struct averr *err);

/*
 * The format word arg into *cues (a cue format) or *format (frames);
 * -1 with the words it takes in err.
 */
int cue_format_arg(const char *arg, enum cue_format *cues,
    enum render_format *format, struct averr *err);

#endif
