#!/bin/sh
# The workbench's new-run form at 80x24 is train's command line: it has a
# field for every option train has (from avanim help train), its
# defaults are train's (a run started from the untouched form is
# configured as "avanim train" with no options), and the options changed
# in it reach the run.
. "$top_srcdir/tests/lib.sh"
command -v jq >/dev/null 2>&1 || skip "jq is not installed"

av init
# Two small sets made here: 60 frames, 4 audio columns, a visual track.
awk 'BEGIN { for (i = 0; i < 60; i++) { printf "%.3f", sin(i * 0.3)
    for (j = 1; j < 4; j++) printf ",%.3f", cos(i * 0.1 * j); print "" } }' >"$TMP/audio.csv"
awk 'BEGIN { for (i = 0; i < 60; i++) printf "%.3f,%.3f,%.3f\n", sin(i * 0.3),
    cos(i * 0.2), sin(i * 0.1) }' >"$TMP/visual.csv"
for s in s/train s/valid; do
	av import csv --audio "$TMP/audio.csv" --visual "$TMP/visual.csv" --name "$s"
	expect_rc 0 "import $s"
done
# The command line's run, with train's defaults.
av train --train s/train --valid s/valid --name cli
expect_rc 0 "train from the command line"

. "$top_srcdir/tests/tui-lib.sh"
tui_start "\"$AVANIM\" -d \"$DB\" tui"
wait_for 's/train' "the workbench is up"
keys 2 n
wait_for 'New run' "n opens the form"
# The field labels, as train's help names the options.
"$AVANIM" help train | sed -n 's/^  --\([a-z-]*\) .*/\1/p' |
    grep -v -e '^train$' -e '^valid$' -e '^name$' -e '^json$' >"$TMP/opts"
screen >"$TMP/form"
keys End
missing=""
while read -r o; do
	grep -qE "^    $o( |\$)" "$TMP/form" || screen | grep -qE "^    $o( |\$)" || missing="$missing $o"
done <"$TMP/opts"
[ -z "$missing" ] && pass "the form has a field for each of train's $(wc -l <"$TMP/opts") options" ||
	fail "the form lacks:$missing"
screen >"$TMP/form-end"
grep -qE '^    context +w=8:1,h2=12:2 *$' "$TMP/form-end" &&
	grep -qE '^    center-targets +w,h2 *$' "$TMP/form-end" &&
	grep -qE '^    center-inputs +w=both *$' "$TMP/form-end" &&
	grep -qE '^    patience +100 *$' "$TMP/form-end" &&
	pass "the inputs' fields show train's defaults" ||
	{ fail "the form's end:"; sed 's/^/  | /' "$TMP/form-end"; }
grep -qE '^    training set +< s/train' "$TMP/form" && grep -qE '^    validation set +< s/valid' "$TMP/form" &&
	grep -qE '^    name ' "$TMP/form" && pass "and the sets and the name" || fail "no sets or name field"

# The untouched form's run is configured as train's defaults.
keys Escape
wait_gone 'New run' "Esc closes the form"
keys n
wait_for 'New run' "n opens it again"
keys Enter
wait_for '^ run-[0-9]+ +done ' "the form's run finishes"
n=$(screen | sed -n 's/^ \(run-[0-9]*\) .*/\1/p' | head -1)
av show cli --json
jq -S '.config | del(.train, .valid)' "$TMP/out" >"$TMP/cli.json"
av show "$n" --json
jq -S '.config | del(.train, .valid)' "$TMP/out" >"$TMP/form.json"
cmp -s "$TMP/cli.json" "$TMP/form.json" && pass "the form's defaults are train's: $(jq -c . "$TMP/form.json" | cut -c1-60)..." ||
	{ fail "the form's run is configured otherwise:"; diff "$TMP/cli.json" "$TMP/form.json"; }

# Options changed in the form reach the run: a name, adam, 40 epochs,
# joint, a committee of 2.
keys n
wait_for 'New run' "the form again"
# (algo: train's recipe, then lm, rprop, adam; joint is train's default)
keys Down Down f r m Down Right Right Right Down Down Down BSpace BSpace BSpace BSpace 4 0
keys Down Down Down Down Down BSpace 2
settle
screen >"$TMP/form"
grep -qE '^    algo +< adam ' "$TMP/form" && grep -qE '^    epochs +40 +default [0-9]+' "$TMP/form" &&
	grep -qE '^    joint +< yes ' "$TMP/form" && grep -qE '^    committee +2 +default 7' "$TMP/form" &&
	pass "the form shows the changes beside train's defaults" || { fail "the form:"; sed 's/^/  | /' "$TMP/form"; }
keys Enter
wait_for '^ frm +done ' "the named run finishes"
av show frm --json
[ "$(jq -r '.config | "\(.algo) \(.epochs) \(.mode) \(.committee)"' "$TMP/out")" = "adam 40 joint 2" ] &&
	pass "the run has the form's algo, epochs, mode and committee" ||
	fail "config: $(jq -c .config "$TMP/out")"

# A run the form starts that fails (ridge alone with --epochs, a usage
# error): train's whole line, wrapped under the list, not the usage lines
# it prints after it nor the status line's cut.
keys n
wait_for 'New run' "the form for a run that fails"
# ridge (train's recipe, lm, rprop, adam, ridge), 50 epochs
keys Down Down Down Right Right Right Right Down Down Down BSpace BSpace BSpace 5 0
settle
screen >"$TMP/bad"
grep -qE '^    algo +< ridge ' "$TMP/bad" && grep -qE '^    epochs +50 ' "$TMP/bad" &&
	pass "the form is set for ridge with 50 epochs" || { fail "the form:"; sed 's/^/  | /' "$TMP/bad"; }
keys Enter
wait_for '^ ridge, solved at once \(--algo ridge\) *$' "the failed training's line ends under the list"
screen >"$TMP/failed"
grep -qE '^ train: --epochs is for networks trained in epochs, and every dimension is' "$TMP/failed" &&
	[ "$(grep -c 'lookahead MS' "$TMP/failed")" -eq 0 ] &&
	grep -qE '^ cli +done ' "$TMP/failed" &&
	pass "train's whole line is on the screen, wrapped, with the list above it" ||
	{ fail "the screen after the failure:"; sed 's/^/  | /' "$TMP/failed"; }

# A run started here and cancelled: the training child's message ("stopped
# by a signal") is the workbench's status line, not text written over
# the screen, whole (its end says the run has no usable weights) in the
# two last rows, and the key bar comes back with the next key.
keys n
wait_for 'New run' "the form for a long run"
# rprop (train's recipe, lm, rprop), 9999999 epochs, patience 9999999
keys Down Down Down Right Right Down Down Down BSpace BSpace BSpace 9 9 9 9 9 9 9 \
	End Up Up Up BSpace BSpace BSpace 9 9 9 9 9 9 9 Home
settle
screen >"$TMP/long"
grep -qE '^    algo +< rprop ' "$TMP/long" && grep -qE '^    epochs +9999999 ' "$TMP/long" &&
	pass "the form is set for a long rprop run" || { fail "the form:"; sed 's/^/  | /' "$TMP/long"; }
keys Enter
wait_for '^ run-[0-9]+ +running ' "the long run trains"
keys G
click_row '^ run-[0-9]+ +running '
keys c
wait_for 'cancel run run-[0-9]+\?' "c asks before cancelling it"
keys y
wait_for '^train: stopped by a signal; run run-[0-9]+ was stopped ' \
	"the child's message is the status line"
screen >"$TMP/cancelled"
# too long for one row at 80 columns, it takes the two last, whole
[ "$(grep -c 'stopped by a signal' "$TMP/cancelled")" -eq 1 ] &&
	tail -n 2 "$TMP/cancelled" | sed 's/ *$//' | tr '\n' ' ' |
	grep -Eq '^train: stopped by a signal; run run-[0-9]+ was stopped before network [0-9]+ of [0-9]+ trained; it has no usable weights $' &&
	grep -qE '^ run-[0-9]+ +stopped ' "$TMP/cancelled" &&
	pass "the message is on the last two lines alone, whole; the list is intact" ||
	{ fail "the screen after the cancel:"; sed 's/^/  | /' "$TMP/cancelled"; }
settle
wait_for '^Enter curves  n new run  c cancel' "the key bar is back after a key"
# Stopped inside its first network, the run has no usable weights: the
# Preview refuses its track, says why, as predict does, and shows the
# set's own track instead.
keys 4
wait_for '^run run-[0-9]+ was stopped before network [0-9]+ of [0-9]+ trained; it has no usable weights' \
	"Preview refuses the stopped run's track, saying why"
wait_for '^ own track on s/' "and shows the set's own track"

keys q
wait_exit "q quits"
finish
