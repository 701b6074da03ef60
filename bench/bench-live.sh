#!/bin/sh
# bench-live.sh: avanim live on real speech. A run for live use (causal
# features, --lookahead 67) is trained on four LibriVox sentences of
# pocketsphinx-testdata with their phonetic tracks; the fifth is fed
# through a pipe at the pace it was spoken, as raw PCM at the run's
# analysis rate (8 kHz, as the sound card gives it), into live with each
# output (JSON, Y4M into ffmpeg, the terminal view, VMC bundles to a UDP
# receiver on this machine), and once at 16 kHz
# (json16), which live resamples: the time the resampler holds the sound
# is latency too (over the default --max-latency, so it is raised).
# For each:
# the median and 95th percentile of the frames' latency (written less the
# arrival of their last sample, plus the lookahead), the frames dropped,
# the CPU time as a share of one core, and the RMSE of the live track
# against predict on the same sentence imported causally. Goal: median
# at most the lookahead + 15 ms, 95th percentile at most + 30 ms. Then
# memory: 10 minutes of sound piped unpaced into Y4M for a reader that
# never reads; the resident size at 1 minute and at the end.
# Then live --phones (no run: the phones PocketSphinx recognises as the
# sound comes) on the same sentence at its pace, at lookaheads from 0 to
# 240 ms: latency, CPU, and how far the track is from the one the
# recogniser settles on (a lookahead of 1500 ms, past its firm horizon);
# and its memory over 10 minutes of sound, the recogniser's too.
#
# Environment (set by make bench): AVANIM. Prints a table; never fails.

: "${AVANIM:?run through make bench}"
. "$(dirname "$0")/lib.sh"
PY=${PYTHON3_SYSTEM:-python3}
LV=/usr/share/pocketsphinx/test/data/librivox
[ -f "$LV/sense_and_sensibility_01_austen_64kb-0870.wav" ] || {
	echo "skipped: pocketsphinx-testdata is not installed"; exit 0; }
for t in sox ffmpeg; do
	command -v "$t" >/dev/null 2>&1 || { echo "skipped: $t is needed"; exit 0; }
done
bench_tmp
DB="$TMP/s.db"
av() { "$AVANIM" -d "$DB" "$@"; }
av init >/dev/null
f() { echo "$LV/sense_and_sensibility_01_austen_64kb-$1.wav"; }
av import wav "$(f 0880)" "$(f 0890)" "$(f 0920)" --name tr --track phonetic \
	--cmn causal --context 0 >/dev/null &&
av import wav "$(f 0930)" --name va --track phonetic --cmn causal \
	--context 0 >/dev/null &&
# the test sentence at the run's analysis rate (8 kHz), as the sound
# card gives it: no resampler between the sound and the run
sox -R "$(f 0870)" -r 8000 "$TMP/te8.wav"
av import wav "$TMP/te8.wav" --name te --cmn causal --context 0 >/dev/null &&
av train --train tr --valid va --lookahead 67 --name live >/dev/null &&
av predict live --on te -o "$TMP/offline.csv" || {
	echo "could not train the live run"; exit 0; }
sox -R "$(f 0870)" -t raw -e signed -b 16 -c 1 -r 16000 "$TMP/te.raw"
sox -R "$TMP/te8.wav" -t raw -e signed -b 16 -c 1 "$TMP/te8.raw"
secs=$(soxi -D "$(f 0870)")

# pace FILE RATE: raw 16-bit mono at RATE Hz from the file to standard
# output at the pace it would be spoken, 10 ms at a time.
cat >"$TMP/pace.py" <<'EOF'
import os, sys, time
data = open(sys.argv[1], 'rb').read()
rate = int(sys.argv[2]) if len(sys.argv) > 2 else 16000
step, t0, out = rate // 50, time.monotonic(), sys.stdout.buffer
for k in range(0, len(data), step):
    due = t0 + (k + step) / (2 * rate)
    d = due - time.monotonic()
    if d > 0:
        time.sleep(d)
    out.write(data[k:k + step]); out.flush()
EOF

# run KIND [RAW RATE]: live with that output (json16: JSON from the
# 16 kHz sound, resampled live), its JSON (or none) in $TMP/KIND.json,
# its stderr in $TMP/KIND.err, its CPU seconds in $TMP/KIND.cpu.
run() {
	case $1 in
	json*) sink() { cat >"$TMP/$kind.json"; } ;;
	y4m) sink() { ffmpeg -v error -y -f yuv4mpegpipe -i - "$TMP/out.mp4"; } ;;
	term|vmc) sink() { cat >/dev/null; } ;;
	esac
	raw=$TMP/te8.raw rate=8000 bound=
	# the resampler's wait is past the default bound: allow it
	[ "$1" = json16 ] && raw=$TMP/te.raw rate=16000 bound="--max-latency 250"
	# vmc: the bundles to a receiver on this machine, which counts them
	[ "$1" = vmc ] && bound="--to 127.0.0.1:$VMC_PORT"
	# shellcheck disable=SC2086
	"$PY" "$TMP/pace.py" "$raw" $rate | /usr/bin/env time -f "%U %S" \
		-o "$TMP/$1.cpu" "$AVANIM" -d "$DB" live --model live --input - \
		--raw $rate,s16,1 $bound --out "${1%16}" 2>"$TMP/$1.err" | sink
}
# A VMC receiver: the bundles that reach it, counted into $TMP/vmc.count
# when it is stopped.
VMC_PORT=39571
"$PY" -c 'import signal, socket, sys
s = socket.socket(socket.AF_INET, socket.SOCK_DGRAM)
s.bind(("127.0.0.1", int(sys.argv[1])))
n = 0
def stop(*_):
    open(sys.argv[2], "w").write("%d\n" % n)
    sys.exit(0)
signal.signal(signal.SIGTERM, stop)
while True:
    s.recv(65536)
    n += 1' $VMC_PORT "$TMP/vmc.count" &
vmc_recv=$!
printf "%-6s %10s %10s %9s %8s %12s\n" output "median ms" "p95 ms" dropped \
	"CPU %" "RMSE px"
for kind in json y4m term vmc json16; do
	run $kind
	line=$(grep "the sound ended" "$TMP/$kind.err")
	med=$(echo "$line" | sed -n 's/.*median \([0-9.]*\) ms.*/\1/p')
	p95=$(echo "$line" | sed -n 's/.*95% \([0-9.]*\) ms.*/\1/p')
	drop=$(echo "$line" | sed -n 's/.* \([0-9]*\) dropped.*/\1/p')
	cpu=$(awk -v s="$secs" '{ printf "%.1f", 100 * ($1 + $2) / s }' "$TMP/$kind.cpu")
	rmse=-
	[ $kind = json ] && rmse=$("$PY" - "$TMP/json.json" "$TMP/offline.csv" <<'EOF'
import json, math, sys
a = [[json.loads(l)[k] for k in ('w', 'h1', 'h2')] for l in open(sys.argv[1])]
b = [[float(v) for v in l.split(',')] for l in open(sys.argv[2]).read().split('\n')[1:] if l]
if len(a) != len(b):
    print('frames %d/%d' % (len(a), len(b)))
else:
    print('%.2g' % math.sqrt(sum((x - y) ** 2 for r, s in zip(a, b) for x, y in zip(r, s)) / (3 * len(a))))
EOF
)
	printf "%-6s %10s %10s %9s %8s %12s\n" $kind "${med:-?}" "${p95:-?}" \
		"${drop:-?}" "$cpu" "$rmse"
done
kill $vmc_recv 2>/dev/null
wait $vmc_recv 2>/dev/null
echo "(vmc: $(cat "$TMP/vmc.count" 2>/dev/null || echo '?') bundles reached the receiver, a frame each; avanim's end line: $(sed -n 's/.*\(sent [0-9]*.*\)/\1/p' "$TMP/vmc.err" | head -1))"
la=$(sed -n 's/.*lookahead \([0-9]*\) ms.*/\1/p' "$TMP/json.err")
echo "lookahead ${la:-?} ms: goal median <= $((${la:-0} + 15)) ms, p95 <= $((${la:-0} + 30)) ms"
echo "(json16: 16 kHz sound, resampled to the run's 8 kHz as it comes; the time the resampler holds it is in its latency)"

# Memory: 10 minutes of sound (the sentence over and over), unpaced,
# into Y4M for a reader that never reads.
sox -R "$(f 0870)" -t raw -e signed -b 16 -c 1 -r 16000 "$TMP/long.raw" \
	repeat $((600 / ${secs%.*} + 1)) trim 0 600
mkfifo "$TMP/fifo"
exec 3<>"$TMP/fifo"
"$AVANIM" -d "$DB" live --model live --input - --raw 16000,s16,1 \
	--max-latency 250 --out y4m <"$TMP/long.raw" >"$TMP/fifo" \
	2>"$TMP/mem.err" &
pid=$!
rss1= rss= n=0
while kill -0 $pid 2>/dev/null; do
	r=$(awk '/^VmRSS/ { print $2 }' /proc/$pid/status 2>/dev/null)
	[ -n "$r" ] && rss=$r
	# after 2 s: the run loaded, the queue and the pipe full
	n=$((n + 1))
	[ $n -eq 10 ] && rss1=$r
	sleep 0.2
done
wait $pid
exec 3>&-
echo "memory: 600 s of sound, a reader that never reads: RSS ${rss1:-?} KiB after 2 s, ${rss:-?} KiB at the end (goal: grows < 5 MB)"
grep "the sound ended" "$TMP/mem.err"
echo

# --- live --phones -----------------------------------------------------
"$AVANIM" -d "$DB" live --phones --lookahead 1500 --max-latency 1600 \
	--input - --raw 16000,s16,1 --out json <"$TMP/te.raw" >"$TMP/firm.json" \
	2>/dev/null || { echo "live --phones: cannot run"; exit 0; }
printf "%-18s %10s %10s %8s %10s %10s\n" "--phones lookahead" "median ms" \
	"p95 ms" "CPU %" "RMSE px" "same cue"
for la in 0 40 80 120 160 240; do
	"$PY" "$TMP/pace.py" "$TMP/te.raw" | /usr/bin/env time -f "%U %S" \
		-o "$TMP/ph.cpu" "$AVANIM" -d "$DB" live --phones --lookahead $la \
		--max-latency $((la + 20)) --input - --raw 16000,s16,1 --out json \
		>"$TMP/ph.json" 2>"$TMP/ph.err"
	line=$(grep "the sound ended" "$TMP/ph.err")
	med=$(echo "$line" | sed -n 's/.*median \([0-9.]*\) ms.*/\1/p')
	p95=$(echo "$line" | sed -n 's/.*95% \([0-9.]*\) ms.*/\1/p')
	cpu=$(awk -v s="$secs" '{ printf "%.1f", 100 * ($1 + $2) / s }' "$TMP/ph.cpu")
	cmp=$("$PY" - "$TMP/ph.json" "$TMP/firm.json" <<'EOF'
import json, math, sys
a = [json.loads(l) for l in open(sys.argv[1])]
b = [json.loads(l) for l in open(sys.argv[2])]
if len(a) != len(b):
    print('frames %d/%d -' % (len(a), len(b)))
else:
    se = sum((x[k] - y[k]) ** 2 for x, y in zip(a, b) for k in ('w', 'h1', 'h2'))
    same = sum(x['cue'] == y['cue'] for x, y in zip(a, b))
    print('%.2f %.0f%%' % (math.sqrt(se / (3 * len(a))), 100 * same / len(a)))
EOF
)
	# shellcheck disable=SC2086
	printf "%-18s %10s %10s %8s %10s %10s\n" "$la ms" "${med:-?}" \
		"${p95:-?}" "$cpu" $cmp
done
echo "goal as for a run: median <= lookahead + 15 ms, p95 <= lookahead + 30 ms"
"$AVANIM" -d "$DB" live --phones --input - --raw 16000,s16,1 --out json \
	<"$TMP/long.raw" >/dev/null 2>"$TMP/phmem.err" &
pid=$!
rss1= rss= crss1= crss= n=0
while kill -0 $pid 2>/dev/null; do
	r=$(awk '/^VmRSS/ { print $2 }' /proc/$pid/status 2>/dev/null)
	c=$(pgrep -P $pid 2>/dev/null | head -1)
	cr=
	[ -n "$c" ] && cr=$(awk '/^VmRSS/ { print $2 }' /proc/$c/status 2>/dev/null)
	[ -n "$r" ] && rss=$r
	[ -n "$cr" ] && crss=$cr
	n=$((n + 1))
	[ $n -eq 10 ] && rss1=$r && crss1=$cr
	sleep 0.2
done
wait $pid
echo "--phones memory, 600 s of sound unpaced: avanim ${rss1:-?} -> ${rss:-?} KiB, the recogniser ${crss1:-?} -> ${crss:-?} KiB (after 2 s -> at the end)"
grep "the sound ended" "$TMP/phmem.err"
exit 0
