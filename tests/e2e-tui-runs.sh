#!/bin/sh
# Runs in the workbench at 80x24 while they train: the best epoch is "-"
# until there is one, and the progress counts what the algorithm really
# does (LM with an epoch limit of 99999 stops each network early on its
# validation error: after the first of 9 networks the run is at least
# 1/9 done, not 0%); a cancelled run from the form: its message is in the
# status line.
. "$top_srcdir/tests/lib.sh"
need_course

av init
av import mat "$MAT" --name mp5
expect_rc 0 "import the course-shaped sets"

. "$top_srcdir/tests/tui-lib.sh"
tui_start "\"$AVANIM\" -d \"$DB\" tui"
wait_for 'mp5/train' "the workbench is up"
$T new-window -d -n trainer "$AVANIM -d $DB train --train mp5/train --valid mp5/validate --algo lm --hidden 5 --epochs 99999 --name slow; sleep 600"
keys 2
wait_for '^ slow +running ' "the run shows as running"
keys Enter
wait_for 'best epoch -, ' "while it trains its best epoch is -"
screen | grep -q 'best epoch -1' && fail "the best epoch shows as -1" ||
	pass "no best epoch -1"
# The first network stops on its validation error within a few hundred
# epochs: the run is then at least 11% done.
TUI_WAIT=1200 wait_for ' (1[1-9]|[2-9][0-9])%' "after its first network the run is more than a ninth done"
pct=$(screen | grep -o ' [0-9]*%' | head -1 | tr -d ' %')
ep=$(screen | sed -n 's/^ \([0-9]*\) epochs (at most 99999.*/\1/p')
[ -n "$ep" ] && [ "$ep" -lt 5000 ] && pass "at $pct% after $ep epochs (of at most 899991)" ||
	fail "epochs: '$ep'"
keys c
wait_for 'cancel run slow\?' "c asks"
keys y
wait_for '^ slow +stopped|slow  stopped' "the run stops"
finish
