#!/bin/sh
# eval --sync and compare --sync on a recording made here: bursts of
# buzz of random lengths over quiet noise, and lip tracks made from the
# same schedule (open while it buzzes), from another schedule, and
# never open. The score, its null, the lag and its self-test (--shift),
# storing and showing it, and refusals.
. "$top_srcdir/tests/lib.sh"
PY=${PYTHON3_SYSTEM:-/usr/bin/python3}
[ -x "$PY" ] || skip "no python3 at $PY"

# The recording (40 s, 16 kHz, burst_take) and three tracks at 30 fps:
# in time with it, from another schedule, and in time but opening 5
# frames early (the mouth leading by 167 ms).
burst_take "$TMP/take.wav" 40 "$TMP/same.csv" 1 0 "$TMP/other.csv" 2 0 \
    "$TMP/lead.csv" 1 5 || skip "cannot make the recording"

av init
av import wav "$TMP/take.wav" --name take
expect_rc 0 "import the recording"
av show take
frames=$(sed -n 's/^frames *\([0-9]*\) at.*/\1/p' "$TMP/out")
# the tracks have 1200 frames: cut or pad to the set's
for f in same other lead; do
	"$PY" -c 'import sys
rows = open(sys.argv[1]).read().splitlines()
n = int(sys.argv[2])
body = (rows[1:] + ["0,0,0"] * n)[:n]
open(sys.argv[1], "w").write("\n".join(rows[:1] + body) + "\n")' "$TMP/$f.csv" "$frames"
done

# json FIELD: a field of the overall score of the JSON in $TMP/out.
overall() {
	"$PY" -c 'import json, sys
v = json.load(open(sys.argv[1]))["overall"]
for k in sys.argv[2].split("."):
    v = v[k]
print(v)' "$TMP/out" "$1"
}

av eval --sync --track "$TMP/same.csv" --on take --json
expect_rc 0 "eval --sync a track in time with the sound"
pct=$(overall percentile) p=$(overall p) coh=$(overall coherence)
z_same=$(overall z)
lag_same=$(overall lag_ms)
awk -v x="$pct" 'BEGIN { exit !(x > 99) }' &&
	pass "in time: percentile $pct of its null" ||
	fail "in time: percentile $pct, expected above 99"
awk -v x="$p" 'BEGIN { exit !(x < 0.01) }' && pass "in time: p $p" ||
	fail "in time: p $p"
awk -v x="$lag_same" 'BEGIN { exit !(x > -34 && x < 34) }' &&
	pass "in time: lag $lag_same ms, within a frame of 0" ||
	fail "in time: lag $lag_same ms"
"$PY" -c 'import json, sys
d = json.load(open(sys.argv[1]))
o = d["overall"]
lo, hi = o["interval95"]
sys.exit(not (0 <= lo < o["coherence"] < hi <= 1 and
    all(u["interval95"] == [None, None] for u in d["utterances"])))' "$TMP/out" &&
	pass "the overall coherence has its interval, the utterances none" ||
	fail "interval95: $(head -c 400 "$TMP/out")"

av eval --sync --track "$TMP/other.csv" --on take --json
expect_rc 0 "eval --sync a track of another schedule"
pct=$(overall percentile) coh2=$(overall coherence)
awk -v x="$pct" 'BEGIN { exit !(x > 5 && x < 95) }' &&
	pass "another schedule: at the null (percentile $pct)" ||
	fail "another schedule: percentile $pct, expected at the null"
awk -v a="$coh" -v b="$coh2" 'BEGIN { exit !(a > b + 0.2) }' &&
	pass "in time scores above another schedule ($coh > $coh2)" ||
	fail "coherence in time $coh, another schedule $coh2"

av eval --sync --track "$TMP/lead.csv" --on take --json
lag=$(overall lag_ms)
awk -v x="$lag" -v b="$lag_same" 'BEGIN { d = x - b - 166.7; exit !(d > -33.4 && d < 33.4) }' &&
	pass "a mouth 5 frames early: lag $lag ms (positive: the mouth leads)" ||
	fail "a mouth 5 frames early: lag $lag ms, expected about +167"

# The self-test: the sound delayed by 100, 200, 300 ms moves the lag by
# as much, within one frame.
for ms in 100 200 300; do
	av eval --sync --track "$TMP/same.csv" --on take --shift $ms --json
	expect_rc 0 "eval --sync --shift $ms"
	lag=$(overall lag_ms)
	awk -v x="$lag" -v b="$lag_same" -v ms="$ms" 'BEGIN { d = x - b - ms; exit !(d > -33.4 && d < 33.4) }' &&
		pass "--shift $ms: the lag moves from $lag_same to $lag ms" ||
		fail "--shift $ms: the lag moved from $lag_same to $lag ms"
done

av eval --sync --neutral --on take --json
expect_rc 0 "eval --sync --neutral"
[ "$(overall percentile)" = 50.0 ] && [ "$(overall p)" = 1.0 ] &&
	pass "always-neutral: at the null (percentile 50, p 1)" ||
	fail "always-neutral: percentile $(overall percentile), p $(overall p)"

# Stored, listed and shown: the sync scores in a table of their own,
# what each row scored and a self-test's delay in the TRACK column (the
# JSON's track and shift_ms), then its score.
av list evals
expect_out '^eval-1 +file:same\.csv +take ' "list shows the file a sync score scored"
expect_out '^eval-4 +file:same\.csv\+100ms +take ' "and a self-test's delay"
expect_out '^eval-7 +neutral +take ' "and the neutral track"
expect_out '^EVAL +TRACK +SET +FRAMES +COH +Z +P +LAG$' \
    "the sync scores' table has their columns"
expect_narrow "list evals"
grep -q 'RMSE' "$TMP/out" &&
	fail "a store of sync scores alone lists no RMSE table: $(head -c 300 "$TMP/out")" ||
	pass "a store of sync scores alone lists their table alone"
want=$(printf '%.3f %.2f' "$coh" "$z_same")
row=$(awk '$1 == "eval-1" { print $5, $6 }' "$TMP/out")
[ "$row" = "$want" ] &&
	pass "eval-1's row gives the coherence and z eval --sync --json gave ($row)" ||
	fail "eval-1's row: coherence and z '$row', eval --sync --json gave '$want'"
expect_out '^eval-7 +neutral +take +[0-9]+ +0\.000 +0\.00 +1\.0000 +-$' \
    "the neutral track's row: coherence 0, z 0, p 1, no lag"
# Each row as show prints the score: the same digits.
cp "$TMP/out" "$TMP/list"
for id in $(awk '$1 ~ /^eval-/ { sub(/^eval-/, "", $1); print $1 }' "$TMP/list"); do
	av show "eval-$id"
	shown=$(sed -n -e 's/^coherence  *\([^ ]*\) .*/\1/p' \
	    -e 's/^score  *z \([^,]*\), percentile [^,]*, p \(.*\)$/\1 \2/p' \
	    -e 's/^lag  *\([^ ]*\) .*/\1/p' "$TMP/out" | tr '\n' ' ')
	row=$(awk -v e="eval-$id" '$1 == e { print $5, $6, $7, $8 }' "$TMP/list")
	[ "$row " = "$shown" ] &&
		pass "eval-$id's row gives the score as show does ($row)" ||
		fail "eval-$id's row '$row', show gives '$shown'"
done
av list evals --json
"$PY" -c 'import json, sys
rows = json.load(open(sys.argv[1]))
want = [("file %s/%s.csv" % (sys.argv[2], f), ms) for f, ms in
    (("same", 0), ("other", 0), ("lead", 0), ("same", 100), ("same", 200),
     ("same", 300))] + [("neutral", 0)]
sys.exit([(r["track"], r["shift_ms"]) for r in rows] != want)' "$TMP/out" "$TMP" &&
	pass "list evals --json gives each sync score's track and shift_ms" ||
	fail "list evals --json: $(head -c 600 "$TMP/out")"
# sync: each row's overall figures, as the stored score gives them.
"$PY" -c 'import json, subprocess, sys
rows = json.load(open(sys.argv[1]))
for r in rows:
    o = json.loads(subprocess.run([sys.argv[2], "-d", sys.argv[3], "show",
        r["name"], "--json"], capture_output=True, check=True).stdout)["overall"]
    want = {"coherence": o["coherence"], "z": o["z"], "p": o["p"],
        "lag_ms": o["lag_ms"], "null_mean": o["null"]["mean"]}
    if r.get("sync") != want:
        sys.exit("%s: sync %r, show gives %r" % (r["name"], r.get("sync"), want))
if [r["sync"]["coherence"] for r in rows][0] != float(sys.argv[4]):
    sys.exit("eval-1: coherence %r, eval --sync --json gave %s" %
        (rows[0]["sync"]["coherence"], sys.argv[4]))' \
    "$TMP/out" "$AVANIM" "$DB" "$coh" 2>"$TMP/why" &&
	pass "list evals --json gives each sync score's figures as show and eval --sync --json do" ||
	fail "list evals --json: $(cat "$TMP/why")"
av list evals --json
if command -v jq >/dev/null; then
	jq -r --arg kind list-evals -f "$top_srcdir/tests/json-schema.jq" \
	    "$TMP/out" >"$TMP/bad" 2>&1 && [ ! -s "$TMP/bad" ] &&
		pass "list evals --json with sync scores fits the schema" ||
		fail "list evals --json: $(head -3 "$TMP/bad")"
fi
"$PY" -c 'import json, sys
rows = [r for r in json.load(open(sys.argv[1])) if r["kind"] == "sync"]
sys.exit(not rows or any(v is not None for r in rows for v in r["rmse"].values()))' "$TMP/out" &&
	pass "a sync score lists no RMSE" || fail "sync rows: $(head -c 300 "$TMP/out")"
av eval --sync --track "$TMP/same.csv" --on take
expect_rc 0 "eval --sync, as a table"
id=$(sed -n 's/^eval-\([0-9]*\): sync of .*/\1/p' "$TMP/out")
expect_out '^coherence +0\.[0-9]+' "the table gives the coherence"
expect_out '^interval +0\.[0-9]+ to [01]\.[0-9]+  \(95%, the jackknife over the 2 s segments\)$' \
    "and its interval"
expect_out '^lag +[-+][0-9]+ ms' "and the lag"
av show "eval-$id"
expect_rc 0 "show the sync score"
expect_out '^evaluation +eval-[0-9]+ \(sync\)' "show names its kind"
expect_out "^track +file .*same.csv" "show names the track"
expect_out '^score +z [0-9.]+, percentile 100\.0' "show gives its score against the null"
expect_out '^interval +0\.[0-9]+ to [01]\.[0-9]+ ' "and the interval it was stored with"
av show "eval-$id" --json
"$PY" -c 'import json, sys; d = json.load(open(sys.argv[1])); sys.exit(d["kind"] != "sync")' "$TMP/out" &&
	pass "show --json gives the stored JSON" || fail "show --json: $(head -c 200 "$TMP/out")"

# compare --sync ranks the tracks.
av compare --sync --track "$TMP/other.csv" --track "$TMP/same.csv" --neutral --on take
expect_rc 0 "compare --sync"
# the legends under the table within 80 columns (the table's tracks
# are paths as given)
sed -n '/^Ranked by/,$p' "$TMP/out" >"$TMP/legend"
[ -s "$TMP/legend" ] && expect_narrow "compare --sync's legends" "$TMP/legend" ||
	fail "compare --sync has no legend: $(head -c 600 "$TMP/out")"
first=$(awk '$1 == 1 && $2 != "over" { print $3 }' "$TMP/out")
last=$(awk '$1 == 3 { print $2 }' "$TMP/out")
case $first in *same.csv) pass "compare --sync ranks the track in time first";;
*) fail "compare --sync ranked first: $first: $(cat "$TMP/out")";; esac
[ "$last" = neutral ] && pass "and neutral last" || fail "ranked last: $last"
# and gives each the figures list evals gave its stored score: coherence,
# z, p and lag, the same digits
for t in same:1 other:2 neutral:7; do
	ranked=$(awk -v t="${t%:*}" '$1 ~ /^[1-3]$/ && ($2 == t || $3 ~ "/" t ".csv$") {
	    c = $(NF - 5) == "~" ? $(NF - 6) : $(NF - 5)
	    print c, $(NF - 3), $(NF - 1), $NF }' "$TMP/out")
	row=$(awk -v e="eval-${t#*:}" '$1 == e { print $5, $6, $7, $8 }' "$TMP/list")
	[ -n "$row" ] && [ "$ranked" = "$row" ] &&
		pass "compare --sync gives ${t%:*} as list evals gives eval-${t#*:} ($row)" ||
		fail "compare --sync gives ${t%:*} '$ranked', list evals gives eval-${t#*:} '$row'"
done
# each against the next: the track in time far ahead of the one out of
# it, over the take's utterances
tr '\n' ' ' <"$TMP/out" | grep -Eq 'Each against the next: .* jackknife over the [0-9]+ segments of 2 s' &&
	pass "compare --sync says how the differences are measured" ||
	fail "compare --sync: $(head -c 600 "$TMP/out")"
expect_out '^  1 over 2: \+0\.[0-9]+, \+0\.[0-9]+ to \+[01]\.[0-9]+: apart$'     "the track in time is told apart from the one out of it"
cp "$TMP/same.csv" "$TMP/copy.csv"
av compare --sync --track "$TMP/same.csv" --track "$TMP/copy.csv" --on take
expect_out '^  1 over 2: \+0\.000, \+0\.000 to \+0\.000: not told apart on this sound$'     "a track is not told apart from its copy"
# a track given twice would be ranked against itself: a usage error
# naming it, as compare RUN RUN is
twice() {
	_what=$1 _pat=$2
	shift 2
	av compare --sync "$@" --on take
	expect_rc 2 "compare --sync, $_what"
	[ "$(head -1 "$TMP/err")" = "$_pat" ] && [ ! -s "$TMP/out" ] &&
		pass "compare --sync, $_what: one line says which" ||
		fail "compare --sync, $_what: stderr: $(head -c 300 "$TMP/err")"
}
twice "a file twice" "avanim: compare: track $TMP/same.csv is given twice" \
	--track "$TMP/same.csv" --track "$TMP/other.csv" --track "$TMP/same.csv"
twice "a file twice by two paths" \
	"avanim: compare: track $TMP/../${TMP##*/}/same.csv is given twice" \
	--track "$TMP/same.csv" --track "$TMP/../${TMP##*/}/same.csv"
twice "--neutral twice" "avanim: compare: --neutral is given twice" \
	--neutral --track "$TMP/same.csv" --neutral
twice "a name twice" "avanim: compare: take is named twice" take take
av compare --sync --track "$TMP/same.csv" --track "$TMP/other.csv" --on take --json
"$PY" -c 'import json, sys
d = json.load(open(sys.argv[1]))["sync"]
v = d[0]["vs_next"]
lo, hi = v["interval95"]
sys.exit(not (v["apart"] and 0 < lo <= v["difference"] <= hi and v["se"] > 0
    and v["segments"] > 1 and "vs_next" not in d[1]))' "$TMP/out" &&
	pass "compare --sync --json gives each against the next" ||
	fail "compare --sync --json: $(head -c 600 "$TMP/out")"

# Refusals: one line, the store unchanged.
head -n 100 "$TMP/same.csv" >"$TMP/short.csv"
expect_refused "avanim: eval: .*short.csv: 99 x 3 values, expected $frames frames" \
    "a track of the wrong length" eval --sync --track "$TMP/short.csv" --on take
expect_refused "avanim: eval: .*take has no visual track to score" \
    "a set without a track of its own" eval --sync --on take
expect_refused "avanim: eval: .*" "a track that is no run or set" \
    eval --sync nosuch --on take
expect_refused "avanim: eval: eval-$id is an eval, not a run or a set" \
    "an evaluation named as the track" eval --sync "eval-$id" --on take
# A silent recording, and a sound delayed past its end, move in time
# with nothing: refused, not scored 0 as if the track did not move.
"$PY" -c 'import sys, wave
w = wave.open(sys.argv[1], "wb")
w.setnchannels(1); w.setsampwidth(2); w.setframerate(16000)
w.writeframes(bytes(2 * 16000 * 8))' "$TMP/silent.wav"
av import wav "$TMP/silent.wav" --name silent
expect_rc 0 "import 8 s of digital silence"
expect_refused "avanim: eval: silent: the sound is silent \(its energy envelope is the same in every frame\): no track can be in time with it" \
    "a silent recording" eval --sync --neutral --on silent
test_wav "$TMP/five.wav" 80000 16000
av import wav "$TMP/five.wav" --name five
expect_rc 0 "import 5 s of sound"
expect_refused "avanim: eval: five: the sound delayed by \+10000 ms is the same in every frame \(it is 5\.[0-9]+ s long\): no track can be in time with it" \
    "a sound delayed past its end" eval --sync --neutral --on five --shift 10000
expect_refused "avanim: eval: five: the sound delayed by -6000 ms is the same in every frame" \
    "a sound advanced past its start" eval --sync --neutral --on five --shift -6000
expect_refused "avanim: compare: silent: the sound is silent" \
    "compare --sync on a silent recording" compare --sync --neutral --on silent
# At 10 frames a second no rate above 5 Hz is in the frames: the band
# the score averaged over, and says, ends there.
av import wav "$TMP/five.wav" --name five10 --fps 10
expect_rc 0 "import 5 s of sound at 10 frames a second"
av show five10
"$PY" -c 'import sys
n = int(sys.argv[2])
open(sys.argv[1], "w").write("".join("0,0,%d\n" % (t % 3) for t in range(n)))' \
    "$TMP/ten.csv" "$(sed -n 's/^frames *\([0-9]*\) at.*/\1/p' "$TMP/out")"
av eval --sync --track "$TMP/ten.csv" --on five10
expect_rc 0 "eval --sync at 10 frames a second"
expect_out '^coherence +[0-9.]+  \(h2 with the envelope, 2-5 Hz\)$' \
    "the band it gives ends at 5 Hz, half the frame rate"
av eval --sync --track "$TMP/ten.csv" --on five10 --json
"$PY" -c 'import json, sys
sys.exit(json.load(open(sys.argv[1]))["band_hi_hz"] != 5)' "$TMP/out" &&
	pass "and so does band_hi_hz" || fail "band_hi_hz: $(head -c 300 "$TMP/out")"
av eval --sync --shift abc --track "$TMP/same.csv" --on take
expect_rc 2 "--shift abc is a usage error"
av eval --sync --shift 10001 --track "$TMP/same.csv" --on take
expect_rc 2 "--shift past 10000 ms is a usage error"
av eval --shift 100 run --on take
expect_rc 2 "--shift without --sync is a usage error"
av compare --track "$TMP/same.csv" --on take
expect_rc 2 "compare --track without --sync is a usage error"

# animate --model auto: the phonetic track of the take against the
# finished runs of its front end, by their sync on the take itself.
# Without runs it keeps the phonetic track; the ridge run trained below
# (its prediction follows the bursts) must beat the phonetic track of a
# buzz.
av animate "$TMP/take.wav" -o "$TMP/auto0" --model auto --format cues
nosphinx=
if grep -q "PocketSphinx\|pocketsphinx" "$TMP/err"; then
	nosphinx=$(head -1 "$TMP/err")
else
	expect_rc 0 "animate --model auto without runs"
	expect_out '^model +auto: by sync with the take \(coherence, z\): phonetic [0-9.]+, [-0-9.]+( \(at its null\))?; phonetic (scores best|kept: nothing scores above its null)$' \
	    "without runs it takes the phonetic track and says so"
fi

# A run's score on a set is replaced by its next one, but a self-test
# (--shift) is no score of the run: it is added beside it, and neither
# takes the other's place. A ridge run trained on the take with the
# track in time with it (so its prediction follows the bursts).
av import wav "$TMP/take.wav" --name takev --visual "$TMP/same.csv"
expect_rc 0 "import the take with the track in time with it"
av train --train takev --valid takev --algo ridge --name intime
expect_rc 0 "train a ridge run on it"
# eval_id: the eval-N of the table in $TMP/out.
eval_id() { sed -n 's/^eval-\([0-9]*\): sync of .*/\1/p' "$TMP/out"; }
av eval --sync intime --on take
expect_rc 0 "eval --sync the run"
real=$(eval_id)
av eval --sync intime --on take --shift 200
expect_rc 0 "eval --sync the run with the sound delayed"
shifted=$(eval_id)
[ -n "$shifted" ] && [ "$shifted" != "$real" ] && ! grep -q "replaces" "$TMP/out" &&
	pass "the self-test is added (eval-$shifted), the run's score (eval-$real) kept" ||
	fail "the self-test replaced eval-$real: $(head -1 "$TMP/out")"
av show "eval-$real"
expect_out '^sound +take.s energy envelope at 30 frames a second$' \
    "the run's score is still the one without the delay"
av eval --sync intime --on take
[ "$(eval_id)" = "$real" ] && grep -q "(replaces the earlier score)" "$TMP/out" &&
	pass "scoring the run again replaces its score, not the self-test" ||
	fail "scoring again: $(head -1 "$TMP/out"), the score was eval-$real"
av show "eval-$shifted"
expect_out '^ +delayed \+200 ms \(a self-test\)$' "and the self-test is kept"

# A set's track, the neutral track and the set's own track are replaced
# by their next score on the set as a run's is, unless --new; a file's
# track is always added (the file may have changed), and so is a
# self-test, which the next score does not replace.
# nevals: how many evaluations the store holds.
nevals() {
	"$AVANIM" -d "$DB" list evals --json | "$PY" -c 'import json, sys
print(len(json.load(sys.stdin)))'
}
av eval --sync takev --on take
expect_rc 0 "eval --sync another set's track"
set1=$(eval_id) n=$(nevals)
av eval --sync set:takev --on take
[ "$(eval_id)" = "$set1" ] && [ "$(nevals)" = "$n" ] &&
	grep -q "^eval-$set1: sync of set takev on take (replaces the earlier score)$" "$TMP/out" &&
	pass "scoring the set's track again replaces eval-$set1" ||
	fail "the set's track again: $(head -1 "$TMP/out"); $(nevals) evaluations, were $n"
av eval --sync takev --on take --new
set2=$(eval_id)
av eval --sync takev --on take
[ "$set2" != "$set1" ] && [ "$(eval_id)" = "$set2" ] && [ "$(nevals)" = $((n + 1)) ] &&
	pass "--new adds eval-$set2, and the next score replaces that, the newest" ||
	fail "--new gave eval-$set2, then $(head -1 "$TMP/out"); $(nevals) evaluations, were $n"
av eval --sync takev --on take --shift 100
selftest=$(eval_id)
av eval --sync takev --on take
[ "$selftest" != "$set2" ] && [ "$(eval_id)" = "$set2" ] && [ "$(nevals)" = $((n + 2)) ] &&
	pass "a self-test of the set's track is added (eval-$selftest), and the next score replaces eval-$set2, not it" ||
	fail "the self-test eval-$selftest, then $(head -1 "$TMP/out"); $(nevals) evaluations, were $n"
av list evals
expect_out "^eval-$selftest +set:takev\+100ms +take " "the list marks the self-test with its delay"
av eval --sync --neutral --on take
grep -q "^eval-7: sync of neutral on take (replaces the earlier score)$" "$TMP/out" &&
	pass "scoring the neutral track again replaces its score, eval-7" ||
	fail "the neutral track again: $(head -1 "$TMP/out")"
av eval --sync --on takev
own=$(eval_id)
av eval --sync takev --on takev
[ -n "$own" ] && [ "$(eval_id)" = "$own" ] && grep -q "(replaces the earlier score)" "$TMP/out" &&
	pass "the set's own track, named or not, is one track: eval-$own replaced" ||
	fail "the set's own track again: $(head -1 "$TMP/out"), it was eval-$own"
n=$(nevals)
av eval --sync --track "$TMP/same.csv" --on take
file=$(eval_id)
av list evals --json
"$PY" -c 'import json, sys
rows = json.load(open(sys.argv[1]))
same = [r["name"] for r in rows if r["track"] == "file " + sys.argv[2] and
    r["shift_ms"] == 0]
sys.exit(len(rows) != int(sys.argv[3]) + 1 or same[-1] != "eval-" + sys.argv[4]
    or len(same) != 3)' "$TMP/out" "$TMP/same.csv" "$n" "$file" &&
	pass "a file's track is added each time (eval-$file, its third score)" ||
	fail "a file's track again: eval-$file: $(head -c 600 "$TMP/out")"

if [ -n "$nosphinx" ]; then
	echo "animate --model auto: skipped: $nosphinx"
	finish
fi
av animate "$TMP/take.wav" -o "$TMP/auto1" --model auto --format cues --json
expect_rc 0 "animate --model auto with a run"
"$PY" -c 'import json, re, sys
d = json.load(open(sys.argv[1]))
sys.exit(d["model"] != "intime" or not re.search(r"; intime scores best, "
    r"\+0\.\d+ over phonetic \(95% interval \+0\.\d+ to \+[01]\.\d+ over "
    r"\d+ segments: apart\)$", d["model_why"]))' "$TMP/out" &&
	pass "it takes the run that fits the take better, and says by how much" ||
	fail "animate --model auto: $(head -c 600 "$TMP/out")"
# A take with no speech (digital silence, room tone at -65 dBFS) has
# nothing to score the tracks by: the phonetic track, the mouth at
# rest, exit 0 as for any sound with no speech, and the line says so
# rather than that nothing scored above its null.
"$PY" -c 'import random, struct, sys, wave
random.seed(1)
w = wave.open(sys.argv[1], "wb")
w.setnchannels(1); w.setsampwidth(2); w.setframerate(16000)
w.writeframes(b"".join(struct.pack("<h", int(random.gauss(0, 18.4)))
    for _ in range(16000 * 8)))' "$TMP/room.wav"
for t in silent room; do
	av animate "$TMP/$t.wav" -o "$TMP/auto-$t" --model auto --format cues
	expect_rc 0 "animate --model auto on $t.wav, a take with no speech"
	expect_out '^model +auto: phonetic, the mouth at rest, as the take has no speech to score \(no frame above the silence floor\)$' \
	    "$t.wav keeps the phonetic track and says it has no speech"
	# (list exports cuts a long track in its middle: its JSON is whole)
	av list exports --json
	"$PY" -c 'import json, sys
sys.exit(not any(e["path"].endswith(sys.argv[2]) and e["track"] == sys.argv[3]
                 for e in json.load(open(sys.argv[1]))))' "$TMP/out" \
	    "/auto-$t/cues.json" "phonetic track of $TMP/$t.wav" &&
		pass "its export names the track" ||
		fail "its export's track: $(grep -F "/auto-$t/" "$TMP/out")"
done
# A run whose weights are damaged stops the pick, naming it: a pick
# made without it could be another.
if command -v sqlite3 >/dev/null 2>&1; then
	sqlite3 "$DB" "UPDATE blob SET data = CAST(zeroblob(length(data)) AS
	    BLOB) WHERE id = (SELECT weights_blob FROM run WHERE name = 'intime')" ||
		fail "cannot damage the run's weights"
	expect_refused "avanim: animate: .*run 'intime': the weights are damaged" \
	    "a damaged run" animate "$TMP/take.wav" -o "$TMP/auto2" --model auto \
	    --format cues
else
	skip_part "a damaged run: the sqlite3 program is missing"
fi
finish
