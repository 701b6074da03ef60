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
sqlite3 "$DB" "SELECT name, frames, length(audio) FROM featureset ORDER BY name" >"$TMP/kept"

# delays N: N random delays in seconds, 0 to 0.07 (an import takes about 0.05), different each run.
delays() {
	awk -v n="$1" -v seed="$$" 'BEGIN { srand(seed); for (i = 0; i < n; i++) printf "%.3f\n", rand() * 0.07 }'
}

# after_kill WHAT: the checks that must hold after every kill.
after_kill() {
	ic=$(sqlite3 "$DB" "PRAGMA integrity_check" 2>&1)
	[ "$ic" = ok ] || fail "$1: integrity_check says $ic"
	sqlite3 "$DB" "SELECT name, frames, length(audio) FROM featureset WHERE name LIKE 'keep/%' ORDER BY name" >"$TMP/now"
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
finish
