#!/bin/sh
# avanim demo: the corpus in the store and on disk, the same for the same
# seed across runs, another for another seed.
. "$top_srcdir/tests/lib.sh"

# sha SET: the sha256 of the set's audio, as "show --json" reports it.
sha() {
	av show "$1" --json
	sed -n 's/^ *"sha256": *"\([0-9a-f]*\)".*/\1/p' "$TMP/out" | head -1
}

av demo -o "$TMP/out1"
expect_rc 0 "demo"
expect_out '^demo: corpus .* 120 utterances' "the corpus stage reports 120 utterances"
expect_out '^demo: store ' "the store stage ran"
for f in mouth.png mouth-mesh.txt train.wav validate.wav test.wav train.csv \
    validate.csv test.csv; do
	[ -s "$TMP/out1/$f" ] && pass "$f written" || fail "$f missing"
done
av list sets
expect_out '^demo/train +[0-9]+ +60 +3 +[0-9]+ +80 +yes' "demo/train: 80 labelled utterances"
expect_out '^demo/validate +[0-9]+ +60 +3 +[0-9]+ +20 +yes' "demo/validate: 20"
expect_out '^demo/test +[0-9]+ +60 +3 +[0-9]+ +20 +yes' "demo/test: 20"
av list faces
expect_out '^demo-mouth +280 +180 +gray +33 +42 +ece417' "the drawn face"
first=$(sha demo/train)

# Again, in another process: the same corpus, replacing the first.
av demo -o "$TMP/out2"
expect_rc 0 "demo again"
[ "$(sha demo/train)" = "$first" ] && pass "the same seed gives the same corpus" ||
	fail "the corpus changed between runs with the same seed"
cmp -s "$TMP/out1/test.wav" "$TMP/out2/test.wav" && pass "the same speech" ||
	fail "test.wav differs between runs"
cmp -s "$TMP/out1/mouth.png" "$TMP/out2/mouth.png" && pass "the same mouth" ||
	fail "mouth.png differs between runs"
av list sets
[ "$(grep -c '^demo/' "$TMP/out")" -eq 3 ] && pass "still three demo sets" ||
	fail "the demo's sets were not replaced"

av demo -o "$TMP/out3" --seed 2
expect_rc 0 "demo --seed 2"
[ "$(sha demo/train)" != "$first" ] && pass "another seed, another corpus" ||
	fail "--seed 2 gave the corpus of seed 1"

# The files make the same objects again.
av import wav "$TMP/out3/test.wav" --visual "$TMP/out3/test.csv" --name again
expect_rc 0 "import wav of the demo's test speech and track"
av import face --image "$TMP/out3/mouth.png" --mesh "$TMP/out3/mouth-mesh.txt" \
	--name mouth2
expect_rc 0 "import face of the drawn mouth and its mesh"

av demo extra
expect_rc 2 "demo takes no arguments"
av demo --seed x
expect_rc 2 "--seed x"
finish
