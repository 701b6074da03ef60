#!/bin/sh
# What the manual pages and the README say a new user reads right: no
# option followed by a bare number that mdoc would print as a flag
# (".Fl \-zoom 4" reads "--zoom -4"), the drawn mouth's true size, the
# sound formats and rates the front end takes, and how to run avanim and
# read its pages before it is installed.
. "$top_srcdir/tests/lib.sh"
command -v mandoc >/dev/null 2>&1 || skip "mandoc is needed to render the pages"

for page in "$top_srcdir"/man/*.1 "$top_srcdir"/man/*.5; do
	mandoc -T ascii "$page" 2>/dev/null | col -b >"$TMP/page"
	bad=$(grep -En -- '--[a-z][a-z-]* -[0-9]+([^0-9.,]|$)' "$TMP/page" | head -3)
	[ -z "$bad" ] && pass "$(basename "$page"): no option reads as --opt -N" ||
		fail "$(basename "$page"): $bad"
done

mandoc -T ascii "$top_srcdir/man/avanim-animate.1" | col -b >"$TMP/animate"
grep -q '280 x 180 drawn mouth' "$TMP/animate" && ! grep -q '130 x 79 drawn' "$TMP/animate" &&
	pass "avanim-animate(1) gives the drawn mouth's size, 280 x 180" ||
	fail "avanim-animate(1) on the drawn mouth: $(grep -n 'drawn mouth' "$TMP/animate" | head -3)"
# The size the page gives is the size animate makes.
if command -v espeak-ng >/dev/null 2>&1 && espeak-ng -w "$TMP/s.wav" "my baby" 2>/dev/null &&
	"$AVANIM" -d "$DB" animate "$TMP/s.wav" -o "$TMP/cues" --format cues \
	--model phonetic --json >"$TMP/out" 2>"$TMP/err"; then
	grep -q '"width": 280' "$TMP/out" && grep -q '"height": 180' "$TMP/out" &&
		pass "animate's drawn mouth is 280 x 180" || fail "animate: $(head -c 300 "$TMP/out")"
else
	echo "note: no espeak-ng or PocketSphinx model here: animate's size not checked"
fi

R="$top_srcdir/README.md"
grep -q 'make install' "$R" && grep -q '`./avanim`' "$R" && grep -q 'man -l man/' "$R" &&
	pass "README says how to run avanim and read its pages before installing" ||
	fail "README lacks make install, ./avanim or man -l"
grep -q 'WAV, FLAC, OGG or MP3' "$R" && pass "README lists MP3" || fail "README does not list MP3"
grep -q 'from 8 kHz up' "$R" && fail "README still says input from 8 kHz up" ||
	pass "README does not claim 8 kHz is the lowest rate"
mandoc -T ascii "$top_srcdir/man/avanim-import.1" | col -b | tr -s ' \n' '  ' >"$TMP/import"
grep -q 'rate from 1 kHz up' "$R" && grep -q '1000 to 384000 Hz' "$TMP/import" &&
	pass "README and avanim-import(1) give the same lowest rate" ||
	fail "README and avanim-import(1) differ on the lowest rate"
grep -q -- '--text' "$R" && grep -qi 'compressed' "$R" &&
	pass "README recommends --text for compressed or low-rate sound" ||
	fail "README does not recommend --text for compressed sound"
finish
