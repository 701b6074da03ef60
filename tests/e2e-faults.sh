#!/bin/sh
# Failures at every counted fault point (--enable-fault-injection,
# src/fault.h): import, train, merge, render, animate (a run named and
# --model auto) and the sync score (eval --sync of a set and of a run,
# whose score it replaces, compare --sync), each
# run with
# its N-th allocation failing (AVANIM_FAULT=malloc:N), its N-th store
# call failing with an I/O error (sqlite:N) or a busy store (busy:N), N
# walked over the points the command reaches (12 of them spread from the
# first to the last when there are more, 3 for busy; AVANIM_FAULT_SPREAD
# walks more). Every run that meets its failure
# ends with exit 1 and one line on stderr, and leaves the store as it
# was (train, render and animate may keep the record of the attempt:
# a run or export that is not done); a run that does not reach it
# succeeds. Then list, show and check meet a busy or failing store in
# the middle of their reading: each fails with one line, none reports
# success (24 of their store calls, 6 busy); check meets a failing
# allocation (24 of them) with an error, not a problem of the store, and
# list and show of a set and of a run with an error, not a shorter
# answer. Under the sanitizers a leak on any of these paths fails it (LeakSanitizer's report is more than
# one line, its exit status not 1).
. "$top_srcdir/tests/lib.sh"

[ "${AVANIM_FAULTS:-no}" = yes ] ||
	skip "built without --enable-fault-injection (./configure --enable-fault-injection)"
need_course
command -v sqlite3 >/dev/null 2>&1 || skip "sqlite3 is needed to compare store dumps"

# The points walked for each kind of failure: all of them up to SPREAD,
# else SPREAD of them spread evenly from the first to the last.
SPREAD=${AVANIM_FAULT_SPREAD:-12}
tiny="--committee 1 --epochs 2 --hidden 2 --check-every 1"

av init
course_store
av train --train mp5/train --valid mp5/validate --name base $tiny
expect_rc 0 "a run to render"
test_wav "$TMP/a.wav" 32000 16000
awk 'BEGIN { print "w,h1,h2"; for (i = 0; i < 60; i++) printf "%g,%g,%g\n", i % 5, -(i % 3), i % 7 }' >"$TMP/v.csv"
av import wav "$TMP/a.wav" --name snd --visual "$TMP/v.csv"
expect_rc 0 "a set with its sound"
av train --train snd --valid snd --name sndrun $tiny
expect_rc 0 "a run that animates a sound"
# 10 s of sound and a track for it: long enough for the sync score and
# its intervals
test_wav "$TMP/long.wav" 160000 16000
awk 'BEGIN { print "w,h1,h2"; for (i = 0; i < 300; i++) printf "%g,%g,%g\n", 0, 0, (i % 15 < 7) * 6 }' >"$TMP/long.csv"
av import wav "$TMP/long.wav" --name long --visual "$TMP/long.csv"
expect_rc 0 "a longer set with its sound"
# for animate --model auto: a take of bursts of random lengths, in
# which the recogniser hears phones
burst_take "$TMP/bursts.wav" 10 || fail "a take of bursts"
# A shard to merge: the store with one run more.
cp "$DB" "$TMP/shard.db"
"$AVANIM" -d "$TMP/shard.db" train --train mp5/train --valid mp5/validate \
	--name shardrun $tiny >/dev/null 2>&1 || fail "a run in the shard"
# a run's sync score, for eval --sync to replace
av eval --sync sndrun --on long
expect_rc 0 "a run's sync score"
cp "$DB" "$TMP/base.db"
[ -e "$DB-wal" ] && fail "the store's WAL outlived its last connection"
store_dump "$TMP/base.dump"

# The run change count of the store before: a failed attempt's record
# moved it, and deleting the record moves it again.
base_count=$(sqlite3 "$TMP/base.db" "SELECT n FROM change_counter WHERE name = 'run'")

# compare WHAT ALLOW: the store is as base.dump, once the rows ALLOW
# (SQL run on a copy) deletes are gone: the record of a failed attempt.
# The run change count is set back (every other change of a run shows
# in its row, and a run deleted is missing).
compare() {
	rm -f "$TMP/cmp.db-wal" "$TMP/cmp.db-shm"
	cp "$DB" "$TMP/cmp.db"
	[ ! -e "$DB-wal" ] || cp "$DB-wal" "$TMP/cmp.db-wal"
	sqlite3 "$TMP/cmp.db" "PRAGMA foreign_keys = ON; $2;
	    UPDATE change_counter SET n = $base_count WHERE name = 'run'" ||
		fail "$1: cannot read the store after the failure"
	DB="$TMP/cmp.db" store_dump "$TMP/after.dump"
	cmp -s "$TMP/base.dump" "$TMP/after.dump" ||
		fail "$1: the store changed: $(diff "$TMP/base.dump" "$TMP/after.dump" | head -5 | tr '\n' ' ')"
}

# points KIND COUNT: the N to walk for COUNT points.
points() {
	awk -v n="$2" -v k="$SPREAD" 'BEGIN {
		if (n <= k) { for (i = 1; i <= n; i++) print i; exit }
		for (i = 0; i < k; i++) print 1 + int(i * (n - 1) / (k - 1))
	}' | uniq
}

# counted KIND: how many points of KIND the last report counted.
counted() {
	case $1 in
	malloc) sed -n 's/^malloc \([0-9]*\) .*/\1/p' "$TMP/report" | head -1 ;;
	*) sed -n 's/.* sqlite \([0-9]*\) .*/\1/p' "$TMP/report" | head -1 ;;
	esac
}

# run_at FAULT CMD...: the command on a fresh copy of the store, with
# AVANIM_FAULT=FAULT; status in $rc, whether the failure came in $fired.
run_at() {
	_fault=$1
	shift
	# a crashed run leaves its WAL, which the copy must not meet
	rm -f "$DB-wal" "$DB-shm"
	cp "$TMP/base.db" "$DB"
	rm -rf "$TMP/o" "$TMP/report"
	AVANIM_FAULT=$_fault AVANIM_FAULT_REPORT="$TMP/report" \
		"$AVANIM" -d "$DB" "$@" >"$TMP/out" 2>"$TMP/err"
	rc=$?
	fired=$(sed -n 's/.* fired \([01]\)$/\1/p' "$TMP/report" | head -1)
}

# walk KIND ALLOW CMD...: CMD failing at each point of KIND in turn.
walk() {
	_kind=$1 _allow=$2
	shift 2
	run_at none "$@"
	[ "$rc" -eq 0 ] || { fail "$* without a failure: exit $rc: $(head -c 300 "$TMP/err")"; return; }
	_n=$(counted "$_kind")
	_bad=$failures _met=0
	for _at in $(points "$_kind" "${_n:-0}"); do
		run_at "$_kind:$_at" "$@"
		_what="$* with $_kind:$_at"
		if [ "$fired" != 1 ]; then
			[ "$rc" -eq 0 ] || fail "$_what (not reached): exit $rc: $(head -c 300 "$TMP/err")"
			continue
		fi
		_met=$((_met + 1))
		if [ "$rc" -ne 1 ]; then
			fail "$_what: exit $rc, not 1: $(head -c 300 "$TMP/err")"
		elif [ "$(wc -l <"$TMP/err")" -ne 1 ] || ! grep -q '^avanim: ' "$TMP/err"; then
			fail "$_what: stderr is not one line: $(head -c 300 "$TMP/err")"
		fi
		# a run that trained and is stored, whose table could not be
		# printed, is done: the message says so
		if grep -q 'is recorded, but' "$TMP/err"; then
			compare "$_what" "$_allow; DELETE FROM run WHERE name = 'fx'"
		else
			compare "$_what" "$_allow"
		fi
		[ $failures -gt $((_bad + 3)) ] && { fail "$* with $_kind: too many failures, stopping"; return; }
	done
	[ "$_met" -gt 0 ] || fail "$* with $_kind: no failure met in $_n points"
	[ $failures -eq "$_bad" ] && pass "$* fails cleanly at $_met of its $_n $_kind points"
}

# every ALLOW CMD...: the three kinds of failure.
every() {
	walk malloc "$@"
	walk sqlite "$@"
	_spread=$SPREAD
	SPREAD=3
	walk busy "$@"
	SPREAD=$_spread
}

every "" import mat "$MAT" --name imp
every "" import face --image "$FACE_IMG" --mesh "$FACE_MESH" --name face2
every "DELETE FROM run WHERE name = 'fx' AND status <> 'done'" \
	train --train mp5/train --valid mp5/validate --name fx $tiny
every "" merge "$TMP/shard.db"
every "DELETE FROM export WHERE status <> 'done'" \
	render base --on mp5/test --face mouth -o "$TMP/o" --format y4m
every "DELETE FROM export WHERE status <> 'done'" \
	animate "$TMP/a.wav" -o "$TMP/o" --format cues --model sndrun
every "" eval --sync --on long
every "" eval --sync sndrun --on long
# --model auto scores the phonetic track and each run on the take, and
# the pick against the runner-up: a failure there is an error, never a
# pick made without it. sndrun, trained on bursts of buzz, follows
# these above its null and so is picked with its margin.
run_at none animate "$TMP/bursts.wav" -o "$TMP/o" --format cues --model auto
if grep -q "PocketSphinx\|pocketsphinx" "$TMP/err"; then
	skip_part "animate --model auto: $(head -1 "$TMP/err")"
else
	grep -q "; sndrun scores best, +0\.[0-9]* over phonetic (95% interval" \
	    "$TMP/out" || fail "animate --model auto: not the run with its margin: $(cat "$TMP/out" "$TMP/err")"
	every "DELETE FROM export WHERE status <> 'done'" \
		animate "$TMP/bursts.wav" -o "$TMP/o" --format cues --model auto
fi
walk malloc "" compare --sync long --neutral --on long

# Reading: a busy or failing store in the middle of a listing, a show
# or a check is an error, never a shorter answer reported as success.
SPREAD=24
for c in list "show base" "show mp5/train" check; do
	walk sqlite "" $c
done
# an allocation that fails in a check is an error, never a problem
# reported of the store; in a listing or a show, an error, never
# a table left out, a run's weights shown as not decoding or "(out of
# memory)" printed as a value
walk malloc "" check
walk malloc "" list
walk malloc "" show mp5/train
walk malloc "" show base
SPREAD=6
for c in list "show base" "show mp5/train" check; do
	walk busy "" $c
done
finish
