#!/bin/sh
# The workbench under valgrind: a scripted session over every screen
# leaves no invalid access and no leak (definite or indirect) of avanim's
# own; ncurses keeps what it keeps. The Live screen plays a short take on
# the phones PocketSphinx recognises, when espeak-ng can say one.
. "$top_srcdir/tests/lib.sh"
need_course
command -v valgrind >/dev/null || skip "valgrind is not installed"
[ "${AVANIM_SANITIZED:-no}" = no ] || skip "this build uses the sanitizers, which valgrind cannot run with"
. "$top_srcdir/tests/tui-lib.sh"
TUI_WAIT=1200

av init
av import mat "$MAT" --name mp5
av import face --image "$FACE_IMG" --mesh "$FACE_MESH" --name mouth
if "$AVANIM" help train >/dev/null 2>&1; then
	av train --train mp5/train --valid mp5/validate --hidden 4 --epochs 10 --name fin
	expect_rc 0 "a short run to look at"
fi

tui_start valgrind -q --leak-check=full --show-leak-kinds=definite,indirect \
    --errors-for-leak-kinds=definite,indirect --child-silent-after-fork=yes \
    --suppressions="$top_srcdir/tests/valgrind.supp" --log-file="$TMP/vg.log" \
    "\"$AVANIM\"" -d "\"$DB\"" tui
wait_for 'SET +FRAMES' "the workbench starts under valgrind"
keys j Enter
wait_for 'frames at 30 fps' "a set's details"
keys q G Enter
wait_for 'vertex 1 of 33' "the face in the Face view"
keys n l v O O O O O O O O
wait_for 'preview: w 0 +h1 0 +h2 8' "the Face view previews the rig"
keys q 2
wait_for '^ RUN +STATUS|No runs yet' "Runs"
keys Enter
keys L q n
wait_for 'New run|No runs yet' "the form"
keys Escape 3
wait_for 'run <|No trained run' "Evaluate"
keys l 4
wait_for 'frame 0 of|no track' "Preview"
keys l l m ' '
keys ' ' 5
wait_for 'Render' "Export"
keys '?'
wait_for 'Keys of the Export screen' "help"
keys x
if command -v espeak-ng >/dev/null 2>&1 && espeak-ng -w "$TMP/take.wav" "one two three"; then
	keys 7
	wait_for '^Run ' "Live"
	keys i Escape i
	keys -l "$TMP/take.wav"
	keys Enter
	wait_for "input $TMP/take.wav" "the Live screen's input is the file"
	keys p
	wait_for '^Phones \(PocketSphinx\) +input ' "p switches Live to the phones"
	keys s
	wait_for 'the sound ended after [0-9]+ frames' "a take on the phones plays to its end"
	keys p
fi
keys 1 / v Enter Escape
$T resize-window -x 120 -y 40
wait_for 'made_course_av_data.mat' "a resize"
keys q
wait_exit "q quits"
if [ -s "$TMP/vg.log" ]; then
	fail "valgrind found errors: $(head -40 "$TMP/vg.log")"
else
	pass "valgrind found no error and no leak"
fi
finish
