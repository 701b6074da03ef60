#!/bin/sh
# Crashes: avanim ended at once (as by SIGKILL) inside and right after its
# transactions, and between rendered frames. The store always opens,
# passes integrity_check, keeps everything it had, and holds either the
# whole of what was being written or none of it; each side is asserted.
#
# Built with --enable-fault-injection, the crashes come at named points
# (AVANIM_FAULT, see src/fault.h), so both the committed and the rolled-
# back side are exercised on every run. Without it, the crashes are
# skipped (the test reports SKIP) and only the check of broken weights runs.
. "$top_srcdir/tests/lib.sh"
need_course
command -v sqlite3 >/dev/null || skip "the sqlite3 CLI is not installed"
command -v jq >/dev/null || skip "jq is not installed"

av init
av import mat "$MAT" --name keep
expect_rc 0 "import the sets to keep"
sqlite3 "$DB" "SELECT name, frames, (SELECT length(data) FROM blob WHERE id = audio_blob) FROM featureset ORDER BY name" >"$TMP/kept"
av train --train keep/train --valid keep/validate --name earlier --committee 1
expect_rc 0 "an earlier run to keep"
earlier() {
	sqlite3 "$DB" "SELECT name, status, epochs, b.data FROM run r LEFT JOIN blob b ON b.id = r.weights_blob WHERE name = 'earlier'"
	sqlite3 "$DB" "SELECT count(*) FROM run_epoch WHERE run_id = (SELECT id FROM run WHERE name = 'earlier')"
}
earlier >"$TMP/earlier"
av import face --image "$FACE_IMG" --mesh "$FACE_MESH" --name mouth
expect_rc 0 "a face to render"

# after_crash WHAT: the checks that must hold after every crash.
after_crash() {
	ic=$(sqlite3 "$DB" "PRAGMA integrity_check" 2>&1)
	[ "$ic" = ok ] || fail "$1: integrity_check says $ic"
	sqlite3 "$DB" "SELECT name, frames, (SELECT length(data) FROM blob WHERE id = audio_blob) FROM featureset WHERE name LIKE 'keep/%' ORDER BY name" >"$TMP/now"
	cmp -s "$TMP/kept" "$TMP/now" || fail "$1: the earlier sets changed"
	earlier >"$TMP/now"
	cmp -s "$TMP/earlier" "$TMP/now" || fail "$1: the earlier run changed"
	av check --quiet
	[ "$rc" -eq 0 ] || fail "$1: avanim check: $(cat "$TMP/out")"
}

victims() { sqlite3 "$DB" "SELECT count(*) FROM featureset WHERE name LIKE 'victim/%'"; }

# crash_at POINT COMMAND...: run avanim with AVANIM_FAULT=POINT; it must
# end at the point (exit 86), not finish.
crash_at() {
	_point=$1
	shift
	AVANIM_FAULT=$_point "$AVANIM" -d "$DB" "$@" >"$TMP/out" 2>"$TMP/err"
	rc=$?
	[ "$rc" -eq 86 ] || fail "AVANIM_FAULT=$_point $*: exit $rc, not the crash (86): $(head -c 300 "$TMP/err")"
}

# run_status NAME: the status a later command sees, or "none".
run_status() {
	av show "$1" --json
	if [ "$rc" -ne 0 ]; then echo none; else jq -r .status "$TMP/out"; fi
}

if [ "${AVANIM_FAULTS:-no}" = yes ]; then
	# --- import: one transaction, so all three sets or none ------------
	crash_at commit import mat "$MAT" --name victim
	after_crash "import crashed before COMMIT"
	[ "$(victims)" = 0 ] && pass "import crashed before COMMIT: rolled back, no set" ||
		fail "import crashed before COMMIT left $(victims) sets"
	crash_at committed import mat "$MAT" --name victim
	after_crash "import crashed after COMMIT"
	[ "$(victims)" = 3 ] && pass "import crashed after COMMIT: committed, all three sets" ||
		fail "import crashed after COMMIT left $(victims) sets"

	# --- training: the run is recorded in its own transaction first ----
	crash_at commit:1 train --train keep/train --valid keep/validate --name v1
	after_crash "train crashed before its run was committed"
	st=$(run_status v1)
	[ "$st" = none ] && pass "train crashed before COMMIT: rolled back, no run" ||
		fail "train crashed before COMMIT: the run is '$st'"
	crash_at committed:1 train --train keep/train --valid keep/validate --name v2
	after_crash "train crashed after its run was committed"
	st=$(run_status v2)
	[ "$st" = failed ] && pass "train crashed after COMMIT: committed, the run is failed" ||
		fail "train crashed after COMMIT: the run is '$st', not failed"
	crash_at committed:2 train --train keep/train --valid keep/validate --name v3
	after_crash "train crashed after its first progress was committed"
	st=$(run_status v3)
	[ "$st" = failed ] || [ "$st" = done ] &&
		pass "train crashed at its second commit: the run is $st" ||
		fail "train crashed at its second commit: the run is '$st'"

	# --- rendering: begin, frames, finish --------------------------------
	exports() { sqlite3 "$DB" "SELECT count(*) FROM export"; }
	n0=$(exports)
	crash_at commit:1 render earlier --on keep/test --face mouth -o "$TMP/r1"
	after_crash "render crashed before its export was committed"
	[ "$(exports)" = "$n0" ] && pass "render crashed before COMMIT: rolled back, no export" ||
		fail "render crashed before COMMIT: an export was recorded"
	crash_at render-frame:3 render earlier --on keep/test --face mouth -o "$TMP/r2"
	after_crash "render crashed after its third frame"
	av list exports --json
	st=$(jq -r --arg p "$TMP/r2" '.[] | select(.path | endswith("r2")) | .status' "$TMP/out")
	[ "$st" = incomplete ] && pass "render crashed between frames: its export is incomplete" ||
		fail "render crashed between frames: its export is '$st'"
	crash_at commit:2 render earlier --on keep/test --face mouth -o "$TMP/r3"
	after_crash "render crashed before its finish was committed"
	av list exports --json
	st=$(jq -r '.[] | select(.path | endswith("r3")) | .status' "$TMP/out")
	[ "$st" = incomplete ] && pass "render crashed before the finish's COMMIT: rolled back, incomplete" ||
		fail "render crashed before the finish's COMMIT: its export is '$st'"
	crash_at committed:2 render earlier --on keep/test --face mouth -o "$TMP/r4"
	after_crash "render crashed after its finish was committed"
	av list exports --json
	line=$(jq -r '.[] | select(.path | endswith("r4")) | "\(.status) \(.frames)"' "$TMP/out")
	n=$(ls "$TMP/r4" 2>/dev/null | grep -c '^frame_.*\.png$')
	[ "$line" = "done $n" ] && pass "render crashed after the finish's COMMIT: committed, done with its $n frames" ||
		fail "render crashed after the finish's COMMIT: '$line' with $n frame files"
else
	# Kills at random moments would test a different store each run:
	# without the named points the crashes are not run.
	skip_part "the crashes (built without --enable-fault-injection)"
fi

# A run's weights that no longer decode are a problem for check.
cp "$DB" "$TMP/bad.db"
sqlite3 "$TMP/bad.db" "UPDATE blob SET data = CAST('not weights' AS BLOB) WHERE id = (SELECT weights_blob FROM run WHERE name = 'earlier')"
"$AVANIM" -d "$TMP/bad.db" check --quiet >"$TMP/out" 2>&1
rc=$?
expect_rc 1 "check on a store with broken weights"
expect_out "problem: run earlier: " "check names the run"
finish
