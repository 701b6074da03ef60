#!/bin/sh
# Every fuzz target over its seed corpus and the kept regression inputs,
# with whatever sanitizers this build has: no crash, no report, and no
# file of theirs left behind.
. "$top_srcdir/tests/lib.sh"
bin=$(dirname "$AVANIM")
[ -x "$bin/tests/mkdata" ] && [ -x "$bin/tests/fuzz-replay" ] ||
	skip "tests/mkdata or tests/fuzz-replay is not built"
sh "$top_srcdir/tests/fuzz/make-seeds.sh" "$bin/tests/mkdata" "$TMP/seeds" "$AVANIM" ||
	fail "make-seeds.sh failed"
mkdir "$TMP/tmpdir"
if TMPDIR="$TMP/tmpdir" "$bin/tests/fuzz-replay" "$TMP/seeds" \
    "$top_srcdir/tests/fuzz/regress" >"$TMP/out" 2>&1; then
	pass "replayed: $(tr '\n' ' ' <"$TMP/out")"
else
	fail "fuzz-replay: $(tail -20 "$TMP/out")"
fi
# the targets that parse a path wrote their inputs to files of their own
# in TMPDIR, and removed them at exit
left=$(ls -A "$TMP/tmpdir")
[ -z "$left" ] && pass "no input file is left in TMPDIR" ||
	fail "left in TMPDIR: $left"
finish
