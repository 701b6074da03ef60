#!/bin/sh
# Two trainings and the workbench on one store at once: both runs finish,
# the workbench shows them without a key press, and a reader polling a
# run while it trains never sees it half written.
. "$top_srcdir/tests/lib.sh"
need_course
command -v jq >/dev/null || skip "jq is not installed"
. "$top_srcdir/tests/tui-lib.sh"
TUI_WAIT=1200	# 60 s: two trainings share two cores with the workbench

av init
av import mat "$MAT" --name mp5
expect_rc 0 "import the data"

tui_start "\"$AVANIM\" -d \"$DB\" tui"
wait_for '1 Data.*2 Runs' "the workbench is up"
keys 2
wait_for '^ RUN +STATUS|No runs yet' "the Runs screen"

"$AVANIM" -d "$DB" train --train mp5/train --valid mp5/validate \
    --committee 8 --name left >"$TMP/left.out" 2>&1 &
left=$!
"$AVANIM" -d "$DB" train --train mp5/train --valid mp5/validate \
    --committee 8 --seed 2 --name right >"$TMP/right.out" 2>&1 &
right=$!

# A run read while it trains is whole: its epoch count is the sum of its
# curves', and a finished run has its weights.
reads=0 torn=0
while kill -0 $left 2>/dev/null || kill -0 $right 2>/dev/null; do
	for r in left right; do
		"$AVANIM" -d "$DB" show "$r" --json >"$TMP/r.json" 2>/dev/null || continue
		reads=$((reads + 1))
		jq -e '(.epochs == ([.curves[].epochs] | add // 0)) and
		    (.status != "done" or (.has_weights and .finished != ""))' \
		    "$TMP/r.json" >/dev/null || {
			torn=$((torn + 1))
			cp "$TMP/r.json" "$TMP/torn.json"
		}
	done
done
wait $left || fail "the first training failed: $(tail -3 "$TMP/left.out")"
wait $right || fail "the second training failed: $(tail -3 "$TMP/right.out")"
[ $torn -eq 0 ] && pass "$reads reads of running runs, none half written" ||
	fail "$torn of $reads reads saw a half-written run: $(jq -c 'del(.config)' "$TMP/torn.json" | head -c 600)"

for r in left right; do
	av show "$r" --json
	[ "$(jq -r .status "$TMP/out")" = done ] && pass "run $r is done" ||
		fail "run $r is $(jq -r .status "$TMP/out")"
done
wait_for '^ left +done ' "the workbench shows the first run done, untouched"
wait_for '^ right +done ' "the workbench shows the second run done, untouched"
av check --quiet
expect_rc 0 "the store checks out afterwards"
keys q
wait_exit "q quits the workbench"
finish
