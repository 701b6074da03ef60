#!/bin/sh
# Photos stored sideways with an EXIF orientation, as phones store them:
# import face turns them upright as a viewer shows them. On a portrait
# the test draws (400 x 560), stored as orientations 6, 3, 8 (turned) and
# 5 and 2 (mirrored) in JPEG and as all eight in PNG's eXIf: the stored
# face is the upright one, --fit auto finds the mouth where it is upright,
# the corners given are the upright image's pixels, the mouth's inside
# picture is turned too, and a damaged block is ignored with a warning,
# in a face's photo and in the mouth's inside picture.
. "$top_srcdir/tests/lib.sh"
PY=${PYTHON3_SYSTEM:-/usr/bin/python3}
[ -x "$PY" ] && "$PY" -c 'import cv2, numpy, PIL' 2>/dev/null ||
	skip "no python3 with OpenCV, NumPy and Pillow to draw the photos"
ORIENT="$top_srcdir/tests/orient.py"

"$PY" "$top_srcdir/tests/portrait.py" "$TMP/up.png" 400 560 200 310 1.6 \
	>"$TMP/up.txt" || fail "draw the portrait"
mkdir "$TMP/p"
"$PY" "$ORIENT" make "$TMP/up.png" "$TMP/p" 1 2 3 4 5 6 7 8 ||
	fail "make the photos"
printf 'w,h1,h2\n0,0,0\n' >"$TMP/neutral.csv"
av init

# neutral NAME: the face's neutral image, as its frame at the neutral
# parameters (the neutral image exactly), in $TMP/n-NAME.png.
neutral() {
	av render --track "$TMP/neutral.csv" --face "$1" -o "$TMP/r-$1" \
		--interior source
	[ "$rc" -eq 0 ] && mv "$TMP/r-$1/frame_0000.png" "$TMP/n-$1.png" ||
		fail "render $1: $(head -c 300 "$TMP/err")"
}
# found: the corners and lips of the "found:" line in $TMP/out.
found() {
	sed -n 's/^found:.*  corners \([0-9., ]*\)  lips \([0-9.,]*\) .*/\1 \2/p' \
		"$TMP/out"
}

av import face --image "$TMP/p/up.jpg" --fit auto --name up
if grep -q 'built without face detection' "$TMP/err"; then
	skip "avanim was built without OpenCV: --fit auto is not tested here"
fi
expect_rc 0 "import face --fit auto on the upright JPEG"
up_found=$(found)
[ -n "$up_found" ] || fail "the upright JPEG: nothing found"
neutral up

for n in 6 3 8 5 2; do
	av import face --image "$TMP/p/o$n.jpg" --fit auto --name o$n
	expect_rc 0 "orientation $n: import face --fit auto"
	[ -s "$TMP/err" ] && fail "orientation $n: stderr: $(head -c 300 "$TMP/err")"
	expect_out "^o$n +400 x 560 RGB" "orientation $n: the face is 400 x 560, upright"
	f=$(found)
	[ "$f" = "$up_found" ] &&
		pass "orientation $n: the mouth is found where it is upright ($f)" ||
		fail "orientation $n: found '$f', upright '$up_found'"
	neutral o$n
	# The same JPEG pixels without the EXIF block, as avanim reads
	# them stored, turned upright by Pillow: exactly the stored face.
	av import face --image "$TMP/p/r$n.jpg" --fit 100,100,200,100 --name r$n
	expect_rc 0 "orientation $n: the same pixels with no EXIF"
	neutral r$n
	"$PY" "$ORIENT" upright "$TMP/n-r$n.png" $n "$TMP/u$n.png"
	d=$("$PY" "$ORIENT" diff "$TMP/n-o$n.png" "$TMP/u$n.png")
	[ "$d" = "400 560 0 0.000" ] &&
		pass "orientation $n: the stored face is the stored pixels turned as a viewer shows them" ||
		fail "orientation $n: the stored face against the stored pixels turned upright: $d"
	# Against the upright photo: JPEG coded the turned pixels in other
	# blocks, so they differ by a few levels at edges.
	set -- $("$PY" "$ORIENT" diff "$TMP/n-o$n.png" "$TMP/n-up.png") - - - -
	[ "$1 $2" = "400 560" ] && [ "$3" -le 24 ] &&
	    awk -v m="$4" 'BEGIN { exit !(m < 0.5) }' &&
		pass "orientation $n: the face is the upright photo's (largest difference $3, mean $4)" ||
		fail "orientation $n: against the upright photo: $*"
done

# PNG with eXIf, lossless: all eight give the upright image exactly.
av import face --image "$TMP/up.png" --fit 100,100,200,100 --name pup
neutral pup
for n in 1 2 3 4 5 6 7 8; do
	av import face --image "$TMP/p/o$n.png" --fit 100,100,200,100 --name p$n
	expect_rc 0 "PNG orientation $n: import"
	neutral p$n
	d=$("$PY" "$ORIENT" diff "$TMP/n-p$n.png" "$TMP/n-pup.png")
	[ "$d" = "400 560 0 0.000" ] &&
		pass "PNG orientation $n: the stored face is the upright image exactly" ||
		fail "PNG orientation $n: against the upright image: $d"
done

# The corners and lips given are the upright image's pixels: the mouth
# at y 409 lies outside the 560 x 400 pixels as stored.
set -- $(cat "$TMP/up.txt")
fit="$1,$2,$3,$4"
lips="$5,$6"
av import face --image "$TMP/up.png" --fit "$fit" --lips "$lips" --name gup
expect_rc 0 "import the upright image with the corners given"
av show gup --json
jq -c '.mesh.vertices' "$TMP/out" >"$TMP/gup.mesh" 2>/dev/null
for n in 6 8; do
	av import face --image "$TMP/p/o$n.png" --fit "$fit" --lips "$lips" \
		--name g$n
	expect_rc 0 "orientation $n: --fit $fit --lips $lips in upright pixels"
	av show g$n --json
	jq -c '.mesh.vertices' "$TMP/out" >"$TMP/g$n.mesh" 2>/dev/null
	[ -s "$TMP/g$n.mesh" ] && cmp -s "$TMP/g$n.mesh" "$TMP/gup.mesh" &&
		pass "orientation $n: the mesh is the upright image's, vertex for vertex" ||
		fail "orientation $n: the mesh differs from the upright image's"
done

# The mouth's inside as a picture (render --interior FILE) is turned
# upright as well: the portrait as stored sideways draws the same frames.
printf 'w,h1,h2\n0,0,0\n0,12,12\n' >"$TMP/open.csv"
av render --track "$TMP/open.csv" --face gup -o "$TMP/in-up" \
	--interior "$TMP/up.png"
expect_rc 0 "render with the upright picture inside the mouth"
for n in 6 5; do
	av render --track "$TMP/open.csv" --face gup -o "$TMP/in-$n" \
		--interior "$TMP/p/o$n.png"
	expect_rc 0 "render with the orientation $n picture inside the mouth"
	d=$("$PY" "$ORIENT" diff "$TMP/in-$n/frame_0001.png" "$TMP/in-up/frame_0001.png")
	[ "${d#* * }" = "0 0.000" ] &&
		pass "orientation $n: the open mouth's inside is the upright picture's" ||
		fail "orientation $n: the open mouth's inside differs: $d"
done
av render --track "$TMP/open.csv" --face gup -o "$TMP/in-r6" \
	--interior "$TMP/p/r6.jpg"
d=$("$PY" "$ORIENT" diff "$TMP/in-r6/frame_0001.png" "$TMP/in-up/frame_0001.png")
[ "$rc" -eq 0 ] && [ "${d#* * }" != "0 0.000" ] &&
	pass "the picture shows in the open mouth: turned sideways, the frame differs ($d)" ||
	fail "the sideways picture draws the same frame: the check above proves nothing"

# A damaged EXIF block, or an orientation out of range: the image as it
# is stored, with one warning naming the file.
for f in bad.jpg o9.jpg bad.png; do
	av import face --image "$TMP/p/$f" --fit 100,100,200,100 --name "x$(echo "$f" | tr -d .)"
	expect_rc 0 "$f: imported"
	expect_err_line "^avanim: import: warning: $TMP/p/$f: .*(damaged|not 1 to 8): its orientation is ignored, the image is taken as stored$" \
		"$f: one warning line names the file"
	expect_out "400 x 560 RGB" "$f: the image as stored"
done
# The same as the mouth's inside: drawn as stored, with the warning; the
# render goes on. render, animate's cues sheet and animate's frames.
for f in bad.jpg bad.png; do
	av render --track "$TMP/open.csv" --face gup -o "$TMP/in-x$f" \
		--interior "$TMP/p/$f"
	expect_rc 0 "render --interior $f"
	expect_err_line "^avanim: render: warning: $TMP/p/$f: its (EXIF block|eXIf chunk) is damaged: its orientation is ignored, the image is taken as stored$" \
		"render --interior $f: one warning line names the file"
done
av render --track "$TMP/open.csv" --face gup -o "$TMP/in-sheet" \
	--interior "$TMP/p/bad.jpg" --format cues --sheet
expect_rc 0 "render --format cues --sheet --interior bad.jpg"
expect_err_line "^avanim: render: warning: $TMP/p/bad.jpg: its EXIF block is damaged" \
	"the cue sheet's picture: one warning line names the file"
if [ -f /usr/share/pocketsphinx/model/en-us/en-us/mdef ]; then
	test_wav "$TMP/buzz.wav" 16000 16000
	av animate "$TMP/buzz.wav" --face gup -o "$TMP/in-anim" --model phonetic \
		--interior "$TMP/p/bad.jpg"
	expect_rc 0 "animate --interior bad.jpg"
	# (the buzz holds no speech: a warning of its own says so)
	[ "$(grep -Ec "^avanim: animate: warning: $TMP/p/bad.jpg: its EXIF block is damaged" "$TMP/err")" -eq 1 ] &&
		pass "animate --interior bad.jpg: one warning line names the file" ||
		fail "animate --interior bad.jpg: stderr: $(head -c 400 "$TMP/err")"
else
	skip_part "pocketsphinx-en-us is missing: animate --interior not checked"
fi
av render --track "$TMP/open.csv" --face gup -o "$TMP/in-good" \
	--interior "$TMP/p/o6.png"
[ "$rc" -eq 0 ] && [ ! -s "$TMP/err" ] &&
	pass "a picture whose orientation is read: no warning" ||
	fail "render --interior o6.png: $(head -c 300 "$TMP/err")"
finish
