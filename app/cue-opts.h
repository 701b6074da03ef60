/* cue-opts.h: how mouth cues are timed (--min-hold, --no-inbetweens,
 * --fps), the options render and animate share. */
#ifndef AVANIM_APP_CUE_OPTS_H
#define AVANIM_APP_CUE_OPTS_H

#include "cues.h"
#include "error.h"
#include "look-opts.h"
#include "optdef.h"
#include "render.h"

/* Which cue option a row of CUE_OPTIONS or CUE_FPS_OPTION is (its id).
 * CUE_OPT_FPS is animate's alone (render's --fps is the track's rate,
 * which its cues count in, but for a set, which has a rate of its own:
 * there it is the cues'). */
enum { CUE_OPT_MIN_HOLD = 1, CUE_OPT_NO_INBETWEENS, CUE_OPT_FPS };

/* The cue options both commands have, for the option table of a command
 * whose request T holds a struct cue_timing as member M. */
#define CUE_OPTIONS(T, M) \
	OPT_CALLBACK(0, "min-hold", "FRAMES", T, M, cue_option, \
	    CUE_OPT_MIN_HOLD, "cues: no mouth shape but X shorter than " \
	    "FRAMES frames"), \
	OPT_CALLBACK(0, "no-inbetweens", NULL, T, M, cue_option, \
	    CUE_OPT_NO_INBETWEENS, "cues: no G or H (G becomes A)")

/* animate's --fps, the cues' rate, into the struct cue_timing M. */
#define CUE_FPS_OPTION(T, M) \
	OPT_CALLBACK(0, "fps", "RATE", T, M, cue_option, CUE_OPT_FPS, \
	    "cues: their frames a second (default the track's, 30; " \
	    "moho: 24, as Moho and Papagayo-NG count)")

/* The parser of those rows: dest is the struct cue_timing. */
int cue_option(void *dest, const struct optdef *o, const char *arg,
    struct averr *err);

/*
 * Whether t's rules fit the cue format f: --min-hold and
 * --no-inbetweens shape the cues of cues, moho and blender, and are
 * refused (-1, a usage error in err) with visemes and live2d, whose
 * weights they would not change; 0 otherwise (CUE_NONE is the caller's
 * to refuse).
 */
int cue_timing_check(enum cue_format f, const struct cue_timing *t,
    struct averr *err);

/* What --format chose: frames of a format, or cues (CUE_NONE: frames). */
struct cue_format_choice {
	enum cue_format cues;
	enum render_format format;
	int given;		/* --format was given */
};

/*
 * -o's path out with the --format chosen: 1 when out is the video file
 * itself (render_output_file: a name ending in .mp4 or .y4m that is not
 * a folder), its format then the extension's, or a file of cues (a name
 * ending in .dat, .tsv, .json or .csv that is not a folder, with a cue
 * --format or none: cue_file_part), c->cues then the format; 0 when it
 * is a folder (c as it was); -1 (a usage error in err) when --format
 * names another kind than the extension, or for .csv without --format.
 */
int cue_format_for_output(struct cue_format_choice *c, const char *out,
    struct averr *err);

/*
 * Whether the output out can hold what is asked: the video file itself
 * (to_file, as cue_format_for_output says) holds one Y4M or MP4 video,
 * no mouth cues (cues), contact sheet (sheet) or PNG frames (format); a
 * file of cues (cue_file_ext) holds cues and no contact sheet; 0,
 * or -1 with the reason in err ("OUT: one video file holds no contact
 * sheet; give -o a folder"). Touches nothing.
 */
int cue_output_check(const char *out, int to_file, int cues, int sheet,
    enum render_format format, struct averr *err);

/* The parser of a --format row: dest is the struct cue_format_choice
 * (cue_format_arg). */
int cue_format_option(void *dest, const struct optdef *o, const char *arg,
    struct averr *err);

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
