#!/bin/sh
# The recogniser's edges, on sound made here: one second of digital
# zeros has no phone and the mouth stays at rest (X throughout), though
# the recogniser alone would guess phones in it; a transcript word with
# non-ASCII letters is named as typed when the dictionary lacks it; a
# transcript typed with curly quotes, apostrophes and dashes (as a word
# processor writes them) is aligned as its plain words.
. "$top_srcdir/tests/lib.sh"
[ -d /usr/share/pocketsphinx/model/en-us/en-us ] ||
	skip "the PocketSphinx model is not installed"
command -v sox >/dev/null 2>&1 || skip "sox is needed to make the sound"
command -v sqlite3 >/dev/null 2>&1 || skip "sqlite3 is needed to read the phones"

# -D: no dither, so every sample is a digital zero
sox -D -R -n -r 16000 -b 16 -c 1 "$TMP/zeros.wav" trim 0 1
av init
av animate "$TMP/zeros.wav" -o "$TMP/cues" --format cues
expect_rc 0 "animate one second of digital zeros"
if [ -f "$TMP/cues/cues.tsv" ] && ! cut -f2 "$TMP/cues/cues.tsv" | grep -qv '^X$'; then
	pass "its cues are X throughout"
else
	fail "cues: $(tr '\n' ' ' <"$TMP/cues/cues.tsv" 2>/dev/null)"
fi
grep -o '"shape": "[A-Z]"' "$TMP/cues/track.json" | grep -qv '"X"' &&
	fail "the track has an open shape" || pass "every frame of the track is X"
av import wav "$TMP/zeros.wav" --name zeros --track phonetic
expect_rc 0 "import the zeros with a phonetic track"
phones=$(sqlite3 "$DB" "SELECT phones FROM visual_derivation")
case $phones in
*'"phone": "SIL"'*)
	echo "$phones" | grep -o '"phone": "[A-Z]*"' | grep -qv SIL &&
		fail "phones: $phones" || pass "the zeros have no phone but silence" ;;
*) fail "phones: $phones" ;;
esac

# (on half a second of noise after half of silence: a transcript on
# zeros alone is refused for having no speech before any word is read)
sox -D -R -n -r 16000 -b 16 -c 1 "$TMP/burst.wav" synth 0.5 pinknoise gain -10 pad 0.5 0
av animate "$TMP/burst.wav" -o "$TMP/text" --format cues --text "the Disposéd family"
expect_rc 1 "a transcript word the dictionary lacks"
expect_err_line "the word 'Disposéd' is not in the dictionary" \
	"the word is named as typed"

if command -v espeak-ng >/dev/null 2>&1; then
	espeak-ng -v en-us -s 150 -w "$TMP/said.wav" "I don't think it's there, she said." 2>/dev/null
	av animate "$TMP/said.wav" -o "$TMP/curly" --format cues --name curly \
		--text "“I don’t think it’s there” — she said…"
	expect_rc 0 "a transcript with curly quotes, apostrophes and a dash"
	# the words of its phones, each once
	words=$("$AVANIM" -d "$DB" show curly --json | /usr/bin/python3 -c 'import json, sys
ws = []
for p in json.load(sys.stdin)["visual_track"]["phones"]:
    if "word" in p and (not ws or ws[-1] != p["word"]):
        ws.append(p["word"])
print(" ".join(ws))' 2>&1)
	[ "$words" = "i don't think it's there she said" ] &&
		pass "its words are the plain ones: $words" ||
		fail "words: $words"
else
	echo "skipped the curly quotes: espeak-ng is not installed"
fi
finish
