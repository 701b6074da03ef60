#!/bin/sh
# avanim live --phones on real speech (a LibriVox sentence of
# pocketsphinx-testdata): a JSON line per video frame from a file at its
# pace, the mouth still in the leading silence and moving in the speech,
# each frame at least the lookahead behind the sound; with a lookahead
# past the recogniser's firm horizon the same track from the file at its
# pace, from a raw stream read in other pieces, from a 44.1 kHz copy
# within resampling's reach, and from ALSA capture (a file PCM of the
# test's own); a smaller lookahead refines toward it; --record keeps the
# take, also when the recogniser is killed mid-way; and the refusals each
# in one line.
. "$top_srcdir/tests/lib.sh"

LV=/usr/share/pocketsphinx/test/data/librivox
W="$LV/sense_and_sensibility_01_austen_64kb-0880.wav"
[ -f "$W" ] || skip "pocketsphinx-testdata is not installed ($W)"
[ -f /usr/share/pocketsphinx/model/en-us/en-us/mdef ] ||
	skip "pocketsphinx-en-us is not installed"
command -v sox >/dev/null 2>&1 || skip "sox is needed"
PY=${PYTHON3_SYSTEM:-python3}
sox() { command sox -R "$@"; }
av init
sox "$W" -t raw -e signed -b 16 -c 1 -r 16000 "$TMP/s.raw"


# At its pace, the default lookahead: a line per frame (3 s at 30 fps),
# still before the first word, open in the words, and no frame less
# than the lookahead behind the sound.
"$AVANIM" -d "$DB" live --phones --input "$W" --pace --out json \
	>"$TMP/paced.json" 2>"$TMP/err"
rc=$?
expect_rc 0 "live --phones --pace"
grep -q "lookahead 80 ms" "$TMP/err" &&
	pass "the default lookahead is --max-latency less 20 ms (80)" ||
	fail "end line: $(cat "$TMP/err")"
"$PY" - "$TMP/paced.json" <<'EOF' && pass "90 frames, in order, open in the speech, each >= 80 ms behind the sound" || fail "the paced track"
import json, sys
rows = [json.loads(l) for l in open(sys.argv[1])]
assert len(rows) == 90, len(rows)
assert [r['frame'] for r in rows] == list(range(90))
assert max(r['h2'] for r in rows) > 15, max(r['h2'] for r in rows)
assert len(set(r['cue'] for r in rows)) >= 4
# but the last, made when the sound ends with less than that after them
lat = [r['latency_ms'] for r in rows if r['time'] + 0.5 / 30 + 0.08 < 2.99]
assert min(lat) >= 80, min(lat)
EOF
# The file's clock starts at the first read, as a sound card's capture
# does: the recogniser's start does not make the first frames late.
"$PY" - "$TMP/paced.json" <<'EOF' && pass "the first frames as late as the others" || fail "the first frames late"
import json, sys
lat = [json.loads(l)['latency_ms'] for l in open(sys.argv[1])]
median = sorted(lat)[len(lat) // 2]
assert max(lat[:5]) < median + 50, (lat[:5], median)
EOF

# Past the firm horizon (1 s) and the coarticulation's reach, every
# frame rests on phones the recogniser no longer changes: the same from
# the file at its pace and from a raw stream read in other pieces.
"$AVANIM" -d "$DB" live --phones --lookahead 1500 --max-latency 1600 \
	--input "$W" --pace --out json >"$TMP/firm.json" 2>"$TMP/err"
rc=$?
expect_rc 0 "live --phones --lookahead 1500 --pace"
"$AVANIM" -d "$DB" live --phones --lookahead 1500 --max-latency 1600 \
	--input - --raw 16000,s16,1 --out json <"$TMP/s.raw" \
	>"$TMP/raw.json" 2>"$TMP/err"
rc=$?
expect_rc 0 "live --phones from a raw stream"
within "$TMP/firm.json" "$TMP/raw.json" 1e-9 &&
	pass "paced file and raw stream give the same track" ||
	fail "paced and raw differ: $(tracks "$TMP/firm.json" "$TMP/raw.json")"
# Where there is no store: the phones on the drawn mouth read nothing of
# one and make none; to keep the take they need one.
"$AVANIM" -d "$TMP/none.db" live --phones --lookahead 1500 --max-latency 1600 \
	--input - --raw 16000,s16,1 --out json <"$TMP/s.raw" \
	>"$TMP/nostore.json" 2>"$TMP/err"
rc=$?
expect_rc 0 "live --phones where there is no store"
within "$TMP/firm.json" "$TMP/nostore.json" 1e-9 && [ ! -e "$TMP/none.db" ] &&
	pass "the same track without a store, and none made" ||
	fail "without a store: $(ls "$TMP/none.db" 2>/dev/null) $(tracks "$TMP/firm.json" "$TMP/nostore.json")"
"$AVANIM" -d "$TMP/none.db" live --phones --record take --input - \
	--raw 16000,s16,1 --out none <"$TMP/s.raw" >/dev/null 2>"$TMP/err"
rc=$?
expect_rc 1 "live --phones --record where there is no store"
grep -q "none.db: no store here" "$TMP/err" && [ ! -e "$TMP/none.db" ] &&
	pass "--record asks for a store and makes none" ||
	fail "--record without a store: $(cat "$TMP/err")"
"$PY" - "$TMP/firm.json" <<'EOF' && pass "the mouth is still in the leading silence (0.2 s) and neutral at the end" || fail "the firm track in the silences"
import json, sys
rows = [json.loads(l) for l in open(sys.argv[1])]
assert all(abs(r['h2']) < 1 for r in rows[:6]), rows[:6]
assert abs(rows[-1]['h2']) < 1, rows[-1]
EOF
# a smaller lookahead is a guess the firm track corrects: nearer it the
# longer it waits
"$AVANIM" -d "$DB" live --phones --lookahead 40 --max-latency 60 \
	--input - --raw 16000,s16,1 --out json <"$TMP/s.raw" >"$TMP/l40.json" \
	2>/dev/null
"$AVANIM" -d "$DB" live --phones --lookahead 240 --max-latency 260 \
	--input - --raw 16000,s16,1 --out json <"$TMP/s.raw" >"$TMP/l240.json" \
	2>/dev/null
"$PY" - "$TMP/l40.json" "$TMP/l240.json" "$TMP/raw.json" <<'EOF' && pass "240 ms of lookahead is nearer the firm track than 40 ms" || fail "lookahead does not refine the track"
import json, math, sys
def load(p):
    return [[json.loads(l)[k] for k in ('w', 'h1', 'h2')] for l in open(p)]
a, b, f = (load(p) for p in sys.argv[1:4])
def rmse(x, y):
    return math.sqrt(sum((u - v) ** 2 for r, s in zip(x, y) for u, v in zip(r, s)) / (3 * len(x)))
print('rmse 40 ms %.2f, 240 ms %.2f' % (rmse(a, f), rmse(b, f)))
assert len(a) == len(b) == len(f)
assert rmse(b, f) < 0.5 * rmse(a, f) and rmse(a, f) > 0.5
EOF
# another rate: the recogniser hears it resampled to 16 kHz
sox "$W" -r 44100 "$TMP/s44.wav"
"$AVANIM" -d "$DB" live --phones --lookahead 1500 --max-latency 1600 \
	--input - --out json <"$TMP/s44.wav" >"$TMP/w44.json" 2>"$TMP/err"
rc=$?
expect_rc 0 "live --phones from a 44.1 kHz WAV stream"
"$PY" - "$TMP/w44.json" "$TMP/raw.json" <<'EOF' && pass "a 44.1 kHz copy gives nearly the 16 kHz track" || fail "44.1 kHz differs"
import json, math, sys
def load(p):
    return [[json.loads(l)[k] for k in ('w', 'h1', 'h2')] for l in open(p)]
a, b = load(sys.argv[1]), load(sys.argv[2])
assert len(a) == len(b), (len(a), len(b))
same = sum(json.loads(x)['cue'] == json.loads(y)['cue'] for x, y in zip(open(sys.argv[1]), open(sys.argv[2])))
print('same cue in %d of %d frames' % (same, len(a)))
assert same >= 0.8 * len(a)
EOF
# the bound counts what the recogniser's resampler holds: the default
# lookahead from 44.1 kHz is shorter than from 16 kHz, and a bound that
# 16 kHz sound meets is refused for it, in one line that says why
"$AVANIM" -d "$DB" live --phones --input - --out json <"$TMP/s44.wav" \
	>/dev/null 2>"$TMP/err"
la=$(sed -n 's/.*(lookahead \([0-9]*\) ms).*/\1/p' "$TMP/err")
[ -n "$la" ] && [ "$la" -lt 80 ] &&
	pass "from 44.1 kHz the default lookahead leaves room for the resampler ($la ms)" ||
	fail "the default lookahead from 44.1 kHz: $(tail -1 "$TMP/err")"
av live --phones --input - --raw 44100,s16,1 --max-latency 30 --out json \
	</dev/null
expect_rc 1 "a bound the resampler's wait does not fit"
expect_err_line "--phones: 0 ms of sound past each frame, 20 ms for the recogniser and the pieces of sound, [0-9]+ ms in the resampler from 44100 Hz are over --max-latency 30 ms" \
	"it says what the resampler holds"
av live --phones --input - --raw 16000,s16,1 --max-latency 30 --out json \
	<"$TMP/s.raw"
expect_rc 0 "the same bound at 16 kHz is taken"
grep -q "(lookahead 10 ms)" "$TMP/err" &&
	pass "with 10 ms of lookahead" || fail "at 16 kHz: $(tail -1 "$TMP/err")"

# ALSA without a sound card: a file PCM whose capture reads the raw
# speech, at the recogniser's 16 kHz.
if [ -f /usr/share/alsa/alsa.conf ]; then
	cat >"$TMP/asound.conf" <<EOF
pcm.avanimphones {
	type file
	slave.pcm "null"
	file "/dev/null"
	infile "$TMP/s.raw"
	format "raw"
}
EOF
	secs=$(awk -v b="$(wc -c <"$TMP/s.raw")" 'BEGIN { printf "%.6f", b / 2 / 16000 }')
	ALSA_CONFIG_PATH="/usr/share/alsa/alsa.conf:$TMP/asound.conf" \
		"$AVANIM" -d "$DB" live --phones --lookahead 1500 \
		--max-latency 1600 --input alsa:avanimphones --seconds "$secs" \
		--out json >"$TMP/alsa.json" 2>"$TMP/err"
	rc=$?
	if grep -q "libasound2" "$TMP/err"; then
		skip_part "ALSA capture (avanim built without libasound)"
	else
		expect_rc 0 "live --phones --input alsa:avanimphones"
		within "$TMP/alsa.json" "$TMP/raw.json" 1e-9 &&
			pass "ALSA capture gives the stream's track" ||
			fail "ALSA and stream differ: $(tracks "$TMP/alsa.json" "$TMP/raw.json")"
	fi
else
	skip_part "ALSA capture (no /usr/share/alsa/alsa.conf)"
fi

# --record: the take is a set of its frames, sound and live track.
"$AVANIM" -d "$DB" live --phones --input - --raw 16000,s16,1 --out none \
	--record take <"$TMP/s.raw" 2>"$TMP/err"
rc=$?
expect_rc 0 "live --phones --record take"
av show take --json
"$PY" - "$TMP/out" <<'EOF' && pass "the take is stored: 90 frames, causal features, the phones named" || fail "the stored take: $(head -c 300 "$TMP/out")"
import json, sys
d = json.load(open(sys.argv[1]))
assert d['frames'] == 90, d['frames']
assert 'cmn=causal' in d['frontend'], d['frontend']
assert 'phones PocketSphinx recognised live' in d['provenance'], d['provenance']
EOF

# The recogniser killed mid-take: one line, exit 1, and the take kept as
# far as it had come.
if command -v pgrep >/dev/null 2>&1; then
	"$AVANIM" -d "$DB" live --phones --input "$LV/sense_and_sensibility_01_austen_64kb-0870.wav" \
		--pace --out none --record cut 2>"$TMP/cut.err" &
	pid=$!
	child=
	until=$(($(date +%s) + 60))
	# the take is written once a second: wait for its first write
	while [ "$(date +%s)" -lt $until ]; do
		child=$(pgrep -P $pid | head -1)
		"$AVANIM" -d "$DB" show cut >/dev/null 2>&1 && [ -n "$child" ] && break
		sleep 0.1
	done
	[ -n "$child" ] && kill -9 "$child"
	wait $pid
	rc=$?
	[ $rc -eq 1 ] && pass "a recogniser killed ends the take (exit 1)" ||
		fail "exit $rc after the recogniser was killed"
	[ "$(wc -l <"$TMP/cut.err")" -eq 1 ] &&
		grep -q "the recogniser stopped" "$TMP/cut.err" &&
		pass "one line says the recogniser stopped" ||
		fail "stderr: $(cat "$TMP/cut.err")"
	av show cut --json
	"$PY" - "$TMP/out" <<'EOF' && pass "the take is kept as far as it had come" || fail "the cut take: $(head -c 200 "$TMP/out")"
import json, sys
d = json.load(open(sys.argv[1]))
assert 0 < d['frames'] < 213, d['frames']
EOF
else
	skip_part "the recogniser killed mid-take (no pgrep: install procps)"
fi

# Refusals, one line each.
av live --phones --model take --input - --out json </dev/null
expect_rc 2 "--phones with --model"
av live --phones --lookahead 200 --input - --out json </dev/null
expect_rc 1 "a lookahead over --max-latency"
expect_err_line "200 ms of sound past each frame.*over --max-latency 100 ms" \
	"a lookahead over --max-latency: one line"
av live --phones --ps-model "$TMP/nomodel" --input - --raw 16000,s16,1 \
	--out json <"$TMP/s.raw"
expect_rc 1 "a folder that is not a PocketSphinx model"
expect_err_line "nomodel: not a PocketSphinx model" \
	"a missing model: one line naming the folder"
av live --lookahead 50 --model take --input - --out json </dev/null
expect_rc 2 "--lookahead without --phones"
finish
