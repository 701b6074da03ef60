/* render-job.h: a stored run's track or a track file rendered on a
 * stored face into an output folder and recorded as an export: the
 * whole of avanim render. */
#ifndef AVANIM_APP_RENDER_JOB_H
#define AVANIM_APP_RENDER_JOB_H

#include "error.h"
#include "export.h"
#include "look-opts.h"
#include "progress.h"
#include "render.h"
#include "run.h"

/* What to render. Strings are borrowed. */
struct render_request {
	const char *run;	/* RUN --on SET: the run's prediction for */
	const char *on;		/* the set (no run: the set's own track); or */
	const char *track;	/* a CSV of w,h1,h2 a frame, pixels of the
				 * data */
	const char *face;	/* the face in the store */
	const char *dir;	/* the output folder, or with to_file the
				 * video file */
	int to_file;		/* cue_format_for_output */
	enum render_format format;
	enum cue_format cues;	/* mouth cues instead of frames (CUE_NONE:
				 * frames) */
	struct cue_timing cue_timing;	/* their holds; duration set from
					 * the sound */
	double scale;		/* the rig's scale; 0: the face's */
	struct look_args look;
	double fps;		/* frames a second */
	int has_fps;		/* fps was given (else a set's own) */
	const char *audio;	/* mp4: the sound; cues: the file named */
	int no_audio;
	int fit_audio;
	int sheet;
	int replace;
	int json;		/* print as JSON (the command's) */
	progress_fn progress;	/* may be NULL */
	void *progress_ctx;
};

/* What was made: out's record points into this (face, track). */
struct render_made {
	struct app_render_out out;	/* free out.bad, also on failure */
	char face[256];
	char track[4096 + 600];
	char note[RUN_WHY_MAX + 256];	/* a stopped run's warning, or "" */
};

/*
 * Render q with the store at db_path (which must exist): the track
 * (the run's prediction for the set, refused for a run without usable
 * weights, or the file), the face with its rig and scale
 * (app_face_load), the sound (q->audio or the set's own), then
 * app_render_export. Errors leave the store as it was.
 */
int app_render(const char *db_path, const struct render_request *q,
    struct render_made *made, struct averr *err);

#endif
