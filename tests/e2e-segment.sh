#!/bin/sh
# segment and split on course-shaped data: the utterances avanim finds are
# those of a second implementation of the silence rule and the merging
# (tests/mat5.py, reading the MAT-file itself), and split cuts the sets
# where the utterance spans say, or refuses and leaves the store as it was.
. "$top_srcdir/tests/lib.sh"
need_course
PY=${PYTHON3_SYSTEM:-/usr/bin/python3}
[ -x "$PY" ] || skip "no python3 at $PY"

# Utterances computed independently: "set index first last" lines.
PYTHONPATH="$top_srcdir/tests" "$PY" - "$MAT" >"$TMP/expected" <<'PYEOF' ||
import sys, mat5
sets, silence = mat5.sets(sys.argv[1])
for name in ('train', 'validate', 'test'):
    audio = sets[name][0]
    for k, (a, b) in enumerate(mat5.utterances(mat5.speech_mask(audio, silence))):
        print('mp5/%s %d %d %d' % (name, k, a, b))
    print('frames mp5/%s %d' % (name, len(audio)))
PYEOF
	fail "the independent reading of the MAT-file failed"

av init
av import mat "$MAT" --name mp5
expect_rc 0 "import mat"

# avanim's utterances, from show's table.
for s in train validate test; do
	av show "mp5/$s"
	awk -v s="mp5/$s" '/^ *UTT/ { t = 1; next } t && NF >= 4 { print s, $1, $2, $3 }' \
		"$TMP/out" >>"$TMP/got"
done
for s in train:80 validate:10 test:10; do
	n=$(grep -c "^mp5/${s%:*} " "$TMP/got")
	e=$(grep -c "^mp5/${s%:*} " "$TMP/expected")
	if [ "$n" -eq "${s#*:}" ] && [ "$e" -eq "${s#*:}" ]; then
		pass "mp5/${s%:*}: ${s#*:} utterances"
	else
		fail "mp5/${s%:*}: avanim finds $n utterances, the test's reading $e, expected ${s#*:}"
	fi
done
grep -v '^frames' "$TMP/expected" >"$TMP/exp-utts"
if cmp -s "$TMP/got" "$TMP/exp-utts"; then
	pass "first and last frame of all 100 utterances as computed by the test"
else
	fail "utterance frames differ: $(diff "$TMP/got" "$TMP/exp-utts" | head -5 | tr '\n' ' ')"
fi
# A few spot checks spelled out.
for u in "mp5/train 0 " "mp5/train 79 " "mp5/validate 9 " "mp5/test 0 "; do
	g=$(grep "^$u" "$TMP/got")
	e=$(grep "^$u" "$TMP/exp-utts")
	[ -n "$g" ] && [ "$g" = "$e" ] && pass "utterance $u: $g" ||
		fail "utterance $u: avanim '$g', expected '$e'"
done
# Unlabelled utterances go by their index within the repetition.
av show mp5/train
expect_out '^ +13 +[0-9]+ +[0-9]+ +[0-9]+ +#3$' "unlabelled utterance 13 shows as #3"

# Labels: a string cycles.
av segment mp5/train --labels 1234567890
expect_rc 0 "segment --labels"
av show mp5/train --json
labels=$(grep '"label"' "$TMP/out" | sed 's/.*: "\(.*\)".*/\1/' | tr -d '\n')
exp=$(i=0; while [ $i -lt 8 ]; do printf 1234567890; i=$((i + 1)); done)
[ "$labels" = "$exp" ] && pass "labels cycle over the 80 utterances" ||
	fail "labels are '$labels'"
# Re-segmenting with the same rule keeps them; another rule drops them.
av segment mp5/train
expect_out 'labels kept' "segment with the same rule keeps the labels"
av show mp5/train --json
grep -c '"label": "' "$TMP/out" | grep -qx 80 && pass "80 labels still there" ||
	fail "labels lost"
for rule in "15 5" "2 3"; do
	set -- $rule
	av segment mp5/train --gap "$1" --min "$2"
	n=$(PYTHONPATH="$top_srcdir/tests" "$PY" -c "
import sys, mat5
sets, sil = mat5.sets(sys.argv[1])
print(len(mat5.utterances(mat5.speech_mask(sets['train'][0], sil), $1, $2)))" "$MAT")
	expect_out "^mp5/train: $n utterances \\(gap $1, min $2\\), unlabelled" \
		"--gap $1 --min $2 gives $n utterances as the test computes"
done
av segment mp5/train --labels 1234567890
av segment mp5/validate
# A labels file: one a line, the count must match.
printf '1\n2\n3\n4\n5\n6\n7\n8\n9\n' >"$TMP/nine.txt"
store_dump "$TMP/before"
av segment mp5/validate --labels-file "$TMP/nine.txt"
expect_rc 1 "a labels file with 9 labels for 10 utterances"
expect_err_line "nine.txt: 9 labels, but the set has 10 utterances" "the message names the file and both counts"
store_dump "$TMP/after"
cmp -s "$TMP/before" "$TMP/after" && pass "store unchanged" || fail "store changed"
# A label string whose length does not divide the utterances would
# shift every repetition after the first: refused, the store unchanged.
av segment mp5/validate --labels 12345678
expect_rc 1 "8 labels for 10 utterances"
expect_err_line "segment: mp5/validate: --labels: 8 labels do not fit the 10 utterances a whole number of times" \
	"the message gives both counts"
av segment mp5/validate --labels one,two,three
expect_rc 1 "3 comma-separated labels for 10 utterances"
store_dump "$TMP/after"
cmp -s "$TMP/before" "$TMP/after" && pass "store unchanged by the refused labels" ||
	fail "store changed by refused labels"
av segment mp5/validate --labels 12345
expect_rc 0 "5 labels for 10 utterances fit twice"
printf '1\n2\n3\n4\n5\n6\n7\n8\n9\n0\n' >"$TMP/ten.txt"
av segment mp5/validate --labels-file "$TMP/ten.txt"
expect_rc 0 "a labels file with 10 labels"
av segment mp5/validate --labels 12 --labels-file "$TMP/ten.txt"
expect_rc 2 "--labels and --labels-file together"
# A label is UTF-8 text without control characters (C1's either): it
# is printed in tables and JSON.
printf '\377\n2\n3\n4\n5\n6\n7\n8\n9\n0\n' >"$TMP/latin1.txt"
expect_refused "latin1.txt: line 1: not valid UTF-8" "a label file that is not UTF-8" \
	segment mp5/validate --labels-file "$TMP/latin1.txt"
expect_refused "label 2: control character in a label" "a label of a C1 control" \
	segment mp5/validate --labels "a,$(printf '\302\205')"
expect_refused "mp5/validate: --labels: the set has no utterances to label" \
	"labels when the rule finds no utterance" segment mp5/validate --min 100000 --labels 12
av segment mp5/validate --labels "é,2,3,4,5"
expect_rc 0 "labels of UTF-8 letters"
# A labels file an editor saved with a byte order mark: its first label
# is the one written, not the mark and it.
{ printf '\357\273\277'; cat "$TMP/ten.txt"; } >"$TMP/ten-bom.txt"
av segment mp5/validate --labels-file "$TMP/ten-bom.txt"
expect_rc 0 "a labels file with a byte order mark"
av show mp5/validate --json
grep -q '"label": "1"' "$TMP/out" && pass "its first label is 1" ||
	fail "the first label: $(grep -m1 '"label"' "$TMP/out")"
av segment mp5/validate --labels-file "$TMP/missing.txt"
expect_rc 1 "a missing labels file"
grep -q "missing.txt" "$TMP/err" && pass "the message names the missing file" ||
	fail "message: $(cat "$TMP/err")"

# split: the honest split by repetition.
av split mp5/train --train 0-59 --valid 60-69 --test 70-79 --name rep
expect_rc 0 "split by repetition"
first() { awk -v s="$1" -v k="$2" '$1 == s && $2 == k { print $3 }' "$TMP/exp-utts"; }
total=$(awk '$2 == "mp5/train" { print $3 }' "$TMP/expected")
f0=$(first mp5/train 0); f60=$(first mp5/train 60); f70=$(first mp5/train 70)
for part in "train $f0 $f60 60" "valid $f60 $f70 10" "test $f70 $total 10"; do
	set -- $part
	av show "rep/$1" --json
	frames=$(sed -n 's/^  "frames": \([0-9]*\),/\1/p' "$TMP/out")
	utts=$(sed -n 's/^  "utterances": \([0-9]*\),/\1/p' "$TMP/out")
	first0=$(grep -m1 '"first"' "$TMP/out" | tr -dc 0-9)
	if [ "$frames" -eq $(($3 - $2)) ] && [ "$utts" -eq "$4" ] && [ "$first0" -eq 0 ]; then
		pass "rep/$1: frames $2-$(($3 - 1)) of mp5/train, $4 utterances from frame 0"
	else
		fail "rep/$1: $frames frames (expected $(($3 - $2))), $utts utterances, first at $first0"
	fi
	grep -q '"parent": "mp5/train"' "$TMP/out" || fail "rep/$1: no parent"
	grep -q "\"provenance\": \"split of mp5/train: utterances" "$TMP/out" ||
		fail "rep/$1: no provenance"
done
# The segments are re-based: utterance 5 of rep/test is utterance 75.
av show rep/test
g=$(awk '/^ *UTT/ { t = 1; next } t && $1 == 5 { print $2, $3, $5 }' "$TMP/out")
e=$(awk -v o="$f70" '$1 == "mp5/train" && $2 == 75 { print $3 - o, $4 - o, 6 }' "$TMP/exp-utts")
[ "$g" = "$e" ] && pass "rep/test utterance 5 is mp5/train's 75 re-based, label kept ($g)" ||
	fail "rep/test utterance 5: '$g', expected '$e'"
# Audio is copied: the same frames re-segment the same way.
av segment rep/test
expect_out 'rep/test: 10 utterances' "rep/test re-segments into 10 utterances"

# Refusals leave the store as it was.
store_dump "$TMP/before"
av split mp5/train --train 0-59 --valid 55-69 --name bad
expect_rc 1 "overlapping ranges"
expect_err_line "--train 0-59 and --valid 55-69 overlap \\(utterances 55-59\\)" "the message names the overlap"
av split mp5/train --train 0-59 --test 70-80 --name bad
expect_rc 1 "a range past the last utterance"
expect_err_line "--test 70-80: mp5/train has 80 utterances \\(0-79\\)" "the message names the range and the count"
av split mp5/validate --test 10-12 --name bad
expect_rc 1 "a range past the end of mp5/validate"
av split mp5/train --train 0-9 --name rep
expect_rc 1 "a name that exists"
expect_err_line "split: a set named 'rep/train' exists already; choose another --name, or delete that set first\$" \
	"the message names the set and offers no --replace, which split has not"
av split mp5/train --train 99999999999999999999 --name bad
expect_rc 2 "an index past the range of numbers"
grep -q "'99999999999999999999': an utterance index past" "$TMP/err" &&
	pass "the message gives the index as it was typed" ||
	fail "an index past the range: $(cat "$TMP/err")"
av split mp5/train --train 9-3 --name bad
expect_rc 2 "a backwards range"
av split mp5/train --name bad
expect_rc 2 "no range at all"
store_dump "$TMP/after"
if cmp -s "$TMP/before" "$TMP/after"; then pass "refused splits left the store unchanged"
else fail "the store changed: $(diff "$TMP/before" "$TMP/after" | head -3)"; fi
finish
