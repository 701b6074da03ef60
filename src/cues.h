/* cues.h: a visual track as timed mouth shapes, in the layouts animation tools read. */
#ifndef AVANIM_CUES_H
#define AVANIM_CUES_H

#include <stddef.h>

#include "error.h"
#include "image.h"
#include "matrix.h"
#include "mesh.h"
#include "rig.h"
#include "frame.h"
#include "outfile.h"
#include "warp.h"


/*
 * One of Rhubarb's mouth shapes: its letter, what it is, and the lip
 * shape (w, h1, h2, ECE417 pixels) the sheet draws for it. avanim
 * writes A to G and X; H (the tongue raised for "L") is Rhubarb's
 * optional shape that w, h1 and h2 cannot show, and is never written.
 */
struct cue_shape {
	char letter;
	const char *what;
	double w, h1, h2;
};

/* The shapes avanim writes, A to G then X, and their count. */
extern const struct cue_shape cue_shapes[];
extern const size_t cue_shape_count;

/*
 * The size of the face's mouth against the ECE417 mouth the shapes'
 * thresholds are in: for a 33-vertex mesh (the ECE417 topology) the
 * distance between the mouth corners (vertices 1 and 7) over the ECE417
 * mouth's (the demo mouth's over MOUTH_SCALE); 1 for another mesh.
 * Into *scale; -1 when out of memory.
 */
int cues_face_scale(const struct mesh *m, double *scale, struct averr *err);

/* One cue: shape from start to end, seconds. */
struct cue {
	double start, end;
	char shape;
};

/*
 * The shape of one frame's (w, h1, h2), p in pixels of a mouth scale
 * times the ECE417 mouth's. The rule, in ECE417 pixels: h2 <= -1.5 is
 * A when h1 <= -1.5 (lips pressed) and G otherwise (lip under the
 * teeth); else w <= -6.5 is F (puckered), w <= -3 is E (rounded);
 * else h2 >= 15 is D (wide open), h2 >= 7 C (open), h2 >= 1.5 B
 * (slightly open); anything closer to the neutral mouth is X.
 */
char cues_shape(const double *p, double scale);

/*
 * The cues of track (frames x 3) at fps: one per run of frames of the
 * same shape, frame t covering [t / fps, (t + 1) / fps). *out is
 * malloc'd, the caller's.
 */
int cues_from_track(const struct matrix *track, double fps, double scale,
    struct cue **out, size_t *n, struct averr *err);

/* The visemes of OVRLipSync and OpenXR: sil, PP, FF, TH, DD, kk, CH,
 * SS, nn, RR, aa, E, ih, oh, ou, in this order. */
#define CUES_VISEMES 15

/* The name of viseme k ("sil" for 0), static; NULL past the last. */
const char *cues_viseme_name(size_t k);

/*
 * The weights of the CUES_VISEMES visemes for lips p (w, h1, h2) at
 * scale (as cues_shape): each viseme's lips in ECE417 pixels weighed by
 * a Gaussian of width 1 px around them, relative to the nearest viseme;
 * the weights sum to 1. What the visemes format writes a frame.
 */
void cues_viseme_weights(const double p[3], double scale,
    double out[CUES_VISEMES]);

/*
 * Live2D's mouth parameters for lips p at scale (as cues_shape):
 * *open, ParamMouthOpenY, 0 (closed) to 1 (the D shape's opening);
 * *form, ParamMouthForm, -1 (puckered, F) to 1 (spread). What the live2d
 * format writes a frame.
 */
void cues_live2d_params(const double p[3], double scale, double *open,
    double *form);

/* What a cue export writes; every file's name is one that
 * outdir_is_output_name knows (src/outfile.c, checked by
 * tests/test-outfile.c). */
enum cue_format {
	CUE_NONE = 0,
	CUE_RHUBARB,		/* cues.tsv, cues.json, track.json */
	CUE_MOHO,		/* cues.dat: Moho/Papagayo-NG switch data */
	CUE_VISEMES,		/* visemes.csv, visemes.json: the 15
				 * OVRLipSync/OpenXR visemes' weights */
	CUE_LIVE2D,		/* mouth.motion3.json: ParamMouthOpenY and
				 * ParamMouthForm */
	CUE_BLENDER,		/* shapekeys.json: a shape key a shape */
	CUE_ARKIT		/* arkit.csv: ARKit's mouth blendshapes'
				 * weights (src/arkit.h) */
};

/* The format named word ("cues", "moho", "visemes", "live2d",
 * "blender", "arkit") in *out; -1 for another word. */
int cue_format_parse(const char *word, enum cue_format *out);

/* The word of f ("cues" for CUE_RHUBARB). */
const char *cue_format_name(enum cue_format f);

/* The main file f writes in its folder ("cues.json", "cues.dat"). */
const char *cue_format_file(enum cue_format f);

/*
 * Which of f's files a file of its own named path is, by its extension
 * (in any case): cues .tsv (cues.tsv) or .json (cues.json), moho .dat,
 * visemes .csv or .json, live2d .motion3.json or .json, blender .json,
 * arkit .csv; NULL when the extension is none of f's. With f CUE_NONE,
 * the format such a name tells alone into *told (.dat moho, .tsv and
 * .json cues, .motion3.json live2d; CUE_NONE for .csv, which visemes
 * and arkit both write, and for any other).
 */
const char *cue_file_part(enum cue_format f, const char *path,
    enum cue_format *told);

/* Whether path ends in the extension of a file of some cue format's
 * (.tsv, .json, .dat, .csv; in any case). */
int cue_file_ext(const char *path);

/* The frames a second switch data counts in when no rate is given:
 * Rhubarb Lip Sync's --datFrameRate, Papagayo-NG's and Moho's projects
 * all default to 24. */
#define CUE_DAT_FPS 24

/* The frames a second f's cues count in when --fps is not given:
 * CUE_DAT_FPS for switch data (CUE_MOHO), which says no rate of its
 * own; 0 (the track's) for the others. */
double cue_format_fps(enum cue_format f);

/* Whether f writes mouth shapes (cues, moho, blender), which
 * --min-hold and --no-inbetweens shape; visemes, live2d and arkit write
 * each frame's weights, which they would not change. */
int cue_format_has_shapes(enum cue_format f);

/* The words cue_format_parse takes, for messages ("cues, moho, ..."). */
#define CUE_FORMAT_WORDS "cues, moho, visemes, live2d, blender or arkit"

/* The most frames --min-hold takes, and the highest --fps. */
#define CUE_MAX_HOLD 1000
#define CUE_MAX_FPS 1000

/*
 * How cues are timed. fps: the cues' frames a second (0: the track's);
 * every format counts in these frames, and the seconds of TSV and JSON
 * are frame boundaries at this rate. min_hold: no shape but X lasts
 * fewer frames than this (0 or 1: no rule); a short shape takes frames
 * from a neighbour that can spare them, else goes into its longer
 * neighbour. no_inbetweens: G is written as A (the lips closed on the
 * teeth), H never being written. duration: the sound's length in
 * seconds, where the last cue ends (0, or more than the track's
 * frames: the track's end).
 */
struct cue_timing {
	double fps;
	int min_hold;
	int no_inbetweens;
	double duration;
};

/* The Preston Blair name Moho and Papagayo-NG give shape ("MBP" for A,
 * "rest" for X); static. */
const char *cues_preston_blair(char shape);

/*
 * The shape of each frame of the cues (at t->fps, or fps when it is 0)
 * of track, made at fps, after t's rules. *shapes (n of them, a letter
 * a frame) is malloc'd, the caller's; *out_fps and *duration get the
 * cues' rate and length (seconds).
 */
int cues_frames(const struct matrix *track, double fps, double scale,
    const struct cue_timing *t, char **shapes, size_t *n, double *out_fps,
    double *duration, struct averr *err);

/*
 * Write the cues of track in format into the output folder out (each
 * file whole or not there, outdir_write_all). CUE_RHUBARB: cues.tsv
 * (Rhubarb's TSV: a line "start<TAB>shape" a cue, seconds with two
 * decimals, three above 100 fps, and a last line at the end time with
 * X), cues.json (Rhubarb's JSON: metadata.soundFile and
 * metadata.duration, the sound's length, and mouthCues, each with
 * start, end and value) and
 * track.json (the continuous track: fps, scale, and frames with time t
 * at the frame's middle, w, h1, h2, in pixels of the face: the track's
 * times to_face, the scale to match). The other formats are described
 * in avanim-animate(1). sound names the sound file in the metadata
 * (NULL: none, written as the empty string, never null). *main_file gets the name of the format's main file.
 * An out of one file (outdir_open_file) gets only the one of the
 * format's files its name's extension says (cue_file_part), under that
 * name, which is then *main_file.
 */
int cues_write(struct outdir *out, const struct matrix *track, double fps,
    double scale, double to_face, const char *sound,
    enum cue_format format, const struct cue_timing *t,
    const char **main_file, struct averr *err);

/*
 * The sheet of the shapes: each shape of cue_shapes on the face (image
 * img, mesh m, rig r, made as render makes frames, look), the shape
 * scaled by scale, with its letter under it, in one row. out is the
 * caller's to free. warning (AVERR_MAX bytes, may be NULL) gets the
 * interior picture's warning (interior_init), or "".
 */
int cues_sheet(const struct image *img, const struct mesh *m,
    const struct rig *r, double scale, const struct frame_opts *look,
    struct image *out, char *warning, struct averr *err);

/* What cues_export writes and from what. */
struct cues_export_opts {
	struct outdir *out;		/* the output folder, open */
	enum cue_format format;		/* CUE_NONE is CUE_RHUBARB */
	struct cue_timing timing;
	double fps;			/* the track's */
	double scale;			/* cues_face_scale / the rig's scale */
	double to_face;			/* track.json: the track times this
					 * is in pixels of the face (the
					 * rig's scale; 0 for 1) */
	const char *sound;		/* named in cues.json, or NULL */
	int sheet;			/* also sheet.png of the shapes */
	const struct image *img;	/* the face, for the sheet */
	const struct mesh *mesh;
	const struct rig *rig;
	const struct frame_opts *look;
	char *warning;			/* with sheet: cues_sheet's warning
					 * (AVERR_MAX bytes), or NULL */
};

/*
 * cues_write, and with o->sheet the shapes' sheet as sheet.png. path
 * gets the format's main file (cues.json for Rhubarb's), sheet the
 * sheet's path or "".
 */
int cues_export(const struct matrix *track, const struct cues_export_opts *o,
    char path[4096], char sheet[4096], struct averr *err);

#endif
