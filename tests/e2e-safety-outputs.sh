#!/bin/sh
# No output may be the open store or one of its files: every kind of
# output (CSV, weights, sheet, PNG frames, Y4M, MP4, cues and their JSON)
# written at the store's path, at a hard link and a symlink to it, and at
# its -wal, is refused with one line and exit 1, the store unchanged; a
# store named as an output in the output folder survives --replace.
# Every write to standard output is checked; a WAV cut short of what its
# header says is refused; file names in messages and in show are escaped.
. "$top_srcdir/tests/lib.sh"
need_course
command -v sqlite3 >/dev/null || skip "the sqlite3 CLI is not installed"

av init
av import face --image "$FACE_IMG" --mesh "$FACE_MESH" --name mouth
expect_rc 0 "a face"
awk 'BEGIN { print "w,h1,h2"; for (t = 0; t < 6; t++) printf "%.4f,%.4f,%.4f\n", 0.5 * sin(t / 3), 0.3 * sin(t / 5), 0.1 }' >"$TMP/t.csv"
awk 'BEGIN { for (t = 0; t < 60; t++) printf "%.6f,%.6f,%.6f\n", sin(t / 5), cos(t / 7), (t % 9) / 9 }' >"$TMP/a.csv"
awk 'BEGIN { for (t = 0; t < 60; t++) printf "%.6f,%.6f,%.6f\n", 2 * sin(t / 5), -cos(t / 7), t % 3 }' >"$TMP/v.csv"
av import csv --audio "$TMP/a.csv" --visual "$TMP/v.csv" --name s
av train --train s --valid s --hidden 3 --epochs 2 --name r
expect_rc 0 "a small run"
have_ffmpeg=0
command -v ffmpeg >/dev/null 2>&1 && have_ffmpeg=1

# refused_at STORE WHAT ARGS...: avanim -d STORE ARGS fails with exit 1 and
# one line saying the output is the store, and STORE's content is as it was.
refused_at() {
	_st=$1 _what=$2
	shift 2
	sqlite3 "$_st" .dump >"$TMP/g.before" 2>&1
	"$AVANIM" -d "$_st" "$@" >"$TMP/out" 2>"$TMP/err"
	rc=$?
	expect_rc 1 "$_what"
	expect_err_line "^avanim: [a-z]+: .*is the store" "$_what: one line"
	sqlite3 "$_st" .dump >"$TMP/g.after" 2>&1
	cmp -s "$TMP/g.before" "$TMP/g.after" && grep -q "CREATE TABLE" "$TMP/g.after" &&
		pass "$_what: the store is unchanged" || fail "$_what: the store changed"
}

# --- files named on the command line ------------------------------------
ln "$DB" "$TMP/hard.db"
ln -s "$DB" "$TMP/sym.db"
mkdir "$TMP/other"
ln -s ../sym.db "$TMP/other/sym2.db"
for target in "$DB" "$TMP/hard.db" "$TMP/sym.db" "$TMP/other/sym2.db" "$DB-wal" "$TMP/../$(basename "$TMP")/store.db"; do
	case $target in
	"$DB") how="the store's path" ;;
	*hard.db) how="a hard link" ;;
	*sym2.db) how="a symlink to a symlink" ;;
	*sym.db) how="a symlink" ;;
	*-wal) how="its -wal" ;;
	*) how="another path to it" ;;
	esac
	refused_at "$DB" "predict -o $how" predict r --on s -o "$target"
	refused_at "$DB" "weights export -o $how" weights export r -o "$target"
	refused_at "$DB" "show --sheet $how" show mouth --sheet "$target"
done
[ ! -e "$DB-wal" ] || [ ! -s "$DB-wal" ] || sqlite3 "$DB" 'PRAGMA integrity_check' | grep -q '^ok$' &&
	pass "no -wal of avanim's own writing is left" || fail "the -wal holds something else"

# --- files avanim names inside an output folder ---------------------------
# The store, a hard link to it, a symlink to it or to its -wal, under the
# name an output takes in the folder, with --replace and without.
folder_case() {	# NAME HOW FORMAT-ARGS...
	_name=$1 _how=$2
	shift 2
	rm -rf "$TMP/f"
	mkdir "$TMP/f"
	case $_how in
	store)
		cp "$DB" "$TMP/f/$_name"
		refused_at "$TMP/f/$_name" "$_name, the store itself, --replace" \
			render --track "$TMP/t.csv" --face mouth -o "$TMP/f" --replace "$@"
		refused_at "$TMP/f/$_name" "$_name, the store itself" \
			render --track "$TMP/t.csv" --face mouth -o "$TMP/f" "$@"
		return ;;
	hard) ln "$DB" "$TMP/f/$_name" ;;
	sym) ln -s "$DB" "$TMP/f/$_name" ;;
	wal) ln -s "$DB-wal" "$TMP/f/$_name" ;;
	esac
	refused_at "$DB" "$_name as $_how, --replace" \
		render --track "$TMP/t.csv" --face mouth -o "$TMP/f" --replace "$@"
	{ [ -e "$TMP/f/$_name" ] || [ -L "$TMP/f/$_name" ]; } &&
		pass "$_name as $_how: still there" || fail "$_name as $_how: removed"
}
for how in store hard sym wal; do
	folder_case frame_0000.png $how
	folder_case frame_0005.png $how
	folder_case sheet.png $how --sheet
	folder_case video.y4m $how --format y4m
	[ $have_ffmpeg = 1 ] && folder_case video.mp4 $how --format mp4
	folder_case cues.tsv $how --format cues
	folder_case cues.json $how --format cues
	folder_case track.json $how --format cues
done
[ $have_ffmpeg = 1 ] || echo "ffmpeg is not installed: MP4 not tried"

# The same store, copied under an output's name and used from the folder
# (-d video.y4m -o .): the video never takes the store's place.
mkdir "$TMP/here"
cp "$DB" "$TMP/here/video.y4m"
(cd "$TMP/here" && exec "$AVANIM" -d video.y4m render --track "$TMP/t.csv" --face mouth -o . --format y4m --replace) >"$TMP/out" 2>"$TMP/err"
rc=$?
expect_rc 1 "-d video.y4m render -o . --format y4m --replace"
expect_err_line "video.y4m: is the store" "-o .: one line"
[ "$(sqlite3 "$TMP/here/video.y4m" 'PRAGMA integrity_check')" = ok ] &&
	pass "-o .: the store is still a store" || fail "-o .: the store was replaced"
ls -A "$TMP/here" | grep -q 'avanim-tmp\|avanim-lock' && fail "-o .: left $(ls -A "$TMP/here" | tr '\n' ' ')" ||
	pass "-o .: nothing left beside the store"
# --- standard output: a write that fails is an error; a reader gone, quiet
for args in "list" "list exports --json" "show r --json" "show s" "show mouth --json" "predict r --on s"; do
	# shellcheck disable=SC2086
	"$AVANIM" -d "$DB" $args >/dev/full 2>"$TMP/err"
	rc=$?
	expect_rc 1 "$args > /dev/full"
	expect_err_line "standard output" "$args > /dev/full: one line"
done
awk 'BEGIN { for (t = 0; t < 30000; t++) printf "%.6f,%.6f,%.6f\n", sin(t / 5), cos(t / 7), (t % 9) / 9 }' >"$TMP/a.big"
awk 'BEGIN { for (t = 0; t < 30000; t++) printf "%.6f,%.6f,%.6f\n", sin(t / 3), cos(t / 4), (t % 5) / 5 }' >"$TMP/v.big"
av import csv --audio "$TMP/a.big" --visual "$TMP/v.big" --name big
expect_rc 0 "a set of 30000 frames"
# a shell that ignores SIGPIPE passes that on: avanim ends quietly still
(trap '' PIPE; "$AVANIM" -d "$DB" predict r --on big 2>"$TMP/err" | head -c 10 >/dev/null)
[ ! -s "$TMP/err" ] && pass "predict | head, SIGPIPE ignored: nothing on stderr" ||
	fail "predict | head: $(head -c 300 "$TMP/err")"
"$AVANIM" -d "$DB" predict r --on big 2>"$TMP/err" | head -c 10 >/dev/null
[ ! -s "$TMP/err" ] && pass "predict | head: nothing on stderr" || fail "predict | head: $(head -c 300 "$TMP/err")"

# --- a WAV cut short of its header, or with a stream's sizes -------------
test_wav "$TMP/w.wav" 16000 16000
av import wav "$TMP/w.wav" --name whole
expect_rc 0 "a whole WAV"
size=$(wc -c <"$TMP/w.wav")
head -c $((size - 1000)) "$TMP/w.wav" >"$TMP/short.wav"
expect_refused "short.wav: cut short: its header says 32000 bytes of sound, and the file holds 31000" \
	"a WAV cut 1000 bytes short" import wav "$TMP/short.wav" --name short
# the data chunk's size (bytes 40-43 of this 44-byte header) set to a stream's
for hex in '\360\377\377\177' '\377\377\377\377'; do
	cp "$TMP/w.wav" "$TMP/big.wav"
	printf "$hex" | dd of="$TMP/big.wav" bs=1 seek=40 conv=notrunc 2>/dev/null
	expect_refused "big.wav: cut short: its header says (2147483632|4294967295) bytes" \
		"a WAV whose header claims $(printf "$hex" | od -An -tx4 | tr -d ' ') bytes" import wav "$TMP/big.wav" --name big2
done

# --- names with control characters: escaped in show and in messages -----
bad=$(printf 'bad\033[2Jname')
cp "$TMP/t.csv" "$TMP/$bad.csv"
av render --track "$TMP/$bad.csv" --face mouth -o "$TMP/esc" --format y4m
expect_rc 0 "a render of a track whose file name holds an escape"
id=$(sqlite3 "$DB" "SELECT max(id) FROM export")
av show "export-$id"
grep -q "$(printf '\033')" "$TMP/out" && fail "show prints the escape raw" || pass "show prints no raw escape"
expect_out 'bad\\x1B\[2Jname\.csv' "show escapes the track's file name"
printf 'w,h1,h2\n1,2,\033[31mred\n' >"$TMP/$bad-2.csv"
expect_refused 'bad\\x1B\[2Jname-2\.csv: .*\\x1B\[31mred' "a bad CSV with escapes in its name and bytes" \
	render --track "$TMP/$bad-2.csv" --face mouth -o "$TMP/esc2"
grep -q "$(printf '\033')" "$TMP/err" && fail "the message holds a raw escape" || pass "the message holds no raw escape"
{ echo 33; sed -n 2p "$FACE_MESH"; printf '1.0\t\033[31mred\n'; } >"$TMP/$bad.mesh"
expect_refused 'bad\\x1B\[2Jname\.mesh' "a bad mesh with escapes in its name and bytes" \
	import face --image "$FACE_IMG" --mesh "$TMP/$bad.mesh" --name m2
grep -q "$(printf '\033')" "$TMP/err" && fail "the mesh message holds a raw escape" || pass "the mesh message holds no raw escape"
av weights export r -o "$TMP/w.txt"
{ head -1 "$TMP/w.txt"; printf '\033[31mred\n'; } >"$TMP/$bad.txt"
expect_refused 'bad\\x1B\[2Jname\.txt' "bad weights with escapes in their name and bytes" \
	weights import "$TMP/$bad.txt" --name w2
grep -q "$(printf '\033')" "$TMP/err" && fail "the weights message holds a raw escape" || pass "the weights message holds no raw escape"
finish
