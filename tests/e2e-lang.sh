#!/bin/sh
# Any language eSpeak NG speaks: a German and a Finnish sentence spoken by
# one eSpeak NG voice and rate are aligned with --lang and another voice
# and rate, and the phonemes start where the speaking voice says they do
# (its own phoneme events), within 40 ms median; every word within 60
# ms after a long pause between two words, with or without a comma
# there; a transcript that does not fit and a word eSpeak NG does not
# say are refused with one line.
. "$top_srcdir/tests/lib.sh"

PY=${PYTHON3_SYSTEM:-python3}
command -v "$PY" >/dev/null 2>&1 || skip "python3 is needed to speak and read"
SAY="$top_srcdir/tests/espeak-say.py"

DE="Der schnelle braune Fuchs springt über den faulen Hund, während die Kinder im Garten spielen."
FI="Hyvää huomenta, tänään on kaunis päivä ja lapset leikkivät järven rannalla."
"$PY" "$SAY" de+f3 140 "$DE" "$TMP/de.wav" "$TMP/de.json" 2>"$TMP/say" ||
	skip "eSpeak NG cannot speak German here: $(head -c 200 "$TMP/say")"
"$PY" "$SAY" fi+m3 130 "$FI" "$TMP/fi.wav" "$TMP/fi.json" 2>"$TMP/say" ||
	skip "eSpeak NG cannot speak Finnish here: $(head -c 200 "$TMP/say")"

# median_ms SET REF.json: the median distance (ms) of the set's phoneme
# starts from the speaking voice's, pauses left out; the phonemes must be
# the same ones in the same order.
median_ms() {
	"$AVANIM" -d "$DB" show "$1" --json >"$TMP/show.json" &&
	"$PY" - "$TMP/show.json" "$2" <<'EOF'
import json, statistics, sys
vt = json.load(open(sys.argv[1]))['visual_track']
assert vt['settings']['aligner'] == 'dtw', vt['settings']
a = [(p['phone'], p['start']) for p in vt['phones'] if not p['phone'].startswith('_')]
b = [(p['phone'], p['start']) for p in json.load(open(sys.argv[2])) if not p['phone'].startswith('_')]
assert [x for x, _ in a] == [x for x, _ in b], 'the phonemes differ'
assert len(a) > 30
print('%.1f' % (1000 * statistics.median(abs(x[1] - y[1]) for x, y in zip(a, b))))
EOF
}

av init
for lang in de fi; do
	if [ $lang = de ]; then text=$DE; else text=$FI; fi
	av import wav "$TMP/$lang.wav" --name "$lang" --track phonetic \
		--lang $lang --text "$text"
	expect_rc 0 "import wav --lang $lang (voice $lang at 175 words a minute)"
	m=$(median_ms "$lang" "$TMP/$lang.json" 2>"$TMP/merr")
	if [ -n "$m" ] && [ "$(echo "$m < 40" | bc)" = 1 ]; then
		pass "$lang: phoneme starts within $m ms median of the speaking voice's"
	else
		fail "$lang: median '$m' ms: $(head -c 400 "$TMP/merr")"
	fi
done

# The track follows the phonemes: the mouth is open more in the Finnish
# vowels than in the pauses, and closed on m and p.
av animate "$TMP/fi.wav" --lang fi --text "$FI" --format cues -o "$TMP/ficues"
expect_rc 0 "animate --lang fi --format cues"
"$PY" - "$TMP/show.json" "$TMP/ficues/track.json" <<'EOF' 2>"$TMP/check" && pass "the Finnish track opens the mouth (h2) in vowels, rests in pauses and closes on m and p" || fail "track: $(head -c 300 "$TMP/check")"
import json, sys
ph = json.load(open(sys.argv[1]))['visual_track']['phones']
fr = json.load(open(sys.argv[2]))['frames']
def mean_h2(names):
    v = [f['h2'] for f in fr for p in ph
         if p['phone'].rstrip(':') in names and p['start'] <= f['t'] < p['end']]
    assert v, names
    return sum(v) / len(v)
vowels, pause, closed = mean_h2({'a', 'A', '&', 'o', 'e'}), mean_h2({'_'}), mean_h2({'m', 'p'})
assert vowels > 3 * max(pause, 1) and closed < vowels / 3, (vowels, pause, closed)
EOF

# animate takes the same options.
av animate "$TMP/de.wav" --lang de --text "$DE" --format cues -o "$TMP/cues"
expect_rc 0 "animate --lang de --format cues"
[ -s "$TMP/cues/cues.tsv" ] && pass "animate wrote the German cues" || fail "no cues.tsv"

# A long pause between two words of a transcript without punctuation,
# where eSpeak NG makes none: the words after it start where they are
# said, as with a comma there, not early in the pause.
if command -v sox >/dev/null 2>&1; then
	P1="Anna stand am Fenster und sah"
	P2="fünf Tauben unter dem Vordach"
	"$PY" "$SAY" de+f3 140 "$P1" "$TMP/p1.wav" "$TMP/p1.json" &&
	"$PY" "$SAY" de+f3 140 "$P2" "$TMP/p2.wav" "$TMP/p2.json" ||
		fail "eSpeak NG could not say the parts"
	sox -n -r "$(soxi -r "$TMP/p1.wav")" -c 1 -b 16 "$TMP/gap.wav" trim 0 1.8
	sox "$TMP/p1.wav" "$TMP/gap.wav" "$TMP/p2.wav" "$TMP/pause.wav"
	n=0
	for t in "$P1 $P2" "$P1, $P2"; do
		n=$((n + 1))
		av import wav "$TMP/pause.wav" --name "pause$n" --track phonetic \
			--lang de --text "$t"
		expect_rc 0 "import --lang de, 1.8 s of silence after 'sah' ('$t')"
		m=$("$AVANIM" -d "$DB" show "pause$n" --json >"$TMP/show.json" &&
		    "$PY" - "$TMP/show.json" "$TMP/p1.json" "$TMP/p2.json" \
		    "$(soxi -D "$TMP/p1.wav")" <<'EOF' 2>"$TMP/merr"
import json, sys
ph = json.load(open(sys.argv[1]))['visual_track']['phones']
a = [p for p in ph if not p['phone'].startswith('_')]
b = [p for p in json.load(open(sys.argv[2])) if not p['phone'].startswith('_')]
b += [dict(p, start=p['start'] + float(sys.argv[4]) + 1.8)
      for p in json.load(open(sys.argv[3])) if not p['phone'].startswith('_')]
assert [p['phone'] for p in a] == [p['phone'] for p in b], 'the phonemes differ'
d = [(abs(a[k]['start'] - b[k]['start']), a[k]['word']) for k in range(len(a))
     if a[k].get('word') is not None and (k == 0 or a[k - 1].get('word') != a[k]['word'])]
worst = max(d)
msg = "%d words, the farthest %.0f ms ('%s')" % (len(d), 1000 * worst[0], worst[1])
assert len(d) == 11 and worst[0] < 0.06, msg
print(msg)
EOF
)
		if [ -n "$m" ]; then
			pass "'$t': every word within 60 ms of the voice's: $m"
		else
			fail "'$t': $(tail -c 300 "$TMP/merr")"
		fi
	done
else
	echo "sox is not installed: the long pause is not checked"
fi

# Refusals: one line, the store as it was.
expect_refused "import: .*de.wav: the transcript does not fit the sound \\(warping cost" \
	"another sentence's transcript" import wav "$TMP/de.wav" --name bad \
	--track phonetic --lang de \
	--text "Heute regnet es in Berlin und morgen scheint vielleicht die Sonne über dem Meer."
expect_refused "import: .*de.wav: eSpeak NG does not say the word" \
	"a word eSpeak NG cannot say" import wav "$TMP/de.wav" --name bad \
	--track phonetic --lang de --text "Der schnelle $(printf '\356\200\200') Fuchs"
av import wav "$TMP/de.wav" --name bad --track phonetic --lang de --align pocketsphinx --text "$DE"
expect_rc 2 "--lang de --align pocketsphinx is a usage error"
av import wav "$TMP/de.wav" --name bad --track phonetic --lang de
expect_rc 2 "--lang without a transcript is a usage error"
finish
