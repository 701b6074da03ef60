#!/bin/sh
# The Face view on a small mouth in a big photo, in tmux at 80x24: a
# 1024 x 768 portrait whose mouth is 60 px wide opens zoomed to the
# mouth; + - 0 m zoom, g pans; a vertex is selected (by key), moved and
# saved at that zoom, and "show --json" has it moved;
# the Preview opens zoomed to the same mouth, 0 z p zoom and pan it,
# and p or Esc leave pan mode.
. "$top_srcdir/tests/lib.sh"
PY=${PYTHON3_SYSTEM:-/usr/bin/python3}
[ -x "$PY" ] && "$PY" -c 'import cv2, numpy' 2>/dev/null ||
	skip "no python3 with OpenCV and NumPy to draw the portrait"

"$PY" "$top_srcdir/tests/portrait.py" "$TMP/big.png" 1024 768 500 380 1.0 \
	>"$TMP/mouth.txt" || fail "draw the portrait"
set -- $(cat "$TMP/mouth.txt")
av init
av import face --image "$TMP/big.png" --fit "$1,$2,$3,$4" --lips "$5,$6" \
	--name big
expect_rc 0 "import the portrait by its mouth corners and lips"
# A set with a track of its own (30 frames opening to h2 = 20), for the
# Preview screen.
awk 'BEGIN { for (f = 0; f < 30; f++) { s = ""; for (k = 0; k < 60; k++)
	s = s (k ? "," : "") sprintf("%.3f", sin(f + k)); print s } }' >"$TMP/audio.csv"
awk 'BEGIN { print "w,h1,h2"; for (f = 0; f < 30; f++) printf "0,0,%g\n", f * 20 / 29 }' \
	>"$TMP/visual.csv"
av import csv --audio "$TMP/audio.csv" --visual "$TMP/visual.csv" --name opening
expect_rc 0 "import a set with a track of its own"
av show big --json
cp "$TMP/out" "$TMP/before.json"
jq -r '.mesh.vertices[] | "\(.n) \(.x) \(.y)"' "$TMP/before.json" >"$TMP/before.xy" ||
	fail "show --json has no vertices"

. "$top_srcdir/tests/tui-lib.sh"
tui_start "\"$AVANIM\" -d \"$DB\" tui"
wait_for 'big +1024x768' "Data lists the face"
keys 6
# The view's heading: "WxH at X,Y  xZOOM", the part of the image shown.
wait_for '[0-9]+x[0-9]+ at [0-9]+,[0-9]+ +x[0-9.]+' "the Face view opens zoomed"
line=$(screen | grep -Eo '[0-9]+x[0-9]+ at [0-9]+,[0-9]+ +x[0-9.]+' | head -1)
set -- $(echo "$line" | sed 's/x/ /; s/ at / /; s/,/ /; s/ *x/ /') $(cat "$TMP/mouth.txt")
# view: w h x y zoom; the mouth: x1 y1 x2 y2 top bottom
awk -v w="$1" -v x="$3" -v y="$4" -v h="$2" -v z="$5" -v x1="$6" -v x2="$8" \
    -v t="${10}" -v b="${11}" 'BEGIN { exit !(z >= 4 && x <= x1 && x + w >= x2 &&
	y <= t && y + h >= b && w < 4 * (x2 - x1)) }' &&
	pass "it shows the mouth and little else ($line)" ||
	fail "the view $line does not frame the mouth at $6..$8, $10..${11}"

# The zoom keys.
keys 0
wait_gone '[0-9]+x[0-9]+ at [0-9]+,[0-9]+ +x[0-9.]+' "0 shows the whole image"
keys +
wait_for '512x384 at [0-9]+,[0-9]+ +x2' "+ zooms in twice"
keys -
wait_gone '[0-9]+x[0-9]+ at [0-9]+,[0-9]+ +x[0-9.]+' "- zooms out again"
keys m
wait_for "$line" "m zooms to the mouth again"
# Pan mode: l moves the view, not the vertex.
keys g l
wait_for 'PAN [0-9]+x[0-9]+ at' "g is pan mode"
x0=$(echo "$line" | sed 's/.* at \([0-9]*\),.*/\1/')
x1=$(screen | grep -Eo 'PAN [0-9]+x[0-9]+ at [0-9]+' | sed 's/.* at //')
[ "${x1:-0}" -gt "$x0" ] && pass "l in pan mode moves the view right ($x0 -> $x1)" ||
	fail "l in pan mode: the view at ${x1:-?}, was $x0"
wait_for 'vertex 1 of 33 \(left mouth corner\) at x 470\.0' "the vertex stays"
keys g m
wait_gone 'PAN ' "g again leaves pan mode"

# Select and move at this zoom: n, then l l moves vertex 2 two pixels.
keys n
wait_for 'vertex 2 of 33 \(outer upper lip\)' "n selects vertex 2"
keys l l
wait_for 'big \(edited\)' "l l moves it"
keys s
wait_for 'save as face:' "s asks for a name"
keys -l zoomed
keys Enter
wait_for 'saved as face zoomed' "the mesh edited at this zoom is saved"
# The Preview on the same face opens zoomed to the mouth too.
keys q
wait_for 'big +1024x768' "q goes back to Data"
keys 4
wait_for 'own track on opening, face (big|zoomed)' "the Preview shows the set on a face"
wait_for 'frame 0 of 30 .*[0-9]+x[0-9]+ at [0-9]+,[0-9]+ +x[0-9.]+' "the Preview opens zoomed to the mouth"
keys 0
wait_gone 'frame 0 of 30 .*[0-9]+x[0-9]+ at [0-9]+,[0-9]+ +x[0-9.]+' "0 shows the whole face"
keys z p l
wait_for 'PAN [0-9]+x[0-9]+ at' "z zooms to the mouth, p is pan mode"
wait_for 'frame 0 of 30' "l in pan mode pans, the frame stays"
keys p l
wait_for 'frame 1 of 30' "p again: l steps a frame"
keys p
wait_for 'PAN [0-9]+x[0-9]+ at' "p: pan mode again"
keys Escape l
wait_for 'frame 2 of 30' "Esc leaves pan mode: l steps a frame"
screen | grep -q 'PAN ' && fail "PAN still shows after Esc" || pass "PAN is gone"
keys q
wait_exit "q quits the workbench"

av show zoomed --json
expect_rc 0 "show zoomed"
jq -r '.mesh.vertices[] | "\(.n) \(.x) \(.y)"' "$TMP/out" >"$TMP/after.xy"
awk 'NR == FNR { x[$1] = $2; y[$1] = $3; next }
	{ dx = $2 - x[$1]; dy = $3 - y[$1]; want = $1 == 2 ? 2 : 0
	  if ((dx - want) ^ 2 + dy ^ 2 > 1e-12) bad++; n++ }
	END { exit !(n == 33 && bad == 0) }' "$TMP/before.xy" "$TMP/after.xy" &&
	pass "show --json: vertex 2 moved 2 px right, no other" ||
	fail "the saved mesh: $(paste "$TMP/before.xy" "$TMP/after.xy" | awk '$2 != $5 || $3 != $6' | head -3)"
finish
