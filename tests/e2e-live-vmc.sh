#!/bin/sh
# avanim live --out vmc: the mouth to a VMC receiver, a small one of the
# test's own (Python's standard library, reading OSC itself) on a UDP
# port of loopback. A LibriVox sentence of pocketsphinx-testdata through
# live --phones at its pace, 2 s of it: one OSC bundle a video frame, as
# many as --out json gives lines for the same sound; each bundle the
# five /VMC/Ext/Blend/Val of VRM 0.x's vowels (or VRM 1.0's with
# --vmc-names vrm1), each a name and a float in [0, 1], then
# /VMC/Ext/Blend/Apply; the weights the table of avanim-live(1) makes
# of json's visemes; the mouth open in the speech, at rest in the
# silence before it. With --vmc-names arkit, the eleven ARKit mouth
# blendshapes by their perfect-sync names, each frame what the
# formulas of avanim-live(1) make of json's lips, the jaw open in the
# speech and all at rest before it. No receiver listening: the take
# still ends well,
# the refusals counted; a host that cannot be resolved: one line, exit
# 1, before any sound; a --to of another form: bad usage.
. "$top_srcdir/tests/lib.sh"

LV=/usr/share/pocketsphinx/test/data/librivox
W="$LV/sense_and_sensibility_01_austen_64kb-0880.wav"
PY=${PYTHON3_SYSTEM:-/usr/bin/python3}
command -v "$PY" >/dev/null 2>&1 || skip "python3 is needed for the receiver"
av init
expect_rc 0 "init"

# Usage, before any sound: a --to of another form, --to or --vmc-names
# without --out vmc, a name set that is not one.
for bad in "--out vmc --to 127.0.0.1:0" "--out vmc --to 127.0.0.1:" \
    "--out vmc --to ::1:39539" "--out json --to 127.0.0.1:39539" \
    "--out json --vmc-names vrm1" "--out vmc --vmc-names vrm2"; do
	# shellcheck disable=SC2086
	av live --phones --input "$TMP/nosuch.wav" --pace $bad
	expect_rc 2 "live $bad"
	case $bad in
	*vrm2) want="--vmc-names.* vrm0, vrm1 or arkit" ;;
	*:0|*:) want="--to 127.0.0.1:.*: (the|no) port" ;;
	*::1*) want="--to ::1:39539: write an IPv6 address in brackets" ;;
	*) want="--to and --vmc-names go with --out vmc" ;;
	esac
	head -1 "$TMP/err" | grep -Eq -- "$want" &&
		pass "live $bad: said first ($want)" ||
		fail "live $bad: stderr: $(head -c 300 "$TMP/err")"
done

# A host that cannot be resolved (.invalid never is, RFC 6761): one
# line naming it, exit 1, before the sound (a file that is not there)
# is opened.
av live --phones --input "$TMP/nosuch.wav" --pace --out vmc \
	--to nosuch.invalid:39539
expect_rc 1 "live --to a host that cannot be resolved"
expect_err_line "^avanim: live: --to nosuch.invalid:39539: the host nosuch.invalid cannot be resolved" \
	"the host is named in one line, before the sound is opened"

[ -f "$W" ] || skip "pocketsphinx-testdata is not installed ($W)"
[ -f /usr/share/pocketsphinx/model/en-us/en-us/mdef ] ||
	skip "pocketsphinx-en-us is not installed"

. "$top_srcdir/tests/vmc-recv.sh"

TAKE="--phones --input $W --pace --seconds 2"
# shellcheck disable=SC2086
"$AVANIM" -d "$DB" live $TAKE --out json >"$TMP/take.json" 2>"$TMP/err"
rc=$?
expect_rc 0 "live --out json, the same take"

# check OSC NAMES: the bundles of $TMP/OSC.osc against $TMP/take.json,
# names NAMES; each check a line, their failures the exit status.
check() {
	"$PY" - "$TMP/$1.osc" "$TMP/take.json" "$2" \
	    "$top_srcdir/man/avanim-live.1" <<'EOF'
import json, re, sys
osc = [json.loads(l) for l in open(sys.argv[1])]
rows = [json.loads(l) for l in open(sys.argv[2])]
names = sys.argv[3].split(',')
bad = 0
def check(ok, what, why=''):
    global bad
    print(('ok: ' if ok else 'FAIL: ') + what + ('' if ok else ': %s' % why))
    bad += not ok
check(len(osc) == len(rows) and len(rows) > 30,
      'a bundle a frame, %d as json gives' % len(rows),
      '%d bundles, %d lines' % (len(osc), len(rows)))
form = [b for b in osc if 'error' not in b and b['timetag'] == 1 and
        len(b['msgs']) == 6 and
        all(m[0] == '/VMC/Ext/Blend/Val' and m[1] == 'sf' and m[2][0] == n
            and 0 <= m[2][1] <= 1 for m, n in zip(b['msgs'], names)) and
        b['msgs'][5] == ['/VMC/Ext/Blend/Apply', '', []]]
check(len(form) == len(osc) > 0, 'each bundle at once: Val %s, floats in '
      '[0, 1], then Apply' % ' '.join(names),
      [b for b in osc if b not in form][:1])
w = [[m[2][1] for m in b['msgs'][:5]] if b in form else [0] * 5 for b in osc]
w0 = w or [[0] * 5]
check(len(w) > 0 and all(sum(v) <= 1 + 1e-6 for v in w),
      'the five sum to at most 1', max(sum(v) for v in w0))
# the table of avanim-live(1), rows "viseme Ta A Ta I Ta U Ta E Ta O"
man = open(sys.argv[4]).read()
sec = man[man.index('.It Sy viseme Ta Sy A'):]
sec = sec[:sec.index('.El')]
table = {}
for l in sec.splitlines()[1:]:
    cells = [c.strip() for c in l[4:].split(' Ta ')]
    table[cells[0]] = [float(x) for x in cells[1:]]
order = ['sil', 'PP', 'FF', 'TH', 'DD', 'kk', 'CH', 'SS', 'nn', 'RR', 'aa',
         'E', 'ih', 'oh', 'ou']
check(sorted(table) == sorted(order) and
      all(len(r) == 5 and sum(r) <= 1 for r in table.values()) and
      table['sil'] == table['PP'] == table['FF'] == [0] * 5,
      "the man page's table: a row a viseme, closed lips none, rows <= 1",
      table)
far = 1
if len(osc) == len(rows) > 0 and sorted(table) == sorted(order):
    far = 0
    for v, r in zip(w, rows):
        want = [sum(r['visemes'][k] * table[order[k]][j] for k in range(15))
                for j in range(5)]
        far = max([far] + [abs(a - b) for a, b in zip(v, want)])
check(far < 1e-5, "each frame the man page's table of json's visemes", far)
check(max(max(v[0], v[4]) for v in w0) > 0.3,
      'the mouth opens in the speech (A or O above 0.3)',
      max(max(v[0], v[4]) for v in w0))
rest = [i for i, r in enumerate(rows) if r['visemes'][0] > 0.8]
check(len(rest) >= 5 and rest[0] == 0 and
      all(i < len(w) and max(w[i]) < 0.05 for i in rest),
      'at rest in the silence before it (%d frames): all five near 0'
      % len(rest), [(i, w[i]) for i in rest[:3] if i < len(w)])
sys.exit(bad)
EOF
	_bad=$?
	failures=$((failures + _bad))
}

recv_start vrm0
# shellcheck disable=SC2086
"$AVANIM" -d "$DB" live $TAKE --out vmc --to "127.0.0.1:$PORT" \
	>"$TMP/out" 2>"$TMP/err"
rc=$?
recv_stop
expect_rc 0 "live --out vmc --to 127.0.0.1:$PORT"
[ "$rc" -eq 0 ] && [ ! -s "$TMP/out" ] && pass "nothing on standard output" ||
	fail "exit $rc; standard output: $(head -c 200 "$TMP/out")"
grep -q "sent to 127.0.0.1:$PORT" "$TMP/err" && ! grep -q refused "$TMP/err" &&
	pass "the end line says where, and nothing refused" ||
	fail "end line: $(cat "$TMP/err")"
check vrm0 A,I,U,E,O

recv_start vrm1
# shellcheck disable=SC2086
"$AVANIM" -d "$DB" live $TAKE --out vmc --to "127.0.0.1:$PORT" \
	--vmc-names vrm1 >"$TMP/out" 2>"$TMP/err"
rc=$?
recv_stop
expect_rc 0 "live --out vmc --vmc-names vrm1"
check vrm1 aa,ih,ou,ee,oh

# check_arkit OSC: the bundles of $TMP/OSC.osc against $TMP/take.json:
# ARKit's mouth by the formulas of avanim-live(1) of json's lips.
check_arkit() {
	"$PY" - "$TMP/$1.osc" "$TMP/take.json" <<'EOF'
import json, sys
osc = [json.loads(l) for l in open(sys.argv[1])]
rows = [json.loads(l) for l in open(sys.argv[2])]
names = ['JawOpen', 'MouthClose', 'MouthFunnel', 'MouthPucker',
         'MouthStretchLeft', 'MouthStretchRight', 'MouthPressLeft',
         'MouthPressRight', 'MouthRollLower', 'MouthUpperUpLeft',
         'MouthUpperUpRight']
bad = 0
def check(ok, what, why=''):
    global bad
    print(('ok: ' if ok else 'FAIL: ') + what + ('' if ok else ': %s' % why))
    bad += not ok
check(len(osc) == len(rows) and len(rows) > 30,
      'a bundle a frame, %d as json gives' % len(rows),
      '%d bundles, %d lines' % (len(osc), len(rows)))
form = [b for b in osc if 'error' not in b and b['timetag'] == 1 and
        len(b['msgs']) == 12 and
        all(m[0] == '/VMC/Ext/Blend/Val' and m[1] == 'sf' and m[2][0] == n
            and 0 <= m[2][1] <= 1 for m, n in zip(b['msgs'], names)) and
        b['msgs'][11] == ['/VMC/Ext/Blend/Apply', '', []]]
check(len(form) == len(osc) > 0, 'each bundle at once: Val of the eleven '
      '(JawOpen ... MouthUpperUpRight), floats in [0, 1], then Apply',
      [b for b in osc if b not in form][:1])
w = [[m[2][1] for m in b['msgs'][:11]] if b in form else [0] * 11
     for b in osc] or [[0] * 11]
# avanim-live(1), ARKit's mouth over VMC: json's lips over the cue
# scale, which a frame of the jaw half open tells
u = lambda x: min(1.0, max(0.0, x))
def arkit(p, s):
    x, h1, h2 = p[0] / s, p[1] / s, p[2] / s
    g, jaw, n = h1 + h2, u(h2 / 20), u(-x / 9)
    o, up, dn = u(g / 15), u(-h2 / 4), u(-h1 / 3)
    pr = min(up, dn)
    return [jaw, jaw * u((1.5 - g) / 1.5), n * o, n * (1 - o), u(x / 6),
            u(x / 6), pr, pr, up - pr, u(h1 / 5), u(h1 / 5)]
half = [(r, v) for r, v in zip(rows, w) if 0.2 < v[0] < 0.8]
far = 1
if half and len(osc) == len(rows):
    s = half[0][0]['h2'] / (20 * half[0][1][0])
    far = max(abs(a - b) for r, v in zip(rows, w)
              for a, b in zip(v, arkit([r['w'], r['h1'], r['h2']], s)))
check(far < 1e-4, "each frame the man page's formulas of json's lips", far)
check(max(v[0] for v in w) > 0.3, 'the jaw opens in the speech '
      '(JawOpen above 0.3)', max(v[0] for v in w))
rest = [i for i, r in enumerate(rows) if r['visemes'][0] > 0.8]
check(len(rest) >= 5 and rest[0] == 0 and
      all(i < len(w) and max(w[i]) < 0.05 for i in rest),
      'at rest in the silence before it (%d frames): all eleven near 0'
      % len(rest), [(i, w[i]) for i in rest[:3] if i < len(w)])
sys.exit(bad)
EOF
	_bad=$?
	failures=$((failures + _bad))
}

recv_start arkit
# shellcheck disable=SC2086
"$AVANIM" -d "$DB" live $TAKE --out vmc --to "127.0.0.1:$PORT" \
	--vmc-names arkit >"$TMP/out" 2>"$TMP/err"
rc=$?
recv_stop
expect_rc 0 "live --out vmc --vmc-names arkit"
check_arkit arkit

# No one listens on the port now: the take goes on to its end, the
# refusals counted.
# shellcheck disable=SC2086
"$AVANIM" -d "$DB" live $TAKE --out vmc --to "127.0.0.1:$PORT" \
	>"$TMP/out" 2>"$TMP/err"
rc=$?
expect_rc 0 "live --out vmc with no receiver listening"
n=$(wc -l <"$TMP/take.json")
grep -Eq "after $n frames .*sent to 127.0.0.1:$PORT, [1-9][0-9]* refused" "$TMP/err" &&
	pass "every frame made; the end line counts the refusals" ||
	fail "end line: $(cat "$TMP/err")"
# To a name (localhost), the end line says the address the frames went
# to, as a receiver on the other family (IPv4 alone, ::1 first) refuses
# every one.
if getent hosts localhost >/dev/null 2>&1; then
	# shellcheck disable=SC2086
	"$AVANIM" -d "$DB" live $TAKE --out vmc --to "localhost:$PORT" \
		--seconds 0.5 >"$TMP/out" 2>"$TMP/err"
	rc=$?
	expect_rc 0 "live --out vmc --to localhost"
	grep -Eq "sent to localhost:$PORT \((127\.0\.0\.1|::1)\), [0-9]+ refused" \
		"$TMP/err" &&
		pass "to a name: the end line says the address it resolved to" ||
		fail "to localhost: $(cat "$TMP/err")"
else
	skip_part "localhost does not resolve here"
fi

# liblo's oscdump (liblo-tools), an OSC decoder that is not the test's
# own, reads the same bundles as a receiver built on liblo would: each
# frame five ",sf" Val messages with VRM 0.x's names and a float in
# [0, 1], then one Apply with no arguments, a frame for each frame the
# end line counts.
if command -v oscdump >/dev/null 2>&1; then
	OPORT=$("$PY" -c 'import socket
s = socket.socket(socket.AF_INET, socket.SOCK_DGRAM)
s.bind(("127.0.0.1", 0)); print(s.getsockname()[1])')
	oscdump -L "$OPORT" >"$TMP/oscdump" 2>"$TMP/oscdump.err" &
	opid=$!
	# until oscdump prints the probes sent to it, or 20 s
	"$PY" - "$OPORT" "$TMP/oscdump" <<'EOF_PROBE'
import socket, sys, time
port, path = int(sys.argv[1]), sys.argv[2]
probe = b'/avanim/probe\0\0\0,\0\0\0'
s = socket.socket(socket.AF_INET, socket.SOCK_DGRAM)
end = time.monotonic() + 20
while time.monotonic() < end:
    s.sendto(probe, ('127.0.0.1', port))
    with open(path, 'rb') as f:
        if b'/avanim/probe' in f.read():
            sys.exit(0)
    time.sleep(0.05)
sys.exit(1)
EOF_PROBE
	if [ $? -ne 0 ]; then
		fail "oscdump did not print a probe in 20 s: $(head -c 300 "$TMP/oscdump.err")"
	else
		# shellcheck disable=SC2086
		"$AVANIM" -d "$DB" live $TAKE --out vmc --to "127.0.0.1:$OPORT" \
			>"$TMP/out" 2>"$TMP/err"
		rc=$?
		expect_rc 0 "live --out vmc to oscdump"
		n=$(sed -n 's/.* after \([0-9]*\) frames.*/\1/p' "$TMP/err")
		"$PY" - "$TMP/oscdump" "${n:-0}" <<'EOF_WAIT'
import sys, time
path, n = sys.argv[1], int(sys.argv[2])
end = time.monotonic() + 20
while time.monotonic() < end:
    with open(path) as f:
        if f.read().count('/VMC/Ext/Blend/Apply') >= n:
            break
    time.sleep(0.05)
EOF_WAIT
		kill "$opid" 2>/dev/null
		wait "$opid" 2>/dev/null
		grep -v '/avanim/probe' "$TMP/oscdump" | awk -v n="${n:-0}" '
		    { sub(/^[0-9a-f]+\.[0-9a-f]+ /, "") }
		    $1 == "/VMC/Ext/Blend/Val" {
			if ($2 != "sf" || $3 != "\"" substr("AIUEO", k + 1, 1) "\"" ||
			    $4 < 0 || $4 > 1) { print "bad Val " NR ": " $0; bad = 1 }
			k++; next }
		    $1 == "/VMC/Ext/Blend/Apply" && NF == 1 {
			if (k != 5) { print "frame " f ": " k " Val before Apply"; bad = 1 }
			f++; k = 0; next }
		    { print "other line " NR ": " $0; bad = 1 }
		    END { if (f != n || n == 0) { print f " Apply for " n " frames"; bad = 1 }
			  exit bad }' >"$TMP/oscdump.bad" &&
			pass "oscdump reads $n bundles: five Val (sf, A I U E O, in [0, 1]) then Apply each" ||
			fail "oscdump: $(head -5 "$TMP/oscdump.bad")"
	fi
	kill "$opid" 2>/dev/null
else
	skip_part "oscdump (liblo-tools) is not installed"
fi

[ "$failures" -eq 0 ]
