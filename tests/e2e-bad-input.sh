#!/bin/sh
# Every kind of bad input gets one line naming the file and the problem,
# exit status 1, and leaves the store exactly as it was.
. "$top_srcdir/tests/lib.sh"
MKDATA="${MKDATA:-$(dirname "$AVANIM")/tests/mkdata}"
[ -x "$MKDATA" ] || skip "tests/mkdata is not built"

av init
# Something in the store, so that "unchanged" means something.
"$MKDATA" mat ok "$TMP/ok.mat" || fail "mkdata mat ok"
av import mat "$TMP/ok.mat" --name base
expect_rc 0 "import a good MAT-file"

# refused FILE PATTERN WHAT ARGS...: the import fails cleanly.
refused() {
	file=$1 pattern=$2 what=$3
	shift 3
	store_dump "$TMP/before"
	av import "$@"
	expect_rc 1 "$what"
	expect_err_line "^avanim: import: .*$(basename "$file").*$pattern" "$what: message"
	store_dump "$TMP/after"
	cmp -s "$TMP/before" "$TMP/after" && pass "$what: store unchanged" ||
		fail "$what: the store changed"
}

# --- MAT-files ---
for kind in no-train no-validate visual-rows frames-mismatch valid-dims \
    no-visual-field test-int test-nan no-silence silence-3; do
	"$MKDATA" mat $kind "$TMP/$kind.mat"
done
refused "$TMP/no-train.mat" "variable 'av_train' missing" "MAT missing av_train" mat "$TMP/no-train.mat" --name x
refused "$TMP/no-validate.mat" "variable 'av_validate' missing" "MAT missing av_validate" mat "$TMP/no-validate.mat" --name x
refused "$TMP/no-silence.mat" "variable 'silenceModel' missing" "MAT missing silenceModel" mat "$TMP/no-silence.mat" --name x
refused "$TMP/visual-rows.mat" "'av_train.visual' is 4 x 40, expected 3 x 40" "MAT visual with 4 rows" mat "$TMP/visual-rows.mat" --name x
refused "$TMP/frames-mismatch.mat" "'av_train.visual' is 3 x 39, expected 3 x 40" "MAT audio and visual of different lengths" mat "$TMP/frames-mismatch.mat" --name x
refused "$TMP/valid-dims.mat" "'av_validate.audio' is 59 x 20, expected 60 x N" "MAT validation audio of other dims" mat "$TMP/valid-dims.mat" --name x
refused "$TMP/no-visual-field.mat" "'av_validate' has no field 'visual'" "MAT struct without visual" mat "$TMP/no-visual-field.mat" --name x
refused "$TMP/test-int.mat" "'testAudio' is an integer type" "MAT integer testAudio" mat "$TMP/test-int.mat" --name x
refused "$TMP/test-nan.mat" "'testAudio' has a NaN or infinite value" "MAT with NaN" mat "$TMP/test-nan.mat" --name x
refused "$TMP/silence-3.mat" "'silenceModel' is 1 x 3, expected 2 thresholds" "MAT with 3 thresholds" mat "$TMP/silence-3.mat" --name x
size=$(wc -c <"$TMP/ok.mat")
for cut in 0 64 127 200 $((size / 2)) $((size - 8)); do
	head -c $cut "$TMP/ok.mat" >"$TMP/cut$cut.mat"
	refused "$TMP/cut$cut.mat" "(not a readable MAT-file|missing|cannot be read|truncated|damaged|no field|expected)" "MAT truncated at $cut bytes" mat "$TMP/cut$cut.mat" --name x
done
# Compressed (MATLAB -v7) files: a good one imports, cut ones do not.
"$MKDATA" mat zlib "$TMP/zlib.mat"
av import mat "$TMP/zlib.mat" --name zlib
expect_rc 0 "a compressed MAT-file imports"
zsize=$(wc -c <"$TMP/zlib.mat")
for cut in 200 $((zsize / 2)) $((zsize - 30)); do
	head -c $cut "$TMP/zlib.mat" >"$TMP/zcut$cut.mat"
	refused "$TMP/zcut$cut.mat" "(damaged or truncated|does not inflate)" "compressed MAT truncated at $cut bytes" mat "$TMP/zcut$cut.mat" --name x
done
refused "$top_srcdir/tests/fuzz/regress/matfile/huge-field-dims.mat" "claims more than the limit" "MAT whose field claims 60 x 4294967080 values" mat "$top_srcdir/tests/fuzz/regress/matfile/huge-field-dims.mat" --name x
head -c 4000 /dev/urandom >"$TMP/garbage.mat" 2>/dev/null ||
	dd if=/dev/urandom of="$TMP/garbage.mat" bs=4000 count=1 2>/dev/null
refused "$TMP/garbage.mat" "not a readable MAT-file" "MAT of random bytes" mat "$TMP/garbage.mat" --name x
refused "$TMP/nothere.mat" "No such file" "MAT that does not exist" mat "$TMP/nothere.mat" --name x
mkdir "$TMP/adir.mat"
refused "$TMP/adir.mat" "not a regular file \(a directory\)" "MAT that is a directory" mat "$TMP/adir.mat" --name x

# --- CSV ---
printf '1,2\n3,4\n5,6\n' >"$TMP/a3.csv"
printf '1,2,3\n4,5\n' >"$TMP/ragged.csv"
printf '1,2\n3,abc\n' >"$TMP/word.csv"
printf '1,2\n3,NaN\n' >"$TMP/nan.csv"
printf '1,2\ninf,3\n' >"$TMP/inf.csv"
printf '0,0,0\n1,1,1\n' >"$TMP/v2.csv"
printf '0,0\n1,1\n2,2\n' >"$TMP/v3x2.csv"
: >"$TMP/empty.csv"
refused "$TMP/ragged.csv" "line 2: 2 fields, the rows before have 3" "CSV with ragged rows" csv --audio "$TMP/ragged.csv" --name x
refused "$TMP/word.csv" "line 2, field 2: 'abc' is not a number" "CSV with a word" csv --audio "$TMP/word.csv" --name x
refused "$TMP/nan.csv" "line 2, field 2: 'NaN' is not a finite number" "CSV with NaN" csv --audio "$TMP/nan.csv" --name x
refused "$TMP/inf.csv" "line 2, field 1: 'inf' is not a finite number" "CSV with Inf" csv --audio "$TMP/inf.csv" --name x
refused "$TMP/empty.csv" "no data rows" "empty CSV" csv --audio "$TMP/empty.csv" --name x
refused "$TMP/v2.csv" "2 frames, but .*a3.csv has 3" "audio and visual of different lengths" csv --audio "$TMP/a3.csv" --visual "$TMP/v2.csv" --name x
refused "$TMP/v3x2.csv" "2 values a row, expected 3" "visual with 2 columns" csv --audio "$TMP/a3.csv" --visual "$TMP/v3x2.csv" --name x
printf 'w,h2,h1\n0,0,0\n1,1,1\n2,2,2\n' >"$TMP/vorder.csv"
refused "$TMP/vorder.csv" "its header names the columns w,h2,h1; a track's are w,h1,h2, in that order" "visual whose header orders its columns otherwise" csv --audio "$TMP/a3.csv" --visual "$TMP/vorder.csv" --name x
# NaN or infinity in the first row is refused, not dropped as a header.
printf 'nan,2\n3,4\n5,6\n' >"$TMP/nan1.csv"
printf '1e400,2\n3,4\n' >"$TMP/huge1.csv"
refused "$TMP/nan1.csv" "line 1, field 1: 'nan' is not a finite number" "CSV with NaN in its first row" csv --audio "$TMP/nan1.csv" --name x
refused "$TMP/huge1.csv" "line 1, field 1: '1e400' is not a finite number" "CSV with a number out of range in its first row" csv --audio "$TMP/huge1.csv" --name x
# A byte order mark (a spreadsheet's "CSV UTF-8") hides neither the
# first row nor a header's names.
printf '\357\273\277h1,w,h2\n0,0,0\n1,1,1\n2,2,2\n' >"$TMP/vbom.csv"
refused "$TMP/vbom.csv" "its header names the columns h1,w,h2; a track's are w,h1,h2, in that order" "visual with a byte order mark and its columns in another order" csv --audio "$TMP/a3.csv" --visual "$TMP/vbom.csv" --name x
printf '\357\273\2771,2\n3,4\n5,6\n' >"$TMP/abom.csv"
av import csv --audio "$TMP/abom.csv" --name bom
expect_rc 0 "import a CSV with a byte order mark"
expect_out "^bom +3 frames" "its first row is a frame, not a header"
av delete bom

# --- faces ---
M="$TMP/mesh.txt"
printf '4\n1 1\n20 1\n20 20\n1 20\n2\n1 2 3\n1 3 4\n' >"$M"
R="$TMP/sq.rig"
printf 'avanim-rig 1\nvertices 4\nparam h2\n3 0 1\n4 0 1\n' >"$R"
printf '4\n1 1\n20 1\n20 20\n1 20\n2\n1 2 3\n1 3 5\n' >"$TMP/range.txt"
printf '4\n1 1\n10 10\n20 20\n1 20\n2\n1 2 3\n1 3 4\n' >"$TMP/flat.txt"
"$MKDATA" png 30 30 1 "$TMP/ok.png"
"$MKDATA" png 12 30 3 "$TMP/small.png"
printf 'this is not an image' >"$TMP/text.png"
head -c 60 "$TMP/ok.png" >"$TMP/cut.png"
av import face --image "$TMP/ok.png" --mesh "$M" --name sq --rig "$R"
expect_rc 0 "a good face with a rig file"
{ printf '\357\273\277'; cat "$M"; } >"$TMP/mesh-bom.txt"
av import face --image "$TMP/ok.png" --mesh "$TMP/mesh-bom.txt" --name sqbom --rig "$R"
expect_rc 0 "a mesh an editor saved with a byte order mark"
av delete sqbom
{ printf '\357\273\277'; cat "$R"; } >"$TMP/rig-bom.rig"
av import face --image "$TMP/ok.png" --mesh "$M" --name sqbom --rig "$TMP/rig-bom.rig"
expect_rc 0 "a rig file an editor saved with a byte order mark"
av delete sqbom
refused "$M" "line 1: not a rig file" "a mesh given as the rig file" face --image "$TMP/ok.png" --mesh "$M" --name y --rig "$M"
refused "$TMP/range.txt" "vertex 3 of triangle 2 5 is out of range \(1 to 4\)" "mesh with an out-of-range triangle" face --image "$TMP/ok.png" --mesh "$TMP/range.txt" --name y --rig "$R"
refused "$TMP/flat.txt" "triangle 1 \(vertices 1 2 3\) is degenerate" "mesh with a degenerate triangle" face --image "$TMP/ok.png" --mesh "$TMP/flat.txt" --name y --rig "$R"
refused "$TMP/text.png" "not a PNG or JPEG image" "image that is text" face --image "$TMP/text.png" --mesh "$M" --name y --rig "$R"
refused "$TMP/cut.png" "not a readable PNG" "truncated PNG" face --image "$TMP/cut.png" --mesh "$M" --name y --rig "$R"
refused "$TMP/small.png" "vertex 2 at \(20, 1\) lies outside the 12 x 30 image" "image smaller than the mesh needs" face --image "$TMP/small.png" --mesh "$M" --name y --rig "$R"
refused "$M" "4 vertices, but the ece417 rig needs 33" "mesh of 4 vertices without a rig" face --image "$TMP/ok.png" --mesh "$M" --name y
# A JPEG cut short: the drawn mouth of tests/mkdata as a JPEG.
need_course
head -c $(($(wc -c <"$FACE_JPG") / 2)) "$FACE_JPG" >"$TMP/cut.jpg"
refused "$TMP/cut.jpg" "not a readable JPEG" "truncated JPEG" face --image "$TMP/cut.jpg" --mesh "$FACE_MESH" --name y

# --- files that are not files, and awkward paths ---
mkfifo "$TMP/fifo"
refused "$TMP/fifo" "not a regular file \(a FIFO\)" "MAT that is a FIFO" mat "$TMP/fifo" --name x
refused "$TMP/fifo" "not a regular file \(a FIFO\)" "CSV that is a FIFO" csv --audio "$TMP/fifo" --name x
refused "$TMP/fifo" "not a regular file \(a FIFO\)" "image that is a FIFO" face --image "$TMP/fifo" --mesh "$M" --name y --rig "$R"
refused "$TMP/fifo" "not a regular file \(a FIFO\)" "mesh that is a FIFO" face --image "$TMP/ok.png" --mesh "$TMP/fifo" --name y --rig "$R"
refused "$TMP" "not a regular file \(a directory\)" "CSV that is a directory" csv --audio "$TMP" --name x
odd="$TMP/dir with spaces/données é"
mkdir -p "$odd"
cp "$TMP/ok.mat" "$odd/good file.mat"
av import mat "$odd/good file.mat" --name odd
expect_rc 0 "a MAT-file at a path with spaces and non-ASCII"
cp "$TMP/ragged.csv" "$odd/bad file.csv"
refused "$odd/bad file.csv" "line 2: 2 fields" "a bad CSV at a path with spaces and non-ASCII" csv --audio "$odd/bad file.csv" --name x
printf '\377\376garbage\000\001' >"$TMP/bin.csv"
refused "$TMP/bin.csv" "binary data, not a CSV text" "CSV of binary garbage" csv --audio "$TMP/bin.csv" --name x
printf '1,2\n3,4' >"$TMP/noeol.csv"
av import csv --audio "$TMP/noeol.csv" --name noeol
expect_rc 0 "a CSV without a final newline imports"
head -c 30 "$M" >"$TMP/cutmesh.txt"
refused "$TMP/cutmesh.txt" "file ends before" "truncated mesh" face --image "$TMP/ok.png" --mesh "$TMP/cutmesh.txt" --name y --rig "$R"
printf '1e9\n' >"$TMP/hugemesh.txt"
refused "$TMP/hugemesh.txt" "vertex count 1e\+09 is out of range" "mesh claiming 10^9 vertices" face --image "$TMP/ok.png" --mesh "$TMP/hugemesh.txt" --name y --rig "$R"

# --- usage ---
store_dump "$TMP/before"
av import csv --name x
expect_rc 2 "import csv without --audio"
av import mat "$TMP/ok.mat"
expect_rc 2 "import mat without --name"
av import mat "$TMP/ok.mat" --name "has space"
expect_rc 2 "a name with a space"
av import face --image "$TMP/ok.png" --name y
expect_rc 2 "import face without --mesh"
av import csv --audio "$TMP/a3.csv" --name x --fps abc
expect_rc 2 "--fps that is not a number"
store_dump "$TMP/after"
cmp -s "$TMP/before" "$TMP/after" && pass "usage errors leave the store alone" ||
	fail "a usage error changed the store"
finish
