#!/bin/sh
# Transcripts as people type them in other languages and scripts: the
# words of the track are the words as typed, without the punctuation
# around them (Spanish, French, Arabic, Hindi, Chinese marks among
# them); Chinese is a word a character; a number eSpeak NG says as
# several words starts where its first one does; eSpeak NG's phoneme
# names with quotes and backslashes keep the JSON whole; kanji under
# --lang ja, an unknown --lang and files in three scripts under one
# --lang are refused with one line; every
# language 'espeak-ng --voices' lists is taken.
. "$top_srcdir/tests/lib.sh"

PY=${PYTHON3_SYSTEM:-python3}
command -v "$PY" >/dev/null 2>&1 || skip "python3 is needed to speak and read"
SAY="$top_srcdir/tests/espeak-say.py"

# say NAME VOICE RATE TEXT: $TMP/NAME.wav and the voice's phonemes in
# $TMP/NAME.json, or skip naming the voice.
say() {
	"$PY" "$SAY" "$2" "$3" "$4" "$TMP/$1.wav" "$TMP/$1.json" 2>"$TMP/say" ||
		skip "eSpeak NG has no voice $2 here: $(head -c 200 "$TMP/say")"
}

# words SET: the set's words in order, one a line, from its phones.
words() {
	"$AVANIM" -d "$DB" show "$1" --json >"$TMP/show.json" &&
	"$PY" - "$TMP/show.json" <<'EOF'
import json, sys
prev = None
for p in json.load(open(sys.argv[1]))['visual_track']['phones']:
    w = p.get('word')
    if w is not None and w != prev:
        print(w)
    if w is not None:
        prev = w
EOF
}

# expect_words SET WORD...: the set's words are these.
expect_words() {
	_set=$1
	shift
	printf '%s\n' "$@" >"$TMP/want"
	if words "$_set" >"$TMP/got" 2>"$TMP/werr" && cmp -s "$TMP/want" "$TMP/got"; then
		pass "$_set: the words as typed: $(tr '\n' ' ' <"$TMP/got")"
	else
		fail "$_set: words '$(tr '\n' ' ' <"$TMP/got")' $(head -c 300 "$TMP/werr")"
	fi
}

DE="Der Zug fährt um 42 Minuten ab."
ES="¿Dónde está la estación?"
FR="« Bonjour », dit-il — puis il part…"
CMN="我喜欢中国菜。"
RU="Щи, любовь, объём."
EL="Καλημέρα· πώς είσαι;"
HI="आज मौसम अच्छा है।"
FR2="L’été, Paris - Berlin."
DE2="Das kostet z.B. 3,5 Euro."
ES2="¿Dónde está la estación? El tren sale a las 8 y cuarto."
say de de+f3 140 "$DE"
say es es+m3 150 "$ES"
say fr fr+f2 140 "$FR"
say cmn cmn+f3 140 "$CMN"
say ru ru+f3 140 "$RU"
say el el+m3 140 "$EL"
say hi hi+f3 140 "$HI"
say fr2 fr+f2 140 "$FR2"
say de2 de+f3 140 "$DE2"
say es2 es+m3 150 "$ES2"
say ja ja+m3 140 "こんにちは、きょうは いい てんき です。"

av init
av import wav "$TMP/de.wav" --name de --track phonetic --lang de --text "$DE"
expect_rc 0 "import --lang de with a number"
expect_words de Der Zug fährt um 42 Minuten ab
# "42" is two of eSpeak NG's words (zweiund vierzig): the word starts
# with the first, where the speaking voice says it, within 40 ms.
"$PY" - "$TMP/show.json" "$TMP/de.json" <<'EOF' 2>"$TMP/check" && pass "42 starts where the voice says it" || fail "42: $(head -c 300 "$TMP/check")"
import json, sys
a = [p for p in json.load(open(sys.argv[1]))['visual_track']['phones'] if not p['phone'].startswith('_')]
b = [p for p in json.load(open(sys.argv[2])) if not p['phone'].startswith('_')]
assert [p['phone'] for p in a] == [p['phone'] for p in b], 'the phonemes differ'
k = next(i for i, p in enumerate(a) if p.get('word') == '42')
assert abs(a[k]['start'] - b[k]['start']) < 0.04, (a[k], b[k])
# its first phone is the ts of zwei, the one before the m of um
assert a[k]['phone'] == 'ts' and a[k - 1]['phone'] == 'm', (a[k - 1], a[k])
EOF

# The same sound between 0.7 s of silence: the words start 0.7 s later,
# the first and the last within 40 ms of where the voice says them.
if command -v sox >/dev/null 2>&1; then
	sox "$TMP/de.wav" "$TMP/depad.wav" pad 0.7 0.7
	av import wav "$TMP/depad.wav" --name depad --track phonetic --lang de --text "$DE"
	expect_rc 0 "import --lang de, silence around the words"
	"$AVANIM" -d "$DB" show depad --json >"$TMP/show.json"
	"$PY" - "$TMP/show.json" "$TMP/de.json" <<'EOF' 2>"$TMP/check" && pass "silence around: the first and last words start where they are said" || fail "silence around: $(head -c 300 "$TMP/check")"
import json, sys
a = [p for p in json.load(open(sys.argv[1]))['visual_track']['phones'] if not p['phone'].startswith('_')]
b = [p for p in json.load(open(sys.argv[2])) if not p['phone'].startswith('_')]
assert [p['phone'] for p in a] == [p['phone'] for p in b], 'the phonemes differ'
for k in (0, next(i for i, p in enumerate(a) if p['word'] == 'ab')):
    assert abs(a[k]['start'] - 0.7 - b[k]['start']) < 0.04, (k, a[k], b[k])
EOF
else
	echo "sox is not installed: the silence check is left out"
fi

av import wav "$TMP/es.wav" --name es --track phonetic --lang es --text "$ES"
expect_rc 0 "import --lang es with ¿ and ?"
expect_words es Dónde está la estación
av import wav "$TMP/fr.wav" --name fr --track phonetic --lang fr --text "$FR"
expect_rc 0 "import --lang fr with guillemets, a dash and an ellipsis"
expect_words fr Bonjour dit-il puis il part
# The typographic apostrophe joins as the ASCII one does; a hyphen
# between spaces is a dash, no word.
av import wav "$TMP/fr2.wav" --name fr2 --track phonetic --lang fr --text "$FR2"
expect_rc 0 "import --lang fr with ’ and a spaced hyphen"
expect_words fr2 L’été Paris Berlin
# A number with its comma is one word; the two letters of z.B., one
# word to eSpeak NG, share its sounds.
av import wav "$TMP/de2.wav" --name de2 --track phonetic --lang de --text "$DE2"
expect_rc 0 "import --lang de with z.B. and 3,5"
expect_words de2 Das kostet z B 3,5 Euro
av import wav "$TMP/cmn.wav" --name cmn --track phonetic --lang cmn --text "$CMN"
expect_rc 0 "import --lang cmn"
# eSpeak NG 1.51's Mandarin says many tone numbers in English: said so.
if ! command -v espeak-ng >/dev/null 2>&1; then
	echo "espeak-ng (the program) is not installed: the warning is not checked"
elif espeak-ng -q -x -v cmn "喜" 2>/dev/null | grep -q "(en)"; then
	expect_err_line "^avanim: import: warning: .*cmn.wav: eSpeak NG's voice cmn says [0-9]+ of the 6 Han characters partly in another language \\(the first '喜'" \
		"cmn: the warning that eSpeak NG says some characters in English"
elif [ -s "$TMP/err" ]; then
	fail "cmn: stderr: $(head -c 300 "$TMP/err")"
else
	pass "cmn: eSpeak NG here says every character in Mandarin"
fi
expect_words cmn 我 喜 欢 中 国 菜

# A text file as editors write it: a byte order mark, CRLF line ends,
# and the Arabic with right-to-left marks around a word.
say ar ar+m3 130 "مرحبا، كيف حالك اليوم؟"
printf '\357\273\277%s\r\n' "$ES" >"$TMP/es.txt"
av import wav "$TMP/es.wav" --name esbom --track phonetic --lang es-ES --text-file "$TMP/es.txt"
expect_rc 0 "--lang es-ES (the language without its region), a BOM and CRLF"
expect_words esbom Dónde está la estación
av import wav "$TMP/ar.wav" --name ar --track phonetic --lang ar \
	--text "$(printf 'مرحبا، \342\200\217كيف\342\200\217 \342\201\247حالك\342\201\251 اليوم؟')"
expect_rc 0 "import --lang ar with bidirectional marks"
expect_words ar مرحبا كيف حالك اليوم

# Several files, a line of the text file each, under one --lang.
printf '%s\n%s\n' "$DE" "$DE2" >"$TMP/lines.txt"
av import wav "$TMP/de.wav" "$TMP/de2.wav" --name two \
	--track phonetic --lang de --text-file "$TMP/lines.txt"
expect_rc 0 "two files, --text-file"
expect_words two Der Zug fährt um 42 Minuten ab Das kostet z B 3,5 Euro
# Files in three scripts under one --lang: eSpeak NG would read the
# Greek in Greek, not Russian; the --lang is the transcript's.
printf '%s\n%s\n%s\n' "$RU" "$EL" "$HI" >"$TMP/lines.txt"
expect_refused "import: .*el.wav: eSpeak NG's voice ru reads 3 of the 3 words in another language \\(el, the first 'Καλημέρα'\\): is the transcript in ru\\?" \
	"three files in three scripts under one --lang" import wav \
	"$TMP/ru.wav" "$TMP/el.wav" "$TMP/hi.wav" --name three \
	--track phonetic --lang ru --text-file "$TMP/lines.txt"
for l in ru el hi; do
	case $l in ru) t=$RU ;; el) t=$EL ;; hi) t=$HI ;; esac
	av import wav "$TMP/$l.wav" --name "$l" --track phonetic --lang $l --text "$t"
	expect_rc 0 "import --lang $l"
done
# Russian's u" and Japanese's t_s\ are phoneme names: show --json stays JSON.
expect_words ru Щи любовь объём
expect_words el Καλημέρα πώς είσαι
expect_words hi आज मौसम अच्छा है
av import wav "$TMP/ja.wav" --name ja --track phonetic --lang ja \
	--text "こんにちは、きょうは いい てんき です。"
expect_rc 0 "import --lang ja in kana"
expect_words ja こんにちは きょうは いい てんき です

# A transcript missing the sound's first or last words, or with words
# the sound does not have, is refused, naming the word where it shows.
expect_refused "import: .*es2.wav: the transcript does not fit the sound: .*'estación'.*: are words missing from the transcript\\?" \
	"the first half of the words" import wav "$TMP/es2.wav" --name bad1 \
	--track phonetic --lang es --text "¿Dónde está la estación?"
expect_refused "import: .*es2.wav: the transcript does not fit the sound: .*'(El|tren)'.*: are words missing from the transcript\\?" \
	"the second half of the words" import wav "$TMP/es2.wav" --name bad2 \
	--track phonetic --lang es --text "El tren sale a las 8 y cuarto."
expect_refused "import: .*es2.wav: the transcript does not fit the sound: 'hermana' would take (no time|[0-9]+ ms, [0-9]+ times shorter than the other words): is it said\\?" \
	"words the sound does not have" import wav "$TMP/es2.wav" --name bad3 \
	--track phonetic --lang es --text "$ES2 Mi hermana trabaja en Madrid."
av import wav "$TMP/es2.wav" --name es2 --track phonetic --lang es --text "$ES2"
expect_rc 0 "the whole transcript"

expect_refused "import: .*ja.wav: eSpeak NG's Japanese reads kana, not kanji \\('今'\\): write the transcript in kana" \
	"kanji under --lang ja" import wav "$TMP/ja.wav" --name bad \
	--track phonetic --lang ja --text "こんにちは、今日はいい天気です。"
expect_refused "import: eSpeak NG has no voice 'xx' \\('espeak-ng --voices' lists them\\)" \
	"an unknown --lang" import wav "$TMP/fr.wav" --name bad \
	--track phonetic --lang xx --text "$FR"
# fr-fr is a language 'espeak-ng --voices' lists, not a voice's name.
av import wav "$TMP/fr.wav" --name frfr --track phonetic --lang fr-fr+m3 --text "$FR"
expect_rc 0 "--lang fr-fr+m3: a language of the list, with a variant"
finish
