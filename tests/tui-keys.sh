#!/bin/sh
# The workbench's key tables and the key list of avanim-tui(1) are the
# same: every screen, every key, every help text, in order.
. "$top_srcdir/tests/lib.sh"
page="$top_srcdir/man/avanim-tui.1"

"$AVANIM" tui --keys >"$TMP/keys"
rc=$?
[ "$rc" -eq 0 ] && pass "tui --keys exits 0" || fail "tui --keys exit $rc"
# Each screen has keys, and the global keys are listed.
for s in All Data Runs Evaluate Preview Export Face Live; do
	grep -q "^$s	" "$TMP/keys" && pass "--keys lists $s" ||
		fail "--keys lists no keys for $s"
done
# Every line is SCREEN<TAB>KEYS<TAB>HELP with nothing empty.
if awk -F'\t' 'NF != 3 || $1 == "" || $2 == "" || $3 == "" { bad = 1 }
    END { exit bad }' "$TMP/keys"; then
	pass "every key has a name and a help text"
else
	fail "a key line is malformed: $(awk -F'\t' 'NF != 3' "$TMP/keys" | head -2)"
fi
# No key does two things on one screen (or clashes with a global key).
dups=$(awk -F'\t' '{ n = split($2, k, ", "); for (i = 1; i <= n; i++)
    print $1 "\t" k[i] }' "$TMP/keys" | awk -F'\t' '
    $1 == "All" { global[$2] = 1; next } { print; if ($2 in global)
    print $1 "\t" $2 }' | sort | uniq -d)
[ -z "$dups" ] && pass "no key is bound twice on a screen" ||
	fail "keys bound twice: $(echo "$dups" | tr '\n\t' '; ')"

# The page's KEYS section, as the same lines.
awk '
/^\.Sh / { inkeys = ($2 == "KEYS"); next }
!inkeys { next }
/^\.Ss / { sub(/^\.Ss /, ""); screen = $0; next }
/^\.It Li / { sub(/^\.It Li /, ""); keys = $0; want = 1; next }
/^\./ { next }
want { print screen "\t" keys "\t" $0; want = 0 }
' "$page" >"$TMP/page"
if cmp -s "$TMP/keys" "$TMP/page"; then
	pass "avanim-tui(1) lists exactly the keys of the tables"
else
	fail "avanim-tui(1) and tui --keys differ: $(diff "$TMP/keys" "$TMP/page" | grep '^[<>]' | head -6 | tr '\n' ' ')"
fi
finish
