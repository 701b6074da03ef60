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

finish
