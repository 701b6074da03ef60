#!/bin/sh
# What eSpeak NG does not say in the language given: a transcript it
# reads mostly in another language than --lang (English under fr, Greek
# under ru), or with words in a script its voice cannot read, which it
# spells as letter names or skips (Cyrillic under el, Latin and
# Cherokee under ja, alone or inside a word), is refused with one line
# and the store as it was; one such word in a longer sentence, or
# English words for a quarter of a French one, are warned about, and
# foreign names in a sentence pass. A transcript in another language of
# the Latin script (Spanish under de, English under es, it, pl, sv) is
# taken with a warning naming it, each file's of several in one import,
# and a refusal for the warping cost names it too; German under de and
# two words pass without one. A transcript on a recording with
# no speech (silence, room tone) is refused before any alignment, for
# --lang and for PocketSphinx alike.
. "$top_srcdir/tests/lib.sh"

PY=${PYTHON3_SYSTEM:-python3}
command -v "$PY" >/dev/null 2>&1 || skip "python3 is needed to speak"
SAY="$top_srcdir/tests/espeak-say.py"

# say NAME VOICE TEXT: $TMP/NAME.wav, the text spoken, or skip.
say() {
	"$PY" "$SAY" "$2" 150 "$3" "$TMP/$1.wav" "$TMP/$1.json" 2>"$TMP/say" ||
		skip "eSpeak NG has no voice $2 here: $(head -c 200 "$TMP/say")"
}

EN="The quick brown fox jumps over the lazy dog while the children play in the garden."
EL="Καλημέρα· πώς είσαι;"
ELRU="Καλημέρα привет κόσμε"
ELRU2="Καλημέρα, πώς είσαι σήμερα; Ο καιρός είναι πολύ ωραίος, привет φίλε μου."
JAEN="こんにちは hello です"
FR="Demain, John et Mary vont à Manchester avec leurs amis."
FREN="Ce weekend, on fait du shopping et un barbecue avec le team."
say en en+m3 "$EN"
say el el+m3 "$EL"
say elru el+m3 "$ELRU"
say elru2 el+m3 "$ELRU2"
say jaen ja+m3 "$JAEN"
say fr fr+f2 "$FR"
say fren fr+f2 "$FREN"
av init

# 1. Much of the text in another language than --lang.
expect_refused "^avanim: import: .*en.wav: eSpeak NG's voice fr reads [0-9]+ of the 16 words in another language \\(en, the first 'The'\\): is the transcript in fr\\?$" \
	"an English transcript under --lang fr" import wav "$TMP/en.wav" \
	--name bad1 --track phonetic --lang fr --text "$EN"
expect_refused "^avanim: import: .*el.wav: eSpeak NG's voice ru reads 3 of the 3 words in another language \\(el, the first 'Καλημέρα'\\): is the transcript in ru\\?$" \
	"a Greek transcript under --lang ru" import wav "$TMP/el.wav" \
	--name bad2 --track phonetic --lang ru --text "$EL"
expect_refused "^avanim: animate: .*en.wav: eSpeak NG's voice fr reads" \
	"animate: an English transcript under --lang fr" animate "$TMP/en.wav" \
	--lang fr --text "$EN" --format cues -o "$TMP/bad"
[ ! -e "$TMP/bad" ] && pass "animate wrote nothing" || fail "animate wrote $TMP/bad"
# Foreign names in a sentence are normal: no refusal, no warning.
av import wav "$TMP/fr.wav" --name fr --track phonetic --lang fr --text "$FR"
expect_rc 0 "a French sentence with English names under --lang fr"
[ ! -s "$TMP/err" ] && pass "foreign names: nothing said" ||
	fail "foreign names: stderr: $(head -c 300 "$TMP/err")"
# English words for a quarter of the letters: taken, and said so.
av import wav "$TMP/fren.wav" --name fren --track phonetic --lang fr --text "$FREN"
expect_rc 0 "a French sentence with English words under --lang fr"
expect_err_line "^avanim: import: warning: .*fren.wav: eSpeak NG's voice fr reads 3 of the 12 words in another language \\(en, the first 'weekend'\\): the track follows that reading$" \
	"English words in a French sentence: the warning"

# A transcript in another language of the same script, which eSpeak
# NG reads by the voice's rules and tells nothing of: taken, with a
# warning naming the language its function words are of; right ones,
# and two words, pass without one.
ES="Mi hermana trabaja en Madrid y viene a casa cada domingo."
DE="Ich habe gestern mit meiner Schwester telefoniert, aber sie war nicht zu Hause."
say es es+m3 "$ES"
say de de+f3 "$DE"
say es2 es+m3 "el perro"
av import wav "$TMP/es.wav" --name esde --track phonetic --lang de --text "$ES"
expect_rc 0 "a Spanish transcript under --lang de"
expect_err_line "^avanim: import: warning: .*es.wav: the transcript reads as Spanish \\(es\\), not German \\(de\\): 5 of its 11 words are frequent in Spanish and not in German \\('mi', 'en', 'y' \\.\\.\\.\\), 0 the other way round: is --lang right\\?$" \
	"a Spanish transcript under --lang de: the warning"
for l in es it pl sv; do
	av import wav "$TMP/en.wav" --name "en$l" --track phonetic --lang "$l" --text "$EN"
	expect_rc 0 "an English transcript under --lang $l"
	expect_err_line "^avanim: import: warning: .*en.wav: the transcript reads as English \\(en\\), not [A-Z][a-z]+ \\($l\\): [0-9]+ of its 16 words are frequent in English .*\\('the', 'over', 'while'" \
		"an English transcript under --lang $l: the warning"
done
printf '%s\n' "$ES" >"$TMP/es.txt"
av animate "$TMP/es.wav" --lang de --text-file "$TMP/es.txt" --format cues -o "$TMP/esde"
expect_rc 0 "animate: a Spanish transcript under --lang de"
expect_err_line "^avanim: animate: warning: .*es.wav: the transcript reads as Spanish \\(es\\), not German \\(de\\)" \
	"animate: a Spanish transcript under --lang de: the warning"
av import wav "$TMP/de.wav" --name de --track phonetic --lang de --text "$DE"
expect_rc 0 "a German transcript under --lang de"
[ ! -s "$TMP/err" ] && pass "German under de: nothing said" ||
	fail "German under de: stderr: $(head -c 300 "$TMP/err")"
av import wav "$TMP/es2.wav" --name es2 --track phonetic --lang de --text "el perro"
expect_rc 0 "two Spanish words under --lang de"
! grep -q "reads as" "$TMP/err" && pass "two words: no language named" ||
	fail "two words: stderr: $(head -c 300 "$TMP/err")"
# Several files under one --lang, a transcript line each: every file's
# warning is said, a line each naming its file.
printf '%s\n%s\n' "$ES" "$EN" >"$TMP/esen.txt"
av import wav "$TMP/es.wav" "$TMP/en.wav" --name esen --track phonetic \
	--lang de --text-file "$TMP/esen.txt"
expect_rc 0 "a Spanish and an English file under --lang de"
if [ "$(wc -l <"$TMP/err")" -eq 2 ] &&
    sed -n 1p "$TMP/err" | grep -Eq "^avanim: import: warning: .*/es\.wav: the transcript reads as Spanish \(es\), not German \(de\): .*: is --lang right\?$" &&
    sed -n 2p "$TMP/err" | grep -Eq "^avanim: import: warning: .*/en\.wav: the transcript reads as English \(en\), not German \(de\): .*: is --lang right\?$"; then
	pass "two files: a warning line each, naming its file"
else
	fail "two files: stderr was: $(head -c 900 "$TMP/err")"
fi
# A transcript refused for its cost says the language it reads as.
expect_refused "^avanim: import: .*de.wav: the transcript does not fit the sound \(warping cost [0-9.]+, more than 0\.94\); the transcript reads as Spanish \(es\), not German \(de\): 5 of its 11 words are frequent in Spanish and not in German \('mi', 'en', 'y' \.\.\.\), 0 the other way round: is --lang right\?$" \
	"a Spanish transcript on German speech under --lang de" import wav \
	"$TMP/de.wav" --name bad10 --track phonetic --lang de --text "$ES"

# 2. Words in a script the voice cannot read, spelled as letter names
# or skipped, alone or inside a word (Japanese writes no spaces).
expect_refused "^avanim: import: .*elru.wav: eSpeak NG's voice el does not say 32% of the transcript \\(it spells 'привет' as letter names\\): its script is not one the voice reads$" \
	"a Cyrillic word in a short Greek transcript" import wav "$TMP/elru.wav" \
	--name bad3 --track phonetic --lang el --text "$ELRU"
expect_refused "^avanim: import: .*jaen.wav: eSpeak NG's voice ja does not say [0-9]+% of the transcript \\(it spells 'hello' as letter names\\)" \
	"a Latin word in a Japanese transcript" import wav "$TMP/jaen.wav" \
	--name bad4 --track phonetic --lang ja --text "$JAEN"
expect_refused "^avanim: import: .*jaen.wav: eSpeak NG's voice ja does not say [0-9]+% of the transcript \\(it spells 'Python' as letter names in 'きょうはPythonをべんきょうします'\\)" \
	"a Latin word inside a Japanese one" import wav "$TMP/jaen.wav" \
	--name bad5 --track phonetic --lang ja --text "きょうはPythonをべんきょうします。"
expect_refused "^avanim: import: .*jaen.wav: eSpeak NG's voice ja does not say [0-9]+% of the transcript \\(it skips 'ᏣᎳᎩ' in 'こんにちはᏣᎳᎩです'\\)" \
	"Cherokee inside a Japanese word" import wav "$TMP/jaen.wav" \
	--name bad6 --track phonetic --lang ja --text "こんにちはᏣᎳᎩです"
av import wav "$TMP/elru2.wav" --name elru2 --track phonetic --lang el --text "$ELRU2"
expect_rc 0 "one Cyrillic word in a longer Greek sentence"
expect_err_line "^avanim: import: warning: .*elru2.wav: eSpeak NG's voice el does not say 11% of the transcript \\(it spells 'привет' as letter names\\): the track does not follow the speech there$" \
	"one Cyrillic word in a longer Greek sentence: the warning"

# 3. No speech for the words: silence and room tone.
"$PY" -c 'import random, struct, sys, wave
random.seed(1)
for name, sd in (("silent", 0), ("room", 18.4)):
    w = wave.open(sys.argv[1] + "/" + name + ".wav", "wb")
    w.setnchannels(1); w.setsampwidth(2); w.setframerate(16000)
    w.writeframes(b"".join(struct.pack("<h", int(random.gauss(0, sd)))
        for _ in range(16000 * 3)))' "$TMP"
for t in silent room; do
	expect_refused "^avanim: import: .*$t.wav: the recording has no speech for the transcript's words \\(no frame above the silence floor\\): is it the right recording\\?$" \
		"--lang el on $t.wav" import wav "$TMP/$t.wav" --name bad7 \
		--track phonetic --lang el --text "$EL"
done
if "$AVANIM" help import 2>/dev/null | grep -q -- "--align"; then
	expect_refused "^avanim: import: .*room.wav: the recording has no speech for the transcript's words" \
		"an English transcript on room tone (PocketSphinx)" import wav \
		"$TMP/room.wav" --name bad8 --track phonetic --text "hello world"
fi
expect_refused "^avanim: animate: .*room.wav: the recording has no speech for the transcript's words" \
	"animate --lang el on room tone" animate "$TMP/room.wav" --lang el \
	--text "$EL" --format cues -o "$TMP/bad"
# Speech and room tone in one import: the room tone is named.
printf '%s\n%s\n' "$EL" "$EL" >"$TMP/two.txt"
expect_refused "^avanim: import: .*room.wav: the recording has no speech" \
	"speech and room tone, one import" import wav "$TMP/el.wav" \
	"$TMP/room.wav" --name bad9 --track phonetic --lang el --text-file "$TMP/two.txt"
finish
