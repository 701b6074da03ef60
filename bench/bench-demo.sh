#!/bin/sh
# bench-demo.sh: avanim demo from an empty store, as the README's first
# command runs it: the wall time of each stage (as the demo reports it)
# and of the whole, the corpus's size, and the test set's RMSE per
# dimension next to the always-neutral predictor's. The goal: the whole
# demo under 60 s on a 2-core machine.
#
# Environment (set by make bench): AVANIM. Prints a table; never fails.

: "${AVANIM:?run through make bench}"
TMP=$(mktemp -d "${TMPDIR:-/tmp}/avanim-bench.XXXXXX")
trap 'rm -rf "$TMP"' EXIT

start=$(date +%s.%N)
if ! "$AVANIM" -d "$TMP/demo.db" demo -o "$TMP/out" >"$TMP/log" 2>&1; then
	echo "avanim demo failed: $(tail -1 "$TMP/log")"
	exit 0
fi
end=$(date +%s.%N)

printf '%-10s %9s  %s\n' STAGE SECONDS "WHAT IT MADE"
sed -n 's/^demo: \([a-z]*\) *\([0-9.]*\) s  \(.*\)$/\1 \2 \3/p' "$TMP/log" |
	while read -r stage secs what; do
		printf '%-10s %9s  %s\n' "$stage" "$secs" "$(echo "$what" | cut -c1-70)"
	done
awk -v s="$start" -v e="$end" 'BEGIN { printf "%-10s %9.2f  (goal: under 60 s)\n", "whole", e - s }'
echo
awk '$1 == "overall" || $1 == "neutral" { printf "%-10s RMSE w %6s  h1 %6s  h2 %6s  (px of the drawn mouth)\n", $1, $3, $4, $5 }' "$TMP/log"
exit 0
