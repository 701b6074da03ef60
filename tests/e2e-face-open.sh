#!/bin/sh
# A photo whose mouth is open at rest (its upper teeth showing): --inner
# places the inner lips on its opening, a neutral frame is the photo, and
# an animation that opens the mouth further keeps the photo's own teeth
# and cavity and draws only what opens beyond them.
. "$top_srcdir/tests/lib.sh"
PY=${PYTHON3_SYSTEM:-/usr/bin/python3}
[ -x "$PY" ] && "$PY" -c 'import cv2, numpy' 2>/dev/null ||
	skip "no python3 with OpenCV and NumPy to draw and read the pictures"

"$PY" "$top_srcdir/tests/portrait.py" "$TMP/open.png" 512 512 256 256 2.0 open \
	>"$TMP/mouth.txt" || fail "draw the portrait"
set -- $(cat "$TMP/mouth.txt")
x1=$1 y1=$2 x2=$3 y2=$4 top=$5 bottom=$6 itop=$7 ibottom=$8
av init
av import face --image "$TMP/open.png" --inner "$itop,$ibottom" --name bad
expect_rc 2 "--inner without --fit is a usage error"
expect_refused "inner upper lip .* must be above the inner lower lip" \
	"inner lips the wrong way round" import face --image "$TMP/open.png" \
	--fit "$x1,$y1,$x2,$y2" --lips "$top,$bottom" --inner "$ibottom,$itop" \
	--name bad
av import face --image "$TMP/open.png" --fit "$x1,$y1,$x2,$y2" \
	--lips "$top,$bottom" --inner "$itop,$ibottom" --name open
expect_rc 0 "import the portrait with its inner lips"
av show open --json
jq -r '.mesh.vertices[] | select(.n == 26 or .n == 31) | "\(.n) \(.y)"' \
	"$TMP/out" >"$TMP/inner.txt"
awk -v t="$itop" -v b="$ibottom" '$1 == 26 { u = $2 } $1 == 31 { l = $2 }
	END { exit !((u - t) ^ 2 < 1e-6 && (l - b) ^ 2 < 1e-6) }' "$TMP/inner.txt" &&
	pass "the inner lips' middles (26, 31) are at $itop and $ibottom" ||
	fail "the inner lips' middles: $(tr '\n' ' ' <"$TMP/inner.txt"), wanted $itop, $ibottom"

# Neutral, opened by the jaw, and opened with the upper lip raised.
printf 'w,h1,h2\n0,0,0\n0,0,8\n0,2,8\n' >"$TMP/t.csv"
av render --track "$TMP/t.csv" --face open -o "$TMP/frames"
expect_rc 0 "render the track on the face"
"$PY" - "$TMP/open.png" "$TMP/frames" "$x1" "$x2" "$itop" "$ibottom" <<'PY'
import sys
import cv2
import numpy as np

photo = cv2.imread(sys.argv[1]).astype(int)
frames = [cv2.imread("%s/frame_%04d.png" % (sys.argv[2], i)).astype(int)
          for i in range(3)]
x1, x2, itop, ibottom = (int(v) for v in sys.argv[3:7])
cx = (x1 + x2) // 2
bad = 0


def check(ok, what):
    global bad
    print(("ok: " if ok else "FAIL: ") + what)
    bad += not ok


d = np.abs(frames[0] - photo).max()
check(d <= 1, "the neutral frame is the photo (largest difference %d)" % d)
# The photo's own teeth, a band under the upper lip at the middle, are
# kept when the jaw opens: the layer draws nothing over them.
band = (slice(itop + 1, itop + 4), slice(cx - 15, cx + 16))
for k in (1, 2):
    d = np.abs(frames[k][band] - photo[band]).max()
    check(d <= 12, "frame %d keeps the photo's teeth (largest difference %d)"
          % (k, d))
# Below the photo's opening, where the lower lip was, the jaw opened a
# dark cavity.
luma = lambda im: 0.114 * im[..., 0] + 0.587 * im[..., 1] + 0.299 * im[..., 2]
lip = luma(photo[ibottom + 2, cx - 5:cx + 6]).mean()
new = luma(frames[1][ibottom + 2, cx - 5:cx + 6]).mean()
check(new < 0.8 * lip, "below the photo's opening the jaw shows the cavity "
      "(luma %.0f, the lip there %.0f)" % (new, lip))
sys.exit(1 if bad else 0)
PY
[ $? -eq 0 ] && pass "the frames keep the photo's opening" ||
	fail "the frames do not keep the photo's opening"
finish
