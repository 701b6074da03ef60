#!/bin/sh
# bench-phonetic.sh: the phonetic track measured, not assumed.
#
# On the demo corpus's test set, where the true lip track is known (the
# one eSpeak's phonemes give), the RMSE and correlation per dimension
# against the truth of (a) the phonetic track from the sound alone,
# (b) the phonetic track with the transcript aligned, (c) the default
# trained network (the demo's run), and the time each takes per second of
# sound. Target: (b) within 2 px RMS of the true h2.
#
# On real recordings (pocketsphinx-testdata: the TIDIGITS digits and the
# card names), how far the mouth opens (the largest h2 in px of the demo
# mouth) in each word of the transcript, aligned.
#
# Environment (set by make bench): AVANIM. Prints tables; never fails.

: "${AVANIM:?run through make bench}"
PY=${PYTHON3_SYSTEM:-python3}
TMP=$(mktemp -d "${TMPDIR:-/tmp}/avanim-bench.XXXXXX")
trap 'rm -rf "$TMP"' EXIT
DB="$TMP/b.db"

if ! "$AVANIM" -d "$DB" demo -o "$TMP/demo" >"$TMP/log" 2>&1; then
	echo "avanim demo failed: $(tail -1 "$TMP/log")"
	exit 0
fi
# The demo says the digits 1234567890 once a repetition: its test set's
# utterances, ten a repetition.
reps=$("$AVANIM" -d "$DB" show demo/test --json | "$PY" -c 'import json, sys
u = json.load(sys.stdin)["utterances"]
print((u if isinstance(u, int) else len(u)) // 10)')
words=""
for _ in $(seq "${reps:-2}"); do
	words="$words one two three four five six seven eight nine zero"
done

# seconds CMD...: run CMD, print its wall time.
seconds() {
	_s=$(date +%s.%N)
	"$@" >"$TMP/cmd.out" 2>"$TMP/cmd.err" || {
		echo "failed: $(head -1 "$TMP/cmd.err")" >&2
		echo -1
		return 0
	}
	_e=$(date +%s.%N)
	awk -v s="$_s" -v e="$_e" 'BEGIN { printf "%.3f\n", e - s }'
}

t_a=$(seconds "$AVANIM" -d "$DB" animate "$TMP/demo/test.wav" -o "$TMP/a" \
	--model phonetic --format cues)
t_b=$(seconds "$AVANIM" -d "$DB" animate "$TMP/demo/test.wav" -o "$TMP/b" \
	--model phonetic --format cues --text "$words")
t_c=$(seconds "$AVANIM" -d "$DB" predict demo --on demo/test -o "$TMP/c.csv")

"$PY" - "$TMP/demo/test.csv" "$TMP/demo/test.wav" "$t_a" "$t_b" "$t_c" \
    "$TMP/a/track.json" "$TMP/b/track.json" "$TMP/c.csv" <<'EOF'
import csv, json, math, sys, wave

def load_csv(p):
    rows = list(csv.reader(open(p)))
    return [[float(v) for v in r] for r in rows if r and r[0][0] not in 'wh']

def load_json(p):
    try:
        return [[f['w'], f['h1'], f['h2']] for f in json.load(open(p))['frames']]
    except (OSError, ValueError, KeyError):
        return None

truth = load_csv(sys.argv[1])
w = wave.open(sys.argv[2])
secs = w.getnframes() / w.getframerate()
times = [float(t) for t in sys.argv[3:6]]
tracks = [load_json(sys.argv[6]), load_json(sys.argv[7]), load_csv(sys.argv[8])]
names = ['phonetic (sound alone)', 'phonetic + transcript', 'default network (demo run)']
# Speech frames: where the true lips are away from rest.
speech = [i for i, r in enumerate(truth) if max(abs(v) for v in r) > 0.5]

def stats(x, y, idx):
    se = sum((x[i] - y[i]) ** 2 for i in idx) / len(idx)
    mx, my = sum(x[i] for i in idx) / len(idx), sum(y[i] for i in idx) / len(idx)
    sxy = sum((x[i] - mx) * (y[i] - my) for i in idx)
    sxx = sum((x[i] - mx) ** 2 for i in idx)
    syy = sum((y[i] - my) ** 2 for i in idx)
    r = sxy / math.sqrt(sxx * syy) if sxx > 0 and syy > 0 else float('nan')
    return math.sqrt(se), r

print('demo test set: %d frames (%.2f s of sound), %d of them speech;'
      ' px of the drawn mouth' % (len(truth), secs, len(speech)))
print('%-28s %-8s %7s %7s %7s   %6s %6s %6s  %9s' % ('TRACK', 'FRAMES', 'RMSE W', 'H1', 'H2',
      'CORR W', 'H1', 'H2', 'S PER S'))
for name, tr, t in zip(names, tracks, times):
    if tr is None or len(tr) != len(truth):
        print('%-28s failed' % name)
        continue
    for label, idx in (('all', range(len(truth))), ('speech', speech)):
        out = [stats([r[d] for r in tr], [r[d] for r in truth], idx) for d in range(3)]
        print('%-28s %-8s %7.2f %7.2f %7.2f   %6.3f %6.3f %6.3f  %9s' % (
            name if label == 'all' else '', label, out[0][0], out[1][0], out[2][0],
            out[0][1], out[1][1], out[2][1],
            '%.3f' % (t / secs) if label == 'all' and t >= 0 else ''))
zero = [[0, 0, 0]] * len(truth)
out = [stats([r[d] for r in zero], [r[d] for r in truth], range(len(truth))) for d in range(3)]
print('%-28s %-8s %7.2f %7.2f %7.2f' % ('always neutral', 'all', out[0][0], out[1][0], out[2][0]))
print('target: phonetic + transcript within 2 px RMS of the true h2')
EOF
echo

# --- real voices: h2 per word ---------------------------------------
D=/usr/share/pocketsphinx/test/data
if [ ! -f "$D/tidigits/dhd.2934z.raw" ] || ! command -v sox >/dev/null 2>&1; then
	echo "h2 per word: pocketsphinx-testdata or sox is missing"
	exit 0
fi
sox -t raw -r 16000 -e signed -b 16 -c 1 "$D/tidigits/dhd.2934z.raw" "$TMP/dhd.wav"
: >"$TMP/words"
# animate_words NAME WAV TEXT: the aligned words and the track.
animate_words() {
	"$AVANIM" -d "$DB" animate "$2" -o "$TMP/w-$1" --model phonetic \
	    --format cues --text "$3" --name "w-$1" >/dev/null 2>"$TMP/w.err" ||
		{ echo "$2: $(head -1 "$TMP/w.err")"; return 0; }
	"$AVANIM" -d "$DB" show "w-$1" --json >"$TMP/w-$1.json"
	echo "$1 $TMP/w-$1.json $TMP/w-$1/track.json" >>"$TMP/words"
}
animate_words dhd "$TMP/dhd.wav" "two nine three four zero"
while read -r id; do
	text=$(grep "($id)\$" "$D/cards/cards.transcription" | sed 's/<s>//; s/<\/s>//; s/([^)]*)//')
	animate_words "card$id" "$D/cards/$id.wav" "$text"
done <"$D/cards/cards.fileids"
"$PY" - "$TMP/words" <<'EOF'
import json, sys
per = {}
for line in open(sys.argv[1]):
    name, show, track = line.split()
    frames = json.load(open(track))['frames']
    fps = json.load(open(track))['fps']
    spans = []
    for p in json.load(open(show))['visual_track']['phones']:
        if 'word' not in p:
            continue
        if spans and spans[-1][0] == p['word'] and abs(spans[-1][2] - p['start']) < 1e-9:
            spans[-1][2] = p['end']
        else:
            spans.append([p['word'], p['start'], p['end']])
    for word, a, b in spans:
        h2 = [f['h2'] for f in frames[int(a * fps):max(int(b * fps), int(a * fps) + 1)]]
        per.setdefault(word, []).append(max(h2))
print('real voices (TIDIGITS dhd.2934z, cards 001-005), aligned to their transcripts:')
print('%-10s %5s %8s' % ('WORD', 'TIMES', 'MAX H2'))
for word, v in sorted(per.items(), key=lambda kv: -sum(kv[1]) / len(kv[1])):
    print('%-10s %5d %8.2f' % (word, len(v), sum(v) / len(v)))
print('(px of the drawn mouth; the course: "5" and "9" open the mouth most)')
EOF
exit 0
