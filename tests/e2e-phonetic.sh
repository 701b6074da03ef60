#!/bin/sh
# The phonetic track on real speech (Debian's pocketsphinx-testdata):
# animate makes an MP4 with both streams whose mouth opens in speech and
# rests in pauses; transcripts align inside the recording, in order; mouth
# cues parse; sounds at two rates make one video; a phonetic set trains, evaluates per digit and renders; bad
# input fails with one line and leaves the store as it was.
. "$top_srcdir/tests/lib.sh"

D=/usr/share/pocketsphinx/test/data
L=$D/librivox
PY=${PYTHON3_SYSTEM:-python3}
[ -f "$L/transcription" ] && [ -f "$D/tidigits/dhd.2934z.raw" ] ||
	skip "pocketsphinx-testdata is not installed ($D)"
command -v "$PY" >/dev/null 2>&1 || skip "python3 is needed to read the results"
command -v sqlite3 >/dev/null 2>&1 || skip "sqlite3 is needed to compare store dumps"
command -v sox >/dev/null 2>&1 || skip "sox is needed to convert the raw recordings"
command -v ffprobe >/dev/null 2>&1 || skip "ffprobe (ffmpeg) is needed to read the video"

S880="$L/sense_and_sensibility_01_austen_64kb-0880.wav"
S930="$L/sense_and_sensibility_01_austen_64kb-0930.wav"
# words ID: the true transcript of a LibriVox sentence.
words() {
	grep "($1)\$" "$L/transcription" | sed 's/<s>//; s/<\/s>//; s/([^)]*)//; s/^ *//; s/ *$//'
}

av init
expect_rc 0 "init"

# --- animate: an MP4 with sound; the mouth opens in speech only -------
av animate "$S880" -o "$TMP/anim"
expect_rc 0 "animate a LibriVox sentence"
expect_out "mp4 .*model phonetic" "animate says the model it used"
# The seconds of sound are the sound file's own (2.99 s), not the
# video's frames (90 at 30 fps, 3.00 s); the cues below say the same.
own=$("$PY" -c 'import sys, wave; w = wave.open(sys.argv[1]); print("%.2f" % (w.getnframes() / w.getframerate()))' "$S880")
expect_out "mp4 +30 fps +$own s of sound " "animate -o a video says the sound's own $own s"
ffprobe -v error -show_entries stream=codec_type,duration -of csv=p=0 \
	"$TMP/anim/video.mp4" >"$TMP/probe" 2>&1
if grep -q '^video,' "$TMP/probe" && grep -q '^audio,' "$TMP/probe"; then
	pass "the video has a video and an audio stream"
else
	fail "streams: $(cat "$TMP/probe")"
fi
"$PY" - "$TMP/probe" <<'EOF' && pass "video and sound last the same within a frame" || fail "durations: $(tr '\n' ' ' <"$TMP/probe")"
import sys
d = {}
for line in open(sys.argv[1]):
    kind, dur = line.strip().split(',')[:2]
    d[kind] = float(dur)
sys.exit(0 if abs(d['video'] - d['audio']) <= 1 / 30 + 1e-6 else 1)
EOF
av list exports
expect_out "mp4 .*anim/video.mp4" "the video is recorded as an export"

# Sound files at different rates make one video, as a set's files do:
# each brought to the highest rate, the video as long as its frames.
sox "$S880" -r 22050 "$TMP/s880-22k.wav"
av animate "$S880" "$TMP/s880-22k.wav" -o "$TMP/two" --model phonetic
expect_rc 0 "animate two sounds at 16 and 22.05 kHz into one video"
ffprobe -v error -show_entries stream=codec_type,duration,sample_rate \
	-of csv=p=0 "$TMP/two/video.mp4" >"$TMP/probe2" 2>&1
"$PY" - "$TMP/probe2" <<'EOF' && pass "the two sounds are one track at 22050 Hz, as long as the video" || fail "streams: $(tr '\n' ' ' <"$TMP/probe2")"
import sys
d = {}
for line in open(sys.argv[1]):
    f = line.strip().split(',')
    d[f[0]] = f[1:]
v, a = d['video'], d['audio']
ok = a[0] == '22050' and abs(float(v[0]) - float(a[1])) <= 1 / 30 + 1e-6
sys.exit(0 if ok else 1)
EOF

# The track as JSON cues; speech and silence frames from the sound's own
# loudness: speech within 10 dB of the loudest frame's RMS, pauses 18 dB
# under it with their neighbours two frames either side.
av animate "$S880" -o "$TMP/cues" --format cues --sheet
expect_rc 0 "animate --format cues"
expect_out "cues +30 fps +$own s of sound " "animate --format cues says the same $own s"
"$PY" - "$S880" "$TMP/cues/track.json" >"$TMP/h2" <<'EOF'
import json, math, sys, wave
w = wave.open(sys.argv[1])
rate, n = w.getframerate(), w.getnframes()
raw = w.readframes(n)
x = [int.from_bytes(raw[2*i:2*i+2], 'little', signed=True) / 32768 for i in range(n)]
track = json.load(open(sys.argv[2]))['frames']
hop = rate / 30
db = []
for t in range(len(track)):
    seg = x[int(t * hop):int((t + 1) * hop)] or [0]
    db.append(10 * math.log10(sum(v * v for v in seg) / len(seg) + 1e-12))
top = max(db)
speech = [f['h2'] for f, d in zip(track, db) if d > top - 10]
quiet = [d < top - 18 for d in db]
silence = [f['h2'] for t, f in enumerate(track)
    if all(quiet[max(0, t - 2):t + 3])]
print(len(speech), len(silence), sum(speech) / len(speech), sum(silence) / len(silence))
EOF
read ns nq hs hq <"$TMP/h2"
if [ "${ns:-0}" -gt 10 ] && [ "${nq:-0}" -gt 3 ] &&
    "$PY" -c "import sys; sys.exit(0 if $hs > 4 and $hq < 1.5 and $hs > 3 * $hq else 1)"; then
	pass "h2 is $hs px over $ns speech frames, $hq px over $nq silent ones"
else
	fail "h2 in speech and silence: $(cat "$TMP/h2")"
fi

# --- mouth cues: both layouts parse -----------------------------------
"$PY" - "$TMP/cues/cues.tsv" "$TMP/cues/cues.json" <<'EOF' >"$TMP/cuecheck" 2>&1 && pass "cues.tsv and cues.json: times increase, shapes A-H and X, X first and last" || fail "cues: $(head -c 400 "$TMP/cuecheck")"
import json, sys
tsv = [l.rstrip('\n').split('\t') for l in open(sys.argv[1])]
times = [float(t) for t, s in tsv]
shapes = [s for t, s in tsv]
assert len(tsv) > 5, tsv
assert all(b > a for a, b in zip(times, times[1:])), times
assert set(shapes) <= set('ABCDEFGHX'), shapes
assert shapes[0] == 'X' and shapes[-1] == 'X' and shapes[-2] == 'X', shapes
assert set(shapes) & set('CD'), 'the mouth never opens'
j = json.load(open(sys.argv[2]))
cues = j['mouthCues']
assert abs(j['metadata']['duration'] - times[-1]) < 0.011
assert all(c['value'] in 'ABCDEFGHX' for c in cues)
assert cues[0]['value'] == 'X' and cues[-1]['value'] == 'X'
assert all(c['end'] > c['start'] for c in cues)
assert all(b['start'] >= a['end'] - 1e-9 for a, b in zip(cues, cues[1:]))
assert [c['value'] for c in cues] == shapes[:-1]
EOF
if [ -s "$TMP/cues/sheet.png" ]; then pass "--sheet draws the shapes"
else fail "no sheet.png of the shapes"; fi

# --- transcripts align inside the recording, in order ----------------
for id in 0880 0930; do
	f="$L/sense_and_sensibility_01_austen_64kb-$id.wav"
	text=$(words "sense_and_sensibility_01_austen_64kb-$id")
	av import wav "$f" --name "s$id" --track phonetic --text "$text"
	expect_rc 0 "import wav --track phonetic --text ($id)"
	av show "s$id" --json
	cp "$TMP/out" "$TMP/show$id.json"
	dur=$(soxi -D "$f")
	"$PY" - "$TMP/show$id.json" "$dur" "$text" <<'EOF' >"$TMP/align" 2>&1 && pass "$id: every word of the transcript aligned inside the recording, in order" || fail "$id: $(head -c 400 "$TMP/align")"
import json, sys
s = json.load(open(sys.argv[1]))
dur, words = float(sys.argv[2]), sys.argv[3].split()
vt = s['visual_track']
assert vt['kind'] == 'phonetic' and vt['derived'] is True
assert vt['settings']['search'] == 'align'
spans = []
for p in vt['phones']:
    assert 0 <= p['start'] < p['end'] <= dur + 0.011, p
    if 'word' in p:
        if spans and spans[-1][0] == p['word'] and spans[-1][2] == p['start']:
            spans[-1][2] = p['end']
        else:
            spans.append([p['word'], p['start'], p['end']])
# Words follow one another (a pause may come between them).
assert [w for w, a, b in spans] == words, ([w for w, a, b in spans], words)
assert all(b[1] >= a[2] for a, b in zip(spans, spans[1:])), spans
assert spans[0][1] > 0 and spans[-1][2] < dur, spans
EOF
done
av list
expect_out "s0880 .* phonetic " "list shows the derived track"
av show s0880
expect_out "derived: phonetic" "show says the track is derived"

# --- a phonetic set trains, evaluates per digit and renders ----------
need_course
sox -t raw -r 16000 -e signed -b 16 -c 1 "$D/tidigits/dhd.2934z.raw" "$TMP/dhd.wav"
for id in 0870 0890 0920; do words "sense_and_sensibility_01_austen_64kb-$id"; done >"$TMP/train.txt"
av import wav "$L"/*-0870.wav "$L"/*-0890.wav "$L"/*-0920.wav --name ptrain \
	--track phonetic --text-file "$TMP/train.txt"
expect_rc 0 "a phonetic set of three recordings with a transcript file"
printf 'two nine three four zero\nfive five\n' >"$TMP/digits.txt"
av import wav "$TMP/dhd.wav" "$D/cards/004.wav" --name pdigits --track phonetic \
	--text-file "$TMP/digits.txt" --labels 25
expect_rc 0 "a phonetic set of digits, labelled"
av train --train ptrain --valid s0880 --name prun
expect_rc 0 "train on a phonetic set"
# With a run trained on a phonetic set, animate without --model uses
# it, and a transcript says how to have the phonetic model instead.
expect_refused "without --model the run 'prun' .*give --model phonetic" \
	"animate --text without --model, a phonetic run in the store" \
	animate "$S880" -o "$TMP/textrun" --text "he was not an ill disposed young man"
av eval prun --on pdigits
expect_rc 0 "evaluate on a phonetic set"
expect_out "^2 .*" "per-digit row for 2"
expect_out "^5 .*" "per-digit row for 5"
av import face --image "$FACE_IMG" --mesh "$FACE_MESH" --name mouth
av render prun --on pdigits --face mouth -o "$TMP/render"
expect_rc 0 "render a run on a phonetic set"
frames=$(ls "$TMP/render" | grep -c '^frame_.*\.png$')
av show pdigits --json
want=$(sed -n 's/^  "frames": *\([0-9]*\).*/\1/p' "$TMP/out" | head -1)
if [ "$frames" -eq "$want" ]; then pass "render made a frame for each of the $want frames"
else fail "render made $frames frames, expected $want"; fi
av render prun --on pdigits --face mouth -o "$TMP/rcues" --format cues
expect_rc 0 "render --format cues"
[ -s "$TMP/rcues/cues.tsv" ] && [ -s "$TMP/rcues/track.json" ] &&
	pass "render writes the cues" || fail "render --format cues wrote nothing"

# --- bad input: one line, exit 1, the store as it was ----------------
# A take with no speech in it (sox's dither alone, room tone at about
# -65 dBFS, digital zeros) is the mouth at rest, as a batch of takes
# wants, and says so on one line; with a transcript the words cannot be
# placed, which is an error.
sox -n -r 16000 -b 16 -c 1 "$TMP/silence.wav" trim 0 2
sox -n -r 16000 -b 16 -c 1 "$TMP/tone.wav" synth 3 whitenoise vol 0.0005
sox -D -n -r 16000 -b 16 -c 1 "$TMP/zeros.wav" trim 0 2
av import wav "$TMP/silence.wav" --name quiet --track phonetic
expect_rc 0 "import a take of dither"
expect_err_line "^avanim: import: warning: .*silence\.wav: no speech recognised; the mouth rests throughout$" \
	"import: a take of dither is warned of on one line"
av show quiet --json
expect_out '"phones": \[\{"phone": "SIL", "start": 0.000, "end": 2.000\}\]' \
	"the take of dither is one silence over its two seconds"
for take in silence tone zeros; do
	av animate "$TMP/$take.wav" -o "$TMP/quiet-$take" --model phonetic --format cues
	expect_rc 0 "animate a take of $take"
	expect_err_line "^avanim: animate: warning: .*$take\.wav: no speech recognised; the mouth rests throughout$" \
		"animate: a take of $take is warned of on one line"
	if [ "$(cut -f2 "$TMP/quiet-$take/cues.tsv" | sort -u)" = X ]; then
		pass "a take of $take is the mouth at rest throughout"
	else
		fail "a take of $take: $(tr '\n' ' ' <"$TMP/quiet-$take/cues.tsv")"
	fi
done
av animate "$TMP/tone.wav" "$S880" -o "$TMP/quiet-two" --model phonetic --format cues
expect_rc 0 "animate room tone then speech"
expect_err_line "^avanim: animate: warning: .*tone\.wav: no speech recognised; the mouth rests throughout$" \
	"room tone then speech: only the room tone is warned of"
av animate "$TMP/tone.wav" "$S880" "$TMP/zeros.wav" -o "$TMP/quiet-three" --model phonetic --format cues
expect_rc 0 "animate room tone, speech and digital zeros"
expect_err_line "^avanim: animate: warning: .*tone\.wav, .*zeros\.wav: no speech recognised; the mouth rests throughout$" \
	"the two takes of no speech are named on one line"
expect_refused "zeros\.wav: the recording has no speech for the transcript's words \\(no frame above the silence floor\\): is it the right recording\\?$" \
	"a transcript over digital zeros" \
	import wav "$TMP/zeros.wav" --name quiet2 --track phonetic --text "two nine"
expect_refused "the word 'zzxqv' is not in the dictionary" "a word missing from the dictionary" \
	import wav "$S880" --name missing --track phonetic --text "he was zzxqv"
expect_refused "the word 'zzxqv' is not in the dictionary" "animate: a word missing from the dictionary" \
	animate "$S880" -o "$TMP/missing" --model phonetic --text "he was zzxqv"
: >"$TMP/empty.txt"
expect_refused "^avanim: import: .*empty\.txt: the transcript has no words$" \
	"an empty --text-file, named" \
	import wav "$S880" --name empty --track phonetic --text-file "$TMP/empty.txt"
expect_refused "^avanim: animate: .*empty\.txt: the transcript has no words$" \
	"animate: an empty --text-file, named" \
	animate "$S880" -o "$TMP/empty" --model phonetic --text-file "$TMP/empty.txt"
expect_refused "^avanim: import: --text: the transcript has no words$" \
	"an empty --text, named" \
	import wav "$S880" --name empty --track phonetic --text ""
expect_refused "^avanim: animate: --text: the transcript has no words$" \
	"animate: --text of no words, named" \
	animate "$S880" -o "$TMP/empty" --model phonetic --text " ... "
printf 'two nine\n...\n' >"$TMP/nowords.txt"
expect_refused "nowords\.txt: the transcript for sound file 2 has no words$" \
	"a --text-file line of no words, named" \
	import wav "$TMP/dhd.wav" "$D/cards/004.wav" --name empty --track phonetic \
	--text-file "$TMP/nowords.txt"
printf 'two nine three four zero\n' >"$TMP/oneline.txt"
expect_refused "oneline\.txt: 1 line of words, expected one for each of the 2 sound files$" \
	"a --text-file of one line for two sound files, named" \
	import wav "$TMP/dhd.wav" "$D/cards/004.wav" --name short --track phonetic \
	--text-file "$TMP/oneline.txt"
expect_refused "not a PocketSphinx model" "a model folder that is not one" \
	import wav "$S880" --name nomodel --track phonetic --ps-model "$TMP/nowhere"
# A model whose definition is garbage: PocketSphinx gives up on it.
M=/usr/share/pocketsphinx/model/en-us
mkdir -p "$TMP/bad/en-us"
cp "$M"/en-us/* "$TMP/bad/en-us/"
cp "$M/cmudict-en-us.dict" "$M/en-us-phone.lm.bin" "$TMP/bad/"
head -c 4000 /dev/urandom >"$TMP/bad/en-us/mdef"
expect_refused "bad: PocketSphinx could not use the model" "a corrupt model" \
	import wav "$S880" --name corrupt --track phonetic --ps-model "$TMP/bad"
expect_refused "bad: PocketSphinx could not use the model" "animate: a corrupt model" \
	animate "$S880" -o "$TMP/corrupt" --model phonetic --ps-model "$TMP/bad"
# A folder that holds an earlier export's files is refused (the set
# animate stored for --name is taken out again); --replace renders over
# them, at four times the drawn mouth's size.
expect_refused "holds the files of export-1 .*--replace" \
	"animate into a used folder" \
	animate "$S880" -o "$TMP/anim" --name again
av list sets
grep -q '^again ' "$TMP/out" &&
	fail "the refused animate left its set behind" ||
	pass "the refused animate left no set behind"
av animate "$S880" -o "$TMP/anim" --replace --zoom 4 --name again --json
expect_rc 0 "animate --replace --zoom 4 --name"
[ "$(jq -r '[.width, .height] | join("x")' "$TMP/out")" = 1120x720 ] &&
	pass "--zoom 4 makes 1120 x 720 frames of the 280 x 180 mouth" ||
	fail "animate --zoom 4: $(jq -c '[.width, .height]' "$TMP/out")"
av list exports
expect_out "replaced .*anim/video.mp4" "the export whose video was replaced says so"
av list sets
expect_out "^again " "animate --name kept the set"
# Cues are written whole, never through a symlink.
mkdir -p "$TMP/link"
echo precious >"$TMP/precious"
ln -s "$TMP/precious" "$TMP/link/cues.json"
av animate "$S880" -o "$TMP/link" --format cues --replace
expect_rc 0 "animate cues over a symlink, with --replace"
[ "$(cat "$TMP/precious")" = precious ] && [ ! -L "$TMP/link/cues.json" ] &&
	pass "the symlink was replaced, its target left alone" ||
	fail "cues.json was written through the symlink"

# Usage: a transcript without the phonetic track.
av import wav "$S880" --name t --text "he was"
expect_rc 2 "--text without --track phonetic"

# --- the workbench marks the set derived ----------------------------
if command -v tmux >/dev/null 2>&1; then
	. "$top_srcdir/tests/tui-lib.sh"
	tui_start "\"$AVANIM\" -d \"$DB\" tui"
	wait_for '^ s0880 +90 .* derived ' "Data lists the phonetic set as derived"
	keys / s0880 Enter
	wait_for 'filter: s0880' "the filter finds the set"
	keys Enter
	wait_for 's0880 \(phonetic track\) +90 frames at 30 fps' \
	    "the set's view says its track is derived"
	keys q q
else
	echo "note: tmux is not installed; the workbench was not checked"
fi
finish
