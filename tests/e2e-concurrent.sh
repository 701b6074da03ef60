#!/bin/sh
# Two processes on one store: a writer that finds the store locked waits
# for the lock and then succeeds; readers during an import see all of it or
# none of it.
. "$top_srcdir/tests/lib.sh"
. "$top_srcdir/tests/old-store.sh"
command -v sqlite3 >/dev/null || skip "the sqlite3 CLI is not installed"
MKDATA="${MKDATA:-$(dirname "$AVANIM")/tests/mkdata}"

av init
printf '1,2\n3,4\n' >"$TMP/a.csv"

# Hold the write lock from another process for a while. "released" is
# made just before the COMMIT is sent: an import that waited finishes
# after it, one that did not wait finishes long before.
rm -f "$TMP/released"
{
	echo "BEGIN IMMEDIATE;"
	echo "SELECT 'locked';"
	sleep 3
	touch "$TMP/released"
	echo "COMMIT;"
} | sqlite3 "$DB" >"$TMP/locker.out" 2>&1 &
locker=$!
# Wait (bounded) until the lock is really held.
n=0
while ! grep -q locked "$TMP/locker.out" 2>/dev/null && [ $n -lt 100 ]; do
	sleep 0.1
	n=$((n + 1))
done
grep -q locked "$TMP/locker.out" || fail "the lock was never taken"

av import csv --audio "$TMP/a.csv" --name waited
expect_rc 0 "import while another process holds the lock"
[ -f "$TMP/released" ] && pass "the import finished only after the lock was released" ||
	fail "the import did not wait for the lock"
wait $locker
av show waited --json
expect_rc 0 "the waiting import is in the store"

# A store five schema versions old (the weights back in the runs' rows
# (old-store.sh), the energies' SHA-256 column and the runs' pid_start
# undone, and the evaluations' and runs' tables, which later ones
# rebuild as they are), opened
# by 8 processes at once, 5
# times: one of them brings it up to date, the others wait for it and
# find it done (they read its version again under the write lock).
"$AVANIM" -d "$TMP/base.db" init >/dev/null
v=$(sqlite3 "$TMP/base.db" "PRAGMA user_version")
failed=0
for round in 1 2 3 4 5; do
	cp "$TMP/base.db" "$TMP/old.db"
	store_to_v9 "$TMP/old.db"
	sqlite3 "$TMP/old.db" "ALTER TABLE featureset DROP COLUMN energy_sha256;
	    ALTER TABLE run DROP COLUMN pid_start;
	    PRAGMA user_version = $((v - 5))"
	pids=""
	for i in 1 2 3 4 5 6 7 8; do
		"$AVANIM" -d "$TMP/old.db" list sets >/dev/null 2>"$TMP/old.err$i" &
		pids="$pids $!"
	done
	for p in $pids; do
		wait "$p" || failed=$((failed + 1))
	done
	[ "$(sqlite3 "$TMP/old.db" "PRAGMA user_version")" = "$v" ] ||
		failed=$((failed + 1))
done
[ "$failed" -eq 0 ] &&
	pass "40 processes opening a store five versions old: all succeed, it is migrated" ||
	fail "$failed of 40 opens of an old store failed: $(cat "$TMP"/old.err* | sort -u | head -2)"

# Readers during an import see 0 or 3 sets of it, never part.
if [ -x "$MKDATA" ]; then
	need_course
	"$AVANIM" -d "$DB" import mat "$MAT" --name big >"$TMP/imp.out" 2>&1 &
	importer=$!
	bad=0 reads=0
	while kill -0 $importer 2>/dev/null; do
		if "$AVANIM" -d "$DB" list sets >"$TMP/l.out" 2>"$TMP/l.err"; then
			c=$(grep -c '^big/' "$TMP/l.out")
			[ "$c" -eq 0 ] || [ "$c" -eq 3 ] || bad=1
			reads=$((reads + 1))
		else
			fail "a reader failed during the import: $(cat "$TMP/l.err")"
		fi
	done
	wait $importer || fail "the import failed: $(cat "$TMP/imp.out")"
	[ $bad -eq 0 ] && pass "$reads reads during the import saw all or none" ||
		fail "a reader saw a partial import"
	av list sets
	[ "$(grep -c '^big/' "$TMP/out")" -eq 3 ] && pass "all three sets afterwards" ||
		fail "the import is incomplete"
else
	skip_part "readers during an import (tests/mkdata is not built)"
fi
finish
