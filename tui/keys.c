/* keys.c: key tables, key names and their listing. */
#include "config.h"

#include "keys.h"

#include <curses.h>
#include <string.h>

int
tui_key_lookup(const struct tui_key *table, int ch)
{
	for (const struct tui_key *r = table; r->help != NULL; r++)
		for (int i = 0; i < TUI_KEY_MAX && r->keys[i] != 0; i++)
			if (r->keys[i] == ch)
				return r->action;
	return TUI_ACT_NONE;
}

const char *
tui_key_name(int ch, char *buf, size_t n)
{
	static const struct {
		int ch;
		const char *name;
	} names[] = {
		{ KEY_DOWN, "Down" }, { KEY_UP, "Up" }, { KEY_LEFT, "Left" },
		{ KEY_RIGHT, "Right" }, { KEY_NPAGE, "PgDn" },
		{ KEY_PPAGE, "PgUp" }, { KEY_HOME, "Home" }, { KEY_END, "End" },
		{ '\n', "Enter" }, { '\r', "Enter" }, { KEY_ENTER, "Enter" },
		{ '\t', "Tab" }, { KEY_BTAB, "Shift-Tab" }, { 27, "Esc" },
		{ ' ', "Space" }, { KEY_BACKSPACE, "Backspace" },
		{ 127, "Backspace" }, { KEY_DC, "Delete" },
	};

	for (size_t i = 0; i < sizeof names / sizeof names[0]; i++)
		if (names[i].ch == ch) {
			snprintf(buf, n, "%s", names[i].name);
			return buf;
		}
	if (ch >= KEY_F(1) && ch <= KEY_F(12))
		snprintf(buf, n, "F%d", ch - KEY_F(0));
	else if (ch > 32 && ch < 127)
		snprintf(buf, n, "%c", ch);
	else if (ch > 0 && ch < 27)
		snprintf(buf, n, "Ctrl-%c", 'A' + ch - 1);
	else
		snprintf(buf, n, "key %d", ch);
	return buf;
}

const char *
tui_key_names(const struct tui_key *row, char *buf, size_t n)
{
	char one[32];
	size_t len = 0;

	buf[0] = '\0';
	for (int i = 0; i < TUI_KEY_MAX && row->keys[i] != 0; i++) {
		const char *name = tui_key_name(row->keys[i], one, sizeof one);
		int dup = 0;

		for (int k = 0; k < i; k++) {
			char prev[32];

			if (strcmp(tui_key_name(row->keys[k], prev,
			    sizeof prev), name) == 0)
				dup = 1;
		}
		if (dup)
			continue;
		len += (size_t)snprintf(buf + len, len < n ? n - len : 0,
		    "%s%s", len ? ", " : "", name);
	}
	return buf;
}

void
tui_keys_print(FILE *fp, const char *screen, const struct tui_key *table)
{
	char names[128];

	for (const struct tui_key *r = table; r->help != NULL; r++)
		fprintf(fp, "%s\t%s\t%s\n", screen,
		    tui_key_names(r, names, sizeof names), r->help);
}
