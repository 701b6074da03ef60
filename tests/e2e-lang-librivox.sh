#!/bin/sh
# English through eSpeak NG and DTW (--align dtw) against PocketSphinx's
# alignment of the same LibriVox sentence: the word starts agree within
# 50 ms median.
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
finish
