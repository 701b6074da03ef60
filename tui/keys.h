/* keys.h: key tables: the keys of each action, with the help text that the
 * help overlay, "avanim tui --keys" and the man page share. */
#ifndef AVANIM_TUI_KEYS_H
#define AVANIM_TUI_KEYS_H

#include <stdio.h>

#define TUI_KEY_MAX 6	/* keys per action */

/* Actions every list screen shares; a screen's own start at TUI_ACT_OWN. */
enum tui_action {
	TUI_ACT_NONE = 0,
	TUI_ACT_DOWN,
	TUI_ACT_UP,
	TUI_ACT_PGDN,
	TUI_ACT_PGUP,
	TUI_ACT_HOME,
	TUI_ACT_END,
	TUI_ACT_OPEN,
	TUI_ACT_FILTER,
	TUI_ACT_OWN = 100
};

/*
 * One row of a key table: up to TUI_KEY_MAX curses key codes (0 ends the
 * list), the action they trigger and one line of help. A table ends with
 * a row whose help is NULL.
 */
struct tui_key {
	int keys[TUI_KEY_MAX];
	int action;
	const char *help;
};

/* The rows every list screen starts its table with. */
#define TUI_LIST_KEYS \
	{ { 'j', KEY_DOWN }, TUI_ACT_DOWN, "select the next row" }, \
	{ { 'k', KEY_UP }, TUI_ACT_UP, "select the previous row" }, \
	{ { KEY_NPAGE }, TUI_ACT_PGDN, "one page down" }, \
	{ { KEY_PPAGE }, TUI_ACT_PGUP, "one page up" }, \
	{ { KEY_HOME, 'g' }, TUI_ACT_HOME, "the first row" }, \
	{ { KEY_END, 'G' }, TUI_ACT_END, "the last row" }, \
	{ { '\n', '\r', KEY_ENTER }, TUI_ACT_OPEN, \
	    "open the selected row (Esc or q goes back)" }, \
	{ { '/' }, TUI_ACT_FILTER, "filter the list by name (Esc clears)" }

/* The action of key ch in table, or TUI_ACT_NONE. */
int tui_key_lookup(const struct tui_key *table, int ch);

/* The name of key ch as the help and the man page spell it ("j",
 * "Down", "PgUp", "Enter", "Shift-Tab", "F1"), in buf (size n). */
const char *tui_key_name(int ch, char *buf, size_t n);

/* The names of a row's keys, comma separated, duplicates dropped
 * ("Enter" once for '\n', '\r' and KEY_ENTER), in buf. */
const char *tui_key_names(const struct tui_key *row, char *buf, size_t n);

/* Print table as "SCREEN<TAB>KEYS<TAB>HELP" lines. */
void tui_keys_print(FILE *fp, const char *screen, const struct tui_key *table);

#endif
