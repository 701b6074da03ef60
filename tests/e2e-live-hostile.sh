#!/bin/sh
# avanim live in what a user meets: a WAV stream with chunks after its
# data, a producer that has not sent its header yet when live is
# stopped; a take kept while the store is locked, one held up, one
# under a name the store refuses, one named as an imported set; the
# manual's raw stream; a terminal resized under the view.
. "$top_srcdir/tests/lib.sh"

need_tools espeak-ng sox
PY=${PYTHON3_SYSTEM:-python3}
sox() { command sox -R "$@"; }

# A small run for live use (causal features, no context).
small_live_run

# A WAV file whose data is followed by another chunk (a LIST of tags,
# as tag editors write): its data chunk's size says where the sound
# ends, and the chunk after it is not sound.
"$PY" - "$TMP/te8.wav" "$TMP/tagged.wav" <<'EOF'
import struct, sys
b = open(sys.argv[1], 'rb').read()
at = b.index(b'data')
size = struct.unpack('<I', b[at + 4:at + 8])[0]
tail = b'LIST' + struct.pack('<I', 4000) + b'INFO' + b'\x7f' * 3996
body = b[12:at + 8 + size] + tail
open(sys.argv[2], 'wb').write(b'RIFF' + struct.pack('<I', 4 + len(body)) +
                              b'WAVE' + body)
EOF
"$AVANIM" -d "$DB" live --model r67 --input - <"$TMP/te8.wav" \
	>"$TMP/plain.json" 2>/dev/null
"$AVANIM" -d "$DB" live --model r67 --input - <"$TMP/tagged.wav" \
	>"$TMP/tagged.json" 2>"$TMP/err"
rc=$?
expect_rc 0 "a WAV stream with a chunk after its data"
within "$TMP/tagged.json" "$TMP/plain.json" 0 &&
	pass "the chunk after the data is not sound ($(wc -l <"$TMP/plain.json") frames)" ||
	fail "$(wc -l <"$TMP/tagged.json") frames, $(wc -l <"$TMP/plain.json") without the chunk"
# a stream's header, whose size nobody knew (0xFFFFFFFF, as ffmpeg
# writes into a pipe): the sound goes on to the end of the stream
"$PY" - "$TMP/te8.wav" "$TMP/unsized.wav" <<'EOF'
import sys
b = bytearray(open(sys.argv[1], 'rb').read())
at = b.index(b'data')
b[4:8] = b[at + 4:at + 8] = b'\xff\xff\xff\xff'
open(sys.argv[2], 'wb').write(b)
EOF
"$AVANIM" -d "$DB" live --model r67 --input - <"$TMP/unsized.wav" \
	>"$TMP/unsized.json" 2>/dev/null
within "$TMP/unsized.json" "$TMP/plain.json" 0 &&
	pass "a header without the data's size: the stream to its end" ||
	fail "$(wc -l <"$TMP/unsized.json") frames without the size"

# A producer that has not sent its header yet (a recorder still opening
# its device, a program that waits): SIGTERM and SIGINT end live at
# once with their line, not when the producer next writes. The fifo is
# held open here, so live would wait on it for ever.
# caught PID: live's handler for SIGTERM is in place (SigCgt, bit 15),
# in avanim itself: the shell's child before it runs avanim may have a
# handler of its own.
caught() {
	n=0
	exe=$(readlink -f "$AVANIM")
	while [ $n -lt 200 ]; do
		m=$(sed -n 's/^SigCgt:[[:space:]]*//p' "/proc/$1/status" 2>/dev/null)
		[ "$(readlink "/proc/$1/exe" 2>/dev/null)" = "$exe" ] &&
			[ -n "$m" ] && [ $((0x$m & 0x4000)) -ne 0 ] && return 0
		sleep 0.02
		n=$((n + 1))
	done
	return 1
}
# ended PID: it is gone within 5 s (killed after, so the test goes on).
ended() {
	n=0
	while [ $n -lt 250 ]; do
		kill -0 "$1" 2>/dev/null || return 0
		sleep 0.02
		n=$((n + 1))
	done
	kill -KILL "$1" 2>/dev/null
	return 1
}
mkfifo "$TMP/fifo"
store_dump "$TMP/before"
for sig in TERM INT; do
	exec 3<>"$TMP/fifo"
	"$AVANIM" -d "$DB" live --model r67 --input - --record never \
		<"$TMP/fifo" >"$TMP/out" 2>"$TMP/err" &
	pid=$!
	caught $pid || fail "SIG$sig: live never caught its signals"
	kill -$sig $pid
	ended $pid && pass "SIG$sig before the header: live ends at once" ||
		fail "SIG$sig before the header: live still waits for it"
	wait $pid
	rc=$?
	exec 3>&-
	expect_rc 1 "SIG$sig before the header"
	expect_err_line "stopped by SIG$sig after 0 frames.*no take kept" \
		"SIG$sig before the header: one line, no take claimed"
done
store_dump "$TMP/after"
cmp -s "$TMP/before" "$TMP/after" && pass "no take in the store" ||
	fail "the store changed: $(diff "$TMP/before" "$TMP/after" | head -5)"

# A take kept while another program holds the store's write lock (a
# training in another terminal, a script's long transaction): the
# frames keep coming at their pace, and once the lock is let go the
# take is written whole. The lock is held until every frame has come
# (or no frame has come for 3 s); the take's last write waits for it.
sox "$TMP/te8.wav" "$TMP/long8.wav" repeat 1
frames=$("$AVANIM" -d "$DB" live --model r67 --input - <"$TMP/long8.wav" \
	2>/dev/null | wc -l)
"$PY" - "$DB" "$AVANIM" "$TMP/long8.wav" "$TMP/locked.json" "$frames" \
	>"$TMP/gap" 2>"$TMP/err" <<'EOF'
import select, sqlite3, subprocess, sys, time
db, avanim, wav, out = sys.argv[1:5]
frames = int(sys.argv[5])
lock = sqlite3.connect(db, isolation_level=None)
lock.execute('BEGIN IMMEDIATE')
lock.execute('CREATE TABLE held (x)')
p = subprocess.Popen([avanim, '-d', db, 'live', '--model', 'r67', '--input',
                      wav, '--pace', '--record', 'locked', '--out', 'json'],
                     stdout=subprocess.PIPE)
buf, gap, last = b'', 0.0, time.monotonic()
while True:
    ready, _, _ = select.select([p.stdout], [], [], 3)
    now = time.monotonic()
    gap = max(gap, now - last)
    if not ready:
        break
    b = p.stdout.read1(65536)
    if not b:
        break
    buf += b
    last = now
    if buf.count(b'\n') >= frames:
        break
lock.execute('ROLLBACK')
lock.close()
buf += p.stdout.read()
open(out, 'wb').write(buf)
print('%.3f' % gap)
sys.exit(p.wait())
EOF
rc=$?
expect_rc 0 "live --record while another writer holds the lock"
gap=$(cat "$TMP/gap")
# held up, the frames stop for the store's 30 s busy wait, which the
# reader sees as its 3 s of silence; a busy machine's slowest frame is
# far under that
awk -v g="$gap" 'BEGIN { exit !(g < 2.5) }' &&
	pass "a locked store holds up no frame (longest wait ${gap} s)" ||
	fail "the frames waited ${gap:-?} s for the store's lock"
av show locked
given=$(wc -l <"$TMP/locked.json")
expect_out "^frames +$given at 30 fps" "the take is kept whole once the lock is let go ($given frames)"
av check
expect_rc 0 "the store is sound"

# A file at its pace comes as a sound card would give it: when live is
# held up (here stopped for 1 s), the sound it has not read yet has
# come all the same, and the frames made from it once live goes on are
# a second late, which their latency says.
: >"$TMP/held.json"
"$AVANIM" -d "$DB" live --model r67 --input "$TMP/long8.wav" --pace \
	--out json >>"$TMP/held.json" 2>"$TMP/err" &
pid=$!
n=0
while [ $n -lt 500 ] && [ "$(wc -l <"$TMP/held.json")" -lt 15 ]; do
	sleep 0.02
	n=$((n + 1))
done
kill -STOP $pid
sleep 1
kill -CONT $pid
wait $pid
rc=$?
expect_rc 0 "a take held up for 1 s"
"$PY" - "$TMP/held.json" <<'EOF' && pass "the frames held up say so in their latency" || fail "the frames held up are not late by their latency"
import json, sys
lat = [json.loads(l)['latency_ms'] for l in open(sys.argv[1])]
print('largest latency after a stop of 1 s: %.1f ms' % max(lat))
assert max(lat) >= 800
EOF
grep -Eq "95% ([5-9][0-9][0-9]|[0-9]{4,})\.[0-9] ms" "$TMP/err" &&
	pass "the end line's 95th percentile counts them" ||
	fail "stderr: $(cat "$TMP/err")"

# A take's name the store would refuse is refused before any sound,
# not once the take is over and lost.
store_dump "$TMP/before"
av live --model r67 --input "$TMP/long8.wav" --pace --record "take one" \
	--out none
expect_rc 2 "--record with a space in the name"
grep -q "^avanim: live: --record holds a space or a ':'" "$TMP/err" &&
	pass "the name refused: the line says why" ||
	fail "stderr: $(head -c 300 "$TMP/err")"
store_dump "$TMP/after"
cmp -s "$TMP/before" "$TMP/after" && pass "the store as it was" ||
	fail "the store changed"

# A take named as a set imported from a file would replace it, lip
# track and all: refused before any sound; an earlier take of that name
# is replaced, as a take recorded again.
store_dump "$TMP/before"
av live --model r67 --input "$TMP/te8.wav" --pace --record tr --out none
expect_rc 1 "--record over an imported set"
expect_err_line "^avanim: live: --record tr: a set of that name exists and is no earlier take \(from .*tr\.wav\)" \
	"the imported set kept: one line naming it"
store_dump "$TMP/after"
cmp -s "$TMP/before" "$TMP/after" && pass "the store as it was" ||
	fail "the store changed"
av live --model r67 --input "$TMP/te8.wav" --pace --record locked --out none
expect_rc 0 "--record over an earlier take"
av show locked
expect_out "^frames +$(wc -l <"$TMP/plain.json") at 30 fps" "the earlier take replaced"

# The raw stream of the examples (the man page's and the README's) runs
# with a run trained as they say, at the default bound.
for doc in "$top_srcdir/man/avanim-live.1" "$top_srcdir/README.md"; do
	# the microphone's: arecord's line and the one after it
	raw=$(grep -A1 'arecord' "$doc" | grep -Eo -- '--raw [0-9]+,s16,1' |
		head -n 1)
	rate=$(echo "$raw" | grep -Eo '[0-9]+' | head -n 1)
	if [ -z "$rate" ]; then
		fail "$(basename "$doc"): no example with --raw RATE,s16,1"
		continue
	fi
	sox "$TMP/te.wav" -r "$rate" -b 16 -e signed -c 1 -t raw "$TMP/ex.raw"
	av live --model r67 --input - $raw <"$TMP/ex.raw"
	expect_rc 0 "$(basename "$doc")'s example: $raw"
done

# A microphone's 48 kHz stereo stream at the default bound: refused in
# one line that names the rate to feed, the run's 8000 Hz (which the
# example above runs at).
sox "$TMP/te.wav" -r 48000 -b 16 -e signed -c 2 -t raw "$TMP/st.raw"
av live --model r67 --input - --raw 48000,s16,2 <"$TMP/st.raw"
expect_rc 1 "a 48 kHz stereo stream at the default bound"
expect_err_line "the resampler from 48000 Hz holds [0-9]+ ms .*over --max-latency 100 ms \(sound at the run's 8000 Hz would be within it\)$" \
	"a 48 kHz stream: the refusal names the run's rate to feed"

# The terminal view follows its window: resized from 80x24 to 40x12, the
# frames after are drawn for 40x12, the status lines cut to fit, so that
# nothing wraps and the screen does not scroll.
if command -v tmux >/dev/null 2>&1; then
	sox "$TMP/te8.wav" "$TMP/padded.wav" pad 0 8
	T="tmux -f /dev/null -L avanim-live-hostile-$$"
	trap '$T kill-server 2>/dev/null; rm -rf "$TMP"' EXIT
	# shown: the view's time on its last line, or nothing
	shown() {
		$T capture-pane -p >"$TMP/cap" 2>/dev/null
		tail -n 1 "$TMP/cap" | grep -Eo '^ *[0-9]+\.[0-9]+ s  latency' |
			grep -Eo '[0-9]+\.[0-9]+'
	}
	# past SECONDS: wait (10 s at most) until the view shows a later time
	past() {
		n=0
		while [ $n -lt 500 ]; do
			t=$(shown)
			[ -n "$t" ] && awk -v t="$t" -v s="$1" 'BEGIN { exit !(t > s) }' &&
				return 0
			sleep 0.02
			n=$((n + 1))
		done
		return 1
	}
	if $T new-session -d -x 80 -y 24 "env TERM=tmux-256color LC_ALL=C.UTF-8 $AVANIM -d $DB live --model r67 --input $TMP/padded.wav --pace; exec sleep 600"; then
		if past 0.3; then
			$T resize-window -x 40 -y 12
			# a frame drawn after the resize: 0.5 s of sound later
			resized=$(shown)
			if past "$(awk -v t="${resized:-0}" 'BEGIN { print t + 0.5 }')"; then
				"$PY" - "$TMP/cap" <<'EOF' && pass "resized to 40x12: the view is drawn for it" || fail "resized to 40x12: the view is not: $(cat "$TMP/cap")"
import sys
lines = open(sys.argv[1], encoding='utf-8').read().split('\n')
while lines and lines[-1] == '':
    lines.pop()
print('%d lines, the widest %d columns, the last: %s' % (len(lines), max(len(l) for l in lines), lines[-1].strip()))
assert len(lines) == 12 and max(len(l) for l in lines) <= 40
assert 'latency' in lines[-1] and lines[-2].startswith('level ')
assert all(l.startswith('\u2580') for l in lines[:10])
EOF
			else
				fail "resized to 40x12: no frame drawn for it (its last line is no status line): $(tail -n 3 "$TMP/cap")"
			fi
		else
			fail "the view never showed its time: $(cat "$TMP/cap")"
		fi
		$T kill-server 2>/dev/null
	else
		skip_part "tmux cannot start a session here"
	fi
else
	skip_part "tmux is needed for the terminal view"
fi

finish
