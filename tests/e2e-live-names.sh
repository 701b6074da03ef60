#!/bin/sh
# avanim live as a first-time user names the sound: an ALSA device given
# as a file (hw:1,0 as arecord -l shows it, default, pulse) is refused
# saying how to give it, with --pace or without and in the workbench's
# Live screen, while a file whose name has a ':' is still a file; a
# device ALSA does not have is refused saying where the names are. No
# store, no sound card: --phones runs without either, and the device is
# opened before the recogniser.
. "$top_srcdir/tests/lib.sh"

for dev in hw:1,0 plughw:CARD=PCH,DEV=0 default pulse; do
	av live --phones --input "$dev" --pace --out json
	expect_rc 2 "--input $dev --pace (a device, no such file)"
	grep -q "^avanim: live: $dev: no such file (an ALSA device is named alsa:$dev)$" \
		"$TMP/err" && pass "--input $dev: says to give alsa:$dev" ||
		fail "--input $dev: $(head -c 300 "$TMP/err")"
done
av live --phones --input default --out json
expect_rc 2 "--input default without --pace"
grep -q "^avanim: live: default: no such file (an ALSA device is named alsa:default)$" \
	"$TMP/err" && pass "--input default without --pace: says to give alsa:default" ||
	fail "--input default without --pace: $(head -c 300 "$TMP/err")"

# Both mappings, or neither: bad usage saying which.
av live --phones --model r1 --input - --out json </dev/null
expect_rc 2 "--model and --phones"
head -1 "$TMP/err" | grep -q '^avanim: live: --model and --phones: give one of them, not both$' &&
	pass "--model and --phones: says to give one" ||
	fail "--model and --phones: $(head -1 "$TMP/err")"
av live --input - --out json </dev/null
expect_rc 2 "neither --model nor --phones"
head -1 "$TMP/err" | grep -q '^avanim: live: give --model RUN or --phones$' &&
	pass "neither: says to give one" || fail "neither: $(head -1 "$TMP/err")"

# A lookahead the bound does not fit: the line says what would, the bound
# it needs or the lookahead the bound leaves (at 44.1 kHz less what the
# recogniser's resampler holds).
av live --phones --input - --raw 16000,s16,1 --lookahead 90 --out json </dev/null
expect_rc 1 "--lookahead 90 under the default bound"
expect_err_line '^avanim: live: --phones: 90 ms of sound past each frame, 20 ms for the recogniser and the pieces of sound are over --max-latency 100 ms \(allow --max-latency 110 or more, or give --lookahead 80 or less\)$' \
	"--lookahead 90: says what would fit"
av live --phones --input - --raw 16000,s16,1 --max-latency 10 --out json </dev/null
expect_rc 1 "--max-latency 10"
expect_err_line '\(allow --max-latency 20 or more\)$' \
	"--max-latency 10: says the bound that would fit"
if [ -f /usr/share/pocketsphinx/model/en-us/en-us/mdef ]; then
	av live --phones --input - --raw 44100,s16,2 --lookahead 70 --out json </dev/null
	expect_rc 1 "--lookahead 70 from 44.1 kHz"
	la=$(sed -n 's/.*, \([0-9]*\) ms in the resampler from 44100 Hz are over --max-latency 100 ms (allow --max-latency \([0-9]*\) or more, or give --lookahead \([0-9]*\) or less)$/\1 \2 \3/p' "$TMP/err")
	set -- $la
	[ $# -eq 3 ] && [ "$2" -ge $((90 + $1 - 1)) ] && [ "$2" -le $((90 + $1 + 1)) ] &&
		[ "$3" -ge $((80 - $1 - 1)) ] && [ "$3" -le $((80 - $1 + 1)) ] &&
		pass "from 44.1 kHz: the bound and the lookahead that fit, the resampler's $1 ms counted" ||
		fail "from 44.1 kHz: $(cat "$TMP/err")"
	# the lookahead it says fits is taken
	if [ $# -eq 3 ]; then
		head -c 8820 /dev/zero >"$TMP/z.raw"
		av live --phones --input - --raw 44100,s16,2 --lookahead "$3" \
			--out json <"$TMP/z.raw"
		expect_rc 0 "--lookahead $3 from 44.1 kHz, as the line said"
	fi
else
	skip_part "pocketsphinx-en-us is not installed (the 44.1 kHz bound)"
fi

# A file named with a ':' that is there is a file (here not sound).
printf 'not sound' >"$TMP/take:1.wav"
av live --phones --input "$TMP/take:1.wav" --pace --out json
expect_rc 1 "a file with a ':' in its name that is not sound"
grep -q "alsa:" "$TMP/err" && fail "a file taken for a device: $(cat "$TMP/err")" ||
	pass "a file with a ':' in its name is read as a file"
# A missing file that names no device: as before.
av live --phones --input "$TMP/talk.wav" --pace --out json
expect_rc 1 "a missing file"
expect_err_line "talk.wav: No such file or directory" "a missing file: one line"

# The workbench's Live screen: the same refusal for the input typed.
if command -v tmux >/dev/null 2>&1; then
	av init
	. "$top_srcdir/tests/tui-lib.sh"
	tui_start "\"$AVANIM\" -d \"$DB\" tui"
	wait_for '7 Live' "the workbench is up"
	keys 7
	wait_for '^Run \(none' "7 opens Live"
	keys p i Escape i
	keys -l "hw:1,0"
	keys Enter
	wait_for "input hw:1,0 " "the input is typed as hw:1,0"
	keys s
	wait_for '^hw:1,0: no such file \(an ALSA device is named alsa:hw:1,0\)' \
		"Live: hw:1,0 typed as the input says to name it alsa:hw:1,0"
	keys q q
else
	skip_part "tmux is not installed (the workbench's part)"
fi

# A device ALSA does not know (its configuration of the test's own: no
# card here either way).
printf '' >"$TMP/asound.conf"
ALSA_CONFIG_PATH="/usr/share/alsa/alsa.conf:$TMP/asound.conf" \
	av live --phones --input alsa:nosuchdevice --out json
if grep -q "built without ALSA\|libasound2" "$TMP/err"; then
	skip_part "avanim was built without ALSA or libasound is missing"
else
	expect_rc 1 "an unknown ALSA device"
	expect_err_line "^avanim: live: alsa:nosuchdevice: cannot open it for capture: no such device \('arecord -L' lists the devices there are\)$" \
		"an unknown device: one line naming it and where the names are"
fi
finish
