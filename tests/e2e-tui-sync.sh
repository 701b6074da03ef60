#!/bin/sh
# The workbench's Evaluate screen gives the run's sync score on the set's
# sound, the figures eval --sync gives (coherence, its null's mean, z,
# the lag); with a second run beside it, its
# score under the first's (both in 80 columns), and the first told from
# the second as compare --sync tells them; a long run name is cut to
# keep the numbers whole.
. "$top_srcdir/tests/lib.sh"
need_course
PY=${PYTHON3_SYSTEM:-/usr/bin/python3}
[ -x "$PY" ] || skip "no python3 at $PY"

course_store
av train --train mp5/train --valid mp5/validate --algo ridge --name good
expect_rc 0 "train a ridge run"
av train --train mp5/train --valid mp5/validate --algo ridge --lambda 100000 \
    --name stiff
expect_rc 0 "train a second, stiffer one"
av compare --sync good stiff --on mp5/validate --json
expect_rc 0 "compare --sync the two"
# good less stiff, from whichever compare ranked first
want_diff=$("$PY" -c 'import json, sys
d = json.load(open(sys.argv[1]))["sync"]
v = d[0]["vs_next"]
s = 1 if d[0]["track"] == "run good" else -1
lo, hi = sorted((s * v["interval95"][0], s * v["interval95"][1]))
print("sync, good less stiff: %+.3f, %+.3f to %+.3f: %s" % (s * v["difference"],
    lo, hi, "apart" if v["apart"] else "not told apart"))' "$TMP/out" |
    sed 's/[+.]/\\&/g')
# stiff's own score, as compare --sync gives it
want_stiff=$("$PY" -c 'import json, sys
d = [t for t in json.load(open(sys.argv[1]))["sync"] if t["track"] == "run stiff"]
o = d[0]["overall"]
print("stiff %.2f \\(null %.2f, z %.1f\\)" % (o["coherence"], o["null"]["mean"],
    o["z"]))' "$TMP/out")
av eval --sync good --on mp5/validate --json
expect_rc 0 "eval --sync the run"
want=$("$PY" -c 'import json, sys
o = json.load(open(sys.argv[1]))["overall"]
print("good %.2f \\(null %.2f, z %.1f\\)" % (o["coherence"], o["null"]["mean"],
    o["z"]))' "$TMP/out")

. "$top_srcdir/tests/tui-lib.sh"
tui_start "\"$AVANIM\" -d \"$DB\" tui"
wait_for 'mp5/train' "the workbench is up"
keys 2
wait_for '^ good +done ' "Runs lists the run"
keys e
wait_for 'run <good> +on set <mp5/validate>' "e measures good"
wait_for "^ sync of h2 with the sound: $want lag [-+][0-9]+ ms" \
    "the sync line gives what eval --sync gives ($want)"
keys j l
wait_for 'beside <stiff>' "stiff beside it"
wait_for "^ +$want_stiff lag [-+][0-9]+ ms *\$" \
    "stiff's sync, on a line of its own at 80 columns ($want_stiff)"
wait_for "^ $want_diff\$" "the line under it tells them apart as compare --sync does"

# A run of a long name: the name is cut, never the numbers after it.
av train --train mp5/train --valid mp5/validate --algo ridge \
    --name ridge-with-a-rather-long-name
expect_rc 0 "train a run of a long name"
keys 2
wait_for '^ ridge-with-a-… +done ' "Runs lists it"
keys G e
wait_for '^ sync of h2 with the sound: ridge-with-a-r[a-z-]*… [0-9.]+ \(null [0-9.]+, z [-0-9.]+\) lag [-+][0-9]+ ms *$' \
    "its sync line ends in the lag, whole, at 80 columns"
# (the run saw every set: the focus is on the set, as the screen asks)
keys j l
wait_for 'beside <(good|stiff)>' "a second run beside it"
wait_for '^ sync, ridge-with-a-r[a-z-]*… less (good|stiff): [-+][0-9.]+, [-+][0-9.]+ to [-+][0-9.]+: (apart|not told apart) *$' \
    "the line that tells them apart ends whole"
keys q
finish
