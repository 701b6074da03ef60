#!/bin/sh
# The workbench's lists and forms as a new user meets them.
# The Runs list at 80 and at 120 columns: every column under its heading,
# ALGO never running into HIDDEN (cut in its own column at 80, whole at
# 120), and EPOCHS, TIME and STARTED whole. A run's training curve has
# its x axis in epochs; a ridge network, solved in one step, says so
# instead of drawing a dot, and a ridge run shows no epochs, hidden
# units, seed, options of epoch training or axis of epochs. The Data
# list puts the faces under a heading of their own. The Export screen
# writes mouth cues with a shortest hold and no in-betweens, zoomed;
# ARKit's blendshapes (arkit) as render --format arkit writes them,
# without the hold and in-betweens.
. "$top_srcdir/tests/lib.sh"
need_course
PY=${PYTHON3_SYSTEM:-python3}
command -v "$PY" >/dev/null 2>&1 || skip "python3 is needed to read the screen"

course_store
av train --train mp5/train --valid mp5/validate --name mixed --epochs 40
expect_rc 0 "a run of the default's mixed algorithms"
av train --train mp5/train --valid mp5/validate --name ridge --algo ridge
expect_rc 0 "a ridge run"

. "$top_srcdir/tests/tui-lib.sh"
tui_start "\"$AVANIM\" -d \"$DB\" tui"
wait_for 'mp5/train' "the workbench is up"
keys 2
wait_for '^ mixed ' "the Runs list shows the runs"

# check_cols WIDTH: the list's rows against its heading.
check_cols() {
	screen >"$TMP/screen.$1"
	"$PY" - "$TMP/screen.$1" "$1" <<'EOF' >"$TMP/check" 2>&1 &&
import re, sys
lines = open(sys.argv[1]).read().split('\n')
width = int(sys.argv[2])
head = [l for l in lines if re.match(r'^ RUN +STATUS +ALGO +HIDDEN', l)]
assert head, 'no heading'
h = head[0]
rows = [l for l in lines if re.match(r'^ (mixed|ridge) ', l)]
assert len(rows) == 2, rows
x_hidden = h.index('HIDDEN')
x_epochs_end = h.index('EPOCHS') + len('EPOCHS')
x_time_end = h.index('TIME s') + len('TIME s')
start = 'STARTED UTC'
x_start = h.index(start)
for r in rows:
    assert len(r) <= width
    assert r[x_hidden - 1] == ' ', ('ALGO runs into HIDDEN', r)
    hidden = r[x_hidden:].split()[0]
    assert hidden in ('20', '-'), ('HIDDEN', hidden, r)
    epochs = r[:x_epochs_end].split()[-1]
    # ridge is solved at once: it has no epochs
    want = '-' if r.startswith(' ridge ') else r'\d+'
    assert re.fullmatch(want, epochs), ('EPOCHS', epochs, r)
    t = r[:x_time_end].split()[-1]
    assert re.fullmatch(r'\d+\.\d', t), ('TIME', t, r)
    st = r[x_start:].strip()
    want = r'\d\d-\d\d \d\d:\d\d'
    assert re.fullmatch(want, st), ('STARTED', st, r)
    assert '\u2026' not in r[x_hidden:] and '~' not in r[x_hidden:], ('cut', r)
mixed = [r for r in rows if r.startswith(' mixed')][0]
algo = mixed[h.index('ALGO'):x_hidden].strip()
if width >= 120:
    assert algo == 'w=adam,h1=ridge,h2=adam', algo
print('ok')
EOF
	pass "$1 columns: every column under its heading, the numbers and the start whole" ||
		{ fail "$1 columns: $(cat "$TMP/check")"; sed 's/^/  | /' "$TMP/screen.$1"; }
}
check_cols 80
$T resize-window -x 120 -y 40
wait_for 'w=adam,h1=ridge,h2=adam' "the list is redrawn at 120 columns"
check_cols 120

# The first network's curve: its axis ends at its last checked epoch.
av show mixed --json
last=$("$PY" -c 'import json, sys; print(json.load(open(sys.argv[1]))["curves"][0]["epoch"][-1])' "$TMP/out")
click_row '^ mixed '
keys Enter
wait_for 'network 1 of [0-9]+: MSE' "the mixed run's details show its first network's curve"
if screen | grep -Eq "^ +[0-9]+ +$last epoch *\$"; then
	pass "the curve's axis counts epochs, to $last"
else
	fail "the axis does not end at epoch $last:"; screen | sed 's/^/  | /'
fi
keys q
click_row '^ ridge '
keys Enter
wait_for 'solved in one step \(epoch [0-9]+\): train MSE [0-9.e-]+, valid MSE -; no curve' \
	"a ridge network says it was solved in one step"
# What means nothing for ridge (epochs, a best epoch, hidden units, a
# seed, options of training by epochs) is not shown; its lambda is.
screen >"$TMP/ridge"
grep -q '^ ridge, [0-9]* nets *$' "$TMP/ridge" &&
	grep -q '^ solved at once, no epochs; [0-9.]* s, valid MSE ' "$TMP/ridge" &&
	! grep -Eq 'best epoch|seed|=-|epochs=|hidden|by epoch|log axis' "$TMP/ridge" &&
	tr -d '\n' <"$TMP/ridge" | grep -q 'lambda=' &&
	pass "a ridge run's details leave out what ridge has not" ||
	{ fail "a ridge run's details:"; sed 's/^/  | /' "$TMP/ridge"; }
keys q

# The Data list: the faces under a heading of their own.
keys 1
wait_for '^ mouth ' "the Data list shows the face"
screen >"$TMP/data"
"$PY" - "$TMP/data" <<'EOF' >"$TMP/check" 2>&1 &&
import re, sys
lines = open(sys.argv[1]).read().split('\n')
k = [i for i, l in enumerate(lines) if l.startswith(' mouth ')][0]
h = lines[k - 1]
assert re.match(r'^ FACE +SIZE +COLOUR +VERTICES +TRIANGLES +RIG +SOURCE', h), h
r = lines[k]
end = h.index('VERTICES') + len('VERTICES')
assert r[:end].split()[-1] == '33', r
end = h.index('TRIANGLES') + len('TRIANGLES')
assert re.fullmatch(r'\d+', r[:end].split()[-1]), r
assert r[h.index('RIG'):].split()[0] == 'ece417', r
assert r[h.index('COLOUR'):].split()[0] in ('gray', 'RGB'), r
print('ok')
EOF
	pass "the face's row is under a FACE heading, its numbers under theirs" ||
	{ fail "Data list: $(cat "$TMP/check")"; sed 's/^/  | /' "$TMP/data"; }
click_row '^ FACE '
click_row '^ mouth '
keys Enter
wait_for 'n/p vertex  hjkl move' "a click on the face row, past the heading, opens the face"
keys q

# Export: mouth cues with a shortest hold and no in-betweens, zoomed.
keys 4
wait_for 'frame 0 of [0-9]+' "Preview shows a track"
keys x
wait_for 'format +png' "x opens Export"
keys l l l m m b z
wait_for 'cues +shortest hold 3 frames, in-betweens no$' "m and b set the cues' hold and in-betweens"
wait_for 'zoom 2' "z zooms"
keys Enter
wait_for 'done: [0-9]+ frames in .*/cues.json' "the cues are rendered"
dir=$(screen | sed -n 's/^ *output  *\(.*\)  (a folder)$/\1/p' | head -1)
"$PY" - "$TMP/$dir/cues.tsv" <<'EOF' >"$TMP/check" 2>&1 &&
import sys
rows = [l.split('\t') for l in open(sys.argv[1]).read().split('\n') if l]
cues = [(float(a), s) for a, s in rows]
for (t0, s), (t1, _) in zip(cues, cues[1:-1] + [cues[-1]]):
    assert s not in 'GH', s
for k in range(len(cues) - 2):
    t0, s = cues[k]
    t1 = cues[k + 1][0]
    assert s == 'X' or t1 - t0 >= 3 / 30 - 0.006, (k, cues[k], t1)
print('ok')
EOF
	pass "the Export screen's cues hold 3 frames and have no G or H" ||
	fail "cues from Export: $(head -c 300 "$TMP/check")"
wait_for '^ export-[0-9]+ +done +cues ' "the cue export is listed as cues"
# visemes and live2d write each frame's weights: the hold and the
# in-betweens are shown not to apply, and the render goes without them.
keys l l
wait_for 'cues +shortest hold 3 frames, in-betweens no \(not for visemes\)$' \
	"with visemes the hold and in-betweens are shown not to apply"
$T capture-pane -p -e | grep 'shortest hold' >"$TMP/hold"
grep -q '34mcues ' "$TMP/hold" && pass "and drawn dimmed" ||
	fail "the cues row is not dimmed: $(cat -v "$TMP/hold")"
keys m
wait_for 'the hold and in-betweens are for cues, moho and blender, not visemes' \
	"m with visemes says the hold is not for it"
keys m m m
wait_for 'cues +shortest hold 3 frames, in-betweens no \(not for visemes\)$' \
	"the hold is kept for the shape formats"
keys o
n=0
while [ $n -lt 30 ]; do keys BSpace; n=$((n + 1)); done
keys vis Enter
wait_for 'output +vis +\(a folder\)' "the visemes go to vis"
keys Enter
wait_for 'done: [0-9]+ frames in .*/vis/visemes.json' "the visemes are rendered"
[ -s "$TMP/vis/visemes.csv" ] && pass "the visemes are written" ||
	fail "visemes: $(ls "$TMP/vis")"
keys l
wait_for 'cues +shortest hold 3 frames, in-betweens no \(not for live2d\)$' \
	"with live2d the hold and in-betweens are shown not to apply"
keys l
wait_for 'cues +shortest hold 3 frames, in-betweens no$' \
	"blender takes the hold and in-betweens"
$T capture-pane -p -e | grep 'shortest hold' >"$TMP/hold"
! grep -q '34mcues ' "$TMP/hold" && pass "and draws them undimmed" ||
	fail "the cues row is dimmed for blender: $(cat -v "$TMP/hold")"
# arkit, ARKit's blendshapes a frame: the hold and the in-betweens do not
# apply, as for visemes; what it writes is render --format arkit's.
keys l
wait_for 'format .* blender +arkit *$' "arkit is a format of the Export screen"
wait_for 'cues +shortest hold 3 frames, in-betweens no \(not for arkit\)$' \
	"with arkit the hold and in-betweens are shown not to apply"
$T capture-pane -p -e | grep 'shortest hold' >"$TMP/hold"
grep -q '34mcues ' "$TMP/hold" && pass "and drawn dimmed" ||
	fail "the cues row is not dimmed for arkit: $(cat -v "$TMP/hold")"
keys b
wait_for 'the hold and in-betweens are for cues, moho and blender, not arkit' \
	"b with arkit says the in-betweens are not for it"
keys b
wait_for 'cues +shortest hold 3 frames, in-betweens no \(not for arkit\)$' \
	"the in-betweens are kept for the shape formats"
keys o
n=0
while [ $n -lt 30 ]; do keys BSpace; n=$((n + 1)); done
keys ark Enter
wait_for 'output +ark +\(a folder\)' "arkit goes to ark"
keys Enter
wait_for 'done: [0-9]+ frames in .*/ark/arkit.csv' "arkit is rendered"
wait_for '^ export-[0-9]+ +done +arkit ' "the export is listed as arkit"
# the track the screen says: RUN on SET
run=$(screen | sed -n 's/^ *track  *\([^ ]*\) on \([^ ]*\) ([0-9]* frames)$/\1/p')
set=$(screen | sed -n 's/^ *track  *\([^ ]*\) on \([^ ]*\) ([0-9]* frames)$/\2/p')
face=$(screen | sed -n 's/^ *face  *\([^ ]*\)$/\1/p')
av render "$run" --on "$set" --face "$face" -o "$TMP/ark-cli" \
	--format arkit --zoom 2
expect_rc 0 "render $run --on $set --face $face --format arkit"
[ -s "$TMP/ark/arkit.csv" ] && cmp -s "$TMP/ark/arkit.csv" "$TMP/ark-cli/arkit.csv" &&
	pass "the Export screen's arkit.csv is render --format arkit's, byte for byte" ||
	fail "arkit.csv differs from render's: in ark $(ls "$TMP/ark" 2>&1 | head -3 | tr '\n' ' ')"
finish
