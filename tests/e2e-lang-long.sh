#!/bin/sh
# A long take under --lang: nearly three minutes of German, spoken by
# one eSpeak NG voice and rate, is aligned with --lang de (another
# voice and rate) without refusal, every word starting where the
# speaking voice says it does (its own phoneme events) within 150 ms,
# 20 ms median, the last word within 40 ms; a transcript missing a
# sentence, or with its sentences in another order, is refused; and the
# take is aligned in bounded memory, under an address-space limit the
# whole take's warp (some 1 GB) would pass.
. "$top_srcdir/tests/lib.sh"

PY=${PYTHON3_SYSTEM:-python3}
command -v "$PY" >/dev/null 2>&1 || skip "python3 is needed to speak and read"
SAY="$top_srcdir/tests/espeak-say.py"

cat >"$TMP/de.txt" <<'TEXT'
Der Morgen begann mit leichtem Regen über den Dächern der alten Stadt. Anna stand am Fenster und sah den Tauben zu, die sich unter dem Vordach drängten. Ihr Bruder hatte versprochen, um acht Uhr mit dem Wagen zu kommen. Doch die Uhr zeigte schon halb neun, und von ihm war nichts zu sehen. Sie kochte sich einen zweiten Kaffee und setzte sich an den Küchentisch. Auf dem Tisch lag ein Brief ihrer Großmutter, den sie seit Tagen nicht geöffnet hatte. Die Handschrift war zittrig, aber noch immer schön und gleichmäßig. Endlich klingelte das Telefon, und ihr Bruder entschuldigte sich für die Verspätung. Auf der Autobahn habe es einen Unfall gegeben, sagte er, alles stehe still. Anna lachte und meinte, sie habe ohnehin noch nicht gepackt. Sie legte auf und holte den großen Koffer vom Schrank im Flur. Hinein kamen warme Pullover, zwei Bücher und eine Dose mit selbstgebackenen Keksen. Der Weg ins Dorf ihrer Kindheit dauerte fast vier Stunden. Sie fuhren durch Wälder, über Brücken und an stillen Seen vorbei. Unterwegs hielten sie an einer kleinen Raststätte, wo es frische Brezeln gab. Ihr Bruder erzählte von seiner neuen Arbeit in einer Werkstatt für Fahrräder. Er reparierte dort alte Rennräder, die manche Leute seit Jahrzehnten besaßen. Am Nachmittag erreichten sie endlich das Haus mit dem roten Dach. Die Großmutter wartete schon auf der Bank vor der Tür. Sie trug ihre blaue Schürze und hatte einen Korb mit Äpfeln auf dem Schoß. Die Umarmung war lang, und niemand sagte zunächst ein Wort. Drinnen roch es nach Zimt, nach Holz und nach gebratenen Zwiebeln. Auf dem Herd stand ein Topf mit Suppe, die schon seit dem Mittag köchelte. Nach dem Essen gingen sie zusammen in den Garten hinter dem Haus. Die Beete waren ordentlich, obwohl die Großmutter schon über neunzig Jahre alt war. Sie zeigte ihnen die Kürbisse, die Bohnen und einen Strauch voller Johannisbeeren. Am Abend saßen alle am Ofen und hörten alte Geschichten aus dem Krieg. Der Großvater war Lehrer gewesen und hatte den Kindern des Dorfes das Lesen beigebracht. Viele von ihnen kamen noch heute zu Besuch und brachten Blumen mit. Als es dunkel wurde, zündete Anna die Kerzen auf dem Fensterbrett an. Draußen bellte ein Hund, und in der Ferne fuhr ein letzter Zug vorüber. Die Großmutter öffnete endlich den Brief und las ihn laut vor. Darin stand, dass sie das Haus ihren beiden Enkeln schenken wolle. Anna und ihr Bruder sahen sich an und wussten nicht, was sie sagen sollten. Schließlich nahm der Bruder die Hand der alten Frau und bedankte sich leise. In dieser Nacht schlief Anna so ruhig wie seit vielen Jahren nicht mehr.
TEXT
"$PY" "$SAY" de+f3 150 "$(cat "$TMP/de.txt")" "$TMP/de.wav" "$TMP/de.json" 2>"$TMP/say" ||
	skip "eSpeak NG cannot speak German here: $(head -c 200 "$TMP/say")"

# check SET: the set's word starts against the voice's; prints what it
# measured, fails past the bounds.
check() {
	"$AVANIM" -d "$DB" show "$1" --json >"$TMP/show.json" &&
	"$PY" - "$TMP/show.json" "$TMP/de.json" <<'PYEOF'
import json, statistics, sys
vt = json.load(open(sys.argv[1]))['visual_track']
assert vt['settings']['aligner'] == 'dtw', vt['settings']
assert vt['settings']['warp_band'] == 30, vt['settings']
a = [p for p in vt['phones'] if not p['phone'].startswith('_')]
b = [p for p in json.load(open(sys.argv[2])) if not p['phone'].startswith('_')]
assert [p['phone'] for p in a] == [p['phone'] for p in b], 'the phonemes differ'
assert b[-1]['start'] > 150, 'the take is %.0f s' % b[-1]['start']
starts = [k for k, p in enumerate(a) if p.get('word') is not None and
          (k == 0 or a[k - 1].get('word') != p['word'])]
assert len(starts) > 400, len(starts)
d = [abs(a[k]['start'] - b[k]['start']) for k in starts]
worst = max(range(len(d)), key=lambda i: d[i])
msg = '%d words over %.0f s: median %.0f ms, the most %.0f ms (%s), the last %.0f ms' % (
    len(d), b[-1]['start'], 1000 * statistics.median(d), 1000 * d[worst],
    a[starts[worst]]['word'], 1000 * d[-1])
assert statistics.median(d) < 0.02 and d[worst] < 0.15 and d[-1] < 0.04, msg
print(msg)
PYEOF
}

av init
av import wav "$TMP/de.wav" --name de --track phonetic --lang de --text-file "$TMP/de.txt"
expect_rc 0 "import --lang de of a take of nearly three minutes"
m=$(check de 2>"$TMP/check") && pass "de: word starts where the voice says them: $m" ||
	fail "de: $(tail -c 300 "$TMP/check")"

# A transcript with a sentence of the middle left out is refused naming
# the word before the gap or the one after it; the sentences in another order, by the cost.
"$PY" - "$TMP/de.txt" "$TMP/miss.txt" "$TMP/shuf.txt" <<'PYEOF'
import random, re, sys
s = re.split(r'(?<=\.) ', open(sys.argv[1]).read().strip())
assert len(s) == 36 and s[17].startswith('Am Nachmittag'), s[17]
open(sys.argv[2], 'w').write(' '.join(s[:17] + s[18:]))
random.Random(1).shuffle(s)
open(sys.argv[3], 'w').write(' '.join(s))
PYEOF
expect_refused "import: .*de.wav: the transcript does not fit the sound: .*'(Jahrzehnten|Großmutter)'.*: are words missing from the transcript\\?" \
	"a sentence of the middle missing" import wav "$TMP/de.wav" --name miss \
	--track phonetic --lang de --text-file "$TMP/miss.txt"
expect_refused "import: .*de.wav: the transcript does not fit the sound \\(warping cost" \
	"the sentences in another order" import wav "$TMP/de.wav" --name shuf \
	--track phonetic --lang de --text-file "$TMP/shuf.txt"

if [ "${AVANIM_SANITIZED:-no}" = no ]; then
	(ulimit -v 400000; exec "$AVANIM" -d "$DB" import wav "$TMP/de.wav" --name small \
		--track phonetic --lang de --text-file "$TMP/de.txt") >"$TMP/out" 2>"$TMP/err"
	rc=$?
	expect_rc 0 "the same under ulimit -v 400000"
	m=$(check small 2>"$TMP/check") && pass "small: the same words: $m" ||
		fail "small: $(tail -c 300 "$TMP/check")"
else
	echo "this build uses the sanitizers, which cannot run under ulimit -v"
fi
finish
