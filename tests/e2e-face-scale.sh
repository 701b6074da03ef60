#!/bin/sh
# A face fitted at a quarter of the data's mouth: animate and render
# load it alike (its rig moves by the track times its scale), so the
# same track gives the same frames at --zoom 2, with no flipped
# triangles; animate's track.json holds the face's pixels and says how
# to go back to the data's; --scale and the warning about flipped
# triangles work for animate as for render.
. "$top_srcdir/tests/lib.sh"
MKDATA="${MKDATA:-$(dirname "$AVANIM")/tests/mkdata}"
[ -x "$MKDATA" ] || skip "tests/mkdata is not built"
PY=${PYTHON3_SYSTEM:-/usr/bin/python3}
[ -x "$PY" ] && "$PY" -c 'import cv2, numpy' 2>/dev/null ||
	skip "no python3 with OpenCV and NumPy to read the frames"
SOUND=/usr/share/pocketsphinx/test/data/librivox/sense_and_sensibility_01_austen_64kb-0880.wav
[ -f "$SOUND" ] || skip "pocketsphinx-testdata is not installed ($SOUND)"
FACEPY="$top_srcdir/tests/face.py"

# The course-shaped face padded into a 200 x 150 picture; the demo's
# drawn mouth (corners 152 px apart) fitted to corners 38 px apart.
"$MKDATA" course "$TMP" || fail "mkdata course"
"$PY" "$FACEPY" pad "$TMP/mouth.png" "$TMP/pic.png" 200 150 35 35 ||
	fail "pad"
av init
av import face --image "$TMP/pic.png" --fit 81,75,119,75 --name small
expect_rc 0 "import face --fit on a small mouth"
expect_out 'small .* scale 0\.25$' "the fitted face has scale 0.25"

av animate "$SOUND" --face small -o "$TMP/anim" --format png --zoom 2
expect_rc 0 "animate on the fitted face at --zoom 2"
expect_out '90 frames +400 x 300 +png' "animate made 90 frames of 400 x 300"
grep -q 'flipped' "$TMP/err" && fail "animate flips triangles: $(cat "$TMP/err")" ||
	pass "animate flips no triangle"

av animate "$SOUND" --face small -o "$TMP/cues" --format cues
expect_rc 0 "animate the same sound to cues"
"$PY" - "$TMP/cues/track.json" "$TMP/track.csv" <<'PYEOF' &&
import json, sys
d = json.load(open(sys.argv[1]))
assert d["units"] == "pixels of the face", d["units"]
s = d["face_scale"]
assert abs(s - 0.25) < 1e-9, s
with open(sys.argv[2], "w") as f:
    f.write("w,h1,h2\n")
    for fr in d["frames"]:
        f.write("%r,%r,%r\n" % (fr["w"] / s, fr["h1"] / s, fr["h2"] / s))
PYEOF
	pass "track.json is in the face's pixels, face_scale 0.25" ||
	fail "track.json does not say the face's pixels and scale"

av render --track "$TMP/track.csv" --face small -o "$TMP/render" --zoom 2
expect_rc 0 "render the same track on the same face at --zoom 2"
grep -q 'flipped' "$TMP/err" && fail "render flips triangles: $(cat "$TMP/err")" ||
	pass "render flips no triangle"

"$PY" - "$TMP/anim" "$TMP/render" >"$TMP/diff" <<'PYEOF'
import cv2, glob, os, sys
a = sorted(glob.glob(os.path.join(sys.argv[1], "frame_*.png")))
b = sorted(glob.glob(os.path.join(sys.argv[2], "frame_*.png")))
worst, opened = 0, 0
for p, q in zip(a, b):
    x = cv2.imread(p, cv2.IMREAD_UNCHANGED).astype(int)
    y = cv2.imread(q, cv2.IMREAD_UNCHANGED).astype(int)
    worst = max(worst, abs(x - y).max())
# the mouth moved: some frame differs from the first by more than noise
first = cv2.imread(a[0], cv2.IMREAD_UNCHANGED).astype(int)
moved = max(abs(cv2.imread(p, cv2.IMREAD_UNCHANGED).astype(int) - first).max()
            for p in a)
print(len(a), len(b), worst, moved)
PYEOF
read na nb worst moved <"$TMP/diff"
if [ "${na:-0}" -eq 90 ] && [ "${nb:-0}" -eq 90 ] && [ "${worst:-99}" -le 1 ] &&
    [ "${moved:-0}" -gt 20 ]; then
	pass "animate and render give the same 90 frames (within $worst gray level; the mouth moves by $moved)"
else
	fail "frames differ: $(cat "$TMP/diff") (animate, render, worst difference, movement)"
fi

# --scale as render takes it: the face's own scale gives the same frames.
av animate "$SOUND" --face small -o "$TMP/anim2" --format png --zoom 2 --scale 0.25
expect_rc 0 "animate --scale 0.25"
cmp -s "$TMP/anim/frame_0045.png" "$TMP/anim2/frame_0045.png" &&
	pass "--scale at the face's scale changes nothing" ||
	fail "--scale 0.25 differs from the face's own scale"

# Far too big a scale tears the mouth: one warning line with the count.
av animate "$SOUND" --face small -o "$TMP/anim3" --format png --scale 8
expect_rc 0 "animate --scale 8 still renders"
grep -Eq '^avanim: animate: warning: flipped or degenerate triangles in [0-9]+ frames?: [0-9]' "$TMP/err" &&
	[ "$(grep -c warning "$TMP/err")" -eq 1 ] &&
	pass "animate warns in one line with the frame count" ||
	fail "no one-line warning: $(head -c 400 "$TMP/err")"
av animate "$SOUND" --face small -o "$TMP/anim4" --scale 0
expect_rc 2 "--scale 0 is a usage error"
finish
