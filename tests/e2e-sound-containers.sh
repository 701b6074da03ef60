#!/bin/sh
# Sound in the forms people record it: M4A/AAC (a phone's voice memo),
# WebM/Opus (a browser's MediaRecorder) and the soundtrack of a video,
# which libsndfile does not read, go through ffmpeg and on as a WAV does:
# import wav gives the WAV's features, the set keeps a sound libsndfile
# plays and its videos carry it, animate and live --input read them too.
# A video without sound, a file cut short, ffmpeg missing or lying: one
# line naming the file, exit 1, the store as it was; a SIGINT while
# ffmpeg decodes leaves no process and no file behind. The inputs are
# made here with ffmpeg, from a LibriVox sentence of pocketsphinx-testdata
# when it is installed, else from a WAV this test writes.
. "$top_srcdir/tests/lib.sh"

command -v ffmpeg >/dev/null 2>&1 ||
	skip "ffmpeg is not installed: it makes this test's M4A, WebM and videos"
need_tools ffprobe sqlite3
PY="${PYTHON3_SYSTEM:-python3}"

# --- the inputs ------------------------------------------------------------
SENT=/usr/share/pocketsphinx/test/data/librivox/sense_and_sensibility_01_austen_64kb-0880.wav
if [ -f "$SENT" ]; then
	cp "$SENT" "$TMP/src.wav"
	echo "input: a LibriVox sentence (pocketsphinx-testdata)"
else
	# a buzz in every other half second over noise AAC still keeps
	"$PY" - "$TMP/src.wav" <<'EOF'
import random, struct, sys, wave
rate, n = 16000, 48000
random.seed(1)
w = wave.open(sys.argv[1], 'wb')
w.setnchannels(1); w.setsampwidth(2); w.setframerate(rate)
buzz, out = 0.0, bytearray()
for i in range(n):
    burst = (i // (rate // 2)) % 2 == 1
    buzz = (0.3 if burst and i % (rate // 100) == 0 else 0) + 0.9 * buzz
    v = buzz + 0.02 * (random.random() * 2 - 1)
    out += struct.pack('<h', max(-32768, min(32767, int(round(v * 32767)))))
w.writeframes(bytes(out)); w.close()
EOF
	echo "input: a buzz made here (pocketsphinx-testdata is not installed)"
fi
ff() { ffmpeg -nostdin -hide_banner -loglevel error -y "$@"; }
# a phone's memo: 48 kHz, two channels, AAC, the movie box at the end
ff -i "$TMP/src.wav" -ar 48000 -ac 2 -c:a aac -b:a 96k "$TMP/memo.m4a" ||
	skip "ffmpeg cannot encode AAC"
# the same with the movie box first, as a streamed file has it
ff -i "$TMP/src.wav" -c:a aac -b:a 64k -movflags +faststart "$TMP/fast.m4a"
# a browser's recording: Opus in WebM
if ff -i "$TMP/src.wav" -c:a libopus -b:a 32k "$TMP/take.webm" 2>/dev/null ||
    ff -i "$TMP/src.wav" -c:a opus -strict -2 -ac 2 "$TMP/take.webm"; then
	have_webm=1
else
	have_webm=0
	skip_part "WebM: this ffmpeg encodes no Opus"
fi
# a video of someone speaking, and one with no sound at all
ff -f lavfi -i "color=c=gray:s=64x48:r=10" -i "$TMP/src.wav" -map 0:v \
	-map 1:a -c:v mpeg4 -c:a aac -shortest "$TMP/talk.mp4"
ff -f lavfi -i "color=c=gray:s=64x48:r=10:d=1" -c:v mpeg4 "$TMP/silent.mp4"
# cut short: halfway through, and (movie box first) inside the sound
size=$(wc -c <"$TMP/memo.m4a")
head -c $((size / 2)) "$TMP/memo.m4a" >"$TMP/cut.m4a"
size=$(wc -c <"$TMP/fast.m4a")
head -c $((size * 2 / 3)) "$TMP/fast.m4a" >"$TMP/cutsound.m4a"
for f in memo.m4a fast.m4a talk.mp4 silent.mp4; do
	[ -s "$TMP/$f" ] || skip "ffmpeg did not make $f"
done

# list_json FILE: the store as list --json shows it.
list_json() { "$AVANIM" -d "$DB" list --json >"$1" 2>&1; }

# refused PATTERN WHAT ARGS...: exit 1, one line matching PATTERN, and
# the store as it was: its dump (expect_refused) and its list --json.
refused() {
	list_json "$TMP/list.before"
	expect_refused "$@"
	list_json "$TMP/list.after"
	cmp -s "$TMP/list.before" "$TMP/list.after" &&
		pass "$2: list --json unchanged" ||
		fail "$2: list --json changed"
}

# set_field SET FIELD: a field of show SET --json.
set_field() {
	"$AVANIM" -d "$DB" show "$1" --json 2>/dev/null |
	    "$PY" -c 'import json, sys; print(json.load(sys.stdin).get(sys.argv[1]))' "$2" 2>/dev/null
}

# --- import wav: the same set as from the WAV ------------------------------
av init
av import wav "$TMP/src.wav" --name wav
expect_rc 0 "import the WAV"
av import wav "$TMP/memo.m4a" --name memo
expect_rc 0 "import the M4A"
[ -s "$TMP/err" ] && fail "the M4A import printed: $(head -c 300 "$TMP/err")" ||
	pass "ffmpeg is quiet when all goes well"

# The features, frame by frame. The WAV's last two frames see past its
# end, where the AAC's coded frame pads a little sound: they are left
# out. Measured (LibriVox sentence, 96 kb/s AAC at 48 kHz stereo): the
# largest difference 0.11, the mean 0.011; the buzz: 0.15 and 0.015. The
# same sound 21 ms late (the encoder's delay not taken off) gives 0.9 to
# 1.8 and 0.048 to 0.095, which the bounds refuse.
compare_features() {
	"$PY" - "$DB" "$1" "$2" <<'EOF'
import sqlite3, struct, sys
db = sqlite3.connect(sys.argv[1])
def feats(name):
    r = db.execute("SELECT f.audio_rows, f.audio_cols, b.data FROM featureset f "
                   "JOIN blob b ON b.id = f.audio_blob WHERE f.name = ?", (name,)).fetchone()
    if r is None:
        return 0, 0, []
    rows, cols, data = r
    v = struct.unpack('<%dd' % (rows * cols), data)
    return rows, cols, [v[i * cols:(i + 1) * cols] for i in range(rows)]
ra, ca, a = feats(sys.argv[2])
rb, cb, b = feats(sys.argv[3])
m = min(ra, rb) - 2
if ca != cb or m < 10:
    print("frames %d %d columns %d %d" % (ra, rb, ca, cb))
    sys.exit(0)
d = [abs(x - y) for i in range(m) for x, y in zip(a[i], b[i])]
print("%d %d %.4f %.4f" % (ra, rb, max(d), sum(d) / len(d)))
EOF
}
got=$(compare_features wav memo)
echo "features, WAV against M4A: $got (frames, frames, largest, mean)"
set -- $got
if [ "$1" = frames ] || [ $# -ne 4 ]; then
	fail "the M4A's features cannot be compared: $got"
else
	d=$(($1 - $2))
	[ "$d" -ge -1 ] && [ "$d" -le 1 ] &&
		pass "the same frame count within 1 ($1 and $2)" ||
		fail "frame counts $1 (WAV) and $2 (M4A)"
	awk -v x="$3" 'BEGIN { exit !(x <= 0.4) }' &&
		pass "no coefficient differs by more than 0.4 ($3)" ||
		fail "a coefficient differs by $3, more than 0.4"
	awk -v x="$4" 'BEGIN { exit !(x <= 0.03) }' &&
		pass "the mean difference is under 0.03 ($4)" ||
		fail "the mean difference is $4, over 0.03"
fi

# Provenance is the user's file; the sound kept is a WAV libsndfile
# plays without ffmpeg, whose copy check verifies.
sha=$(sha256sum "$TMP/memo.m4a" | cut -d' ' -f1)
[ "$(set_field memo sha256)" = "$sha" ] &&
	pass "the set's sha256 is the M4A file's" ||
	fail "the set's sha256 is $(set_field memo sha256), the file's $sha"
set_field memo provenance | grep -q "memo\.m4a (48000 Hz, [0-9]* samples, sha256 $sha, its sound decoded by ffmpeg)" &&
	pass "the provenance names the file, its rate, its sha256 and ffmpeg" ||
	fail "the provenance: $(set_field memo provenance)"
"$PY" - "$DB" "$TMP/kept.wav" <<'EOF'
import sqlite3, sys
db = sqlite3.connect(sys.argv[1])
r = db.execute("SELECT s.data FROM sound s JOIN featureset f ON f.id = s.set_id "
               "WHERE f.name = 'memo'").fetchone()
open(sys.argv[2], 'wb').write(r[0] if r else b'')
EOF
kept=$(ffprobe -v error -show_entries stream=codec_name,sample_rate,channels \
	-of csv=p=0 "$TMP/kept.wav" 2>&1)
[ "$kept" = "pcm_s16le,48000,2" ] &&
	pass "the set keeps the sound as a 16-bit WAV at 48 kHz, both channels" ||
	fail "the kept sound is '$kept'"
av check
expect_rc 0 "check: the kept sound has its sha256"

# the other containers
if [ "$have_webm" = 1 ]; then
	av import wav "$TMP/take.webm" --name webm
	expect_rc 0 "import the WebM (Opus)"
fi
av import wav "$TMP/talk.mp4" --name talk
expect_rc 0 "import the soundtrack of an MP4 video"
got=$(compare_features wav talk)
set -- $got
[ $# -eq 4 ] && awk -v x="$3" 'BEGIN { exit !(x <= 0.4) }' &&
	pass "the video's soundtrack gives the WAV's features ($got)" ||
	fail "the video's soundtrack: $got"
av import wav "$TMP/fast.m4a" --name fast
expect_rc 0 "import an M4A with its movie box first"

# A file named for another format (a voice memo renamed .mp3, a WebM
# saved as .mp3) is read for what it holds; text named .mp3 is one line.
cp "$TMP/memo.m4a" "$TMP/memo-renamed.mp3"
av import wav "$TMP/memo-renamed.mp3" --name renamed
expect_rc 0 "import an M4A named .mp3"
[ -s "$TMP/err" ] && fail "the renamed M4A printed: $(head -c 300 "$TMP/err")" ||
	pass "the renamed M4A gives no word on stderr"
got=$(compare_features memo renamed)
set -- $got
[ $# -eq 4 ] && [ "$1" = "$2" ] && awk -v x="$3" 'BEGIN { exit !(x == 0) }' &&
	pass "the M4A named .mp3 gives the M4A's features ($got)" ||
	fail "the M4A named .mp3: $got"
if [ "$have_webm" = 1 ]; then
	cp "$TMP/take.webm" "$TMP/take-renamed.mp3"
	av import wav "$TMP/take-renamed.mp3" --name webm-renamed
	expect_rc 0 "import a WebM named .mp3"
fi
echo "not a recording" >"$TMP/words.mp3"
store_dump "$TMP/before-words"
av import wav "$TMP/words.mp3" --name words
expect_rc 1 "import text named .mp3"
expect_err_line 'words\.mp3: not a sound file avanim can read' \
	"text named .mp3 is refused as no sound"
grep -q 'does not exist' "$TMP/err" &&
	fail "text named .mp3 is said not to exist: $(cat "$TMP/err")" ||
	pass "text named .mp3 is not said to be missing"
store_dump "$TMP/after-words"
cmp -s "$TMP/before-words" "$TMP/after-words" &&
	pass "the store is as it was" || fail "refusing text named .mp3 changed the store"

# --- render --on SET: the video has the kept sound -------------------------
need_course
av import face --image "$FACE_IMG" --mesh "$FACE_MESH" --name mouth
expect_rc 0 "import a face"
frames=$(set_field memo frames)
awk -v n="$frames" 'BEGIN { print "w,h1,h2"; for (t = 0; t < n; t++) printf "%d,0,%d\n", t % 3, t % 5 }' >"$TMP/lips.csv"
av import wav "$TMP/memo.m4a" --visual "$TMP/lips.csv" --name lips
expect_rc 0 "import the M4A with a lip track"
av render --on lips --face mouth -o "$TMP/lips.mp4"
expect_rc 0 "render --on the M4A's set to MP4"
a=$(ffprobe -v error -select_streams a -show_entries stream=codec_type,duration \
	-of csv=p=0 "$TMP/lips.mp4" 2>/dev/null)
case $a in
audio,*) pass "its MP4 has the set's sound ($a s)" ;;
*) fail "its MP4 has no audio stream: '$a'" ;;
esac

# --- animate and live read them --------------------------------------------
# ffmpeg as found on the PATH, counting its runs in $TMP/ffmpeg.runs
mkdir "$TMP/count"
printf '#!/bin/sh\necho "$*" >>"%s"\nexec "%s" "$@"\n' "$TMP/ffmpeg.runs" \
	"$(command -v ffmpeg)" >"$TMP/count/ffmpeg"
chmod +x "$TMP/count/ffmpeg"
# count_ffmpeg ARGS...: av ARGS with that ffmpeg; its runs in $runs
count_ffmpeg() {
	: >"$TMP/ffmpeg.runs"
	PATH="$TMP/count:$PATH" "$AVANIM" -d "$DB" "$@" >"$TMP/out" 2>"$TMP/err"
	rc=$?
	runs=$(wc -l <"$TMP/ffmpeg.runs")
}
have_ps=1
count_ffmpeg animate "$TMP/memo.m4a" -o "$TMP/memo.mp4"
if [ "$rc" -ne 0 ] && grep -qi "pocketsphinx" "$TMP/err"; then
	have_ps=0
	skip_part "animate and live --phones: $(head -1 "$TMP/err")"
else
	expect_rc 0 "animate the M4A to MP4"
	a=$(ffprobe -v error -select_streams a -show_entries stream=codec_type \
		-of csv=p=0 "$TMP/memo.mp4" 2>/dev/null)
	[ "$a" = audio ] && pass "animate's MP4 has an audio stream" ||
		fail "animate's MP4 has no audio stream: '$a'"
	# the M4A is decoded once (its phones, the video's sound and its
	# length all come from that), and the video encoded once
	[ "$runs" -eq 2 ] && pass "animate to MP4 runs ffmpeg twice" ||
		fail "animate to MP4 ran ffmpeg $runs times, not 2: $(cut -c1-120 "$TMP/ffmpeg.runs")"
	count_ffmpeg animate "$TMP/memo.m4a" -o "$TMP/memocues" --format cues
	expect_rc 0 "animate the M4A to cues"
	[ "$runs" -eq 1 ] && pass "animate to cues runs ffmpeg once" ||
		fail "animate to cues ran ffmpeg $runs times, not 1: $(cut -c1-120 "$TMP/ffmpeg.runs")"
	"$AVANIM" -d "$DB" live --input "$TMP/memo.m4a" --pace --phones \
		--seconds 1 --out json >"$TMP/live.json" 2>"$TMP/err"
	rc=$?
	expect_rc 0 "live --input the M4A --pace --seconds 1 --out json"
	n=$("$PY" -c '
import json, sys
n = 0
for l in open(sys.argv[1]):
    if "frame" in json.loads(l): n += 1
print(n)' "$TMP/live.json" 2>/dev/null)
	[ "${n:-0}" -ge 25 ] && [ "${n:-0}" -le 31 ] &&
		pass "live gives a second of frames ($n JSON lines)" ||
		fail "live gave ${n:-no} frames"
fi

# --- refusals: one line naming the file, the store as it was ---------------
refused "silent\.mp4: has no audio stream$" "a video without sound" \
	import wav "$TMP/silent.mp4" --name x
refused "cut\.m4a: .*ffmpeg cannot decode it: " "an M4A cut short" \
	import wav "$TMP/cut.m4a" --name x
refused "cutsound\.m4a: .*ffmpeg cannot decode it: " "an M4A cut inside its sound" \
	import wav "$TMP/cutsound.m4a" --name x
refused "cut\.m4a: .*ffmpeg cannot decode it: " "animate: an M4A cut short" \
	animate "$TMP/cut.m4a" -o "$TMP/cut.mp4"
[ -e "$TMP/cut.mp4" ] && fail "animate left cut.mp4" || pass "animate made no video"
if [ "$have_ps" = 1 ]; then
	refused "silent\.mp4: has no audio stream$" "live: a video without sound" \
		live --input "$TMP/silent.mp4" --pace --phones --out json
fi

# with_path DIRS ARGS...: "refused ARGS" with avanim (and it alone)
# finding its programs on DIRS.
with_path() {
	printf '#!/bin/sh\nPATH="%s" exec "%s" "$@"\n' "$1" "$REAL" >"$TMP/avanim-path"
	chmod +x "$TMP/avanim-path"
	shift
	AVANIM="$TMP/avanim-path"
	refused "$@"
	AVANIM="$REAL"
}
REAL="$AVANIM"

# Without ffmpeg on the PATH: the file named, and what it needs.
mkdir "$TMP/nobin"
NEED="memo\.m4a: not a sound file avanim can read \(WAV, FLAC, OGG or MP3\); reading M4A, WebM or the sound of a video needs ffmpeg \(apt-get install ffmpeg\)$"
with_path "$TMP/nobin" "$NEED" "import without ffmpeg" \
	import wav "$TMP/memo.m4a" --name x
with_path "$TMP/nobin" "$NEED" "animate to cues without ffmpeg" \
	animate "$TMP/memo.m4a" -o "$TMP/nocues" --format cues
if [ "$have_ps" = 1 ]; then
	with_path "$TMP/nobin" "$NEED" "live without ffmpeg" \
		live --input "$TMP/memo.m4a" --pace --phones --out json
fi
# a WAV needs no ffmpeg
PATH="$TMP/nobin" "$AVANIM" -d "$DB" import wav "$TMP/src.wav" --name wav2 \
	>"$TMP/out" 2>"$TMP/err"
rc=$?
expect_rc 0 "a WAV is read without ffmpeg"

# An ffmpeg that lies: exit 0 with nothing, with a WAV of no samples, or
# failing with a message: each is caught.
mkdir "$TMP/liar"
fake() {
	printf '#!/bin/sh\n%s\n' "$1" >"$TMP/liar/ffmpeg"
	chmod +x "$TMP/liar/ffmpeg"
}
fake 'exit 0'
with_path "$TMP/liar:$PATH" "memo\.m4a: ffmpeg did not give the WAV asked for \(nothing came\)$" \
	"an ffmpeg that gives nothing" import wav "$TMP/memo.m4a" --name x
fake "printf 'RIFF\\377\\377\\377\\377WAVEfmt \\020\\000\\000\\000\\001\\000\\001\\000\\200\\076\\000\\000\\000\\175\\000\\000\\002\\000\\020\\000data\\377\\377\\377\\377'"
with_path "$TMP/liar:$PATH" "memo\.m4a: no samples in its audio stream$" \
	"an ffmpeg that gives no samples" import wav "$TMP/memo.m4a" --name x
fake "echo 'first reason' >&2; echo 'second line' >&2; exit 1"
with_path "$TMP/liar:$PATH" "memo\.m4a: .*ffmpeg cannot decode it: first reason$" \
	"a failing ffmpeg: its first line" import wav "$TMP/memo.m4a" --name x

# SIGINT while ffmpeg decodes: avanim ends, ffmpeg with it, no file is
# left (the sound comes through a pipe), the store is as it was. The
# stand-in ffmpeg says it has started and waits.
fake "echo \$\$ >'$TMP/ff.pid'; exec sleep 600"
mkdir "$TMP/tmpdir"
store_dump "$TMP/int.before"
# a shell's background job ignores SIGINT: avanim gets it back
PATH="$TMP/liar:$PATH" TMPDIR="$TMP/tmpdir" "$PY" -c '
import os, signal, sys
signal.signal(signal.SIGINT, signal.SIG_DFL)
os.execv(sys.argv[1], sys.argv[1:])' "$AVANIM" -d "$DB" import wav \
	"$TMP/memo.m4a" --name x >/dev/null 2>"$TMP/int.err" &
apid=$!
# wait_for COND: COND becomes true within 10 s
wait_for() {
	_t=0
	while ! eval "$1"; do
		_t=$((_t + 1))
		[ $_t -gt 200 ] && return 1
		sleep 0.05
	done
}
# alive PID: a process that has not ended (a zombie has)
alive() {
	[ -r "/proc/$1/stat" ] && ! sed 's/.*) //' "/proc/$1/stat" 2>/dev/null | grep -q '^Z'
}
if wait_for '[ -s "$TMP/ff.pid" ]'; then
	fpid=$(cat "$TMP/ff.pid")
	kill -INT $apid
	# avanim stops itself while ffmpeg still writes nothing (the
	# stand-in sleeps): within 10 s, not when ffmpeg would end
	if wait_for '! alive $apid'; then
		wait $apid
		st=$?
		[ $st -eq 1 ] && pass "SIGINT ends the import (status $st)" ||
			fail "SIGINT: exit status $st, expected 1"
		grep -q 'memo\.m4a: stopped by a signal while ffmpeg decoded it' \
		    "$TMP/int.err" && pass "SIGINT: it says it was stopped" ||
			fail "SIGINT: stderr: $(head -c 300 "$TMP/int.err")"
	else
		fail "the import went on 10 s after SIGINT"
		kill -9 $apid
		wait $apid
	fi
	wait_for '! alive $fpid' && pass "ffmpeg ended with avanim" ||
		{ fail "ffmpeg (pid $fpid) outlived avanim"; kill -9 $fpid; }
	[ -z "$(ls -A "$TMP/tmpdir")" ] && pass "no temporary file left" ||
		fail "left behind: $(ls -A "$TMP/tmpdir")"
	store_dump "$TMP/int.after"
	cmp -s "$TMP/int.before" "$TMP/int.after" &&
		pass "SIGINT: store unchanged" || fail "SIGINT: the store changed"
else
	kill -9 $apid 2>/dev/null
	fail "ffmpeg was not started"
fi
finish
