/* list.c: a scrolling, filterable selection. */
#include "config.h"

#include "list.h"

#include <stdlib.h>
#include <string.h>

#include "keys.h"

void
list_init(struct tui_list *l)
{
	memset(l, 0, sizeof *l);
}

int
list_update(struct tui_list *l, int n, list_name_fn name, void *ctx)
{
	int old = list_selected(l);
	int *vis = malloc(((size_t)n + 1) * sizeof *vis);

	if (vis == NULL)
		return -1;
	free(l->vis);
	l->vis = vis;
	l->n = n;
	l->nvis = 0;
	for (int i = 0; i < n; i++)
		if (l->filter[0] == '\0' ||
		    strstr(name(ctx, i), l->filter) != NULL)
			l->vis[l->nvis++] = i;
	l->sel = 0;
	for (int k = 0; k < l->nvis; k++)
		if (l->vis[k] == old)
			l->sel = k;
	if (old >= n && l->nvis > 0)
		l->sel = l->nvis - 1;
	return 0;
}

int
list_key(struct tui_list *l, int action, int page)
{
	int sel = l->sel;

	switch (action) {
	case TUI_ACT_DOWN: sel++; break;
	case TUI_ACT_UP: sel--; break;
	case TUI_ACT_PGDN: sel += page > 1 ? page - 1 : 1; break;
	case TUI_ACT_PGUP: sel -= page > 1 ? page - 1 : 1; break;
	case TUI_ACT_HOME: sel = 0; break;
	case TUI_ACT_END: sel = l->nvis - 1; break;
	default: return 0;
	}
	if (sel >= l->nvis)
		sel = l->nvis - 1;
	if (sel < 0)
		sel = 0;
	l->sel = sel;
	return 1;
}

int
list_click(struct tui_list *l, int r, int rows)
{
	if (r < 0 || r >= rows || l->top + r >= l->nvis)
		return 0;
	l->sel = l->top + r;
	return 1;
}

void
list_scroll(struct tui_list *l, int rows)
{
	if (rows < 1)
		rows = 1;
	if (l->sel < l->top)
		l->top = l->sel;
	if (l->sel >= l->top + rows)
		l->top = l->sel - rows + 1;
	if (l->top > l->nvis - rows)
		l->top = l->nvis - rows;
	if (l->top < 0)
		l->top = 0;
}

int
list_selected(const struct tui_list *l)
{
	if (l->vis == NULL || l->sel < 0 || l->sel >= l->nvis)
		return -1;
	return l->vis[l->sel];
}

void
list_free(struct tui_list *l)
{
	free(l->vis);
	l->vis = NULL;
	l->nvis = 0;
	l->n = 0;
}
