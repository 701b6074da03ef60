/* livein.h: where live sound comes from: a stream on a file descriptor
 * (WAV or raw PCM), a sound file fed at its own pace, or ALSA capture. */
#ifndef AVANIM_LIVEIN_H
#define AVANIM_LIVEIN_H

#include <stddef.h>
#include <stdint.h>

#include "audio.h"
#include "error.h"

enum livein_kind { LIVEIN_FD, LIVEIN_PACED, LIVEIN_ALSA };

/* An open source of sound: its rate, and what is left of a sample frame
 * read in part. */
struct livein {
	enum livein_kind kind;
	double rate;		/* Hz */
	const char *name;	/* for messages (borrowed) */
	int waking;		/* a wait ends when wake_fd can be written */
	int wake_fd;
	/* LIVEIN_FD */
	int fd;
	struct audio_raw fmt;
	unsigned char carry[8 * 64];
	size_t carry_n;
	int sized;		/* the WAV header gave the data's size */
	uint64_t data_left;	/* with sized: the data's bytes still to read */
	/* LIVEIN_PACED */
	struct audio_signal sig;
	size_t pos;
	double start;		/* progress_now() of sample 0; < 0 before the
			 * first read */
	/* LIVEIN_ALSA */
	void *pcm;
	short *pcm_buf;
};

/* Samples a read gives at most, and what a paced file or the sound card
 * gives at a time: 10 ms at 48 kHz. */
#define LIVEIN_CHUNK 480

/* Read a stream from fd: a WAV header first (PCM 8 to 32 bits or float,
 * the data's size not needed: a size of 0 or 0xFFFFFFFF, as a stream's
 * header has, goes on until the stream's end; any other ends the sound
 * there, so that chunks after the data are not taken for sound) unless
 * raw says what it is; with raw, the first 12 bytes are looked at and
 * a sound file's header refused (audio_raw_check), else they are the
 * first samples. Blocks until the header (or those bytes, or the end)
 * has come, asking stopped (NULL: never) every 100 ms while it waits: 1
 * when stopped says so before then, else 0 or -1. */
int livein_open_fd(struct livein *in, int fd, const char *name,
    const struct audio_raw *raw, int (*stopped)(void), struct averr *err);

/* A sound file (anything libsndfile reads), to be given out at the pace
 * it would be spoken, from the first read (as a sound card's capture
 * starts); rate (Hz, 0: the file's) is the rate it
 * is given out at, the whole file resampled to it first as import does,
 * as a sound card opened at that rate would give the same speech. */
int livein_open_paced(struct livein *in, const char *path, double rate,
    struct averr *err);

/* ALSA capture from device ("default" when NULL), mono 16-bit at rate
 * Hz, opened non-blocking (a device another program holds is refused
 * at once); the message names the device when it cannot be opened. */
int livein_open_alsa(struct livein *in, const char *device, double rate,
    struct averr *err);

/* What livein_read did. */
enum {
	LIVEIN_ERROR = -1,
	LIVEIN_DATA = 0,	/* *n samples (n >= 1) */
	LIVEIN_END = 1,		/* the stream ended */
	LIVEIN_AGAIN = 2	/* nothing yet (a signal came): ask again */
};

/* The next samples, mono (the channels' mean), at most max (max >=
 * LIVEIN_CHUNK); blocks until some come (a paced file until their time),
 * or a signal, but a stream or a sound card for 100 ms at most before
 * LIVEIN_AGAIN, so that the caller sees a stop while nothing comes. */
int livein_read(struct livein *in, double *x, size_t max, size_t *n,
    struct averr *err);

/* Let livein_read's waits for sound end early, with LIVEIN_AGAIN, once
 * fd can be written to (fd < 0: no more), so that a caller with output
 * waiting for its reader writes it as soon as there is room, not when
 * the next samples come. */
void livein_wake_on_write(struct livein *in, int fd);

/* For a paced file: the time (progress_now()) the next samples are due;
 * 0 for the other kinds. */
double livein_due(const struct livein *in);

/* When the samples livein_read last gave came, now being progress_now():
 * now, but for a paced file read late (live held up: a stopped process,
 * a busy machine) the time they were due, as a sound card would have
 * had them then. */
double livein_came(const struct livein *in, double now);

/* Close what in opened (not a descriptor it was given). */
void livein_close(struct livein *in);

#endif
