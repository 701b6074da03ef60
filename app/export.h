/* export.h: a track made into frames, a video or mouth cues in an output
 * folder and recorded in the store as an export: what render and
 * animate share. */
#ifndef AVANIM_APP_EXPORT_H
#define AVANIM_APP_EXPORT_H

#include <stdint.h>

#include "audio.h"
#include "cues.h"
#include "error.h"
#include "face.h"
#include "frame.h"
#include "matrix.h"
#include "progress.h"
#include "render.h"
#include "rig.h"
#include "segment.h"
#include "store.h"
#include "store-export.h"

/* What to make, from what, and where. */
struct app_render {
	const char *cmd;		/* the command, for messages on stderr */
	const struct face *face;
	const struct rig *rig;		/* checked against the face's mesh,
					 * its scale set */
	const struct matrix *track;	/* frames x 3, pixels of the data */
	struct frame_opts look;		/* look_frame_opts */
	enum render_format format;
	enum cue_format cues;		/* mouth cues instead of frames
					 * (CUE_NONE: frames) */
	struct cue_timing cue_timing;	/* their frames and holds */
	const char *dir;		/* the output folder, or the video
					 * file itself with to_file */
	int to_file;			/* no sheet then; y4m or mp4 */
	int replace;			/* remove an earlier export's files */
	int sheet;
	double fps;
	struct audio_signal *sound;	/* mp4: the sound track (NULL or n 0:
					 * none); brought to the video's
					 * length in place */
	const char *sound_what;		/* names it in messages */
	int fit_sound;			/* trim or pad a sound of another
					 * length instead of refusing it */
	const char *cues_sound;		/* cues: the file cues.json names */
	const struct segment *segs;	/* label the contact sheet; may be
					 * NULL */
	int nsegs;
	progress_fn progress;		/* may be NULL */
	void *progress_ctx;
	int64_t run_id, set_id;		/* the record's (0: none) */
	const char *track_what;		/* the record's description */
	/* When the files are whole, in the transaction that finishes the
	 * record (e: its id; may change e->set_id): what else the request
	 * stores with it; NULL for nothing. */
	int (*finishing)(void *ctx, struct store *st,
	    struct export_record *e, struct averr *err);
	void *finishing_ctx;
};

/* What was made: the record (its strings point into this and into the
 * request), the render's result, and the frames that flip or collapse
 * a triangle (app_face_bad_frames; bad is malloc'd, the caller's, NULL
 * when none). */
struct app_render_out {
	struct export_record e;
	struct render_result res;
	char path[4096 + 272];	/* the folder with its file name */
	int *bad;
	size_t nbad;
};

/*
 * Make r into r->dir and record it. Everything that can be refused (the
 * rate, a folder or output name that is the store or one of its files)
 * is refused before the folder is touched. The folder is locked; one
 * that holds output files is refused, naming them, unless r->replace.
 * The record is begun (running) in one transaction before the first
 * file; the files are written under temporary names and, once all are
 * whole, put in place in the transaction that finishes the record, and
 * only then do an earlier export's files go (r->replace) and its record
 * become replaced. A render that fails removes what it wrote, its record
 * and the folder it made, and leaves the old files and records as they
 * were.
 * The frames that flip or collapse a triangle are listed in out (free
 * out->bad, also on failure); mouth cues' track.json holds the track in
 * pixels of the face (times the rig's scale).
 */
int app_render_export(struct store *st, const struct app_render *r,
    struct app_render_out *out, struct averr *err);

/*
 * Whether a finished export's files are still what was made: its path is
 * there, and an MP4 (written by ffmpeg) is a whole one (mp4_verify).
 * 0, or -1 with what is wrong ("its files are gone ..."). Other
 * exports (running, replaced, incomplete) are not checked.
 */
int app_export_verify(const struct export_record *e, struct averr *err);

#endif
