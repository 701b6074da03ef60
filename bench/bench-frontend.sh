#!/bin/sh
# bench-frontend.sh: the speed of the sound front end (resampling to the
# analysis rate, the cepstra, the energies, the normalisation and the
# context), in seconds of sound analysed a second of one core, on one
# sentence of eSpeak NG written at every rate avanim meets, and on a
# LibriVox reader of pocketsphinx-testdata when it is installed.
#
# Environment (set by make bench): top_srcdir, top_builddir. Prints a
# table; never fails.

: "${top_srcdir:?run through make bench}"
: "${top_builddir:=$top_srcdir}"
F="$top_builddir/tests/features"
for t in sox espeak-ng; do
	command -v "$t" >/dev/null 2>&1 || { echo "skipped: $t is needed"; exit 0; }
done
[ -x "$F" ] || { echo "skipped: tests/features is not built"; exit 0; }
TMP=$(mktemp -d "${TMPDIR:-/tmp}/avanim-bench.XXXXXX")
trap 'rm -rf "$TMP"' EXIT
espeak-ng -w "$TMP/s.wav" "the quick brown fox jumps over the lazy dog, \
one two three four five six seven eight nine zero"
set --
for r in 8000 16000 22050 44100 48000; do
	sox "$TMP/s.wav" -r $r -b 16 "$TMP/espeak-$r.wav"
	set -- "$@" "$TMP/espeak-$r.wav"
done
LV=/usr/share/pocketsphinx/test/data/librivox/sense_and_sensibility_01_austen_64kb-0870.wav
if [ -f "$LV" ]; then
	cp "$LV" "$TMP/librivox-16000.wav"
	set -- "$@" "$TMP/librivox-16000.wav"
fi
echo "features of one sound, one core (resample, cepstra, energy, CMN, context):"
"$F" speed "$@" | sed "s|$TMP/||"
