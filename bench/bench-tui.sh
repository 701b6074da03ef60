#!/bin/sh
# The workbench's answer time: from tmux send-keys to the changed screen
# (polled with capture-pane, whose own cost is included), idle and while a
# run trains in another process; and the frame rate Preview keeps while
# playing. Prints a table; never fails.
: "${AVANIM:?run through make bench}"
command -v tmux >/dev/null 2>&1 || { echo "tmux is not installed: skipped"; exit 0; }
MAT="${ECE417_DIR:-}/ECE417_MP5_AV_Data.mat"
[ -f "$MAT" ] || { echo "the ECE417 data is missing: skipped"; exit 0; }
TMP=$(mktemp -d "${TMPDIR:-/tmp}/avanim-bench.XXXXXX")
SOCK="avanim-bench-$$"
T="tmux -L $SOCK -f /dev/null"
trap '$T kill-server 2>/dev/null; [ -n "${trainer:-}" ] && kill "$trainer" 2>/dev/null; rm -rf "$TMP"' EXIT
DB="$TMP/b.db"
"$AVANIM" -d "$DB" init >/dev/null
"$AVANIM" -d "$DB" import mat "$MAT" --name mp5 >/dev/null
"$AVANIM" -d "$DB" import face --image "$ECE417_DIR/mouth.png" \
	--mesh "$ECE417_DIR/mesh.txt" --name mouth >/dev/null
$T new-session -d -x 80 -y 24 "env TERM=tmux-256color $AVANIM -d $DB tui"
now_ms() { date +%s%3N; }
n=0
until $T capture-pane -p | grep -q 'SET *FRAMES' || [ $n -gt 100 ]; do sleep 0.05; n=$((n + 1)); done

# press KEY PATTERN: ms from send-keys until the screen matches PATTERN.
press() {
	t0=$(now_ms)
	$T send-keys "$1"
	k=0
	until $T capture-pane -p | grep -Eq -- "$2" || [ $k -gt 2000 ]; do k=$((k + 1)); done
	echo $(($(now_ms) - t0))
}
# series LABEL: 20 presses switching Data and Runs; min, median, max.
series() {
	: >"$TMP/times"
	for i in 1 2 3 4 5 6 7 8 9 10; do
		press 2 'RUN +STATUS|No runs yet' >>"$TMP/times"
		press 1 'SET +FRAMES' >>"$TMP/times"
	done
	sort -n "$TMP/times" | awk -v label="$1" '{ v[NR] = $1 }
	    END { printf "%-34s %6d %8d %6d\n", label, v[1], v[int((NR + 1) / 2)], v[NR] }'
}
# The cost of one capture-pane, to read the figures against.
t0=$(now_ms); for i in 1 2 3 4 5 6 7 8 9 10; do $T capture-pane -p >/dev/null; done
cap=$(( ($(now_ms) - t0) / 10 ))

printf "%-34s %6s %8s %6s\n" "key to changed screen (ms)" "min" "median" "max"
series "idle"
if "$AVANIM" help train >/dev/null 2>&1; then
	# Validating on the training set, so that it does not stop early.
	"$AVANIM" -d "$DB" train --train mp5/train --valid mp5/train \
		--epochs 100000 --name bench >/dev/null 2>&1 &
	trainer=$!
	sleep 1
	series "while a run trains"
	"$AVANIM" -d "$DB" list runs | awk '$1 == "bench" { print "(the run was " $2 " after the presses)" }'
	kill "$trainer" 2>/dev/null
	wait "$trainer" 2>/dev/null
	trainer=
else
	echo "(no train command in this build: no figure while training)"
fi
echo "one capture-pane costs about ${cap} ms, included above"

# Preview: frames shown in 3 s of playing the 30 fps track.
press 4 'frame 0 of' >/dev/null
press s 'own track on mp5/train' >/dev/null
$T send-keys ' '
sleep 3
$T send-keys ' '
f=$($T capture-pane -p | sed -n 's/.*frame \([0-9]*\) of.*/\1/p' | head -1)
echo "Preview: frame ${f:-?} after 3 s of playing at 30 fps (90 expected)"
$T send-keys q
exit 0
