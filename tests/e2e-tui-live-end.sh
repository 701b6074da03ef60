#!/bin/sh
# The end of a take on the workbench's Live screen, said as live's last
# line says it: a take of one frame is "1 frame", of two "2 frames". The
# phones PocketSphinx recognises move the mouth (no run); the input is a
# WAV file of a few ms, fed at its pace.
. "$top_srcdir/tests/lib.sh"

[ -f /usr/share/pocketsphinx/model/en-us/en-us/mdef ] ||
	skip "pocketsphinx-en-us is not installed"
av init
# 16 samples: one frame; 640 (40 ms): two, as e2e-live-short counts them
test_wav "$TMP/one.wav" 16 16000
test_wav "$TMP/two.wav" 640 16000

. "$top_srcdir/tests/tui-lib.sh"
tui_start "\"$AVANIM\" -d \"$DB\" tui"
wait_for 'Data' "the workbench is up"
keys 7
wait_for '^Run \(none' "7 opens Live"
keys p
wait_for '^Phones \(PocketSphinx\)' "p: the phones move the mouth"
# take FILE: a take of FILE, once the input says it
take() {
	keys i C-u
	keys -l "$TMP/$1"
	keys Enter
	wait_for "input $TMP/$1   face" "the input is $1"
	keys s
}
take two.wav
wait_for 'the sound ended after 2 frames \(' "two frames: 2 frames"
take one.wav
wait_for 'the sound ended after 1 frames? \(' "the take of one.wav ends"
screen >"$TMP/end"
grep -q 'the sound ended after 1 frame (' "$TMP/end" &&
	pass "one frame: 1 frame, not 1 frames" ||
	{ fail "the end of one.wav:"; sed 's/^/  | /' "$TMP/end"; }
keys q
wait_exit "q quits"
finish
