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
av sweep --on mp5/train --grid 'algo=w=ridge/h1=adam/h2=adam,adam hidden=3' $small --jobs 2
expect_rc 0 "a sweep with a per-dimension value"
expect_out '^ *[12]  algo=w=ridge/h1=adam/h2=adam hidden=3 ' "the per-dimension value is labelled with '/'"
if grep -q 'algo=w=ridge,' "$TMP/out"; then fail "a label has the value's commas: $(grep -m1 'algo=w=' "$TMP/out")"
else pass "no label has the value's commas"; fi
label=$(sed -n 's/^ *[12]  \(algo=w=[^ ]* hidden=3\) .*/\1/p' "$TMP/out")
av sweep --on mp5/train --grid "$label" $small
expect_rc 0 "the label pasted back into --grid runs"
expect_out "^ *1  $label " "and is the same configuration"

finish
