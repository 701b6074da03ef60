#!/bin/sh
# avanim live on a sound card that stops giving sound (a device that
# stalls, a USB microphone pulled out): a warning naming the device after
# 3 s of nothing, the take goes on, and SIGINT still ends it at once,
# with its line, the take kept when a frame was made. The device is an
# ALSA plugin of the tests (tests/alsa-fifo.c) whose samples come
# through a FIFO the test holds open and writes to, and stops writing
# to: ALSA waits on its descriptor as on a card's. (ALSA's own file PCM
# with a FIFO as its infile stalls too, but in a blocking read() of its
# own inside snd_pcm_readi, whatever the mode: no caller can cut that
# short, and no card stalls so.) A device that gives its sound gives the
# pipe's track.
. "$top_srcdir/tests/lib.sh"

PLUGIN="$(dirname "$AVANIM")/tests/alsa-fifo.so"
[ -f "$PLUGIN" ] || skip "avanim was built without ALSA (no tests/alsa-fifo.so)"
need_tools espeak-ng sox timeout
small_live_run
command sox -R "$TMP/te8.wav" -t raw "$TMP/te.raw"
command sox -R "$TMP/te8.wav" -t raw "$TMP/one.raw" trim 0 1

mkfifo "$TMP/card"
cat >"$TMP/asound.conf" <<EOF
pcm_type.avanimfifo { lib "$PLUGIN" }
pcm.stall { type avanimfifo fifo "$TMP/card" }
EOF
ALSA_CONFIG_PATH="/usr/share/alsa/alsa.conf:$TMP/asound.conf"
export ALSA_CONFIG_PATH
# the card: held open for writing throughout, so that when nothing is
# written to it capture waits (as on a card), never sees an end
exec 3<>"$TMP/card"

# now_ms: the time, ms.
now_ms() { echo $(($(date +%s%N) / 1000000)); }

# wait_for WHAT CMD...: poll CMD every 50 ms for up to 20 s; fail
# naming WHAT when it never holds.
wait_for() {
	_what=$1
	shift
	_n=0
	while [ $_n -lt 400 ]; do
		"$@" && return 0
		kill -0 "$pid" 2>/dev/null || break
		sleep 0.05
		_n=$((_n + 1))
	done
	fail "$_what: not within 20 s (stderr: $(head -c 300 "$TMP/err"))"
	return 1
}

# stop_live WHAT: SIGINT to live, which must end within 2 s (else it is
# killed after 20 s and the test fails); its status in $rc, the time it
# took in $took (ms).
stop_live() {
	if ! kill -0 "$pid" 2>/dev/null; then
		wait "$pid"
		rc=$?
		fail "$1: live had ended before SIGINT"
		return 1
	fi
	_t0=$(now_ms)
	kill -INT "$pid"
	_n=0
	while kill -0 "$pid" 2>/dev/null && [ $_n -lt 400 ]; do
		sleep 0.05
		_n=$((_n + 1))
	done
	if kill -0 "$pid" 2>/dev/null; then
		kill -KILL "$pid"
		wait "$pid" 2>/dev/null
		rc=137
		fail "$1: live still runs 20 s after SIGINT on a stalled card"
		return 1
	fi
	wait "$pid"
	rc=$?
	took=$(($(now_ms) - _t0))
	[ "$took" -le 2000 ] && pass "$1: ends ${took} ms after SIGINT" ||
		fail "$1: ended ${took} ms after SIGINT, more than 2 s"
}

lines() { [ "$(wc -l <"$1")" -ge "$2" ]; }
warned() { grep -q "warning: alsa:stall has given no sound for 3 s" "$TMP/err"; }

# A card that gives a second of speech, then nothing: the frames of that
# second come, then the warning (the take goes on); SIGINT ends it with
# the warning and the stop's line, and the take is kept with its frames.
cat "$TMP/one.raw" >&3
: >"$TMP/take.json"
"$AVANIM" -d "$DB" live --model r67 --input alsa:stall --record take \
	--out json >"$TMP/take.json" 2>"$TMP/err" &
pid=$!
wait_for "the second's frames" lines "$TMP/take.json" 25 &&
	pass "a second of sound: its frames come"
wait_for "a warning once the card gives nothing" warned &&
	pass "no sound for 3 s: a warning naming the device"
kill -0 "$pid" 2>/dev/null && pass "the take goes on after the warning" ||
	fail "live ended on a silent card"
stop_live "a card gone silent"
expect_rc 1 "SIGINT on a silent card"
[ "$(wc -l <"$TMP/err")" -eq 2 ] && warned &&
	grep -q "stopped by SIGINT after [1-9][0-9]* frames.*; the take is kept" \
	"$TMP/err" && pass "the warning and the stop's line, nothing more" ||
	fail "stderr: $(cat "$TMP/err")"
given=$(wc -l <"$TMP/take.json")
av show take
shown=$(sed -n 's/^frames *\([0-9]*\) at.*/\1/p' "$TMP/out")
[ -n "$shown" ] && [ "$shown" -ge 25 ] && [ "$shown" -le "$given" ] &&
	pass "the take is kept: $shown frames of $given given" ||
	fail "show take: ${shown:-no} frames, $given given: $(cat "$TMP/err")"

# A card that gives nothing from the start: the warning, and SIGINT ends
# the take at once with no take kept, no set written.
"$AVANIM" -d "$DB" live --model r67 --input alsa:stall --record none \
	--out json >"$TMP/none.json" 2>"$TMP/err" &
pid=$!
wait_for "a warning on a card that never gave sound" warned &&
	pass "no sound at all: the warning"
stop_live "a card that never gave sound"
expect_rc 1 "SIGINT before any sound"
[ "$(wc -l <"$TMP/err")" -eq 2 ] && warned &&
	grep -q "stopped by SIGINT after 0 frames.*no take kept" "$TMP/err" &&
	pass "the warning and 'no take kept'" || fail "stderr: $(cat "$TMP/err")"
[ ! -s "$TMP/none.json" ] && pass "no frame written" ||
	fail "$(wc -l <"$TMP/none.json") frames written"
av show none
expect_rc 1 "no set none in the store"

# A card that gives its sound (and goes on giving, a half second of
# silence past --seconds): the pipe's track, frame for frame, and no
# warning; killed after 20 s.
secs=$(awk -v b="$(wc -c <"$TMP/te.raw")" 'BEGIN { printf "%.6f", b / 2 / 8000 }')
av live --model r67 --input - --raw 8000,s16,1 --out json <"$TMP/te.raw"
expect_rc 0 "the raw speech through a pipe"
cp "$TMP/out" "$TMP/raw.json"
cat "$TMP/te.raw" >&3
head -c 8000 /dev/zero >&3
timeout -s KILL 20 "$AVANIM" -d "$DB" live --model r67 --input alsa:stall \
	--seconds "$secs" --out json >"$TMP/out" 2>"$TMP/err"
rc=$?
expect_rc 0 "the same speech from the card"
within "$TMP/out" "$TMP/raw.json" 0 &&
	pass "the card gives the pipe's track" ||
	fail "card and pipe differ: $(tracks "$TMP/out" "$TMP/raw.json")"
expect_err_line "^avanim: live: --seconds [0-9.]+ reached after [0-9]+ frames" \
	"a card that gives sound: no warning, the end says --seconds"

finish
