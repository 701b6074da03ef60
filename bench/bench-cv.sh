#!/bin/sh
# Cross-validation by repetition on mp5/train: the pooled RMSE per
# dimension of the default mapping, of ridge regression, of the course's
# single network (RPROP and gradient descent as traingdx), of FANN's
# RPROP network and of the always-neutral predictor under the same 8
# folds, with wall time (the goal: the default's 8 folds under 30 s on 2
# cores).
: "${AVANIM:?run through make bench}"
PY=${PYTHON3_SYSTEM:-/usr/bin/python3}
. "$(dirname "$0")/lib.sh"
bench_need_ece417
bench_tmp
DB="$TMP/bench.db"
bench_course_store "$DB"

# run NAME ARGS...: cv with ARGS, its JSON in $TMP/NAME.json, wall time
# in $TMP/NAME.time.
run() {
	name=$1
	shift
	t0=$(date +%s.%N)
	"$AVANIM" -d "$DB" cv --on mp5/train --by repetition --json "$@" \
		>"$TMP/$name.json" 2>"$TMP/$name.err" ||
		echo "cv $*: failed: $(head -c 300 "$TMP/$name.err")"
	t1=$(date +%s.%N)
	echo "$t0 $t1" | awk '{ printf "%.2f\n", $2 - $1 }' >"$TMP/$name.time"
}
# the course's way: one network per dimension on the 60 features, no
# noise nor centring, stopping after 6 failed checks of the next
# repetition
COURSE="--committee 1 --per-dim --context 0 --deltas none --noise 0
    --center-targets none --center-inputs none --committee-by valid
    --check-every 1 --patience 6 --epochs 1000"
run net
run ridge --algo ridge --context 0 --deltas none --center-targets none \
    --center-inputs none
run course --algo rprop $COURSE
run gd --algo gd $COURSE
# FANN's RPROP network per dimension under the same folds (the course's
# way: trained on 6 repetitions, stopping on the next one)
if [ -x "$top_builddir/bench/fann-train" ]; then
	mkdir "$TMP/fann"
	t0=$(date +%s.%N)
	"$PY" "$top_srcdir/bench/cv-fann.py" "$MAT" \
	    "$top_builddir/bench/fann-train" "$TMP/fann" >"$TMP/fann.txt" \
	    2>"$TMP/fann.err" || echo "FANN: failed: $(head -c 300 "$TMP/fann.err")"
	t1=$(date +%s.%N)
	echo "$t0 $t1" | awk '{ printf "%.2f\n", $2 - $1 }' >"$TMP/fann.time"
	echo "$(pkg-config --modversion fann 2>/dev/null)" >"$TMP/fann.version"
fi

"$PY" - "$TMP" <<'PYEOF'
import json, os, sys
tmp = sys.argv[1]
def load(name):
    try:
        return json.load(open(os.path.join(tmp, name + '.json'))), \
            open(os.path.join(tmp, name + '.time')).read().strip()
    except (OSError, ValueError):
        return None, '-'
net, tnet = load('net')
ridge, tridge = load('ridge')
print('cv on mp5/train by repetition, 8 folds (train on 7, each member of')
print('the committee stopping on one; the course\'s network stops on 1 and')
print('trains on 6);')
print('pooled RMSE in pixels over the held-out non-silent frames')
print()
print('%-34s %8s %8s %8s %8s %8s' % ('PREDICTOR', 'W', 'H1', 'H2', 'ALL',
                                      'WALL S'))
def row(label, rmse, t):
    if rmse is None:
        print('%-34s %8s %8s %8s %8s %8s' % (label, '-', '-', '-', '-', t))
    else:
        print('%-34s %8.3f %8.3f %8.3f %8.3f %8s' % (label, rmse['w'],
              rmse['h1'], rmse['h2'], rmse['all'], t))
row('default (%s)' % (net['config']['algo'] if net else '-'),
    net['overall']['rmse'] if net else None, tnet)
row('ridge (alpha %g)' % (ridge['config']['lambda'] if ridge else 0),
    ridge['overall']['rmse'] if ridge else None, tridge)
course, tcourse = load('course')
row('course: rprop, 1 net', course['overall']['rmse'] if course else None,
    tcourse)
gd, tgd = load('gd')
row('course: gd (traingdx)', gd['overall']['rmse'] if gd else None, tgd)
try:
    f = open(os.path.join(tmp, 'fann.txt')).read().split()
    fann = dict(zip(('w', 'h1', 'h2', 'all'), map(float, f[1:5])))
    tfann = open(os.path.join(tmp, 'fann.time')).read().strip()
    vfann = open(os.path.join(tmp, 'fann.version')).read().strip()
except (OSError, ValueError, IndexError):
    fann, tfann, vfann = None, 'not built', ''
row(('FANN %s rprop, 1 net' % vfann).replace('  ', ' '), fann, tfann)
ref = net or ridge
row('always neutral', ref['neutral']['rmse'] if ref else None, '-')
if net:
    print()
    print('RMSE over w, h1 and h2 per digit:')
    print('%-6s %8s %8s %8s %8s' % ('DIGIT', 'FRAMES', 'NETWORK', 'RIDGE',
                                    'NEUTRAL'))
    rd = {g['label']: g for g in ridge['digits']} if ridge else {}
    for g in net['digits']:
        r = rd.get(g['label'])
        print('%-6s %8d %8.3f %8s %8.3f' % (g['label'], g['frames'],
              g['rmse']['all'], '%.3f' % r['rmse']['all'] if r else '-',
              g['neutral_rmse']['all']))
PYEOF
exit 0
