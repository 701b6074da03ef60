#!/bin/sh
# avanim render as a user runs it: PNG frames and a contact sheet, a
# 456-frame Y4M that ffprobe reads, an MP4 with sound, the export records
# (a killed render left incomplete), and the errors.
. "$top_srcdir/tests/lib.sh"
need_course

av init
av import face --image "$FACE_IMG" --mesh "$FACE_MESH" \
	--name mouth
expect_rc 0 "import the mouth"

# A deterministic 456-frame track in the data's ranges, silent (all 0)
# every 7th frame.
awk 'BEGIN {
	print "w,h1,h2"
	for (i = 0; i < 456; i++) {
		if (i % 7 == 0) { print "0,0,0"; continue }
		printf "%.6f,%.6f,%.6f\n", -3 + 4 * sin(i * 0.13),
		    1.5 * sin(i * 0.07 + 1), 8 + 8 * sin(i * 0.11)
	}
}' >"$TMP/track.csv"

# --- PNG frames and the contact sheet -------------------------------
av render --track "$TMP/track.csv" --face mouth -o "$TMP/png" --sheet --json
expect_rc 0 "render 456 PNG frames"
n=$(ls "$TMP/png" | grep -c '^frame_[0-9][0-9][0-9][0-9]\.png$')
[ "$n" -eq 456 ] && pass "456 numbered frames" || fail "$n frames, expected 456"
[ -f "$TMP/png/frame_0000.png" ] && [ -f "$TMP/png/frame_0455.png" ] &&
	pass "frame_0000.png to frame_0455.png" || fail "frame names"
[ -s "$TMP/png/sheet.png" ] && pass "contact sheet written" || fail "no sheet.png"
expect_out '"frames": 456' "JSON names the frame count"
expect_out '"bad_frames": \[\]' "no bad triangles in the track"
# A PNG's signature, then IHDR: width, height (4 bytes each, big-endian),
# bit depth and colour type (0 gray).
ihdr() { od -An -tu1 -j 16 -N 10 "$1" | tr -s ' ' | sed 's/^ //'; }
sig=$(od -An -tx1 -N 8 "$TMP/png/frame_0007.png" | tr -d ' ')
[ "$sig" = 89504e470d0a1a0a ] && pass "frames are PNG files" || fail "frame_0007.png: signature $sig"
got=$(ihdr "$TMP/png/frame_0007.png")
[ "$got" = "0 0 0 130 0 0 0 79 8 0" ] && pass "frames are 130 x 79 8-bit gray" ||
	fail "frame_0007.png: IHDR $got"
# Frame 0 of the track is silent (0, 0, 0): the mouth, pixel for pixel.
PY=${PYTHON3_SYSTEM:-/usr/bin/python3}
if [ -x "$PY" ] && "$PY" -c 'import cv2' 2>/dev/null; then
	if "$PY" -c 'import sys, cv2
a = cv2.imread(sys.argv[1], cv2.IMREAD_UNCHANGED)
b = cv2.imread(sys.argv[2], cv2.IMREAD_UNCHANGED)
sys.exit(0 if a.shape == b.shape and (a == b).all() else 1)' \
		"$TMP/png/frame_0000.png" "$FACE_IMG"; then
		pass "a neutral frame is the mouth image bit for bit"
	else
		fail "frame_0000.png differs from mouth.png"
	fi
else
	skip_part "decoding the frames (no python3 with cv2)"
fi
sig=$(od -An -tx1 -N 8 "$TMP/png/sheet.png" | tr -d ' ')
[ "$sig" = 89504e470d0a1a0a ] && pass "the sheet is a PNG" || fail "sheet.png: signature $sig"

av list exports --json
expect_out '"status": "done"' "the export is done"
expect_out '"frames": 456' "the export has 456 frames"
av show export-1
expect_rc 0 "show export-1"
expect_out '^status +done' "show says done"

# --- Y4M: 456 frames of 130 x 79 -------------------------------------
av render --track "$TMP/track.csv" --face mouth -o "$TMP/y4m" --format y4m
expect_rc 0 "render a Y4M"
head -c 9 "$TMP/y4m/video.y4m" | grep -q '^YUV4MPEG2' &&
	pass "YUV4MPEG2 header" || fail "not a YUV4MPEG2 file"
# 130 x 79 luma and two 65 x 40 chroma planes, each after "FRAME\n".
hdr=$(head -1 "$TMP/y4m/video.y4m" | wc -c)
size=$(wc -c <"$TMP/y4m/video.y4m")
want=$((hdr + 456 * (6 + 130 * 79 + 2 * 65 * 40)))
[ "$size" -eq "$want" ] && pass "456 frames of 4:2:0 in the file" ||
	fail "video.y4m is $size bytes, expected $want"
if command -v ffprobe >/dev/null 2>&1; then
	got=$(ffprobe -v error -count_frames -select_streams v:0 \
		-show_entries stream=nb_read_frames,width,height -of csv=p=0 \
		"$TMP/y4m/video.y4m")
	[ "$got" = "130,79,456" ] && pass "ffprobe reads 456 frames of 130 x 79" ||
		fail "ffprobe says '$got', expected 130,79,456"
else
	skip_part "reading the Y4M with ffprobe (not installed)"
fi

# --outside black: pixels no triangle covers (the opening between the
# lips of an open mouth) go black, which is Y = 16 in studio range; with
# the default they are the mouth's.
printf 'w,h1,h2\n2,1,5\n' >"$TMP/one.csv"
av render --track "$TMP/one.csv" --face mouth -o "$TMP/black" --format y4m \
	--outside black
expect_rc 0 "render with --outside black"
# luma16 FILE: how many pixels of the first frame's luma are 16.
luma16() {
	tail -c +$((hdr + 7)) "$1" | head -c $((130 * 79)) | od -An -v -tu1 |
		tr -s ' ' '\n' | grep -c '^16$'
}
nb=$(luma16 "$TMP/black/video.y4m")
[ "$nb" -gt 0 ] && pass "uncovered pixels are black ($nb)" || fail "no black pixel with --outside black"
av render --track "$TMP/one.csv" --face mouth -o "$TMP/source" --format y4m
ns=$(luma16 "$TMP/source/video.y4m")
[ "$ns" -lt "$nb" ] && pass "uncovered pixels keep the neutral image ($ns black)" ||
	fail "as many black pixels with --outside source ($ns) as with black"

# --- MP4 with sound ---------------------------------------------------
if command -v ffmpeg >/dev/null 2>&1 && command -v ffprobe >/dev/null 2>&1; then
	wav=""
	if command -v sox >/dev/null 2>&1; then
		sox -n -r 16000 -c 1 "$TMP/speech.wav" synth 15.2 sine 300 \
			2>/dev/null && wav="$TMP/speech.wav"
	fi
	if [ -z "$wav" ] && command -v espeak-ng >/dev/null 2>&1; then
		espeak-ng -w "$TMP/speech.wav" "one two three four five" \
			2>/dev/null && wav="$TMP/speech.wav"
	fi
	if [ -n "$wav" ]; then
		av render --track "$TMP/track.csv" --face mouth -o "$TMP/mp4" \
			--format mp4 --audio "$wav"
		expect_rc 0 "render an MP4 with sound"
		streams=$(ffprobe -v error -show_entries stream=codec_type \
			-of csv=p=0 "$TMP/mp4/video.mp4" | sort | tr '\n' ' ')
		[ "$streams" = "audio video " ] && pass "MP4 has video and audio" ||
			fail "MP4 streams: '$streams'"
		frames=$(ffprobe -v error -select_streams v:0 -count_frames \
			-show_entries stream=nb_read_frames -of csv=p=0 \
			"$TMP/mp4/video.mp4")
		[ "$frames" = 456 ] && pass "MP4 has 456 frames" ||
			fail "MP4 has $frames frames"
		# The muxer's own choice of encoder: H.264 when ffmpeg has
		# libx264, MPEG-4 part 2 otherwise.
		want=mpeg4
		ffmpeg -hide_banner -encoders 2>/dev/null | grep -q ' libx264 ' &&
			want=h264
		codec=$(ffprobe -v error -select_streams v:0 -show_entries \
			stream=codec_name -of csv=p=0 "$TMP/mp4/video.mp4")
		[ "$codec" = "$want" ] && pass "MP4 video is $want" ||
			fail "MP4 video is '$codec', not $want"
		[ ! -e "$TMP/mp4/video.mp4.log" ] && pass "ffmpeg's log removed" ||
			fail "video.mp4.log left behind"
	else
		skip_part "the MP4 with sound (neither sox nor espeak-ng is installed)"
	fi
else
	skip_part "the MP4 (ffmpeg or ffprobe is not installed)"
fi

# ffmpeg missing: one clear line, nothing stored.
store_dump "$TMP/before"
PATH=/nonexistent "$AVANIM" -d "$DB" render --track "$TMP/track.csv" \
	--face mouth -o "$TMP/nompeg" --format mp4 >"$TMP/out" 2>"$TMP/err"
rc=$?
expect_rc 1 "mp4 without ffmpeg fails"
expect_err_line '^avanim: render: ffmpeg is not on the PATH' "says ffmpeg is missing"

# --- errors -----------------------------------------------------------
printf 'w,h1\n1,2\n3,4\n' >"$TMP/two.csv"
av render --track "$TMP/two.csv" --face mouth -o "$TMP/bad"
expect_rc 1 "a track with 2 columns"
expect_err_line 'two\.csv: 2 values a row, expected 3' "names the file and the problem"
printf 'h2,h1,w\n1,2,3\n4,5,6\n' >"$TMP/order.csv"
av render --track "$TMP/order.csv" --face mouth -o "$TMP/bad"
expect_rc 1 "a track whose header has its columns in another order"
expect_err_line 'order\.csv: its header names the columns h2,h1,w; a track.s are w,h1,h2' \
	"says so, not read by place"
printf 'w,h1,h2\n1,2,3\n4,x,6\n' >"$TMP/nan.csv"
av render --track "$TMP/nan.csv" --face mouth -o "$TMP/bad"
expect_rc 1 "a track with a non-number"
expect_err_line 'nan\.csv: line 3' "names the line"
av render --track "$TMP/track.csv" --face nobody -o "$TMP/bad"
expect_rc 1 "an unknown face"
expect_err_line "no face named 'nobody'" "names the face"
store_dump "$TMP/after"
cmp -s "$TMP/before" "$TMP/after" && pass "failed renders left the store alone" ||
	fail "the store changed: $(diff "$TMP/before" "$TMP/after" | head -5)"
printf ' "W" , "H1" ,"H2"\r\n1,2,3\r\n4,5,6\r\n' >"$TMP/quoted.csv"
av render --track "$TMP/quoted.csv" --face mouth -o "$TMP/quoted" --format png
expect_rc 0 "a header of w, h1, h2 quoted, in capitals, with CRLF"

av render --track "$TMP/track.csv" --face mouth
expect_rc 2 "no -o is a usage error"
av render --track "$TMP/track.csv" --face mouth -o "$TMP/x" --audio "$TMP/track.csv"
expect_rc 2 "--audio without mp4 is a usage error"
av render --track "$TMP/track.csv" --face mouth -o "$TMP/x" --format gif
expect_rc 2 "an unknown format is a usage error"
av render no-such-run --on ece/test --face mouth -o "$TMP/x"
expect_rc 1 "an unknown run"

# --- from a trained run -------------------------------------------------
# The same frames as predict's track given with --track.
av import mat "$MAT" --name ece
expect_rc 0 "import the MAT-file"
av train --train ece/train --valid ece/validate --name fast --algo ridge
expect_rc 0 "train a ridge mapping"
av render fast --on ece/test --face mouth -o "$TMP/run" --format y4m --json
expect_rc 0 "render RUN --on SET"
expect_out '"frames": 456' "456 frames, as ece/test has"
expect_out '"track": "fast on ece/test"' "the export names the run and set"
av predict fast --on ece/test -o "$TMP/pred.csv"
expect_rc 0 "predict the same track"
av render --track "$TMP/pred.csv" --face mouth -o "$TMP/pred" --format y4m
expect_rc 0 "render the predicted track"
cmp -s "$TMP/run/video.y4m" "$TMP/pred/video.y4m" &&
	pass "RUN --on SET renders what predict's track renders" ||
	fail "RUN --on SET and predict's track give different videos"
n=$(sqlite3 "$DB" "SELECT count(*) FROM export WHERE run_id IS NOT NULL AND set_id IS NOT NULL AND track = 'fast on ece/test'")
[ "$n" = 1 ] && pass "the export points at the run and the set" ||
	fail "$n exports point at the run and set"

# A scale that folds the lips over: a warning naming the frames, and
# the frames still made.
av render --track "$TMP/track.csv" --face mouth -o "$TMP/fold" --format y4m \
	--scale 6
expect_rc 0 "render with flipped triangles"
expect_err_line '^avanim: render: warning: flipped or degenerate triangles in [0-9]+ frames: [0-9]' \
	"warns with the frames"

# A rig file: checked at import, used by render.
cat >"$TMP/lips.rig" <<'EOF'
avanim-rig 1
vertices 33
clamp h2 -5 20
param w
1 -0.5 0
7  0.5 0
param h2
31 0 1
EOF
av import face --image "$FACE_IMG" --mesh "$FACE_MESH" \
	--name rigged --rig "$TMP/lips.rig"
expect_rc 0 "import a face with a rig file"
echo "9 0 1 2" >>"$TMP/lips.rig"
av import face --image "$FACE_IMG" --mesh "$FACE_MESH" \
	--name broken --rig "$TMP/lips.rig"
expect_rc 1 "a bad rig file"
expect_err_line 'lips\.rig: line 9: 4 fields, expected 3' "names the rig file and line"
av render --track "$TMP/one.csv" --face rigged -o "$TMP/rigged"
expect_rc 0 "render with a rig file"

# --- a killed render stays incomplete ---------------------------------
# A long track, killed once its export is recorded as running.
awk 'BEGIN { print "w,h1,h2"; for (t = 0; t < 2000000; t++) printf "%.3f,%.3f,%.3f\n", sin(t / 9), 0.5 * sin(t / 7), 0.2 }' >"$TMP/long.csv"
mkdir "$TMP/killed"
"$AVANIM" -d "$DB" render --track "$TMP/long.csv" --face mouth \
	-o "$TMP/killed" --format y4m >/dev/null 2>&1 &
pid=$!
i=0
until sqlite3 "$DB" "SELECT count(*) FROM export WHERE status = 'running'" \
	2>/dev/null | grep -q '^1$'; do
	i=$((i + 1))
	[ "$i" -gt 300 ] && break
	sleep 0.1
done
kill -9 "$pid" 2>/dev/null
wait "$pid" 2>/dev/null
av list exports
expect_rc 0 "list exports after the kill"
if grep "killed/video.y4m" "$TMP/out" | grep -q incomplete; then
	pass "the killed render is incomplete"
else
	fail "the killed render: $(grep killed "$TMP/out")"
fi
[ ! -e "$TMP/killed/video.y4m" ] && pass "the killed render left no video.y4m" ||
	fail "the killed render left a partial video.y4m"
av render --track "$TMP/track.csv" --face mouth -o "$TMP/killed" --format y4m
expect_rc 0 "a render into the killed render's folder"
ls -a "$TMP/killed" | grep -q avanim-tmp && fail "the killed render's temporary file is still there" ||
	pass "its temporary file was removed"

# --- without --face, and list exports -------------------------------
# No --face: the demo's drawn mouth (280 x 180), as animate draws it.
here=$(pwd)
cd "$TMP" || fail "cd $TMP"
av render --track track.csv -o "$TMP/drawn" --format y4m --json
expect_rc 0 "render without --face"
cd "$here" || fail "cd $here"
"$PY" -c 'import json, sys
e = json.load(open(sys.argv[1]))
sys.exit(not (e["width"], e["height"], e["face"]) == (280, 180, "demo-mouth"))' \
	"$TMP/out" 2>/dev/null &&
	pass "without --face the drawn mouth, 280 x 180" ||
	fail "render without --face: $(cat "$TMP/out")"
# A track whose name passes the line's room is cut in its middle, its
# start and end kept; the path stays whole.
long="$TMP/a-folder-of-takes-recorded-on-the-24th-of-december/track-of-the-take.csv"
mkdir -p "${long%/*}"
cp "$TMP/track.csv" "$long"
av render --track "$long" -o "$TMP/cut" --format y4m
expect_rc 0 "render a track of a long name"
av list exports
grep "$TMP/cut/video.y4m\$" "$TMP/out" | grep -q ' /tmp[^ ]*\.\.\.[^ ]*take\.csv  ' &&
	pass "list exports cuts the long track in its middle, the path whole" ||
	fail "list exports: $(grep "$TMP/cut" "$TMP/out")"
grep -q 'y4m  *demo-mouth  *track\.csv  ' "$TMP/out" &&
	pass "a track that fits is whole" ||
	fail "list exports: $(grep drawn "$TMP/out")"

finish
