#!/bin/sh
# What a new user meets on the command line, on the course-shaped sets: list
# exports names the whole track, a ridge committee is one model, eval of
# the same run on the same set twice replaces its evaluation unless
# --new, and show RUN draws each network's validation curve.
. "$top_srcdir/tests/lib.sh"
need_course
command -v jq >/dev/null 2>&1 || skip "jq is not installed"

course_store

# --- ridge with the default committee: one model, 3 networks ---------
av train --train mp5/train --valid mp5/validate --algo ridge --per-dim --center-inputs none --name rr --json
expect_rc 0 "train ridge with the default committee"
[ "$(jq '.nets | length' "$TMP/out")" -eq 3 ] && pass "ridge trains 3 networks, one per dimension" ||
	fail "ridge trains $(jq '.nets | length' "$TMP/out") networks"
[ "$(jq '.epochs' "$TMP/out")" -eq 0 ] && pass "in no epochs: ridge is solved, not iterated" ||
	fail "$(jq '.epochs' "$TMP/out") epochs"
av show rr --json
[ "$(jq '.nets' "$TMP/out")" -eq 3 ] && [ "$(jq '.config.committee' "$TMP/out")" -eq 1 ] &&
	pass "the run records 3 networks and a committee of 1" ||
	fail "nets $(jq '.nets' "$TMP/out"), committee $(jq '.config.committee' "$TMP/out")"
av train --train mp5/train --valid mp5/validate --algo ridge --per-dim --center-inputs none --committee 1 --name r1 --json
a=$(jq '.best_valid_mse' "$TMP/out")
av show rr --json
b=$(jq '.best_valid_mse' "$TMP/out")
[ "$a" = "$b" ] && pass "the same model as --committee 1 ($a)" || fail "committee 1: $a, default: $b"

# --- list exports: the whole track when it fits -----------------------
av render rr --on mp5/validate --face mouth -o "$TMP/frames"
expect_rc 0 "render the run"
av predict rr --on mp5/validate -o "$TMP/track.csv"
av render --track "$TMP/track.csv" --face mouth -o "$TMP/frames2"
expect_rc 0 "render a track file"
av list exports
expect_out '^export-1 .* rr on mp5/validate ' "TRACK shows RUN on SET"
grep '^export-2 ' "$TMP/out" | grep -qF "$TMP/track.csv" && pass "TRACK shows the track file" ||
	fail "export-2: $(grep '^export-2 ' "$TMP/out")"

# --- eval twice: replaced, unless --new -------------------------------
av eval rr --on mp5/validate
expect_rc 0 "eval"
expect_out '^eval-1: rr on mp5/validate$' "the first evaluation is eval-1"
av eval rr --on mp5/validate
expect_rc 0 "eval again"
expect_out '^eval-1: rr on mp5/validate \(replaces the earlier evaluation\)$' "the second replaces eval-1"
av list evals --json
[ "$(jq 'length' "$TMP/out")" -eq 1 ] && pass "one evaluation in the store" ||
	fail "$(jq 'length' "$TMP/out") evaluations after eval twice"
av eval rr --on mp5/validate --new
expect_out '^eval-2: rr on mp5/validate$' "--new adds eval-2"
av eval r1 --on mp5/validate
expect_out '^eval-3: r1 on mp5/validate$' "another run has its own evaluation"
av list evals --json
[ "$(jq 'length' "$TMP/out")" -eq 3 ] && pass "three evaluations" ||
	fail "$(jq 'length' "$TMP/out") evaluations"
av compare rr --on mp5/validate --new
expect_rc 2 "--new is eval's alone"

# --- show RUN: a sparkline of each network's validation curve --------
av train --train mp5/train --valid mp5/validate --algo rprop --per-dim --center-inputs none --hidden 5 --epochs 30 --committee 1 --name sp
expect_rc 0 "train 30 epochs"
av show sp --json
jq -r '.curves[] | [.valid_mse[]] | @tsv' "$TMP/out" >"$TMP/curves"
# The expected ASCII line of each network: one column a value (31 <= 40),
# mark round(7 (v - lo) / (hi - lo)) of _.-~=+*#.
awk -F'\t' '{ lo = hi = $1; for (i = 1; i <= NF; i++) { if ($i < lo) lo = $i; if ($i > hi) hi = $i }
	s = ""; for (i = 1; i <= NF; i++) { k = int(($i - lo) / (hi - lo) * 7 + 0.5); s = s substr("_.-~=+*#", k + 1, 1) }
	print s }' "$TMP/curves" >"$TMP/want"
LC_ALL=C "$AVANIM" -d "$DB" show sp >"$TMP/out" 2>"$TMP/err"
awk '/^curves/ { on = 1; next } on && NF >= 3 { print $3 }' "$TMP/out" >"$TMP/got"
[ "$(wc -l <"$TMP/want")" -eq 3 ] && cmp -s "$TMP/want" "$TMP/got" &&
	pass "under LC_ALL=C each network's curve is an ASCII sparkline of its validation MSE" ||
	{ fail "ASCII sparklines differ:"; diff "$TMP/want" "$TMP/got"; }
if locale -a 2>/dev/null | grep -qi '^c\.utf-\?8$'; then
	LC_ALL=C.UTF-8 "$AVANIM" -d "$DB" show sp >"$TMP/out" 2>"$TMP/err"
	awk '/^curves/ { on = 1; next } on && NF >= 3 { print $3 }' "$TMP/out" |
	    sed 's/▁/_/g; s/▂/./g; s/▃/-/g; s/▄/~/g; s/▅/=/g; s/▆/+/g; s/▇/*/g; s/█/#/g' >"$TMP/got"
	cmp -s "$TMP/want" "$TMP/got" && pass "under UTF-8 the same curves in block characters" ||
		{ fail "block sparklines differ:"; diff "$TMP/want" "$TMP/got"; }
else
	echo "no C.UTF-8 locale: not checking the block characters"
fi
# --- compare against neutral ------------------------------------------
# A barely trained run is worse than predicting neutral on some rows:
# there no run is best, and its cells are flagged.
av train --train mp5/train --valid mp5/validate --hidden 3 --epochs 2 --committee 1 --name bad
expect_rc 0 "train a barely trained run"
av compare rr bad --on mp5/validate
expect_rc 0 "compare two runs"
cp "$TMP/out" "$TMP/cmp"
# Each rmse and digit row: RUN1 MARK1 RUN2 MARK2 NEUTRAL, marks '*', '!'
# or none; '*' on the lower run (and on one tied with it at the figures
# shown) only when it is below neutral, '!' on
# every run above neutral.
awk '/^(rmse|digit) / {
	line = $0; sub(/^(rmse|digit) [^ ]+/, "", line)
	n = split(line, f, " "); k = 0; m = 0
	for (i = 1; i <= n; i++) {
		if (f[i] == "*" || f[i] == "!") { mark[k] = f[i]; continue }
		v[++k] = f[i]; mark[k] = ""
	}
	neutral = v[k]; best = (v[1] <= v[2]) ? 1 : 2
	for (r = 1; r < k; r++) {
		want = (v[r] == v[best] && v[r] < neutral) ? "*" : (v[r] > neutral ? "!" : "")
		if (mark[r] != want) { print "bad marks: " $0; bad = 1 }
	}
	rows++
} END { if (rows < 14) { print rows " rows"; bad = 1 } exit bad }' "$TMP/cmp" &&
	pass "* only on a best run below neutral, ! on every run above it" ||
	{ fail "compare marks:"; cat "$TMP/cmp"; }
grep -q ' !' "$TMP/cmp" && pass "some cells are worse than neutral" ||
	fail "no cell is worse than neutral: the test shows nothing"
grep -q '^rmse all .*NEUTRAL\|NEUTRAL' "$TMP/cmp" && pass "the neutral reference is shown" ||
	fail "no neutral reference"
av compare bad --on mp5/validate --json
expect_rc 0 "compare --json"
jq -e '.neutral.rmse.all > 0' "$TMP/out" >/dev/null && pass "the JSON gives neutral's RMSE" ||
	fail "no neutral in the JSON"
jq -r '("w", "h1", "h2", "all") as $d | "\($d) \(.runs[0].overall.rmse[$d]) \(.neutral.rmse[$d]) \(.runs[0].worse_than_neutral[$d]) \(.best.rmse[$d])"' \
    "$TMP/out" >"$TMP/worse"
awk '{ worse = ($2 > $3) ? "true" : "false"; best = ($2 < $3) ? "bad" : "null"
	if ($4 != worse || $5 != best) { print "bad: " $0; bad = 1 } } END { exit bad }' "$TMP/worse" &&
	pass "JSON: worse_than_neutral and best agree with the figures" ||
	{ fail "JSON flags:"; cat "$TMP/worse"; }
finish
