#!/bin/sh
# A face of one's own, on data the test makes: the made course face (the
# demo's drawn mouth at the course's 130 x 79) enlarged 2x in colour, its
# mesh fitted to it by the corners, renders without --scale that match
# the made face's, the demo's drawn mouth as the default template, fits
# that are refused, the mouth's inside, frames at another size, colour
# in PNG and Y4M, and show --json and --sheet.
. "$top_srcdir/tests/lib.sh"
MKDATA="${MKDATA:-$(dirname "$AVANIM")/tests/mkdata}"
[ -x "$MKDATA" ] || skip "tests/mkdata is not built"
PY=${PYTHON3_SYSTEM:-/usr/bin/python3}
[ -x "$PY" ] && "$PY" -c 'import cv2, numpy' 2>/dev/null ||
	skip "no python3 with OpenCV and NumPy to read the frames"
FACEPY="$top_srcdir/tests/face.py"

# mkdata course writes a course-shaped face (mouth.png, mesh.txt) beside
# the course-shaped corpus.
"$MKDATA" course "$TMP" || fail "mkdata course"
"$PY" "$FACEPY" enlarge "$TMP/mouth.png" "$TMP/big.png" 2 || fail "enlarge"
av init
av import face --image "$TMP/mouth.png" --mesh "$TMP/mesh.txt" --name drawn
expect_rc 0 "import the drawn mouth with its mesh"

# The corners are vertices 1 and 7 of the mesh file (1-based), carried
# to the 2x image: 0-based, times 2, plus a half pixel.
corners=$(awk 'NR == 1 { n = 0 } { for (i = 1; i <= NF; i++) t[++n] = $i }
	END { printf "%.4f,%.4f,%.4f,%.4f", 2 * (t[2] - 1) + 0.5,
	    2 * (t[3] - 1) + 0.5, 2 * (t[14] - 1) + 0.5, 2 * (t[15] - 1) + 0.5 }' \
	"$TMP/mesh.txt")
av import face --image "$TMP/big.png" --mesh "$TMP/mesh.txt" --fit "$corners" \
	--name big
expect_rc 0 "import face --fit with the face's mesh as the template"
expect_out 'big +260 x 158 RGB +33 vertices +42 triangles +rig ece417 +scale 2$' \
	"the fitted face is RGB with scale 2"
av show big --json
cp "$TMP/out" "$TMP/big.json"
"$PY" "$FACEPY" fitted "$TMP/big.json" "$TMP/mesh.txt" 2 0.01 &&
	pass "every vertex where the mesh scaled 2x has it" ||
	fail "the fitted mesh is not the mesh scaled 2x"
expect_out '"scale": (2\.0|1\.99999)' "show --json has the scale"
expect_out '"role": "left mouth corner"' "show --json names the roles"
tr -d ' \n' <"$TMP/out" | grep -q '"inner_contour":\[1,24,25,26,27,28,7,33,32,31,30,29\]' &&
	pass "show --json gives the inner-lip contour" ||
	fail "show --json: no inner-lip contour"
grep -c '"role"' "$TMP/out" | grep -qx 33 && pass "33 vertices in the JSON" ||
	fail "not 33 vertices in show --json"
av show big --sheet "$TMP/mesh-sheet.png"
expect_rc 0 "show --sheet"
ihdr() { od -An -tu1 -j 16 -N 10 "$1" | tr -s ' ' | sed 's/^ //'; }
[ "$(ihdr "$TMP/mesh-sheet.png")" = "0 0 3 12 0 0 1 218 8 2" ] &&
	pass "the mesh sheet is the image at 780 x 474 in colour" ||
	fail "mesh sheet IHDR $(ihdr "$TMP/mesh-sheet.png")"
tail -1 "$TMP/out" | grep -qx "sheet  *$TMP/mesh-sheet.png" &&
	pass "show --sheet names the sheet in its last line, as render does" ||
	fail "show --sheet: the last line is $(tail -1 "$TMP/out")"
av show drawn --sheet "$TMP/x.png" --json
expect_rc 0 "--sheet with --json"
"$PY" -c 'import json, sys; print(json.load(open(sys.argv[1]))["sheet"])' \
	"$TMP/out" 2>/dev/null | grep -qx "$TMP/x.png" &&
	pass "show --sheet --json names the sheet" ||
	fail "show --sheet --json: no sheet key: $(tail -3 "$TMP/out")"
av show nonesuch --sheet "$TMP/y.png"
expect_rc 1 "--sheet of a missing face"
printf 'a,b\n1,2\n3,4\n' >"$TMP/a.csv"
av import csv --audio "$TMP/a.csv" --name aset --silence 0,0
expect_rc 0 "import a set"
av show aset --sheet "$TMP/z.png"
expect_rc 1 "--sheet of a set"
[ ! -s "$TMP/out" ] && [ ! -e "$TMP/z.png" ] &&
	pass "--sheet of a set is refused before anything is shown" ||
	fail "--sheet of a set printed $(wc -l <"$TMP/out") lines first"
expect_err_line "aset: --sheet draws a face's mesh, and this is a set" \
	"--sheet of a set: it says why"

# --lips at the template's own heights gives the same mesh; other
# heights move the lips' middles there.
lips=$(awk '{ for (i = 1; i <= NF; i++) t[++n] = $i }
	END { printf "%.4f,%.4f", 2 * (t[9] - 1) + 0.5,
	    (t[19] + t[21] - 2) + 0.5 }' "$TMP/mesh.txt")
av import face --image "$TMP/big.png" --mesh "$TMP/mesh.txt" --fit "$corners" \
	--lips "$lips" --name same
av show same --json
"$PY" "$FACEPY" fitted "$TMP/out" "$TMP/mesh.txt" 2 0.01 &&
	pass "--lips at the template's heights changes nothing" ||
	fail "--lips at the template's heights moved the mesh"
top=$(echo "$lips" | cut -d, -f1)
av import face --image "$TMP/big.png" --mesh "$TMP/mesh.txt" --fit "$corners" \
	--lips "$(echo "$top - 10" | bc),$(echo "$lips" | cut -d, -f2)" \
	--name taller
expect_rc 0 "--lips with a taller upper lip"
av show taller --json
y4=$(tr -d ' \n' <"$TMP/out" | sed 's/.*"n":4,"x":[^,]*,"y":\([^,]*\),.*/\1/')
awk -v y="$y4" -v t="$top" 'BEGIN { exit !(y - (t - 10) < 0.01 && (t - 10) - y < 0.01) }' &&
	pass "vertex 4 is at the TOP given" || fail "vertex 4 at y $y4, not $top - 10"

# With no --mesh the template is the demo's drawn mouth (280 x 180, its
# corners 152 px apart): placed on the enlarged face padded into a
# larger picture, its corners land where they were asked to.
"$PY" "$FACEPY" pad "$TMP/big.png" "$TMP/canvas.png" 700 500 220 170
pc=$(echo "$corners" | awk -F, '{ printf "%.4f,%.4f,%.4f,%.4f", $1 + 220, $2 + 170, $3 + 220, $4 + 170 }')
av import face --image "$TMP/canvas.png" --fit "$pc" --name canvas
expect_rc 0 "import face --fit with the demo's drawn mouth as the template"
av show canvas --json
tr -d ' \n' <"$TMP/out" | sed 's/.*"n":1,"x":\([^,]*\),"y":\([^,]*\),.*"n":7,"x":\([^,]*\),"y":\([^,]*\),.*/\1 \2 \3 \4/' |
	awk -v c="$pc" '{ split(c, w, ","); d = 0; for (i = 1; i <= 4; i++) d += ($i - w[i]) ^ 2
	    exit !(d < 1e-6) }' && pass "the template's corners are at the points given" ||
	fail "the drawn template's corners are not where they were asked"
expect_out '"mesh_source": "the demo.s drawn mouth"' "the face says its template"
expect_out '"scale": 0\.92' "its scale is the ratio of the mouth widths"

# A close-up framed tighter than the template: the fixed outer points
# that would leave the image are on its edge, the lips where asked, and
# it renders.
av import face --image "$TMP/big.png" --mesh "$TMP/mesh.txt" \
	--fit 20,74,240,74 --name wide
expect_rc 0 "a fit whose fixed outer points would leave the image"
av show wide --json
tr -d ' \n' <"$TMP/out" | grep -o '"n":[0-9]*,"x":[^,]*,"y":[^,}]*' |
	sed 's/"n":\([0-9]*\),"x":\([^,]*\),"y":\(.*\)/\1 \2 \3/' >"$TMP/wide.xy"
awk 'function near(a, b) { return a - b < 1e-6 && b - a < 1e-6 }
    $2 < 0 || $3 < 0 || $2 > 259 || $3 > 157 { bad = 1 }
    $1 == 12 && near($2, 0) && near($3, 0) { corner = 1 }
    ($1 == 1 && near($2, 20) && near($3, 74)) ||
    ($1 == 7 && near($2, 240) && near($3, 74)) { c++ }
    END { exit !(NR == 33 && !bad && corner && c == 2) }' "$TMP/wide.xy" &&
	pass "its outer points are on the image's edge, its corners where given" ||
	fail "the close-up's mesh: $(tr '\n' ' ' <"$TMP/wide.xy" | head -c 300)"
printf 'w,h1,h2\n0,0,0\n-4,2,12\n' >"$TMP/open.csv"
av render --track "$TMP/open.csv" --face wide -o "$TMP/wide"
expect_rc 0 "render on the close-up"

# Fits that cannot be: the lips would leave the image, a triangle would
# flip; one line, the store as it was.
store_dump "$TMP/before"
expect_refused 'big\.png: the fitted mesh puts vertex [0-9]+ \(outer upper lip[^)]*\) at x -?[0-9.]+, y -?[0-9.]+, outside the 260 x 158 image' \
	"a fit whose lips leave the image" \
	import face --image "$TMP/big.png" --mesh "$TMP/mesh.txt" \
	--fit 60,3,200,3 --name high
expect_refused 'big\.png: the fitted mesh flips triangle [0-9]+ \(vertices [0-9]+, [0-9]+, [0-9]+\) at vertex [0-9]+ \(' \
	"a fit that flips a triangle" \
	import face --image "$TMP/big.png" --mesh "$TMP/mesh.txt" \
	--fit "$corners" --lips 90,60 --name flipped
expect_refused 'the first corner must be the left one' "corners right to left" \
	import face --image "$TMP/big.png" --fit 200,74,60,74 --name backwards
store_dump "$TMP/after"
cmp -s "$TMP/before" "$TMP/after" && pass "the store is unchanged" ||
	fail "a refused fit changed the store"
av import face --image "$TMP/big.png" --fit 1,2,3 --name bad
expect_rc 2 "--fit with three numbers"
av import face --image "$TMP/big.png" --mesh "$TMP/mesh.txt" --lips 1,2 --name bad
expect_rc 2 "--lips without --fit"

# Renders on the fitted face need no --scale: scaled back to 280 x 180
# they match the drawn face's renders on the covered pixels.
awk 'BEGIN { print "w,h1,h2"; print "0,0,0"
	for (i = 1; i < 8; i++) printf "%.3f,%.3f,%.3f\n", -4 * sin(i), 2 * sin(i * 0.7), 8 + 8 * sin(i * 0.9) }' \
	>"$TMP/track.csv"
av render --track "$TMP/track.csv" --face drawn -o "$TMP/r1"
av render --track "$TMP/track.csv" --face drawn -o "$TMP/r1m" --interior black \
	--outside black
av render --track "$TMP/track.csv" --face big -o "$TMP/r2" --size 130x79 --json
expect_rc 0 "render the fitted face at 130 x 79"
expect_out '"width": 130' "the export records 130 wide"
matched=0
for f in 0000 0003 0005 0007; do
	"$PY" "$FACEPY" match "$TMP/r1/frame_$f.png" "$TMP/r2/frame_$f.png" \
		"$TMP/r1m/frame_$f.png" && matched=$((matched + 1))
done
[ "$matched" -eq 4 ] && pass "renders match the drawn face's within a level" ||
	fail "$matched of 4 frames match"
got=$(ihdr "$TMP/r2/frame_0003.png")
[ "$got" = "0 0 0 130 0 0 0 79 8 2" ] && pass "colour PNG frames, 130 x 79" ||
	fail "frame IHDR $got"

# The mouth's inside, on a frame with h2 = 10 px.
printf 'w,h1,h2\n0,0,0\n-2,1,10\n' >"$TMP/open.csv"
for i in drawn source black; do
	av render --track "$TMP/open.csv" --face drawn -o "$TMP/i-$i" --interior $i
	expect_rc 0 "--interior $i"
done
av render --track "$TMP/open.csv" --face drawn -o "$TMP/i-default"
cmp -s "$TMP/i-default/frame_0001.png" "$TMP/i-drawn/frame_0001.png" &&
	pass "drawn is the default for the ece417 rig" || fail "the default is not drawn"
cmp -s "$TMP/i-default/frame_0000.png" "$TMP/i-source/frame_0000.png" &&
	pass "a neutral frame is untouched by the interior" ||
	fail "the interior changed a neutral frame"
"$PY" "$FACEPY" inside "$TMP/i-drawn/frame_0001.png" "$TMP/i-source/frame_0001.png" \
	"$TMP/i-black/frame_0001.png" && pass "the inside is dark and no copy of the lips" ||
	fail "the drawn inside"
"$PY" "$FACEPY" inside "$TMP/i-source/frame_0001.png" "$TMP/i-source/frame_0001.png" \
	"$TMP/i-black/frame_0001.png" && fail "the check passes --interior source" ||
	pass "the check fails on --interior source (the closed lips)"
"$PY" "$FACEPY" png 40 20 30 60 220 "$TMP/blue.png"
av render --track "$TMP/open.csv" --face big -o "$TMP/i-file" --interior "$TMP/blue.png"
expect_rc 0 "--interior FILE"
av render --track "$TMP/open.csv" --face big -o "$TMP/i-bsrc" --interior source
av render --track "$TMP/open.csv" --face big -o "$TMP/i-bblk" --interior black
"$PY" "$FACEPY" tinted "$TMP/i-file/frame_0001.png" "$TMP/i-bsrc/frame_0001.png" \
	"$TMP/i-bblk/frame_0001.png" && pass "the picture shows in the opening" ||
	fail "--interior FILE does not show the picture"
expect_refused "nothere\\.png" "--interior with a missing file" \
	render --track "$TMP/open.csv" --face big -o "$TMP/i-none" \
	--interior "$TMP/nothere.png"

# A rig file without an inner contour keeps the old look by default and
# refuses a drawn inside; with one, it draws.
{ echo "avanim-rig 1"; echo "vertices 33"; echo "param h2"; echo "31 0 1"; } >"$TMP/rig1"
{ echo "avanim-rig 1"; echo "vertices 33"
  echo "inner 1 24 25 26 27 28 7 33 32 31 30 29"; echo "param h2"; echo "31 0 1"; } >"$TMP/rig2"
av import face --image "$TMP/mouth.png" --mesh "$TMP/mesh.txt" --rig "$TMP/rig1" --name plain
av import face --image "$TMP/mouth.png" --mesh "$TMP/mesh.txt" --rig "$TMP/rig2" --name inner
av render --track "$TMP/open.csv" --face plain -o "$TMP/p1"
expect_rc 0 "a rig without an inner contour renders"
expect_refused "face 'plain': its rig names no inner-lip contour" \
	"--interior drawn without an inner contour" \
	render --track "$TMP/open.csv" --face plain -o "$TMP/p2" --interior drawn
av render --track "$TMP/open.csv" --face inner -o "$TMP/p3"
av render --track "$TMP/open.csv" --face inner -o "$TMP/p3s" --interior source
cmp -s "$TMP/p3/frame_0001.png" "$TMP/p3s/frame_0001.png" &&
	fail "a rig file with an inner contour does not draw the inside" ||
	pass "a rig file with an inner contour draws the inside"

# --zoom and --size: the frames, the Y4M and the MP4 at the size asked,
# and the export records what was written (an odd side padded by one).
av render --track "$TMP/open.csv" --face drawn -o "$TMP/z" --zoom 1.5 --json
expect_out '"width": 195' "--zoom 1.5 records 195 wide"
[ "$(ihdr "$TMP/z/frame_0001.png")" = "0 0 0 195 0 0 0 119 8 0" ] &&
	pass "--zoom 1.5 writes 195 x 119 frames" || fail "zoomed IHDR $(ihdr "$TMP/z/frame_0001.png")"
av render --track "$TMP/open.csv" --face big -o "$TMP/y" --format y4m --size 141x91
expect_rc 0 "a colour Y4M at 141 x 91"
head -1 "$TMP/y/video.y4m" | grep -q 'W141 H91 .*C420jpeg' &&
	pass "the Y4M says 141 x 91 in 4:2:0" || fail "Y4M header $(head -1 "$TMP/y/video.y4m")"
hdr=$(head -1 "$TMP/y/video.y4m" | wc -c)
# The second frame's chroma: a colour face is not gray (128) there.
u=$(tail -c +$((hdr + 2 * 6 + 2 * 141 * 91 + 2 * 71 * 46 + 1)) "$TMP/y/video.y4m" |
	head -c $((71 * 46)) | od -An -tu1 -v | tr -s ' ' '\n' | grep -cv '^128$\|^$')
[ "$u" -gt 1000 ] && pass "the Y4M has colour" || fail "U plane gray ($u values off 128)"
if command -v ffmpeg >/dev/null 2>&1 && command -v ffprobe >/dev/null 2>&1; then
	av render --track "$TMP/open.csv" --face big -o "$TMP/m" --format mp4 \
		--size 141x91 --json
	expect_rc 0 "an MP4 at an odd size"
	rec=$(grep -E '"(width|height)"' "$TMP/out" | tr -dc '0-9\n' | paste -sd,)
	got=$(ffprobe -v error -select_streams v:0 -show_entries stream=width,height \
		-of csv=p=0 "$TMP/m/video.mp4")
	[ "$rec" = "142,92" ] && [ "$got" = "$rec" ] &&
		pass "the MP4 is padded to 142 x 92 and the export says so" ||
		fail "recorded $rec, ffprobe $got"
	# The padding copies the last column and row: the frame's own last
	# column is there, and no black edge.
	av render --track "$TMP/open.csv" --face big -o "$TMP/mp" --size 141x91
	ffmpeg -loglevel error -y -i "$TMP/m/video.mp4" -frames:v 1 \
		"$TMP/m0.png" || fail "ffmpeg cannot read the odd MP4's frame"
	"$PY" -c 'import sys, cv2, numpy as np
v = cv2.imread(sys.argv[1]).astype(int); f = cv2.imread(sys.argv[2]).astype(int)
d = lambda a, b: float(np.abs(a - b).mean())
got = (d(v[:91, 140], f[:, 140]), d(v[:91, 141], f[:, 140]), d(v[91, :141], f[90]))
print("MP4 against PNG: last column %.1f, pad column %.1f, pad row %.1f" % got)
sys.exit(not (v.shape[:2] == (92, 142) and max(got) < 8))' \
		"$TMP/m0.png" "$TMP/mp/frame_0000.png" &&
		pass "the odd MP4 keeps its last column and pads with copies" ||
		fail "the odd MP4's edge is not the frame's"
	av list exports --json
	grep -q '"width": 142' "$TMP/out" && pass "list exports has the MP4's size" ||
		fail "list exports: $(grep width "$TMP/out" | tail -1)"
else
	echo "ffmpeg or ffprobe is not installed: not checking MP4 sizes"
fi
# A CMYK JPEG (as print work and some editors save) is read as RGB in
# its own colours: its neutral frame is the RGB image's.
if "$PY" -c 'import PIL' 2>/dev/null; then
	"$PY" -c 'import sys; from PIL import Image
Image.open(sys.argv[1]).convert("CMYK").save(sys.argv[2], quality=95)' \
		"$TMP/big.png" "$TMP/cmyk.jpg" || fail "write the CMYK JPEG"
	av import face --image "$TMP/cmyk.jpg" --mesh "$TMP/mesh.txt" --name cmyk
	expect_rc 0 "import face of a CMYK JPEG"
	expect_out '^cmyk .*260 x 158 RGB' "it is an RGB face"
	printf 'w,h1,h2\n0,0,0\n' >"$TMP/rest.csv"
	av render --track "$TMP/rest.csv" --face cmyk -o "$TMP/cmyk" \
		--interior source
	expect_rc 0 "render the CMYK face"
	"$PY" -c 'import sys, cv2, numpy as np
a = cv2.imread(sys.argv[1]).astype(int); b = cv2.imread(sys.argv[2]).astype(int)
d = np.abs(a - b)
print("CMYK against RGB: mean %.2f, max %d" % (d.mean(), d.max()))
sys.exit(not (a.shape == b.shape and d.mean() < 2 and d.max() < 40))' \
		"$TMP/cmyk/frame_0000.png" "$TMP/big.png" &&
		pass "the CMYK face has the RGB image's colours" ||
		fail "the CMYK face's colours are not the image's"
else
	echo "no Pillow to write a CMYK JPEG: not checking one"
fi
av render --track "$TMP/open.csv" --face drawn -o "$TMP/bad" --zoom 2 --size 10x10
expect_rc 2 "--zoom and --size together"
av render --track "$TMP/open.csv" --face drawn -o "$TMP/bad" --size 10
expect_rc 2 "--size without a height"
finish
