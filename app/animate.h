/* animate.h: sound files straight to a video or mouth cues, recorded in the store. */
#ifndef AVANIM_ANIMATE_H
#define AVANIM_ANIMATE_H

#include <stddef.h>

#include "audio.h"
#include "cues.h"
#include "error.h"
#include "progress.h"
#include "render.h"
#include "look-opts.h"
#include "run.h"

/* The model name that asks for the phonetic track itself. */
#define ANIMATE_PHONETIC "phonetic"
/* The model name that asks for the better of the phonetic track and the
 * finished runs of the sound's front end, by their sync score on the
 * take itself. */
#define ANIMATE_AUTO "auto"

/*
 * What to animate and how. files: the sound files, played one after
 * the other. text or text_file: the transcript, as import wav takes it
 * (NULL for none).
 * model: NULL for the default (the newest finished run trained on a set
 * with a phonetic track, else the phonetic track itself), "phonetic",
 * "auto" (see ANIMATE_AUTO) or a run's name. face: a face in the store, or NULL for the demo's
 * drawn mouth. set_name: keep the set made from the sound in the store
 * under this name (NULL: a temporary set, not stored). cues writes
 * mouth cues in that format instead of frames.
 */
struct animate_opts {
	const char *const *files;
	int nfiles;
	const struct audio_raw *raw;	/* the files' samples without a
					 * header; NULL: sound files */
	const char *text;
	const char *text_file;
	const char *model;
	const char *face;
	const char *set_name;
	int replace;		/* set_name may replace a set so named, and
				 * the folder's output files are replaced */
	const char *ps_model;
	const char *lang;	/* import_opts' lang and align */
	const char *align;
	const char *dir;	/* the output folder, or with to_file the
				 * video file */
	int to_file;		/* cue_format_for_output */
	enum render_format format;
	enum cue_format cues;	/* CUE_NONE: frames */
	struct cue_timing cue_timing;	/* its duration is set here */
	int sheet;
	double scale;		/* the rig's scale (fScale); 0: the face's */
	struct look_args look;
	progress_fn progress;	/* may be NULL; stages "phones", "render" */
	void *progress_ctx;
};

/* What was made. */
struct animate_result {
	char model[256];	/* "phonetic" or the run's name */
	char why[1024];		/* auto: what each scored, and the pick;
				 * else "" */
	char track[512];	/* what the export record calls the track */
	char face[256];
	int64_t export_id;
	size_t frames;
	double fps;
	int width, height;
	double seconds;		/* of sound: the files' own length, one after
				 * the other (each but the last to whole
				 * frames), for every format */
	char path[4096];	/* the video, frames folder or cues.json */
	char sheet[4096];	/* or "" */
	char format[8];
	char note[RUN_WHY_MAX + 256];	/* what a stopped run's users say
					 * (run_load_model), or "" */
	char warning[AVERR_MAX];	/* the --interior picture's orientation
					 * not read, or "" */
	int *bad;		/* the frames that flip or collapse a
				 * triangle, malloc'd (free it, also on
				 * failure), NULL when none */
	size_t nbad;
};

/*
 * Sound to pictures: the sound's features, the track (phonetic or
 * predicted by a run), the frames or cues in o->dir, and an export
 * record as render makes (running, then done or incomplete). The store
 * at db_path is created when missing. With set_name the set is stored in
 * the transaction that finishes the export, once the files are whole;
 * errors leave the store as it was (a set of that name as it was).
 */
int app_animate(const char *db_path, const struct animate_opts *o,
    struct animate_result *res, struct averr *err);

#endif
