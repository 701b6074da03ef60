/* render.h: a visual track made into frames: PNG files, Y4M or MP4. */
#ifndef AVANIM_RENDER_H
#define AVANIM_RENDER_H

#include <stddef.h>

#include "error.h"
#include "frame.h"
#include "image.h"
#include "matrix.h"
#include "mesh.h"
#include "outfile.h"
#include "progress.h"
#include "rig.h"
#include "segment.h"
#include "sheet.h"
#include "warp.h"

enum render_format {
	RENDER_PNG,	/* DIR/frame_0000.png ... */
	RENDER_Y4M,	/* DIR/video.y4m */
	RENDER_MP4	/* DIR/video.mp4, through ffmpeg */
};

/* Zlib level of the frames of a PNG sequence: fast, as the warp is. */
#define RENDER_PNG_LEVEL 1

struct render_opts {
	enum render_format format;
	const char *dir;		/* made when missing (one level) */
	struct outdir *out;		/* dir, opened and locked; its
					 * files are put in place by the
					 * caller (outdir_publish); or NULL
					 * to open dir here and publish,
					 * replacing an earlier render's
					 * files there */
	const struct outguard *guard;	/* with out NULL: files no output
					 * may be (the store's); may be
					 * NULL */
	double fps;
	struct frame_opts look;		/* outside, interior, output size */
	const char *audio;		/* MP4 only: a WAV file, or NULL */
	int sheet;			/* also DIR/sheet.png */
	const struct segment *segs;	/* the track's utterances, for the
					 * sheet; may be NULL */
	int nsegs;
	progress_fn progress;		/* may be NULL */
	void *progress_ctx;
};

/* What render_track made. */
struct render_result {
	size_t frames;
	int width, height;		/* of the video or frames written */
	char path[4096];		/* the video, or the frames' folder */
	char sheet[4096];		/* the contact sheet, or "" */
	int sheet_cells;		/* its cells: the frame each shows
					 * (SHEET_NEUTRAL for the face at
					 * rest) and its label */
	int sheet_frame[SHEET_MAX_CELLS];
	char sheet_label[SHEET_MAX_CELLS][SHEET_LABEL_MAX];
	char warning[AVERR_MAX];	/* the interior picture's orientation
					 * not read (interior_init), or "" */
};

/* The format named "png", "y4m" or "mp4"; -1 for another word. */
int render_format_parse(const char *word, enum render_format *out);
const char *render_format_name(enum render_format f);

/* The size of what format f writes for width x height frames: the
 * same, but for MP4 when the codec needs even sides (one pixel of
 * padding, never a stretch). */
void render_coded_size(enum render_format f, int width, int height, int *cw,
    int *ch);

/* Whether -o's path names the video file itself: it ends in .mp4 or
 * .y4m (any case; *format is that kind) and is not a folder (a folder so
 * named is an output folder, as before). */
int render_output_file(const char *path, enum render_format *format);

/* Make the output folder dir when it is not there (its parent must be),
 * and refuse a path that is not a folder. */
int render_make_dir(const char *dir, struct averr *err);

/*
 * Render every frame of track (frames x 3: w, h1, h2) over the neutral
 * image img and mesh m, moved by rig r (rig_check_mesh must have
 * passed), made as o->look says (frame_make: warp, interior, resample),
 * into o->dir as o->format says, with progress reported per frame (a
 * nonzero return from it cancels). Every file is written under a
 * temporary name and renamed into place; on failure or cancel every
 * file this render wrote is removed (the message says how many). Fails
 * on the first error with a message naming the file.
 */
int render_track(const struct image *img, const struct mesh *m,
    const struct rig *r, const struct matrix *track,
    const struct render_opts *o, struct render_result *res,
    struct averr *err);

#endif
