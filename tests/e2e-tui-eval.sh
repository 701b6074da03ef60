#!/bin/sh
# The workbench's Evaluate screen at 80x24: e on a run measures it on a
# set it did not see in training (its split's test set), says so, and
# asks when the run saw every set; errors worse than predicting neutral
# are drawn as bad (red), and only a run that beats neutral as good; a
# run that cannot be measured says why in the body.
. "$top_srcdir/tests/lib.sh"
need_course

course_store
av split mp5/train --train 0-59 --valid 60-69 --test 70-79 --name hs
expect_rc 0 "split the training set"
av segment hs/test --labels 1234567890
expect_rc 0 "label the test set"
av train --train hs/train --valid hs/valid --algo ridge --name good
expect_rc 0 "train a ridge run on the split"
# (the inputs of the former default, whose two epochs leave rows worse
# than neutral; training is deterministic for its seed)
av train --train hs/train --valid hs/valid --hidden 3 --epochs 2 --committee 1 --deltas h1 --center-inputs none --name weak
expect_rc 0 "train a barely trained run on the split"
av train --train mp5/train --valid mp5/validate --algo ridge --name whole
expect_rc 0 "train a run on the whole training set"

. "$top_srcdir/tests/tui-lib.sh"
tui_start "\"$AVANIM\" -d \"$DB\" tui"
wait_for 'mp5/train' "the workbench is up"
keys 2
wait_for '^ whole +done ' "Runs lists the runs"
keys g e
wait_for 'run <good> +on set <hs/test>' "e measures good on its split's test set"
wait_for 'a set the run did not see in training' "and says the run did not see it"
keys 2 G e
wait_for 'whole saw every set with a visual track: choose one' "for a run that saw every set it asks"
wait_for 'a set the run saw in training: its error is not honest' "and the heading says so"
# hs/test was split from mp5/train, which whole trained on.
keys l
settle
screen | grep -q 'on set <hs/test>' && screen | grep -q 'a set the run saw in training' &&
	pass "a set split from the run's training set counts as seen" ||
	{ fail "hs/test for whole:"; screen | sed -n 3,4p; }

# weak: rows whose error is above neutral's are red (31), the others not.
keys 2 g j e
wait_for 'run <weak> +on set <hs/test>' "e measures weak on hs/test"
wait_for '^ all +[0-9]+ ' "the table is drawn"
$T capture-pane -p -e >"$TMP/colour"
screen >"$TMP/plain"
awk 'NR == FNR { if ($1 ~ /^([0-9]|all)$/ && $NF ~ /^[0-9]+\.[0-9]+$/) { all[FNR] = $(NF - 1); neu[FNR] = $NF }; next }
	(FNR in all) {
		# The ALL figure is the last but one on the row.
		line = $0; i = 0
		while ((j = index(substr(line, i + 1), all[FNR])) > 0) { last = i + j; i += j }
		pre = substr($0, 1, last - 1)
		red = (pre ~ /\033\[31m *$/)
		worse = (all[FNR] + 0 > neu[FNR] + 0)
		n++; if (worse) w++
		if (red != worse) { print "row " FNR ": all " all[FNR] " neutral " neu[FNR] " red " red; bad = 1 }
	}
	END { print n " rows, " w " worse" > "/dev/stderr"; exit bad || w == 0 || n < 11 }' \
    "$TMP/plain" "$TMP/colour" 2>"$TMP/counts" &&
	pass "red exactly where the error is above neutral's ($(cat "$TMP/counts"))" ||
	{ fail "colours: $(cat "$TMP/counts")"; sed -n 5,17p "$TMP/plain"; }

# s stores the evaluation in the background; with the store's file size
# limited to 512 bytes from here on (as a full disk would), eval fails:
# its whole line goes at the bottom of the body, above the status line,
# and the table stays whole above it.
if command -v prlimit >/dev/null 2>&1 &&
    tuipid=$(pgrep -P "$($T display -p '#{pane_pid}')" -x avanim) &&
    prlimit --pid "$tuipid" --fsize=512:; then
	keys s
	wait_for '^eval: .*disk I/O error' "the failed eval's line is in the status line"
	screen >"$TMP/failed"
	body=$(sed '$d' "$TMP/failed" | tail -n 4 | sed 's/^ //; s/ *$//' | tr '\n' ' ')
	case "$body" in
	*"eval: $DB: "*"disk I/O error"*) pass "and whole in the body" ;;
	*) fail "the failed eval's line is not in the body:"; sed 's/^/  | /' "$TMP/failed" ;;
	esac
	grep -qE '^ 9 +[0-9]+ ' "$TMP/failed" && grep -qE '^ neutral +[0-9]+ ' "$TMP/failed" &&
		pass "the table is whole above it" ||
		{ fail "the table:"; sed 's/^/  | /' "$TMP/failed"; }
	prlimit --pid "$tuipid" --fsize=unlimited:
else
	echo "# prlimit cannot limit the workbench here: the failed eval is not tried"
fi

# A run that cannot be measured (stopped in its first networks): the
# reason, whole, in the body where the table would be, not only in the
# status line that the next message replaces; one without weights at
# all says it has none rather than measuring another run in silence.
"$AVANIM" -d "$DB" train --train hs/train --valid hs/valid --algo lm \
    --epochs 100000 --goal 0 --name busy >/dev/null 2>&1 &
busy=$!
n=0
while [ $n -lt 300 ]; do
	av show busy
	[ "$rc" -eq 0 ] && [ "$(awk '$1 == "epochs" { print $2 + 0 }' "$TMP/out")" -ge 2 ] 2>/dev/null && break
	sleep 0.1
	n=$((n + 1))
done
kill -TERM $busy 2>/dev/null
wait $busy
keys 2
wait_for '^ busy +stopped ' "Runs lists the stopped run"
keys G e
wait_for '^ run busy was stopped before network [0-9]+ of [0-9]+ trained; it has no usable weights|^busy has no weights to measure yet: ' \
    "Evaluate says why it cannot measure the run"
keys q
wait_exit "q quits"
finish
