/* font.h: a small bitmap font of the ten digits and the few other
 * characters that labels use ("NEUTRAL", '#', ':', '-'), for frame
 * numbers. */
#ifndef AVANIM_FONT_H
#define AVANIM_FONT_H

#include <stdint.h>

#include "image.h"

/* A digit is FONT_W x FONT_H dots, with FONT_GAP blank dots after it. */
#define FONT_W 5
#define FONT_H 7
#define FONT_GAP 1

/* The width in pixels of text drawn with dots of scale x scale pixels. */
int font_text_width(const char *text, int scale);

/*
 * Draw the characters of text with the top left corner at (x, y), each dot a
 * scale x scale square of value in every channel; characters other than
 * characters the font lacks leave a blank of a digit's width. Clipped to the image.
 */
void font_draw(struct image *img, int x, int y, const char *text, int scale,
    uint8_t value);

#endif
