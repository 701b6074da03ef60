/* screen-preview.c: the Preview screen. */
#include "config.h"

#include <curses.h>

#include "colour.h"
#include "draw.h"
#include "keys.h"
#include "workbench.h"

static const struct tui_key preview_keys[] = {
	TUI_LIST_KEYS,
	{ { 0 }, 0, NULL }
};

static void
preview_draw(struct tui *t, int top, int rows, int cols)
{
	(void)t;
	(void)rows;
	draw_text(top + 1, 1, cols - 2, COLOR_DIM, "not in this build yet");
}

static int
preview_key(struct tui *t, int action, int ch)
{
	(void)t;
	(void)action;
	(void)ch;
	return 0;
}

const struct screen_ops screen_preview_ops = {
	.name = "Preview",
	.keys = preview_keys,
	.draw = preview_draw,
	.key = preview_key,
};
