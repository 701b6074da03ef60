#!/bin/sh
# --lambda is scikit-learn's Ridge(alpha) on z-scored inputs: avanim's
# ridge regression and scikit-learn's StandardScaler + Ridge, fitted on
# the same speech frames of the course-shaped data the tests make,
# predict the same track.
. "$top_srcdir/tests/lib.sh"
need_course
PY=${PYTHON3_SYSTEM:-/usr/bin/python3}
[ -x "$PY" ] || skip "no python3 at $PY"
"$PY" -c 'import sklearn' 2>/dev/null || skip "scikit-learn (python3-sklearn) is not installed"
export PYTHONPATH="$top_srcdir/tests"

av init
av import mat "$MAT" --name c
expect_rc 0 "the course data is imported"
for alpha in 0.1 10 1000; do
	av train --train c/train --valid c/validate --name "r$alpha" \
	    --algo ridge --context 0 --deltas none --center-targets none \
	    --center-inputs none \
	    --committee 1 --committee-by valid --smooth 1 --lambda "$alpha"
	expect_rc 0 "ridge with --lambda $alpha"
	av show "r$alpha"
	if grep -qiw nan "$TMP/out" || grep -Eq '[0-9]\.[0-9]{15,}' "$TMP/out"; then
		fail "show r$alpha prints nan or a 17-digit float: $(grep -iE 'nan|[0-9]\.[0-9]{15,}' "$TMP/out" | head -c 300)"
	else
		pass "show r$alpha: no nan, no 17-digit floats"
	fi
	av predict "r$alpha" --on c/validate -o "$TMP/r.csv"
	"$PY" - "$MAT" "$TMP/r.csv" "$alpha" >"$TMP/check" 2>&1 <<'PYEOF'
import sys, mat5
import numpy as np
from sklearn.linear_model import Ridge
from sklearn.preprocessing import StandardScaler
sets, silence = mat5.sets(sys.argv[1])
xa, ya = sets['train']
xv, yv = sets['validate']
sa = mat5.speech_mask(xa, silence)
sv = mat5.speech_mask(xv, silence)
X = np.array([x for x, s in zip(xa, sa) if s])
Y = np.array([y for y, s in zip(ya, sa) if s])
sc = StandardScaler().fit(X)
m = Ridge(alpha=float(sys.argv[3])).fit(sc.transform(X), Y)
want = m.predict(sc.transform(np.array(xv)))
want[~np.array(sv)] = 0
got = np.loadtxt(sys.argv[2], delimiter=',', skiprows=1)
d = np.abs(got - want).max()
print('largest difference %.3g over %d frames' % (d, len(got)))
sys.exit(0 if d < 1e-6 else 1)
PYEOF
	if [ $? -eq 0 ]; then
		pass "--lambda $alpha predicts as Ridge(alpha=$alpha): $(cat "$TMP/check")"
	else
		fail "--lambda $alpha: $(head -c 600 "$TMP/check")"
	fi
done
finish
