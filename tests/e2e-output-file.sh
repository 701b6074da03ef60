#!/bin/sh
# -o NAME.mp4 or NAME.y4m (render, animate) is the video file itself, as
# ffmpeg takes -o: the format is the extension's, the file is renamed
# into place only once whole, an existing file is refused unless
# --replace, a symlink and the store always, a missing folder is not
# made; a --format of another kind is a usage error; a folder of that
# name is still a folder. A refusal or failure leaves nothing at the
# path, no temporary file beside it, and the store as it was.
. "$top_srcdir/tests/lib.sh"
need_course
command -v sqlite3 >/dev/null || skip "the sqlite3 CLI is not installed"
PY="${PYTHON3_SYSTEM:-python3}"

av init
av import face --image "$FACE_IMG" --mesh "$FACE_MESH" --name mouth
expect_rc 0 "a face"
awk 'BEGIN { print "w,h1,h2"; for (t = 0; t < 10; t++) printf "%.4f,%.4f,%.4f\n", 0.5 * sin(t / 3), 0.3 * sin(t / 5), 0.1 }' >"$TMP/t10.csv"
mkdir "$TMP/o"
R="render --track $TMP/t10.csv --face mouth"

# y4m_frames FILE: "WxH FRAMES" when FILE is a whole 4:2:0 Y4M, else why not.
y4m_frames() {
	"$PY" - "$1" <<'EOF'
import sys
b = open(sys.argv[1], 'rb').read()
head, _, rest = b.partition(b'\n')
f = head.split()
if not f or f[0] != b'YUV4MPEG2':
    sys.exit(print('no YUV4MPEG2 header: %r' % head[:40]))
w = int([x for x in f if x.startswith(b'W')][0][1:])
h = int([x for x in f if x.startswith(b'H')][0][1:])
size = w * h + 2 * ((w + 1) // 2) * ((h + 1) // 2)
n = 0
while rest:
    if not rest.startswith(b'FRAME'):
        sys.exit(print('frame %d has no FRAME header' % n))
    _, _, rest = rest.partition(b'\n')
    if len(rest) < size:
        sys.exit(print('frame %d is cut short' % n))
    rest = rest[size:]
    n += 1
print('%dx%d %d' % (w, h, n))
EOF
}
# no_temps: nothing of avanim's left in $TMP/o.
no_temps() {
	if ls -A "$TMP/o" | grep -q '^\.avanim-'; then
		fail "$1: left $(ls -A "$TMP/o" | grep '^\.avanim-' | tr '\n' ' ')"
	else
		pass "$1: no temporary file beside it"
	fi
}
last_path() { sqlite3 "$DB" "SELECT path FROM export ORDER BY id DESC LIMIT 1"; }

# --- -o x.y4m: the file itself, its format the extension's ----------------
av $R -o "$TMP/o/x.y4m"
expect_rc 0 "render -o x.y4m"
[ -f "$TMP/o/x.y4m" ] && pass "x.y4m is a file" || fail "x.y4m is $(ls -ld "$TMP/o/x.y4m" 2>&1)"
got=$(y4m_frames "$TMP/o/x.y4m")
case $got in
*x*" 10") pass "x.y4m is a whole Y4M of the 10 frames ($got)" ;;
*) fail "x.y4m: $got" ;;
esac
[ "$(last_path)" = "$TMP/o/x.y4m" ] && pass "the export names the file" ||
	fail "the export's path is $(last_path)"
av list exports
expect_out "y4m .*$TMP/o/x.y4m\$" "list exports shows the file"
av show "$(awk -v p="$TMP/o/x.y4m" '$NF == p { print $1 }' "$TMP/out" | tail -1)"
expect_out "^frames +10, " "and its 10 frames"
no_temps "render -o x.y4m"
av $R -o "$TMP/o/X.Y4M" --format y4m
expect_rc 0 "render -o X.Y4M --format y4m (any case, the same kind)"
[ -f "$TMP/o/X.Y4M" ] && pass "X.Y4M is a file" || fail "X.Y4M is $(ls -ld "$TMP/o/X.Y4M" 2>&1)"

# --- an existing file: refused and kept; --replace writes over it ---------
echo "an older video" >"$TMP/o/old.y4m"
cp "$TMP/o/old.y4m" "$TMP/old.orig"
expect_refused "old\.y4m: exists; --replace writes over it" "render -o over an existing file" \
	$R -o "$TMP/o/old.y4m"
cmp -s "$TMP/o/old.y4m" "$TMP/old.orig" && pass "the existing file is as it was" ||
	fail "the existing file was changed"
no_temps "refused over a file"
echo "not the output's" >"$TMP/o/frame_0000.png"
echo "not the output's" >"$TMP/o/video.y4m"
av $R -o "$TMP/o/old.y4m" --replace
expect_rc 0 "render -o over it with --replace"
[ -s "$TMP/o/frame_0000.png" ] && [ -s "$TMP/o/video.y4m" ] &&
	pass "--replace of a file leaves the folder's other files" ||
	fail "--replace of a file removed other files beside it"
case $(y4m_frames "$TMP/o/old.y4m") in
*" 10") pass "--replace wrote the video over it" ;;
*) fail "--replace: $(y4m_frames "$TMP/o/old.y4m")" ;;
esac
av $R -o "$TMP/o/old.y4m" --replace
expect_rc 0 "a second --replace"
[ "$(sqlite3 "$DB" "SELECT group_concat(status, ' ') FROM (SELECT status FROM export WHERE path = '$TMP/o/old.y4m' ORDER BY id)")" = "replaced done" ] &&
	pass "the earlier export of the file is marked replaced" ||
	fail "the file's exports: $(sqlite3 "$DB" "SELECT id, status FROM export WHERE path = '$TMP/o/old.y4m'")"
# The path names the export now written there, not the one it replaced:
# show shows it, delete deletes it and leaves the other.
av show "$TMP/o/old.y4m"
expect_out "^status +done" "show PATH shows the export now at the path"
cp "$DB" "$TMP/paths.db"
"$AVANIM" -d "$TMP/paths.db" delete "$TMP/o/old.y4m" >/dev/null 2>&1 ||
	fail "delete PATH"
[ "$(sqlite3 "$TMP/paths.db" "SELECT group_concat(status, ' ') FROM export WHERE path = '$TMP/o/old.y4m'")" = "replaced" ] &&
	pass "delete PATH deletes the export now at the path" ||
	fail "after delete PATH: $(sqlite3 "$TMP/paths.db" "SELECT id, status FROM export WHERE path = '$TMP/o/old.y4m'")"
[ "$(sqlite3 "$DB" "SELECT status FROM export WHERE path = '$TMP/o/x.y4m'")" = done ] &&
	pass "the export of another file in that folder is left done" ||
	fail "the other file's export became $(sqlite3 "$DB" "SELECT status FROM export WHERE path = '$TMP/o/x.y4m'")"
# A render into the folder with --replace replaces the folder's own
# outputs, not the videos written as files of their own in it: those
# files stay, and so their exports stay done.
av $R -o "$TMP/o" --format png --replace
expect_rc 0 "render into the files' folder with --replace"
[ -s "$TMP/o/x.y4m" ] && [ -s "$TMP/o/old.y4m" ] &&
	pass "a render into the folder leaves the video files in it" ||
	fail "a render into the folder removed a video file in it"
[ "$(sqlite3 "$DB" "SELECT group_concat(status, ' ') FROM (SELECT status FROM export WHERE path IN ('$TMP/o/x.y4m', '$TMP/o/old.y4m') AND status = 'done')")" = "done done" ] &&
	pass "their exports stay done" ||
	fail "the video files' exports: $(sqlite3 "$DB" "SELECT id, path, status FROM export WHERE path LIKE '$TMP/o/%'")"

# --- a symlink: refused, even with --replace; its target untouched --------
echo "precious, not avanim's" >"$TMP/precious.txt"
cp "$TMP/precious.txt" "$TMP/precious.orig"
ln -s ../precious.txt "$TMP/o/link.y4m"
expect_refused "link\.y4m: is a symlink" "render -o a symlink --replace" \
	$R -o "$TMP/o/link.y4m" --replace
cmp -s "$TMP/precious.txt" "$TMP/precious.orig" && [ -L "$TMP/o/link.y4m" ] &&
	pass "the symlink and its target are as they were" || fail "the symlink or its target changed"
no_temps "refused symlink"

# --- a missing folder is named, not made ---------------------------------
expect_refused "nothere/x\.y4m: its folder is not there" "render -o into a missing folder" \
	$R -o "$TMP/o/nothere/x.y4m"
[ ! -e "$TMP/o/nothere" ] && pass "the missing folder was not made" || fail "the missing folder was made"

# --- another --format, or --sheet, with a file: usage errors --------------
store_dump "$TMP/before"
av $R -o "$TMP/o/p.mp4" --format png
expect_rc 2 "render -o p.mp4 --format png"
head -1 "$TMP/err" | grep -q "p\.mp4 .*MP4.*--format png" && pass "the usage error names both" ||
	fail "render -o p.mp4 --format png: $(head -1 "$TMP/err")"
av animate "$TMP/none.wav" -o "$TMP/o/p.y4m" --format mp4
expect_rc 2 "animate -o p.y4m --format mp4"
head -1 "$TMP/err" | grep -q "p\.y4m .*Y4M.*--format mp4" && pass "animate's usage error names both" ||
	fail "animate -o p.y4m --format mp4: $(head -1 "$TMP/err")"
av $R -o "$TMP/o/p.y4m" --sheet
expect_rc 2 "render -o p.y4m --sheet"
head -1 "$TMP/err" | grep -q -- "--sheet .*folder" && pass "--sheet needs a folder, it says" ||
	fail "render --sheet: $(head -1 "$TMP/err")"
# a video name of a kind avanim does not write is not made a folder of
# that name (frames.png still is)
for x in talk.mov take.MKV clip.webm anim.gif; do
	av $R -o "$TMP/o/$x"
	expect_rc 2 "render -o $x"
	head -1 "$TMP/err" | grep -q -- "-o .*$x: avanim writes a video as \.mp4 or \.y4m" &&
		pass "render -o $x: the usage error says what it writes" ||
		fail "render -o $x: $(head -1 "$TMP/err")"
	[ ! -e "$TMP/o/$x" ] && pass "render -o $x made no folder" ||
		fail "render -o $x made $(ls -d "$TMP/o/$x")"
done
av animate "$TMP/none.wav" -o "$TMP/o/talk.mov"
expect_rc 2 "animate -o talk.mov"
[ ! -e "$TMP/o/talk.mov" ] && pass "animate -o talk.mov made no folder" ||
	fail "animate -o talk.mov made a folder"
store_dump "$TMP/after"
cmp -s "$TMP/before" "$TMP/after" && pass "usage errors: store unchanged" || fail "usage errors: the store changed"
[ ! -e "$TMP/o/p.mp4" ] && [ ! -e "$TMP/o/p.y4m" ] && pass "usage errors wrote nothing" ||
	fail "usage errors left $(ls -d "$TMP"/o/p.* | tr '\n' ' ')"

# --- a folder named x.mp4 or x.mkv is still a folder -----------------------
mkdir "$TMP/o/d.mkv"
av $R -o "$TMP/o/d.mkv"
expect_rc 0 "render -o into a folder named d.mkv"
av $R -o "$TMP/o/frames.png"
expect_rc 0 "render -o frames.png makes a folder of that name"
[ -f "$TMP/o/frames.png/frame_0000.png" ] && pass "its frames are in frames.png/" ||
	fail "render -o frames.png: $(ls -A "$TMP/o/frames.png" 2>&1 | head -3)"
mkdir "$TMP/o/d.mp4"
av $R -o "$TMP/o/d.mp4"
expect_rc 0 "render -o into a folder named d.mp4"
[ -f "$TMP/o/d.mp4/frame_0009.png" ] && pass "its frames are in the folder (png, the default)" ||
	fail "the folder d.mp4 holds $(ls -A "$TMP/o/d.mp4" | tr '\n' ' ')"
av $R -o "$TMP/o/d.mp4" --format y4m --replace
expect_rc 0 "render -o d.mp4 --format y4m into the folder"
[ -f "$TMP/o/d.mp4/video.y4m" ] && pass "d.mp4/video.y4m" || fail "the folder d.mp4 holds $(ls -A "$TMP/o/d.mp4" | tr '\n' ' ')"

# --- the store itself is no output ----------------------------------------
cp "$DB" "$TMP/o/store.y4m"
DB="$TMP/o/store.y4m"
store_dump "$TMP/before"
cksum <"$DB" >"$TMP/store.sum"
av $R -o "$TMP/o/store.y4m" --replace
expect_rc 1 "render -o the store --replace"
expect_err_line "store\.y4m: is the store" "it says it is the store"
store_dump "$TMP/after"
cmp -s "$TMP/before" "$TMP/after" && cksum <"$DB" | cmp -s - "$TMP/store.sum" &&
	pass "the store is as it was" || fail "the store changed"
[ "$(sqlite3 "$DB" 'PRAGMA integrity_check')" = ok ] && pass "and is whole" || fail "the store is damaged"
no_temps "refused store"
DB="$TMP/store.db"

# --- MP4: ffmpeg's file checked before it is renamed into place -----------
if command -v ffmpeg >/dev/null 2>&1 && command -v ffprobe >/dev/null 2>&1; then
	test_wav "$TMP/w.wav" 16000 16000	# 1 s
	awk 'BEGIN { print "w,h1,h2"; for (t = 0; t < 30; t++) printf "%.4f,%.4f,%.4f\n", 0.5 * sin(t / 3), 0.3 * sin(t / 5), 0.1 }' >"$TMP/t30.csv"
	av render --track "$TMP/t30.csv" --face mouth -o "$TMP/o/v.mp4" --audio "$TMP/w.wav"
	expect_rc 0 "render -o v.mp4 --audio (no --format)"
	ffprobe -v error -show_entries stream=codec_type,duration -of csv=p=0 "$TMP/o/v.mp4" >"$TMP/probe" 2>&1
	awk -F, '$1 == "video" && $2 > 0.95 && $2 < 1.05 { v = 1 } $1 == "audio" && $2 > 0.95 && $2 < 1.05 { a = 1 }
		END { exit !(v && a) }' "$TMP/probe" &&
		pass "v.mp4: ffprobe reads a video and an audio stream of the sound's 1 s" ||
		fail "v.mp4: ffprobe says $(tr '\n' ' ' <"$TMP/probe")"
	[ "$(last_path)" = "$TMP/o/v.mp4" ] && pass "the MP4's export names the file" ||
		fail "the MP4's export's path is $(last_path)"
	no_temps "render -o v.mp4"
	# an ffmpeg that exits 0 with its output cut short: nothing in place
	real=$(command -v ffmpeg)
	mkdir "$TMP/bin"
	cat >"$TMP/bin/ffmpeg" <<EOF
#!/bin/sh
"$real" "\$@" || exit \$?
for out; do :; done
[ -f "\$out" ] && truncate -s 3000 "\$out"
exit 0
EOF
	chmod +x "$TMP/bin/ffmpeg"
	cp "$TMP/o/v.mp4" "$TMP/v.orig"
	for to in cut.mp4 v.mp4; do
		store_dump "$TMP/before"
		PATH="$TMP/bin:$PATH" "$AVANIM" -d "$DB" render --track "$TMP/t30.csv" --face mouth \
			-o "$TMP/o/$to" --audio "$TMP/w.wav" --replace >"$TMP/out" 2>"$TMP/err"
		rc=$?
		expect_rc 1 "-o $to: an MP4 that ffmpeg cut short, exiting 0"
		expect_err_line "$to.*not a whole MP4" "-o $to cut short: one line"
		store_dump "$TMP/after"
		cmp -s "$TMP/before" "$TMP/after" && pass "-o $to cut short: store unchanged" ||
			fail "-o $to cut short: the store changed"
		no_temps "-o $to cut short"
	done
	[ ! -e "$TMP/o/cut.mp4" ] && pass "nothing is left at cut.mp4" || fail "cut.mp4 was left"
	cmp -s "$TMP/o/v.mp4" "$TMP/v.orig" && pass "the whole v.mp4 is as it was" ||
		fail "the cut-short render changed v.mp4"
	# animate talk.wav -o talk.mp4, when it can hear speech here
	if [ -d /usr/share/pocketsphinx/model/en-us ] && command -v espeak-ng >/dev/null 2>&1 &&
	    espeak-ng -w "$TMP/talk.wav" "my baby fine violins" 2>/dev/null; then
		secs=$("$PY" -c 'import sys, wave; w = wave.open(sys.argv[1]); print(w.getnframes() / w.getframerate())' "$TMP/talk.wav")
		(cd "$TMP/o" && exec "$AVANIM" -d "$DB" animate ../talk.wav -o talk.mp4) >"$TMP/out" 2>"$TMP/err"
		rc=$?
		expect_rc 0 "animate talk.wav -o talk.mp4"
		[ -f "$TMP/o/talk.mp4" ] && pass "talk.mp4 is a file" || fail "talk.mp4 is $(ls -ld "$TMP/o/talk.mp4" 2>&1)"
		ffprobe -v error -show_entries stream=codec_type,duration -of csv=p=0 "$TMP/o/talk.mp4" >"$TMP/probe" 2>&1
		awk -F, -v s="$secs" '$1 == "video" && $2 > s - 0.05 && $2 < s + 0.05 { v = 1 }
			$1 == "audio" && $2 > s - 0.05 && $2 < s + 0.05 { a = 1 } END { exit !(v && a) }' "$TMP/probe" &&
			pass "talk.mp4: a video and an audio stream of the sound's $secs s" ||
			fail "talk.mp4 ($secs s of sound): ffprobe says $(tr '\n' ' ' <"$TMP/probe")"
		[ "$(last_path)" = "$TMP/o/talk.mp4" ] && pass "animate's export names the file" ||
			fail "animate's export's path is $(last_path)"
		expect_refused "talk\.mp4: exists; --replace writes over it" "animate over an existing file" \
			animate "$TMP/talk.wav" -o "$TMP/o/talk.mp4"
		no_temps "animate"
	else
		echo "note: pocketsphinx-en-us or espeak-ng is missing; animate -o talk.mp4 not tried"
	fi
else
	echo "note: ffmpeg or ffprobe is missing; the MP4 file not checked"
fi
finish
