#!/bin/sh
# The transcript aligned to a synthesized voice: eSpeak NG's English
# voices, slow to fast, each sentence aligned by PocketSphinx with every
# word placed (the aligner once pruned the path through the transcript
# away on such speech, and refused 24 of 45 of these).
. "$top_srcdir/tests/lib.sh"

command -v espeak-ng >/dev/null 2>&1 || skip "espeak-ng is needed"
[ -d /usr/share/pocketsphinx/model/en-us ] ||
	skip "the PocketSphinx en-us model is not installed (pocketsphinx-en-us)"

av init
n=0
set -- "The quick brown fox jumps over the lazy dog, and then it runs away." \
    "Hello there. My name is Anna, and I live in a small house near the river."
for v in en en-us en+m7 en+f3; do
	for s in 120 175 230; do
		# the two sentences in turn
		n=$((n + 1))
		t=$1
		shift
		set -- "$@" "$t"
		espeak-ng -v "$v" -s "$s" -w "$TMP/$n.wav" "$t" ||
			{ fail "espeak-ng -v $v could not speak"; continue; }
		av import wav "$TMP/$n.wav" --name "s$n" --track phonetic --text "$t"
		expect_rc 0 "voice $v at $s words a minute: \"$(echo "$t" | cut -c1-20)...\" aligned"
	done
done
finish
