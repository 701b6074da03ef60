#!/bin/sh
# ffmpeg and sweep's cross-validations are in avanim's control: each in
# a process group of its own (a terminal's ^C goes to avanim, which
# stops them), and gone after kill -9 of avanim: no ffmpeg of a render to
# MP4 is left, nor any cross-validation of a sweep (each found by the
# test's own folder in its command line). ffmpeg would also end at the
# end of its pipe; the cross-validations, training for good, would not.
. "$top_srcdir/tests/lib.sh"
need_course
command -v ffmpeg >/dev/null 2>&1 || skip "ffmpeg is needed for MP4"
command -v pgrep >/dev/null 2>&1 || skip "pgrep (procps) is needed"
course_store
av train --train mp5/train --valid mp5/validate --algo ridge --name r
expect_rc 0 "train a ridge run"

# children_of PID: PID's children, waited for up to 60 s (empty: none came).
children_of() {
	_end=$(($(date +%s) + 60))
	while [ "$(date +%s)" -lt "$_end" ]; do
		_c=$(pgrep -P "$1" 2>/dev/null)
		[ -n "$_c" ] && { echo "$_c"; return 0; }
		kill -0 "$1" 2>/dev/null || return 1
		sleep 0.05
	done
	return 1
}
# own_group WHAT PIDS: each of PIDS leads a process group of its own.
own_group() {
	for _k in $2; do
		_g=$(ps -o pgid= -p "$_k" 2>/dev/null | tr -d ' ')
		[ -z "$_g" ] && continue	# it has ended already
		if [ "$_g" = "$_k" ]; then pass "$1 $_k has its own process group"
		else fail "$1 $_k is in process group $_g"; fi
	done
}
# gone MARKER: no process whose command line has MARKER, within 20 s.
gone() {
	_end=$(($(date +%s) + 20))
	while [ "$(date +%s)" -lt "$_end" ]; do
		pgrep -f -- "$1" >/dev/null 2>&1 || return 0
		sleep 0.1
	done
	return 1
}

"$AVANIM" -d "$DB" render r --on mp5/train --face mouth -o "$TMP/video" \
	--format mp4 --zoom 4 >"$TMP/out" 2>"$TMP/err" &
pid=$!
kids=$(children_of "$pid")
[ -n "$kids" ] && pass "render started ffmpeg" || fail "no ffmpeg: $(cat "$TMP/err")"
own_group ffmpeg "$kids"
kill -9 "$pid"
wait "$pid"
if gone "$TMP/video"; then pass "after kill -9 of render no ffmpeg is left"
else
	fail "left: $(pgrep -af -- "$TMP/video")"
	for k in $kids; do kill -9 "$k" 2>/dev/null; done
fi

"$AVANIM" -d "$DB" sweep --on mp5/train --grid 'hidden=2,3' --jobs 2 \
	--epochs 100000 --goal 0 --committee 1 >"$TMP/out" 2>"$TMP/err" &
pid=$!
kids=$(children_of "$pid")
[ -n "$kids" ] && pass "sweep started its cross-validations" ||
	fail "no cross-validation: $(cat "$TMP/err")"
own_group "cross-validation" "$kids"
kill -9 "$pid"
wait "$pid"
if gone "$DB"; then pass "after kill -9 of sweep no cross-validation is left"
else
	fail "left: $(pgrep -af -- "$DB")"
	for k in $kids; do kill -9 "$k" 2>/dev/null; done
fi
finish
