#!/bin/sh
# The workbench driven in tmux at 80x24 on a store holding course-shaped sets
# and a face: every screen by key, help, resizes, a run started from the
# form, a run from another process showing up live, and a clean quit.
. "$top_srcdir/tests/lib.sh"
need_course

av init
av import mat "$MAT" --name mp5
expect_rc 0 "import the course-shaped sets"
av import face --image "$FACE_IMG" --mesh "$FACE_MESH" --name mouth
expect_rc 0 "import the mouth face"

. "$top_srcdir/tests/tui-lib.sh"
tui_start "\"$AVANIM\" -d \"$DB\" tui"

# Data: the sets with their frame counts, and the face.
wait_for 'mp5/train +3904 ' "Data lists mp5/train with 3904 frames"
wait_for 'mp5/validate +480 ' "Data lists mp5/validate with 480 frames"
wait_for 'mp5/test +456 ' "Data lists mp5/test with 456 frames"
wait_for 'mouth +130x79' "Data lists the face"
wait_for '3 sets +1 face ' "the header counts the sets and faces"
wait_for '1 Data.*2 Runs.*3 Evaluate.*4 Preview.*5 Export' "the tab bar names the screens"
# Details of mp5/validate: the tracks and its ten utterances.
keys j j Enter
wait_for 'mp5/validate +480 frames at 30 fps' "Enter opens the set's details"
wait_for '^ +9 +[0-9]+ +[0-9]+ ' "the details list the last utterance"
wait_for '^ w ' "the details plot the w track"
keys q
wait_for 'SET +FRAMES' "q goes back to the list"
# The face with its mesh, in the Face view.
keys G Enter
wait_for 'mouth +130x79 gray +scale 1 +rig ece417' "Enter opens the face in the Face view"
[ "$(screen | grep -c '▀')" -ge 10 ] && pass "the face is drawn in half blocks" ||
	fail "the face is not drawn"
keys Escape
wait_for 'SET +FRAMES' "Esc goes back to the list"
# The filter.
keys / v a l
wait_for 'filter: val' "/ starts a filter"
keys Enter
wait_gone 'mp5/train' "the filter hides the sets that do not match"
wait_for 'mp5/validate' "the filter keeps the set that matches"
keys Escape
wait_for 'mp5/train' "Esc clears the filter"

# The mouse: a click on the Evaluate tab, then on the face's row.
click 20 1
wait_for ' 3 Evaluate .*' "a click on a tab switches screens"
screen | grep -q 'SET +FRAMES' && fail "the click left Data on the screen"
keys 1
wait_for 'SET +FRAMES' "back on Data"
click_row '^ mouth '
keys Enter
wait_for 'mouth +130x79 gray +scale 1' "a click on a row selects it"
keys q

# Help opens and closes.
keys '?'
wait_for 'Keys of the Data screen' "? opens the help"
wait_for 'filter the list by name' "the help lists the screen's keys"
keys PPage
wait_for 'filter the list by name' "PgUp at the top keeps the help"
keys NPage NPage
wait_for 'reread the store' "the help scrolls to the global keys"
keys x
wait_gone 'Keys of the Data screen' "any key closes the help"
keys F1
wait_for 'Keys of the Data screen' "F1 opens the help"
keys Escape
wait_gone 'Keys of the Data screen' "Esc closes the help"

# Every screen by key.
keys 2
wait_for '^ RUN +STATUS|No runs yet' "2 shows Runs"
keys 3
wait_for 'Evaluate' "3 shows Evaluate"
keys 4
wait_for 'Preview' "4 shows Preview"
keys 5
wait_for 'Export' "5 shows Export"
keys Tab
wait_for 'vertex 1 of 33' "Tab goes on to the Face view"
keys Tab
wait_for '^Run .*input alsa' "Tab goes on to Live"
keys Tab
wait_for 'SET +FRAMES' "Tab wraps to Data"
keys BTab
wait_for '^Run .*input alsa' "Shift-Tab goes back to Live"
keys BTab
wait_for 'vertex 1 of 33' "Shift-Tab goes back to the Face view"
keys 1
wait_for 'SET +FRAMES' "1 shows Data"

# Resizes: the layout follows.
$T resize-window -x 120 -y 40
wait_for 'made_course_av_data.mat' "at 120x40 the source column is whole"
n=0
while [ $n -lt "$TUI_WAIT" ] && [ "$(screen | wc -l)" -ne 40 ]; do sleep 0.05; n=$((n + 1)); done
[ "$(screen | sed -n 40p | grep -c 'q quit')" -eq 1 ] &&
	pass "at 120x40 the status line is on line 40" ||
	fail "at 120x40 the status line is not on line 40"
$T resize-window -x 60 -y 20
wait_for 'needs at least 80x24' "at 60x20 the workbench says it needs 80x24"
wait_gone 'SET +FRAMES' "at 60x20 the list is not drawn"
$T resize-window -x 80 -y 24
wait_for 'SET +FRAMES' "back at 80x24 the list is drawn again"

# --- screens that need training and evaluation ---
if "$AVANIM" help train >/dev/null 2>&1; then
	# Evaluate: one finished run, on a set labelled with the digits.
	"$AVANIM" -d "$DB" segment mp5/validate --labels 1234567890 >"$TMP/out" 2>&1 ||
		fail "segment --labels: $(cat "$TMP/out")"
	"$AVANIM" -d "$DB" train --train mp5/train --valid mp5/validate \
	    --hidden 5 --epochs 30 --seed 1 --name fin >"$TMP/out" 2>&1 ||
		fail "train fin: $(tail -1 "$TMP/out")"
	keys 2
	wait_for '^ fin +done ' "Runs shows the finished run with its status"
	keys Enter
	wait_for 'stopped: ' "Enter shows the run's stop reason"
	if screen | grep -q -e '⠉' -e '⠒' -e '⠤' -e '⣀' -e '⠑' -e '⡀'; then pass "the curves are drawn in braille"
	else fail "no braille chart:"; screen | sed 's/^/  | /'; fi
	keys L
	wait_for 'log axis' "L switches the chart to a log axis"
	wait_for 'log axis; train  valid' "the legend follows the heading"
	keys q
	wait_for '^ RUN +STATUS' "q goes back to the list of runs"
	keys 3
	wait_for 'RMSE w' "Evaluate shows the per-digit table"
	n=0
	while [ $n -lt "$TUI_WAIT" ] && [ "$(screen | grep -cE '^ [0-9] +[0-9]+ +[0-9]+\.[0-9]+')" -ne 10 ]; do
		sleep 0.05; n=$((n + 1))
	done
	[ "$(screen | grep -cE '^ [0-9] +[0-9]+ +[0-9]+\.[0-9]+')" -eq 10 ] &&
		pass "Evaluate has ten digit rows" ||
		{ fail "Evaluate does not have ten digit rows:"; screen | sed 's/^/  | /'; }
	wait_for '^ neutral ' "Evaluate shows the neutral reference"
	# The only trained run is not beside itself.
	keys j j l
	settle
	wait_for 'beside <\(none\)>' "with one run, the second run stays (none)"
	keys h
	settle
	wait_for 'beside <\(none\)>' "and (none) backwards too"
	keys k k
	keys 4
	wait_for 'fin on mp5/' "Preview takes the selected run's prediction"
	[ "$(screen | grep -c '▀▀▀▀▀▀▀▀▀▀')" -ge 5 ] && pass "Preview draws a frame" ||
		fail "Preview draws no frame"
	# The face moves: frame 25 (in the first utterance) is not frame 0.
	$T capture-pane -p -e | sed -n 5,17p >"$TMP/frame0"
	i=0
	while [ $i -lt 25 ]; do keys l; i=$((i + 1)); done
	wait_for 'frame 25 of 480' "l steps to frame 25"
	$T capture-pane -p -e | sed -n 5,17p >"$TMP/frame25"
	cmp -s "$TMP/frame0" "$TMP/frame25" && fail "frame 25 looks like frame 0" ||
		pass "the face is animated (frame 25 differs from frame 0)"
	keys Home
	wait_for 'frame 0 of 480' "Home goes back to frame 0"
	keys ' '
	wait_for 'playing' "Space plays"
	wait_gone 'frame 0 of 480' "playing advances the frames"
	keys ' '
	wait_for 'paused' "Space pauses"

	# Export: the previewed track rendered to PNG frames.
	keys x
	wait_for 'track +fin on mp5/validate' "x opens Export with the previewed track"
	keys Enter
	wait_for 'done: 480 frames in .*export-fin-mp5-validate' "the render finishes and says where it went"
	[ -f "$TMP/export-fin-mp5-validate/frame_0479.png" ] && pass "the frames are there" ||
		fail "no frame_0479.png in the export folder"
	wait_for '^ export-1 +done +png +480 ' "the export is listed"
	# The set's own track, as a Y4M video.
	keys 4 t
	wait_for 'own track on mp5/validate' "t switches Preview to the set's own track"
	keys x l
	wait_for 'track +the own track of mp5/validate' "Export takes the own track"
	keys Enter
	wait_for 'done: 480 frames in .*export-mp5-validate/video.y4m' "the Y4M render finishes"
	[ -s "$TMP/export-mp5-validate/video.y4m" ] &&
		pass "the video is there" || fail "no video.y4m"
	[ -e "$TMP/export-mp5-validate/track.csv" ] &&
		fail "the set's own track was written into the folder as track.csv" ||
		pass "the set's own track is rendered from the set, no track.csv beside"
	# A click selects an export (drawn black on cyan, the newest first).
	wait_for '^ export-1 +done ' "both exports are listed"
	click_row '^ export-1 '
	settle
	$T capture-pane -p -e | grep ' export-1 ' | grep -q '\[46m' &&
		pass "a click on an export selects it" ||
		fail "a click on export-1 does not select it"

	# A run started from the form reaches done with no key pressed.
	keys 2 n
	wait_for 'New run' "n opens the form"
	keys Down Down Down Down Down Down BSpace BSpace BSpace BSpace 3 0 Enter
	wait_for '^ run-[0-9]+ +(running|done) ' "the form's run shows up in Runs"
	wait_for '^ run-[0-9]+ +done ' "the form's run reaches done while the screen updates itself"

	# A run from another window shows up and advances by itself; then
	# it is cancelled from the workbench.
	$T new-window -d -n trainer "$AVANIM -d $DB train --train mp5/train --valid mp5/train --algo rprop --context 0 --deltas none --center-inputs none --hidden 20 --epochs 100000 --name ext; sleep 600"
	wait_for '^ ext +running ' "a run from another process appears in Runs"
	e1=$(screen | sed -n 's/^ ext .* \([0-9][0-9]*\)\/[0-9][0-9]* .*/\1/p')
	n=0
	while [ $n -lt "$TUI_WAIT" ]; do
		e2=$(screen | sed -n 's/^ ext .* \([0-9][0-9]*\)\/[0-9][0-9]* .*/\1/p')
		[ -n "$e2" ] && [ "$e2" != "$e1" ] && break
		sleep 0.05; n=$((n + 1))
	done
	[ -n "$e2" ] && [ "$e2" != "$e1" ] && pass "its epoch count advances without a key ($e1, then $e2)" ||
		fail "its epoch count does not advance ($e1, $e2)"
	# Keys are answered while it trains: each switch waits (with the
	# deadline) for its screen. How fast is for bench-tui, not a test,
	# which must pass on a slow, busy machine; the time is printed only.
	best=999999 answered=0
	for i in 1 2 3; do
		t0=$(date +%s%3N)
		keys 3
		wait_for 'RMSE w' "Evaluate while a run trains" >/dev/null &&
			answered=$((answered + 1))
		t1=$(date +%s%3N)
		[ $((t1 - t0)) -lt $best ] && best=$((t1 - t0))
		keys 2
		wait_for '^ RUN +STATUS' "Runs again" >/dev/null
	done
	[ "$answered" -eq 3 ] && pass "keys are answered while a run trains (the fastest in ${best} ms)" ||
		fail "$((3 - answered)) of 3 screen switches were not answered while a run trains"
	keys G
	wait_for '^ ext ' "ext is in the list"
	click_row '^ ext '
	keys c
	wait_for 'cancel run ext\?' "c asks before cancelling"
	keys y
	wait_for '^ ext +stopped ' "y cancels the run"
	[ "$(sqlite3 "$DB" "SELECT stop_reason FROM run WHERE name = 'ext'" 2>/dev/null)" = signal ] &&
		pass "the store says the run was stopped by a signal" ||
		fail "the run's stop reason is not signal"
	keys 1
else
	echo "note: no train command in this build; Runs, Evaluate and a run's Preview are not checked"
fi

# Without colours (NO_COLOR) the face is drawn in shading characters and
# nothing on the screen has a colour.
$T new-window -d -n mono "env TERM=tmux-256color NO_COLOR=1 $AVANIM -d $DB tui"
mono() { $T capture-pane -p -t mono "$@"; }
n=0
until mono | grep -q 'SET *FRAMES' || [ $n -gt "$TUI_WAIT" ]; do sleep 0.05; n=$((n + 1)); done
$T send-keys -t mono 4
n=0
until mono | grep -q 'frame 0 of' || [ $n -gt "$TUI_WAIT" ]; do sleep 0.05; n=$((n + 1)); done
if [ "$(mono | grep -c '[.:=+*#%@-]\{20\}')" -ge 5 ] && ! mono | grep -q '▀'; then
	pass "NO_COLOR: the face is drawn in shading characters"
else
	fail "NO_COLOR: no shaded face:"
	mono | sed 's/^/  | /'
fi
if mono -e | grep -q '\[[0-9;]*3[0-9]*;5;\|\[3[0-7]m\|\[4[0-7]m'; then
	fail "NO_COLOR: the screen has colours"
else
	pass "NO_COLOR: no colours on the screen"
fi
$T send-keys -t mono q

# The gray ramp of 256 colours by default, 24-bit gray when COLORTERM
# says so on a direct-colour terminal (a terminfo entry made here).
$T send-keys 4
wait_for 'frame 0 of|no track' "Preview for the colour checks"
$T capture-pane -p -e | grep -q '38;5;2[3-5][0-9]m.*▀' &&
	pass "images use the 256-colour gray ramp" || fail "no gray ramp in the image"
$T send-keys 1
if command -v tic >/dev/null 2>&1; then
	cat >"$TMP/direct.src" <<'TI'
avanim-direct|tmux-256color with direct colour,
	colors#0x1000000, pairs#0x10000, RGB,
	setab=\E[%?%p1%{8}%<%t4%p1%d%e48;2;%p1%{65536}%/%d;%p1%{256}%/%{255}%&%d;%p1%{255}%&%d%;m,
	setaf=\E[%?%p1%{8}%<%t3%p1%d%e38;2;%p1%{65536}%/%d;%p1%{256}%/%{255}%&%d;%p1%{255}%&%d%;m,
	use=tmux-256color,
TI
	tic -x -o "$TMP/terminfo" "$TMP/direct.src" 2>/dev/null
	$T new-window -d -n direct "env TERMINFO=$TMP/terminfo TERM=avanim-direct COLORTERM=truecolor $AVANIM -d $DB tui"
	n=0
	until $T capture-pane -p -t direct | grep -q 'SET *FRAMES' || [ $n -gt "$TUI_WAIT" ]; do sleep 0.05; n=$((n + 1)); done
	$T send-keys -t direct 4
	n=0
	until $T capture-pane -p -t direct | grep -q 'frame 0 of' || [ $n -gt "$TUI_WAIT" ]; do sleep 0.05; n=$((n + 1)); done
	$T capture-pane -p -e -t direct | grep -q '38;2;[0-9]*;[0-9]*;[0-9]*m.*▀' &&
		pass "COLORTERM=truecolor: images in 24-bit gray" ||
		fail "COLORTERM=truecolor: no 24-bit colour in the image"
	$T send-keys -t direct q
fi

# Quit: status 0 and the terminal as it was.
keys q
wait_exit "q quits"
cmp -s "$TMP/stty.before" "$TMP/stty.after" && pass "the terminal modes are restored" ||
	fail "the terminal modes differ after quitting"
[ "$($T display-message -p '#{alternate_on}')" = 0 ] &&
	pass "the alternate screen is left" || fail "the alternate screen is still on"
finish
