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
