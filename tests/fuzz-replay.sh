#!/bin/sh
# Every fuzz target over its seed corpus and the kept regression inputs,
# with whatever sanitizers this build has: no crash, no report.
. "$top_srcdir/tests/lib.sh"
bin=$(dirname "$AVANIM")
[ -x "$bin/tests/mkdata" ] && [ -x "$bin/tests/fuzz-replay" ] ||
	skip "tests/mkdata or tests/fuzz-replay is not built"
sh "$top_srcdir/tests/fuzz/make-seeds.sh" "$bin/tests/mkdata" "$TMP/seeds" "$AVANIM" ||
	fail "make-seeds.sh failed"
if "$bin/tests/fuzz-replay" "$TMP/seeds" "$top_srcdir/tests/fuzz/regress" >"$TMP/out" 2>&1; then
	pass "replayed: $(tr '\n' ' ' <"$TMP/out")"
else
	fail "fuzz-replay: $(tail -20 "$TMP/out")"
fi
finish
