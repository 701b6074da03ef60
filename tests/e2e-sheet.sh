#!/bin/sh
# The contact sheet shows the range of the mouth: the neutral face, then
# the most open frame (largest h1 + h2) of each digit of a labelled set,
# of each utterance of an unlabelled one, or of equal stretches of a
# track file; checked against the predicted track itself.
. "$top_srcdir/tests/lib.sh"
need_course
command -v jq >/dev/null 2>&1 || skip "jq is not installed"

course_store
av train --train mp5/train --valid mp5/validate --algo ridge --name rr
expect_rc 0 "train a ridge run"
av predict rr --on mp5/validate -o "$TMP/track.csv"
expect_rc 0 "predict the validation track"

# expected SET DIGITS TRACK: "FRAME LABEL" lines, the most open frame of
# TRACK in each group of SET's utterances (by digit when DIGITS is 1,
# else by utterance).
expected() {
	av show "$1" --json
	jq -r '.segments[] | "\(.first) \(.last) \(if (.label // "") == "" then "-" else .label end) \(.index)"' \
	    "$TMP/out" >"$TMP/segs"
	awk -v digits="$2" 'NR == FNR { split($0, v, ","); if (FNR > 1) o[FNR - 2] = v[2] + v[3]; next }
	{
		key = digits ? $3 : "#" $4
		for (f = $1; f <= $2; f++)
			if (!(key in best) || o[f] > bo[key]) { best[key] = f; bo[key] = o[f] }
	}
	END { for (k in best) print best[k], k ":" best[k] }' \
	    "$3" "$TMP/segs" | sort -n
}

# The validation set labelled with the digits: one cell per digit.
av segment mp5/validate --labels 1234567890
expect_rc 0 "label the validation set"
av render rr --on mp5/validate --face mouth -o "$TMP/digits" --sheet --json
expect_rc 0 "render with a sheet"
jq -r '.sheet_cells[0] | "\(.frame) \(.label)"' "$TMP/out" | grep -qx 'null NEUTRAL' &&
	pass "the first cell is the neutral face" || fail "first cell: $(jq -c '.sheet_cells[0]' "$TMP/out")"
jq -r '.sheet_cells[1:][] | "\(.frame) \(.label)"' "$TMP/out" >"$TMP/got"
cp "$TMP/out" "$TMP/render.json"
expected mp5/validate 1 "$TMP/track.csv" >"$TMP/want"
[ "$(wc -l <"$TMP/want")" -eq 10 ] && cmp -s "$TMP/got" "$TMP/want" &&
	pass "one cell per digit, its most open frame, labelled DIGIT:FRAME" ||
	{ fail "digit cells differ:"; diff "$TMP/want" "$TMP/got"; }
# Not the evenly spaced frames of before (0, 48, 96, ...).
grep -q '^48 ' "$TMP/got" && grep -q '^96 ' "$TMP/got" &&
	fail "the cells are the evenly spaced frames" ||
	pass "the cells are not evenly spaced frames"
# Each chosen frame opens the mouth more than the evenly spaced frame of
# its stretch would, on the whole.
awk -F, 'NR > 1 { o[NR - 2] = $2 + $3 } END { for (k = 0; k < 11; k++) s += o[int(k * 479 / 10 + 0.5)]; print s }' \
    "$TMP/track.csv" >"$TMP/even"
awk 'NR == FNR { split($0, v, ","); if (FNR > 1) o[FNR - 2] = v[2] + v[3]; next } { s += o[$1] } END { print s }' \
    "$TMP/track.csv" "$TMP/got" >"$TMP/picked"
awk -v a="$(cat "$TMP/picked")" -v b="$(cat "$TMP/even")" 'BEGIN { exit !(a > b) }' &&
	pass "the picked frames are more open than evenly spaced ones ($(cat "$TMP/picked") > $(cat "$TMP/even"))" ||
	fail "picked $(cat "$TMP/picked"), evenly spaced $(cat "$TMP/even")"
# The sheet holds 11 cells in rows of 4: 3 rows of 130/1 + 4 px wide.
ihdr() { od -An -tu1 -j 16 -N 8 "$1" | tr -s ' ' | sed 's/^ //'; }
w=$(ihdr "$TMP/digits/sheet.png" | awk '{ print $3 * 256 + $4 }')
[ "$w" -eq $((4 * 134 + 4)) ] && pass "the sheet is 4 cells wide" || fail "sheet width $w"

# Unlabelled utterances (the test set): one cell per utterance,
# "#INDEX:FRAME".
av predict rr --on mp5/test -o "$TMP/test.csv"
expect_rc 0 "predict the test track"
av render rr --on mp5/test --face mouth -o "$TMP/utt" --sheet --json
expect_rc 0 "render the unlabelled set"
jq -r '.sheet_cells[1:][] | "\(.frame) \(.label)"' "$TMP/out" >"$TMP/got"
expected mp5/test 0 "$TMP/test.csv" >"$TMP/want"
cmp -s "$TMP/got" "$TMP/want" && pass "one cell per utterance, labelled #INDEX:FRAME" ||
	{ fail "utterance cells differ:"; diff "$TMP/want" "$TMP/got"; }

# A track file has no utterances: the most open frame of 11 stretches.
av render --track "$TMP/track.csv" --face mouth -o "$TMP/file" --sheet --json
expect_rc 0 "render a track file with a sheet"
[ "$(jq '.sheet_cells | length' "$TMP/out")" -eq 12 ] &&
	pass "neutral and 11 stretches" || fail "$(jq -c '.sheet_cells' "$TMP/out")"
got=$(jq -r '.sheet_cells[1].frame' "$TMP/out")
want=$(awk -F, 'NR > 1 && NR - 2 < 43 { o = $2 + $3; if (NR == 2 || o > b) { b = o; f = NR - 2 } } END { print f }' "$TMP/track.csv")
[ "$got" = "$want" ] && pass "the first stretch's most open frame ($want)" ||
	fail "first stretch: frame $got, expected $want"
finish
