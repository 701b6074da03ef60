#!/bin/sh
# The workbench's Export screen writes the video file itself when the
# output typed is one, as render -o talk.y4m does: a name ending in .y4m
# (or .mp4) that is not a folder is the file, its format the extension's,
# made by render (no folder of that name); PNG frames, a contact sheet
# and mouth cues are refused for it in render's line; a folder of such a
# name stays a folder; take.dat is one file of switch data.
. "$top_srcdir/tests/lib.sh"
need_course
PY=${PYTHON3_SYSTEM:-python3}
course_store

# y4m_frames FILE: "WIDTHxHEIGHT FRAMES" of a Y4M file, or why it is none.
y4m_frames() {
	"$PY" - "$1" <<'EOF'
import sys
b = open(sys.argv[1], 'rb').read()
head, _, rest = b.partition(b'\n')
if not head.startswith(b'YUV4MPEG2 '):
    sys.exit('no YUV4MPEG2 header')
f = dict((w[:1], w[1:]) for w in head.split()[1:])
w, h = int(f[b'W']), int(f[b'H'])
size = w * h + 2 * ((w + 1) // 2) * ((h + 1) // 2)
n = 0
while rest:
    if not rest.startswith(b'FRAME'):
        sys.exit('frame %d has no FRAME mark' % n)
    _, _, rest = rest.partition(b'\n')
    if len(rest) < size:
        sys.exit('frame %d is cut short' % n)
    rest = rest[size:]
    n += 1
print('%dx%d %d' % (w, h, n))
EOF
}
# export_at PATH: "FORMAT FRAMES STATUS" of the store's export at PATH.
export_at() {
	"$AVANIM" -d "$DB" list exports --json | "$PY" -c '
import json, sys
for e in json.load(sys.stdin):
    if e["path"] == sys.argv[1]:
        print(e["format"], e["frames"], e["status"])' "$1"
}

. "$top_srcdir/tests/tui-lib.sh"
tui_start "\"$AVANIM\" -d \"$DB\" tui"
wait_for 'mp5/validate +480 ' "Data lists mp5/validate"
# mp5/validate's own track, previewed, then exported.
keys j j p
wait_for 'own track on mp5/validate' "p previews mp5/validate's own track"
keys x
wait_for 'track +the own track of mp5/validate \(480 frames\)' \
	"x opens Export with the set's own track"
wait_for 'output +export-mp5-validate +\(a folder\)' "the output is a folder by default"

# talk.y4m: the video file, its format the extension's.
keys o
wait_for "output \\(a folder, or a video's or cues' file\\): export-mp5-validate" \
	"o asks for the output"
n=0
while [ $n -lt 19 ]; do keys BSpace; n=$((n + 1)); done
keys talk.y4m Enter
wait_for 'output +talk\.y4m +\(the Y4M video file\)' "talk.y4m is the video file"
# the chosen format is drawn black on cyan
$T capture-pane -p -e | grep 'format' >"$TMP/format"
grep -q '46m y4m ' "$TMP/format" && ! grep -q '46m png ' "$TMP/format" &&
	pass "the format follows the extension: y4m" ||
	fail "the format: $(screen | grep format)"

# What one video file cannot hold, refused in render's line.
keys c
keys Enter
wait_for 'talk\.y4m: one video file holds no contact sheet; give -o a folder' \
	"a contact sheet into a video file is refused"
keys c h
keys Enter
wait_for 'talk\.y4m: one video file holds no PNG frames; give -o a folder' \
	"PNG frames into a video file are refused"
keys l l
keys Enter
wait_for '-o talk\.y4m is a Y4M file, --format mp4 another kind' \
	"an MP4 into a .y4m file is refused"
keys l l l
keys Enter
wait_for 'talk\.y4m: one video file holds no mouth cues; give -o a folder' \
	"mouth cues into a video file are refused"
[ ! -e "$TMP/talk.y4m" ] && pass "nothing is made for a refused render" ||
	fail "talk.y4m is there after refusals"
keys h h h h
keys Enter
wait_for 'done: 480 frames in .*/talk\.y4m$' \
	"the render finishes and says the file's frames"
if [ -f "$TMP/talk.y4m" ] && [ ! -d "$TMP/talk.y4m" ]; then
	pass "talk.y4m is a file, no folder of that name"
else
	fail "talk.y4m: $(ls -la "$TMP/talk.y4m" 2>&1 | head -3)"
fi
got=$(y4m_frames "$TMP/talk.y4m" 2>&1)
[ "$got" = "130x80 480" ] || [ "$got" = "130x79 480" ] &&
	pass "talk.y4m is a Y4M video of the track's 480 frames ($got)" ||
	fail "talk.y4m: $got"
[ "$(export_at "$TMP/talk.y4m")" = "y4m 480 done" ] &&
	pass "the store lists the export at talk.y4m" ||
	fail "the exports: $("$AVANIM" -d "$DB" list exports 2>&1 | tail -3)"
wait_for '^ export-1 +done +y4m +480 ' "Export lists it"

# A folder of such a name stays a folder. (Ctrl-U erases the output
# typed before, all of it.)
mkdir "$TMP/old.y4m"
keys o C-u
keys old.y4m Enter
wait_for 'output +old\.y4m +\(a folder\)' "an existing folder old.y4m is a folder"
keys Enter
wait_for 'done: 480 frames in .*/old\.y4m/video\.y4m$' \
	"the render goes into the folder"
[ "$(y4m_frames "$TMP/old.y4m/video.y4m" 2>&1 | cut -d' ' -f2)" = 480 ] &&
	pass "old.y4m/video.y4m holds the 480 frames" ||
	fail "old.y4m: $(ls -a "$TMP/old.y4m")"
# take.dat: one file of switch data, its format the extension's, as
# render -o take.dat makes it (no folder of that name).
keys o
n=0
while [ $n -lt 10 ]; do keys BSpace; n=$((n + 1)); done
keys take.dat Enter
wait_for 'output +take\.dat +\(a file of cues\)' "take.dat is a file of cues"
$T capture-pane -p -e | grep 'format' >"$TMP/format"
grep -q '46m moho ' "$TMP/format" &&
	pass "the format follows the extension: moho" ||
	fail "the format: $(screen | grep format)"
keys Enter
wait_for 'done: [0-9]+ frames in .*/take\.dat$' "the cues are rendered"
[ -f "$TMP/take.dat" ] && head -1 "$TMP/take.dat" | grep -q '^MohoSwitch1' &&
	pass "take.dat is a file of switch data, no folder of that name" ||
	fail "take.dat: $(ls -la "$TMP/take.dat" 2>&1 | head -3)"
keys q
wait_exit "the workbench quits"
finish
