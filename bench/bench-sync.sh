#!/bin/sh
# bench-sync.sh: the sync score (eval --sync, compare --sync) on real
# speech, with the figures avanim-eval(1) quotes.
#
# 1. mp5/train (the ECE417 data): the recorded lip track, the
#    always-neutral track, and the sound delayed by 100, 200, 300 ms
#    (the lag must move by as much).
# 2. The LibriVox sentences of pocketsphinx-testdata, as one set: the
#    phonetic track with the transcript (--text), without it, the demo's
#    trained network, and that network's track shuffled in time, and the
#    same ranked by compare --sync, each told from the next; then
#    the demo's validation digits (eSpeak NG), whose true track is known:
#    it against the phonetic tracks with and without the transcript;
#    then the 15 other recordings (card names, "go forward", digits,
#    alsa-utils' channel names): the two phonetic tracks.
# 3. Each LibriVox sentence as a 16 kHz WAV and as an 8 kHz MP3 copy: the
#    WAV's phonetic track scored on both sounds.
#
# Environment (set by make bench): AVANIM, ECE417_DIR. Prints tables;
# never fails.

: "${AVANIM:?run through make bench}"
. "$(dirname "$0")/lib.sh"
PY=${PYTHON3_SYSTEM:-python3}
bench_tmp
DB="$TMP/s.db"
"$AVANIM" -d "$DB" init >/dev/null || { echo "cannot make a store"; exit 0; }

# overall WHAT [KEY]: the overall figures (or those of KEY, inner_area)
# of the JSON in $TMP/out.
overall() {
	"$PY" -c 'import json, sys
d = json.load(open(sys.argv[1]))
o = d[sys.argv[3] if len(sys.argv) > 3 else "overall"]
lag = "%+6.0f" % o["lag_ms"] if o["lag_ms"] is not None else "     -"
iv = o.get("interval95") or [None, None]
span = "%5.3f-%5.3f" % tuple(iv) if None not in iv else "          -"
print("%-28s %6.3f %s %6.3f %6.3f %7.2f %6.1f %7.4f %s" % (sys.argv[2],
    o["coherence"], span, o["null"]["mean"], o["null"]["sd"], o["z"],
    o["percentile"], o["p"], lag))' "$TMP/out" "$@"
}
header() {
	printf '%-28s %6s %11s %6s %6s %7s %6s %7s %6s\n' "$1" COH "95% INTERVAL" \
	    NULL SD Z PCT P LAG
}

# --- 1. the course data -----------------------------------------------
MAT="${ECE417_DIR:-}/ECE417_MP5_AV_Data.mat"
if [ -f "$MAT" ] && "$AVANIM" -d "$DB" import mat "$MAT" --name mp5 >/dev/null; then
	header "mp5/train (c0 envelope)"
	s=$(date +%s.%N)
	"$AVANIM" -d "$DB" eval --sync --on mp5/train --json >"$TMP/out" &&
		overall "recorded lips" && overall "recorded, inner-lip area" inner_area
	e=$(date +%s.%N)
	"$AVANIM" -d "$DB" eval --sync --neutral --on mp5/train --json >"$TMP/out" &&
		overall "always neutral"
	for ms in 100 200 300; do
		"$AVANIM" -d "$DB" eval --sync --on mp5/train --shift $ms --json \
		    >"$TMP/out" && overall "recorded, sound +$ms ms"
	done
	"$AVANIM" -d "$DB" eval --sync --on mp5/validate --json >"$TMP/out" &&
		overall "mp5/validate recorded"
	awk -v s="$s" -v e="$e" 'BEGIN { printf "one eval --sync on mp5/train: %.2f s\n", e - s }'
	# Which envelope the recorded lips follow best: the same frames with
	# their c0 replaced by the log, or the linear, RMS amplitude of the
	# spectrum their cepstra describe, or its log within the F2 region
	# at 16 or at 8 kHz (bench/envelope-csv.py).
	if "$PY" "$(dirname "$0")/envelope-csv.py" "$MAT" "$TMP"; then
		for e in log-rms lin-rms band-0.1-0.275 band-0.2-0.55; do
			"$AVANIM" -d "$DB" import csv --audio "$TMP/$e.csv" \
			    --visual "$TMP/visual.csv" --name "env/$e" \
			    --silence "$(cat "$TMP/silence.txt")" >/dev/null &&
			    "$AVANIM" -d "$DB" eval --sync --on "env/$e" --json \
			    >"$TMP/out" && overall "recorded, envelope $e"
		done
	fi
else
	echo "1. skipped: the ECE417 data is not at ${ECE417_DIR:-(unset)}"
fi
echo

# --- 2. LibriVox sentences --------------------------------------------
LV=/usr/share/pocketsphinx/test/data/librivox
if [ ! -f "$LV/transcription" ]; then
	echo "2, 3. skipped: pocketsphinx-testdata is not installed"
	exit 0
fi
sed 's/^<s> //; s/ <\/s>.*//' "$LV/transcription" >"$TMP/text"
wavs=""
while read -r id; do wavs="$wavs $LV/$id.wav"; done <"$LV/fileids"
# shellcheck disable=SC2086
if ! "$AVANIM" -d "$DB" import wav $wavs --name lv/text --track phonetic \
    --text-file "$TMP/text" >/dev/null 2>"$TMP/err" ||
    ! "$AVANIM" -d "$DB" import wav $wavs --name lv/sound --track phonetic \
    >/dev/null 2>>"$TMP/err"; then
	echo "2. skipped: cannot import the LibriVox sentences: $(head -1 "$TMP/err")"
	exit 0
fi
have_demo=0
if "$AVANIM" -d "$DB" demo -o "$TMP/demo" >"$TMP/demo.log" 2>&1 &&
    "$AVANIM" -d "$DB" predict demo --on lv/text -o "$TMP/demo.csv" >/dev/null; then
	have_demo=1
	# the network's track, its frames in a shuffled order (seeded)
	"$PY" -c 'import random, sys
rows = open(sys.argv[1]).read().splitlines()
body = rows[1:]
random.Random(1).shuffle(body)
open(sys.argv[2], "w").write("\n".join(rows[:1] + body) + "\n")' \
	    "$TMP/demo.csv" "$TMP/shuffled.csv"
else
	echo "(the demo could not train: $(tail -1 "$TMP/demo.log"))"
fi
header "LibriVox, 5 sentences (RMS)"
"$AVANIM" -d "$DB" eval --sync lv/text --on lv/text --json >"$TMP/out" &&
	overall "phonetic with --text" &&
	overall "  inner-lip area" inner_area
"$AVANIM" -d "$DB" eval --sync lv/sound --on lv/text --json >"$TMP/out" &&
	overall "phonetic, sound alone" &&
	overall "  inner-lip area" inner_area
if [ $have_demo -eq 1 ]; then
	"$AVANIM" -d "$DB" eval --sync demo --on lv/text --json >"$TMP/out" &&
		overall "demo network" && overall "  inner-lip area" inner_area
	"$AVANIM" -d "$DB" eval --sync --track "$TMP/shuffled.csv" --on lv/text \
	    --json >"$TMP/out" && overall "demo network, shuffled"
fi
"$AVANIM" -d "$DB" eval --sync --neutral --on lv/text --json >"$TMP/out" &&
	overall "always neutral"
echo
# the same tracks ranked, each told from the next by the jackknife
if [ $have_demo -eq 1 ]; then
	"$AVANIM" -d "$DB" compare --sync lv/text lv/sound demo \
	    --track "$TMP/shuffled.csv" --on lv/text
	echo
fi

# --- 2b. the demo's validation digits, whose true track is known -------
# eSpeak NG's speech, its visual track from the phonemes it reports: the
# true track against the phonetic tracks with and without the transcript.
if [ $have_demo -eq 1 ]; then
	digits=$(for r in 1 2; do printf '%s ' one two three four five six \
	    seven eight nine zero; done)
	if "$AVANIM" -d "$DB" import wav "$TMP/demo/validate.wav" --name dv/true \
	    --visual "$TMP/demo/validate.csv" >/dev/null &&
	    "$AVANIM" -d "$DB" import wav "$TMP/demo/validate.wav" --name dv/text \
	    --track phonetic --text "$digits" >/dev/null &&
	    "$AVANIM" -d "$DB" import wav "$TMP/demo/validate.wav" --name dv/sound \
	    --track phonetic >/dev/null; then
		header "demo/validate digits (eSpeak)"
		for s in true text sound; do
			"$AVANIM" -d "$DB" eval --sync dv/$s --on dv/true --json \
			    >"$TMP/out" && overall "dv/$s"
		done
	else
		echo "2b. skipped: cannot import the demo's validation speech"
	fi
	echo
fi

# --- 2c. the 15 other recordings --------------------------------------
# The card names and "go forward" of pocketsphinx-testdata, its spoken
# digits, and the eight channel names of alsa-utils (/usr/share/sounds/
# alsa), as one set: the set avanim-eval(1)'s other figures of the two
# phonetic tracks are on.
PS=/usr/share/pocketsphinx/test/data
AS=/usr/share/sounds/alsa
if [ -f "$PS/goforward.raw" ] && [ -f "$PS/tidigits/dhd.2934z.raw" ] &&
    [ -f "$AS/Front_Center.wav" ] && command -v sox >/dev/null 2>&1; then
	sox -t raw -r 16000 -e signed -b 16 -c 1 "$PS/goforward.raw" "$TMP/goforward.wav"
	sox -t raw -r 16000 -e signed -b 16 -c 1 "$PS/tidigits/dhd.2934z.raw" "$TMP/dhd.wav"
	: >"$TMP/o.text"
	o=""
	while read -r id; do
		o="$o $PS/cards/$id.wav"
		grep "($id)\$" "$PS/cards/cards.transcription" |
		    sed 's/<s> *//; s/ *<\/s>.*//' >>"$TMP/o.text"
	done <"$PS/cards/cards.fileids"
	o="$o $TMP/goforward.wav $TMP/dhd.wav"
	printf 'go forward ten meters\ntwo nine three four zero\n' >>"$TMP/o.text"
	for c in Front_Center Front_Left Front_Right Rear_Center Rear_Left \
	    Rear_Right Side_Left Side_Right; do
		o="$o $AS/$c.wav"
		echo "$c" | tr '_' ' ' | tr 'A-Z' 'a-z' >>"$TMP/o.text"
	done
	# shellcheck disable=SC2086
	if "$AVANIM" -d "$DB" import wav $o --name o/text --track phonetic \
	    --text-file "$TMP/o.text" >/dev/null 2>"$TMP/err" &&
	    "$AVANIM" -d "$DB" import wav $o --name o/sound --track phonetic \
	    >/dev/null 2>>"$TMP/err"; then
		header "15 other recordings (RMS)"
		for s in text sound; do
			"$AVANIM" -d "$DB" eval --sync o/$s --on o/text --json \
			    >"$TMP/out" && overall "o/$s"
		done
		"$AVANIM" -d "$DB" compare --sync o/sound o/text --on o/text
	else
		echo "2c. skipped: cannot import the 15 recordings: $(head -1 "$TMP/err")"
	fi
else
	echo "2c. skipped: needs pocketsphinx-testdata, alsa-utils and sox"
fi
echo

# --- 3. 16 kHz WAV against an 8 kHz MP3 copy --------------------------
if ! command -v ffmpeg >/dev/null; then
	echo "3. skipped: no ffmpeg to make the MP3 copies"
	exit 0
fi
printf '%-44s %8s %8s %8s %8s\n' "sentence (WAV's phonetic track)" WAV MP3 DIFF "NULL SD"
k=0
while read -r id; do
	k=$((k + 1))
	ffmpeg -loglevel error -y -i "$LV/$id.wav" -ar 8000 -ac 1 -b:a 32k \
	    "$TMP/$k.mp3" </dev/null || continue
	"$AVANIM" -d "$DB" import wav "$LV/$id.wav" --name "w$k" --track phonetic \
	    >/dev/null 2>&1 || continue
	"$AVANIM" -d "$DB" import wav "$TMP/$k.mp3" --name "m$k" >/dev/null 2>&1 ||
		{ echo "$id: cannot import the MP3 copy"; continue; }
	"$AVANIM" -d "$DB" eval --sync "w$k" --on "w$k" --json >"$TMP/w.json" &&
	"$AVANIM" -d "$DB" eval --sync "w$k" --on "m$k" --json >"$TMP/m.json" &&
	"$PY" -c 'import json, sys
w = json.load(open(sys.argv[1]))["overall"]
m = json.load(open(sys.argv[2]))["overall"]
print("%-44s %8.3f %8.3f %8.3f %8.3f" % (sys.argv[3], w["coherence"],
    m["coherence"], m["coherence"] - w["coherence"], w["null"]["sd"]))' \
	    "$TMP/w.json" "$TMP/m.json" "$id"
done <"$LV/fileids"
exit 0
