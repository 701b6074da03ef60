#!/bin/sh
# The default mapping against ridge regression on the honest split of the
# ECE417 data (train on repetitions 1-6 with 7 to stop on, test on 8),
# scored here from predict's CSV and the MAT-file by the test's own
# reader and segmentation, not by avanim's eval: its held-out RMSE of w
# and of h2 is at least 5% below ridge's (the default was chosen on
# repetitions 1-7 alone, bench/bench-choose.sh). Its w averages a
# committee on the inputs as they are and one on each repetition's
# inputs centred; each alone is printed beside it. The same seed gives
# the same predictions; another seed other ones.
. "$top_srcdir/tests/lib.sh"
. "$top_srcdir/tests/honest-split.sh"
need_ece417
command -v jq >/dev/null || skip "jq is not installed"
PY=${PYTHON3_SYSTEM:-/usr/bin/python3}
[ -x "$PY" ] || skip "no python3 at $PY"
export PYTHONPATH="$top_srcdir/tests"

honest_split "$DB" >"$TMP/split.log" 2>&1 || { cat "$TMP/split.log"; fail "honest split"; finish; }
pass "honest split made"

av train --train hs/train --valid hs/valid --name default
expect_rc 0 "train the default mapping"
av train --train hs/train --valid hs/valid --name ridge --algo ridge \
    --context 0 --deltas none --center-targets none --center-inputs none
expect_rc 0 "train ridge regression on the set's features"
av train --train hs/train --valid hs/valid --name raw --center-inputs none
expect_rc 0 "train the default with w on the inputs as they are only"
av train --train hs/train --valid hs/valid --name cmn --center-inputs w
expect_rc 0 "train the default with w on centred inputs only"
for r in default ridge raw cmn; do
	av predict $r --on hs/test -o "$TMP/$r.csv"
	expect_rc 0 "predict $r on the held-out repetition"
done

"$PY" - "$MAT" "$TMP/default.csv" "$TMP/ridge.csv" "$TMP/raw.csv" "$TMP/cmn.csv" >"$TMP/score" 2>&1 <<'PYEOF'
import math, sys, mat5
sets, silence = mat5.sets(sys.argv[1])
audio, visual = sets['train']
speech = mat5.speech_mask(audio, silence)
utts = mat5.utterances(speech)
first = utts[70][0]             # hs/test: utterance 70 to the end
frames = [t for t in range(first, len(audio)) if speech[t]]
def score(path):
    rows = [l.strip().split(',') for l in open(path) if l.strip()]
    if rows[0][0] == 'w':
        rows = rows[1:]
    assert len(rows) == len(audio) - first, (len(rows), len(audio) - first)
    pred = [[float(x) for x in r] for r in rows]
    return [math.sqrt(sum((pred[t - first][d] - visual[t][d]) ** 2
                          for t in frames) / len(frames)) for d in range(3)]
d, r = score(sys.argv[2]), score(sys.argv[3])
n = [math.sqrt(sum(visual[t][k] ** 2 for t in frames) / len(frames)) for k in range(3)]
a, c = score(sys.argv[4]), score(sys.argv[5])
print('%d frames: default %.3f %.3f %.3f ridge %.3f %.3f %.3f neutral %.3f %.3f %.3f w-halves %.3f %.3f'
      % ((len(frames),) + tuple(d) + tuple(r) + tuple(n) + (a[0], c[0])))
PYEOF
[ $? -eq 0 ] || fail "scoring the CSVs: $(head -c 600 "$TMP/score")"
set -- $(cat "$TMP/score")
echo "held-out RMSE (w h1 h2): default $4 $5 $6, ridge $8 $9 ${10}, neutral ${12} ${13} ${14}"
echo "w of the default's halves alone: on the inputs as they are ${16}, centred ${17}"
awk -v a="$4" -v b="$8" 'BEGIN { exit !(a <= 0.95 * b) }' &&
	pass "w: the default's $4 is at least 5% below ridge's $8" ||
	fail "w: the default's $4 is not 5% below ridge's $8"
awk -v a="$6" -v b="${10}" 'BEGIN { exit !(a <= 0.95 * b) }' &&
	pass "h2: the default's $6 is at least 5% below ridge's ${10}" ||
	fail "h2: the default's $6 is not 5% below ridge's ${10}"
# avanim's own eval agrees with the independent score
av eval default --on hs/test --json
w=$(jq -r '.overall.rmse.w' "$TMP/out")
awk -v a="$w" -v b="$4" 'BEGIN { d = a - b; exit !(d < 0.0005 && d > -0.0005) }' &&
	pass "eval's w $w is the CSV's" || fail "eval's w $w, the CSV's $4"

# the run records its recipe; the weights file its inputs
av show default --json
jq -e '.config.inputs.w == "context 8+deltas and +cmn" and .config.inputs.h2 == "context 12:2+deltas" and .config.inputs.h1 == "raw+deltas" and .config.center_inputs_both == ["w"]' "$TMP/out" >/dev/null 2>&1 &&
	pass "the run records the inputs" || fail "no inputs in the run: $(head -c 300 "$TMP/out")"
av weights export default -o "$TMP/default.weights"
grep -q '^inputs 60 24 12 8 1 1 0$' "$TMP/default.weights" &&
	grep -q '^inputs 60 24 12 8 1 1 10$' "$TMP/default.weights" &&
	grep -q '^inputs 60 24 12 0 1 1 0$' "$TMP/default.weights" &&
	grep -q '^inputs 60 24 12 12 2 1 0$' "$TMP/default.weights" &&
	pass "the weights file records each network's inputs" ||
	fail "the weights file lacks the inputs lines"
# a weights file imported elsewhere predicts the same
av weights import "$TMP/default.weights" --name again
av predict again --on hs/test -o "$TMP/again.csv"
cmp -s "$TMP/default.csv" "$TMP/again.csv" &&
	pass "imported weights predict the same track" ||
	fail "imported weights predict another track"

# determinism
av train --train hs/train --valid hs/valid --name same
av predict same --on hs/test -o "$TMP/same.csv"
cmp -s "$TMP/default.csv" "$TMP/same.csv" &&
	pass "the same seed gives the same predictions" ||
	fail "the same seed gave other predictions"
av train --train hs/train --valid hs/valid --name other --seed 2
av predict other --on hs/test -o "$TMP/other.csv"
cmp -s "$TMP/default.csv" "$TMP/other.csv" &&
	fail "another seed gave the same predictions" ||
	pass "another seed gives other predictions"
finish
