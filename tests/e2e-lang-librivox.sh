#!/bin/sh
# English through eSpeak NG and DTW (--align dtw) against PocketSphinx's
# alignment of the same LibriVox sentence: the word starts agree within
# 50 ms median. The five sentences joined as one take, a pause after
# each, are aligned as each alone: the first word after a join starts
# within 100 ms of its place in its sentence aligned alone, with pauses
# of 0.6 s and of 2 s, the sentences one a line of the transcript or on
# one line, each ending in a point or with nothing between them.
. "$top_srcdir/tests/lib.sh"

L=/usr/share/pocketsphinx/test/data/librivox
PY=${PYTHON3_SYSTEM:-python3}
[ -f "$L/transcription" ] || skip "pocketsphinx-testdata is not installed ($L)"
command -v "$PY" >/dev/null 2>&1 || skip "python3 is needed to read the results"

av init
for id in 0880 0920; do
	W="$L/sense_and_sensibility_01_austen_64kb-$id.wav"
	T=$(grep "($(basename "$W" .wav))\$" "$L/transcription" |
		sed 's/<s>//; s/<\/s>//; s/([^)]*)//; s/^ *//; s/ *$//')
	av import wav "$W" --name "dtw$id" --track phonetic --align dtw --text "$T"
	expect_rc 0 "$id: --align dtw"
	av import wav "$W" --name "ps$id" --track phonetic --text "$T"
	expect_rc 0 "$id: PocketSphinx's alignment"
	"$AVANIM" -d "$DB" show "dtw$id" --json >"$TMP/dtw.json"
	cp "$TMP/dtw.json" "$TMP/dtw$id.json"
	"$AVANIM" -d "$DB" show "ps$id" --json >"$TMP/ps.json"
	m=$("$PY" - "$TMP/dtw.json" "$TMP/ps.json" <<'EOF' 2>"$TMP/merr"
import json, statistics, sys
def starts(path):
    ph = json.load(open(path))['visual_track']['phones']
    out, last = [], None
    for p in ph:
        w = p.get('word')
        if w is not None and w != last:
            out.append((w, p['start']))
        last = w
    return out
a, b = starts(sys.argv[1]), starts(sys.argv[2])
assert [w for w, _ in a] == [w for w, _ in b], (a, b)
print('%.1f' % (1000 * statistics.median(abs(x[1] - y[1]) for x, y in zip(a, b))))
EOF
)
	if [ -n "$m" ] && [ "$(echo "$m < 50" | bc)" = 1 ]; then
		pass "$id: word starts within $m ms median of PocketSphinx's"
	else
		fail "$id: median '$m' ms: $(head -c 400 "$TMP/merr")"
	fi
done

command -v sox >/dev/null 2>&1 || { skip_part "sentences joined as a take (sox is not installed)"; finish; }
sed 's/<s>//; s/<\/s>//; s/([^)]*)//; s/^ *//; s/ *$//' "$L/transcription" >"$TMP/lines.txt"
sed 's/^./\U&/; s/$/./' "$TMP/lines.txt" | tr '\n' ' ' >"$TMP/points.txt"
tr '\n' ' ' <"$TMP/lines.txt" >"$TMP/plain.txt"
for pause in 0.6 2; do
	librivox_take 1 "$pause"
	for t in lines points plain; do
		av import wav "$TMP/cycle.wav" --name "join$pause$t" --track phonetic \
			--align dtw --text-file "$TMP/$t.txt"
		expect_rc 0 "five sentences, $pause s apart ($t): --align dtw"
		"$AVANIM" -d "$DB" show "join$pause$t" --json >"$TMP/join.json"
		m=$("$PY" - "$TMP/join.json" "$TMP/dtw0880.json" "$TMP/dtw0920.json" \
			"$pause" "$L" "$TMP/lines.txt" <<'EOF' 2>"$TMP/merr"
import json, sys, wave
def starts(path):
    ph = json.load(open(path))['visual_track']['phones']
    out, last = [], None
    for p in ph:
        w = p.get('word')
        if w is not None and w != last:
            out.append((w.lower(), p['start']))
        last = w
    return out
def secs(id):
    w = wave.open('%s/sense_and_sensibility_01_austen_64kb-%s.wav' % (sys.argv[5], id))
    return w.getnframes() / w.getframerate()
take, pause = starts(sys.argv[1]), float(sys.argv[4])
lines = open(sys.argv[6]).read().split('\n')
words = dict(zip(['0870', '0880', '0890'], (len(l.split()) for l in lines)))
out = []
for id, alone, before in (('0880', sys.argv[2], ['0870']),
                          ('0920', sys.argv[3], ['0870', '0880', '0890'])):
    a = starts(alone)
    k = sum(words[b] for b in before)
    at = sum(secs(b) + pause for b in before)
    assert take[k][0] == a[0][0], (take[k], a[0])
    d = take[k][1] - at - a[0][1]
    out.append('%s %+.0f ms' % (a[0][0], 1000 * d))
    assert abs(d) < 0.1, ', '.join(out)
print(', '.join(out))
EOF
)
		if [ -n "$m" ]; then
			pass "$pause s apart ($t): the first words after the joins as alone: $m"
		else
			fail "$pause s apart ($t): $(tail -c 400 "$TMP/merr")"
		fi
	done
done
finish
