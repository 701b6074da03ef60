/* tui.h: the ncurses workbench, as the tui command calls it. This header
 * does not include curses. */
#ifndef AVANIM_TUI_H
#define AVANIM_TUI_H

#include <stdio.h>

#include "error.h"

/* Runs the subcommand argv[0] with its arguments in this process (the
 * command table's exec); returns its exit status. The workbench calls it
 * in a child process for work that goes on in the background. */
typedef int (*tui_cmd_fn)(int argc, char **argv);

/*
 * Open the store at db_path (it must exist) and run the workbench on the
 * terminal until the user quits; the terminal is restored on every
 * return. run_cmd starts background work (training, rendering). Returns
 * 0, or -1 with err filled (no store, not a terminal, the terminal
 * cannot be set up).
 */
int tui_run(const char *db_path, tui_cmd_fn run_cmd, struct averr *err);

/* Print every screen's keys as "SCREEN<TAB>KEYS<TAB>HELP" lines, the
 * workbench's own (screen "All") first: what avanim-tui(1) lists. */
void tui_print_keys(FILE *fp);

#endif
