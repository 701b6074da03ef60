/* list.h: a scrolling, filterable selection over the rows of a screen. */
#ifndef AVANIM_TUI_LIST_H
#define AVANIM_TUI_LIST_H

#define LIST_FILTER_MAX 64

/*
 * The rows 0 .. n-1 of a screen's list, of which those whose name
 * contains the filter text are visible (vis[0 .. nvis-1], in order); sel
 * is an index into vis and top the first visible row drawn. vis is
 * owned (list_free).
 */
struct tui_list {
	int n;
	int *vis;
	int nvis;
	int sel;
	int top;
	char filter[LIST_FILTER_MAX];
};

/* The name of row i, for the filter. */
typedef const char *(*list_name_fn)(void *ctx, int i);

/* An empty list. */
void list_init(struct tui_list *l);

/* Take n rows (after a reload or a filter change), keeping the selected
 * row selected when its name is still there. Returns -1 out of memory. */
int list_update(struct tui_list *l, int n, list_name_fn name, void *ctx);

/* Move the selection for a TUI_ACT_* movement with a page of page rows;
 * 1 when action was a movement. */
int list_key(struct tui_list *l, int action, int page);

/* Select the row drawn at row r of the list's window, rows rows tall
 * (r 0 is its first row, where row top of vis shows); 1 when r was on
 * a row. */
int list_click(struct tui_list *l, int r, int rows);

/* Scroll so that the selection shows in a window of rows rows. */
void list_scroll(struct tui_list *l, int rows);

/* The selected row (0 .. n-1), or -1 when nothing is visible. */
int list_selected(const struct tui_list *l);

void list_free(struct tui_list *l);

#endif
