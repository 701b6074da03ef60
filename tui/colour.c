/* colour.c: colour roles, the monochrome fallback and the gray ramp. */
#include "config.h"

#include "colour.h"

#include <stdlib.h>
#include <string.h>

/* Colour pairs of the roles are 1 .. COLOR_ROLES - 1; the image's gray
 * pairs start here. */
#define GRAY_PAIR_BASE 32

static const struct {
	short fg, bg;
	attr_t colour;		/* extra attributes with colour */
	attr_t mono;		/* the attributes without colour */
} roles[COLOR_ROLES] = {
	[COLOR_NORMAL] = { -1, -1, 0, 0 },
	[COLOR_TITLE] = { COLOR_WHITE, COLOR_BLUE, A_BOLD, A_REVERSE },
	[COLOR_TAB] = { COLOR_WHITE, -1, 0, 0 },
	[COLOR_TAB_ACTIVE] = { COLOR_BLACK, COLOR_CYAN, A_BOLD,
	    A_REVERSE | A_BOLD },
	[COLOR_HEADING] = { COLOR_YELLOW, -1, A_BOLD, A_BOLD | A_UNDERLINE },
	[COLOR_SELECTED] = { COLOR_BLACK, COLOR_CYAN, 0, A_REVERSE },
	[COLOR_STATUS] = { COLOR_BLACK, COLOR_WHITE, 0, A_REVERSE },
	[COLOR_GOOD] = { COLOR_GREEN, -1, 0, 0 },
	[COLOR_BAD] = { COLOR_RED, -1, A_BOLD, A_BOLD },
	[COLOR_BUSY] = { COLOR_YELLOW, -1, 0, A_BOLD },
	[COLOR_DIM] = { COLOR_BLUE, -1, A_BOLD, A_DIM },
	[COLOR_TRACK_W] = { COLOR_GREEN, -1, 0, 0 },
	[COLOR_TRACK_H1] = { COLOR_CYAN, -1, 0, 0 },
	[COLOR_TRACK_H2] = { COLOR_MAGENTA, -1, 0, 0 },
	[COLOR_TRACK_AUDIO] = { COLOR_YELLOW, -1, 0, 0 },
	[COLOR_TRAIN] = { COLOR_CYAN, -1, 0, 0 },
	[COLOR_VALID] = { COLOR_MAGENTA, -1, A_BOLD, A_BOLD },
};

/* The colour cube: 6 levels a channel, as xterm's 256 colours have it. */
#define CUBE 216
static const int cube_level[6] = { 0, 95, 135, 175, 215, 255 };

static int use_colour;
static int rgb_base;			/* the first cube pair, or 0 */
static unsigned char rgb_made[CUBE * CUBE / 8];
static enum image_mode img_mode = IMAGE_ASCII;
static int gray_levels;

static int
env_says(const char *name, const char *a, const char *b)
{
	const char *v = getenv(name);

	return v != NULL && (strcmp(v, a) == 0 || strcmp(v, b) == 0);
}

/* Colour number of gray level k of n. */
static int
gray_colour(int k, int n)
{
	if (img_mode == IMAGE_TRUECOLOR) {
		int v = (k * 255 + (n - 1) / 2) / (n - 1);

		return (v << 16) | (v << 8) | v;
	}
	/* 16 is black, 232..255 the 24 grays, 231 white. */
	return k == 0 ? 16 : k == n - 1 ? 231 : 232 + (k - 1) * 23 / (n - 3);
}

static void
init_gray_pairs(void)
{
	int n = img_mode == IMAGE_TRUECOLOR ? 48 : 26;

	if (COLOR_PAIRS < GRAY_PAIR_BASE + n * n) {
		img_mode = IMAGE_ASCII;
		return;
	}
	gray_levels = n;
	for (int top = 0; top < n; top++)
		for (int bot = 0; bot < n; bot++)
			init_extended_pair(GRAY_PAIR_BASE + top * n + bot,
			    gray_colour(top, n), gray_colour(bot, n));
}

void
colour_init(void)
{
	const char *nc = getenv("NO_COLOR");

	use_colour = has_colors() && (nc == NULL || nc[0] == '\0');
	img_mode = IMAGE_ASCII;
	gray_levels = 0;
	if (!use_colour)
		return;
	start_color();
	use_default_colors();
	for (int r = 1; r < COLOR_ROLES; r++)
		init_pair((short)r, roles[r].fg, roles[r].bg);
	if (COLORS >= 0x1000000 && (env_says("COLORTERM", "truecolor",
	    "24bit")))
		img_mode = IMAGE_TRUECOLOR;
	else if (COLORS >= 256)
		img_mode = IMAGE_GRAY256;
	if (img_mode != IMAGE_ASCII)
		init_gray_pairs();
	memset(rgb_made, 0, sizeof rgb_made);
	rgb_base = 0;
	if (img_mode != IMAGE_ASCII && COLOR_PAIRS >= GRAY_PAIR_BASE +
	    gray_levels * gray_levels + CUBE * CUBE)
		rgb_base = GRAY_PAIR_BASE + gray_levels * gray_levels;
}

int
colour_rgb_enabled(void)
{
	return rgb_base > 0;
}

static int
cube_step(int v)
{
	return v < 48 ? 0 : v < 115 ? 1 : (v - 35) / 40;
}

int
colour_rgb_index(const unsigned char *rgb)
{
	return 36 * cube_step(rgb[0]) + 6 * cube_step(rgb[1]) +
	    cube_step(rgb[2]);
}

/* The terminal's colour number of cube colour k. */
static int
cube_colour(int k)
{
	if (img_mode == IMAGE_TRUECOLOR)
		return (cube_level[k / 36] << 16) |
		    (cube_level[k / 6 % 6] << 8) | cube_level[k % 6];
	return 16 + k;
}

int
colour_rgb_pair(int top, int bottom)
{
	int k = top * CUBE + bottom;

	if (!(rgb_made[k / 8] & (1 << (k % 8)))) {
		init_extended_pair(rgb_base + k, cube_colour(top),
		    cube_colour(bottom));
		rgb_made[k / 8] |= (unsigned char)(1 << (k % 8));
	}
	return rgb_base + k;
}

attr_t
colour_attr(enum colour_role role)
{
	if (!use_colour)
		return roles[role].mono;
	if (role == COLOR_NORMAL)
		return A_NORMAL;
	return COLOR_PAIR(role) | roles[role].colour;
}

int
colour_enabled(void)
{
	return use_colour;
}

enum image_mode
colour_image_mode(void)
{
	return img_mode;
}

int
colour_gray_levels(void)
{
	return gray_levels;
}

int
colour_gray_pair(int top, int bottom)
{
	return GRAY_PAIR_BASE + top * gray_levels + bottom;
}
