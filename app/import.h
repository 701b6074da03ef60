/* import.h: what the kinds of "avanim import", segment and split share:
 * one transaction, the visual track, a set made from speech recordings. */
#ifndef AVANIM_APP_IMPORT_H
#define AVANIM_APP_IMPORT_H

#include "audio.h"
#include "error.h"
#include "featureset.h"
#include "matrix.h"
#include "mouthfind.h"
#include "progress.h"
#include "store.h"
#include "store-set.h"

/* Options of every import kind; each kind checks what it needs. */
struct import_opts {
	const char *name;
	const char *audio;
	const char *visual;
	const char *image;
	const char *mesh;
	const char *rig;
	const char *fit;	/* face: "x1,y1,x2,y2", the mouth corners */
	const char *lips;	/* face: "top,bottom" */
	const char *inner;	/* face: "top,bottom", the inner lips */
	double fps;
	int has_fps;		/* fps was given (import cues: switch data
				 * counts at CUE_DAT_FPS when not; shape
				 * keys refuse another rate than theirs) */
	int has_silence;
	double silence[2];
	int replace;
	/* wav */
	const char *labels;
	int coeffs;
	int context;
	double window;
	int cmn;		/* enum frontend_cmn; -1: the default */
	int has_floor;
	double floor;		/* dBFS */
	const char *track;	/* "phonetic" or NULL */
	const char *text;
	const char *text_file;
	const char *ps_model;
	const char *lang;	/* an eSpeak NG voice: align the text by DTW
				 * (English: only with align "dtw") */
	const char *align;	/* "pocketsphinx" (English's default) or
				 * "dtw"; NULL: by the language */
	int has_raw;		/* wav: the files are headerless samples */
	struct audio_raw raw;	/* laid out so, when has_raw */
	int wav_opts;		/* one of the wav options was given */
	const char *cmd;	/* names the command in warnings ("import") */
	int nfiles;
	char **files;
	/* asked while the recogniser listens; non-zero stops it (NULL:
	 * never) */
	progress_fn progress;
	void *progress_ctx;
};

/* import's defaults: 30 fps, 12 coefficients, 2 frames of context, the
 * front end's own normalisation and floor, nothing else given. */
void import_opts_default(struct import_opts *o);

/*
 * The feature set of the speech recordings o->files (import wav): their
 * features one after the other as avanim's front end makes them (with
 * o's coefficients, context, window, normalisation and floor), o's
 * visual track, the silence model given or estimated, the utterances
 * found and labelled with o->labels. fs is initialised here and the
 * caller's to free. When sounds is not NULL it gets the files' bytes,
 * one struct set_sound a file (o->nfiles of them, for
 * store_set_put_sounds; free with import_sounds_free).
 */
int import_wav_set(const struct import_opts *o, struct featureset *fs,
    struct set_sound **sounds, struct averr *err);

/*
 * import_wav_set that also gives, when signals is not NULL, the files as
 * they were decoded for it (o->nfiles of them, mono at their own rates,
 * in order): a caller that needs the sound again reads no file twice
 * (nor runs ffmpeg again). Free each with audio_signal_free, then the
 * array; *signals is NULL on failure.
 */
int import_wav_set_signals(const struct import_opts *o,
    struct featureset *fs, struct set_sound **sounds,
    struct audio_signal **signals, struct averr *err);

/*
 * The feature set of another tool's mouth cues o->files[0] (import
 * cues): Rhubarb TSV or JSON, whose seconds make a set at o->fps, or
 * Moho/Papagayo switch data, counted at o->fps when o->has_fps and
 * else at CUE_DAT_FPS, its frames the set's frames at that rate, or
 * shape keys, made at the rate they record (an o->has_fps of another
 * rate is refused, naming the file's). The
 * visual track of the cues at the set's rate (cueread_track), the cue
 * file named in the provenance. With o->audio its audio is that
 * sound's, as import wav makes it at the set's rate (sounds as
 * import_wav_set gives them), and the track is cut or padded with X to
 * the sound's frames; switch data ending before 85% of the sound, or
 * short of it where another common rate would end it with the sound,
 * is warned of on stderr with the rates that would fit it. Without, the
 * audio is a column of zeros (no sound) as long as the cues.
 */
int import_cues_set(const struct import_opts *o, struct featureset *fs,
    struct set_sound **sounds, struct averr *err);

/* Whether o's transcript is aligned by eSpeak NG and DTW (a language
 * other than English, or align "dtw"), and the voice it is spoken with
 * in *lang. */
int import_aligns_dtw(const struct import_opts *o, const char **lang);

/* Whether lang and align go together; -1 with the reason in err. */
int import_check_align(const char *lang, const char *align,
    struct averr *err);

/* Free what import_wav_set gave in sounds (n of them). */
void import_sounds_free(struct set_sound *sounds, int n);


/* Open the store db_path, run put in one transaction (commit when it
 * returns 0, roll back otherwise) and close it. */
typedef int (*put_fn)(struct store *st, void *arg, struct averr *err);
int import_in_one_transaction(const char *db_path, put_fn put, void *arg,
    struct averr *err);

/* One set to store; --replace lets it take the place of one so named. */
struct import_set {
	struct featureset fs;
	int replace;
};

/* The put_fn that stores the struct import_set arg. */
int import_put_set(struct store *st, void *arg, struct averr *err);

/* A set made from sound, with the sound files it was made from. */
struct import_wav {
	struct import_set p;
	struct set_sound *sounds;
	int nsounds;
};

/* The put_fn that stores the struct import_wav arg: the set, then its
 * sound. */
int import_put_wav(struct store *st, void *arg, struct averr *err);

/* Load the visual track CSV path into v (frames x 3: w, h1, h2, pixels)
 * and its SHA-256 in hex into sha; v is the caller's to free. */
int import_load_visual(const char *path, struct matrix *v, char sha[65],
    struct averr *err);

struct face;
struct fit_target;

/* import wav: the set of o->files (import_wav_set) and their sound,
 * stored in one transaction; *fs the caller's to free. */
int app_import_wav(const char *db_path, const struct import_opts *o,
    struct featureset *fs, struct averr *err);

/* import mat: the course MAT-file o->files[0] as the three sets
 * NAME/train, NAME/validate and NAME/test, in one transaction; out[3]
 * the caller's to free. */
int app_import_mat(const char *db_path, const struct import_opts *o,
    struct featureset out[3], struct averr *err);

/* import cues: the set of the cue file o->files[0] (import_cues_set),
 * with the sound o->audio when given, in one transaction; *fs the
 * caller's to free. */
int app_import_cues(const char *db_path, const struct import_opts *o,
    struct featureset *fs, struct averr *err);

/* import csv: the set of o->audio (and o->visual), in one transaction;
 * *out the caller's to free. */
int app_import_csv(const char *db_path, const struct import_opts *o,
    struct featureset *out, struct averr *err);

/* What --fit auto found in the image, for the command to say. */
struct import_found {
	int found;		/* the rest is set */
	struct mouth_found m;
	int thickened;		/* mouthfind_target's: 1 upper, 2 lower, 3 */
	struct fit_target target;	/* where the mesh was placed */
};

/* import face: the image o->image with its mesh (o->mesh, or placed by
 * target with --fit, the demo's drawn mouth as the default template;
 * o->fit "auto": by the mouth found in the image, into target and
 * found, which may be NULL, and is set also when a later step fails)
 * and rig, in one transaction; *out the caller's to free. */
int app_import_face(const char *db_path, const struct import_opts *o,
    struct fit_target *target, struct import_found *found, struct face *out,
    struct averr *err);

#endif
