#!/bin/sh
# import face --fit auto: the face found by the cascade detector, the
# mouth by its colour, on portraits the test draws (at 512 x 512 and
# 1024 x 768, the mouth where the drawing put it) and on a real photo
# when a Debian package has one; refused in one line with no face, or
# on a gray image.
. "$top_srcdir/tests/lib.sh"
PY=${PYTHON3_SYSTEM:-/usr/bin/python3}
[ -x "$PY" ] && "$PY" -c 'import cv2, numpy' 2>/dev/null ||
	skip "no python3 with OpenCV and NumPy to draw the portraits"
PORTRAIT="$top_srcdir/tests/portrait.py"

av init
"$PY" "$PORTRAIT" "$TMP/p512.png" 512 512 256 240 1.6 >"$TMP/p512.txt" ||
	fail "draw the 512 x 512 portrait"
av import face --image "$TMP/p512.png" --fit auto --name p512
if grep -q 'built without face detection' "$TMP/err"; then
	expect_err_line 'install the Debian packages libopencv-dev and opencv-data' \
		"without OpenCV, --fit auto names the packages"
	skip "avanim was built without OpenCV: the detector itself is not tested"
fi

# near FOUND WANT TOL: |FOUND - WANT| <= TOL.
near() {
	awk -v a="$1" -v b="$2" -v t="$3" 'BEGIN { d = a - b; if (d < 0) d = -d;
	    exit !(d <= t) }'
}
# check_found NAME TRUTH: the "found:" line in $TMP/out against the
# truth "X1 Y1 X2 Y2 TOP BOTTOM": corners within 3 px (or 5% of the
# mouth's width, when more), the lips within 3 px; then the fitted
# mesh's corners (vertices 1 and 7) where the corners were found.
check_found() {
	set -- "$1" $2
	name=$1
	line=$(grep '^found:' "$TMP/out")
	[ -n "$line" ] || { fail "$name: --fit auto says nothing of what it found"; return; }
	f=$(echo "$line" | sed -n 's/.*corners \([0-9.]*\),\([0-9.]*\) \([0-9.]*\),\([0-9.]*\)  lips \([0-9.]*\),\([0-9.]*\).*/\1 \2 \3 \4 \5 \6/p')
	set -- "$name" $f "$2" "$3" "$4" "$5" "$6" "$7"
	tol=$(awk -v a="$8" -v b="${10}" 'BEGIN { t = 0.05 * (b - a); print (t > 3 ? t : 3) }')
	if near "$2" "$8" "$tol" && near "$3" "$9" "$tol" &&
	    near "$4" "${10}" "$tol" && near "$5" "${11}" "$tol"; then
		pass "$1: the corners found ($2,$3 $4,$5) are within $tol px of the mouth's"
	else
		fail "$1: corners found $2,$3 $4,$5, drawn at $8,$9 ${10},${11}"
	fi
	if near "$6" "${12}" 3 && near "$7" "${13}" 3; then
		pass "$1: the lips found ($6, $7) are within 3 px of the mouth's"
	else
		fail "$1: lips found at $6, $7, drawn at ${12}, ${13}"
	fi
	echo "$line" | grep -q 'confidence 0\.[0-9][0-9]' &&
		pass "$1: it says how sure it is" || fail "$1: no confidence in: $line"
}

expect_rc 0 "import face --fit auto on the 512 x 512 portrait"
check_found "512 x 512" "$(cat "$TMP/p512.txt")"
expect_out '^p512 .*512 x 512 RGB' "the face is imported"

"$PY" "$PORTRAIT" "$TMP/p1024.png" 1024 768 500 380 2.2 >"$TMP/p1024.txt" ||
	fail "draw the 1024 x 768 portrait"
av import face --image "$TMP/p1024.png" --fit auto --name p1024
expect_rc 0 "import face --fit auto on the 1024 x 768 portrait"
check_found "1024 x 768" "$(cat "$TMP/p1024.txt")"
# The mesh is placed on what was found: its corners are vertices 1 and 7.
av show p1024 --json
corners=$(jq -r '.mesh.vertices as $v | "\($v[0].x) \($v[0].y) \($v[6].x) \($v[6].y)"' "$TMP/out" 2>/dev/null)
if [ -n "$corners" ]; then
	set -- $corners $(cat "$TMP/p1024.txt")
	near "$1" "$5" 3 && near "$3" "$7" 3 && pass "the fitted mesh's corners are the mouth's" ||
		fail "the fitted mesh's corners $1,$2 $3,$4 are not the mouth's"
else
	fail "show --json has no mesh vertices"
fi

# The mouth of the 1024 x 768 photo, drawn enlarged with its numbers
# (test-meshdraw checks that they keep apart): a picture of the mouth's
# box, many times larger than the mouth.
av show p1024 --sheet "$TMP/mouth.png" --crop mouth
expect_rc 0 "show --sheet --crop mouth"
size=$("$PY" -c 'import cv2, sys; i = cv2.imread(sys.argv[1]); print(i.shape[1], i.shape[0])' "$TMP/mouth.png" 2>/dev/null)
set -- $size $(cat "$TMP/p1024.txt")
[ "${1:-0}" -ge 600 ] && [ "${1:-0}" -le 1100 ] &&
    awk -v w="$1" -v m="$5" -v a="$3" 'BEGIN { exit !(w > 4 * (m - a)) }' &&
	pass "the mouth's sheet is ${1:-?} px wide, the mouth $(($5 - $3)) px" ||
	fail "the mouth's sheet is ${size:-not there}"
av show p1024 --sheet "$TMP/box.png" --crop 400,400,100,50
expect_rc 0 "show --sheet --crop X,Y,W,H"
size=$("$PY" -c 'import cv2, sys; i = cv2.imread(sys.argv[1]); print(i.shape[1], i.shape[0])' "$TMP/box.png" 2>/dev/null)
[ "$size" = "800 400" ] && pass "a 100 x 50 box is drawn 8 times larger" ||
	fail "a 100 x 50 box gave ${size:-nothing}"
av show p1024 --crop mouth
expect_rc 2 "--crop without --sheet is a usage error"
av show p1024 --sheet "$TMP/bad.png" --crop 1,2,0,4
expect_rc 2 "--crop with a side of 0 is a usage error"

# A smaller mouth, nearer the issue's 40 px in a 512 x 512 photo.
"$PY" "$PORTRAIT" "$TMP/small.png" 512 512 256 256 1.0 >"$TMP/small.txt" ||
	fail "draw the small portrait"
av import face --image "$TMP/small.png" --fit auto --name small
expect_rc 0 "import face --fit auto with a 60 px mouth"
check_found "60 px mouth" "$(cat "$TMP/small.txt")"

# A mouth open at rest: the opening between the lips is found and the
# inner lips placed on it.
"$PY" "$PORTRAIT" "$TMP/open.png" 512 512 256 256 2.0 open >"$TMP/open.txt" ||
	fail "draw the open portrait"
av import face --image "$TMP/open.png" --fit auto --name open
expect_rc 0 "import face --fit auto on a mouth open at rest"
set -- $(cat "$TMP/open.txt")
check_found "open mouth" "$1 $2 $3 $4 $5 $6"
found=$(sed -n 's/.*  open \([0-9.]*\),\([0-9.]*\) .*/\1 \2/p' "$TMP/out")
set -- $found $7 $8
if [ -n "$found" ] && near "$1" "$3" 3 && near "$2" "$4" 3; then
	pass "the opening found ($1, $2) is within 3 px of the drawn one ($3, $4)"
else
	fail "the opening found: '${found}', drawn at $3, $4"
fi
expect_out '--inner [0-9]+,[0-9]+ with the right pixels' "it says how to correct the inner lips"

# The detector is a program of its own (avanim never loads OpenCV): its
# answer is checked, not trusted. A copy of avanim beside a detector that
# answers a box outside the picture, and one that fails.
mkdir -p "$TMP/bin"
cp "$AVANIM" "$TMP/bin/avanim"
printf '#!/bin/sh\ncat >/dev/null\necho "face 10 10 99999 5"\n' >"$TMP/bin/avanim-facedetect"
chmod +x "$TMP/bin/avanim-facedetect"
AVANIM="$TMP/bin/avanim" expect_refused "p512\\.png: the face detector's answer is not understood" \
	"a detector's box outside the picture" import face --image "$TMP/p512.png" --fit auto --name liar
printf '#!/bin/sh\ncat >/dev/null\necho "cascade broken" >&2\nexit 1\n' >"$TMP/bin/avanim-facedetect"
AVANIM="$TMP/bin/avanim" expect_refused "p512\\.png: the face detector failed: cascade broken" \
	"a detector that fails" import face --image "$TMP/p512.png" --fit auto --name broken
ldd "$AVANIM" 2>/dev/null | grep -q opencv && fail "avanim itself links OpenCV" ||
	pass "avanim itself does not link OpenCV"

# No face: one line, exit 1, nothing imported.
"$PY" "$PORTRAIT" "$TMP/none.png" 512 512 none || fail "draw the empty picture"
expect_refused "none\.png: no face found" "no face" import face --image "$TMP/none.png" --fit auto --name none
# A gray photo: the lips are found by colour.
"$PY" -c 'import cv2, sys; cv2.imwrite(sys.argv[2], cv2.imread(sys.argv[1], 0))' \
	"$TMP/p512.png" "$TMP/gray.png"
expect_refused "gray\.png: .*this image is gray" "a gray photo" import face --image "$TMP/gray.png" --fit auto --name gray

# A real portrait from a Debian package: scikit-image's astronaut (Eileen
# Collins, NASA), smiling with her teeth showing. Its mouth, read off the
# picture at 16x: corners 202.5,139.8 and 245,140.6; at the middle the
# upper lip's outer edge 139.5 and the lower lip's 153.8.
ASTRO=/usr/lib/python3/dist-packages/skimage/data/astronaut.png
if [ -f "$ASTRO" ]; then
	av import face --image "$ASTRO" --fit auto --name astronaut
	expect_rc 0 "import face --fit auto on the astronaut photo"
	check_found "astronaut photo" "202.5 139.8 245 140.6 139.5 153.8"
else
	skip "the rest passed, but there is no $ASTRO (the Debian package python3-skimage) for the real photo"
fi
finish
