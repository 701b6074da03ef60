#!/bin/sh
# avanim live --phones on takes that end before a frame's middle (a
# stream of a few ms, as --seconds shorter than a frame and the last
# frame of any take end): every frame is made and none is said to come
# before the sound it rests on, in JSON and in the end's line: a latency
# is never below 0; the end's line counts 1 frame and 2 frames in words
# and says when --seconds, not the sound, ended the take. No store: the
# drawn mouth.
. "$top_srcdir/tests/lib.sh"

[ -f /usr/share/pocketsphinx/model/en-us/en-us/mdef ] ||
	skip "pocketsphinx-en-us is not installed"
PY=${PYTHON3_SYSTEM:-python3}
test_wav "$TMP/s.wav" 16000 16000

# nonneg FILE WHAT FRAMES: FILE has FRAMES lines in order, each
# latency_ms at least 0; the end's line says no negative latency either.
nonneg() {
	"$PY" - "$1" "$3" <<'EOF_PY' && pass "$2: $3 frame(s), no latency below 0" ||
import json, sys
rows = [json.loads(l) for l in open(sys.argv[1])]
assert len(rows) == int(sys.argv[2]), len(rows)
assert [r['frame'] for r in rows] == list(range(len(rows)))
bad = [(r['frame'], r['latency_ms']) for r in rows if r['latency_ms'] < 0]
assert not bad, bad
EOF_PY
		fail "$2: $(cut -c1-30,300- "$1" | tail -3)"
	grep -Eq 'latency median [0-9]' "$TMP/err" &&
		pass "$2: the end's line, no latency below 0" ||
		fail "$2: the end's line: $(cat "$TMP/err")"
}

# raw streams of 1 ms (the frame's middle 15.7 ms past the end) and of
# 40 ms (the second frame's middle at 50)
"$PY" -c 'import sys; sys.stdout.buffer.write(open(sys.argv[1], "rb").read()[44:])' \
	"$TMP/s.wav" >"$TMP/s.raw"
for n in 16 640; do
	head -c $((2 * n)) "$TMP/s.raw" >"$TMP/cut.raw"
	av live --phones --input - --raw 16000,s16,1 --out json <"$TMP/cut.raw"
	expect_rc 0 "a raw stream of $n samples"
	nonneg "$TMP/out" "a raw stream of $n samples" $(((n * 30 + 15999) / 16000))
done
# the end's line counts in words: 1 frame, 2 frames
expect_err_line "^avanim: live: the sound ended after 2 frames \(" \
	"2 frames: the sound ended after 2 frames"
head -c 32 "$TMP/s.raw" >"$TMP/cut.raw"
av live --phones --input - --raw 16000,s16,1 --out json <"$TMP/cut.raw"
expect_err_line "^avanim: live: the sound ended after 1 frame \(" \
	"1 frame: the sound ended after 1 frame"
# --seconds shorter than the sound ends the take, and the line says so
av live --phones --input - --raw 16000,s16,1 --out json --seconds 0.04 \
	<"$TMP/s.raw"
expect_rc 0 "--seconds 0.04 of a second's stream"
nonneg "$TMP/out" "--seconds 0.04" 2
expect_err_line "^avanim: live: --seconds 0.04 reached after 2 frames \(0.0 s\)" \
	"--seconds: the line says --seconds ended it, not the sound"
finish
