#!/bin/sh
# Sound without a header: import wav --raw and animate --raw read raw PCM
# as the WAV of the same samples would be read (the same features, the
# same stored sound, the same cues), in any of the layouts; a file that
# is not whole sample frames, or a layout that is no layout, is refused
# with the store as it was. Made here; TIDIGITS' raw digits from
# pocketsphinx-testdata when installed.
. "$top_srcdir/tests/lib.sh"

need_tools sqlite3
PY="${PYTHON3_SYSTEM:-python3}"

# A take of bursts (16 kHz, 16-bit mono WAV, 44-byte header), its samples
# as raw s16, and the same samples as float, stereo (both channels alike).
burst_take "$TMP/take.wav" 10
tail -c +45 "$TMP/take.wav" >"$TMP/take.raw"
"$PY" - "$TMP/take.raw" "$TMP/take-f32x2.raw" <<'PYEOF'
import struct, sys
b = open(sys.argv[1], 'rb').read()
v = struct.unpack('<%dh' % (len(b) // 2), b)
with open(sys.argv[2], 'wb') as f:
    for s in v:
        f.write(struct.pack('<ff', s / 32768.0, s / 32768.0))
PYEOF

av init
av import wav "$TMP/take.wav" --name wav
expect_rc 0 "import the WAV"
sed 's/^wav  /x/' "$TMP/out" >"$TMP/wav.line"
av import wav "$TMP/take.raw" --raw 16000,s16,1 --name raw
expect_rc 0 "import its samples as raw s16"
sed 's/^raw  /x/' "$TMP/out" >"$TMP/raw.line"
if cmp -s "$TMP/wav.line" "$TMP/raw.line"; then
	pass "the same frames, silence model and speech frames as the WAV"
else
	fail "the raw import differs: $(cat "$TMP/raw.line") against $(cat "$TMP/wav.line")"
fi
av import wav "$TMP/take-f32x2.raw" --raw 16000,f32le,2 --name f32
expect_rc 0 "import the same samples as raw float, two channels"
sed 's/^f32  /x/' "$TMP/out" >"$TMP/f32.line"
cmp -s "$TMP/wav.line" "$TMP/f32.line" &&
	pass "float stereo gives the same set as the WAV" ||
	fail "float stereo differs: $(cat "$TMP/f32.line")"

# The set keeps the sound as the WAV of the same samples: here the very
# bytes of the WAV the raw file was cut from.
sha() {
	sqlite3 "$DB" "SELECT s.sha256 FROM sound s JOIN featureset f ON
	    f.id = s.set_id WHERE f.name = '$1'"
}
w=$(sha wav) r=$(sha raw)
[ -n "$w" ] && [ "$w" = "$r" ] &&
	pass "the raw set keeps the WAV's very bytes (sha256 $w)" ||
	fail "the kept sounds differ: '$w' and '$r'"
av eval --sync --neutral --on raw
expect_rc 0 "the raw set's kept sound is scored"

# Refusals: one line, exit 1 or 2, the store as it was.
store_dump "$TMP/before"
av animate "$TMP/take.raw" -o "$TMP/noraw.mp4"
expect_rc 1 "a .raw file without --raw"
expect_err_line "take\.raw: samples without a header, it seems.*--raw, as 16000,s16,1" \
	"it names the file and says to give --raw"
[ ! -e "$TMP/noraw.mp4" ] && pass "it wrote no video" || fail "it wrote a video"
av import wav "$TMP/take.raw" --name noraw
expect_rc 1 "import wav of a .raw file without --raw"
expect_err_line "take\.raw: samples without a header, it seems" "import says so too"
printf 'x' >>"$TMP/take.raw"
av import wav "$TMP/take.raw" --raw 16000,s16,1 --name odd
expect_rc 1 "a file of no whole sample frames"
expect_err_line "take\.raw: 320001 bytes, not a whole number of sample frames of 1 channel of 2 bytes" \
	"it says so, naming the file"
: >"$TMP/empty.raw"
av import wav "$TMP/empty.raw" --raw 16000,s16,1 --name empty
expect_rc 1 "an empty file"
expect_err_line "empty\.raw: no samples" "it says it has no samples"
truncate -s 270000000 "$TMP/long.raw"
av import wav "$TMP/long.raw" --raw 8000,u8,1 --name long
expect_rc 1 "more samples than avanim reads"
expect_err_line "long\.raw: 270000000 samples, more than the 268435456 avanim reads" \
	"it says so before making the sound"
rm -f "$TMP/long.raw"
# A WAV file given as raw: its header would be read as samples.
av import wav "$TMP/take.wav" --raw 16000,s16,1 --name hdr
expect_rc 1 "a WAV file with --raw"
expect_err_line "^avanim: import: .*take\.wav: a WAV file, not samples without a header: drop --raw$" \
	"it says it is a WAV file, naming it"
av animate "$TMP/take.wav" --raw 16000,s16,1 -o "$TMP/hdr" --format cues
expect_rc 1 "animate: a WAV file with --raw"
expect_err_line "^avanim: animate: .*take\.wav: a WAV file, not samples without a header: drop --raw$" \
	"animate says it is a WAV file, naming it"
for bad in 16000,s17,1 16000,s16 44100.5,s16,1 16000,s16,0 500,u8,1; do
	av import wav "$TMP/take.wav" --raw "$bad" --name bad
	expect_rc 2 "--raw $bad is a usage error"
	head -1 "$TMP/err" | grep -q "^avanim: import: --raw" &&
		pass "--raw $bad: a line saying why" ||
		fail "--raw $bad: stderr was: $(head -1 "$TMP/err")"
done
av import csv --audio "$TMP/take.wav" --raw 16000,s16,1 --name bad
expect_rc 2 "--raw is not for import csv"
store_dump "$TMP/after"
cmp -s "$TMP/before" "$TMP/after" && pass "the refusals left the store as it was" ||
	fail "a refusal changed the store"

# animate: cues from the raw samples are the WAV's cues.
av animate "$TMP/take.wav" -o "$TMP/cw" --format cues
if [ "$rc" -ne 0 ] && grep -q "PocketSphinx\|pocketsphinx" "$TMP/err"; then
	skip_part "phonetic tracks: $(head -1 "$TMP/err")"
	finish
fi
expect_rc 0 "animate the WAV to cues"
head -c -1 "$TMP/take.raw" >"$TMP/take2.raw"
av animate "$TMP/take2.raw" --raw 16000,s16,1 -o "$TMP/cr" --format cues
expect_rc 0 "animate the raw samples to cues"
if [ -s "$TMP/cw/cues.tsv" ] && cmp -s "$TMP/cw/cues.tsv" "$TMP/cr/cues.tsv"; then
	pass "the same cues ($(wc -l <"$TMP/cw/cues.tsv") lines)"
else
	fail "the cues differ"
fi
av animate "$TMP/take2.raw" -o "$TMP/cn" --format cues
expect_rc 1 "without --raw a raw file is no sound file"
expect_err_line "take2\.raw: samples without a header, it seems.*--raw" "it says so, and to give --raw"

# TIDIGITS' digits as the package has them: 16 kHz 16-bit, no header.
TID=/usr/share/pocketsphinx/test/data/tidigits/dhd.2934z.raw
if [ -f "$TID" ]; then
	av animate "$TID" --raw 16000,s16le,1 -o "$TMP/tid" --format cues --json
	expect_rc 0 "animate a TIDIGITS file"
	secs=$(( $(wc -c <"$TID") / 32 ))	# ms: 2 bytes at 16 kHz
	got=$(jq -r '.seconds * 1000 | round' "$TMP/out" 2>/dev/null)
	[ "$got" = "$secs" ] && pass "its $secs ms of sound" ||
		fail "$got ms of sound, expected $secs"
else
	skip_part "pocketsphinx-testdata is not installed ($TID)"
fi
finish
