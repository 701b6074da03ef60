#!/bin/sh
# The workbench's lists driven in tmux at 120x40, 80x24 and 60x20: a long
# list keeps its selection on the screen when the terminal shrinks, and
# shows a set another process replaced as it is now; in
# Runs a click selects the row under the pointer when a running run's
# progress line is above it; in Evaluate the second run is never the
# first.
. "$top_srcdir/tests/lib.sh"

av init
expect_rc 0 "a new store"
# 30 small sets from CSV files made here: 40 frames, 4 audio columns,
# a visual track.
awk 'BEGIN { for (i = 0; i < 40; i++) { printf "%d", i % 7
    for (j = 1; j < 4; j++) printf ",%d", (i * j) % 5; print "" } }' \
    >"$TMP/audio.csv"
awk 'BEGIN { for (i = 0; i < 40; i++) printf "%d,%d,%d\n", i % 3, i % 4,
    -(i % 2) }' >"$TMP/visual.csv"
i=1
while [ $i -le 30 ]; do
	av import csv --audio "$TMP/audio.csv" --visual "$TMP/visual.csv" \
	    --name "$(printf 'set%02d' $i)"
	[ "$rc" -eq 0 ] || fail "import set$i: $(cat "$TMP/err")"
	i=$((i + 1))
done

. "$top_srcdir/tests/tui-lib.sh"
tui_start "\"$AVANIM\" -d \"$DB\" tui"
wait_for '^ set01 +40 ' "Data lists the sets"
# At 80x24 the list of 30 sets fills the screen down to the line above
# its footer: no more than one blank line between them.
screen >"$TMP/data"
gap=$(awk '/^ 30 sets, then 0 faces/ { print blank; exit }
    /^ *$/ { blank++; next } { blank = 0 }' "$TMP/data")
[ "$gap" = 1 ] && pass "the Data list leaves one line above its footer" ||
	{ fail "the Data list leaves ${gap:-?} blank lines above its footer:"; sed 's/^/  | /' "$TMP/data"; }
# The columns line up under their headings (the visual column is as
# wide as "w,h1,h2").
h=$(screen | grep '^ SET ' | awk '{ print index($0, " LABELS ") }')
v=$(screen | grep '^ set01 ' | awk '{ print index($0, " no ") }')
[ -n "$h" ] && [ "$h" -gt 0 ] && [ "$h" = "$v" ] &&
	pass "the labels column lines up with its heading" ||
	{ fail "the labels column is at $v, its heading at $h:"; screen | sed -n 3,4p; }

# A set replaced by another process (the counts as they were) shows
# anew: no stale row.
head -n 20 "$TMP/audio.csv" >"$TMP/audio20.csv"
head -n 20 "$TMP/visual.csv" >"$TMP/visual20.csv"
av import csv --audio "$TMP/audio20.csv" --visual "$TMP/visual20.csv" \
    --name set10 --replace
expect_rc 0 "replace set10 with 20 frames"
wait_for '^ set10 +20 ' "the Data list shows the replaced set's frames"

# The last of 30 sets selected at 120x40 still shows at 80x24, and is
# the one Enter opens.
$T resize-window -x 120 -y 40
wait_for '^ set30 +40 ' "at 120x40 all 30 sets show"
keys G
$T resize-window -x 80 -y 24
wait_gone '^ set01 +40 ' "at 80x24 the list scrolls"
wait_for '^ set30 +40 ' "at 80x24 the selected last set still shows"
keys Enter
wait_for 'set30 +40 frames at 30 fps' "Enter opens the selected set"
keys q
# Too small, then 80x24 again: the selection is where it was.
$T resize-window -x 60 -y 20
wait_for 'needs at least 80x24' "at 60x20 the workbench asks for 80x24"
$T resize-window -x 80 -y 24
wait_for '^ set30 +40 ' "back at 80x24 the selected set shows"
# A click on the line under the list (its footer) selects nothing, though
# more sets follow those shown.
keys g
settle
click_row ' 30 sets, then 0 faces'
keys Enter
wait_for 'set01 +40 frames at 30 fps' "a click under the list keeps the selection"
keys q
# A selection in the middle of the list, then a shrink.
$T resize-window -x 120 -y 40
keys g
i=0
while [ $i -lt 25 ]; do keys j; i=$((i + 1)); done
$T resize-window -x 80 -y 24
wait_for '^ set26 +40 ' "set26 selected at 120x40 shows at 80x24"
keys Enter
wait_for 'set26 +40 frames at 30 fps' "and is the one selected"
keys q

need_course
if "$AVANIM" help train >/dev/null 2>&1; then
	# Runs: a (done), b (running, with its progress line), c (done).
	av import mat "$MAT" --name mp5
	expect_rc 0 "import the course-shaped sets"
	av train --train set01 --valid set02 --hidden 2 --epochs 5 --name a
	expect_rc 0 "train a"
	keys 2
	wait_for '^ a +done ' "Runs lists a"
	$T new-window -d -n trainer "$AVANIM -d $DB train --train mp5/train --valid mp5/train --hidden 20 --epochs 100000 --name b; sleep 600"
	wait_for '^ b +running ' "b is running"
	av train --train set03 --valid set04 --hidden 2 --epochs 5 --name c
	expect_rc 0 "train c"
	wait_for '^ c +done ' "Runs lists c"
	wait_for '^   training ' "b's progress shows under it"
	wait_for 'TIME s STARTED UTC *$' "the heading of the start column is whole at 80 columns"
	click_row '^ c +done '
	keys Enter
	wait_for 'trained on set03, validated on set04' "a click on c, under b's progress, selects c"
	keys q
	wait_for '^ RUN +STATUS' "back to the list"
	click_row '^   training '
	keys Enter
	wait_for 'trained on mp5/train, validated on mp5/train' "a click on the progress line selects its run"
	keys q
	wait_for '^ RUN +STATUS' "back to the list"

	# Evaluate: the second run steps over the first, to (none).
	keys 3
	wait_for 'run <' "Evaluate shows its choices"
	keys j j
	choices() {
		screen | sed -n 's/.*run <\([^>]*\)>.*beside <\([^>]*\)>.*/\1 \2/p'
	}
	pair=$(choices)
	i=0
	while [ $i -lt 4 ]; do
		keys l
		# Each l changes the second run: wait for the change.
		before=$pair
		n=0
		while [ "$pair" = "$before" ] && [ $n -lt "$TUI_WAIT" ]; do
			sleep 0.05
			pair=$(choices)
			n=$((n + 1))
		done
		set -- $pair
		if [ $# -eq 2 ] && [ "$1" != "$2" ]; then
			pass "beside is not the run ($pair)"
		else
			fail "beside is the run or missing: '$pair'"
		fi
		i=$((i + 1))
	done

	# b is cancelled from the workbench.
	keys 2
	wait_for '^ b +running ' "b still runs"
	click_row '^ b +running '
	keys c
	wait_for 'cancel run b\?' "c asks"
	keys y
	wait_for '^ b +stopped ' "b is cancelled"
	# A run that is not running is not asked about.
	keys c
	wait_for 'b is stopped, not running' "c on a stopped run says so"
	screen | grep -q 'cancel run b?' && fail "c asks about a stopped run"
	# The help opens over the form.
	keys n
	wait_for 'New run' "n opens the form"
	keys '?'
	wait_for 'Keys of the Runs screen' "? opens the help over the form"
	keys Escape
	wait_gone 'Keys of the Runs screen' "Esc closes the help"
	wait_for 'New run' "the form is still open"
	keys Escape
	wait_for '^ RUN +STATUS' "Esc closes the form"

	# Data: the frames the tracks show stay on the screen at 80 columns.
	keys 1 g j j Enter
	wait_for 'mp5/validate +480 frames at 30 fps' "the details of mp5/validate"
	wait_for 'tracks: frames 0-479' "the tracks show all the frames"
	keys Enter
	wait_for 'tracks: frames [0-9]+-[0-9]{1,2} *$' "Enter zooms on the first utterance, and says so"
	keys q

	# Preview: on mp5/train (80 utterances, about one a column at 80
	# columns) the labels are whole over the utterances' lines.
	keys g j p
	wait_for ' on mp5/train, face' "p previews mp5/train"
	wait_for '^ utts +#0─#' "the first utterance's label is whole"
else
	echo "note: no train command; Runs and Evaluate are not checked"
fi

keys q
wait_exit "q quits"
finish
