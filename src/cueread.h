/* cueread.h: other tools' mouth cues (Rhubarb TSV and JSON, Moho/Papagayo
 * switch data) read back into cues and a visual track. */
#ifndef AVANIM_CUEREAD_H
#define AVANIM_CUEREAD_H

#include <stddef.h>

#include "cues.h"
#include "error.h"
#include "matrix.h"

/* The most cues a file may hold. */
#define CUEREAD_MAX_CUES 1000000

/* What a cue file was. */
enum cueread_kind { CUEREAD_TSV, CUEREAD_JSON, CUEREAD_DAT };

/*
 * The cues of the file text (NUL-terminated; name for messages), of a
 * kind told by its content: "MohoSwitch1" first is switch data (frames
 * counted from 1 at dat_fps, Preston Blair's names or Rhubarb's
 * letters; a last rest or closed mouth, MBP or A, is the end), "{" first
 * Rhubarb's JSON (mouthCues; metadata.duration its length) or Blender's
 * shape keys as render writes them (fps, keys, frames), else Rhubarb's
 * TSV (a "START<TAB>SHAPE" line a cue, the last one the end). The files
 * of weights a frame avanim writes (visemes, Live2D, ARKit, track.json)
 * are refused, named. Shapes are A to H and X. *end gets where the
 * last cue ends (seconds; for switch data the last switch's frame end).
 * *rate (rate may be NULL) gets the frame rate the file records, frames
 * a second (shape keys' fps), or 0 when it records none (TSV, Rhubarb's
 * JSON, switch data). Errors name the file and the line or cue. *out is
 * malloc'd, the caller's.
 */
int cueread_parse(const char *text, const char *name, double dat_fps,
    struct cue **out, size_t *n, double *end, enum cueread_kind *kind,
    double *rate, struct averr *err);

/* The word of kind: "tsv", "json", "dat". */
const char *cueread_kind_name(enum cueread_kind kind);

/*
 * The visual track (frames x 3: w, h1, h2, ECE417 pixels) of the cues
 * at fps: each frame the lips (cue_shapes) of the cue its middle falls
 * in, H as B (its lips are those of an alveolar), X after the last
 * cue; the frame the last cue's end falls in is the last cue's (a
 * sound just into its last frame). out is the caller's.
 */
int cueread_track(const struct cue *c, size_t n, double fps, size_t frames,
    struct matrix *out, struct averr *err);

#endif
