#!/bin/sh
# The workbench under valgrind: a scripted session over every screen
# leaves no invalid access and no leak (definite or indirect) of avanim's
# own; ncurses keeps what it keeps.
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
wait_for 'vertices, 42 triangles' "the face"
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
keys x 1 / v Enter Escape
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
