#!/bin/sh
# eval --sync on the ECE417 recordings: the recorded lip track scores far
# above its null, the always-neutral one at it, delaying the sound moves
# the lag by as much, and the lag avanim-eval(1) quotes is the one
# measured.
. "$top_srcdir/tests/lib.sh"
need_ece417
PY=${PYTHON3_SYSTEM:-/usr/bin/python3}
[ -x "$PY" ] || skip "no python3 at $PY"

# overall FIELD: a field of the overall score of the JSON in $TMP/out.
overall() {
	"$PY" -c 'import json, sys
print(json.load(open(sys.argv[1]))["overall"][sys.argv[2]])' "$TMP/out" "$1"
}

av init
av import mat "$MAT" --name mp5
expect_rc 0 "import the ECE417 data"
av eval --sync --on mp5/train --json
expect_rc 0 "eval --sync the recorded lips on mp5/train"
pct=$(overall percentile) lag=$(overall lag_ms)
awk -v x="$pct" 'BEGIN { exit !(x > 99) }' &&
	pass "recorded h2: percentile $pct of its null" ||
	fail "recorded h2: percentile $pct, expected above 99"
apct=$("$PY" -c 'import json, sys
print(json.load(open(sys.argv[1]))["inner_area"]["percentile"])' "$TMP/out")
awk -v x="$apct" 'BEGIN { exit !(x > 99) }' &&
	pass "recorded inner-lip area: percentile $apct of its null" ||
	fail "recorded inner-lip area: percentile $apct, expected above 99"
# The man page quotes the lag, rounded to 10 ms, with its sign.
quoted=$(sed -n 's/.*recorded lips of mp5\/train have a lag of \([-+][0-9]*\) ms.*/\1/p' \
    "$top_srcdir/man/avanim-eval.1")
awk -v x="$lag" -v q="$quoted" 'BEGIN { exit !(q != "" && x - q > -10 && x - q < 10) }' &&
	pass "avanim-eval(1) quotes the measured lag ($quoted ms; measured $lag)" ||
	fail "avanim-eval(1) quotes '$quoted' ms; measured $lag"
for ms in 100 200 300; do
	av eval --sync --on mp5/train --shift $ms --json
	moved=$(overall lag_ms)
	awk -v x="$moved" -v b="$lag" -v ms="$ms" 'BEGIN { d = x - b - ms; exit !(d > -33.4 && d < 33.4) }' &&
		pass "--shift $ms: the lag moves from $lag to $moved ms" ||
		fail "--shift $ms: the lag moved from $lag to $moved ms"
done
av eval --sync --neutral --on mp5/train --json
expect_rc 0 "eval --sync --neutral on mp5/train"
[ "$(overall percentile)" = 50.0 ] && [ "$(overall p)" = 1.0 ] &&
	pass "always-neutral: at the null" ||
	fail "always-neutral: percentile $(overall percentile), p $(overall p)"
finish
