/* facedetect.h: the face in a photo, by OpenCV's cascade detector. */
#ifndef AVANIM_FACEDETECT_H
#define AVANIM_FACEDETECT_H

#include <stddef.h>

#ifdef __cplusplus
extern "C" {
#endif

/*
 * Find the largest frontal face in the gray image gray (width x height
 * bytes, row after row) with the cascade file cascade (OpenCV's XML):
 * its box in box (x, y, width, height, 0-based pixels). Returns 1 for a
 * face, 0 for none, -1 with a message in msg (msgsize bytes) when the
 * cascade cannot be read or the detector fails. Never throws.
 */
int facedetect_gray(const unsigned char *gray, int width, int height,
    const char *cascade, int box[4], char *msg, size_t msgsize);

#ifdef __cplusplus
}
#endif

#endif
