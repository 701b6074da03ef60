#!/bin/sh
# Training on the real ECE417 data: the course's sets, and the honest
# split by repetition, where the default networks must beat the
# always-0 predictor on w and h2.
. "$top_srcdir/tests/lib.sh"
. "$top_srcdir/tests/honest-split.sh"
need_ece417
command -v jq >/dev/null || skip "jq is not installed"

honest_split "$DB" >"$TMP/split.log" 2>&1 || { cat "$TMP/split.log"; fail "honest split"; finish; }
pass "honest split made"

# The course's way: train on av_train, stop early on av_validate.
av train --train mp5/train --valid mp5/validate --name course
expect_rc 0 "train on mp5/train"
av predict course --on mp5/test -o "$TMP/test.csv"
expect_rc 0 "predict mp5/test"
[ "$(wc -l <"$TMP/test.csv")" -eq 457 ] && pass "456 frames and a header" || fail "$(wc -l <"$TMP/test.csv") lines"

av train --train hs/train --valid hs/valid --name honest
expect_rc 0 "train on the honest split"
av predict honest --on hs/test -o "$TMP/hs.csv"
expect_rc 0 "predict the held-out repetition"
# The held-out error over the speech frames, as eval measures it (its own
# test checks eval against an independent computation).
av eval honest --on hs/test --json
expect_rc 0 "eval on the held-out repetition"
set -- $(jq -r '[.overall.rmse.w, .overall.rmse.h1, .overall.rmse.h2,
    .neutral.rmse.w, .neutral.rmse.h1, .neutral.rmse.h2] | map(tostring) | join(" ")' "$TMP/out")
echo "held-out RMSE w $1 h1 $2 h2 $3; always 0: w $4 h1 $5 h2 $6"
awk -v a="$1" -v b="$4" 'BEGIN { exit !(a < b) }' && pass "w beats always-0 ($1 < $4)" || fail "w RMSE $1, always-0 $4"
awk -v a="$3" -v b="$6" 'BEGIN { exit !(a < b) }' && pass "h2 beats always-0 ($3 < $6)" || fail "h2 RMSE $3, always-0 $6"
finish
