#!/bin/sh
# Import the ECE417 data with the built avanim as a user would, and check
# what the store then says about it.
. "$top_srcdir/tests/lib.sh"
need_ece417
command -v jq >/dev/null || skip "jq is not installed"

av list
expect_rc 1 "list before init"
expect_err_line "no store here.*avanim init" "list before init says to run init"

av init
expect_rc 0 "init"
av init
expect_rc 0 "init twice is harmless"

av import mat "$MAT" --name mp5
expect_rc 0 "import mat"

# Shapes, silence model and provenance, from show --json.
check_set() {	# name frames audio-cols visual-rows
	av show "$1" --json
	expect_rc 0 "show $1 --json"
	got=$(jq -r '[.frames, .audio.rows, .audio.cols,
	    (if .visual == null then "none" else "\(.visual.rows)x\(.visual.cols)" end),
	    .silence[0], .silence[1], .fps] | map(tostring) | join(" ")' "$TMP/out")
	want="$2 $2 $3 $4 -2.35628879 0.37764942 30"
	# The thresholds compare to the 8 decimals DATA.md gives.
	got=$(echo "$got" | awk '{ printf "%s %s %s %s %.8f %.8f %s", $1, $2, $3, $4, $5, $6, $7 }')
	want=$(echo "$want" | awk '{ printf "%s %s %s %s %.8f %.8f %s", $1, $2, $3, $4, $5, $6, $7 }')
	if [ "$got" = "$want" ]; then pass "$1 is $want"
	else fail "$1: got '$got', want '$want'"; fi
}
check_set mp5/train 3904 60 3904x3
check_set mp5/validate 480 60 480x3
check_set mp5/test 456 60 none

av show mp5/train --json
sha=$(sha256sum "$MAT" | cut -d' ' -f1)
[ "$(jq -r .sha256 "$TMP/out")" = "$sha" ] && pass "sha256 recorded" ||
	fail "sha256: $(jq -r .sha256 "$TMP/out") != $sha"
[ "$(jq -r .source "$TMP/out")" = "$MAT" ] && pass "source recorded" ||
	fail "source: $(jq -r .source "$TMP/out")"
[ "$(jq -r .utterances "$TMP/out")" = 80 ] && pass "80 utterances in mp5/train" ||
	fail "utterances: $(jq -r .utterances "$TMP/out")"

# The same file again under the same name is refused, store unchanged.
store_dump "$TMP/before"
av import mat "$MAT" --name mp5
expect_rc 1 "second import of the same file"
expect_err_line "already imported.*--replace" "the refusal says --replace"
store_dump "$TMP/after"
cmp -s "$TMP/before" "$TMP/after" && pass "store unchanged by the refusal" ||
	fail "store changed by a refused import"
av import mat "$MAT" --name mp5 --replace
expect_rc 0 "import --replace"

# A --name with an empty part between its '/'s (the sets would be
# "foo//train") is refused in one line that says what was meant, exit 2,
# the store unchanged.
store_dump "$TMP/before"
for bad in foo/ /foo foo//bar; do
	av import mat "$MAT" --name "$bad"
	expect_rc 2 "import mat --name $bad"
	meant=$(echo "$bad" | sed 's,//*,/,g; s,^/,,; s,/$,,')
	expect_err_line "^avanim: import: --name '$bad' has an empty part .*: write '$meant'\$" \
		"--name $bad: refused, naming $meant"
done
av import mat "$MAT" --name /
expect_rc 2 "import mat --name /"
expect_err_line "^avanim: import: --name '/' has no part between its '/'s\$" "--name /: refused"
store_dump "$TMP/after"
cmp -s "$TMP/before" "$TMP/after" && pass "store unchanged by the bad names" ||
	fail "store changed by an import under a bad --name"

# The face from the JPEG and from the PNG: same size, same pixels.
av import face --image "$ECE417_DIR/mouth.jpg" --mesh "$ECE417_DIR/mesh.txt" --name mouth
expect_rc 0 "import face (JPEG)"
av import face --image "$ECE417_DIR/mouth.png" --mesh "$ECE417_DIR/mesh.txt" --name mouth-png
expect_rc 0 "import face (PNG)"
av show face:mouth --json
got=$(jq -r '"\(.width)x\(.height) \(.channels) \(.vertices) \(.triangles) \(.rig)"' "$TMP/out")
[ "$got" = "130x79 1 33 42 ece417" ] && pass "mouth is 130x79 gray, 33 vertices, 42 triangles" ||
	fail "mouth: $got"
p1=$(sqlite3 "$DB" "SELECT hex(data) FROM blob, face WHERE blob.id = pixels_blob AND name = 'mouth'" | sha256sum)
p2=$(sqlite3 "$DB" "SELECT hex(data) FROM blob, face WHERE blob.id = pixels_blob AND name = 'mouth-png'" | sha256sum)
[ "$p1" = "$p2" ] && pass "JPEG and PNG give the same pixels" ||
	fail "JPEG and PNG pixels differ"

# list, in both forms.
av list
expect_rc 0 "list"
expect_out "^mp5/train +3904 +60 +3 " "list shows mp5/train"
expect_out "^mouth +130x79 +gray +33 +42 +ece417" "list shows the face"
av list sets --json
n=$(jq length "$TMP/out")
[ "$n" = 3 ] && pass "list sets --json has 3 sets" || fail "list sets --json: $n"

# The store is chosen by AVANIM_DB when -d is not given.
AVANIM_DB="$DB" "$AVANIM" list faces >"$TMP/out" 2>&1
expect_out "mouth-png" "AVANIM_DB picks the store"

# CSV import round trip: write a set out as CSV and read it back.
sqlite3 -csv "$DB" "SELECT 1" >/dev/null 2>&1 || skip "sqlite3 CLI missing"
printf 'a,b\n1,2\n3,4\n-1,0.5\n' >"$TMP/a.csv"
printf 'w,h1,h2\n0,0,0\n1,2,3\n0.5,0.25,-1\n' >"$TMP/v.csv"
av import csv --audio "$TMP/a.csv" --visual "$TMP/v.csv" --name small --silence 0,0
expect_rc 0 "import csv"
# Eight speech frames are one utterance, said in the singular.
printf 'a,b\n' >"$TMP/one.csv"
for i in 1 2 3 4 5 6 7 8; do echo 1,1 >>"$TMP/one.csv"; done
av import csv --audio "$TMP/one.csv" --name one --silence 0,0
expect_out "8 frames .* 1 utterance\$" "import csv: 1 utterance, not 1 utterances"
av show small --json
got=$(jq -r '"\(.frames) \(.audio.cols) \(.visual.cols) \(.speech_frames)"' "$TMP/out")
[ "$got" = "3 2 3 2" ] && pass "csv set has 3 frames, 2 speech" || fail "csv set: $got"

# The summary line pads a name by the columns it takes, as list does: a
# name in another script lines up with its ASCII twin.
av import csv --audio "$TMP/a.csv" --visual "$TMP/v.csv" --name small2 --silence 0,0
sed 's/^small2/smäll2/' "$TMP/out" >"$TMP/ascii.line"
av import csv --audio "$TMP/a.csv" --visual "$TMP/v.csv" --name smäll2 --silence 0,0
cmp -s "$TMP/out" "$TMP/ascii.line" &&
	pass "import csv: a UTF-8 name keeps the columns in line" ||
	fail "import csv: '$(cat "$TMP/out")' against '$(cat "$TMP/ascii.line")'"
av import face --image "$ECE417_DIR/mouth.png" --mesh "$ECE417_DIR/mesh.txt" --name mouth2
sed 's/^mouth2/möuth2/' "$TMP/out" >"$TMP/ascii.line"
av import face --image "$ECE417_DIR/mouth.png" --mesh "$ECE417_DIR/mesh.txt" --name möuth2
cmp -s "$TMP/out" "$TMP/ascii.line" &&
	pass "import face: a UTF-8 name keeps the columns in line" ||
	fail "import face: '$(cat "$TMP/out")' against '$(cat "$TMP/ascii.line")'"
av delete small2 smäll2 mouth2 möuth2
expect_rc 0 "delete the sets and faces of UTF-8 names"

# delete is all or nothing.
store_dump "$TMP/before"
av delete small nosuchthing
expect_rc 1 "delete with an unknown name"
store_dump "$TMP/after"
cmp -s "$TMP/before" "$TMP/after" && pass "nothing deleted" || fail "delete was partial"
av delete small
expect_rc 0 "delete small"
av show small
expect_rc 1 "small is gone"

# check: a sound store passes; a damaged copy does not.
av check
expect_rc 0 "check on a sound store"
expect_out "integrity_check: ok" "check runs integrity_check"
expect_out "^[0-9]+ objects checked, 0 problems" "check counts the objects"
cp "$DB" "$TMP/bad.db"
sqlite3 "$TMP/bad.db" "PRAGMA ignore_check_constraints = 1;
    UPDATE featureset SET audio_rows = 400, frames = 400 WHERE name = 'mp5/test';
    UPDATE segment SET last_frame = 9999 WHERE idx = 3 AND set_id =
      (SELECT id FROM featureset WHERE name = 'mp5/train');"
"$AVANIM" -d "$TMP/bad.db" check --quiet >"$TMP/out" 2>&1
rc=$?
expect_rc 1 "check on a damaged store"
expect_out "problem: set mp5/test: .*needs 192000 bytes, blob has 218880" "check finds the wrong shape"
expect_out "problem: set mp5/train: utterance 3" "check finds the bad utterance"

# Usage errors exit 2 with a usage line.
av import mat
expect_rc 2 "import mat without a file"
grep -q "^usage:" "$TMP/err" && pass "usage line printed" || fail "no usage line"
av frobnicate
expect_rc 2 "unknown command"
finish
