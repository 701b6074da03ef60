/* matfile.h: reading the ECE417 MAT-file layout (libmatio). */
#ifndef AVANIM_MATFILE_H
#define AVANIM_MATFILE_H

#include "matrix.h"

/*
 * The contents of an ECE417-style MAT-file, turned to avanim's layout
 * (one row per frame: the file's matrices are one column per frame):
 * av_train.audio/.visual, av_validate.audio/.visual, testAudio and the
 * two silenceModel thresholds. Owned; free with matfile_free.
 */
struct matfile_av {
	struct matrix train_audio, train_visual;
	struct matrix valid_audio, valid_visual;
	struct matrix test_audio;
	double silence[2];
};

/*
 * Read path. Every variable must be there with a real double matrix of
 * the right shape: the audio matrices share their row count (at least
 * 2), visual matrices have 3 rows and as many columns as their audio,
 * silenceModel has 2 elements, nothing is NaN or infinite. Sizes are
 * checked against the limits before any data is read. Errors name the
 * file and the variable.
 */
int matfile_read_av(const char *path, struct matfile_av *out,
    struct averr *err);

void matfile_free(struct matfile_av *av);

#endif
