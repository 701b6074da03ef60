#!/bin/sh
# The command line as a new user meets it: every command answers -h and
# --help with its help, a wrong option or name gets the nearest right one,
# a missing option is named, and an unknown option is a usage error (2).
. "$top_srcdir/tests/lib.sh"
MKDATA="${MKDATA:-$(dirname "$AVANIM")/tests/mkdata}"
[ -x "$MKDATA" ] || skip "tests/mkdata is not built"

# expect_err PATTERN WHAT: stderr matches the extended regex PATTERN.
expect_err() {
	if grep -Eq -- "$1" "$TMP/err"; then pass "$2"
	else fail "$2: stderr was: $(head -c 400 "$TMP/err")"; fi
}

av init
expect_rc 0 "init"
"$MKDATA" mat ok "$TMP/ok.mat" || fail "mkdata mat ok"
av import mat "$TMP/ok.mat" --name hs
expect_rc 0 "import a MAT-file as hs"

# --- -h and --help, for every command ---
"$AVANIM" help >"$TMP/help"
cmds=$(sed -n 's/^  \([a-z][a-z-]*\) .*/\1/p' "$TMP/help")
[ -n "$cmds" ] || fail "avanim help lists no commands"
for c in $cmds; do
	"$AVANIM" help "$c" >"$TMP/want" 2>&1
	for h in -h --help; do
		av "$c" $h
		if [ "$rc" -eq 0 ] && cmp -s "$TMP/out" "$TMP/want" &&
		    [ ! -s "$TMP/err" ]; then
			pass "$c $h prints its help"
		else
			fail "$c $h: exit $rc, stderr: $(head -c 200 "$TMP/err")"
		fi
	done
	# an option no command has is a usage error everywhere
	av "$c" --no-such-option
	expect_rc 2 "$c --no-such-option"
	expect_err "^avanim: $c: unknown option --no-such-option" \
	    "$c --no-such-option: the message names it"
done
# A value that looks like -h is a value, not a request for help.
av predict nothing --on -h
expect_rc 1 "predict --on -h takes -h as the set's name"

# --- the nearest option ---
av train --train hs/train --validation hs/validate
expect_rc 2 "train --validation"
expect_err 'unknown option --validation; did you mean --valid\?' \
    "train --validation: did you mean --valid?"
av list --jsno
expect_rc 2 "list --jsno"
expect_err 'did you mean --json\?' "list --jsno: did you mean --json?"
av eval --on
expect_rc 2 "eval --on without its value"
expect_err 'option --on needs a value' "eval --on: the value is missing"
av list bogus
expect_rc 2 "list bogus"
expect_err "^avanim: list: unknown kind 'bogus': sets, faces, runs, evals or exports$" \
    "list bogus: the message names the word and the kinds"
# the nearest kind and the nearest command, as the nearest option
av list runz
expect_rc 2 "list runz"
expect_err "^avanim: list: unknown kind 'runz'; did you mean runs\\?$" "list runz: did you mean runs?"
av traen --train hs/train
expect_rc 2 "a mistyped command"
expect_err_line "^avanim: unknown command 'traen'; did you mean train\\?$" "traen: did you mean train?"
av list --json=yes
expect_rc 2 "list --json=yes"
expect_err 'option --json takes no value' "list --json=yes: no value"
av train --zzzzzz
expect_err '^avanim: train: unknown option --zzzzzz$' \
    "train --zzzzzz: nothing near, no guess"

# --- the nearest name ---
store_dump "$TMP/before"
av show hs/trian
expect_rc 1 "show hs/trian"
expect_err_line "no set, face, run, evaluation or export named 'hs/trian'; did you mean hs/train\\?" \
    "show hs/trian: did you mean hs/train?"
av train --train hs/trian --valid hs/validate --epochs 2
expect_rc 1 "train on hs/trian"
expect_err_line "no set named 'hs/trian'; did you mean hs/train\\?" \
    "train --train hs/trian: did you mean hs/train?"
av delete hs/tset
expect_rc 1 "delete hs/tset"
expect_err_line "did you mean hs/test\\?" "delete hs/tset: did you mean hs/test?"
av show nothing-like-it
expect_err_line "named 'nothing-like-it'$" "show nothing-like-it: no guess"
av show run:hs/train
expect_rc 1 "show run:hs/train, a set's name"
expect_err_line "^avanim: show: no run named 'hs/train'$" "show run:NAME names the kind asked for"
store_dump "$TMP/after"
cmp -s "$TMP/before" "$TMP/after" && pass "wrong names leave the store as it was" ||
	fail "a wrong name changed the store"
av train --train hs/train --valid hs/validate --epochs 2 --committee 1 \
    --name r1
expect_rc 0 "train r1"
av predict rr1 --on hs/test
expect_rc 1 "predict rr1"
expect_err_line "no run named 'rr1'; did you mean r1\\?" "predict rr1: did you mean r1?"

# --- what is missing, and only that ---
av render --track "$TMP/t.csv" --face mouth
expect_rc 2 "render without -o"
expect_err '^avanim: render: -o OUT is missing$' "render without -o: -o is missing"
if head -1 "$TMP/err" | grep -q -- "--face"; then
	fail "render without -o: the message names --face, which was given"
else
	pass "render without -o: --face is not named"
fi
av render --track "$TMP/t.csv"
expect_rc 2 "render without -o or --face"
expect_err '^avanim: render: -o OUT is missing$' \
	"render without -o or --face: only -o is missing (--face has a default)"
av import csv --visual "$TMP/v.csv" --name x
expect_rc 2 "import csv without --audio"
expect_err '^avanim: import: import csv: --audio FILE is missing$' \
    "import csv without --audio: --audio is missing"
av train --train hs/train
expect_err '^avanim: train: --valid SET is missing$' "train without --valid"

# --- delete takes only --force ---
store_dump "$TMP/before"
av delete --all hs/test
expect_rc 2 "delete --all is a usage error"
store_dump "$TMP/after"
cmp -s "$TMP/before" "$TMP/after" && pass "delete --all deletes nothing" ||
	fail "delete --all changed the store"
av delete -- hs/test
expect_rc 0 "delete -- hs/test"
# A name given twice is deleted, and said, once.
av delete hs/validate hs/validate
expect_rc 0 "delete a name given twice"
[ "$(grep -c 'deleted hs/validate' "$TMP/out")" -eq 1 ] &&
	pass "delete says it deleted it once" || fail "delete twice said: $(cat "$TMP/out")"
finish
