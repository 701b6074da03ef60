#!/bin/sh
# bench-choose.sh: how the default was chosen, on the training
# repetitions of the honest split only: a sweep cross-validates a grid of
# recipes on utterances 0-69 of mp5/train (repetitions 1-7, 7 folds);
# repetition 8, the honest split's test, is never seen. The leaderboard
# has ridge regression and the neutral mouth beside the recipes.
: "${AVANIM:?run through make bench}"
MAT="${ECE417_DIR:-}/ECE417_MP5_AV_Data.mat"
if [ ! -f "$MAT" ]; then
	echo "skipped: the ECE417 data is not at ${ECE417_DIR:-(unset)}"
	exit 0
fi
TMP=$(mktemp -d "${TMPDIR:-/tmp}/avanim-bench.XXXXXX")
trap 'rm -rf "$TMP"' EXIT
DB="$TMP/bench.db"
"$AVANIM" -d "$DB" init >/dev/null &&
"$AVANIM" -d "$DB" import mat "$MAT" --name mp5 >/dev/null &&
"$AVANIM" -d "$DB" segment mp5/train --labels 1234567890 >/dev/null &&
"$AVANIM" -d "$DB" split mp5/train --train 0-69 --name sel >/dev/null || {
	echo "could not set up the store"; exit 0; }
t0=$(date +%s)
"$AVANIM" -d "$DB" sweep --on sel/train --reps 7 --jobs 2 \
    --grid 'context=w=6:2/h2=6:2,w=10:2/h2=10:2 noise=0,1 lr=0.003,0.01' ||
	echo "(the sweep failed)"
echo "($(($(date +%s) - t0)) s)"
exit 0
