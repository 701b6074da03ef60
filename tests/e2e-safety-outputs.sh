#!/bin/sh
# No output may be the open store or one of its files: every kind of
# output (CSV, weights, sheet, PNG frames, Y4M, MP4, cues and their JSON)
# written at the store's path, at a hard link and a symlink to it, and at
# its -wal, is refused with one line and exit 1, the store unchanged; a
# store named as an output in the output folder survives --replace.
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
finish
