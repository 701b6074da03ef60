#!/bin/sh
# bench-lang.sh: how close --lang's word starts come, and which wrong
# transcripts it refuses (the figures of avanim-animate(1)).
#
# Ten languages (de es fr fi ru el ar hi cmn ja), a sentence of 7 to 14
# words each, said by eSpeak NG with another voice and rate than the
# aligner's (tests/espeak-say.py, which keeps the speaking voice's own
# phoneme events). Each sentence is aligned (avanim import wav --track
# phonetic --lang L --text-file T) as said, at 8 kHz, in stereo, with
# 0.7 s of silence around and with white noise 20 dB under the speech;
# each word's start is compared with where the speaking voice starts
# it: the median per variant, the highest of the five and the largest
# distance of any word, in ms.
#
# Then the wrong transcripts: per language the first half of the words,
# the sentence with a second one after it, and the second sentence
# alone, on the sound as said; which are refused and why. And the
# LibriVox English sentences of pocketsphinx-testdata (--align dtw),
# each with its own transcript and with each other one's.
#
# Environment (set by make bench): AVANIM, top_srcdir. Prints tables;
# never fails.

: "${AVANIM:?run through make bench}"
: "${top_srcdir:=$(dirname "$0")/..}"
PY=${PYTHON3_SYSTEM:-python3}
SAY="$top_srcdir/tests/espeak-say.py"
. "$top_srcdir/bench/lib.sh"
bench_tmp
DB="$TMP/b.db"
if ! command -v sox >/dev/null 2>&1; then
	echo "skipped: sox is not installed"
	exit 0
fi
"$AVANIM" -d "$DB" init >/dev/null 2>&1 || { echo "could not make a store"; exit 0; }

# LANG VOICE RATE SENTENCE SECOND-SENTENCE, one a line, tab-separated.
cat >"$TMP/sentences" <<'EOF'
de	de+f3	140	Heute regnet es in Berlin und morgen scheint vielleicht die Sonne über dem Meer.	Der schnelle braune Fuchs springt über den faulen Hund, während die Kinder im Garten spielen.
es	es+m3	150	¿Dónde está la estación? El tren sale a las 8 y cuarto.	Mi hermana trabaja en Madrid y viene a casa cada domingo.
fr	fr+f2	140	Le petit chat dort sur le canapé pendant que la pluie tombe.	Demain matin, nous partirons à la montagne avec nos amis.
fi	fi+m3	130	Hyvää huomenta, tänään on kaunis päivä ja lapset leikkivät järven rannalla.	Kissa nukkuu sohvalla, kun sade ropisee ikkunaan koko pitkän illan.
ru	ru+f3	140	Сегодня утром мы пошли в парк и долго гуляли у реки.	Мой брат работает врачом в большой больнице в центре города.
el	el+m3	140	Καλημέρα, πώς είσαι σήμερα; Ο καιρός είναι πολύ ωραίος.	Τα παιδιά παίζουν στον κήπο ενώ η μητέρα μαγειρεύει το φαγητό.
ar	ar+m3	130	مرحبا، كيف حالك اليوم؟ الطقس جميل جدا في المدينة.	ذهب الولد إلى المدرسة صباحا مع أخيه الصغير.
hi	hi+f3	140	आज मौसम अच्छा है और बच्चे बगीचे में खेल रहे हैं।	मेरा भाई दिल्ली के एक बड़े अस्पताल में काम करता है।
cmn	cmn+f3	140	我们今天去公园散步。	明天早上他要坐火车回家。
ja	ja+m3	140	きょうは あさから あめが ふって いて とても さむい です。	わたしの あには まいにち はやく でんしゃで かいしゃに いきます。
EOF

# align_one NAME WAV LANG TEXTFILE: align; print the refusal's line, or
# nothing and the set's JSON in $TMP/NAME.json when it is taken.
align_one() {
	if "$AVANIM" -d "$DB" import wav "$2" --name "$1" --track phonetic \
	    --lang "$3" --text-file "$4" >/dev/null 2>"$TMP/err"; then
		"$AVANIM" -d "$DB" show "$1" --json >"$TMP/$1.json"
	else
		grep -v 'warning:' "$TMP/err" | head -1
		[ -s "$TMP/err" ] || echo "refused"
	fi
}

: >"$TMP/runs"
: >"$TMP/wrong"
tab=$(printf '\t')
while IFS="$tab" read -r lang voice rate text second; do
	"$PY" "$SAY" "$voice" "$rate" "$text" "$TMP/$lang.wav" "$TMP/$lang.ref" 2>"$TMP/say" || {
		echo "$lang: eSpeak NG cannot say it: $(head -c 200 "$TMP/say")"
		continue
	}
	printf '%s\n' "$text" >"$TMP/$lang.txt"
	sox "$TMP/$lang.wav" -r 8000 "$TMP/$lang-8k.wav"
	sox "$TMP/$lang.wav" -c 2 "$TMP/$lang-stereo.wav"
	sox "$TMP/$lang.wav" "$TMP/$lang-pad.wav" pad 0.7 0.7
	"$PY" - "$TMP/$lang.wav" "$TMP/$lang-noise.wav" <<'EOF'
import math, random, struct, sys, wave
w = wave.open(sys.argv[1])
n, hz = w.getnframes(), w.getframerate()
x = struct.unpack('<%dh' % n, w.readframes(n))
rms = math.sqrt(sum(v * v for v in x) / n)
rng = random.Random(1)
sd = rms / 10  # 20 dB under the speech's RMS
y = [max(-32768, min(32767, int(round(v + rng.gauss(0, sd))))) for v in x]
o = wave.open(sys.argv[2], 'wb')
o.setnchannels(1); o.setsampwidth(2); o.setframerate(hz)
o.writeframes(struct.pack('<%dh' % n, *y))
o.close()
EOF
	for v in said 8k stereo pad noise; do
		case $v in said) f=$lang.wav ;; *) f=$lang-$v.wav ;; esac
		off=0
		[ $v = pad ] && off=0.7
		r=$(align_one "$lang-$v" "$TMP/$f" "$lang" "$TMP/$lang.txt")
		printf '%s\t%s\t%s\t%s\t%s\n' "$lang" "$v" "$off" "$TMP/$lang-$v.json" "$r" >>"$TMP/runs"
	done
	# The wrong transcripts, on the sound as said.
	"$PY" - "$lang" "$text" "$second" "$TMP/$lang" <<'EOF'
import sys
lang, text, second, base = sys.argv[1:5]
if lang == 'cmn':
    chars = [c for c in text if '\u4e00' <= c <= '\u9fff']
    half = ''.join(chars[:len(chars) // 2]) + '。'
else:
    words = text.split()
    half = ' '.join(words[:len(words) // 2])
for name, t in (('half', half), ('added', text + ' ' + second), ('other', second)):
    open('%s-%s.txt' % (base, name), 'w').write(t + '\n')
EOF
	for k in half added other; do
		r=$(align_one "$lang-$k" "$TMP/$lang.wav" "$lang" "$TMP/$lang-$k.txt")
		printf '%s\t%s\t%s\n' "$lang" "$k" "${r:-taken}" >>"$TMP/wrong"
	done
done <"$TMP/sentences"

"$PY" - "$TMP/runs" "$TMP" <<'EOF'
import json, statistics, sys
runs = [l.rstrip('\n').split('\t') for l in open(sys.argv[1])]
tmp = sys.argv[2]
variants = ['said', '8k', 'stereo', 'pad', 'noise']

def starts(phones):
    """Indices (among the phones that are not pauses) where a word starts."""
    out, last = [], None
    for k, p in enumerate(phones):
        w = p.get('word')
        if w is not None and w != last:
            out.append(k)
        last = w
    return out

print('word starts against the speaking voice\'s (ms): the median per variant,')
print('the highest median and the largest distance of any word')
print('%-4s %5s  %6s %6s %6s %6s %6s  %6s %7s' % ('LANG', 'WORDS', 'SAID', '8K',
      'STEREO', 'PAD', 'NOISE', 'MEDIAN', 'LARGEST'))
per, taken = {}, 0
for lang, v, off, js, refusal in runs:
    d = per.setdefault(lang, {})
    if refusal:
        d[v] = 'refused'
        continue
    taken += 1
    try:
        a = [p for p in json.load(open(js))['visual_track']['phones']
             if not p['phone'].startswith('_')]
        # eSpeak NG's language switches, (en) and back, are no phones.
        b = [p for p in json.load(open('%s/%s.ref' % (tmp, lang)))
             if not p['phone'].startswith(('_', '('))]
    except (OSError, ValueError, KeyError) as e:
        d[v] = 'failed'
        continue
    if [p['phone'] for p in a] != [p['phone'] for p in b]:
        d[v] = 'phones differ'
        continue
    d[v] = [abs(a[k]['start'] - float(off) - b[k]['start']) * 1000 for k in starts(a)]
for lang, d in per.items():
    cells, meds, worst, n = [], [], 0.0, 0
    for v in variants:
        x = d.get(v)
        if isinstance(x, list) and x:
            m = statistics.median(x)
            meds.append(m)
            worst = max(worst, max(x))
            n = len(x)
            cells.append('%6.0f' % m)
        else:
            cells.append('%6s' % (x or '-')[:6])
    if len(meds) == len(variants):
        tail = '%6.0f %7.0f' % (max(meds), worst)
    else:
        tail = '%6s %7s' % ('-', '-')
    print('%-4s %5d  %s  %s' % (lang, n, ' '.join(cells), tail))
refused = [(l, v, r) for l, v, _, _, r in runs if r]
print('right transcripts: %d of %d refused' % (len(refused), len(runs)))
for l, v, r in refused:
    print('  %s %s: %s' % (l, v, r))
EOF

echo
"$PY" - "$TMP/wrong" <<'EOF'
import re, sys
rows = [l.rstrip('\n').split('\t') for l in open(sys.argv[1])]
names = {'half': 'the first half of the words',
         'added': 'the sentence with another after it',
         'other': 'another sentence'}
def why(r):
    if r == 'taken':
        return 'TAKEN'
    if 'warping cost' in r:
        return 'refused: cost'
    if 'would take' in r:
        return 'refused: ' + re.sub(r".*: ('[^']*') would take.*", r'\1 squeezed', r)
    if 'are words missing' in r:
        return 'refused: words missing'
    return 'refused: ' + r[-60:]
print('wrong transcripts on the sound as said:')
print('%-4s  %-26s %-26s %-26s' % ('LANG', 'FIRST HALF', 'WITH ANOTHER AFTER', 'ANOTHER SENTENCE'))
by = {}
for lang, k, r in rows:
    by.setdefault(lang, {})[k] = why(r)
for lang, d in by.items():
    print('%-4s  %-26s %-26s %-26s' % (lang, d.get('half', '-')[:26],
          d.get('added', '-')[:26], d.get('other', '-')[:26]))
n = sum(1 for _, _, r in rows if r != 'taken')
print('%d of %d wrong transcripts refused' % (n, len(rows)))
EOF

# --- LibriVox: English, --align dtw ----------------------------------
L=/usr/share/pocketsphinx/test/data/librivox
echo
if [ ! -f "$L/transcription" ]; then
	echo "LibriVox: pocketsphinx-testdata is not installed ($L)"
	exit 0
fi
ids=$(sed 's/.*64kb-\([0-9]*\))$/\1/' "$L/transcription")
for id in $ids; do
	grep "64kb-$id)\$" "$L/transcription" |
		sed 's/<s>//; s/<\/s>//; s/([^)]*)//; s/^ *//; s/ *$//' >"$TMP/lv$id.txt"
done
own=0 own_ref="" other=0 n=0 passed=""
for id in $ids; do
	for t in $ids; do
		if "$AVANIM" -d "$DB" import wav "$L/sense_and_sensibility_01_austen_64kb-$id.wav" \
		    --name "lv$id-$t" --track phonetic --align dtw \
		    --text-file "$TMP/lv$t.txt" >/dev/null 2>&1; then
			ok=1
		else
			ok=0
		fi
		if [ "$id" = "$t" ]; then
			[ $ok = 1 ] || own_ref="$own_ref $id"
			own=$((own + 1 - ok))
		else
			n=$((n + 1))
			if [ $ok = 0 ]; then other=$((other + 1)); else passed="$passed $id+$t"; fi
		fi
	done
done
echo "LibriVox (--align dtw): $own of 5 with their own transcripts refused${own_ref:+ (}${own_ref# }${own_ref:+)};"
echo "$other of $n with another's transcript refused${passed:+; passed (sound+words):}$passed"
exit 0
