/* tui.h: the ncurses workbench. */
#ifndef AVANIM_TUI_H
#define AVANIM_TUI_H

#endif
