/* colour.h: colour roles, their monochrome fallback, and the gray ramp
 * that draws images. */
#ifndef AVANIM_TUI_COLOUR_H
#define AVANIM_TUI_COLOUR_H

#include <curses.h>

/* What a piece of the screen is; each role has a colour and a
 * monochrome look. */
enum colour_role {
	COLOR_NORMAL = 0,
	COLOR_TITLE,		/* the header line */
	COLOR_TAB,		/* a tab in the tab bar */
	COLOR_TAB_ACTIVE,	/* the current screen's tab */
	COLOR_HEADING,		/* column headings, section titles */
	COLOR_SELECTED,		/* the selected row */
	COLOR_STATUS,		/* the status and key-hint line */
	COLOR_GOOD,		/* done, finished, better */
	COLOR_BAD,		/* errors, failed, worse */
	COLOR_BUSY,		/* running */
	COLOR_DIM,		/* secondary text, axes */
	COLOR_TRACK_W,		/* the w track and bars */
	COLOR_TRACK_H1,		/* the h1 track */
	COLOR_TRACK_H2,		/* the h2 track */
	COLOR_TRACK_AUDIO,	/* audio energy */
	COLOR_TRAIN,		/* training error curve */
	COLOR_VALID,		/* validation error curve */
	COLOR_ROLES
};

/* How images are drawn. */
enum image_mode {
	IMAGE_ASCII,		/* shading characters, no colour */
	IMAGE_GRAY256,		/* upper half blocks, the 24-step gray ramp */
	IMAGE_TRUECOLOR		/* upper half blocks, 24-bit gray */
};

/* Choose colours or monochrome after initscr: monochrome when the
 * terminal has no colours or NO_COLOR is set (non-empty). */
void colour_init(void);

/* The attributes to draw role with. */
attr_t colour_attr(enum colour_role role);

/* Whether colours are in use. */
int colour_enabled(void);

/* How images are drawn on this terminal. */
enum image_mode colour_image_mode(void);

/* The number of gray levels of the image pairs (0 in ASCII mode). */
int colour_gray_levels(void);

/* The colour pair (for setcchar's extended pair argument, since it may
 * be over 255) of a cell whose upper pixel has gray level top and lower
 * pixel bottom (0 .. colour_gray_levels() - 1). */
int colour_gray_pair(int top, int bottom);

/* Whether colour images can be drawn in colour (the 6 x 6 x 6 colour
 * cube, one pair for each two colours of a cell, made when first used):
 * colours in use and enough pairs. */
int colour_rgb_enabled(void);

/* The colour cube's index (0 .. 215) nearest the colour rgb[3]. */
int colour_rgb_index(const unsigned char *rgb);

/* The colour pair of a cell whose upper pixel has cube colour top and
 * lower pixel bottom (colour_rgb_index), made when first asked for. */
int colour_rgb_pair(int top, int bottom);

#endif
