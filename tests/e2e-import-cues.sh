#!/bin/sh
# import cues on files other tools and editors make: a byte order mark,
# CR LF, a NUL byte (UTF-16), times far too long, cues that run past the
# sound given with --audio. Each bad file is refused with one line
# naming it, exit 1, and the store as it was.
. "$top_srcdir/tests/lib.sh"

av init
expect_rc 0 "init"
# 1.49 s of sound: 45 frames at 30 fps.
test_wav "$TMP/s.wav" 23840 16000

# --- what is read ----------------------------------------------------
printf '\357\273\277{ "mouthCues": [ { "start": 0, "end": 0.5, "value": "X" }, { "start": 0.5, "end": 1.4, "value": "D" } ] }\n' \
	>"$TMP/bom.json"
av import cues "$TMP/bom.json" --name bom-json
expect_rc 0 "a JSON with a byte order mark"
av show bom-json
expect_out "bom.json \\(json," "the JSON with a byte order mark is read as JSON"
printf '\357\273\277MohoSwitch1\r\n1 rest\r\n16 AI\r\n43 rest\r\n' >"$TMP/bom.dat"
av import cues "$TMP/bom.dat" --name bom-dat
expect_rc 0 "a .dat with a byte order mark and CR LF"
expect_out "bom-dat +42 frames" "the .dat gives its 42 frames"
printf '0.00\tX\n0.50\tD\n1.49\tX\n' >"$TMP/fits.tsv"
av import cues "$TMP/fits.tsv" --name fits --audio "$TMP/s.wav"
expect_rc 0 "cues that end with the sound"
printf '0.00\tX\n0.50\tD\n1.53\tX\n' >"$TMP/frame-over.tsv"
av import cues "$TMP/frame-over.tsv" --name frame-over --audio "$TMP/s.wav"
expect_rc 0 "cues that end within a frame after the sound"

# --- what is refused -------------------------------------------------
printf '0.00\tX\n0.50\tD\0\n0.90\tB\n1.40\tX\n' >"$TMP/nul.tsv"
expect_refused "import: .*nul.tsv: byte 14 is NUL" \
	"a TSV with a NUL byte (its rest unread)" \
	import cues "$TMP/nul.tsv" --name nul
printf '\377\376\060\000\056\000\060\000\011\000\130\000\012\000' >"$TMP/utf16.tsv"
expect_refused "import: .*utf16.tsv: byte 4 is NUL: .*UTF-16" \
	"a UTF-16 TSV" import cues "$TMP/utf16.tsv" --name u16
printf '0.00\tX\n1e300\tX\n' >"$TMP/forever.tsv"
expect_refused "import: .*forever.tsv: the cues end at 1e\\+300 s, more than the 22369621 frames" \
	"a TSV that ends after 1e300 s" import cues "$TMP/forever.tsv" --name forever
printf '{ "mouthCues": [ { "start": 0, "end": 1e300, "value": "A" } ] }' >"$TMP/forever.json"
expect_refused "import: .*forever.json: the cues end at" \
	"a JSON cue of 1e300 s" import cues "$TMP/forever.json" --name forever2
printf 'MohoSwitch1\n1 rest\n100000000 MBP\n' >"$TMP/late.dat"
expect_refused "import: .*late.dat: the cues end at .* more than the 22369621 frames" \
	"a .dat switching at frame 100000000" import cues "$TMP/late.dat" --name late
printf '0.00\tX\n0.50\tD\n9.00\tX\n' >"$TMP/long.tsv"
expect_refused "import: .*long.tsv: the cues end at 9 s, after the sound .*s.wav \\(45 frames, 1.5 s at 30 fps\\)" \
	"cues that run on past the sound" \
	import cues "$TMP/long.tsv" --name long --audio "$TMP/s.wav"
printf '0.00\tX\n0.50\tD\n3.00\tB\n3.50\tX\n' >"$TMP/after.tsv"
expect_refused "import: .*after.tsv: the cues end at 3.5 s, after the sound" \
	"a cue that starts after the sound ends" \
	import cues "$TMP/after.tsv" --name after --audio "$TMP/s.wav"
finish
