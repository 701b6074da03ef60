#!/bin/sh
# What sweep, list and show tell a researcher: the leaderboard within 80
# columns with what tells the configurations apart, labels that paste
# back into --grid, a ridge run shown without what ridge has not, and the
# configurations of merged shards told apart in list.
. "$top_srcdir/tests/lib.sh"
need_course
course_store
small="--epochs 15 --committee 1 --check-every 1 --patience 5"

# a per-dimension value is labelled as --grid takes it: '/' for its commas
av sweep --on mp5/train --grid 'algo=w=ridge/h1=adam/h2=adam,adam' --hidden 3 $small --jobs 2
expect_rc 0 "a sweep with a per-dimension value"
expect_out '^ *[12]  algo=w=ridge/h1=adam/h2=adam ' "the per-dimension value is labelled with '/'"
if grep -q 'algo=w=ridge,' "$TMP/out"; then fail "a label has the value's commas: $(grep -m1 'algo=w=' "$TMP/out")"
else pass "no label has the value's commas"; fi
label=$(sed -n 's/^ *[12]  \(algo=w=[^ ]*\) .*/\1/p' "$TMP/out")
av sweep --on mp5/train --grid "$label" --hidden 3 $small
expect_rc 0 "the label pasted back into --grid runs"
expect_out "^ *1  $label " "and is the same configuration"

# five options in the grid: the leaderboard still fits 80 columns, each
# configuration's label whole (folded under its column), the lines under
# it too
av sweep --on mp5/train --grid 'algo=adam hidden=3,4 lr=0.01 noise=0 patience=5' $small --jobs 2
expect_rc 0 "a sweep of five grid options"
expect_narrow "the leaderboard of five grid options"
for h in 3 4; do
	l="algo=adam hidden=$h lr=0.01 noise=0 patience=5"
	# a row and the lines folded under it, joined
	joined=$(awk -v h="$h" '
		/^ *[0-9]+  / { if (on) exit; on = ($0 ~ "hidden=" h "( |$)")
			if (on) { s = $2; for (i = 3; i <= NF && $i !~ /^[0-9.]+$/; i++) s = s " " $i }
			next }
		on && /^ +[^ ]/ && !/[^ ]  +[^ ]/ { sub(/^ +/, ""); s = s " " $0; next }
		on { exit }
		END { print s }' "$TMP/out")
	[ "$joined" = "$l" ] && pass "configuration hidden=$h is whole on the leaderboard" ||
		fail "configuration hidden=$h reads '$joined': $(head -8 "$TMP/out")"
done
expect_out '^best h2: algo=adam hidden=[34] lr=0.01 noise=0' "the best of h2 is named"

# a ridge run shows what ridge has: no seed, epochs, noise nor curve; in
# JSON the keys are there, null
av train --train mp5/train --valid mp5/validate --algo ridge --name r
expect_rc 0 "train ridge"
av show r
expect_rc 0 "show the ridge run"
for line in '^seed ' '^epochs ' '"seed":' '"noise":' '"epochs":' '"max_fail":' '"committee_by":' 'hidden none' '^curves '; do
	if grep -Eq "$line" "$TMP/out"; then fail "show of a ridge run has $line: $(grep -E -m1 "$line" "$TMP/out")"
	else pass "show of a ridge run has no $line"; fi
done
expect_out '"lambda": 10' "its configuration has ridge's penalty"
expect_out '^ *1  w +[0-9.]+$' "its table gives each network's training error"
av show r --json
for k in seed epochs max_epochs best_epoch; do
	[ "$(jq -c ".$k" "$TMP/out")" = null ] && pass "JSON: the run's $k is null" ||
		fail "JSON: the run's $k is $(jq -c ".$k" "$TMP/out")"
done
for k in seed noise epochs max_fail check_every goal min_grad committee_by hidden; do
	[ "$(jq -c ".config | has(\"$k\") and .$k == null" "$TMP/out")" = true ] &&
		pass "JSON: config.$k is there, null" ||
		fail "JSON: config.$k is $(jq -c ".config.$k" "$TMP/out")"
done
[ "$(jq -c .config.lambda "$TMP/out")" = 10.0 ] || [ "$(jq -c .config.lambda "$TMP/out")" = 10 ] &&
	pass "JSON: config.lambda is kept" || fail "JSON: config.lambda $(jq -c .config.lambda "$TMP/out")"
av list runs --json
[ "$(jq -c '.[] | select(.name == "r") | .epochs' "$TMP/out")" = null ] &&
	pass "list runs --json: the ridge run's epochs null" ||
	fail "list runs --json: epochs $(jq -c '.[] | select(.name == "r") | .epochs' "$TMP/out")"
# a network's run still shows its seed and epochs
av train --train mp5/train --valid mp5/validate --algo adam --hidden 3 --epochs 3 --committee 1 --name n
av show n
expect_out '^seed +1$' "a network's run shows its seed"
expect_out '"noise": [0-9.]+' "and its noise"

# after --emit and merge, list tells the configurations apart by their
# labels, and show gives each its own
av sweep --on mp5/train --grid 'hidden=3,4' --lr 0.01 $small --emit --shards "$TMP/sh"
expect_rc 0 "sweep --emit"
cp "$TMP/out" "$TMP/commands"
sh "$TMP/commands" >"$TMP/emit.log" 2>&1 && pass "the emitted commands run" ||
	fail "the emitted commands: $(head -c 300 "$TMP/emit.log")"
av merge "$TMP"/sh/*.db
expect_rc 0 "merge the shards"
av list evals
for l in 'hidden=3' 'hidden=4' 'ridge regression'; do
	grep -Eq "^eval-[0-9]+ +$l\$" "$TMP/out" && pass "list evals names the configuration '$l'" ||
		fail "list evals has no configuration '$l': $(cat "$TMP/out")"
done
expect_narrow "list evals with the configurations"
id=$(sed -n 's/^\(eval-[0-9]*\) *hidden=4$/\1/p' "$TMP/out" | tail -1)
av list evals --json
[ "$(jq -r ".[] | select(.name == \"$id\") | .label" "$TMP/out")" = hidden=4 ] &&
	pass "list evals --json gives $id its label" ||
	fail "list evals --json: $id's label is $(jq -c ".[] | select(.name == \"$id\") | .label" "$TMP/out")"
# a cross-validation no sweep labelled has none
av cv --on mp5/train --algo ridge --json
av list evals --json
last=$(jq -r '.[-1] | [.name, .label] | @tsv' "$TMP/out")
[ "$last" = "$(jq -r '.[-1].name' "$TMP/out")	" ] &&
	pass "list evals --json: a cross-validation without a label has it null" ||
	fail "list evals --json: the last is '$last'"
av show "$id"
expect_out '^label +hidden=4$' "show $id gives its label"

# compare: runs tied at the figures shown are both marked best
av train --train mp5/train --valid mp5/validate --algo ridge --name r2
av compare r r2 --on mp5/validate
expect_rc 0 "compare two runs of the same ridge"
if grep -E '^rmse ' "$TMP/out" | grep -Evq '^rmse [a-z0-9]+ +[0-9.]+ \* +[0-9.]+ \* +[0-9.]+$'; then
	fail "a tie is marked for one run: $(grep -E '^rmse ' "$TMP/out" | head -2)"
else pass "each tied row marks both runs best"; fi

# a dimension the grid does not change (h1 is ridge by default) has no
# best configuration: the line says they are alike
av sweep --on mp5/train --grid 'hidden=3,4' $small --jobs 2
expect_rc 0 "a sweep of hidden alone"
expect_out '^best h1: every configuration alike, [0-9.]+ \(ridge' "h1, which hidden does not change, has no best"
expect_out '^best w: hidden=[34], ' "w has its best"

# configurations alike (a patience longer than the epochs stops nothing)
# share their rank: neither is ahead
av sweep --on mp5/train --grid 'patience=50,60' --hidden 3 --epochs 15 --committee 1 --check-every 1 --jobs 2
expect_rc 0 "a sweep of two configurations that train alike"
[ "$(grep -Ec '^ *1  patience=(50|60) ' "$TMP/out")" -eq 2 ] &&
	pass "both are ranked 1" || fail "ranks: $(head -6 "$TMP/out")"

finish
