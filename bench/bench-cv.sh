#!/bin/sh
# Cross-validation by repetition on mp5/train: the pooled RMSE per
# dimension of the default network, of ridge regression and of the
# always-neutral predictor under the same 8 folds, with wall time.
: "${AVANIM:?run through make bench}"
PY=${PYTHON3_SYSTEM:-/usr/bin/python3}
MAT="${ECE417_DIR:-}/ECE417_MP5_AV_Data.mat"
if [ ! -f "$MAT" ]; then
	echo "skipped: the ECE417 data is not at ${ECE417_DIR:-(unset)}"
	exit 0
fi
TMP=$(mktemp -d "${TMPDIR:-/tmp}/avanim-bench.XXXXXX")
trap 'rm -rf "$TMP"' EXIT
DB="$TMP/bench.db"
"$AVANIM" -d "$DB" init >/dev/null &&
"$AVANIM" -d "$DB" import mat "$MAT" --name mp5 >/dev/null &&
"$AVANIM" -d "$DB" segment mp5/train --labels 1234567890 >/dev/null || {
	echo "could not set up the store"; exit 0; }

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
run net
run ridge --algo ridge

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
print('cv on mp5/train by repetition, 8 folds (train on 6, stop early on 1, '
      'test on 1);')
print('pooled RMSE in pixels over the held-out non-silent frames')
print()
print('%-24s %8s %8s %8s %8s %8s' % ('PREDICTOR', 'W', 'H1', 'H2', 'ALL',
                                      'WALL S'))
def row(label, rmse, t):
    if rmse is None:
        print('%-24s %8s %8s %8s %8s %8s' % (label, '-', '-', '-', '-', t))
    else:
        print('%-24s %8.3f %8.3f %8.3f %8.3f %8s' % (label, rmse['w'],
              rmse['h1'], rmse['h2'], rmse['all'], t))
desc = 'network (default)'
if net:
    c = net['config']
    desc = 'network %s %s' % (c['algo'], ','.join(map(str, c['hidden'])))
row(desc, net['overall']['rmse'] if net else None, tnet)
row('ridge', ridge['overall']['rmse'] if ridge else None, tridge)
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
