#!/bin/sh
# The transcript's words are aligned by any of the dictionary's
# pronunciations, the sound choosing: on a LibriVox sentence every word's
# phones are one of its pronunciations in cmudict-en-us.dict, and where
# the reader says "was" with its weak vowel (W AH Z, the dictionary's
# second) the aligner takes that one, not the first (W AA Z).
. "$top_srcdir/tests/lib.sh"

L=/usr/share/pocketsphinx/test/data/librivox
DICT=/usr/share/pocketsphinx/model/en-us/cmudict-en-us.dict
PY=${PYTHON3_SYSTEM:-python3}
[ -f "$L/transcription" ] || skip "pocketsphinx-testdata is not installed ($L)"
[ -f "$DICT" ] || skip "pocketsphinx-en-us is not installed ($DICT)"
command -v "$PY" >/dev/null 2>&1 || skip "python3 is needed to read the results"

av init
W="$L/sense_and_sensibility_01_austen_64kb-0880.wav"
av import wav "$W" --name s --track phonetic \
    --text "he was not an ill disposed young man"
expect_rc 0 "the sentence aligned to its transcript"
"$AVANIM" -d "$DB" show s --json >"$TMP/s.json"
"$PY" - "$TMP/s.json" "$DICT" >"$TMP/prons" 2>"$TMP/err" <<'PY'
import json, re, sys
prons = {}
for line in open(sys.argv[2]):
    f = line.split()
    if f:
        prons.setdefault(re.sub(r'\(\d+\)$', '', f[0]), []).append(' '.join(f[1:]))
words, last = [], None
for p in json.load(open(sys.argv[1]))['visual_track']['phones']:
    w = p.get('word')
    if w is None:
        last = None
        continue
    if w != last:
        words.append([w, []])
    words[-1][1].append(p['phone'])
    last = w
for w, ph in words:
    got = ' '.join(ph)
    k = prons[w].index(got) + 1 if got in prons[w] else 0
    print('%s %d %s' % (w, k, got))
PY
[ -s "$TMP/prons" ] || fail "no words read: $(head -c 300 "$TMP/err")"
bad=$(awk '$2 == 0' "$TMP/prons")
[ -z "$bad" ] && pass "every word's phones are one of its pronunciations" ||
	fail "not in the dictionary: $bad"
[ "$(awk '{print $1}' "$TMP/prons" | tr '\n' ' ')" = \
    "he was not an ill disposed young man " ] &&
	pass "the words in order" || fail "words: $(tr '\n' ';' <"$TMP/prons")"
grep -q '^was 2 W AH Z$' "$TMP/prons" &&
	pass "\"was\" by its weak form, the dictionary's second" ||
	fail "\"was\": $(grep '^was ' "$TMP/prons")"
finish
