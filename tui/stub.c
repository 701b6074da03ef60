/* stub.c: placeholder until the workbench lands. */
#include "config.h"

#include "tui.h"

extern int avanim_tui_placeholder;
int avanim_tui_placeholder;
