/* mp4.h: MP4 video (H.264 when it can) made by ffmpeg from a Y4M pipe. */
#ifndef AVANIM_MP4_H
#define AVANIM_MP4_H

#include <stdio.h>
#include <sys/types.h>

#include "error.h"
#include "image.h"
#include "y4m.h"

/*
 * An ffmpeg process turning the frames written to it into an MP4 file:
 * avanim writes YUV4MPEG2 into its standard input. The video is H.264
 * (libx264) when ffmpeg has that encoder, MPEG-4 part 2 otherwise (the
 * MP4 muxer's own choice: ffmpeg is started once per video);
 * odd sizes are padded to even ones with copies of the last column
 * and row (no pixel of the frame lost, no black edge). With a WAV file, its sound becomes
 * the audio track (AAC). ffmpeg's messages go to PATH.log, which is
 * removed when all went well. A SIGPIPE from a dead ffmpeg must be
 * ignored by the caller (the write then fails with a message).
 */
struct mp4_writer {
	pid_t pid;
	FILE *pipe;
	struct y4m_writer y4m;
	struct image pad;	/* a frame of odd sides at the even size */
	char path[4096];
	char shown[4096 + 320];	/* the name messages give: path, unless
				 * the caller names the file it becomes */
	char log[4096];
};

/* The ffmpeg on the PATH (a full path in out), or -1 with a message
 * saying it is missing and what to do instead. */
int mp4_find_ffmpeg(char *out, size_t outsz, struct averr *err);

/* The size of the video for width x height frames: odd sides padded by
 * one pixel, a copy of the last column or row (4:2:0 needs even ones). */
void mp4_coded_size(int width, int height, int *cw, int *ch);

/* Start ffmpeg writing path; audio is a WAV file or NULL. */
int mp4_open(struct mp4_writer *m, const char *path, int width, int height,
    int channels, double fps, const char *audio, struct averr *err);

int mp4_write_frame(struct mp4_writer *m, const struct image *img,
    struct averr *err);

/*
 * Whether the file at path is a whole MP4: its top-level boxes (32-bit
 * or 64-bit sizes, the last one possibly "to the end") account for every
 * byte of the file, and one of them is the movie box (moov), without
 * which no player can read it. 0, or -1 with a message naming shown
 * (path when NULL) and what is wrong.
 */
int mp4_verify(const char *path, const char *shown, struct averr *err);

/* Finish: close the pipe and wait for ffmpeg, then verify what it wrote
 * (mp4_verify): fails with ffmpeg's last message when it failed, or when
 * its file is not a whole MP4 although it exited 0 (a full disk). With
 * abandon, ffmpeg is stopped and the partial file removed. */
int mp4_close(struct mp4_writer *m, int abandon, struct averr *err);

#endif
