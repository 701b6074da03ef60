#!/bin/sh
# avanim live on eSpeak NG speech: JSON a line per video frame from a file
# at its pace, the same track from a WAV stream, from raw PCM and from
# ALSA capture (a file PCM of the test's own, no sound card), and the
# same as predict gives offline on the same sound imported causally;
# Y4M through ffmpeg as long as the sound; the terminal view in tmux at
# 80x24 and 120x40; and the faults: a take killed mid-way keeps its
# frames, a closed standard output ends quietly, a stalled reader costs
# frames, SIGINT, an unknown device, a cut stream and a refused run each
# end with one line.
. "$top_srcdir/tests/lib.sh"

need_tools espeak-ng sox
PY=${PYTHON3_SYSTEM:-python3}
# sox dithers with fresh random numbers unless -R: the same conversion
# twice would differ
sox() { command sox -R "$@"; }

# A run for live use: causal features without context, a lookahead of
# 67 ms (2 frames), trained small on the phonetic tracks of two sentences.
av init
espeak-ng -w "$TMP/tr.wav" "she sells sea shells by the sea shore, and the \
shells she sells are surely sea shells. peter piper picked a peck of \
pickled peppers."
espeak-ng -w "$TMP/va.wav" "how much wood would a woodchuck chuck if a \
woodchuck could chuck wood"
espeak-ng -w "$TMP/te.wav" "the quick brown fox jumps over the lazy dog"
for s in tr va; do
	av import wav "$TMP/$s.wav" --name $s --track phonetic --cmn causal \
		--context 0
	expect_rc 0 "import $s, causal"
done
av train --train tr --valid va --lookahead 67 --committee 2 --hidden 5 \
	--epochs 60 --name r67
expect_rc 0 "train --lookahead 67"
av show r67
expect_out '"lookahead_ms": 67' "the run records its lookahead"
av import wav "$TMP/te.wav" --name te --cmn causal --context 0
expect_rc 0 "import the test sentence, causal"
av predict r67 --on te -o "$TMP/offline.csv"
expect_rc 0 "predict offline"
frames=$(($(wc -l <"$TMP/offline.csv") - 1))
# eSpeak NG speaks at 22.05 kHz. A file at its pace comes at the run's
# 8 kHz, as the sound card would give it; a stream is resampled as it
# comes, and the resampler holds the sound some 50 ms more than the
# default bound of 100 ms leaves, so the streams not about the bound
# allow more.
ML="--max-latency 250"


# A file at its pace: a line per video frame, each a JSON object with the
# fields, frame numbers in order, and the live track is the offline one.
"$AVANIM" -d "$DB" live --model r67 --input "$TMP/te.wav" --pace \
	--out json >"$TMP/paced.json" 2>"$TMP/err"
expect_rc 0 "live --pace --out json"
[ "$(wc -l <"$TMP/paced.json")" -eq "$frames" ] &&
	pass "one line per video frame ($frames)" ||
	fail "$(wc -l <"$TMP/paced.json") lines, $frames frames"
"$PY" - "$TMP/paced.json" <<'EOF' && pass "every line has frame, time, w, h1, h2, cue and latency_ms" || fail "a line lacks a field"
import json, sys
for n, l in enumerate(open(sys.argv[1])):
    o = json.loads(l)
    assert o['frame'] == n and abs(o['time'] - n / 30) < 1e-6
    assert o['cue'] in 'ABCDEFGX' and o['latency_ms'] >= 66
    assert all(isinstance(o[k], (int, float)) for k in ('w', 'h1', 'h2'))
EOF
grep -Eq 'the sound ended after [0-9]+ frames.*latency median' "$TMP/err" &&
	[ "$(wc -l <"$TMP/err")" -eq 1 ] &&
	pass "the end of the sound: one line with the latency" ||
	fail "stderr: $(cat "$TMP/err")"
within "$TMP/paced.json" "$TMP/offline.csv" 1e-6 &&
	pass "the live track is predict's on the causal set to 1e-6 px" ||
	fail "live and offline differ: $(tracks "$TMP/paced.json" "$TMP/offline.csv")"
"$PY" - "$TMP/paced.json" <<'EOF' && pass "the mouth moves" || fail "a still mouth"
import json, sys
assert len({json.loads(l)['h2'] for l in open(sys.argv[1])}) > 10
EOF

# A WAV stream through a pipe, and raw PCM: the same track.
cat "$TMP/te.wav" | "$AVANIM" -d "$DB" live --model r67 $ML --input - \
	>"$TMP/pipe.json" 2>"$TMP/err"
expect_rc 0 "live --input - (a WAV stream)"
within "$TMP/pipe.json" "$TMP/paced.json" 1e-6 &&
	pass "the stream gives the paced file's track" ||
	fail "stream and paced differ: $(tracks "$TMP/pipe.json" "$TMP/paced.json")"
sox "$TMP/te.wav" -r 8000 -b 16 -e signed -c 1 -t raw "$TMP/te.raw"
sox "$TMP/te.wav" -r 8000 -b 16 -e signed -c 1 "$TMP/te8.wav"
"$AVANIM" -d "$DB" live --model r67 --input - --raw 8000,s16,1 \
	<"$TMP/te.raw" >"$TMP/raw.json" 2>"$TMP/err"
expect_rc 0 "live --raw 8000,s16,1"
"$AVANIM" -d "$DB" live --model r67 --input - <"$TMP/te8.wav" \
	>"$TMP/wav8.json" 2>/dev/null
within "$TMP/raw.json" "$TMP/wav8.json" 0 &&
	pass "raw PCM gives its WAV's track" || fail "raw and WAV differ"
# A WAV stream said to be raw: its header would be read as samples.
av live --model r67 --input - --raw 8000,s16,1 --out none <"$TMP/te8.wav"
expect_rc 1 "live --raw with a WAV stream"
expect_err_line "^avanim: live: standard input: a WAV file, not samples without a header: drop --raw$" \
	"it says the stream is a WAV file"
# A take under a second, never stored on the way, is kept whole at its
# end: 22 frames at 8 kHz (5800 samples, 21.75 hops).
sox "$TMP/te8.wav" "$TMP/short8.wav" trim 0 5800s
av live --model r67 --input "$TMP/short8.wav" --pace --record short --out none
expect_rc 0 "live --record, a take under a second"
av show short
expect_out "^frames +22 at 30 fps" "the short take is kept, all its 22 frames"
# A 22.05 kHz stream at its pace (10 ms pieces) is resampled to the
# run's 8 kHz as it comes: the time the resampler holds the sound (its
# filter's reach and its blocks, some 50 ms) counts in each frame's
# latency, and in the bound; the file at its pace has none of it.
"$PY" - "$TMP/te.wav" <<'EOF' | "$AVANIM" -d "$DB" live --model r67 $ML \
	--input - --out json >"$TMP/stream.json" 2>"$TMP/err"
import sys, time
b = open(sys.argv[1], 'rb').read()
at = b.index(b'data') + 8
rate = int.from_bytes(b[24:28], 'little')
step = rate // 100 * 2
out = sys.stdout.buffer
out.write(b[:at])
out.flush()
t0 = time.monotonic()
for k, i in enumerate(range(at, len(b), step)):
    time.sleep(max(0, t0 + k * 0.01 - time.monotonic()))
    out.write(b[i:i + step])
    out.flush()
EOF
expect_rc 0 "a 22.05 kHz stream at its pace"
# The latencies themselves are timing, measured by make bench
# (bench/bench-live.sh, json16): a busy machine that reads the pipe in
# bursts sees less of the resampler's hold. Printed here, not asserted;
# the bound below counts the hold whatever the load.
"$PY" - "$TMP/stream.json" "$TMP/paced.json" <<'EOF'
import json, sys
def median(f):
    lat = sorted(json.loads(l)['latency_ms'] for l in open(f))
    return lat[len(lat) // 2]
s, p = median(sys.argv[1]), median(sys.argv[2])
print('22.05 kHz: median latency %.1f ms as a stream, %.1f ms as a file at its pace' % (s, p))
EOF
within "$TMP/stream.json" "$TMP/paced.json" 1e-6 &&
	pass "the stream resampled as it comes: the file's track" ||
	fail "stream and file differ: $(tracks "$TMP/stream.json" "$TMP/paced.json")"
av live --model r67 --input - --out none <"$TMP/te.wav"
expect_rc 1 "22.05 kHz into an 8 kHz run at the default bound"
expect_err_line "the resampler from 22050 Hz holds [0-9]+ ms.*over --max-latency 100 ms" \
	"the bound counts the resampler: one line"
av live --model r67 --input - --out none <"$TMP/te8.wav"
expect_rc 0 "the same sound at 8 kHz within the default bound"

# ALSA without a sound card: a file PCM whose capture reads the raw
# speech (its output goes to the null PCM).
if [ -f /usr/share/alsa/alsa.conf ]; then
	cat >"$TMP/asound.conf" <<EOF
pcm.avanimtest {
	type file
	slave.pcm "null"
	file "/dev/null"
	infile "$TMP/te.raw"
	format "raw"
}
EOF
	secs=$(awk -v b="$(wc -c <"$TMP/te.raw")" 'BEGIN { printf "%.6f", b / 2 / 8000 }')
	ALSA_CONFIG_PATH="/usr/share/alsa/alsa.conf:$TMP/asound.conf" \
		"$AVANIM" -d "$DB" live --model r67 --input alsa:avanimtest \
		--seconds "$secs" --out json >"$TMP/alsa.json" 2>"$TMP/err"
	rc=$?
	if grep -q "built without ALSA\|libasound2" "$TMP/err"; then
		grep -q "libasound2" "$TMP/err" &&
			pass "without libasound, alsa names the package" ||
			fail "no package named: $(cat "$TMP/err")"
	else
		expect_rc 0 "live --input alsa:avanimtest"
		within "$TMP/alsa.json" "$TMP/raw.json" 0 &&
			pass "ALSA capture gives the pipe's track" ||
			fail "ALSA and pipe differ: $(tracks "$TMP/alsa.json" "$TMP/raw.json")"
		ALSA_CONFIG_PATH="/usr/share/alsa/alsa.conf:$TMP/asound.conf" \
			av live --model r67 --input alsa:nosuchdevice --out json
		expect_rc 1 "an unknown ALSA device"
		expect_err_line "alsa:nosuchdevice: cannot open it for capture: no such device" \
			"an unknown device: one line naming it"
	fi
fi

# Y4M at pace through ffmpeg: a playable video as long as the sound.
if command -v ffmpeg >/dev/null 2>&1 && command -v ffprobe >/dev/null 2>&1; then
	"$AVANIM" -d "$DB" live --model r67 --input "$TMP/te.wav" --pace \
		--out y4m 2>"$TMP/err" | ffmpeg -v error -y -f yuv4mpegpipe \
		-i - -preset ultrafast "$TMP/out.mp4"
	n=$(ffprobe -v error -count_frames -select_streams v:0 -show_entries \
		stream=nb_read_frames -of csv=p=0 "$TMP/out.mp4")
	[ "$n" = "$frames" ] &&
		pass "live | ffmpeg: a video as long as the sound ($n frames)" ||
		fail "the video has ${n:-no} frames of $frames: $(cat "$TMP/err")"
fi

# A reader that stalls: frames are dropped and counted, and live still
# ends (it waits for the reader no longer than its slack).
mkfifo "$TMP/fifo"
exec 3<>"$TMP/fifo"
"$AVANIM" -d "$DB" live --model r67 $ML --input - <"$TMP/te.wav" \
	--out y4m >"$TMP/fifo" 2>"$TMP/err"
rc=$?
exec 3>&-
expect_rc 0 "a stalled Y4M reader"
grep -Eq " [1-9][0-9]* dropped" "$TMP/err" &&
	pass "a stalled reader: frames dropped and counted" ||
	fail "nothing dropped: $(cat "$TMP/err")"
# The same with JSON, more lines than the pipe holds: what the reader
# finds when it comes back are whole lines, none cut where live gave up.
sox "$TMP/te.wav" "$TMP/te.wav" "$TMP/te.wav" "$TMP/te.wav" "$TMP/te4.wav"
exec 3<>"$TMP/fifo"
"$AVANIM" -d "$DB" live --model r67 $ML --input - <"$TMP/te4.wav" \
	--out json >"$TMP/fifo" 2>"$TMP/err"
rc=$?
expect_rc 0 "a stalled JSON reader"
"$PY" - <<'EOF' && pass "a stalled JSON reader gets whole lines" || fail "a line cut"
import json, os
os.set_blocking(3, False)
b = b''
while True:
    try:
        d = os.read(3, 65536)
    except BlockingIOError:
        break
    if not d:
        break
    b += d
assert b and b.endswith(b'\n'), b[-80:]
for l in b.decode().splitlines():
    json.loads(l)
EOF
exec 3>&-
grep -Eq " [1-9][0-9]* dropped" "$TMP/err" &&
	pass "a stalled JSON reader: frames dropped and counted" ||
	fail "nothing dropped: $(cat "$TMP/err")"
# The end line counts a frame's latency once it is written: the frames
# left waiting for the reader are as late as when live gave up on them.
p95=$(sed -n 's/.*95% \([0-9.]*\) ms.*/\1/p' "$TMP/err")
awk -v p="$p95" 'BEGIN { exit !(p >= 1000) }' &&
	pass "a stalled JSON reader: the latency says so (95% $p95 ms)" ||
	fail "95% ${p95:-none}: $(cat "$TMP/err")"
# A reader that comes back late: the lines that waited for it are as
# late in the end line as they were.
"$AVANIM" -d "$DB" live --model r67 $ML --input - <"$TMP/te4.wav" \
	--out json 2>"$TMP/err" | "$PY" -c '
import fcntl, struct, sys, termios, time
# the pipe full: what live makes now waits for this reader
until = time.monotonic() + 30
while time.monotonic() < until:
    time.sleep(0.01)
    b = fcntl.ioctl(0, termios.FIONREAD, struct.pack("i", 0))
    if struct.unpack("i", b)[0] >= 32768:
        break
time.sleep(0.5)		# the reader is slow
sys.stdin.buffer.read()'
p95=$(sed -n 's/.*95% \([0-9.]*\) ms.*/\1/p' "$TMP/err")
awk -v p="$p95" 'BEGIN { exit !(p >= 400) }' &&
	pass "a slow JSON reader: the lines that waited count late (95% $p95 ms)" ||
	fail "95% ${p95:-none}: $(cat "$TMP/err")"

# A closed standard output ends live quietly.
"$AVANIM" -d "$DB" live --model r67 --input "$TMP/te.wav" --pace \
	--out json 2>"$TMP/err" | head -1 >/dev/null
[ ! -s "$TMP/err" ] && pass "a closed standard output: quiet" ||
	fail "stderr: $(cat "$TMP/err")"

# A stream cut inside its header, a run live cannot use, a bound too low.
head -c 30 "$TMP/te.wav" >"$TMP/cut.wav"
av live --model r67 --input - <"$TMP/cut.wav"
expect_rc 1 "a stream cut in its header"
expect_err_line "standard input: the stream ends inside its WAV header" \
	"a cut stream: one line"
av live --model r67 --input - --max-latency 50 <"$TMP/te.wav"
expect_rc 1 "a run over --max-latency"
expect_err_line "run r67 looks 67 ms ahead.*over --max-latency 50" \
	"the latency bound: one line"
av import wav "$TMP/tr.wav" --name trrec --track phonetic --context 0
av train --train trrec --valid trrec --committee 1 --hidden 3 --epochs 5 \
	--name offline
av live --model offline --input - <"$TMP/te.wav"
expect_rc 1 "a run on a mean of the whole recording"
expect_err_line "--cmn causal" "an offline run: one line saying how"

# A take killed mid-way keeps its frames, all it gave (at 8 kHz, as the
# file at its pace comes, a third of the counts once made the sound one
# frame too long and the last store was left out); SIGINT ends live with
# a line.
sox "$TMP/tr.wav" "$TMP/long.wav" repeat 3
# The file is there before live starts, so the wait below reads it.
: >"$TMP/take.json"
"$AVANIM" -d "$DB" live --model r67 --input "$TMP/long.wav" --pace \
	--record take --out json >>"$TMP/take.json" 2>"$TMP/err" &
pid=$!
n=0
while [ $n -lt 1200 ] && [ "$(wc -l <"$TMP/take.json")" -lt 60 ]; do
	sleep 0.05
	n=$((n + 1))
done
wait_stored() {
	n=0
	while [ $n -lt 400 ]; do
		"$AVANIM" -d "$DB" show take >"$TMP/show" 2>/dev/null && return 0
		sleep 0.05
		n=$((n + 1))
	done
}
wait_stored
kill -INT $pid
wait $pid
rc=$?
expect_rc 1 "SIGINT mid-take"
grep -q "stopped by SIGINT after [0-9]* frames.*the take is kept" "$TMP/err" &&
	[ "$(wc -l <"$TMP/err")" -eq 1 ] && pass "SIGINT: one line" ||
	fail "stderr: $(cat "$TMP/err")"
av show take
shown=$(sed -n 's/^frames *\([0-9]*\) at.*/\1/p' "$TMP/out")
given=$(wc -l <"$TMP/take.json")
[ -n "$shown" ] && [ "$shown" -ge 60 ] && [ "$shown" -le "$given" ] &&
	[ "$shown" -ge $((given - 2)) ] &&
	pass "show has the take's frames ($shown of $given given)" ||
	fail "show: ${shown:-no} frames, $given given"
expect_out "sound +kept in the store" "the take keeps its sound"
# its track is the live one, frame for frame
av predict r67 --on take -o "$TMP/take-off.csv"
"$PY" - "$TMP/take.json" "$TMP/take-off.csv" "$shown" <<'EOF' && pass "the kept track is the live one (but the last frames' smoothing)" || fail "the kept track differs"
import json, sys
a = [[json.loads(l)[k] for k in ('w', 'h1', 'h2')] for l in open(sys.argv[1])]
b = [[float(v) for v in l.split(',')] for l in open(sys.argv[2]).read().split('\n')[1:] if l]
n = int(sys.argv[3])
assert len(b) == n
assert max(abs(x - y) for r, s in zip(a[:n - 3], b[:n - 3]) for x, y in zip(r, s)) < 1e-6
EOF

# SIGKILL, which nothing can catch: the frames written so far are kept.
"$AVANIM" -d "$DB" live --model r67 --input "$TMP/long.wav" --pace \
	--record take2 --out none 2>/dev/null &
pid=$!
n=0
while [ $n -lt 400 ]; do
	"$AVANIM" -d "$DB" show take2 >"$TMP/show" 2>/dev/null && break
	sleep 0.05
	n=$((n + 1))
done
kill -KILL $pid
wait $pid 2>/dev/null
av show take2
expect_out "^frames +[1-9][0-9]* at 30 fps" "SIGKILL mid-take: show has its frames"
av check
expect_rc 0 "the store is sound after the kill"

# The terminal view in tmux: the mouth moves while the speech plays and
# is the neutral one again once it has ended (2 s of silence before, 3 s
# after).
if command -v tmux >/dev/null 2>&1; then
	sox "$TMP/te.wav" "$TMP/padded.wav" pad 2 3
	# a server for each size, so that they do not wait on each other
	T="tmux -f /dev/null -L"
	trap 'for s in 80x24 120x40; do $T avanim-live-$$-$s kill-server 2>/dev/null; done; rm -rf "$TMP"' EXIT
	# capture SIZE: the status line's time ($now) and the mouth rows
	# ($TMP/mouth) of the session SIZE, captured together (the pane's
	# last two lines are the status)
	capture() {
		$T avanim-live-$$-"$1" capture-pane -p -e >"$TMP/cap" 2>&1
		rows=$(wc -l <"$TMP/cap")
		now=$(grep -Eo '[0-9]+\.[0-9]+ s  latency' "$TMP/cap" |
			grep -Eo '[0-9]+\.[0-9]+' | head -1)
		head -n $((rows - 2)) "$TMP/cap" >"$TMP/mouth"
	}
	# watch SIZE: capture the view until its time passes 6.5 s (or for
	# 60 s at most), keeping the first capture before the speech (under
	# 1.9 s: it starts at 2 s) as SIZE-neutral, the first in it (2.2
	# to 4.6 s) as SIZE-speech1 and a later one there that differs as
	# SIZE-speech2, and the first after it (from 5.4 s) as SIZE-after.
	watch() {
		until=$(($(date +%s) + 60))
		while [ "$(date +%s)" -lt $until ]; do
			capture "$1"
			[ -n "$now" ] || { sleep 0.02; continue; }
			phase=$(awk -v t="$now" 'BEGIN { p = ""; if (t < 1.9) p = "neutral"; else if (t >= 2.2 && t < 4.6) p = "speech"; else if (t >= 5.4) p = "after"; print p }')
			case $phase in
			neutral|after)
				[ -f "$TMP/$1-$phase" ] || cp "$TMP/mouth" "$TMP/$1-$phase" ;;
			speech)
				if [ ! -f "$TMP/$1-speech1" ]; then
					cp "$TMP/mouth" "$TMP/$1-speech1"
				elif ! cmp -s "$TMP/mouth" "$TMP/$1-speech1"; then
					cp "$TMP/mouth" "$TMP/$1-speech2"
				fi ;;
			esac
			awk -v t="$now" 'BEGIN { exit !(t >= 6.5) }' && break
			sleep 0.02
		done
		for k in neutral speech1 speech2 after; do
			[ -f "$TMP/$1-$k" ] || {
				fail "$1: no capture of the view for $k"
				return 1
			}
		done
	}
	for size in 80x24 120x40; do
		$T avanim-live-$$-$size new-session -d -x "${size%x*}" -y "${size#*x}" \
			"env TERM=tmux-256color $AVANIM -d $DB live --model r67 --input $TMP/padded.wav --pace; exec sleep 600" ||
			skip "tmux cannot start a session here"
		ok=1
		watch $size || ok=0
		$T avanim-live-$$-$size kill-server
		# a capture missed has failed already: nothing to compare
		[ $ok -eq 1 ] || continue
		pass "$size: the mouth moves while the speech plays (two captures differ)"
		cmp -s "$TMP/$size-neutral" "$TMP/$size-speech1" &&
			fail "$size: the speech shows the neutral mouth" ||
			pass "$size: the speech is not the neutral mouth"
		cmp -s "$TMP/$size-neutral" "$TMP/$size-after" &&
			pass "$size: neutral again after the speech" ||
			fail "$size: not neutral after the speech"
		[ "$(grep -c . "$TMP/$size-after")" -eq $((${size#*x} - 2)) ] &&
			pass "$size: the mouth fills the pane above the status" ||
			fail "$size: $(grep -c . "$TMP/$size-after") mouth rows"
	done
fi

finish
