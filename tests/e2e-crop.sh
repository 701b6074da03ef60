#!/bin/sh
# Frames of the mouth alone: render and animate --crop mouth (and
# --crop X,Y,W,H) on a 1024 x 768 portrait whose mouth is 60 px wide
# write frames of the box around the neutral mouth, rounded to even
# sides, that are that part of the whole face's frames; --zoom enlarges
# the box; empty boxes and boxes outside the face are refused.
. "$top_srcdir/tests/lib.sh"
PY=${PYTHON3_SYSTEM:-/usr/bin/python3}
[ -x "$PY" ] && "$PY" -c 'import cv2, numpy' 2>/dev/null ||
	skip "no python3 with OpenCV and NumPy to read the frames"

"$PY" "$top_srcdir/tests/portrait.py" "$TMP/big.png" 1024 768 500 380 1.0 \
	>"$TMP/mouth.txt" || fail "draw the portrait"
set -- $(cat "$TMP/mouth.txt")
av init
av import face --image "$TMP/big.png" --fit "$1,$2,$3,$4" --lips "$5,$6" \
	--name big
expect_rc 0 "import the portrait by its mouth corners and lips"
av show big --json
cp "$TMP/out" "$TMP/big.json"

# The box expected: the vertices the rig moves (not "fixed"), a margin
# of a quarter of their width (an eighth of it at least upward and
# downward) and 2 px, clipped, then each side grown to even.
box=$("$PY" - "$TMP/big.json" <<'PYEOF'
import json, math, sys
v = [p for p in json.load(open(sys.argv[1]))["mesh"]["vertices"]
     if "fixed" not in p["role"]]
xs = [p["x"] for p in v]; ys = [p["y"] for p in v]
mx = (max(xs) - min(xs)) / 4 + 2
my = max((max(ys) - min(ys)) / 4, (max(xs) - min(xs)) / 8) + 2
x = max(0, math.floor(min(xs) - mx)); y = max(0, math.floor(min(ys) - my))
w = min(1024, math.ceil(max(xs) + mx) + 1) - x
h = min(768, math.ceil(max(ys) + my) + 1) - y
w += w % 2; h += h % 2
print(x, y, w, h)
PYEOF
) || fail "the expected box"
echo "expected mouth box: $box"

awk 'BEGIN { print "w,h1,h2"; print "0,0,0"
	for (i = 1; i < 6; i++) printf "%.3f,%.3f,%.3f\n", -3 * sin(i), 2 * sin(i * 0.7), 8 + 8 * sin(i * 0.9) }' \
	>"$TMP/track.csv"
av render --track "$TMP/track.csv" --face big -o "$TMP/whole"
expect_rc 0 "render the whole face"
av render --track "$TMP/track.csv" --face big -o "$TMP/mouth" --crop mouth --json
expect_rc 0 "render --crop mouth"
set -- $box
expect_out "\"width\": $3," "the export records the crop's width ($3)"
expect_out "\"height\": $4," "the export records the crop's height ($4)"
av render --track "$TMP/track.csv" --face big -o "$TMP/given" \
	--crop "$1,$2,$(($3 - 1)),$(($4 - 1))"
expect_rc 0 "render --crop X,Y,W,H with odd sides"
av render --track "$TMP/track.csv" --face big -o "$TMP/zoom" --crop mouth \
	--zoom 4 --json
expect_rc 0 "render --crop mouth --zoom 4"
expect_out "\"width\": $(($3 * 4))," "the export records 4 times the width"
av render --track "$TMP/track.csv" --face big -o "$TMP/y4m" --crop mouth \
	--format y4m
expect_rc 0 "render --crop mouth --format y4m"

# Each frame is the box (times the zoom) and the box of the whole face's
# frame within a gray level; the odd box given is grown to the same box.
"$PY" - "$TMP" $box <<'PYEOF' && pass "every cropped frame is the box of the whole frame" ||
import sys, cv2, numpy as np
t = sys.argv[1]; x, y, w, h = map(int, sys.argv[2:6])
def y4m(path):
    data = open(path, "rb").read()
    end = data.index(b"\n")
    f = {p[0]: p[1:] for p in data[:end].decode().split()[1:]}
    W, H = int(f["W"]), int(f["H"])
    c = f.get("C", "420")
    size = W * H * (1 if c.startswith("mono") else 3 if c.startswith("444")
                    else 1.5)
    frames, at = [], end + 1
    while at < len(data):
        at = data.index(b"\n", at) + 1
        frames.append(np.frombuffer(data[at:at + W * H],
                                    np.uint8).reshape(H, W))
        at += int(size)
    return W, H, frames
bad = 0
for k in range(6):
    whole = cv2.imread("%s/whole/frame_%04d.png" % (t, k))
    part = whole[y:y + h, x:x + w].astype(int)
    for d in ("mouth", "given"):
        img = cv2.imread("%s/%s/frame_%04d.png" % (t, d, k))
        if img is None or img.shape != (h, w, 3):
            print("%s frame %d: %s, expected %d x %d" % (d, k,
                  None if img is None else img.shape, w, h)); bad += 1
            continue
        diff = np.abs(img.astype(int) - part).max()
        if diff > 1:
            print("%s frame %d differs by %d" % (d, k, diff)); bad += 1
W, H, frames = y4m(t + "/y4m/video.y4m")
if (W, H, len(frames)) != (w, h, 6):
    print("y4m %d x %d, %d frames" % (W, H, len(frames))); bad += 1
for k in range(6):
    # Shrunk back, the 4x frame is the box (bilinear up, area down:
    # close, not equal).
    whole = cv2.imread("%s/whole/frame_%04d.png" % (t, k))
    big = cv2.imread("%s/zoom/frame_%04d.png" % (t, k))
    if big is None or big.shape != (4 * h, 4 * w, 3):
        print("zoom frame %d: %s" % (k, None if big is None else big.shape))
        bad += 1
        continue
    back = cv2.resize(big, (w, h), interpolation=cv2.INTER_AREA)
    err = np.abs(back.astype(float) - whole[y:y + h, x:x + w]).mean()
    if err > 2:
        print("zoom frame %d: mean difference %.2f" % (k, err)); bad += 1
sys.exit(1 if bad else 0)
PYEOF
	fail "the cropped frames are not the box of the whole frames"

# Refused: an empty box (a usage error) and boxes not inside the face
# (one line, store unchanged).
store_dump "$TMP/before"
av render --track "$TMP/track.csv" --face big -o "$TMP/empty" --crop 0,0,0,5
expect_rc 2 "--crop 0,0,0,5 is a usage error"
av render --track "$TMP/track.csv" --face big -o "$TMP/empty" --crop mouthx
expect_rc 2 "--crop mouthx is a usage error"
store_dump "$TMP/after"
cmp -s "$TMP/before" "$TMP/after" && pass "usage errors leave the store" ||
	fail "a usage error changed the store"
expect_refused "^avanim: render: face 'big': --crop 1000,700,100,100 is not inside its 1024 x 768 image$" \
	"a box past the face's edge" \
	render --track "$TMP/track.csv" --face big -o "$TMP/out1" --crop 1000,700,100,100
expect_refused "is not inside its 1024 x 768 image" "a box outside the face" \
	render --track "$TMP/track.csv" --face big -o "$TMP/out2" --crop 2000,0,10,10
[ ! -e "$TMP/out1" ] && [ ! -e "$TMP/out2" ] &&
	pass "no folder made for a refused crop" || fail "a refused crop made a folder"

# animate --crop mouth: frames of the box too.
if command -v espeak-ng >/dev/null 2>&1 &&
    espeak-ng -w "$TMP/say.wav" "open wide" 2>/dev/null; then
	av animate "$TMP/say.wav" -o "$TMP/anim" --face big --crop mouth \
		--format png --json
	expect_rc 0 "animate --crop mouth --format png"
	expect_out "\"width\": $3," "animate's export records the crop's width"
	"$PY" - "$TMP/anim" "$3" "$4" <<'PYEOF' && pass "animate's frames are the box" ||
import glob, sys, cv2
files = sorted(glob.glob(sys.argv[1] + "/frame_*.png"))
w, h = int(sys.argv[2]), int(sys.argv[3])
shapes = {cv2.imread(f).shape for f in files}
print(len(files), "frames of", shapes)
sys.exit(0 if len(files) > 10 and shapes == {(h, w, 3)} else 1)
PYEOF
		fail "animate's frames are not the box's size"
	expect_refused "^avanim: animate: face 'big': --crop 2000,0,10,10 is not inside its 1024 x 768 image$" \
		"animate with a box outside the face" \
		animate "$TMP/say.wav" -o "$TMP/anim2" --face big --crop 2000,0,10,10
else
	skip_part "espeak-ng cannot make a sound for animate"
fi
finish
