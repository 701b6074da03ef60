#!/bin/sh
# The workbench's Live screen at 80x24: the run chosen on Runs, the input
# a WAV file of eSpeak NG speech fed at its pace. Before the take the
# face is at rest; while the speech plays two captures of the mouth
# differ from each other and from the silence before it; after the
# sound ends the mouth is the one of that silence again, and the end
# says the latency. x stops a take; a run that looks too far ahead is
# refused in one line; the sound card's path plays from ALSA capture of
# a file PCM of the test's own (no sound card needed); p plays the take
# on the phones recognised, with no run. The input typed after i is
# the path alone.
. "$top_srcdir/tests/lib.sh"

need_tools espeak-ng sox
PY=${PYTHON3_SYSTEM:-/usr/bin/python3}
command -v "$PY" >/dev/null 2>&1 || PY=
sox() { command sox -R "$@"; }

# A small run for live use, made as e2e-live makes its run: causal
# features without context, 67 ms of lookahead; and one that looks 333 ms
# ahead, over the bound of 100.
av init
espeak-ng -w "$TMP/tr.wav" "she sells sea shells by the sea shore. peter \
piper picked a peck of pickled peppers."
espeak-ng -w "$TMP/va.wav" "how much wood would a woodchuck chuck"
for s in tr va; do
	av import wav "$TMP/$s.wav" --name $s --track phonetic --cmn causal \
		--context 0
	expect_rc 0 "import $s, causal"
done
av train --train tr --valid va --lookahead 67 --committee 2 --hidden 5 \
	--epochs 60 --name r67
expect_rc 0 "train --lookahead 67"
av train --train tr --valid va --lookahead 333 --committee 1 --hidden 2 \
	--epochs 5 --name r333
expect_rc 0 "train --lookahead 333"
# The take: 1 s of silence, the sentence, 1.5 s of silence.
espeak-ng -w "$TMP/te.wav" "the quick brown fox jumps over the lazy dog"
sox "$TMP/te.wav" "$TMP/take.wav" pad 1 1.5
len=$(soxi -D "$TMP/take.wav" 2>/dev/null || echo 0)

# ALSA without a sound card: a file PCM whose capture reads the raw
# speech (its output goes to the null PCM), as e2e-live uses it.
sox "$TMP/take.wav" -r 16000 -b 16 -e signed -c 1 -t raw "$TMP/take.raw"
cat >"$TMP/asound.conf" <<EOF
pcm.avanimtest {
	type file
	slave.pcm "null"
	file "/dev/null"
	infile "$TMP/take.raw"
	format "raw"
}
EOF
alsa=""
[ -f /usr/share/alsa/alsa.conf ] &&
	alsa="ALSA_CONFIG_PATH=/usr/share/alsa/alsa.conf:$TMP/asound.conf"

. "$top_srcdir/tests/tui-lib.sh"
tui_start "$alsa \"$AVANIM\" -d \"$DB\" tui"
wait_for 'tr ' "the workbench is up"

# capture: the pane now: the mouth rows into $TMP/mouth (the picture,
# rows 6 to 21, their colours with them; a reset at the start of a row
# is the row above's), the take's time into $now ("" when none shows).
esc=$(printf '\033')
capture() {
	$T capture-pane -p -e >"$TMP/cap"
	sed -n '6,21p' "$TMP/cap" | sed "s/^$esc\[0m//" >"$TMP/mouth"
	now=$(grep -Eo '[0-9]+\.[0-9]+ s  latency' "$TMP/cap" |
		grep -Eo '^[0-9]+\.[0-9]+' | head -1)
}

keys 7
wait_for '^Run \(none' "7 opens Live; no run is chosen yet"
keys s
wait_for 'no run chosen' "s without a run says to choose one"

# The refusal: one line naming the lookahead and the bound.
keys 2
wait_for '^ r333 ' "Runs lists r333"
keys / r333 Enter
keys v
wait_for '^Run r333 ' "v opens Live on r333"
# The input typed after i is the file's path alone: the sound card it
# reads at first is no text to erase.
keys i
keys -l "$TMP/take.wav"
keys Enter
wait_for "input $TMP/take.wav   face" "the input is the file typed after i"
keys s
wait_for '^run r333 looks [0-9]+ ms ahead' \
	"a run that looks too far ahead is refused"
screen | sed -n '4,5p' | tr -d '\n' | grep -Eq '^run r333 looks 333 ms ahead .*over --max-latency 100 ms *$' &&
	pass "the reason names the lookahead and the bound" ||
	fail "the reason: $(screen | sed -n '4,5p')"
[ "$(screen | grep -c '^ *run r333 looks')" -eq 2 ] &&
	pass "the refusal is one line (in the body and the status line)" ||
	fail "the refusal is not one line"

# The take on r67.
keys 2
keys / Escape
wait_for '^ r67 ' "Runs lists r67 again"
keys / r67 Enter
keys v
wait_for '^Run r67 ' "v opens Live on r67"
capture
cp "$TMP/mouth" "$TMP/rest"
grep -q '▀' "$TMP/rest" && pass "the face at rest shows before the take" ||
	fail "no picture before the take"
keys s
# Captures until the end of the take: the first in the silence before
# the speech (under 0.9 s), the first in it (1.2 to 2.6 s) and a later
# one there that differs, then the last frame once it has ended.
rm -f "$TMP/silence" "$TMP/speech1" "$TMP/speech2"
until=$(($(date +%s) + 60))
while [ "$(date +%s)" -lt $until ]; do
	capture
	if grep -q 'the sound ended after' "$TMP/cap"; then
		break
	fi
	[ -n "$now" ] || { sleep 0.02; continue; }
	phase=$(awk -v t="$now" 'BEGIN { p = ""; if (t < 0.9) p = "silence"; else if (t >= 1.2 && t < 2.6) p = "speech"; print p }')
	case $phase in
	silence)
		[ -f "$TMP/silence" ] || cp "$TMP/mouth" "$TMP/silence" ;;
	speech)
		if [ ! -f "$TMP/speech1" ]; then
			cp "$TMP/mouth" "$TMP/speech1"
		elif ! cmp -s "$TMP/mouth" "$TMP/speech1"; then
			cp "$TMP/mouth" "$TMP/speech2"
		fi ;;
	esac
	sleep 0.02
done
wait_for 'the sound ended after [0-9]+ frames.*latency median [0-9.]+ ms' \
	"the end of the sound says the frames and the latency"
wavframes=$(screen | grep -Eo 'the sound ended after [0-9]+ frames' | grep -Eo '[0-9]+' | head -1)
capture
cp "$TMP/mouth" "$TMP/after"
for k in silence speech1 speech2; do
	[ -f "$TMP/$k" ] && pass "a capture of the view for $k" ||
		fail "no capture of the view for $k"
done
if [ -f "$TMP/speech2" ]; then
	pass "the mouth moves while the speech plays (two captures differ)"
	cmp -s "$TMP/silence" "$TMP/speech1" &&
		fail "the speech shows the mouth of the silence" ||
		pass "the speech is not the mouth of the silence"
fi
cmp -s "$TMP/silence" "$TMP/after" &&
	pass "after the sound ends the mouth is the silence's again" ||
	fail "not the silence's mouth after the sound"
grep -Eq 'level [#.]+ +-?[0-9]+ dB  cue [A-HX]' "$TMP/cap" &&
	pass "the level meter and the cue show" || fail "no level or cue line"
grep -Eq 'latency +[0-9.]+ ms  dropped [0-9]+' "$TMP/cap" &&
	pass "the latency and the dropped frames show" ||
	fail "no latency line"

# x stops a take mid-way.
keys s
wait_for 'playing: x stops' "s starts again"
wait_for ' (0\.[5-9][0-9]|[1-9]\.[0-9]+) s  latency.*  x stops$' "half a second plays"
keys x
wait_for 'stopped after [0-9]+ frames' "x stops the take"
frames=$(screen | grep -Eo 'stopped after [0-9]+ frames' | grep -Eo '[0-9]+' | head -1)
all=$(awk -v l="$len" 'BEGIN { printf "%d", l * 30 }')
[ -n "$frames" ] && [ "$frames" -lt "$all" ] &&
	pass "stopped before the end ($frames of $all frames)" ||
	fail "stopped after '$frames' of $all frames"

# The sound card's path: ALSA capture from the file PCM, stopped with x.
if [ -n "$alsa" ]; then
	keys i Escape i alsa:avanimtest Enter
	wait_for '^Run r67 +input alsa:avanimtest ' "the input is the ALSA device"
	keys s
	wait_for ' (0\.[5-9][0-9]|[1-9]\.[0-9]+) s  latency.*  x stops$|built without ALSA|libasound2' \
		"ALSA capture plays"
	if screen | grep -q 'built without ALSA\|libasound2'; then
		screen | grep -q 'libasound2' &&
			pass "without libasound, the input names the package" ||
			fail "no package named"
	else
		screen | grep -q 'avanimtest.*x stops' &&
			pass "the status names the device" ||
			fail "the device is not named: $(screen | sed -n 23p)"
		keys x
		wait_for 'stopped after [0-9]+ frames' "x stops the ALSA take"
	fi
fi
# The mouth to a VMC receiver too (o, n for VRM 1.0's names) while the
# screen draws it: a bundle a frame, the frames live --out vmc sends for
# the same sound, byte for byte; the end's status line counts them sent
# and none refused. With no receiver listening the take goes on, the
# refusals counted; a host that cannot be resolved: the whole line,
# before any sound; o with nothing typed: no receiver.
if [ -n "$PY" ]; then
	. "$top_srcdir/tests/vmc-recv.sh"
	keys i Escape i
	keys -l "$TMP/take.wav"
	keys Enter
	wait_for "input $TMP/take.wav" "the input is the file again"
	recv_start tui
	keys o
	wait_for 'VMC receiver too, HOST\[:PORT\]' "o asks for the VMC receiver"
	keys -l "127.0.0.1:$PORT"
	keys Enter
	wait_for "takes go to the VMC receiver 127.0.0.1:$PORT too, as vrm0" \
		"the receiver is taken"
	keys n
	wait_for 'the blendshapes sent: vrm1' "n: VRM 1.0's names"
	wait_for "the mouth goes to the VMC receiver 127.0.0.1:$PORT too, as vrm1" \
		"the screen says where the mouth goes"
	keys s
	wait_for 'the sound ended after [0-9]+ frames' "the take to the receiver plays"
	recv_stop
	frames=$(screen | grep -Eo 'the sound ended after [0-9]+ frames' | grep -Eo '[0-9]+' | head -1)
	screen | tail -1 | grep -Eq "^r67: $frames sent to 127\.0\.0\.1:$PORT as vrm1, 0 refused; the sound ended" &&
		pass "the status line counts the frames sent and none refused" ||
		fail "the status line: $(screen | tail -1)"
	screen | tr -d '\n' | grep -q "$frames sent to 127.0.0.1:$PORT as vrm1, 0 refused" &&
		pass "and so does the end in the body" ||
		fail "the end in the body: $(screen | sed -n '2,6p')"
	grep -c . "$TMP/tui.osc" >"$TMP/n.osc"
	[ "$(cat "$TMP/n.osc")" = "$frames" ] &&
		pass "a bundle a frame reached the receiver ($frames)" ||
		fail "$(cat "$TMP/n.osc") bundles for $frames frames"
	tuiport=$PORT
	recv_start cli
	av live --model r67 --input "$TMP/take.wav" --pace --out vmc \
		--to "127.0.0.1:$PORT" --vmc-names vrm1
	expect_rc 0 "live --model r67 --out vmc --vmc-names vrm1, the same sound"
	recv_stop
	[ -s "$TMP/cli.osc" ] && cmp -s "$TMP/tui.osc" "$TMP/cli.osc" &&
		pass "the Live screen sends what live --out vmc sends" ||
		fail "the bundles differ from live --out vmc's: $(wc -l <"$TMP/tui.osc") and $(wc -l <"$TMP/cli.osc") bundles, $(cmp "$TMP/tui.osc" "$TMP/cli.osc" 2>&1)"
	# no one listens on the port now
	keys s
	wait_for ' (0\.[5-9][0-9]|[1-9]\.[0-9]+) s  latency.*  x stops$' \
		"a take with no receiver listening plays"
	keys x
	wait_for "stopped after [0-9]+ frames" "x stops it"
	screen | tail -1 | grep -Eq "^r67: [0-9]+ sent to 127\.0\.0\.1:$tuiport as vrm1, [1-9][0-9]* refused \(is a receiver" &&
		pass "the status line counts the refusals" ||
		fail "the status line: $(screen | tail -1)"
	# live's line for it, said as the receiver's
	av live --model r67 --input "$TMP/take.wav" --pace --out vmc \
		--to nosuch.invalid:39539
	expect_rc 1 "live --to a host that cannot be resolved"
	want=$(sed -n 's/^avanim: live: --to /the VMC receiver /p' "$TMP/err")
	keys o Escape o
	keys -l "nosuch.invalid:39539"
	keys Enter
	wait_for "the mouth goes to the VMC receiver nosuch.invalid:39539 too" \
		"the receiver is taken (resolved when a take starts)"
	keys s
	wait_for '^the VMC receiver nosuch\.invalid:39539: the host nosuch\.invalid' \
		"a host that cannot be resolved is refused"
	screen | sed -n '5,6p' | tr '\n' ' ' | sed 's/  */ /g' >"$TMP/body"
	[ -n "$want" ] && grep -qF "$(echo "$want" | sed 's/  */ /g')" "$TMP/body" &&
		pass "its line in full in the body, as live says it" ||
		fail "the refusal: $(cat "$TMP/body"), live's: $want"
	keys o Escape
	wait_for 'takes go to no VMC receiver' "o and Esc: no receiver"
	wait_gone 'the mouth goes to the VMC receiver' "the screen says no more of it"
fi
# An M4A (a phone's voice memo), read through ffmpeg as live --input
# reads it: the take plays to its end, as many frames as the WAV's; one
# cut short: live's line, in full in the body.
if command -v ffmpeg >/dev/null 2>&1; then
	ffmpeg -nostdin -v error -i "$TMP/take.wav" -c:a aac -b:a 96k \
		"$TMP/take.m4a" || fail "ffmpeg cannot make an M4A"
	size=$(wc -c <"$TMP/take.m4a")
	head -c $((size / 2)) "$TMP/take.m4a" >"$TMP/cut.m4a"
	keys i Escape i
	keys -l "$TMP/take.m4a"
	keys Enter
	wait_for "input $TMP/take.m4a" "the input is the M4A"
	keys s
	wait_for 'the sound ended after [0-9]+ frames' "the M4A plays to its end"
	frames=$(screen | grep -Eo 'the sound ended after [0-9]+ frames' | grep -Eo '[0-9]+' | head -1)
	[ -n "$frames" ] && [ -n "$wavframes" ] &&
		[ $((frames - wavframes)) -le 2 ] && [ $((wavframes - frames)) -le 2 ] &&
		pass "the M4A made the WAV's frames ($frames, $wavframes)" ||
		fail "the M4A made '$frames' frames, the WAV '$wavframes'"
	av live --model r67 --input "$TMP/cut.m4a" --pace --out none
	expect_rc 1 "live --input a cut M4A"
	want=$(sed -n 's/^avanim: live: //p' "$TMP/err" | head -1)
	keys i Escape i
	keys -l "$TMP/cut.m4a"
	keys Enter
	wait_for "input $TMP/cut.m4a" "the input is the cut M4A"
	keys s
	wait_for "^$TMP/cut.m4a: " "the cut M4A is refused"
	screen | sed -n '4,8p' | grep -v '▀' | tr '\n' ' ' | sed 's/  */ /g' >"$TMP/body"
	[ -n "$want" ] && grep -qF "$(echo "$want" | sed 's/  */ /g')" "$TMP/body" &&
		pass "its line in full in the body, as live says it ($want)" ||
		fail "the refusal: $(cat "$TMP/body"), live's: $want"
fi
# No run: p switches to the phones PocketSphinx recognises.
keys i Escape i
keys -l "$TMP/take.wav"
keys Enter
keys p
wait_for '^Phones \(PocketSphinx\) +input ' "p switches Live to the phones"
keys s
wait_for 'the sound ended after [0-9]+ frames' \
	"a take on the phones plays to its end"
screen | sed -n '4,5p' | tr -d '\n' | grep -q 'lookahead 80 ms' &&
	pass "at the default lookahead, 80 ms" ||
	fail "the end line: $(screen | sed -n '4,5p')"
frames=$(screen | grep -Eo 'the sound ended after [0-9]+ frames' | grep -Eo '[0-9]+' | head -1)
all=$(awk -v l="$len" 'BEGIN { printf "%d", l * 30 }')
[ -n "$frames" ] && [ $((frames - all)) -le 1 ] && [ $((all - frames)) -le 1 ] &&
	pass "the phones take made a frame a video frame ($frames)" ||
	fail "the phones take made '$frames' frames of $all"
keys p
wait_for '^Run r67 ' "p goes back to the run"
keys q
keys q
wait_exit "the workbench quits"
finish
