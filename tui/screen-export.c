/* screen-export.c: the Export screen. */
#include "config.h"

#include <curses.h>

#include "colour.h"
#include "draw.h"
#include "keys.h"
#include "workbench.h"

static const struct tui_key export_keys[] = {
	TUI_LIST_KEYS,
	{ { 0 }, 0, NULL }
};

static void
export_draw(struct tui *t, int top, int rows, int cols)
{
	(void)t;
	(void)rows;
	draw_text(top + 1, 1, cols - 2, COLOR_DIM, "not in this build yet");
}

static int
export_key(struct tui *t, int action, int ch)
{
	(void)t;
	(void)action;
	(void)ch;
	return 0;
}

const struct screen_ops screen_export_ops = {
	.name = "Export",
	.keys = export_keys,
	.draw = export_draw,
	.key = export_key,
};
