/* y4m.h: YUV4MPEG2 video files (what ffmpeg and players read as .y4m). */
#ifndef AVANIM_Y4M_H
#define AVANIM_Y4M_H

#include <stdint.h>
#include <stdio.h>

#include "error.h"
#include "image.h"

/*
 * A YUV4MPEG2 stream being written to fp (owned by the caller): 4:2:0
 * with the chroma sited between the pixels ("C420jpeg"), progressive,
 * square pixels. Frames are converted with BT.601 in studio range (Y 16
 * to 235): RGB by its matrix, gray as R = G = B, which gives Y alone and
 * neutral chroma (128). Each chroma sample is the mean of its 2 x 2
 * pixels (fewer at an odd right or bottom edge). Gray frames take a
 * fast path of the same bytes: Y from a table of the 256 levels, the
 * chroma planes written once at 128. The struct owns its plane buffer.
 */
struct y4m_writer {
	FILE *fp;
	const char *name;	/* for messages */
	int width, height, channels;
	uint8_t *planes;	/* Y, then Cb, then Cr */
	size_t frames;		/* written so far */
	uint8_t gray_luma[256];	/* gray: Y of each level; chroma stays 128 */
};

/* The frame rate fps as a fraction num/den for the header: whole rates
 * as N:1, NTSC-like rates (29.97...) as N*1000:1001, others to 1/1000. */
void y4m_rate(double fps, int *num, int *den);

/* The slowest and fastest rates a video is made at, frames a second. */
#define Y4M_FPS_MIN 0.01
#define Y4M_FPS_MAX 1000

/* 0 when fps is a rate y4m_rate writes within 0.1% (Y4M_FPS_MIN to
 * Y4M_FPS_MAX); else -1 with a message naming it. */
int y4m_rate_check(double fps, struct averr *err);

/* Write the stream header for width x height frames of channels (1 or 3)
 * at fps frames a second. */
int y4m_open(struct y4m_writer *y, FILE *fp, const char *name, int width,
    int height, int channels, double fps, struct averr *err);

/* Write one frame (same size and channels as opened). */
int y4m_write_frame(struct y4m_writer *y, const struct image *img,
    struct averr *err);

/* Free the buffer (fp is left to the caller); safe twice. */
void y4m_close(struct y4m_writer *y);

#endif
