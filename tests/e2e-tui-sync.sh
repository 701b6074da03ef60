#!/bin/sh
# The workbench's Evaluate screen gives the run's sync score on the set's
# sound, the figures eval --sync gives.
. "$top_srcdir/tests/lib.sh"
need_course
PY=${PYTHON3_SYSTEM:-/usr/bin/python3}
[ -x "$PY" ] || skip "no python3 at $PY"

course_store
av train --train mp5/train --valid mp5/validate --algo ridge --name good
expect_rc 0 "train a ridge run"
av eval --sync good --on mp5/validate --json
expect_rc 0 "eval --sync the run"
want=$("$PY" -c 'import json, sys
o = json.load(open(sys.argv[1]))["overall"]
print("good %.2f \\(null %.2f, pct %.0f\\)" % (o["coherence"], o["null"]["mean"],
    o["percentile"]))' "$TMP/out")

. "$top_srcdir/tests/tui-lib.sh"
tui_start "\"$AVANIM\" -d \"$DB\" tui"
wait_for 'mp5/train' "the workbench is up"
keys 2
wait_for '^ good +done ' "Runs lists the run"
keys e
wait_for 'run <good> +on set <mp5/validate>' "e measures good"
wait_for "^ sync of h2 with the sound: $want lag [-+][0-9]+ ms" \
    "the sync line gives what eval --sync gives ($want)"
keys q
finish
