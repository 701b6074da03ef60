#!/bin/sh
# avanim live --out json gives each frame the 15 OVRLipSync/OpenXR
# visemes' weights and Live2D's ParamMouthOpenY and ParamMouthForm: on
# every line, weights in [0, 1] summing to 1, the parameters in their
# ranges; and they are what render --format visemes and --format live2d
# write for the same track (the lines' w, h1, h2), frame by frame, with
# the cue as --format cues has it, at animate's scale on the face: the
# drawn mouth without --face, the course mouth, and a mouth fitted at
# half the drawn mouth's size. A LibriVox
# sentence of pocketsphinx-testdata through live --phones, unpaced.
. "$top_srcdir/tests/lib.sh"

LV=/usr/share/pocketsphinx/test/data/librivox
W="$LV/sense_and_sensibility_01_austen_64kb-0880.wav"
[ -f "$W" ] || skip "pocketsphinx-testdata is not installed ($W)"
[ -f /usr/share/pocketsphinx/model/en-us/en-us/mdef ] ||
	skip "pocketsphinx-en-us is not installed"
command -v sox >/dev/null 2>&1 || skip "sox is needed"
PY=${PYTHON3_SYSTEM:-/usr/bin/python3}
command -v "$PY" >/dev/null 2>&1 || skip "python3 is needed to read the lines"
need_course
av init
sox -R "$W" -t raw -e signed -b 16 -c 1 -r 16000 "$TMP/s.raw"
av import face --image "$FACE_IMG" --mesh "$FACE_MESH" --name mouth
expect_rc 0 "import the course mouth"
# corners 76 px apart: the ECE417 mouth's size (cues_face_scale 1), half
# the drawn mouth's (the face's scale 0.5)
"${MKDATA:-$(dirname "$AVANIM")/tests/mkdata}" png 300 200 1 "$TMP/pic.png" || fail "mkdata png"
av import face --image "$TMP/pic.png" --fit 112,100,188,100 --name half
expect_rc 0 "import a face fitted at half the drawn mouth"

# live NAME [--face F]: the JSON lines into $TMP/NAME.json, checked, and
# their track into $TMP/NAME.csv.
live() {
	_n=$1
	shift
	"$AVANIM" -d "$DB" live --phones --input - --raw 16000,s16,1 \
		--out json "$@" <"$TMP/s.raw" >"$TMP/$_n.json" 2>"$TMP/err"
	rc=$?
	expect_rc 0 "live --phones --out json $*"
	"$PY" - "$TMP/$_n.json" "$TMP/$_n.csv" <<'EOF' && pass "$_n: each line whole, 15 weights in [0, 1] summing to 1, Live2D's parameters in range" || fail "$_n: a line's visemes or live2d"
import json, sys
rows = [json.loads(l) for l in open(sys.argv[1])]
assert len(rows) == 90, len(rows)
with open(sys.argv[2], 'w') as f:
    f.write('w,h1,h2\n')
    for r in rows:
        v = r['visemes']
        assert len(v) == 15 and all(0 <= x <= 1 for x in v), v
        assert abs(sum(v) - 1) < 1e-6, sum(v)
        l2 = r['live2d']
        assert sorted(l2) == ['ParamMouthForm', 'ParamMouthOpenY'], l2
        assert 0 <= l2['ParamMouthOpenY'] <= 1, l2
        assert -1 <= l2['ParamMouthForm'] <= 1, l2
        f.write('%r,%r,%r\n' % (r['w'], r['h1'], r['h2']))
assert len({r['visemes'].index(max(r['visemes'])) for r in rows}) >= 4
EOF
}

# offline NAME ARGS...: render NAME's track as visemes, live2d and cues
# (ARGS: the face and scale), and compare with its lines.
offline() {
	_n=$1
	shift
	for fmt in visemes live2d cues; do
		av render --track "$TMP/$_n.csv" "$@" --format $fmt \
			-o "$TMP/$_n-$fmt"
		expect_rc 0 "render $_n's track $* --format $fmt"
	done
	"$PY" - "$TMP/$_n.json" "$TMP/$_n" <<'EOF' && pass "$_n: the visemes, Live2D's parameters and the cue are render's ($*)" || fail "$_n: live and render differ ($*)"
import csv, json, sys
rows = [json.loads(l) for l in open(sys.argv[1])]
d = sys.argv[2]
vis = list(csv.reader(open(d + '-visemes/visemes.csv')))
assert vis[0] == ['frame', 'time', 'sil', 'PP', 'FF', 'TH', 'DD', 'kk', 'CH',
                  'SS', 'nn', 'RR', 'aa', 'E', 'ih', 'oh', 'ou'], vis[0]
vis = vis[1:]
mo = json.load(open(d + '-live2d/mouth.motion3.json'))['Curves']
curve = {}
for c in mo:
    s = c['Segments']
    curve[c['Id']] = [s[1]] + s[4::3]
shapes = [f['shape'] for f in json.load(open(d + '-cues/track.json'))['frames']]
assert len(vis) == len(rows) == len(shapes), (len(vis), len(rows))
# render writes four decimals
tol = 0.5e-4 + 1e-9
for i, r in enumerate(rows):
    off = [float(x) for x in vis[i][2:]]
    bad = max(abs(a - b) for a, b in zip(r['visemes'], off))
    assert bad <= tol, (i, r['visemes'], off)
    for k in ('ParamMouthOpenY', 'ParamMouthForm'):
        assert len(curve[k]) == len(rows), (k, len(curve[k]))
        assert abs(r['live2d'][k] - curve[k][i]) <= tol, (i, k, r['live2d'], curve[k][i])
    assert r['cue'] == shapes[i], (i, r['cue'], shapes[i])
EOF
}

# Without --face: animate's scale on the drawn mouth, twice the ECE417
# mouth's size, as render on a face of the ECE417 mouth's size moved by
# half the track (--scale 0.5).
live plain
offline plain --face half --scale 0.5
# With --face: animate's scale on that face, the cue too.
live mouth --face mouth
offline mouth --face mouth
live half --face half
offline half --face half

# The face is drawn as render draws it, moved by its own scale (0.5
# for half): live's Y4M of the take is render's of its track, byte for
# byte.
"$AVANIM" -d "$DB" live --phones --input - --raw 16000,s16,1 --out y4m \
	--face half <"$TMP/s.raw" >"$TMP/half.y4m" 2>"$TMP/err"
rc=$?
expect_rc 0 "live --out y4m --face half"
av render --track "$TMP/half.csv" --face half --format y4m -o "$TMP/half-y4m"
expect_rc 0 "render half's track --format y4m"
cmp -s "$TMP/half.y4m" "$TMP/half-y4m/video.y4m" &&
	pass "live draws the face as render does, at its own scale" ||
	fail "live's Y4M on --face half is not render's"

av live --phones --input - --raw 16000,s16,1 --out json --face nosuch \
	<"$TMP/s.raw"
expect_rc 1 "live --out json --face of no face"
expect_err_line "no face named 'nosuch'" "an unknown --face is refused in one line"

[ "$failures" -eq 0 ]
