/* import.h: what the kinds of "avanim import", segment and split share:
 * one transaction, the visual track, a set made from speech recordings. */
#ifndef AVANIM_APP_IMPORT_H
#define AVANIM_APP_IMPORT_H

#include "error.h"
#include "featureset.h"
#include "matrix.h"
#include "store.h"

/* Options of every import kind; each kind checks what it needs. */
struct import_opts {
	const char *name;
	const char *audio;
	const char *visual;
	const char *image;
	const char *mesh;
	const char *rig;
	double fps;
	int has_silence;
	double silence[2];
	int replace;
	/* wav */
	const char *labels;
	int coeffs;
	int context;
	double window;
	const char *track;	/* "phonetic" or NULL */
	const char *text;
	const char *text_file;
	const char *ps_model;
	int wav_opts;		/* one of the wav options was given */
	int nfiles;
	char **files;
};

/*
 * The feature set of the speech recordings o->files (import wav): their
 * cepstral features one after the other, o's visual track, the silence
 * model given or estimated, the utterances found and labelled with
 * o->labels. fs is initialised here and the caller's to free.
 */
int import_wav_set(const struct import_opts *o, struct featureset *fs,
    struct averr *err);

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

/* Load the visual track CSV path into v (frames x 3: w, h1, h2, pixels)
 * and its SHA-256 in hex into sha; v is the caller's to free. */
int import_load_visual(const char *path, struct matrix *v, char sha[65],
    struct averr *err);

#endif
