#!/bin/sh
# Under an address-space limit (ulimit -v 200000) every command works or
# exits 1 with one line within 10 s, and a command that fails leaves the
# store as it was. The deadline is a kill, not a measure of speed: a
# command that is still running after it has hung.
. "$top_srcdir/tests/lib.sh"
need_course
command -v sqlite3 >/dev/null || skip "the sqlite3 CLI is not installed"
command -v timeout >/dev/null || skip "timeout (coreutils) is missing"
# AddressSanitizer maps terabytes of shadow memory at start: such a build
# cannot run under an address-space limit at all.
[ "${AVANIM_SANITIZED:-no}" = no ] || skip "this build uses the sanitizers, which cannot run under ulimit -v"
# avanim sets BLAS's threads itself: the environment has no say here.
unset OPENBLAS_NUM_THREADS

av init
av import mat "$MAT" --name c
expect_rc 0 "the course-shaped sets"
av import face --image "$FACE_IMG" --mesh "$FACE_MESH" --name mouth
expect_rc 0 "a face"
av train --train c/train --valid c/validate --epochs 3 --committee 1 --name r
expect_rc 0 "a run"
av weights export r -o "$TMP/w.txt"
av predict r --on c/test -o "$TMP/track.csv"
expect_rc 0 "a track"

# limited WHAT ARGS...: avanim ARGS under the limit.
limited() {
	_what=$1
	shift
	store_dump "$TMP/before"
	(ulimit -v 200000; exec timeout -s KILL 10 "$AVANIM" -d "$DB" "$@") >"$TMP/out" 2>"$TMP/err"
	rc=$?
	case $rc in
	0) pass "$_what: works under the limit" ;;
	1)
		expect_err_line "^avanim: " "$_what: one line under the limit"
		store_dump "$TMP/after"
		cmp -s "$TMP/before" "$TMP/after" && pass "$_what: store unchanged" ||
			fail "$_what: failed and changed the store"
		;;
	137) fail "$_what: still running after 10 s under the limit" ;;
	*) fail "$_what: exit $rc under the limit: $(head -c 300 "$TMP/err")" ;;
	esac
}

limited help help
limited list list
limited "list --json" list --json
limited show show c/train
limited "show a run" show r
limited check check
limited init init
limited "import csv" import csv --audio "$TMP/track.csv" --name t
limited "import mat" import mat "$MAT" --name c2
limited "import face" import face --image "$FACE_IMG" --mesh "$FACE_MESH" --name m2
limited "train" train --train c/train --valid c/validate --epochs 2 --name r2
limited "train ridge" train --train c/train --valid c/validate --algo ridge --name r3
limited predict predict r --on c/test
limited eval eval r --on c/test
limited compare compare r --on c/test
limited cv cv --on c/train --epochs 2
limited "render of a run" render r --on c/test --face mouth -o "$TMP/out-run"
limited "render of a track" render --track "$TMP/track.csv" --face mouth -o "$TMP/out-track" --format y4m
limited "weights export" weights export r -o "$TMP/w2.txt"
limited "weights import" weights import "$TMP/w.txt" --name r4
limited segment segment c/test
limited split split c/test --train 0-1 --name c/part
limited delete delete r
[ "$(sqlite3 "$DB" 'PRAGMA integrity_check')" = ok ] && pass "integrity after it all" ||
	fail "the store is damaged"
finish
