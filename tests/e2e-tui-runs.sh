#!/bin/sh
# Runs in the workbench at 80x24 while they train: the best epoch is "-"
# until there is one, and the progress counts what the algorithm really
# does (LM with an epoch limit of 99999 stops each network early on its
# validation error: after its first few networks of 21 the run is more
# than a ninth done, not 0%), in the workbench and in train's own
# progress bar.
. "$top_srcdir/tests/lib.sh"
need_course

av init
av import mat "$MAT" --name mp5
expect_rc 0 "import the course-shaped sets"

. "$top_srcdir/tests/tui-lib.sh"
tui_start "\"$AVANIM\" -d \"$DB\" tui"
wait_for 'mp5/train' "the workbench is up"
$T new-window -d -n trainer "$AVANIM -d $DB train --train mp5/train --valid mp5/validate --algo lm --hidden 2 --epochs 99999 --center-inputs none --name slow; sleep 600"
keys 2
wait_for '^ slow +running ' "the run shows as running"
keys Enter
wait_for 'best epoch -, ' "while it trains its best epoch is -"
screen | grep -q 'best epoch -1' && fail "the best epoch shows as -1" ||
	pass "no best epoch -1"
# Each network stops on its validation error within a few hundred
# epochs: three networks in (of 21) the run is 14% done. Two hidden units
# keep a network near a second here (16 s the run) and a few seconds
# under the sanitizers; the deadline is for a slow, busy machine.
TUI_WAIT=6000 wait_for ' (1[1-9]|[2-9][0-9])%' "after its first networks the run is more than a ninth done"
pct=$(screen | grep -o ' [0-9]*%' | head -1 | tr -d ' %')
ep=$(screen | sed -n 's/^ \([0-9]*\) epochs (at most 99999.*/\1/p')
[ -n "$ep" ] && [ "$ep" -lt 5000 ] && pass "at $pct% after $ep epochs (at most 99999 a network)" ||
	fail "epochs: '$ep'"
# The command line's own bar (the trainer's terminal) counts the same way:
# within network K (from the second) it moves on by that network's epochs
# over what those done took, so it passes (K - 1)/N + 1% once the network
# is a third of the way through those done's mean (counting against the
# limit of 99999 epochs it would sit at (K - 1)/N, shown rounded down).
# A network may stop early before that: the wait spans several.
bar_ahead() {
	$T capture-pane -p -t trainer | grep -o 'net [0-9]*/[0-9]* *\[.*\] *[0-9]*%' |
		tail -1 | awk '{ split($2, k, "/"); p = $NF; sub(/%/, "", p)
		    ok = k[1] >= 2 && p * k[2] > 100 * (k[1] - 1) + k[2] }
		    END { exit !ok }'
}
n=0
until bar_ahead || [ $n -gt $((4 * TUI_WAIT)) ]; do sleep 0.05; n=$((n + 1)); done
if bar_ahead; then
	pass "train's bar moves within a network by the pace of those done"
else
	fail "train's bar is not ahead of (K - 1)/N within network K:"
	$T capture-pane -p -t trainer | sed 's/^/  | /'
fi
keys c
wait_for 'cancel run slow\?' "c asks"
keys y
wait_for '^ slow +stopped|slow  stopped' "the run stops"
finish
