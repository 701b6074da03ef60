#!/bin/sh
# avanim live --out json into a pipe, and the reader's pace: the end
# line counts a frame once the reader has read it, not once it is in the
# pipe. A reader that keeps up shows the run's lookahead; one that takes
# a line every 50 ms, one that stalls and then drains, show the lag they
# really had, as they measure it themselves; one that never reads keeps
# live at most 3 s past the sound, its frames as late as then.
. "$top_srcdir/tests/lib.sh"

need_tools espeak-ng sox
PY=${PYTHON3_SYSTEM:-python3}

# A small run for live use (67 ms of lookahead), the test sentence at
# 8 kHz in $TMP/te8.wav (2.8 s, 84 frames).
small_live_run

# reader.py DELAY STALL: read live's lines one at a time, unbuffered (so
# that what the reader holds is what it has read); after the first line,
# wait until the pipe holds STALL bytes (0: not at all, 10 s at most),
# then take a line every DELAY s. Prints the reader's own median and 95th
# percentile of the lines' latency: a line's latency_ms (as made) plus
# how much later than the first line it was read, past the sound between
# them (frames are made at the sound's pace, the first read at once).
cat >"$TMP/reader.py" <<'EOF'
import fcntl, json, math, struct, sys, termios, time
delay, stall = float(sys.argv[1]), int(sys.argv[2])
f = open(0, 'rb', buffering=0)
rows = []
while True:
    line = f.readline()
    if not line:
        break
    rows.append((time.monotonic(), json.loads(line)))
    if len(rows) == 1 and stall > 0:
        until = time.monotonic() + 10
        while time.monotonic() < until:
            b = fcntl.ioctl(0, termios.FIONREAD, struct.pack('i', 0))
            if struct.unpack('i', b)[0] >= stall:
                break
            time.sleep(0.01)
    elif delay > 0:
        time.sleep(delay)
r0, o0 = rows[0]
lag = sorted(o['latency_ms'] + 1000 * ((r - r0) - (o['time'] - o0['time']))
             for r, o in rows)
n = len(lag)
print('%.1f %.1f' % (lag[math.ceil(0.5 * n) - 1], lag[math.ceil(0.95 * n) - 1]))
EOF

# take DELAY STALL: live on the sentence at its pace into reader.py; sets
# med, p95, la (lookahead) and drop from live's end line, and rmed, rp95
# from the reader's.
take() {
	"$AVANIM" -d "$DB" live --model r67 --input "$TMP/te8.wav" --pace \
		--out json 2>"$TMP/err" | "$PY" "$TMP/reader.py" "$1" "$2" \
		>"$TMP/reader"
	end_line
	read -r rmed rp95 <"$TMP/reader"
}
end_line() {
	med=$(sed -n 's/.*median \([0-9.]*\) ms.*/\1/p' "$TMP/err")
	p95=$(sed -n 's/.*95% \([0-9.]*\) ms.*/\1/p' "$TMP/err")
	la=$(sed -n 's/.*(lookahead \([0-9]*\) ms.*/\1/p' "$TMP/err")
	drop=$(sed -n 's/.* \([0-9]*\) dropped.*/\1/p' "$TMP/err")
}
# near A B: A within 100 ms or 15% of B
near() {
	awk -v a="$1" -v b="$2" 'BEGIN { d = a - b; if (d < 0) d = -d;
		exit !(a != "" && b != "" && (d <= 100 || d <= 0.15 * b)) }'
}

# A reader that keeps up: the latency is the lookahead's, as when live
# writes into a file (a pass of live's loop adds nothing to it).
take 0 0
awk -v m="$med" -v p="$p95" -v l="$la" \
	'BEGIN { exit !(m != "" && m >= l - 1 && p <= l + 33) }' &&
	pass "a reader that keeps up: median $med, 95% $p95 ms (lookahead $la)" ||
	fail "a reader that keeps up: $(cat "$TMP/err")"

# A reader that takes a line every 50 ms, as 30 come a second: its lag
# grows to over a second while all of the take sits in the pipe, and the
# end line says so, as the reader measured it.
take 0.05 0
awk -v r="$rp95" 'BEGIN { exit !(r >= 1000) }' &&
	near "$p95" "$rp95" &&
	pass "a slow reader: 95% $p95 ms, the reader's own $rp95 ms" ||
	fail "a slow reader: 95% ${p95:-none} ms, the reader's ${rp95:-none} ms: $(cat "$TMP/err")"
[ "$drop" = 0 ] && pass "a slow reader: nothing dropped (the pipe held it)" ||
	fail "a slow reader: ${drop:-?} dropped"

# A reader that reads nothing until some 70 lines wait in the pipe
# (over 2 s), then drains it.
take 0 30000
awk -v r="$rp95" 'BEGIN { exit !(r >= 1500) }' &&
	near "$p95" "$rp95" &&
	pass "a reader that stalls, then drains: 95% $p95 ms, the reader's own $rp95 ms" ||
	fail "a reader that stalls: 95% ${p95:-none} ms, the reader's ${rp95:-none} ms: $(cat "$TMP/err")"

# A reader that never reads (the FIFO held open): live waits for it 3 s
# past the sound, no longer, and the frames it left in the pipe are as
# late as then: none dropped, the 95th percentile over 3 s.
mkfifo "$TMP/fifo"
exec 3<>"$TMP/fifo"
t0=$(date +%s.%N)
"$AVANIM" -d "$DB" live --model r67 --input "$TMP/te8.wav" --pace \
	--out json >"$TMP/fifo" 2>"$TMP/err"
rc=$?
t1=$(date +%s.%N)
exec 3>&-
expect_rc 0 "a reader that never reads"
end_line
secs=$(soxi -D "$TMP/te8.wav")
awk -v p="$p95" 'BEGIN { exit !(p != "" && p >= 3000) }' &&
	[ "$drop" = 0 ] &&
	pass "a reader that never reads: 95% $p95 ms, $drop dropped" ||
	fail "a reader that never reads: $(cat "$TMP/err")"
awk -v a="$t0" -v b="$t1" -v s="$secs" \
	'BEGIN { exit !(b - a >= s + 2.9 && b - a <= s + 6) }' &&
	pass "a reader that never reads: live ends 3 s past the sound" ||
	fail "a reader that never reads: live took $(awk -v a="$t0" -v b="$t1" 'BEGIN { print b - a }') s for $secs s of sound"

[ "$failures" -eq 0 ] || exit 1
