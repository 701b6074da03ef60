#!/bin/sh
# sweep, sweep --emit through GNU parallel, and merge, on the course-shaped
# data the tests make: a small grid cross-validated in parallel processes
# on one store; the emitted commands write shards that merge brings back;
# a shard whose set is other data is refused with the store unchanged.
. "$top_srcdir/tests/lib.sh"
need_course

av init
av import mat "$MAT" --name c
av segment c/train --labels 1234567890
expect_rc 0 "the course data is imported and labelled"
# small and quick: 2 configurations, ridge beside them
small="--epochs 15 --committee 1 --check-every 1 --patience 5"

cvs() { "$AVANIM" -d "$DB" list 2>/dev/null | grep -c '^eval-[0-9]* *cv'; }

before=$(cvs)
av sweep --on c/train --grid 'noise=0,0.5 hidden=3' $small --jobs 2
expect_rc 0 "sweep --jobs 2"
expect_out '^ *1  noise=(0|0\.5) hidden=3 ' "the leaderboard ranks the configurations"
expect_out '^ *2  noise=(0|0\.5) hidden=3 ' "both configurations are on it"
expect_out 'ridge regression +[0-9.]+ +[0-9.]+ +[0-9.]+' "ridge regression is beside them"
expect_out 'neutral \(always 0\) +[0-9.]+' "and the neutral mouth"
if grep -q ' $' "$TMP/out"; then fail "lines of the leaderboard end in spaces: $(grep -n ' $' "$TMP/out" | head -3)"
else pass "no line of the leaderboard ends in spaces (ridge and neutral have no VS RIDGE)"; fi
expect_out '^best h2: noise=' "the best of each dimension is named"
after=$(cvs)
if [ "$after" -eq $((before + 3)) ]; then
	pass "each configuration and ridge are stored as a cv evaluation"
else
	fail "cv evaluations before $before, after $after (3 expected more)"
fi
[ ! -s "$TMP/err" ] && pass "off a terminal, nothing on stderr" ||
	fail "stderr: $(head -c 300 "$TMP/err")"
# on a terminal (script(1) gives one), a bar counts the cross-validations
# finished, each one as it finishes
if command -v script >/dev/null 2>&1; then
	script -qec "'$AVANIM' -d '$DB' sweep --on c/train --grid 'hidden=3,4' $small" \
		/dev/null >"$TMP/tty" 2>&1 </dev/null
	counts=$(tr '\r' '\n' <"$TMP/tty" |
		sed -n 's/^sweep  *\[[#.]*\]  *[0-9]*% \([0-9]\/3\).*/\1/p' | sort -u | tr '\n' ' ')
	[ "$counts" = "0/3 1/3 2/3 3/3 " ] && grep -aq 'sweep on c/train: 2 configurations' "$TMP/tty" &&
		pass "the bar counts 0/3 to 3/3, then the leaderboard" ||
		fail "bar counts '$counts': $(tr '\r' '\n' <"$TMP/tty" | head -c 400)"
else
	echo "script(1) is not installed: not checking the bar"
fi
# the leaderboard's figures are the stored evaluations'
w1=$(awk '$1 == "1" { print $4 }' "$TMP/out")
if "$AVANIM" -d "$DB" list | grep '^eval-[0-9]* *cv' | awk '{ print $6 }' |
    grep -qx "$w1"; then
	pass "the leader's w RMSE $w1 is a stored evaluation's"
else
	fail "the leader's w RMSE $w1 is no stored evaluation's"
fi

# bad grids are usage errors that run nothing
av sweep --on c/train --grid 'colour=red'
expect_rc 2 "an option that is not a training option"
av sweep --on c/train --grid 'noise=-1'
expect_rc 2 "a value the option refuses"
# an option that would do nothing is refused, not ignored
av sweep --on c/train --grid 'hidden=3' --shards "$TMP/nowhere"
expect_rc 2 "--shards without --emit"
[ "$(head -1 "$TMP/err")" = "avanim: sweep: --shards goes with --emit" ] &&
	pass "it says --shards goes with --emit" || fail "stderr: $(head -c 300 "$TMP/err")"
av sweep --on c/train --grid 'hidden=3' --emit --jobs 2
expect_rc 2 "--jobs with --emit"
[ "$(head -1 "$TMP/err")" = "avanim: sweep: --jobs runs the cross-validations here; with --emit, give parallel its -j instead" ] &&
	pass "it says where -j goes instead" || fail "stderr: $(head -c 300 "$TMP/err")"

# what no configuration can run on is said once, before any runs: a
# missing set, one without a visual track, utterances that are not the
# repetitions
before=$(cvs)
for on in "nosuch:no set named 'nosuch'" \
    "c/test:c/test has no visual track to measure against" \
    "c/train --reps 7:c/train: 80 utterances do not make 7 repetitions of the same length (see --reps)"; do
	av sweep --on ${on%%:*} --grid 'hidden=3,4' $small --jobs 2
	expect_rc 1 "a sweep on ${on%%:*}"
	[ "$(cat "$TMP/err")" = "avanim: sweep: ${on#*:}" ] && [ ! -s "$TMP/out" ] &&
		pass "it says why once, with no leaderboard" ||
		fail "stdout: $(head -c 200 "$TMP/out") stderr: $(head -c 400 "$TMP/err")"
done
[ "$(cvs)" = "$before" ] && pass "and nothing ran" || fail "$(cvs) cross-validations, $before before"
# cross-validations that fail say why once, in the sweep's words
av sweep --on c/train --grid 'algo=lm' $small --hidden 500 --context 0 --deltas none
expect_rc 1 "a sweep whose cross-validations fail"
grep -Eq '^avanim: sweep: algo=lm: cv: fold 1 \(repetition 1 held out\): Levenberg-Marquardt would need' "$TMP/err" &&
	pass "each failure names its configuration and the cross-validation's reason" ||
	fail "no failure names its configuration: $(head -c 400 "$TMP/err")"
if grep -q 'avanim: .*avanim: ' "$TMP/err"; then
	fail "a message says avanim twice: $(grep 'avanim: .*avanim: ' "$TMP/err" | head -1)"
else
	pass "no message says avanim twice"
fi
# a configuration cv would refuse as bad usage is refused before any
# runs, in one line naming it
before=$(cvs)
av sweep --on c/train --grid 'smooth=1,3 lookahead=33' --center-inputs w $small
expect_rc 2 "a sweep whose configuration is bad usage for cv"
[ "$(head -1 "$TMP/err")" = "avanim: sweep: smooth=1 lookahead=33: --center-inputs uses the whole repetition, which --lookahead cannot wait for: import the set with --cmn causal instead" ] &&
	pass "it is one line naming the configuration" ||
	fail "stderr: $(head -c 400 "$TMP/err")"
[ "$(cvs)" = "$before" ] && pass "and nothing ran" || fail "$(cvs) cross-validations, $before before"

# a signal stops a sweep: its running cross-validations stop with it,
# their temporary files (in TMPDIR) go, nothing is stored, and it says
# so in one line, exit 1
if command -v pgrep >/dev/null; then
	mkdir "$TMP/sweeptmp"
	before=$(cvs)
	TMPDIR="$TMP/sweeptmp" "$AVANIM" -d "$DB" sweep --on c/train \
	    --grid 'hidden=3,4,5,6' --epochs 100000 --patience 100000 \
	    --committee 1 --jobs 2 >"$TMP/out" 2>"$TMP/err" &
	spid=$!
	i=0
	while [ "$(pgrep -P $spid | wc -l)" -lt 2 ] && [ $i -lt 600 ]; do
		sleep 0.1
		i=$((i + 1))
	done
	kids=$(pgrep -P $spid | tr '\n' ' ')
	[ -n "$kids" ] && [ "$(ls -A "$TMP/sweeptmp" | wc -l)" -eq 4 ] &&
		pass "the sweep runs two cross-validations, their output in TMPDIR" ||
		fail "children '$kids', TMPDIR holds: $(ls -A "$TMP/sweeptmp" | tr '\n' ' ')"
	kill -TERM $spid
	# A sweep that does not stop is a failure, not a hang: 2 minutes.
	i=0
	while kill -0 $spid 2>/dev/null && [ $i -lt 1200 ]; do
		sleep 0.1
		i=$((i + 1))
	done
	if kill -0 $spid 2>/dev/null; then
		fail "the sweep still runs 2 minutes after SIGTERM"
		kill -9 $kids $spid 2>/dev/null
	fi
	wait $spid
	rc=$?
	expect_rc 1 "a sweep stopped by SIGTERM"
	expect_err_line '^avanim: sweep: stopped by a signal: 0 of 5 cross-validations done \(stored\)$' \
	    "it says it was stopped, and how far it came"
	alive=""
	for k in $kids; do
		kill -0 "$k" 2>/dev/null && alive="$alive $k"
	done
	[ -z "$alive" ] && pass "its cross-validations are gone with it" ||
		{ fail "still running:$alive"; kill -9 $alive 2>/dev/null; }
	[ -z "$(ls -A "$TMP/sweeptmp")" ] && pass "and their temporary files" ||
		fail "left in TMPDIR: $(ls -A "$TMP/sweeptmp" | tr '\n' ' ')"
	[ "$(cvs)" -eq "$before" ] && pass "nothing is stored" ||
		fail "cv evaluations before $before, after $(cvs)"
else
	echo "pgrep (procps) is not installed: not checking a stopped sweep"
fi

# --emit: one line a configuration and one for ridge, run by GNU parallel
command -v parallel >/dev/null || skip "GNU parallel is not installed"
cd "$TMP" || exit 1
av sweep --on c/train --grid 'noise=0,1' $small --emit --shards "$TMP/shards"
expect_rc 0 "sweep --emit"
cp "$TMP/out" "$TMP/commands"
n=$(wc -l <"$TMP/commands")
[ "$n" -eq 3 ] && pass "3 commands emitted" || fail "$n commands emitted, 3 expected"
store_dump "$TMP/before-parallel"
PATH="$(dirname "$AVANIM"):$PATH" parallel -j2 <"$TMP/commands" >"$TMP/par.out" 2>&1
prc=$?
[ "$prc" -eq 0 ] && pass "parallel ran every command" ||
	fail "parallel: exit $prc: $(head -c 400 "$TMP/par.out")"
store_dump "$TMP/after-parallel"
cmp -s "$TMP/before-parallel" "$TMP/after-parallel" &&
	pass "the emitted commands leave the store as it was" ||
	fail "the emitted commands changed the store"
ls "$TMP"/shards/*.db >/dev/null 2>&1 && pass "the shards are written" ||
	fail "no shard in $TMP/shards"
before=$(cvs)
av merge "$TMP"/shards/*.db
expect_rc 0 "merge the shards"
expect_out '3 evaluations, 0 exports added' "merge says what it added"
[ "$(cvs)" -eq $((before + 3)) ] && pass "the store has the shards' evaluations" ||
	fail "cv evaluations $(cvs), expected $((before + 3))"
# show tells the merged configurations apart: each gives its recipe
: >"$TMP/recipes"
for id in $("$AVANIM" -d "$DB" list evals | awk '$2 == "cv" { print $1 }' | tail -3); do
	av show "$id"
	sed -n 's/^config  *//p' "$TMP/out" >>"$TMP/recipes"
done
[ "$(sort -u "$TMP/recipes" | wc -l)" -eq 3 ] && grep -q '"noise": 0,' "$TMP/recipes" &&
	grep -q '"algo": "ridge"' "$TMP/recipes" &&
	pass "show gives each merged cross-validation its own configuration" ||
	fail "the merged cross-validations' configurations: $(head -c 600 "$TMP/recipes")"
av merge "$TMP"/shards/*.db
expect_rc 0 "merge the same shards again"
expect_out '0 evaluations, 0 exports added; 3 already here' "nothing is added twice"

# a shard whose c/train is other data
awk 'BEGIN { srand(5); for (t = 0; t < 200; t++) { s = "";
	for (c = 0; c < 60; c++) s = s (c ? "," : "") sprintf("%.3f", rand());
	print s } }' >"$TMP/a.csv"
awk 'BEGIN { srand(6); for (t = 0; t < 200; t++)
	printf "%.3f,%.3f,%.3f\n", rand(), rand(), rand() }' >"$TMP/v.csv"
"$AVANIM" -d "$TMP/other.db" init >/dev/null &&
"$AVANIM" -d "$TMP/other.db" import csv --audio "$TMP/a.csv" \
    --visual "$TMP/v.csv" --name c/train >/dev/null ||
	fail "a store of other data cannot be made"
expect_refused "^avanim: merge: .*other\.db: set c/train differs from the store's" \
    "a shard of other data" merge "$TMP"/shards/ridge.db "$TMP/other.db"
finish
