/* font.c: a small bitmap font of the ten digits, for frame numbers. */
#include "config.h"

#include "font.h"

#include <string.h>

/* Each digit as FONT_H rows of FONT_W bits, the leftmost dot highest. */
static const uint8_t digits[10][FONT_H] = {
	{ 0x0e, 0x11, 0x13, 0x15, 0x19, 0x11, 0x0e },	/* 0 */
	{ 0x04, 0x0c, 0x04, 0x04, 0x04, 0x04, 0x0e },	/* 1 */
	{ 0x0e, 0x11, 0x01, 0x02, 0x04, 0x08, 0x1f },	/* 2 */
	{ 0x1e, 0x01, 0x01, 0x0e, 0x01, 0x01, 0x1e },	/* 3 */
	{ 0x02, 0x06, 0x0a, 0x12, 0x1f, 0x02, 0x02 },	/* 4 */
	{ 0x1f, 0x10, 0x1e, 0x01, 0x01, 0x11, 0x0e },	/* 5 */
	{ 0x06, 0x08, 0x10, 0x1e, 0x11, 0x11, 0x0e },	/* 6 */
	{ 0x1f, 0x01, 0x02, 0x04, 0x08, 0x08, 0x08 },	/* 7 */
	{ 0x0e, 0x11, 0x11, 0x0e, 0x11, 0x11, 0x0e },	/* 8 */
	{ 0x0e, 0x11, 0x11, 0x0f, 0x01, 0x02, 0x0c },	/* 9 */
};

int
font_text_width(const char *text, int scale)
{
	int n = (int)strlen(text);

	return n == 0 ? 0 : (n * (FONT_W + FONT_GAP) - FONT_GAP) * scale;
}

static void
put_dot(struct image *img, int x, int y, int scale, uint8_t value)
{
	for (int dy = 0; dy < scale; dy++)
		for (int dx = 0; dx < scale; dx++) {
			int px = x + dx, py = y + dy;

			if (px < 0 || py < 0 || px >= img->width ||
			    py >= img->height)
				continue;
			memset(img->px + ((size_t)py * img->width + px) *
			    img->channels, value, (size_t)img->channels);
		}
}

void
font_draw(struct image *img, int x, int y, const char *text, int scale,
    uint8_t value)
{
	for (; *text != '\0'; text++, x += (FONT_W + FONT_GAP) * scale) {
		const uint8_t *g;

		if (*text < '0' || *text > '9')
			continue;
		g = digits[*text - '0'];
		for (int row = 0; row < FONT_H; row++)
			for (int col = 0; col < FONT_W; col++)
				if (g[row] & (1 << (FONT_W - 1 - col)))
					put_dot(img, x + col * scale,
					    y + row * scale, scale, value);
	}
}
