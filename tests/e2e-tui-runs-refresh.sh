#!/bin/sh
# The Runs screen follows the store while other processes change it,
# rereading the runs changed since it last looked: a run trained
# elsewhere appears, one whose row changes shows the change, a deleted
# one goes (its details, open, say so), and a delete with a new run in
# its place (as many runs as before) shows both.
. "$top_srcdir/tests/lib.sh"
need_course
command -v sqlite3 >/dev/null 2>&1 || skip "the sqlite3 program is missing"

av init
av import mat "$MAT" --name mp5
expect_rc 0 "import the course-shaped sets"
for k in rone rtwo; do
	av train --train mp5/train --valid mp5/validate --algo ridge --name $k
	expect_rc 0 "train $k"
done

. "$top_srcdir/tests/tui-lib.sh"
tui_start "\"$AVANIM\" -d \"$DB\" tui"
wait_for 'mp5/train' "the workbench is up"
keys 2
wait_for '^ rtwo +done ' "Runs lists the runs"

av train --train mp5/train --valid mp5/validate --algo ridge --name rthree
expect_rc 0 "train rthree in another process"
wait_for '^ rthree +done ' "a run trained elsewhere appears"

# (a ridge run has no epochs: its time changes)
sqlite3 "$DB" "UPDATE run SET elapsed_s = 4242 WHERE name = 'rone'"
wait_for '^ rone +done .* 4242\.0 ' "a changed row shows its change"
screen | grep -Eq '^ rtwo +done ' && screen | grep -Eq '^ rthree +done ' &&
	pass "the other rows stay" || fail "rows went: $(screen)"

# A run deleted while its details show: back to the list, saying so by
# its name; the q meant as back does not quit then.
keys g Enter
wait_for '^ rone  done' "Enter shows rone's details"
av delete rone
expect_rc 0 "delete rone in another process"
wait_for '^run rone was deleted: back to the list' "the details say the run was deleted"
wait_gone '^ rone ' "a deleted run goes"
# The q the user meant as "back" from the details, typed after they
# closed on their own, leaves the workbench open on the list; the next
# q quits as ever (below).
keys q
wait_for "^this is the list: run rone's details closed; q again quits" \
	"a q after the details closed on their own does not quit"
[ ! -s "$TMP/exit" ] && screen | grep -Eq '^ rtwo +done ' &&
	pass "the workbench is still open on the list" ||
	fail "the workbench quit on the q meant as back"

av delete rthree
av train --train mp5/train --valid mp5/validate --algo ridge --name rfour
expect_rc 0 "a delete and a new run"
wait_for '^ rfour +done ' "the new run appears"
wait_gone '^ rthree ' "the run deleted with it goes"
[ "$(screen | grep -Ec '^ r(two|four) +done ')" = 2 ] &&
	pass "the screen lists the two runs the store holds" ||
	fail "the screen: $(screen)"
keys q
wait_exit "the workbench quits"
finish
