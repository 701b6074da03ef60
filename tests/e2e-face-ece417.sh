#!/bin/sh
# The course's mouth as a photo of one's own: mouth.png enlarged 4x in
# colour, the course mesh fitted to it from two corner points measured by
# hand, renders without --scale that match the course face's, frames at
# 4x (520 x 316) and an MP4 whose size is the one recorded, and the open
# mouth's inside on a frame with h2 >= 8 px.
. "$top_srcdir/tests/lib.sh"
need_ece417
PY=${PYTHON3_SYSTEM:-/usr/bin/python3}
[ -x "$PY" ] && "$PY" -c 'import cv2, numpy' 2>/dev/null ||
	skip "no python3 with OpenCV and NumPy to read the frames"
FACEPY="$top_srcdir/tests/face.py"
MESH="$ECE417_DIR/mesh.txt"

"$PY" "$FACEPY" enlarge "$ECE417_DIR/mouth.png" "$TMP/mouth4.png" 4 ||
	fail "enlarge mouth.png"
av init
av import face --image "$ECE417_DIR/mouth.png" --mesh "$MESH" --name course
expect_rc 0 "import the course face"
av import face --image "$ECE417_DIR/mouth.jpg" --mesh "$MESH" --name course-jpg
expect_rc 0 "import the course face from mouth.jpg"

# The mouth corners in mouth4.png, read off the picture by hand (0-based
# pixels): where the lip line ends on the left and on the right.
CORNERS=110,158,414,158
av import face --image "$TMP/mouth4.png" --mesh "$MESH" --fit "$CORNERS" \
	--name mine
expect_rc 0 "import face --fit on the 4x colour mouth"
expect_out 'mine +520 x 316 RGB .* scale 4$' "RGB, scale 4"
av show mine --json
"$PY" "$FACEPY" fitted "$TMP/out" "$MESH" 4 1.5 &&
	pass "every vertex within 1.5 px of the course mesh scaled 4x" ||
	fail "the fit is farther than 1.5 px from the course mesh scaled 4x"

# A track in the data's ranges: rendered on the fitted face with no
# --scale and scaled back to 130 x 79, it matches the course face's
# renders on the pixels the triangles cover.
awk 'BEGIN { print "w,h1,h2"; print "0,0,0"
	for (i = 1; i < 10; i++) printf "%.3f,%.3f,%.3f\n", -3 + 4 * sin(i), 1.5 * sin(i * 0.7), 8 + 8 * sin(i * 1.1) }' \
	>"$TMP/track.csv"
av render --track "$TMP/track.csv" --face course -o "$TMP/c"
av render --track "$TMP/track.csv" --face course -o "$TMP/cm" --interior black \
	--outside black
av render --track "$TMP/track.csv" --face mine -o "$TMP/m" --size 130x79
expect_rc 0 "render the fitted face back at 130 x 79"
matched=0
for f in 0 1 2 3 4 5 6 7 8 9; do
	"$PY" "$FACEPY" match "$TMP/c/frame_000$f.png" "$TMP/m/frame_000$f.png" \
		"$TMP/cm/frame_000$f.png" && matched=$((matched + 1))
done
[ "$matched" -eq 10 ] && pass "all 10 frames match the course face's" ||
	fail "$matched of 10 frames match the course face's"
# The face's own scale is what makes them match: --scale 1 does not.
av render --track "$TMP/track.csv" --face mine -o "$TMP/s1" --size 130x79 --scale 1
"$PY" "$FACEPY" match "$TMP/c/frame_0005.png" "$TMP/s1/frame_0005.png" \
	"$TMP/cm/frame_0005.png" && fail "--scale 1 matches too" ||
	pass "--scale 1 overrides the face's scale and does not match"

# --zoom 4: 520 x 316 frames; the MP4 is as large as the record says.
ihdr() { od -An -tu1 -j 16 -N 10 "$1" | tr -s ' ' | sed 's/^ //'; }
av render --track "$TMP/track.csv" --face course -o "$TMP/z" --zoom 4 --json
expect_rc 0 "render --zoom 4"
[ "$(ihdr "$TMP/z/frame_0003.png")" = "0 0 2 8 0 0 1 60 8 0" ] &&
	pass "--zoom 4 writes 520 x 316 frames" ||
	fail "zoomed frame IHDR $(ihdr "$TMP/z/frame_0003.png")"
expect_out '"width": 520' "the export records 520 wide"
expect_out '"height": 316' "the export records 316 high"
if command -v ffmpeg >/dev/null 2>&1 && command -v ffprobe >/dev/null 2>&1; then
	for what in "course --zoom 4" "course" "mine"; do
		set -- $what
		av render --track "$TMP/track.csv" --face "$@" -o "$TMP/v" --replace \
			--format mp4 --json
		rec=$(grep -E '"(width|height)"' "$TMP/out" | tr -dc '0-9\n' |
			paste -sd,)
		got=$(ffprobe -v error -select_streams v:0 \
			-show_entries stream=width,height -of csv=p=0 \
			"$TMP/v/video.mp4")
		[ -n "$got" ] && [ "$got" = "$rec" ] &&
			pass "MP4 of $what: ffprobe's size $got is the recorded one" ||
			fail "MP4 of $what: ffprobe $got, recorded $rec"
	done
	[ "$got" = "520,316" ] && pass "the fitted face's MP4 is 520 x 316" ||
		fail "the fitted face's MP4 is $got"
	av render --track "$TMP/track.csv" --face course -o "$TMP/v" --replace \
		--format mp4 --json
	expect_out '"height": 80' "the 130 x 79 face's MP4 is padded to 80 high"
else
	echo "ffmpeg or ffprobe is not installed: not checking MP4 sizes"
fi

# The mouth open by h2 = 10 px: its inside is darker than the lips and
# is not the neutral image's closed lips.
printf 'w,h1,h2\n0,0,0\n-2,1,10\n' >"$TMP/open.csv"
for i in drawn source black; do
	av render --track "$TMP/open.csv" --face course -o "$TMP/i-$i" --interior $i
done
"$PY" "$FACEPY" inside "$TMP/i-drawn/frame_0001.png" "$TMP/i-source/frame_0001.png" \
	"$TMP/i-black/frame_0001.png" &&
	pass "the course face's open mouth shows a dark inside, not the closed lips" ||
	fail "the course face's open mouth"
for i in drawn source black; do
	av render --track "$TMP/open.csv" --face mine -o "$TMP/j-$i" --interior $i
done
"$PY" "$FACEPY" inside "$TMP/j-drawn/frame_0001.png" "$TMP/j-source/frame_0001.png" \
	"$TMP/j-black/frame_0001.png" &&
	pass "the fitted colour face's open mouth too" ||
	fail "the fitted face's open mouth"
finish
