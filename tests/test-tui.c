/* test-tui.c: the workbench's list selection and filter, key names (the
 * key tables themselves: tests/tui-keys.sh) and the string lists its
 * screens keep their names in. */
#include "config.h"

#include <curses.h>
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <stdio.h>
#include <string.h>

#include <cmocka.h>

#include "keys.h"
#include "list.h"
#include "strlist.h"

static const char *const names[] = { "mp5/test", "mp5/train",
    "mp5/validate", "mouth", "demo/train" };
#define NNAMES ((int)(sizeof names / sizeof names[0]))

static const char *
name_of(void *ctx, int i)
{
	(void)ctx;
	return names[i];
}

static void
test_list_moves_stay_inside(void **state)
{
	struct tui_list l;

	(void)state;
	list_init(&l);
	assert_int_equal(list_selected(&l), -1);
	assert_int_equal(list_update(&l, NNAMES, name_of, NULL), 0);
	assert_int_equal(list_selected(&l), 0);
	assert_true(list_key(&l, TUI_ACT_UP, 10));
	assert_int_equal(list_selected(&l), 0);
	list_key(&l, TUI_ACT_END, 10);
	assert_int_equal(list_selected(&l), NNAMES - 1);
	list_key(&l, TUI_ACT_DOWN, 10);
	assert_int_equal(list_selected(&l), NNAMES - 1);
	/* A page of 3 rows moves 2, keeping one row of context. */
	list_key(&l, TUI_ACT_HOME, 3);
	list_key(&l, TUI_ACT_PGDN, 3);
	assert_int_equal(list_selected(&l), 2);
	assert_false(list_key(&l, TUI_ACT_OPEN, 3));
	list_free(&l);
}

static void
test_list_scroll_and_click(void **state)
{
	struct tui_list l;

	(void)state;
	list_init(&l);
	list_update(&l, NNAMES, name_of, NULL);
	list_key(&l, TUI_ACT_END, 2);
	list_scroll(&l, 2);
	/* The last row shows at the bottom of a window of two. */
	assert_int_equal(l.top, NNAMES - 2);
	assert_true(list_click(&l, 0, 2));
	assert_int_equal(list_selected(&l), NNAMES - 2);
	assert_false(list_click(&l, 2, 2));
	assert_false(list_click(&l, -1, 2));
	/* A row under the window (a footer) is not a row of the list,
	 * even when there are rows beyond the window. */
	list_key(&l, TUI_ACT_HOME, 2);
	list_scroll(&l, 2);
	assert_false(list_click(&l, 3, 2));
	assert_int_equal(list_selected(&l), 0);
	assert_true(list_click(&l, 1, 2));
	assert_int_equal(list_selected(&l), 1);
	list_key(&l, TUI_ACT_HOME, 2);
	list_scroll(&l, 2);
	assert_int_equal(l.top, 0);
	list_free(&l);
}

static void
test_list_filter_keeps_selection(void **state)
{
	struct tui_list l;

	(void)state;
	list_init(&l);
	list_update(&l, NNAMES, name_of, NULL);
	list_key(&l, TUI_ACT_DOWN, 1);	/* mp5/train */
	strcpy(l.filter, "train");
	list_update(&l, NNAMES, name_of, NULL);
	assert_int_equal(l.nvis, 2);
	assert_int_equal(list_selected(&l), 1);
	strcpy(l.filter, "nothing");
	list_update(&l, NNAMES, name_of, NULL);
	assert_int_equal(l.nvis, 0);
	assert_int_equal(list_selected(&l), -1);
	assert_true(list_key(&l, TUI_ACT_DOWN, 1));
	assert_int_equal(list_selected(&l), -1);
	l.filter[0] = '\0';
	list_update(&l, NNAMES, name_of, NULL);
	assert_int_equal(l.nvis, NNAMES);
	/* The list got shorter under the selection: the last row. */
	list_key(&l, TUI_ACT_END, 1);
	list_update(&l, 2, name_of, NULL);
	assert_int_equal(list_selected(&l), 1);
	list_free(&l);
}

static void
test_key_names(void **state)
{
	char buf[64];
	static const struct tui_key enter = { { '\n', '\r', KEY_ENTER }, 1,
	    "open" };
	static const struct tui_key move = { { 'j', KEY_DOWN, KEY_NPAGE,
	    KEY_BTAB, KEY_F(1), 27 }, 1, "move" };

	(void)state;
	assert_string_equal(tui_key_name('q', buf, sizeof buf), "q");
	assert_string_equal(tui_key_name(' ', buf, sizeof buf), "Space");
	assert_string_equal(tui_key_name(KEY_F(10), buf, sizeof buf), "F10");
	assert_string_equal(tui_key_name(4, buf, sizeof buf), "Ctrl-D");
	/* Three codes of one key are named once. */
	assert_string_equal(tui_key_names(&enter, buf, sizeof buf), "Enter");
	assert_string_equal(tui_key_names(&move, buf, sizeof buf),
	    "j, Down, PgDn, Shift-Tab, F1, Esc");
}

static void
test_strlist_holds_copies(void **state)
{
	struct strlist l = STRLIST_INIT;
	char name[16];

	(void)state;
	assert_int_equal(strlist_find(&l, "mp5/test"), -1);
	/* More names than the first allocation holds. */
	for (int k = 0; k < 40; k++) {
		snprintf(name, sizeof name, "run-%d", k);
		assert_int_equal(strlist_add(&l, name), 0);
	}
	snprintf(name, sizeof name, "changed");
	assert_int_equal(l.n, 40);
	assert_string_equal(l.v[0], "run-0");
	assert_string_equal(l.v[39], "run-39");
	assert_int_equal(strlist_find(&l, "run-17"), 17);
	assert_int_equal(strlist_find(&l, "run-40"), -1);
	/* The first of two equal names. */
	assert_int_equal(strlist_add(&l, "run-3"), 0);
	assert_int_equal(strlist_find(&l, "run-3"), 3);
	strlist_clear(&l);
	assert_null(l.v);
	assert_int_equal(l.n, 0);
	assert_int_equal(strlist_find(&l, "run-0"), -1);
	/* Empty again, it is used again. */
	assert_int_equal(strlist_add(&l, "mouth"), 0);
	assert_int_equal(strlist_find(&l, "mouth"), 0);
	strlist_clear(&l);
}

/* A run whose training set is unknown: a NULL entry keeps the list beside
 * the runs' list aligned, and no name finds it. */
static void
test_strlist_no_name(void **state)
{
	struct strlist runs = STRLIST_INIT, trained_on = STRLIST_INIT;

	(void)state;
	assert_int_equal(strlist_add(&runs, "run-1"), 0);
	assert_int_equal(strlist_add(&trained_on, NULL), 0);
	assert_int_equal(strlist_add(&runs, "run-2"), 0);
	assert_int_equal(strlist_add(&trained_on, "mp5/train"), 0);
	assert_int_equal(trained_on.n, runs.n);
	assert_null(trained_on.v[0]);
	assert_string_equal(trained_on.v[1], "mp5/train");
	assert_int_equal(strlist_find(&trained_on, "mp5/train"), 1);
	assert_int_equal(strlist_find(&trained_on, ""), -1);
	assert_int_equal(strlist_find(&trained_on, "run-1"), -1);
	strlist_clear(&runs);
	strlist_clear(&trained_on);
	assert_null(trained_on.v);
	assert_int_equal(trained_on.n, 0);
}

int
main(void)
{
	const struct CMUnitTest tests[] = {
		cmocka_unit_test(test_list_moves_stay_inside),
		cmocka_unit_test(test_list_scroll_and_click),
		cmocka_unit_test(test_list_filter_keeps_selection),
		cmocka_unit_test(test_key_names),
		cmocka_unit_test(test_strlist_holds_copies),
		cmocka_unit_test(test_strlist_no_name),
	};

	return cmocka_run_group_tests(tests, NULL, NULL);
}
