#!/bin/sh
# The workbench's Face view driven in tmux at 80x24, on the demo's drawn
# mouth (made by the test): Enter on a face opens it, vertices are
# selected and moved, a move that would flip a triangle is refused and
# says which, the rig is previewed, and the edited mesh is saved as a new
# face that "show --json" gives back; the original face is unchanged.
. "$top_srcdir/tests/lib.sh"
MKDATA="${MKDATA:-$(dirname "$AVANIM")/tests/mkdata}"
[ -x "$MKDATA" ] || skip "tests/mkdata is not built"

"$MKDATA" course "$TMP" || fail "mkdata course"
av init
av import face --image "$TMP/mouth.png" --mesh "$TMP/mesh.txt" --name drawn
expect_rc 0 "import the drawn mouth"
av show drawn --json
cp "$TMP/out" "$TMP/before.json"
# "N X Y" for every vertex of a face's show --json.
vertices() {
	tr -d ' \n' <"$1" | sed 's/.*"vertices":\[//; s/\],"triangles".*//' |
		tr '}' '\n' | sed -n 's/.*"n":\([0-9]*\),"x":\([^,]*\),"y":\([^,]*\),.*/\1 \2 \3/p'
}
vertices "$TMP/before.json" >"$TMP/before.xy"
[ "$(wc -l <"$TMP/before.xy")" -eq 33 ] && pass "33 vertices before" ||
	fail "show --json gave $(wc -l <"$TMP/before.xy") vertices"

# A colour face: a picture of coloured noise, the demo's mouth fitted to it.
"$MKDATA" png 300 200 3 "$TMP/noise.png" || fail "mkdata png"
av import face --image "$TMP/noise.png" --fit 74,100,226,100 --name zcolour
expect_rc 0 "import a colour face"

. "$top_srcdir/tests/tui-lib.sh"
tui_start "\"$AVANIM\" -d \"$DB\" tui"
wait_for 'drawn +130x79' "Data lists the face"
keys Enter
wait_for 'vertex 1 of 33 \(left mouth corner\) at x 29\.6, y 36\.6' \
	"Enter opens the Face view on vertex 1"
# The help over the picture: nothing of the picture shows under it,
# between the overlay and the status line.
keys '?'
wait_for 'Keys of the Face screen' "? shows the Face keys"
[ -z "$(screen | sed -n 23p | tr -d ' ')" ] &&
	pass "the row under the help is blank" ||
	fail "the row under the help: $(screen | sed -n 23p)"
keys Escape
wait_gone 'Keys of the Face screen' "Esc closes the help"
keys n
wait_for 'vertex 2 of 33 \(outer upper lip\) at x 40\.1' "n selects vertex 2"
keys l l l
wait_for 'vertex 2 of 33 \(outer upper lip\) at x 43\.1' "l l l moves it 3 px right"
wait_for 'drawn \(edited\)' "the heading says the face is edited"
# Vertex 26, the inner upper middle, 7.5 px under vertex 4 (the outer
# upper middle): three pixels up is fine, ten more would take it over
# vertex 4 and flip its triangles.
keys p p p p p p p p p
wait_for 'vertex 26 of 33 \(inner upper lip, middle\) at x 64\.7, y 36\.0' \
	"p goes back round to vertex 26"
keys k k k
wait_for 'vertex 26 of 33 .* at x 64\.7, y 33\.0' "k k k move it 3 px up"
keys K
wait_for 'not moved: vertex 26 would flip triangle [0-9]+ \(vertices' \
	"a move that would flip a triangle is refused, naming it"
wait_for 'vertex 26 of 33 .* at x 64\.7, y 33\.0' "the vertex stays"
# The rig previewed on the edited mesh.
keys v O O O O O O O O
wait_for 'preview: w 0 +h1 0 +h2 8' "v and O preview the rig with h2 = 8"
keys z v
wait_for 'neutral mesh' "z and v go back to the neutral mesh"
# Saved as a new face.
keys s
wait_for 'save as face:' "s asks for a name"
keys -l moved
keys Enter
wait_for 'saved as face moved' "the edited mesh is saved as a new face"
wait_for 'moved +130x79 gray' "the Face view shows the new face"
# Saved again under that name: refused in a line of the workbench's
# own (nothing of import's --replace), and nothing changes.
keys s
wait_for 'save as face:' "s asks for a name again"
keys -l moved
keys Enter
wait_for '^not saved: a face named moved exists already' "a name taken is refused"
screen | tail -1 | grep -q -- '--replace' &&
	fail "the refusal speaks of --replace: $(screen | tail -1)" ||
	pass "the refusal says what to do in the workbench"
# The colour face in colour: cells of the 256-colour cube that are not
# grays.
keys f
wait_for 'zcolour +300x200 RGB +scale 1 ' "f shows the next face, in RGB"
n=$($T capture-pane -pe | grep -Eo '[34]8;5;[0-9]+' | cut -d';' -f3 |
	awk '$1 >= 16 && $1 <= 231 { k = $1 - 16; r = int(k / 36); g = int(k / 6) % 6
	    b = k % 6; if (r != g || g != b) n++ } END { print n + 0 }')
[ "$n" -gt 50 ] && pass "the colour face is drawn in colour ($n cells)" ||
	fail "the colour face shows $n coloured cells"
keys q
wait_for 'drawn +130x79' "q goes back to Data"
keys q
wait_exit "q quits the workbench"

av show moved --json
expect_rc 0 "show moved"
vertices "$TMP/out" >"$TMP/after.xy"
awk 'NR == FNR { x[$1] = $2; y[$1] = $3; next }
	{ dx = $2 - x[$1]; dy = $3 - y[$1]
	  want_dx = $1 == 2 ? 3 : 0; want_dy = $1 == 26 ? -3 : 0
	  if ((dx - want_dx) ^ 2 + (dy - want_dy) ^ 2 > 1e-12) bad++; n++ }
	END { exit !(n == 33 && bad == 0) }' "$TMP/before.xy" "$TMP/after.xy" &&
	pass "vertex 2 moved 3 px right, vertex 26 3 px up, no other" ||
	fail "the saved mesh: $(paste "$TMP/before.xy" "$TMP/after.xy" | awk '$2 != $5 || $3 != $6' | head -3)"
expect_out '"mesh_source": "the workbench, from face drawn"' \
	"the new face says where its mesh came from"
av show drawn --json
vertices "$TMP/out" | cmp -s - "$TMP/before.xy" &&
	pass "the original face is unchanged" || fail "the original face changed"
finish
