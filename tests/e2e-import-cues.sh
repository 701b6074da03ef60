#!/bin/sh
# import cues on files other tools and editors make: a byte order mark,
# CR LF, a NUL byte (UTF-16), times far too long, cues that run past the
# sound given with --audio. Each bad file is refused with one line
# naming it, exit 1, and the store as it was. And the cues avanim writes
# read back: at 1000 fps, and for a sound just into its last frame.
# Cues given as a track (render --track, eval --sync --track) are said
# to be cues.
. "$top_srcdir/tests/lib.sh"

PY=${PYTHON3_SYSTEM:-python3}
command -v "$PY" >/dev/null 2>&1 || skip "python3 is needed to make the tracks"
need_course
av init
expect_rc 0 "init"
av import face --image "$FACE_IMG" --mesh "$FACE_MESH" --name mouth
expect_rc 0 "import the mouth"
# 1.49 s of sound: 45 frames at 30 fps.
test_wav "$TMP/s.wav" 23840 16000

# --- what is read ----------------------------------------------------
printf '\357\273\277{ "mouthCues": [ { "start": 0, "end": 0.5, "value": "X" }, { "start": 0.5, "end": 1.4, "value": "D" } ] }\n' \
	>"$TMP/bom.json"
av import cues "$TMP/bom.json" --name bom-json
expect_rc 0 "a JSON with a byte order mark"
av show bom-json
expect_out "bom.json \\(json," "the JSON with a byte order mark is read as JSON"
# Without --audio the set has no sound, and show says none.
! grep -q '^sound ' "$TMP/out" && av show bom-json --json &&
	"$PY" -c 'import json, sys; sys.exit(json.load(open(sys.argv[1]))["sound"] is not None)' "$TMP/out" &&
	pass "show names no sound for cues imported without --audio" ||
	fail "cues without --audio: $(grep sound "$TMP/out")"
# ... and eval --sync says so, not that the sound is silent.
printf '{ "mouthCues": [ { "start": 0, "end": 1, "value": "X" }, { "start": 1, "end": 2, "value": "D" }, { "start": 2, "end": 3.5, "value": "B" } ] }\n' \
	>"$TMP/long.json"
av import cues "$TMP/long.json" --name soundless
av eval --sync --on soundless
expect_rc 1 "eval --sync of cues without sound"
expect_err_line "eval: soundless: the set has no sound to score against .*--audio" \
	"eval --sync says the cues have no sound"
printf '\357\273\277MohoSwitch1\r\n1 rest\r\n16 AI\r\n43 rest\r\n' >"$TMP/bom.dat"
av import cues "$TMP/bom.dat" --name bom-dat
expect_rc 0 "a .dat with a byte order mark and CR LF"
expect_out "bom-dat +42 frames" "the .dat gives its 42 frames"
# Lines are read whole, however long: a cue padded out past 255
# characters is the same cue, a second cue run in after the padding is
# refused, not cut off, and a minified Rhubarb JSON of several KB on one
# line is read.
"$PY" - "$TMP" <<'EOF'
import json, sys
d = sys.argv[1]
pad = ' ' * 300
open(d + '/pad.tsv', 'w').write('0.00\tX' + pad + '\n0.50\tD\n1.00\tX\n')
open(d + '/pad2.tsv', 'w').write('0.00\tX\n0.50\tD' + pad + 'B\n1.00\tX\n')
open(d + '/pad.dat', 'w').write('MohoSwitch1\n1 rest' + pad + '\n13 AI\n25 rest\n')
open(d + '/pad2.dat', 'w').write('MohoSwitch1\n1 rest\n13 AI' + pad + 'MBP\n25 rest\n')
cues, t = [], 0
for i in range(240):
    cues.append({'start': t / 100, 'end': (t + 10) / 100, 'value': 'XDABC'[i % 5]})
    t += 10
open(d + '/min.json', 'w').write(json.dumps({'metadata': {'soundFile': 'a.wav',
    'duration': t / 100}, 'mouthCues': cues}, separators=(',', ':')))
EOF
av import cues "$TMP/pad.tsv" --name pad-tsv
expect_rc 0 "a TSV line padded past 255 characters"
av render --on pad-tsv --face mouth --format cues -o "$TMP/pad-tsv"
[ "$(tr '\t\n' ' ;' <"$TMP/pad-tsv/cues.tsv")" = "0.00 X;0.50 D;1.00 X;" ] &&
	pass "the padded TSV gives its cues" ||
	fail "the padded TSV: $(tr '\t\n' ' ;' <"$TMP/pad-tsv/cues.tsv")"
expect_refused "import: .*pad2.tsv: line 2: more than START<TAB>SHAPE" \
	"a TSV cue run in after 300 spaces" import cues "$TMP/pad2.tsv" --name pad2
av import cues "$TMP/pad.dat" --name pad-dat
expect_rc 0 "a .dat line padded past 255 characters"
expect_out "pad-dat +24 frames" "the padded .dat gives its 24 frames"
expect_refused "import: .*pad2.dat: line 3: more than FRAME NAME" \
	"a .dat switch run in after 300 spaces" import cues "$TMP/pad2.dat" --name pad2d
[ "$(wc -l <"$TMP/min.json")" -eq 0 ] && [ "$(wc -c <"$TMP/min.json")" -gt 8000 ] &&
	av import cues "$TMP/min.json" --name min-json && [ "$rc" -eq 0 ] &&
	grep -Eq "min-json +720 frames" "$TMP/out" &&
	pass "a minified Rhubarb JSON of 8 KB on one line is read whole" ||
	fail "the minified JSON: $(head -c 300 "$TMP/err")"
# Rhubarb's .dat for a shape set without X (--extendedShapes GH) closes
# the mouth with A (MBP with --datUsePrestonBlair) on the frame after
# the sound: that last key is the end, as Moho holds it to the end of
# the layer, not one more frame of closed mouth.
printf 'MohoSwitch1\n1 A\n5 D\n9 B\n13 A\n' >"$TMP/nox.dat"
printf 'MohoSwitch1\n1 MBP\n5 AI\n9 etc\n13 MBP\n' >"$TMP/nox-pb.dat"
for f in nox nox-pb; do
	av import cues "$TMP/$f.dat" --name "$f"
	expect_rc 0 "a Rhubarb .dat without X ($f)"
	expect_out "$f +12 frames" "$f: the closing MBP is the end: 12 frames"
	av render --on "$f" --face mouth --format cues -o "$TMP/$f"
	[ "$(tr '\t\n' ' ;' <"$TMP/$f/cues.tsv")" = "0.00 A;0.17 D;0.33 B;0.50 X;" ] &&
		pass "$f: no closed mouth after the last shape" ||
		fail "$f: $(tr '\t\n' ' ;' <"$TMP/$f/cues.tsv")"
done
# Rhubarb's JSON says the sound's length in metadata.duration (here
# with CR LF and a Windows soundFile): the cues last as long, at rest
# after the last; a cue running on past it is cut there; an empty
# mouthCues is the mouth at rest for the duration. And Rhubarb's TSV
# with CR LF and a tab after the shape reads.
printf '{\r\n  "metadata": {\r\n    "soundFile": "C:\\\\Users\\\\a\\\\take.wav",\r\n    "duration": 1.50\r\n  },\r\n  "mouthCues": [\r\n    { "start": 0.00, "end": 0.50, "value": "X" },\r\n    { "start": 0.50, "end": 1.00, "value": "D" }\r\n  ]\r\n}\r\n' \
	>"$TMP/meta.json"
av import cues "$TMP/meta.json" --name meta
expect_rc 0 "a Rhubarb JSON with CR LF and metadata"
expect_out "meta +45 frames" "it lasts its metadata.duration, 1.5 s (45 frames)"
printf '{ "metadata": { "soundFile": "a.wav", "duration": 1.0 }, "mouthCues": [ { "start": 0, "end": 0.5, "value": "X" }, { "start": 0.5, "end": 1.6, "value": "D" }, { "start": 1.6, "end": 2, "value": "B" } ] }' \
	>"$TMP/past.json"
av import cues "$TMP/past.json" --name past
expect_rc 0 "a JSON whose cues run on past metadata.duration"
av render --on past --face mouth --format cues -o "$TMP/past"
[ "$(tr '\t\n' ' ;' <"$TMP/past/cues.tsv")" = "0.00 X;0.50 D;1.00 X;" ] &&
	pass "the cues are cut at the sound's end, 1 s" ||
	fail "cues past the duration: $(tr '\t\n' ' ;' <"$TMP/past/cues.tsv")"
printf '{ "metadata": { "soundFile": "a.wav", "duration": 1.0 }, "mouthCues": [] }' >"$TMP/none.json"
av import cues "$TMP/none.json" --name none-json
expect_rc 0 "an empty mouthCues with a duration"
av render --on none-json --face mouth --format cues -o "$TMP/none-json"
[ "$(tr '\t\n' ' ;' <"$TMP/none-json/cues.tsv")" = "0.00 X;1.00 X;" ] &&
	pass "the empty cue list is 1 s at rest" ||
	fail "the empty cue list: $(tr '\t\n' ' ;' <"$TMP/none-json/cues.tsv")"
printf '{ "mouthCues": [] }' >"$TMP/none2.json"
expect_refused "import: .*none2.json: mouthCues holds no cues, and no metadata.duration" \
	"an empty mouthCues without a duration" import cues "$TMP/none2.json" --name none2
printf '0.00\tX\t\r\n0.50\tD\t\r\n1.00\tX\t\r\n' >"$TMP/crlf.tsv"
av import cues "$TMP/crlf.tsv" --name crlf-tsv
expect_rc 0 "a TSV with CR LF and a tab after each shape"
expect_out "crlf-tsv +30 frames" "it gives its 30 frames"
# One cue of one frame: the summary counts it in the singular.
printf '0.00\tX\n0.03\tX\n' >"$TMP/one.tsv"
av import cues "$TMP/one.tsv" --name one-frame
expect_rc 0 "a TSV of one frame"
expect_out "^one-frame +1 frame  visual" "it gives its 1 frame, not \"1 frames\""
# Papagayo-NG's export writes a rest on the frame of the shape before it
# (frame 4 AI, then 4 rest): the later name is the frame's, as in Moho.
printf 'MohoSwitch1\n1 rest\n3 MBP\n4 AI\n4 rest\n5 rest\n8 E\n11 rest\n' >"$TMP/papagayo.dat"
av import cues "$TMP/papagayo.dat" --name papagayo
expect_rc 0 "a Papagayo-NG .dat that names frame 4 twice"
expect_out "papagayo +10 frames .* 24 fps" "it gives its 10 frames at 24 fps"
av render --on papagayo --face mouth --format cues -o "$TMP/papagayo"
expect_rc 0 "render its cues"
[ "$(tr '\t\n' ' ;' <"$TMP/papagayo/cues.tsv")" = "0.00 X;0.08 A;0.12 X;0.29 C;0.42 X;" ] &&
	pass "frame 4 rests, as Moho shows it" ||
	fail "the Papagayo-NG .dat's cues: $(tr '\t\n' ' ;' <"$TMP/papagayo/cues.tsv")"
# Moho keys a switch layer by frame whatever the order of the lines, a
# frame keyed twice taking its last line's name: so does import.
printf 'MohoSwitch1\n13 AI\n1 rest\n7 MBP\n19 rest\n7 etc\n' >"$TMP/order.dat"
av import cues "$TMP/order.dat" --name order
expect_rc 0 "a .dat whose frames are out of order, frame 7 named twice"
av render --on order --face mouth --format cues -o "$TMP/order"
[ "$(tr '\t\n' ' ;' <"$TMP/order/cues.tsv")" = "0.00 X;0.25 B;0.50 D;0.75 X;" ] &&
	pass "its keys in frame order, frame 7 its last name (etc)" ||
	fail "the out-of-order .dat's cues: $(tr '\t\n' ' ;' <"$TMP/order/cues.tsv")"
# Papagayo-NG's Rhubarb set names the shapes A to H and the rest
# "rest": a rest says nothing of the names, E stays Rhubarb's E
# (rounded), not Preston Blair's E (C).
printf 'MohoSwitch1\n1 rest\n3 B\n5 E\n8 rest\n9 D\n11 rest\n' >"$TMP/pg-rhubarb.dat"
av import cues "$TMP/pg-rhubarb.dat" --name pg-rhubarb
expect_rc 0 "a Papagayo-NG .dat in its Rhubarb set"
av render --on pg-rhubarb --face mouth --format cues -o "$TMP/pg-rhubarb"
expect_rc 0 "render its cues"
[ "$(tr '\t\n' ' ;' <"$TMP/pg-rhubarb/cues.tsv")" = "0.00 X;0.08 B;0.17 E;0.29 X;0.33 D;0.42 X;" ] &&
	pass "its E is E and its rest X" ||
	fail "the Rhubarb-set .dat's cues: $(tr '\t\n' ' ;' <"$TMP/pg-rhubarb/cues.tsv")"
# Papagayo's Fleming and Dobbs set: its own names tell it, and each
# mouth takes the shape of its sounds' lips (SH pushed forward, E).
printf 'MohoSwitch1\n1 rest\n3 MBP\n5 AA\n8 EHSZ\n10 O\n12 FV\n14 SH\n16 rest\n' >"$TMP/fd.dat"
av import cues "$TMP/fd.dat" --name fd
expect_rc 0 "a Papagayo .dat in Fleming and Dobbs's set"
av render --on fd --face mouth --format cues -o "$TMP/fd"
expect_rc 0 "render its cues"
[ "$(tr '\t\n' ' ;' <"$TMP/fd/cues.tsv")" = "0.00 X;0.08 A;0.17 D;0.29 C;0.38 E;0.46 G;0.54 E;0.62 X;" ] &&
	pass "MBP A, AA D, EHSZ C, O E, FV G, SH E" ||
	fail "the Fleming and Dobbs .dat's cues: $(tr '\t\n' ' ;' <"$TMP/fd/cues.tsv")"
printf '0.00\tX\n0.50\tD\n1.49\tX\n' >"$TMP/fits.tsv"
av import cues "$TMP/fits.tsv" --name fits --audio "$TMP/s.wav"
expect_rc 0 "cues that end with the sound"
printf '0.00\tX\n0.50\tD\n1.53\tX\n' >"$TMP/frame-over.tsv"
av import cues "$TMP/frame-over.tsv" --name frame-over --audio "$TMP/s.wav"
expect_rc 0 "cues that end within a frame after the sound"

# --- what is refused -------------------------------------------------
# Cues given where a track (a CSV of w,h1,h2) is wanted are named as
# cues, with the command that reads them.
for f in fits.tsv bom.json bom.dat; do
	expect_refused "$f: mouth cues, not a track .*'avanim import cues' makes a set of them" \
		"render --track of the cues $f" \
		render --track "$TMP/$f" --face mouth -o "$TMP/cues-as-track"
done
expect_refused "fits.tsv: mouth cues, not a track" "eval --sync --track of cues" \
	eval --sync --on fits --track "$TMP/fits.tsv"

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
# A last rest running on past the sound is the mouth at rest after it,
# as Rhubarb means X: cut where the sound ends, not refused.
printf '0.00\tX\n0.50\tD\n1.20\tX\n9.00\tX\n' >"$TMP/rest.tsv"
av import cues "$TMP/rest.tsv" --name rest-past --audio "$TMP/s.wav"
expect_rc 0 "a last rest that runs on 7.5 s past the sound"
expect_out "rest-past +45 frames" "it is cut at the sound's 45 frames"
printf '{ "mouthCues": [ { "start": 0, "end": 0.5, "value": "X" }, { "start": 0.5, "end": 1.2, "value": "D" }, { "start": 1.2, "end": 9, "value": "X" } ] }' >"$TMP/rest.json"
av import cues "$TMP/rest.json" --name rest-past-json --audio "$TMP/s.wav"
expect_rc 0 "so is a JSON's"
printf '0.00\tX\n0.50\tD\n3.00\tB\n3.50\tX\n' >"$TMP/after.tsv"
expect_refused "import: .*after.tsv: the cues end at 3.5 s, after the sound" \
	"a cue that starts after the sound ends" \
	import cues "$TMP/after.tsv" --name after --audio "$TMP/s.wav"
# A JSON string that cannot be read (a bad escape, a raw control
# character) is refused with its offset, not a crash.
printf '{ "mouthCues": [ { "start": 0, "end": 1, "value": "\\q" } ] }' >"$TMP/escape.json"
expect_refused "import: .*escape.json: offset 51: bad escape" \
	"a JSON with a bad escape" import cues "$TMP/escape.json" --name esc
printf '{ "mouthCues": [ { "start": 0, "end": 1, "value": "A\n" } ] }' >"$TMP/ctl.json"
expect_refused "import: .*ctl.json: offset 52: control character in a string" \
	"a JSON with a new line in a string" import cues "$TMP/ctl.json" --name ctl
# A \u0000 would end the string there: "A\u0000B" is no shape A.
printf '{ "mouthCues": [ { "start": 0, "end": 1, "value": "A\\u0000B" } ] }' >"$TMP/nul-escape.json"
expect_refused "import: .*nul-escape.json: offset 52: \\\\u0000 in a string" \
	"a JSON with \\u0000 in a string" import cues "$TMP/nul-escape.json" --name nul-esc
# A number is JSON's, decimal: strtod's hex (0x1p1, 2 s) is no time.
printf '{ "mouthCues": [ { "start": 0, "end": 0x1p1, "value": "A" } ] }' >"$TMP/hex.json"
expect_refused "import: .*hex.json: offset 38: bad number" \
	"a JSON with a hex number" import cues "$TMP/hex.json" --name hex
# Papagayo-NG's own JSON, a project of two voices (.pg2) or one voice
# exported, is named for what it is, not taken for a Rhubarb JSON
# without its cues.
cat >"$TMP/scene.pg2" <<'EOF'
{
 "version": 2, "sound_path": "scene.wav", "fps": 24, "sound_duration": 72,
 "num_voices": 2, "phoneme_set": "preston_blair",
 "voices": [
  { "name": "Anna", "start_frame": 0, "end_frame": 20, "text": "hi",
    "num_children": 3, "used_phonemes": ["etc", "AI"],
    "phrases": [ { "id": 0, "text": "hi", "start_frame": 0, "end_frame": 20, "tags": [],
      "words": [ { "id": 0, "text": "hi", "start_frame": 0, "end_frame": 20, "tags": [],
        "phonemes": [ { "id": 0, "text": "etc", "frame": 0, "tags": [] },
                      { "id": 1, "text": "AI", "frame": 5, "tags": [] } ] } ] } ] },
  { "name": "Ben", "start_frame": 30, "end_frame": 40, "text": "oh",
    "num_children": 2, "used_phonemes": ["O"],
    "phrases": [ { "id": 0, "text": "oh", "start_frame": 30, "end_frame": 40, "tags": [],
      "words": [ { "id": 0, "text": "oh", "start_frame": 30, "end_frame": 40, "tags": [],
        "phonemes": [ { "id": 0, "text": "O", "frame": 30, "tags": [] } ] } ] } ] }
 ]
}
EOF
expect_refused "import: .*scene.pg2: a Papagayo-NG project \\(.pg2, 2 voices\\), which is not read: give the switch data Papagayo-NG exports for a voice \\(MOHO, .dat\\)$" \
	"a Papagayo-NG project of two voices" import cues "$TMP/scene.pg2" --name pg2
"$PY" -c 'import json, sys; print(json.dumps(json.load(open(sys.argv[1]))["voices"][0]))' \
	"$TMP/scene.pg2" >"$TMP/anna.json"
expect_refused "import: .*anna.json: a Papagayo-NG voice in JSON, which is not read: give the switch data Papagayo-NG exports for it \\(MOHO, .dat\\)$" \
	"a Papagayo-NG voice in JSON" import cues "$TMP/anna.json" --name anna
# Two cues run into one line (a line end lost) are refused, not read as
# the first alone; a space or tab after the shape is no field.
printf '0.00\tX 0.50\tD\n1.49\tX\n' >"$TMP/joined.tsv"
expect_refused "import: .*joined.tsv: line 1: more than START<TAB>SHAPE \\(a cue a line\\)$" \
	"a TSV with two cues on a line" import cues "$TMP/joined.tsv" --name joined
printf 'MohoSwitch1\n1 rest 13 AI\n36 rest\n' >"$TMP/joined.dat"
expect_refused "import: .*joined.dat: line 2: more than FRAME NAME \\(a switch a line\\)$" \
	"a .dat with two switches on a line" import cues "$TMP/joined.dat" --name joined
printf '0.00\tX \n0.50\tD\t\n1.49\tX\n' >"$TMP/trailing.tsv"
av import cues "$TMP/trailing.tsv" --name trailing
expect_rc 0 "a TSV with a space and a tab after the shapes"
# An option of import wav's is a usage error that names it.
av import cues "$TMP/fits.tsv" --name raw --raw 16000,s16,1
expect_rc 2 "--raw with import cues"
grep -q -- "--raw, .* are for import wav" "$TMP/err" &&
	pass "the refusal names --raw" || fail "--raw refused as: $(head -1 "$TMP/err")"

# --- avanim's own cues read back --------------------------------------
visual_sha() {
	sqlite3 "$DB" "SELECT b.sha256 FROM featureset f JOIN blob b ON b.id = f.visual_blob WHERE f.name = '$1'"
}
# track FILE SHAPE N ...: a track of runs of N frames of SHAPE's lips
# (the sheet's, avanim-animate(1)).
track() {
	"$PY" - "$@" <<'EOF'
import sys
lips = {'B': (2, .5, 3), 'D': (1, 2.5, 20), 'X': (0, 0, 0)}
with open(sys.argv[1], 'w') as f:
    for k in range(2, len(sys.argv), 2):
        for _ in range(int(sys.argv[k + 1])):
            f.write('%g,%g,%g\n' % lips[sys.argv[k]])
EOF
}
# increasing FILE: the TSV's times strictly increase.
increasing() {
	awk -F '\t' 'NR > 1 && $1 + 0 <= last + 0 { bad = 1 } { last = $1 }
		END { exit bad }' "$1"
}
# At 1000 fps a D of one frame and a B of four: two decimals gave them
# all the time 0.01, cues that last no time, which no reader takes.
track "$TMP/fast.csv" X 10 B 4 D 1 B 5 X 20
av render --track "$TMP/fast.csv" --face mouth --fps 1000 --format cues -o "$TMP/fast"
expect_rc 0 "render cues at 1000 fps"
increasing "$TMP/fast/cues.tsv" && pass "at 1000 fps the TSV's times increase" ||
	fail "TSV at 1000 fps: $(tr '\t\n' ' ;' <"$TMP/fast/cues.tsv")"
grep -q '"start": 0.014, "end": 0.015, "value": "D"' "$TMP/fast/cues.json" &&
	pass "at 1000 fps the JSON's one-frame D lasts its millisecond" ||
	fail "JSON at 1000 fps: $(tr '\n' ' ' <"$TMP/fast/cues.json")"
av import cues "$TMP/fast/cues.tsv" --fps 1000 --name fast-tsv
expect_rc 0 "import the 1000 fps TSV"
av import cues "$TMP/fast/cues.json" --fps 1000 --name fast-json
expect_rc 0 "import the 1000 fps JSON"
yes 0 | head -40 >"$TMP/zeros.csv"
av import csv --audio "$TMP/zeros.csv" --visual "$TMP/fast.csv" --fps 1000 --name fast
expect_rc 0 "import the 1000 fps track as it is"
o=$(visual_sha fast)
[ -n "$o" ] && [ "$(visual_sha fast-tsv)" = "$o" ] && [ "$(visual_sha fast-json)" = "$o" ] &&
	pass "the 1000 fps TSV and JSON read back to their track" ||
	fail "1000 fps round trip: $o, tsv $(visual_sha fast-tsv), json $(visual_sha fast-json)"
# 302 frames at 30 fps end at 10.0667 s, written 10.07: that is the
# 302nd frame's end, not 0.1 of a 303rd.
track "$TMP/odd.csv" X 100 B 101 D 101
av render --track "$TMP/odd.csv" --face mouth --format cues -o "$TMP/odd"
expect_rc 0 "render 302 frames of cues"
tail -1 "$TMP/odd/cues.tsv" | grep -q '^10.07	X$' || fail "the TSV's end: $(tail -1 "$TMP/odd/cues.tsv")"
yes 0 | head -302 >"$TMP/zeros302.csv"
av import csv --audio "$TMP/zeros302.csv" --visual "$TMP/odd.csv" --name odd
expect_rc 0 "import the 302 frames as they are"
for f in tsv json; do
	av import cues "$TMP/odd/cues.$f" --name "odd-$f"
	expect_out "odd-$f +302 frames" "the $f of 302 frames reads back as 302"
done
o=$(visual_sha odd)
[ -n "$o" ] && [ "$(visual_sha odd-tsv)" = "$o" ] && [ "$(visual_sha odd-json)" = "$o" ] &&
	pass "the 302 frames' TSV and JSON read back to their track" ||
	fail "302 frames' round trip: $o, tsv $(visual_sha odd-tsv), json $(visual_sha odd-json)"
# A sound shorter than the track ends the cues, and the export says
# so: 36 frames (1.49 s at switch data's 24 fps), not the track's 302.
av render --track "$TMP/odd.csv" --face mouth --format moho -o "$TMP/short" --audio "$TMP/s.wav"
expect_rc 0 "render moho cues with a sound shorter than the track"
expect_out "^export-[0-9]+ +36 frames .* moho +24 fps" "render says the cues' 36 frames at 24 fps"
tail -1 "$TMP/short/cues.dat" | grep -q '^37 rest$' && pass "the .dat has the 36 frames" ||
	fail "the .dat's end: $(tail -1 "$TMP/short/cues.dat")"
# 2.0001 s of sound: its 61st frame holds 0.1 ms of it, and a last cue
# there ending at the sound's end was written as from 2.00 to 2.00.
test_wav "$TMP/s2.wav" 32002 16000
track "$TMP/last.csv" X 60 D 1
av render --track "$TMP/last.csv" --face mouth --format cues -o "$TMP/last" --audio "$TMP/s2.wav"
expect_rc 0 "render cues for a sound just into its last frame"
increasing "$TMP/last/cues.tsv" && pass "the last cue lasts to its frame's end" ||
	fail "TSV of the last frame: $(tr '\t\n' ' ;' <"$TMP/last/cues.tsv")"
av import cues "$TMP/last/cues.tsv" --name last --audio "$TMP/s2.wav"
expect_rc 0 "import those cues with their sound"

# --- switch data's rate ----------------------------------------------
# A .dat says no rate; Rhubarb, Papagayo-NG and Moho count at 24 fps,
# and so does import cues unless --fps is given. This one, written
# here, opens the mouth (AI) at 0.5 s (frame 13) and rests from 35/24 s
# (frame 36), inside the 1.49 s of s.wav.
printf 'MohoSwitch1\n1 rest\n13 AI\n36 rest\n' >"$TMP/d24.dat"
av import cues "$TMP/d24.dat" --name d24
expect_rc 0 "import a 24 fps .dat"
expect_out "d24 +35 frames .* 24 fps" "it is 35 frames at 24 fps"
av show d24
expect_out "35 at 24 fps \\(1.46 s\\)" "its cues end at 35/24 s"
av render --on d24 --face mouth --format cues -o "$TMP/d24cues"
expect_rc 0 "render the 24 fps set's cues"
[ "$(tr '\t\n' ' ;' <"$TMP/d24cues/cues.tsv")" = "0.00 X;0.50 D;1.46 X;" ] &&
	pass "the mouth opens at 0.5 s and rests at 1.46 s, as the file says" ||
	fail "the 24 fps set's cues: $(tr '\t\n' ' ;' <"$TMP/d24cues/cues.tsv")"
av import cues "$TMP/d24.dat" --name d24-snd --audio "$TMP/s.wav"
expect_rc 0 "the 24 fps .dat with its sound"
grep -Eq "d24-snd +36 frames .* with its sound +24 fps" "$TMP/out" && [ ! -s "$TMP/err" ] &&
	pass "the set is the sound's 36 frames at 24 fps, taken without a word" ||
	fail "the 24 fps .dat with its sound: $(cat "$TMP/out" "$TMP/err")"
# The 24 fps set is not scored against the 30 fps one of the same
# sound, frame for frame, as if the rates were one.
expect_refused "eval: d24-snd is at 24 fps, fits at 30 fps: a track is scored at its sound's rate" \
	"a 24 fps track on a 30 fps set" eval --sync d24-snd --on fits
# Read at 30 it ends at 1.17 s, 78% into the sound: taken, with a
# warning naming the rate at which it ends with the sound (at 25 it
# would end 0.1 s early, more than a frame).
av import cues "$TMP/d24.dat" --fps 30 --name d24-at30 --audio "$TMP/s.wav"
expect_rc 0 "the 24 fps .dat read at 30 is taken"
expect_err_line "^avanim: import: warning: .*d24.dat: the cues end at 1.16667 s, 78% into the sound .*s.wav \\(1.5 s at 30 fps\\): a switch file counted at another rate\\? 24 fps would fit: give --fps 24$" \
	"the warning names the file and the rates that would fit"
# NTSC rates on a long take: a switch file counted at 29.97 ends 0.2 s
# early after 200 s read at 30, and one at 23.976 0.17 s early read at
# 24: the hints name the rate the cues end with the sound at, and the
# near miss, silent before, is warned of. 200 s of 8 kHz sound.
"$PY" - "$TMP" <<'EOF'
import math, sys, wave
d = sys.argv[1]
w = wave.open(d + '/l200.wav', 'wb')
w.setnchannels(1); w.setsampwidth(2); w.setframerate(8000)
w.writeframes((b'\x10\x00\xf0\xff' * 20 + b'\x00\x08\x00\xf8' * 20) * (8000 * 200 // 80))
w.close()
for r, name in ((29.97, 'n2997'), (23.976, 'n23976')):
    n = math.ceil(200 * r - 1e-6)
    open('%s/%s.dat' % (d, name), 'w').write(
        'MohoSwitch1\n1 rest\n100 AI\n%d rest\n%d rest\n' % (n - 100, n + 1))
EOF
expect_refused "import: .*n2997.dat: the cues end at 249.75 s, after the sound .*l200.wav \\(4800 frames, 200 s at 24 fps\\); a switch file counted at another rate\\? 29.97 fps would fit: give --fps 29.97$" \
	"a 29.97 fps .dat of 200 s read at 24: 29.97 is named, not 30" \
	import cues "$TMP/n2997.dat" --name n2997 --audio "$TMP/l200.wav"
av import cues "$TMP/n2997.dat" --fps 30 --name n2997 --audio "$TMP/l200.wav"
expect_rc 0 "the 29.97 fps .dat read at 30 is taken"
expect_err_line "^avanim: import: warning: .*n2997.dat: the cues end at 199.8 s, 0.2 s before the sound .*l200.wav \\(200 s at 30 fps\\): a switch file counted at another rate\\? 29.97 fps would fit: give --fps 29.97$" \
	"read at 30, the 0.2 s it falls short is warned of"
av import cues "$TMP/n23976.dat" --name n23976 --audio "$TMP/l200.wav"
expect_rc 0 "the 23.976 fps .dat read at 24 is taken"
expect_err_line "^avanim: import: warning: .*n23976.dat: the cues end at 199.833 s, 0.167 s before the sound .*l200.wav \\(200 s at 24 fps\\): a switch file counted at another rate\\? 23.976 fps would fit: give --fps 23.976$" \
	"read at 24, the 23.976 fps file's 0.167 s short is warned of"
av import cues "$TMP/n2997.dat" --fps 29.97 --name n2997 --audio "$TMP/l200.wav" --replace
grep -Eq "n2997 +5994 frames .* 29.97 fps" "$TMP/out" && [ ! -s "$TMP/err" ] &&
	pass "at --fps 29.97 it is the sound's 5994 frames, without a word" ||
	fail "the 29.97 fps .dat at 29.97: $(cat "$TMP/out" "$TMP/err")"
# avanim writes switch data at 24 fps too: a cue at 1.0 s is frame 25,
# and the file reads back by default to the same shapes at the same
# times. X for 1 s, D for 0.5 s, B for 0.5 s, X for 0.5 s, at 30 fps.
track "$TMP/halves.csv" X 30 D 15 B 15 X 15
av render --track "$TMP/halves.csv" --face mouth --format moho -o "$TMP/m24" --json
expect_rc 0 "render --format moho without --fps"
"$PY" -c 'import json, sys; j = json.load(open(sys.argv[1])); sys.exit(not (j["fps"] == 24 and j["frames"] == 60))' "$TMP/out" &&
	pass "render --json gives the cues' 60 frames at 24 fps" ||
	fail "render moho --json: $(head -c 300 "$TMP/out")"
[ "$(tr '\n' ';' <"$TMP/m24/cues.dat")" = "MohoSwitch1;1 rest;25 AI;37 etc;49 rest;61 rest;" ] &&
	pass "the .dat counts at 24 fps: the cue at 1.0 s is frame 25" ||
	fail "the .dat at 24 fps: $(tr '\n' ';' <"$TMP/m24/cues.dat")"
av render --track "$TMP/halves.csv" --face mouth --format cues -o "$TMP/halves"
expect_rc 0 "the track's own cues"
av import cues "$TMP/m24/cues.dat" --name m24
expect_rc 0 "import avanim's .dat by default"
cp "$TMP/out" "$TMP/m24.out"
av render --on m24 --face mouth --format cues -o "$TMP/m24cues"
expect_rc 0 "render the read-back set's cues"
grep -Eq "m24 +60 frames .* 24 fps" "$TMP/m24.out" &&
	cmp -s "$TMP/halves/cues.tsv" "$TMP/m24cues/cues.tsv" &&
	pass "the .dat reads back by default as 60 frames at 24 fps, the same shapes at the same times" ||
	fail "read back: $(cat "$TMP/m24.out"), $(tr '\t\n' ' ;' <"$TMP/m24cues/cues.tsv"), the track's $(tr '\t\n' ' ;' <"$TMP/halves/cues.tsv")"
# --fps 30 on both sides still counts in the track's own frames.
av render --track "$TMP/halves.csv" --face mouth --format moho --fps 30 -o "$TMP/m30"
expect_out "moho +30 fps" "render --format moho --fps 30 writes at 30 fps"
[ "$(tr '\n' ';' <"$TMP/m30/cues.dat")" = "MohoSwitch1;1 rest;31 AI;46 etc;61 rest;76 rest;" ] &&
	pass "the --fps 30 .dat counts at 30 fps" ||
	fail "the .dat at 30 fps: $(tr '\n' ';' <"$TMP/m30/cues.dat")"
yes 0 | head -75 >"$TMP/zeros75.csv"
av import csv --audio "$TMP/zeros75.csv" --visual "$TMP/halves.csv" --name halves
expect_rc 0 "import the halves track as it is"
av import cues "$TMP/m30/cues.dat" --fps 30 --name m30
expect_rc 0 "import the --fps 30 .dat at --fps 30"
[ -n "$(visual_sha halves)" ] && [ "$(visual_sha m30)" = "$(visual_sha halves)" ] &&
	pass "--fps 30 both ways round-trips to the very track" ||
	fail "--fps 30 round trip: $(visual_sha m30), the track's $(visual_sha halves)"
# Shape keys record their rate: the set is made at it, --fps or not;
# an --fps that says another rate is refused, not taken as a
# resampling. The halves track's 75 frames at 24 fps last 3.125 s.
av render --track "$TMP/halves.csv" --face mouth --format blender --fps 24 -o "$TMP/k24"
expect_rc 0 "render --format blender --fps 24"
av import cues "$TMP/k24/shapekeys.json" --name k24
expect_rc 0 "import 24 fps shape keys without --fps"
expect_out "k24 +75 frames .* 24 fps" "the set is the file's 75 frames at 24 fps"
[ "$(visual_sha k24)" = "$(visual_sha halves)" ] &&
	pass "the shape keys at 24 fps read back to the very track" ||
	fail "24 fps shape keys: $(visual_sha k24), the track's $(visual_sha halves)"
av import cues "$TMP/k24/shapekeys.json" --fps 24 --name k24b
expect_out "k24b +75 frames .* 24 fps" "--fps 24, the file's own rate, is taken"
expect_refused "^avanim: import: .*k24/shapekeys.json: shape keys at 24 fps, not the --fps 30 given: the set is made at the file's rate \\(drop --fps\\)$" \
	"24 fps shape keys with --fps 30" \
	import cues "$TMP/k24/shapekeys.json" --fps 30 --name k24c
test_wav "$TMP/s3.wav" 50000 16000
av import cues "$TMP/k24/shapekeys.json" --name k24s --audio "$TMP/s3.wav"
grep -Eq "k24s +75 frames .* 24 fps" "$TMP/out" &&
	pass "with its sound of 3.125 s: 75 frames at the file's 24 fps" ||
	fail "24 fps shape keys with a sound: $(cat "$TMP/out" "$TMP/err")"
# A switch file counted at 30 and read at 24 runs on past its sound:
# refused, with the rate that would fit.
track "$TMP/t45.csv" X 15 D 20 X 10
av render --track "$TMP/t45.csv" --face mouth --format moho --fps 30 -o "$TMP/d30"
expect_rc 0 "a .dat at 30 fps for the sound"
expect_refused "import: .*d30/cues.dat: the cues end at 1.875 s, after the sound .*s.wav \\(36 frames, 1.5 s at 24 fps\\); a switch file counted at another rate\\? 30 fps would fit: give --fps 30$" \
	"a 30 fps .dat read at 24 with its sound" \
	import cues "$TMP/d30/cues.dat" --name d30 --audio "$TMP/s.wav"
av import cues "$TMP/d30/cues.dat" --fps 30 --name d30 --audio "$TMP/s.wav"
expect_rc 0 "the same with --fps 30"
expect_refused "import: .*long.tsv: the cues end at 9 s, after the sound .*s.wav \\(45 frames, 1.5 s at 30 fps\\)$" \
	"a TSV past its sound has no word of switch files" \
	import cues "$TMP/long.tsv" --name long --audio "$TMP/s.wav"

# --- a cue set rendered on its own ----------------------------------
# render --on SET alone draws the set's own track, at its rate, with its
# sound: the cues of "fits" (X, then D from 0.5 s) on the mouth.
av render --on fits --face mouth -o "$TMP/own" --format png
expect_rc 0 "render a cue set's own track"
expect_out "^export-[0-9]+ +45 frames" "its 45 frames"
av list exports
expect_out "fits \\(its own track\\)" "the export names the set's own track"
cmp -s "$TMP/own/frame_0000.png" "$TMP/own/frame_0014.png" &&
	! cmp -s "$TMP/own/frame_0014.png" "$TMP/own/frame_0020.png" &&
	pass "the mouth rests through X and opens for D" ||
	fail "frames 0, 14 and 20 of the cue set do not follow its cues"
if command -v ffprobe >/dev/null 2>&1; then
	av render --on fits --face mouth -o "$TMP/ownmp4" --format mp4
	expect_rc 0 "render it as an MP4"
	ffprobe -v error -show_entries stream=codec_type -of csv=p=0 \
		"$TMP/ownmp4/video.mp4" >"$TMP/streams" 2>&1
	grep -q audio "$TMP/streams" && pass "the MP4 has the set's sound" ||
		fail "streams: $(tr '\n' ' ' <"$TMP/streams")"
fi
av import wav "$TMP/s.wav" --name plain
expect_rc 0 "a set of sound without a visual track"
store_dump "$TMP/before"
av render --on nosound --face mouth -o "$TMP/x"
expect_rc 1 "an unknown set"
av render --on plain --face mouth -o "$TMP/x"
expect_rc 1 "a set without a visual track of its own"
expect_err_line "plain has no visual track of its own" "it says so"
av render somerun --face mouth -o "$TMP/x"
expect_rc 2 "a run without --on is a usage error"
store_dump "$TMP/after"
cmp -s "$TMP/before" "$TMP/after" && pass "refused renders left the store as it was" ||
	fail "a refused render changed the store"
finish
