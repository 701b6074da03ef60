#!/bin/sh
# Every cue format avanim writes, read back by a parser written here from
# the format's description in avanim-animate(1): Rhubarb's TSV and JSON,
# Moho switch data, the 15 visemes' weights (CSV, JSON), Live2D's motion,
# Blender shape keys (through contrib/blender's script, on a stand-in
# for Blender's bpy) and ARKit's mouth blendshapes (CSV). They agree
# frame by frame; --min-hold and
# --no-inbetweens hold in each (and are refused without cues, as is
# animate's --fps); the cues end at the sound's length.
. "$top_srcdir/tests/lib.sh"

PY=${PYTHON3_SYSTEM:-python3}
command -v "$PY" >/dev/null 2>&1 || skip "python3 is needed to read the cues"
need_course
course_store

# A track of known shapes at 30 fps: (shape, frames) runs, each frame the
# shape's own lips (the table of avanim-animate(1), CUES).
"$PY" - "$TMP/track.csv" <<'EOF'
import sys
lips = {'A': (-1, -3, -4), 'B': (2, .5, 3), 'C': (3, 2, 12), 'D': (1, 2.5, 20),
        'E': (-5, -2, 13), 'F': (-9, -6, 1), 'G': (.5, 1.5, -4), 'X': (0, 0, 0)}
runs = [('X', 5), ('B', 2), ('D', 6), ('A', 1), ('C', 4), ('G', 3), ('X', 2),
        ('F', 5), ('E', 1), ('B', 3), ('X', 4), ('D', 2), ('G', 1), ('X', 6)]
with open(sys.argv[1], 'w') as f:
    for s, n in runs:
        for _ in range(n):
            f.write('%g,%g,%g\n' % lips[s])
EOF
# 1.49 s of sound: the track is 45 frames (1.5 s).
test_wav "$TMP/s.wav" 23840 16000

# Switch data counts at 24 fps unless told: --fps 30 has it count in
# the track's own frames, as every other format does by default.
for fmt in cues moho visemes live2d blender arkit; do
	fps=
	[ "$fmt" = moho ] && fps="--fps 30"
	av render --track "$TMP/track.csv" --face mouth -o "$TMP/$fmt" \
		--format "$fmt" --audio "$TMP/s.wav" $fps
	expect_rc 0 "render --format $fmt $fps"
	# --min-hold and --no-inbetweens shape mouth shapes; visemes and
	# Live2D's parameters are weights a frame, which they would leave
	# as they are: refused, not taken in silence.
	want=0
	case $fmt in visemes | live2d | arkit) want=2 ;; esac
	av render --track "$TMP/track.csv" --face mouth -o "$TMP/$fmt-hold" \
		--format "$fmt" --min-hold 3 --no-inbetweens $fps
	expect_rc $want "render --format $fmt --min-hold 3 --no-inbetweens $fps"
done
av render --track "$TMP/track.csv" --face mouth -o "$TMP/live2d-hold" \
	--format live2d --min-hold 3
expect_rc 2 "render --format live2d --min-hold 3"
grep -q "live2d writes each frame's weights, which they would not change" "$TMP/err" &&
	[ ! -e "$TMP/live2d-hold" ] && pass "the refusal says why, and nothing was written" ||
	fail "--min-hold with live2d: $(head -c 300 "$TMP/err")"
# Without a sound file cues.json's soundFile is the empty string, a
# string as Rhubarb always writes there (never null), and reads back.
"$PY" -c 'import json, sys; m = json.load(open(sys.argv[1]))["metadata"]; sys.exit(m["soundFile"] != "")' \
	"$TMP/cues-hold/cues.json" &&
	pass "cues.json without a sound file names it as \"\"" ||
	fail "soundFile: $(grep soundFile "$TMP/cues-hold/cues.json")"
av import cues "$TMP/cues-hold/cues.json" --name nosound
expect_rc 0 "a cues.json of soundFile \"\" imports"

# The parser: each format to one shape (or weights) a frame.
cat >"$TMP/read.py" <<'EOF'
import csv, json, os, sys

PB = {'MBP': 'A', 'etc': 'B', 'E': 'C', 'AI': 'D', 'O': 'E', 'U': 'F',
      'FV': 'G', 'L': 'H', 'rest': 'X'}
VIS = ['sil', 'PP', 'FF', 'TH', 'DD', 'kk', 'CH', 'SS', 'nn', 'RR', 'aa',
       'E', 'ih', 'oh', 'ou']
ARKIT = ['jawOpen', 'mouthClose', 'mouthFunnel', 'mouthPucker',
         'mouthStretchLeft', 'mouthStretchRight', 'mouthPressLeft',
         'mouthPressRight', 'mouthRollLower', 'mouthUpperUpLeft',
         'mouthUpperUpRight']

def read_arkit(path, fps):
    # a dict of Apple's names to weights a frame
    rows = list(csv.reader(open(path)))
    assert rows[0] == ['frame', 'time_s'] + ARKIT, rows[0]
    out = []
    for i, r in enumerate(rows[1:]):
        assert int(r[0]) == i and float(r[1]) == round(i / fps, 4), r
        w = [float(x) for x in r[2:]]
        assert len(w) == len(ARKIT) and all(0 <= x <= 1 for x in w), r
        out.append(dict(zip(ARKIT, w)))
    return out

def frames_of_cues(cues, fps, n):
    # cues: (start seconds, shape); frame i holds the cue its middle is in
    out = []
    for i in range(n):
        t = (i + 0.5) / fps
        out.append([s for (start, s) in cues if start <= t + 1e-9][-1])
    return out

def read_tsv(path):
    rows = [l.rstrip('\n').split('\t') for l in open(path)]
    assert all(len(r) == 2 for r in rows), rows
    times = [float(r[0]) for r in rows]
    assert times == sorted(times) and times[0] == 0, times
    assert rows[-1][1] == 'X'
    return [(float(t), s) for t, s in rows[:-1]], times[-1]

def read_rhubarb_json(path):
    j = json.load(open(path))
    cues = j['mouthCues']
    for a, b in zip(cues, cues[1:]):
        assert abs(a['end'] - b['start']) < 1e-9, (a, b)
    assert cues[0]['start'] == 0
    assert abs(cues[-1]['end'] - j['metadata']['duration']) < 1e-9
    return [(c['start'], c['value']) for c in cues], j['metadata']['duration']

def read_dat(path, n):
    lines = open(path).read().split('\n')
    assert lines[0] == 'MohoSwitch1', lines[0]
    sw = [(int(l.split()[0]), PB[l.split()[1]]) for l in lines[1:] if l]
    assert sw[-1] == (n + 1, 'X'), ('the end', sw[-1], n)
    assert sw[0][0] == 1 and [f for f, _ in sw] == sorted(f for f, _ in sw)
    return [[s for (f, s) in sw if f <= i + 1][-1] for i in range(n)]

def read_visemes(dirn):
    rows = list(csv.reader(open(os.path.join(dirn, 'visemes.csv'))))
    assert rows[0] == ['frame', 'time'] + VIS, rows[0]
    j = json.load(open(os.path.join(dirn, 'visemes.json')))
    assert j['visemes'] == VIS
    assert len(j['frames']) == len(rows) - 1
    out = []
    for r, f in zip(rows[1:], j['frames']):
        w = [float(x) for x in r[2:]]
        assert int(r[0]) == f['frame'] and abs(sum(w) - 1) < 2e-3, r
        assert all(abs(a - b) < 1e-9 for a, b in zip(w, f['weights']))
        assert abs(float(r[1]) - f['frame'] / j['fps']) < 1e-3
        out.append(VIS[max(range(15), key=lambda k: w[k])])
    return out

def read_live2d(path):
    j = json.load(open(path))
    assert j['Version'] == 3
    m, curves = j['Meta'], j['Curves']
    assert m['CurveCount'] == len(curves) == 2
    assert [c['Id'] for c in curves] == ['ParamMouthOpenY', 'ParamMouthForm']
    segs = pts = 0
    vals = []
    for c in curves:
        s = c['Segments']
        pts += 1
        v, i = [(s[0], s[1])], 2
        while i < len(s):
            assert s[i] == 0, 'linear segments only'
            v.append((s[i + 1], s[i + 2]))
            i += 3
            segs += 1
            pts += 1
        vals.append(v)
    assert segs == m['TotalSegmentCount'] and pts == m['TotalPointCount']
    return [(o[1], f[1]) for o, f in zip(*vals)], m

def read_blender(path, script):
    # Blender's bpy, as far as the script uses it
    class Block:
        def __init__(self, name):
            self.name, self.value, self.keys = name, 0.0, {}
        def keyframe_insert(self, path, frame):
            assert path == 'value'
            self.keys[frame] = self.value
    class Blocks(dict):
        pass
    blocks = Blocks((n, Block(n)) for n in 'ABCDEFGX')
    class NS:
        def __init__(self, **kw):
            self.__dict__.update(kw)
    obj = NS(data=NS(shape_keys=NS(key_blocks=blocks)))
    bpy = NS(data=NS(objects={'Mouth': obj}),
             context=NS(scene=NS(render=NS(fps=30, fps_base=1.0))))
    sys.path.insert(0, os.path.dirname(script))
    import avanim_shapekeys
    avanim_shapekeys.load(path, 'Mouth', bpy_module=bpy)
    j = json.load(open(path))
    n = len(j['frames'])
    out = []
    for i in range(n):
        on = [k for k in j['keys'] if blocks[k].keys[1 + i] == 1]
        assert len(on) == 1, (i, on)
        out.append(on[0])
    return out, j['keys']
EOF

# Without rules: every format says the same shape each frame as the
# track does.
"$PY" - "$TMP" "$top_srcdir/contrib/blender/avanim_shapekeys.py" <<'EOF' >"$TMP/check" 2>&1 &&
import json, sys
d, script = sys.argv[1], sys.argv[2]
exec(open(d + '/read.py').read())
track = [f['shape'] for f in json.load(open(d + '/cues/track.json'))['frames']]
assert len(set(track)) >= 7, 'the designed track shows its shapes: %s' % track
n = 45
cues, dur = read_tsv(d + '/cues/cues.tsv')
assert abs(dur - 1.49) < 1e-9, 'TSV ends at the sound: %g' % dur
tsv = frames_of_cues(cues, 30, n)
jc, jdur = read_rhubarb_json(d + '/cues/cues.json')
assert abs(jdur - 1.49) < 1e-9, 'duration is the sound\'s: %g' % jdur
assert frames_of_cues(jc, 30, n) == tsv
assert tsv == track, (tsv, track)
assert read_dat(d + '/moho/cues.dat', n) == track
vis = read_visemes(d + '/visemes')
assert len(vis) == n
want = {'A': 'PP', 'D': 'aa', 'X': 'sil', 'F': 'ou', 'G': 'FF'}
assert all(v == want[s] for v, s in zip(vis, track) if s in want), vis
l2, meta = read_live2d(d + '/live2d/mouth.motion3.json')
assert len(l2) == n and meta['Fps'] == 30 and abs(meta['Duration'] - 1.49) < 1e-3
for (op, form), s in zip(l2, track):
    assert 0 <= op <= 1 and -1 <= form <= 1
    if s in 'AX': assert op == 0, (s, op)
    if s == 'D': assert op == 1, (s, op)
    if s == 'F': assert form == -1, (s, form)
bl, keys = read_blender(d + '/blender/shapekeys.json', script)
assert bl == track and keys == list('ABCDEFGX'), bl
ar = read_arkit(d + '/arkit/arkit.csv', 30)
assert len(ar) == n, len(ar)
# each shape's blendshapes, as avanim-live(1)'s table gives them
for a, s in zip(ar, track):
    if s == 'X': assert max(a.values()) == 0, (s, a)
    if s == 'D': assert a['jawOpen'] == 1, (s, a)
    if s == 'F': assert a['mouthPucker'] == 1 and a['mouthFunnel'] == 0, (s, a)
    if s == 'E': assert a['mouthFunnel'] > 0.3 > a['mouthPucker'], (s, a)
    if s == 'A': assert a['mouthPressLeft'] == a['mouthPressRight'] == 1, (s, a)
    if s == 'G': assert a['mouthRollLower'] == 1 and a['mouthPressLeft'] == 0, (s, a)
    assert a['mouthClose'] <= a['jawOpen'], (s, a)
print('ok')
EOF
pass "TSV, JSON, .dat, visemes, Live2D, shape keys and ARKit's blendshapes agree with the track frame by frame" ||
	fail "formats: $(head -c 800 "$TMP/check")"

# With --min-hold 3 --no-inbetweens: no shape but X under 3 frames, no G
# or H, in every format.
"$PY" - "$TMP" "$top_srcdir/contrib/blender/avanim_shapekeys.py" <<'EOF' >"$TMP/check" 2>&1 &&
import itertools, sys
d, script = sys.argv[1], sys.argv[2]
exec(open(d + '/read.py').read())
n = 45
def check(name, fr):
    assert len(fr) == n, (name, len(fr))
    runs = [(s, len(list(g))) for s, g in itertools.groupby(fr)]
    short = [r for r in runs if r[0] != 'X' and r[1] < 3]
    assert not short, (name, short, runs)
    assert 'G' not in fr and 'H' not in fr, (name, fr)
cues, _ = read_tsv(d + '/cues-hold/cues.tsv')
tsv = frames_of_cues(cues, 30, n)
check('tsv', tsv)
jc, _ = read_rhubarb_json(d + '/cues-hold/cues.json')
check('json', frames_of_cues(jc, 30, n))
dat = read_dat(d + '/moho-hold/cues.dat', n)
check('dat', dat)
bl, keys = read_blender(d + '/blender-hold/shapekeys.json', script)
check('blender', bl)
assert 'G' not in keys and dat == tsv == bl
# The 1-frame A (a closure) is kept, lengthened, not dropped.
assert 'A' in tsv, tsv
print('ok')
EOF
pass "--min-hold 3 --no-inbetweens: no shape but X shorter than 3 frames, no G or H" ||
	fail "rules: $(head -c 800 "$TMP/check")"

# Blender's NTSC rates are 24 and 30 over a base of 1.001: shape keys
# made at --fps 23.976 or 29.97 load there without a warning; a 24 fps
# file of 45 frames in a 25 fps scene, 1.9 frames off by the end, is
# warned of.
for f in 23.976 29.97 24; do
	av render --track "$TMP/track.csv" --face mouth -o "$TMP/blender-$f" \
		--format blender --fps "$f"
	expect_rc 0 "render --format blender --fps $f"
done
"$PY" - "$TMP" "$top_srcdir/contrib/blender/avanim_shapekeys.py" <<'EOF' >"$TMP/check" 2>&1 &&
import contextlib, io, os, sys
d, script = sys.argv[1], sys.argv[2]
sys.path.insert(0, os.path.dirname(script))
import avanim_shapekeys
class NS:
    def __init__(self, **kw):
        self.__dict__.update(kw)
class Block:
    def __init__(self, name):
        self.name, self.value = name, 0.0
    def keyframe_insert(self, path, frame):
        pass
def said(f, fps, base):
    blocks = dict((n, Block(n)) for n in 'ABCDEFGX')
    obj = NS(data=NS(shape_keys=NS(key_blocks=blocks)))
    bpy = NS(data=NS(objects={'Mouth': obj}),
             context=NS(scene=NS(render=NS(fps=fps, fps_base=base))))
    out = io.StringIO()
    with contextlib.redirect_stdout(out):
        avanim_shapekeys.load(d + '/blender-%s/shapekeys.json' % f, 'Mouth',
                              bpy_module=bpy)
    return out.getvalue()
for f, fps in (('23.976', 24), ('29.97', 30)):
    assert said(f, fps, 1.001) == '', (f, said(f, fps, 1.001))
w = said('24', 25, 1.0)
assert 'the file is at 24 fps, the scene at 25' in w and 'drift 1.9 frames' in w, w
assert said('24', 24, 1.0) == ''
print('ok')
EOF
pass "shape keys at 23.976 and 29.97 load into Blender's NTSC scenes without a warning" ||
	fail "Blender's rates: $(head -c 800 "$TMP/check")"

# The rate is written as given: 23.976 and 29.97, not the nearest
# double's 17 digits (23.975999999999999), which Cubism and Blender
# would show.
for fmt in visemes live2d; do
	av render --track "$TMP/track.csv" --face mouth -o "$TMP/$fmt-29.97" \
		--format "$fmt" --fps 29.97
	expect_rc 0 "render --format $fmt --fps 29.97"
done
grep -q '^  "fps": 23.976,$' "$TMP/blender-23.976/shapekeys.json" &&
	grep -q '^  "fps": 29.97,$' "$TMP/visemes-29.97/visemes.json" &&
	grep -q '^    "Fps": 29.97,$' "$TMP/live2d-29.97/mouth.motion3.json" &&
	grep -q '^  "fps": 30,$' "$TMP/cues/track.json" &&
	pass "shapekeys.json, visemes.json, the motion and track.json give the rate as typed" ||
	fail "rates: $(grep -h -i '"fps"' "$TMP/blender-23.976/shapekeys.json" "$TMP/visemes-29.97/visemes.json" "$TMP/live2d-29.97/mouth.motion3.json" "$TMP/cues/track.json" | tr '\n' ' ')"

# -o naming a file of cues writes that one file, as a video's name
# does: the format is the extension's (.dat moho, .tsv and .json
# Rhubarb's, .motion3.json Live2D's) or the --format's file of that
# kind (arkit's .csv); the same bytes as in a folder, nothing beside.
mkdir "$TMP/one"
for spec in "take.dat:moho/cues.dat:--fps 30" "take.tsv:cues/cues.tsv:" \
	"take.json:cues/cues.json:" "m.motion3.json:live2d/mouth.motion3.json:" \
	"w.csv:arkit/arkit.csv:--format arkit" "k.json:blender/shapekeys.json:--format blender"; do
	f=${spec%%:*} rest=${spec#*:}
	want=${rest%%:*} opts=${rest#*:}
	av render --track "$TMP/track.csv" --face mouth -o "$TMP/one/$f" \
		--audio "$TMP/s.wav" $opts
	expect_rc 0 "render -o $f $opts"
	[ -f "$TMP/one/$f" ] && cmp -s "$TMP/one/$f" "$TMP/$want" &&
		grep -q "/one/$f\$" "$TMP/out" &&
		pass "-o $f is the file, as $want" ||
		fail "-o $f: $(ls -la "$TMP/one/$f" 2>&1 | head -3)"
done
[ "$(ls "$TMP/one" | tr '\n' ' ')" = "k.json m.motion3.json take.dat take.json take.tsv w.csv " ] &&
	pass "nothing but the files named is written" ||
	fail "beside the files: $(ls "$TMP/one" | tr '\n' ' ')"
av render --track "$TMP/track.csv" --face mouth -o "$TMP/one/take.dat"
expect_rc 1 "an existing file without --replace"
grep -q "take.dat: exists; --replace writes over it" "$TMP/err" &&
	pass "the existing file is named" || fail "existing: $(cat "$TMP/err")"
av render --track "$TMP/track.csv" --face mouth -o "$TMP/one/take.dat" --replace
expect_rc 0 "--replace writes over it"
for bad in "x.csv:" "x.tsv:--format moho" "y.dat:--sheet"; do
	f=${bad%%:*} opts=${bad#*:}
	av render --track "$TMP/track.csv" --face mouth -o "$TMP/one/$f" $opts
	expect_rc 2 "render -o $f $opts"
done
grep -q "one/y.dat: one file of cues holds no contact sheet\|names one file: give -o a folder" "$TMP/err" &&
	[ ! -e "$TMP/one/x.csv" ] && [ ! -e "$TMP/one/x.tsv" ] && [ ! -e "$TMP/one/y.dat" ] &&
	pass "a .csv without --format, a .tsv for moho and a sheet in a file are refused" ||
	fail "refusals: $(cat "$TMP/err")"

# animate: --fps counts the frames of the cues; the cues end at the
# sound's own length (1.538 s), not the frames'.
if [ -d /usr/share/pocketsphinx/model/en-us ] && command -v espeak-ng >/dev/null; then
	# Speech cut or padded to 1.538 s (33917 samples at 22050 Hz).
	espeak-ng -w "$TMP/e.wav" "my baby fine violins" &&
	"$PY" - "$TMP/e.wav" "$TMP/a.wav" <<'EOF'
import sys, wave
r = wave.open(sys.argv[1]); p = r.getparams(); x = r.readframes(p.nframes)
n = 33917 * p.sampwidth
x = (x + bytes(n))[:n]
w = wave.open(sys.argv[2], 'wb'); w.setparams(p); w.writeframes(x); w.close()
EOF
	av animate "$TMP/a.wav" -o "$TMP/a24" --format moho --fps 24
	expect_rc 0 "animate --format moho --fps 24"
	# What was made is told in the cues' frames and rate: the 37
	# frames at 24 fps of the file, not the track's 46 at 30.
	expect_out "^export-[0-9]+ +37 frames .* moho +24 fps +1.54 s of sound" \
		"animate --fps 24 says the file's 37 frames at 24 fps"
	id=$(sed -n 's/^\(export-[0-9]*\) .*/\1/p' "$TMP/out" | head -1)
	av list exports
	expect_out "^$id +done +moho " "list exports shows the cues' export"
	av show "$id"
	expect_out "^frames +37, [0-9]+ x [0-9]+ at 24 fps$" "the export record holds the cues' 37 frames at 24 fps"
	# Without --fps switch data is written at 24 fps, the rate Moho
	# and Papagayo-NG open it at: the same file.
	av animate "$TMP/a.wav" -o "$TMP/adef" --format moho --json
	expect_rc 0 "animate --format moho"
	"$PY" -c 'import json, sys; j = json.load(open(sys.argv[1])); sys.exit(not (j["fps"] == 24 and j["frames"] == 37))' "$TMP/out" &&
		pass "animate --format moho --json gives the 37 frames at 24 fps" ||
		fail "animate moho --json: $(head -c 300 "$TMP/out")"
	cmp -s "$TMP/a24/cues.dat" "$TMP/adef/cues.dat" &&
		pass "animate --format moho without --fps writes the --fps 24 file" ||
		fail "animate moho: $(tr '\n' ' ' <"$TMP/adef/cues.dat")"
	av animate "$TMP/a.wav" -o "$TMP/a30" --format cues --json --sheet
	expect_rc 0 "animate --format cues"
	"$PY" -c 'import json, sys; sys.exit(json.load(open(sys.argv[1]))["face"] != "demo-mouth")' "$TMP/out" &&
		pass "--json names the drawn face demo-mouth" || fail "--json: $(head -c 300 "$TMP/out")"
	# The sheet's G (lower lip under the teeth) is not the rest mouth X.
	"$PY" - "$TMP/a30/sheet.png" <<'EOF' >"$TMP/check" 2>&1 &&
import sys
import cv2
import numpy as np
im = cv2.imread(sys.argv[1], cv2.IMREAD_GRAYSCALE).astype(float)
pad, n = 8, 8
cw = (im.shape[1] - pad) // n - pad
cell = lambda k: im[pad:pad + 180, pad + k * (cw + pad):pad + k * (cw + pad) + cw]
g_x = np.abs(cell(6) - cell(7)).mean()
a_x = np.abs(cell(0) - cell(7)).mean()
print(g_x, a_x)
assert g_x > 0.5 * a_x, (g_x, a_x)
EOF
		pass "the sheet's G differs from X as much as half A does ($(cat "$TMP/check"))" ||
		fail "G on the sheet: $(head -c 300 "$TMP/check")"
	"$PY" - "$TMP" <<'EOF' >"$TMP/check" 2>&1 &&
import sys
d = sys.argv[1]
exec(open(d + '/read.py').read())
fr = read_dat(d + '/a24/cues.dat', 37)
last = max(int(l.split()[0]) for l in open(d + '/a24/cues.dat').read().split('\n')[1:] if l)
assert last == 38, last      # 1.538 s at 24 fps is 37 frames; the end
_, dur = read_rhubarb_json(d + '/a30/cues.json')
assert dur == 1.54, dur
_, tdur = read_tsv(d + '/a30/cues.tsv')
assert tdur == 1.54, tdur
print('ok')
EOF
	pass "animate: --fps 24 frames, duration 1.54 s for a 1.538 s sound" ||
		fail "animate cues: $(head -c 600 "$TMP/check")"
else
	echo "note: pocketsphinx-en-us or espeak-ng is missing; animate's cues not checked"
fi

# --- import cues: TSV, JSON and .dat come back as the same track, the
# one they were written from ---------------------------------------------
visual_sha() {
	sqlite3 "$DB" "SELECT b.sha256 FROM featureset f JOIN blob b ON b.id = f.visual_blob WHERE f.name = '$1'"
}
av import cues "$TMP/cues/cues.tsv" --name c-tsv
expect_rc 0 "import cues TSV"
expect_out "c-tsv +45 frames +visual 45 x 3" "the TSV gives 45 frames"
av import cues "$TMP/cues/cues.json" --name c-json
expect_rc 0 "import cues JSON"
av import cues "$TMP/moho/cues.dat" --fps 30 --name c-dat
expect_rc 0 "import cues .dat --fps 30"
av import cues "$TMP/cues/cues.tsv" --name c-snd --audio "$TMP/s.wav"
expect_rc 0 "import cues with its sound"
yes 0 | head -45 >"$TMP/zeros.csv"
av import csv --audio "$TMP/zeros.csv" --visual "$TMP/track.csv" --name orig
expect_rc 0 "import the designed track as it is"
o=$(visual_sha orig)
if [ -n "$o" ] && [ "$(visual_sha c-tsv)" = "$o" ] && [ "$(visual_sha c-json)" = "$o" ] &&
	[ "$(visual_sha c-dat)" = "$o" ] && [ "$(visual_sha c-snd)" = "$o" ]; then
	pass "TSV, JSON and .dat (--fps 30 both ways) round-trip to the very track they were written from"
else
	fail "round trip: orig $o tsv $(visual_sha c-tsv) json $(visual_sha c-json) dat $(visual_sha c-dat) snd $(visual_sha c-snd)"
fi
# At 24, 25, 30 and 60 fps, with and without a sound of 0.74 s (just
# into a last frame at each rate), the TSV, the JSON and the switch data
# and Blender's shape keys each come back through import cues as the
# very four files. The weights a frame (visemes, Live2D, ARKit, the
# continuous track) are no cues: refused, naming what they are.
test_wav "$TMP/s74.wav" 11840 16000
bad=
for fps in 24 25 30 60; do
	for snd in "" "--audio $TMP/s74.wav"; do
		tag=$fps${snd:+s}
		for fmt in cues moho blender; do
			# shellcheck disable=SC2086
			av render --track "$TMP/track.csv" --face mouth --format $fmt \
				--fps $fps $snd -o "$TMP/rt$tag-$fmt"
			[ "$rc" -eq 0 ] || bad="$bad; render $tag $fmt: $(head -c 200 "$TMP/err")"
		done
		for f in cues/cues.tsv cues/cues.json moho/cues.dat blender/shapekeys.json; do
			set=rt$tag-$(basename "$f" | tr . -)
			# shellcheck disable=SC2086
			av import cues "$TMP/rt$tag-$f" --fps $fps $snd --name $set
			[ "$rc" -eq 0 ] || bad="$bad; import $tag $f: $(head -c 200 "$TMP/err")"
			for fmt in cues moho blender; do
				# shellcheck disable=SC2086
				av render --on $set --face mouth --format $fmt --fps $fps \
					$snd -o "$TMP/$set-$fmt"
			done
			for g in cues/cues.tsv cues/cues.json moho/cues.dat blender/shapekeys.json; do
				cmp -s "$TMP/rt$tag-$g" "$TMP/$set-$g" ||
					bad="$bad; $tag: $f gave another $g: $(diff "$TMP/rt$tag-$g" "$TMP/$set-$g" | head -4 | tr '\t\n' ' ;')"
			done
		done
	done
done
[ -z "$bad" ] &&
	pass "at 24, 25, 30 and 60 fps, with and without a sound, TSV, JSON, switch data and shape keys round-trip to the same files" ||
	fail "round trips$bad"
for spec in "visemes/visemes.json:visemes' weights a frame .visemes.json." \
	"visemes/visemes.csv:the visemes' weights a frame .CSV." \
	"live2d/mouth.motion3.json:a Live2D motion" \
	"arkit/arkit.csv:ARKit's blendshapes' weights a frame" \
	"cues/track.json:a continuous track .track.json."; do
	f=${spec%%:*}
	want=${spec#*:}
	expect_refused "import: .*$(basename "$f"): $want.*not mouth cues" \
		"import cues $f" import cues "$TMP/$f" --name weights
done
av show c-snd
expect_out "sound +kept in the store" "with --audio the set keeps its sound"
expect_out "mouth cues .*cues.tsv \\(tsv, 30 fps" "the provenance names the cue file"
printf '0.00\tX\n0.20\tQ\n0.50\tX\n' >"$TMP/bad.tsv"
expect_refused "import: .*bad.tsv: line 2: " "a TSV with an unknown shape" \
	import cues "$TMP/bad.tsv" --name bad
printf 'MohoSwitch1\n1 rest\n5 MBP\n0 AI\n' >"$TMP/bad.dat"
expect_refused "import: .*bad.dat: line 4: not FRAME NAME" \
	"a .dat with a frame 0" import cues "$TMP/bad.dat" --name bad

# Bad words are usage errors naming what is taken.
av render --track "$TMP/track.csv" --face mouth -o "$TMP/bad" --format dat
expect_rc 2 "--format dat is refused"
grep -q "moho" "$TMP/err" && pass "the refusal lists the formats" || fail "refusal: $(cat "$TMP/err")"
av render --track "$TMP/track.csv" --face mouth -o "$TMP/bad" --format cues --min-hold 0
expect_rc 2 "--min-hold 0 is refused"
# Cue timing without cues would do nothing: refused, naming the formats.
av render --track "$TMP/track.csv" --face mouth -o "$TMP/bad" --min-hold 3
expect_rc 2 "render: --min-hold with PNG frames is refused"
grep -q "time mouth cues: give --format cues, moho" "$TMP/err" &&
	pass "render says --min-hold is for cues" || fail "render: $(cat "$TMP/err")"
av render --track "$TMP/track.csv" --face mouth -o "$TMP/bad" --format mp4 --no-inbetweens
expect_rc 2 "render: --no-inbetweens with a video is refused"
av animate "$TMP/s.wav" -o "$TMP/bad.mp4" --fps 24
expect_rc 2 "animate: --fps with a video (always at 30 fps) is refused"
grep -q -- "--fps time mouth cues: give --format cues" "$TMP/err" &&
	pass "animate says --fps is for cues" || fail "animate: $(cat "$TMP/err")"
[ ! -e "$TMP/bad" ] && [ ! -e "$TMP/bad.mp4" ] && pass "nothing was written" ||
	fail "a refused render or animate wrote $(ls -d "$TMP"/bad*)"

# --- each file as its tool reads it ---------------------------------
# Rhubarb Lip Sync's TSV and JSON (a cue a line, the last the end with
# X; metadata.soundFile and duration, mouthCues end to end), switch data
# as Moho, Papagayo-NG and Rhubarb write it (MohoSwitch1, FRAME NAME
# from frame 1, Preston Blair's names), a Cubism motion3.json (the
# counts of Meta are those of the curves, counted as the Cubism SDK
# counts them before it takes a motion; a curve is never one point
# alone), and the visemes' and shape keys' files as avanim-animate(1)
# promises them.
# valid.py FPS SECONDS SOUND HOLD NOINB DIR...: every cue file in the
# folders is valid for its tool, for a sound of SECONDS counted at FPS
# (HOLD: --min-hold, NOINB: --no-inbetweens given), and the formats that
# write shapes say the same shape each frame; prints the frames and the
# shapes.
cat >"$TMP/valid.py" <<'EOF'
import csv, json, math, os, re, sys

PB = {'MBP': 'A', 'etc': 'B', 'E': 'C', 'AI': 'D', 'O': 'E', 'U': 'F',
      'FV': 'G', 'L': 'H', 'rest': 'X'}
VIS = ['sil', 'PP', 'FF', 'TH', 'DD', 'kk', 'CH', 'SS', 'nn', 'RR', 'aa',
       'E', 'ih', 'oh', 'ou']
fps, dur, sound, hold, noinb = (float(sys.argv[1]), float(sys.argv[2]),
    sys.argv[3], int(sys.argv[4]), int(sys.argv[5]))
dirs = sys.argv[6:]
n = max(1, math.ceil(dur * fps - 1e-6))      # the cues' frames
dec = 2 if fps <= 100 else 3                 # Rhubarb's decimals
shapes = set('ABCDEFGX') - (set('G') if noinb else set())
ARKIT = ['jawOpen', 'mouthClose', 'mouthFunnel', 'mouthPucker',
         'mouthStretchLeft', 'mouthStretchRight', 'mouthPressLeft',
         'mouthPressRight', 'mouthRollLower', 'mouthUpperUpLeft',
         'mouthUpperUpRight']
where = ''

def check(ok, msg):
    if not ok:
        raise SystemExit('%s: %s' % (where, msg))

def frames_of(starts):
    # starts: (seconds, shape); frame i holds the cue its middle is in
    out, k = [], 0
    for i in range(n):
        t = (i + 0.5) / fps
        while k + 1 < len(starts) and starts[k + 1][0] <= t:
            k += 1
        out.append(starts[k][1])
    return ''.join(out)

def rules(fr):
    runs = [(m.group()[0], len(m.group())) for m in re.finditer(r'(.)\1*', fr)]
    short = [r for r in runs[:-1] if r[0] != 'X' and r[1] < hold]
    check(not short or len(runs) == 1, 'shapes held under %d frames: %s' % (hold, short))
    check(set(fr) <= shapes, 'shapes %s, not of %s' % (set(fr) - shapes, shapes))

def end_of(start):
    # where the last cue (from start) ends: the sound's length, or its
    # last frame's end when the sound is less than the last decimal
    # past its start, so that no cue lasts no time
    return round(dur if dur - start > 10 ** -dec else n / fps, dec)

def tsv(p):
    lines = open(p).read().split('\n')
    check(lines[-1] == '' and all(lines[:-1]), 'blank lines or no final new line')
    rows = [l.split('\t') for l in lines[:-1]]
    check(all(len(r) == 2 and re.fullmatch(r'\d+\.\d{%d}' % dec, r[0]) for r in rows),
          'not START<TAB>SHAPE with %d decimals' % dec)
    t = [float(r[0]) for r in rows]
    check(t[0] == 0 and all(b > a for a, b in zip(t, t[1:])), 'times not from 0 up')
    check(rows[-1][1] == 'X' and len(rows) >= 2, 'no closing X')
    check(t[-1] == end_of(t[-2]), 'ends at %g, the sound at %g' % (t[-1], dur))
    cues = [(float(a), s) for a, s in rows[:-1]]
    check(all(a[1] != b[1] for a, b in zip(cues, cues[1:])), 'a shape in two cues in a row')
    return frames_of(cues)

def rjson(p):
    j = json.load(open(p))
    m, cues = j['metadata'], j['mouthCues']
    check(m['soundFile'] == sound, 'soundFile %r' % m['soundFile'])
    check(m['duration'] == end_of(cues[-1]['start']), 'duration %g, the sound %g' % (m['duration'], dur))
    check(cues[0]['start'] == 0 and cues[-1]['end'] == m['duration'], 'not 0 to duration')
    for a, b in zip(cues, cues[1:]):
        check(a['end'] == b['start'] and a['value'] != b['value'], 'cues %s %s' % (a, b))
    check(all(c['end'] > c['start'] and set(c) == {'start', 'end', 'value'} for c in cues), 'a cue')
    return frames_of([(c['start'], c['value']) for c in cues])

def dat(p):
    lines = open(p).read().split('\n')
    check(lines[0] == 'MohoSwitch1' and lines[-1] == '', 'not MohoSwitch1 lines')
    sw = [l.split(' ') for l in lines[1:-1]]
    check(all(len(s) == 2 and s[0].isdigit() and s[1] in PB for s in sw), 'not FRAME NAME')
    f = [int(s[0]) for s in sw]
    check(f[0] == 1 and all(b > a for a, b in zip(f, f[1:])), 'frames not from 1 up')
    check(sw[-1] == [str(n + 1), 'rest'], 'ends %s, not rest on frame %d' % (sw[-1], n + 1))
    return frames_of([((int(f) - 1) / fps, PB[s]) for f, s in sw[:-1]])

def visemes(d):
    rows = list(csv.reader(open(os.path.join(d, 'visemes.csv'))))
    j = json.load(open(os.path.join(d, 'visemes.json')))
    check(rows[0] == ['frame', 'time'] + VIS and j['visemes'] == VIS, 'the visemes')
    check(j['fps'] == fps and len(rows) - 1 == n == len(j['frames']), 'frames %d' % (len(rows) - 1))
    for i, (r, f) in enumerate(zip(rows[1:], j['frames'])):
        w = [float(x) for x in r[2:]]
        check(int(r[0]) == i == f['frame'] and float(r[1]) == f['time'] == round(i / fps, 4), 'frame %d' % i)
        check(len(w) == 15 and min(w) >= 0 and abs(sum(w) - 1) < 2e-3 and w == f['weights'], 'weights %d' % i)

def live2d(p):
    j = json.load(open(p))
    check(set(j) == {'Version', 'Meta', 'Curves'} and j['Version'] == 3, 'keys')
    m = j['Meta']
    # The Cubism SDK's count (CubismMotionJson's consistency check): a
    # point, then segments each a type and its points; reading past the
    # array is no curve
    segs = pts = 0
    for c in j['Curves']:
        s, pos = c['Segments'], 0
        while pos < len(s):
            if pos == 0:
                pts, pos = pts + 1, 2
            check(pos < len(s), '%s: a point with no segment after it' % c['Id'])
            k = {0: 1, 1: 3, 2: 1, 3: 1}.get(s[pos])
            check(k is not None and pos + 2 * k < len(s), '%s: segment at %d' % (c['Id'], pos))
            pts, pos, segs = pts + k, pos + 1 + 2 * k, segs + 1
    check(m['CurveCount'] == len(j['Curves']) == 2, 'CurveCount')
    check(m['TotalSegmentCount'] == segs, 'TotalSegmentCount %d, the curves %d' % (m['TotalSegmentCount'], segs))
    check(m['TotalPointCount'] == pts, 'TotalPointCount %d, the curves %d' % (m['TotalPointCount'], pts))
    check(m['UserDataCount'] == 0 and m['TotalUserDataSize'] == 0, 'user data')
    check(m['Fps'] == fps and m['Loop'] is False, 'Fps %g' % m['Fps'])
    check(abs(m['Duration'] - dur) < 1e-4, 'Duration %g, the sound %g' % (m['Duration'], dur))
    ids = {'ParamMouthOpenY': (0, 1), 'ParamMouthForm': (-1, 1)}
    check([c['Id'] for c in j['Curves']] == list(ids), 'ids')
    for c in j['Curves']:
        s = c['Segments']
        t = [s[0]] + s[3::3]
        v = [s[1]] + s[4::3]
        check(c['Target'] == 'Parameter' and set(s[2::3]) == {0}, 'linear segments')
        check(t[0] == 0 and all(b > a for a, b in zip(t, t[1:])), 'times not from 0 up')
        check(t[-1] <= m['Duration'] and len(t) == max(n, 2), '%d points for %d frames' % (len(t), n))
        lo, hi = ids[c['Id']]
        check(all(lo <= x <= hi for x in v), '%s out of [%g, %g]' % (c['Id'], lo, hi))

def arkit(p):
    lines = open(p).read().split('\n')
    check(lines[-1] == '' and all(lines[:-1]), 'blank lines or no final new line')
    rows = [l.split(',') for l in lines[:-1]]
    check(rows[0] == ['frame', 'time_s'] + ARKIT, 'header %s' % rows[0])
    check(len(rows) - 1 == n, '%d rows for %d frames' % (len(rows) - 1, n))
    for i, r in enumerate(rows[1:]):
        check(len(r) == 2 + len(ARKIT) and r[0] == str(i) and
              float(r[1]) == round(i / fps, 4), 'frame %d: %s' % (i, r[:2]))
        w = [float(x) for x in r[2:]]
        check(all(0 <= x <= 1 for x in w), 'frame %d out of [0, 1]: %s' % (i, w))
        check(w[1] <= w[0], 'frame %d: mouthClose past jawOpen' % i)

def blender(p):
    j = json.load(open(p))
    check(j['fps'] == fps and j['frame_start'] == 1, 'fps, frame_start')
    check(j['keys'] == sorted(shapes), 'keys %s' % j['keys'])
    check(len(j['frames']) == n, '%d frames' % len(j['frames']))
    check(all(sorted(r) == [0] * (len(r) - 1) + [1] for r in j['frames']), 'not one key a frame')
    return ''.join(j['keys'][r.index(1)] for r in j['frames'])

seen = {}
for d in dirs:
    for f, fn in (('cues.tsv', tsv), ('cues.json', rjson), ('cues.dat', dat),
                  ('visemes.csv', lambda p: visemes(d)),
                  ('mouth.motion3.json', live2d), ('shapekeys.json', blender),
                  ('arkit.csv', arkit)):
        p = os.path.join(d, f)
        if os.path.exists(p):
            where = p
            fr = fn(p)
            if fr is not None:
                rules(fr)
                seen[p] = fr
where = 'the formats'
check(len(set(seen.values())) <= 1, 'the shapes differ: %s' % seen)
print(n, next(iter(seen.values()), ''))
EOF
# valid WHAT FPS SECONDS SOUND HOLD NOINB DIR...: pass or fail.
valid() {
	_what=$1
	shift
	if "$PY" "$TMP/valid.py" "$@" >"$TMP/valid.out" 2>&1; then
		pass "$_what: $(cut -c 1-60 "$TMP/valid.out")"
	else
		fail "$_what: $(tail -c 400 "$TMP/valid.out")"
	fi
}
# seconds WAV: the sound's length.
seconds() {
	"$PY" -c 'import sys, wave; w = wave.open(sys.argv[1]); print(repr(w.getnframes() / w.getframerate()))' "$1"
}
# wav_zeros WAV SAMPLES RATE: digital silence.
wav_zeros() {
	"$PY" -c 'import sys, wave; w = wave.open(sys.argv[1], "wb"); w.setnchannels(1); w.setsampwidth(2); w.setframerate(int(sys.argv[3])); w.writeframes(bytes(2 * int(sys.argv[2]))); w.close()' "$@"
}
FORMATS="cues moho live2d visemes blender arkit"

# A long take: ten minutes of a track at 30 fps, every shape in runs of
# 1 to 8 frames, with 600 s less 37 samples of sound at 8 kHz, as cues
# at 24 fps.
"$PY" - "$TMP/long.csv" <<'EOF'
import random, sys
lips = {'A': (-1, -3, -4), 'B': (2, .5, 3), 'C': (3, 2, 12), 'D': (1, 2.5, 20),
        'E': (-5, -2, 13), 'F': (-9, -6, 1), 'G': (.5, 1.5, -4), 'X': (0, 0, 0)}
r, rows = random.Random(5), []
while len(rows) < 18000:
    rows += [lips[r.choice('ABCDEFGX')]] * r.randint(1, 8)
with open(sys.argv[1], 'w') as f:
    for p in rows[:18000]:
        f.write('%g,%g,%g\n' % p)
EOF
wav_zeros "$TMP/long.wav" 4799963 8000
dirs=
for fmt in $FORMATS; do
	av render --track "$TMP/long.csv" --face mouth --audio "$TMP/long.wav" \
		--format $fmt --fps 24 -o "$TMP/long-$fmt"
	expect_rc 0 "render ten minutes as $fmt at 24 fps"
	dirs="$dirs $TMP/long-$fmt"
done
valid "a ten-minute take at 24 fps" 24 "$(seconds "$TMP/long.wav")" "$TMP/long.wav" 0 0 $dirs
av import cues "$TMP/long-cues/cues.tsv" --fps 24 --audio "$TMP/long.wav" --name long
expect_rc 0 "import the ten-minute TSV"
av render --on long --face mouth --audio "$TMP/long.wav" --format moho --fps 24 -o "$TMP/long-back"
expect_rc 0 "and write it as switch data"
cmp -s "$TMP/long-moho/cues.dat" "$TMP/long-back/cues.dat" &&
	pass "the ten-minute TSV reads back to the same switches" ||
	fail "ten minutes back: $(cmp "$TMP/long-moho/cues.dat" "$TMP/long-back/cues.dat" 2>&1)"

# Digital silence: rest all through, in every format.
wav_zeros "$TMP/zeros.wav" 32123 16000
for fmt in $FORMATS; do
	av animate "$TMP/zeros.wav" --format $fmt -o "$TMP/zeros-$fmt"
	expect_rc 0 "animate a take of silence as $fmt"
done
valid "a take of silence" 30 "$(seconds "$TMP/zeros.wav")" "$TMP/zeros.wav" 0 0 \
	"$TMP/zeros-cues" "$TMP/zeros-live2d" "$TMP/zeros-visemes" "$TMP/zeros-blender" \
	"$TMP/zeros-arkit"
valid "a take of silence as switch data" 24 "$(seconds "$TMP/zeros.wav")" "$TMP/zeros.wav" 0 0 \
	"$TMP/zeros-moho"
if grep -qv '	X$' "$TMP/zeros-cues/cues.tsv" ||
	grep -q '"value": "[^X]"' "$TMP/zeros-cues/cues.json"; then
	fail "silence has a shape but X: $(tr '\t\n' ' ;' <"$TMP/zeros-cues/cues.tsv")"
else
	pass "silence is X from start to end"
fi
# and every ARKit blendshape 0 all through
"$PY" -c 'import csv, sys; r = list(csv.reader(open(sys.argv[1]))); sys.exit(not (len(r) > 1 and all(float(x) == 0 for row in r[1:] for x in row[2:])))' \
	"$TMP/zeros-arkit/arkit.csv" &&
	pass "silence sets every ARKit blendshape to 0 all through" ||
	fail "silence's ARKit blendshapes: $(sed -n 2p "$TMP/zeros-arkit/arkit.csv")"

# Shorter than one frame: refused, nothing written. Just over one
# frame of 30 fps is one frame at 24 or 25: a Live2D curve then has
# its end point, not a point alone (which Cubism cannot read).
wav_zeros "$TMP/blip.wav" 500 16000
av animate "$TMP/blip.wav" --format cues -o "$TMP/blip"
expect_rc 1 "a sound shorter than one frame is refused"
expect_err_line "blip.wav: 500 samples, shorter than one frame" "it says so"
[ ! -e "$TMP/blip" ] && pass "and writes nothing" || fail "a refused take wrote $TMP/blip"
wav_zeros "$TMP/one.wav" 600 16000
for fps in 24 25; do
	dirs=
	for fmt in $FORMATS; do
		av animate "$TMP/one.wav" --format $fmt --fps $fps -o "$TMP/one$fps-$fmt"
		expect_rc 0 "animate 37.5 ms as $fmt at $fps fps"
		dirs="$dirs $TMP/one$fps-$fmt"
	done
	valid "a take of one frame at $fps fps" $fps 0.0375 "$TMP/one.wav" 0 0 $dirs
done

# Speech: every format from animate, then at 24, 25 and 60 fps, with
# and without the rules, from the set animate keeps (render --on SET
# --fps gives the cues' rate, the set staying at its own). On the
# imported mouth, as the shapes are weighed at the face's mouth size.
if [ -d /usr/share/pocketsphinx/model/en-us ] && command -v espeak-ng >/dev/null; then
	take="$TMP/take.wav"
	espeak-ng -s 130 -w "$take" "mama made me mop my big muddy boots. five very funny vans"
	secs=$(seconds "$take")
	dirs=
	for fmt in $FORMATS; do
		name=
		[ $fmt = cues ] && name="--name take"
		# shellcheck disable=SC2086
		av animate "$take" --face mouth --format $fmt -o "$TMP/sp-$fmt" $name
		expect_rc 0 "animate speech as $fmt"
		[ $fmt = moho ] || dirs="$dirs $TMP/sp-$fmt"
	done
	valid "speech at 30 fps" 30 "$secs" "$take" 0 0 $dirs
	"$PY" -c 'import sys; sys.exit(len(set(sys.argv[1])) < 4)' "$(cut -d ' ' -f 2 "$TMP/valid.out")" &&
		pass "the speech shows at least four shapes" ||
		fail "speech's shapes: $(cat "$TMP/valid.out")"
	valid "speech as switch data at 24 fps" 24 "$secs" "$take" 0 0 "$TMP/sp-moho"
	# The set's own cues without --audio end at the sound it keeps, as
	# animate's do, and name its file: the same files on the same face.
	dirs=
	for fmt in $FORMATS; do
		av render --on take --face mouth --format $fmt -o "$TMP/kept-$fmt"
		expect_rc 0 "render the set's own $fmt without --audio"
		[ $fmt = moho ] || dirs="$dirs $TMP/kept-$fmt"
	done
	valid "the set's own cues, its kept sound's length" 30 "$secs" "$take" 0 0 $dirs
	valid "the set's own switch data, its kept sound's length" 24 "$secs" "$take" 0 0 \
		"$TMP/kept-moho"
	bad=
	for f in cues/cues.tsv cues/cues.json moho/cues.dat live2d/mouth.motion3.json; do
		cmp -s "$TMP/sp-$f" "$TMP/kept-$f" || bad="$bad ${f#*/}"
	done
	[ -z "$bad" ] && pass "render --on SET writes the files animate wrote for it" ||
		fail "render --on SET and animate differ in$bad"
	for fps in 24 25 60; do
		for rules in "" "--min-hold 3 --no-inbetweens"; do
			tag=$fps${rules:+-rules}
			dirs=
			for fmt in $FORMATS; do
				case "$fmt,$rules" in visemes,?* | live2d,?* | arkit,?*) continue ;; esac
				# shellcheck disable=SC2086
				av render --on take --face mouth --audio "$take" --format $fmt \
					--fps $fps $rules -o "$TMP/r$tag-$fmt"
				expect_rc 0 "render the speech as $fmt at $fps fps $rules"
				dirs="$dirs $TMP/r$tag-$fmt"
			done
			hold="0 0"
			[ -n "$rules" ] && hold="3 1"
			# shellcheck disable=SC2086
			valid "speech at $fps fps ${rules:-without rules}" $fps "$secs" "$take" \
				$hold $dirs
		done
	done
	# The same cues as animate writes at that rate.
	av animate "$take" --face mouth --format cues --fps 24 -o "$TMP/sp24"
	expect_rc 0 "animate speech as cues at 24 fps"
	cmp -s "$TMP/sp24/cues.tsv" "$TMP/r24-cues/cues.tsv" &&
		pass "render --on SET --fps 24 writes the cues animate --fps 24 does" ||
		fail "--fps 24: animate $(tr '\t\n' ' ;' <"$TMP/sp24/cues.tsv" | head -c 200), render $(tr '\t\n' ' ;' <"$TMP/r24-cues/cues.tsv" | head -c 200)"
	# Round trip: each file import cues reads comes back, at its rate
	# and with its sound, as the very same files.
	for tag in 24 60 24-rules 60-rules; do
		fps=${tag%-rules}
		rules=
		[ "$tag" != "$fps" ] && rules="--min-hold 3 --no-inbetweens"
		bad=
		for f in cues/cues.tsv cues/cues.json moho/cues.dat; do
			set=rt-$tag-$(basename "$f" | tr . -)
			av import cues "$TMP/r$tag-$f" --fps $fps --audio "$take" --name $set
			expect_rc 0 "import the $tag $f"
			for fmt in cues moho; do
				# shellcheck disable=SC2086
				av render --on $set --face mouth --audio "$take" --format $fmt \
					--fps $fps $rules -o "$TMP/$set-$fmt"
				expect_rc 0 "write $set as $fmt"
			done
			for g in cues/cues.tsv cues/cues.json moho/cues.dat; do
				cmp -s "$TMP/r$tag-$g" "$TMP/$set-$g" ||
					bad="$bad; $f gave another $g: $(diff "$TMP/r$tag-$g" "$TMP/$set-$g" | head -4 | tr '\t\n' ' ;')"
			done
		done
		[ -z "$bad" ] &&
			pass "at $fps fps ${rules:-without rules} the TSV, the JSON and the switch data each read back as the same three files" ||
			fail "round trip at $tag$bad"
	done
	av animate "$take" --face mouth --format visemes --no-inbetweens -o "$TMP/vis-rules"
	expect_rc 2 "animate --format visemes --no-inbetweens is refused"
else
	skip_part "pocketsphinx-en-us or espeak-ng is missing: speech's cues not checked"
fi

finish
