#!/bin/sh
# The sound front end on real and synthetic speech: the same utterance at
# 8 to 48 kHz, mono and stereo, 16-bit, 24-bit and float gives the same
# features and the same predicted track; faint dither is silence; a set
# keeps its sound and its MP4 carries it; a run is never applied to
# features made differently. Real speech from Debian's pocketsphinx-testdata.
. "$top_srcdir/tests/lib.sh"

PSX=/usr/share/pocketsphinx/test/data
[ -f "$PSX/librivox/sense_and_sensibility_01_austen_64kb-0870.wav" ] ||
	skip "pocketsphinx-testdata is not installed ($PSX)"
need_tools sox espeak-ng ffprobe ffmpeg sqlite3
# sox dithers with fresh random numbers at every run unless -R: the
# same file converted twice differs, and the features' differences
# below with it (c(0) of the reader at 8 kHz came out 0.0515 once)
sox() { command sox -R "$@"; }
FEATURES="$(dirname "$AVANIM")/tests/features"
[ -x "$FEATURES" ] || skip "tests/features is not built"

# The demo's run: trained on eSpeak NG's voices at 22.05 kHz.
av demo -o "$TMP/demo"
expect_rc 0 "demo"

# One espeak-ng recording and one real reader (LibriVox), each written at
# every rate as mono 16-bit, stereo 24-bit and mono float.
espeak-ng -w "$TMP/espeak.wav" "the quick brown fox jumps over the lazy dog"
cp "$PSX/librivox/sense_and_sensibility_01_austen_64kb-0870.wav" \
	"$TMP/reader.wav"
for b in espeak reader; do
	for r in 8000 16000 22050 44100 48000; do
		sox "$TMP/$b.wav" -r $r -b 16 "$TMP/$b-m16-$r.wav"
		sox "$TMP/$b.wav" -r $r -b 24 -c 2 "$TMP/$b-s24-$r.wav"
		sox "$TMP/$b.wav" -r $r -e floating-point -b 32 \
			"$TMP/$b-f32-$r.wav"
	done
done

# Features: the frame counts agree, and over the frames above the floor
# the frame's own c(1)..c(11) differ by at most 0.01 RMS, its c(0) by
# 0.05 and any value by 0.5. Speech's coefficients spread over about 1,
# so 0.01 is a hundredth of what the mapping tells apart; what is left
# is the two resamplers' (sox's and ours) transition bands near 4 kHz
# and, for "any value", the context columns of frames next to a pause,
# where 16-bit dither against the log floor dominates.
for b in espeak reader; do
	"$FEATURES" compare "$TMP/$b-m16-16000.wav" "$TMP/$b"-*.wav \
		>"$TMP/cmp" 2>&1 || fail "features compare $b: $(cat "$TMP/cmp")"
	bad=$(awk '$3 != $5 || $7 > 0.5 || $9 > 0.01 || $11 > 0.05' "$TMP/cmp")
	[ -z "$bad" ] && pass "$b: features agree at every rate and format" ||
		fail "$b: features differ: $bad"
done

# Tracks: one demo-trained run on each; within 0.3 px RMS of the 16 kHz
# one (8 kHz within 0.6 px).
# rms A.csv B.csv: the RMS difference of two tracks over every value.
rms() {
	paste -d, "$1" "$2" | awk -F, 'NR > 1 { for (i = 1; i <= 3; i++) {
		d = $i - $(i + 3); s += d * d; n++ } }
		END { printf "%.4f\n", n ? sqrt(s / n) : 99 }'
}
for f in "$TMP"/espeak-*.wav "$TMP"/reader-*.wav; do
	n=$(basename "$f" .wav)
	av import wav "$f" --name "$n"
	[ "$rc" -eq 0 ] || fail "import $n: $(cat "$TMP/err")"
	av predict demo --on "$n" -o "$TMP/$n.csv"
	[ "$rc" -eq 0 ] || fail "predict $n: $(cat "$TMP/err")"
done
for b in espeak reader; do
	worst=0
	for f in "$TMP/$b"-*.wav; do
		n=$(basename "$f" .wav)
		d=$(rms "$TMP/$b-m16-16000.csv" "$TMP/$n.csv")
		case $n in *-8000) lim=0.6 ;; *) lim=0.3 ;; esac
		awk -v d="$d" -v l="$lim" 'BEGIN { exit !(d <= l) }' ||
			fail "$n: track $d px RMS from the 16 kHz one (limit $lim)"
		worst=$(awk -v a="$worst" -v d="$d" 'BEGIN { print (d > a ? d : a) }')
	done
	pass "$b: every track within its limit of the 16 kHz one (worst $worst px)"
done

# Two seconds of dither at -70 dBFS: no speech frames.
sox -n -r 16000 -b 16 "$TMP/dither.wav" synth 2 whitenoise gain -70
av import wav "$TMP/dither.wav" --name dither
expect_rc 0 "import of dither"
av show dither --json
expect_out '"speech_frames": 0,' "dither at -70 dBFS has no speech frames"
expect_out '"quiet_frames": 60,' "its 60 frames are under the floor"

# The set shows its front end, the run its own, and JSON has both.
av show reader-m16-16000
expect_out '^front end +avanim [0-9]+ rate=8000 .*cmn=recording floor=-55$' \
	"show SET prints the front end"
expect_out '^energy +[0-9]+ frames at or under the floor of -55 dBFS' \
	"show SET prints the energy floor"
av show demo --json
expect_out '"frontend": "avanim [0-9]+ rate=8000' "show RUN --json has the front end"

# Weights carry it; an old weights file reads as external features.
av weights export demo -o "$TMP/demo.weights"
expect_rc 0 "weights export"
grep -q '^frontend avanim [0-9]* rate=8000 ' "$TMP/demo.weights" &&
	pass "the weights file names its front end" ||
	fail "no frontend line in $(head -3 "$TMP/demo.weights")"
av weights import "$TMP/demo.weights" --name back
av show back
expect_out '^front end +avanim [0-9]+ rate=8000' "weights import reads it"
# Version 1 had no front end and plain networks on the set's own columns:
# a plain run's weights without the lines versions 2 and 3 added.
av train --train demo/train --valid demo/validate --algo ridge --per-dim \
	--context 0 --deltas none --center-targets none --center-inputs none \
	--name plain
expect_rc 0 "a plain ridge run"
av weights export plain -o "$TMP/plain.weights"
sed -e '1s/ 3$/ 1/' -e '/^frontend /d' -e '/^inputs /d' -e '/^uses/d' \
	"$TMP/plain.weights" >"$TMP/old.weights"
av weights import "$TMP/old.weights" --name old
expect_rc 0 "a weights file of version 1 imports"
av show old
expect_out '^front end +external dims=60 coeffs=12 context=2 own=24$' \
	"an old weights file is external features"

# A run on features made differently: one line naming both, store unchanged.
av import wav "$TMP/reader-m16-16000.wav" --name nocmn --cmn none
expect_rc 0 "import --cmn none"
expect_refused "set 'nocmn' was made by 'avanim .*cmn=none.*', the run's features by 'avanim .*cmn=recording" \
	"predict with a run of other features" predict demo --on nocmn
av import wav "$TMP/demo/test.wav" --visual "$TMP/demo/test.csv" \
	--name nocmn-test --cmn none
expect_rc 0 "import the demo's test sound with its track, --cmn none"
expect_refused "set 'nocmn-test' was made by .*cmn=none.*the run's" \
	"eval with a run of other features" eval demo --on nocmn-test
expect_refused "set 'nocmn-test' was made by .*cmn=none.*the run's" \
	"render with a run of other features" render demo --on nocmn-test \
	--face demo-mouth -o "$TMP/v-nocmn" --format png
expect_refused "set 'reader-m16-16000' was made by 'avanim .*', the run's features by 'external dims=60" \
	"an external run on avanim features" predict old --on reader-m16-16000
# compare names the run that cannot be applied
expect_refused "^avanim: compare: run plain: set 'nocmn-test' was made by .*cmn=none.*the run's" \
	"compare with runs of other features" compare plain demo --on nocmn-test

# Real speech: a TIDIGITS recording (raw 16 kHz PCM) and the reader,
# rendered to MP4 with their own sound.
sox -t raw -r 16000 -e signed -b 16 -c 1 "$PSX/tidigits/dhd.2934z.raw" \
	"$TMP/digits.wav"
av import wav "$TMP/digits.wav" --name digits
expect_rc 0 "import a TIDIGITS recording"
# duration FILE TYPE: the duration of the video or audio stream.
duration() {
	ffprobe -v error -select_streams "$2:0" -show_entries stream=duration \
		-of csv=p=0 "$1"
}
for s in digits reader-s24-44100; do
	av render demo --on "$s" --face demo-mouth -o "$TMP/v-$s" --format mp4
	expect_rc 0 "render $s to MP4"
	v=$(duration "$TMP/v-$s/video.mp4" v)
	a=$(duration "$TMP/v-$s/video.mp4" a)
	if [ -n "$a" ] && awk -v v="$v" -v a="$a" \
	    'BEGIN { d = v - a; if (d < 0) d = -d; exit !(d <= 1 / 30) }'; then
		pass "$s: the MP4 has its sound, $a s for $v s of video"
	else
		fail "$s: video $v s, audio '${a}' s"
	fi
done
av render demo --on digits --face demo-mouth -o "$TMP/v-none" --format mp4 \
	--no-audio
[ -z "$(duration "$TMP/v-none/video.mp4" a)" ] &&
	pass "--no-audio makes a silent video" || fail "--no-audio has sound"

# A sound of another length: refused, or fitted with --fit-audio.
sox "$TMP/digits.wav" "$TMP/long.wav" pad 0 3
expect_refused "long.wav: [0-9.]+ s of sound for [0-9]+ frames .*--fit-audio" \
	"a sound 3 s too long" render demo --on digits --face demo-mouth \
	-o "$TMP/v-long" --format mp4 --audio "$TMP/long.wav"
av render demo --on digits --face demo-mouth -o "$TMP/v-fit" --format mp4 \
	--audio "$TMP/long.wav" --fit-audio
expect_rc 0 "--fit-audio"
grep -q "long.wav: .* s of sound trimmed to" "$TMP/err" &&
	pass "--fit-audio says it trimmed" || fail "stderr: $(cat "$TMP/err")"
v=$(duration "$TMP/v-fit/video.mp4" v)
a=$(duration "$TMP/v-fit/video.mp4" a)
awk -v v="$v" -v a="$a" 'BEGIN { d = v - a; if (d < 0) d = -d; exit !(d <= 1 / 30) }' &&
	pass "the fitted sound is as long as the video" || fail "video $v s, audio $a s"
expect_refused "--fps 25 is not the 30 fps of set 'digits'" \
	"--fps other than the set's with its sound" render demo --on digits \
	--face demo-mouth -o "$TMP/v-fps" --format mp4 --fps 25
av render demo --on digits --face demo-mouth -o "$TMP/v-fps" --format mp4 \
	--fps 25 --no-audio
expect_rc 0 "--fps 25 with --no-audio"

# A set split from one made from sound keeps its stretch of the sound.
av segment digits
av split digits --train 0-0 --valid 0-0 --test 0-0 --name part
if [ "$rc" -eq 0 ]; then
	av render demo --on part/test --face demo-mouth -o "$TMP/v-part" \
		--format mp4
	expect_rc 0 "render a split set"
	[ -n "$(duration "$TMP/v-part/video.mp4" a)" ] &&
		pass "a split set's video has its sound" ||
		fail "a split set's video is silent"
fi

# check finds a stored sound that is no longer what was imported.
av check --quiet
expect_rc 0 "check passes with the sounds as imported"
sqlite3 "$DB" "UPDATE sound SET data = zeroblob(64) WHERE set_id =
	(SELECT id FROM featureset WHERE name = 'digits')"
av check --quiet
expect_rc 1 "check fails on a changed sound"
expect_out "problem: set digits: the stored sound .*digits.wav does not have its sha256" \
	"check names the set and the sound"
finish
