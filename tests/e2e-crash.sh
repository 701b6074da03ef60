#!/bin/sh
# Kill avanim with SIGKILL at random moments: the store always opens,
# passes integrity_check, keeps everything it had, and never holds half
# of what was being written.
. "$top_srcdir/tests/lib.sh"
need_ece417
command -v sqlite3 >/dev/null || skip "the sqlite3 CLI is not installed"

av init
av import mat "$MAT" --name keep
expect_rc 0 "import the sets to keep"
sqlite3 "$DB" "SELECT name, frames, (SELECT length(data) FROM blob WHERE id = audio_blob) FROM featureset ORDER BY name" >"$TMP/kept"

# delays N: N random delays in seconds, 0 to 0.07 (an import takes about 0.05), different each run.
delays() {
	awk -v n="$1" -v seed="$$" 'BEGIN { srand(seed); for (i = 0; i < n; i++) printf "%.3f\n", rand() * 0.07 }'
}

# after_kill WHAT: the checks that must hold after every kill.
after_kill() {
	ic=$(sqlite3 "$DB" "PRAGMA integrity_check" 2>&1)
	[ "$ic" = ok ] || fail "$1: integrity_check says $ic"
	sqlite3 "$DB" "SELECT name, frames, (SELECT length(data) FROM blob WHERE id = audio_blob) FROM featureset WHERE name LIKE 'keep/%' ORDER BY name" >"$TMP/now"
	cmp -s "$TMP/kept" "$TMP/now" || fail "$1: the earlier sets changed"
	av check --quiet
	[ "$rc" -eq 0 ] || fail "$1: avanim check: $(cat "$TMP/out")"
}

kills=0 whole=0 none=0
for d in $(delays 10); do
	"$AVANIM" -d "$DB" import mat "$MAT" --name victim --replace >/dev/null 2>&1 &
	pid=$!
	sleep "$d"
	kill -9 $pid 2>/dev/null && kills=$((kills + 1))
	wait $pid 2>/dev/null
	after_kill "import killed after $d s"
	n=$(sqlite3 "$DB" "SELECT count(*) FROM featureset WHERE name LIKE 'victim/%'")
	case "$n" in
	0) none=$((none + 1)) ;;
	3) whole=$((whole + 1)) ;;
	*) fail "import killed after $d s left $n of its 3 sets" ;;
	esac
	sqlite3 "$DB" "DELETE FROM featureset WHERE name LIKE 'victim/%'"
done
pass "$kills imports killed: every time all three sets or none ($whole whole, $none none)"

# --- training killed -------------------------------------------------
av train --train keep/train --valid keep/validate --name earlier
expect_rc 0 "an earlier run to keep"
sqlite3 "$DB" "SELECT name, status, epochs, weights FROM run WHERE name = 'earlier'" >"$TMP/earlier"
sqlite3 "$DB" "SELECT count(*) FROM run_epoch WHERE run_id = (SELECT id FROM run WHERE name = 'earlier')" >>"$TMP/earlier"
# Levenberg-Marquardt takes a second or two here: the kills land inside.
k=0 failed=0 finished=0
for d in $(awk -v seed="$$" 'BEGIN { srand(seed + 1); for (i = 0; i < 10; i++) printf "%.2f\n", 0.05 + rand() * 1.5 }'); do
	k=$((k + 1))
	"$AVANIM" -d "$DB" train --train keep/train --valid keep/validate \
	    --algo lm --name "victim$k" >/dev/null 2>&1 &
	pid=$!
	sleep "$d"
	kill -9 $pid 2>/dev/null
	wait $pid 2>/dev/null
	after_kill "train killed after $d s"
	sqlite3 "$DB" "SELECT name, status, epochs, weights FROM run WHERE name = 'earlier'" >"$TMP/now"
	sqlite3 "$DB" "SELECT count(*) FROM run_epoch WHERE run_id = (SELECT id FROM run WHERE name = 'earlier')" >>"$TMP/now"
	cmp -s "$TMP/earlier" "$TMP/now" || fail "train killed after $d s: the earlier run changed"
	av show "victim$k" --json
	if [ "$rc" -ne 0 ]; then
		continue	# killed before the run was recorded: nothing to see
	fi
	st=$(jq -r .status "$TMP/out")
	case "$st" in
	failed) failed=$((failed + 1)) ;;
	done) finished=$((finished + 1)) ;;
	*) fail "train killed after $d s: the run is '$st', not failed" ;;
	esac
done
pass "10 training runs killed: each one recorded is failed ($failed) or had finished ($finished)"

# A run's weights that no longer decode are a problem for check.
cp "$DB" "$TMP/bad.db"
sqlite3 "$TMP/bad.db" "UPDATE run SET weights = 'not weights' WHERE name = 'earlier'"
"$AVANIM" -d "$TMP/bad.db" check --quiet >"$TMP/out" 2>&1
rc=$?
expect_rc 1 "check on a store with broken weights"
expect_out "problem: run earlier: " "check names the run"

# --- rendering killed ------------------------------------------------
av import face --image "$ECE417_DIR/mouth.png" --mesh "$ECE417_DIR/mesh.txt" --name mouth
expect_rc 0 "a face to render"
k=0
for d in $(awk -v seed="$$" 'BEGIN { srand(seed + 2); for (i = 0; i < 6; i++) printf "%.3f\n", rand() * 0.2 }'); do
	k=$((k + 1))
	"$AVANIM" -d "$DB" render earlier --on keep/test --face mouth \
	    -o "$TMP/r$k" >/dev/null 2>&1 &
	pid=$!
	sleep "$d"
	kill -9 $pid 2>/dev/null
	wait $pid 2>/dev/null
	after_kill "render killed after $d s"
done
av list exports --json
expect_rc 0 "list exports after the kills"
jq -r '.[] | "\(.status) \(.path) \(.frames)"' "$TMP/out" >"$TMP/exports"
if grep -q '^running' "$TMP/exports"; then
	fail "an export of a killed render is still 'running'"
else
	pass "no killed render is left running: $(cut -d' ' -f1 "$TMP/exports" | sort | uniq -c | tr -s ' ' | tr '\n' ',')"
fi
while read -r status path frames; do
	[ "$status" = done ] || continue
	n=$(ls "$path" 2>/dev/null | grep -c '^frame_.*\.png$')
	[ "$n" -eq "$frames" ] || fail "export $path is done with $frames frames but $n files"
done <"$TMP/exports"
finish
