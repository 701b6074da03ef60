# lib.sh: what the shell tests share. Source it first:  . "$top_srcdir/tests/lib.sh"
#
# Environment (set by make check): AVANIM (the built binary), top_srcdir,
# ECE417_DIR (the real data set, may be missing).

set -u
: "${AVANIM:?run this test through make check}"
: "${top_srcdir:?run this test through make check}"

# A private folder for this test, removed on exit.
TMP=$(mktemp -d "${TMPDIR:-/tmp}/avanim-test.XXXXXX")
trap 'rm -rf "$TMP"' EXIT
DB="$TMP/store.db"
failures=0

# Skip the whole test (automake SKIP) with a reason. A skip after a
# counted failure is a failure: the failure must not be hidden.
skip() {
	if [ "$failures" -ne 0 ]; then
		echo "$failures check(s) failed before the skip ($*)"
		exit 1
	fi
	echo "SKIP: $*"
	exit 77
}

# Skip unless the ECE417 data is there.
need_ece417() {
	[ -f "$ECE417_DIR/ECE417_MP5_AV_Data.mat" ] ||
		skip "the ECE417 data is not at $ECE417_DIR"
	MAT="$ECE417_DIR/ECE417_MP5_AV_Data.mat"
}


# Make the course-shaped data of tests/mkdata in $TMP/course: a MAT-file
# laid out as the ECE417 one ($MAT: sets NAME/train, /validate, /test),
# and the drawn mouth with its mesh ($FACE_IMG, $FACE_JPG, $FACE_MESH). Core tests
# run on it, so a fresh clone needs nothing beside it.
# need_tools TOOL...: skip the test, naming the first of the tools that
# is not installed.
need_tools() {
	for _t in "$@"; do
		command -v "$_t" >/dev/null 2>&1 || skip "$_t is needed"
	done
}

# librivox_take N [PAUSE]: the LibriVox sentences of
# pocketsphinx-testdata ($L, their folder), each followed by PAUSE
# seconds (0.6 unless given) of silence, as $TMP/cycle.wav, and that
# cycle N times over as $TMP/take.wav (needs sox).
librivox_take() {
	sox -n -r 16000 -c 1 -b 16 "$TMP/pause.wav" trim 0 "${2:-0.6}"
	set -- "$1"
	for _f in "$L"/sense_and_sensibility_01_austen_64kb-0*.wav; do
		set -- "$@" "$_f" "$TMP/pause.wav"
	done
	_n=$1
	shift
	sox "$@" "$TMP/cycle.wav"
	set --
	while [ $# -lt "$_n" ]; do set -- "$@" "$TMP/cycle.wav"; done
	sox "$@" "$TMP/take.wav"
}

# small_live_run: a new store with r67, a small run for live use
# (features causal and without context, 67 ms of lookahead), trained on
# two sentences eSpeak NG says; a third in $TMP/te.wav, and its copy at
# 8 kHz, 16 bits, in $TMP/te8.wav (needs espeak-ng and sox).
small_live_run() {
	av init
	espeak-ng -w "$TMP/tr.wav" "she sells sea shells by the sea shore"
	espeak-ng -w "$TMP/va.wav" "how much wood would a woodchuck chuck"
	espeak-ng -w "$TMP/te.wav" "the quick brown fox jumps over the lazy dog"
	for _s in tr va; do
		av import wav "$TMP/$_s.wav" --name $_s --track phonetic \
			--cmn causal --context 0
		expect_rc 0 "import $_s, causal"
	done
	av train --train tr --valid va --lookahead 67 --committee 1 \
		--hidden 3 --epochs 20 --name r67
	expect_rc 0 "train --lookahead 67"
	# -R: the same conversion twice gives the same samples
	command sox -R "$TMP/te.wav" -r 8000 -b 16 -e signed -c 1 \
		"$TMP/te8.wav"
}

need_course() {
	_mk="${MKDATA:-$(dirname "$AVANIM")/tests/mkdata}"
	[ -x "$_mk" ] || skip "tests/mkdata is not built"
	mkdir -p "$TMP/course"
	"$_mk" course "$TMP/course" || skip "tests/mkdata cannot write the course data"
	MAT="$TMP/course/made_course_av_data.mat"
	FACE_IMG="$TMP/course/mouth.png"
	FACE_JPG="$TMP/course/mouth.jpg"
	FACE_MESH="$TMP/course/mesh.txt"
}

# course_store: a new test store with the course-shaped sets (mp5/train,
# mp5/validate, mp5/test) and the mouth face (mouth), after need_course.
course_store() {
	av init
	av import mat "$MAT" --name mp5
	expect_rc 0 "import the course-shaped sets"
	av import face --image "$FACE_IMG" --mesh "$FACE_MESH" --name mouth
	expect_rc 0 "import the mouth"
}

# ridge_eval_store: course_store with a ridge run r1 (trained on
# mp5/train, validated on mp5/validate) and its evaluation on
# mp5/validate.
ridge_eval_store() {
	course_store
	av train --train mp5/train --valid mp5/validate --algo ridge --name r1
	expect_rc 0 "a run"
	av eval r1 --on mp5/validate
	expect_rc 0 "its evaluation on mp5/validate"
}

fail() { echo "FAIL: $*"; failures=$((failures + 1)); }
pass() { echo "ok: $*"; }

# av ARGS...: run avanim on the test store; output in $TMP/out, $TMP/err,
# status in $rc.
av() {
	"$AVANIM" -d "$DB" "$@" >"$TMP/out" 2>"$TMP/err"
	rc=$?
	return 0
}

# expect_rc N WHAT: the last av call exited with N.
expect_rc() {
	if [ "$rc" -eq "$1" ]; then pass "$2 (exit $rc)"
	else fail "$2: exit $rc, expected $1; stderr: $(head -c 400 "$TMP/err")"; fi
}

# expect_err_line PATTERN WHAT: stderr is exactly one line matching PATTERN.
expect_err_line() {
	lines=$(wc -l <"$TMP/err")
	if [ "$lines" -eq 1 ] && grep -Eq -- "$1" "$TMP/err"; then pass "$2"
	else fail "$2: stderr was: $(head -c 400 "$TMP/err")"; fi
}

# expect_out PATTERN WHAT: stdout matches the extended regex PATTERN.
expect_out() {
	if grep -Eq -- "$1" "$TMP/out"; then pass "$2"
	else fail "$2: stdout was: $(head -c 600 "$TMP/out")"; fi
}

# expect_narrow WHAT [FILE]: every line of FILE ($TMP/out by default)
# fits an 80-column terminal, counted in characters (UTF-8 code points,
# as the tables measure their cells).
expect_narrow() {
	_f=${2:-$TMP/out}
	_w=$(LC_ALL=C sed 's/[\x80-\xbf]//g' "$_f" |
	    LC_ALL=C awk '{ if (length > w) w = length } END { print w + 0 }')
	# the first lines too wide, as printed
	_wide=$(LC_ALL=C sed 's/[\x80-\xbf]//g' "$_f" |
	    LC_ALL=C awk 'length > 80 { print NR "p" }' | head -3 | tr '\n' ';')
	if [ "$_w" -le 80 ]; then pass "$1: within 80 columns ($_w)"
	else fail "$1: $_w columns wide: $(sed -n "$_wide" "$_f")"; fi
}

# help_rows HELP: the options of a command's help (avanim help CMD),
# one a line: "  WORDS  HELP". The help wraps an option's text under its
# column; here its lines are joined again, with one space.
help_rows() {
	sed -n '/^options:$/,/^$/p' "$1" | awk '
		/^  -/ { if (r != "") print r; r = $0; next }
		/^   / { sub(/^ +/, "")
			r = r (substr(r, 3) ~ /  / ? " " : "  ") $0; next }
		END { if (r != "") print r }'
}

# store_dump FILE: the store's content as text, for before/after checks.
# A store that is not there, or a file that is not SQLite, is dumped as
# what it is (its bytes' checksum), so that comparing still says whether
# it changed; a dump that cannot be made (no sqlite3 program, an error)
# fails the test and leaves FILE empty, so that two failed dumps never
# compare equal as "unchanged".
store_dump() {
	: >"$1"
	if ! command -v sqlite3 >/dev/null 2>&1; then
		fail "cannot dump the store: the sqlite3 program is not installed"
		return 1
	fi
	if [ ! -e "$DB" ]; then
		echo "no store at $DB" >"$1"
		return 0
	fi
	if [ "$(head -c 15 "$DB")" != "SQLite format 3" ]; then
		echo "not SQLite: $(cksum <"$DB")" >"$1"
		return 0
	fi
	if ! sqlite3 "$DB" .dump >"$1" 2>"$TMP/dump.err" ||
	    [ -s "$TMP/dump.err" ]; then
		fail "cannot dump the store $DB: $(head -c 300 "$TMP/dump.err")"
		: >"$1"
		return 1
	fi
}

# skip_part REASON: a part of the test cannot run here (a program or
# data it needs is missing). The rest runs; finish then ends the test as
# SKIP naming every part skipped, or as FAIL if a check failed, so that
# the harness never counts a partial run as a whole pass.
skipped_parts=""
skip_part() {
	echo "skip (part): $*"
	skipped_parts="${skipped_parts:+$skipped_parts; }$*"
}

# Finish: exit 1 when anything failed, 77 (SKIP) when a part was skipped.
finish() {
	if [ "$failures" -ne 0 ]; then
		echo "$failures check(s) failed"
		exit 1
	fi
	if [ -n "$skipped_parts" ]; then
		echo "SKIP: parts not run: $skipped_parts"
		exit 77
	fi
	exit 0
}

# expect_refused PATTERN WHAT ARGS...: "avanim ARGS" fails with exit 1 and
# one line on stderr matching PATTERN, and the store is as it was.
expect_refused() {
	_pat=$1 _what=$2
	shift 2
	store_dump "$TMP/refused.before"
	av "$@"
	expect_rc 1 "$_what"
	expect_err_line "$_pat" "$_what: message"
	store_dump "$TMP/refused.after"
	if cmp -s "$TMP/refused.before" "$TMP/refused.after"; then
		pass "$_what: store unchanged"
	else
		fail "$_what: the store changed"
	fi
}

# test_wav PATH SAMPLES RATE: a recording made here, a buzz in every
# other half second over quiet noise, 16-bit mono.
test_wav() {
	"${PYTHON3_SYSTEM:-python3}" - "$1" "$2" "$3" <<'EOF'
import random, struct, sys, wave
path, n, rate = sys.argv[1], int(sys.argv[2]), int(sys.argv[3])
random.seed(1)
w = wave.open(path, 'wb')
w.setnchannels(1); w.setsampwidth(2); w.setframerate(rate)
buzz, out, half = 0.0, bytearray(), rate // 2
for i in range(n):
    burst = (i // half) % 2 == 1
    buzz = (0.3 if burst and i % (rate // 100) == 0 else 0) + 0.9 * buzz
    v = buzz + 0.001 * (random.random() * 2 - 1)
    out += struct.pack('<h', max(-32768, min(32767, int(round(v * 32767)))))
w.writeframes(bytes(out)); w.close()
EOF
}

# burst_take WAV SECS [CSV SEED LEAD]...: a recording made here (SECS s,
# 16 kHz): bursts of buzz of random lengths (0.12 to 0.45 s, the
# schedule of seed 1) over quiet noise; then for each CSV SEED LEAD a
# lip track at 30 fps, open (h2 8 px) while the schedule of seed SEED
# buzzes, LEAD frames early.
burst_take() {
	"${PYTHON3_SYSTEM:-python3}" - "$@" <<'EOF'
import random, struct, sys, wave
rate, secs, fps = 16000, int(sys.argv[2]), 30
def schedule(seed):
    r, t, on, out = random.Random(seed), 0.0, False, []
    while t < secs:
        d = r.uniform(0.12, 0.45)
        out.append((t, t + d, on))
        t += d
        on = not on
    return out
def is_on(s, t):
    return any(a <= t < b and o for a, b, o in s)
r = random.Random(3)
w = wave.open(sys.argv[1], 'wb')
w.setnchannels(1); w.setsampwidth(2); w.setframerate(rate)
buzz, out = 0.0, bytearray()
for a, b, o in schedule(1):
    for i in range(int(a * rate), min(int(b * rate), secs * rate)):
        buzz = (0.3 if o and i % 160 == 0 else 0) + 0.9 * buzz
        v = buzz + 0.001 * (r.random() * 2 - 1)
        out += struct.pack('<h', max(-32768, min(32767, int(v * 32767))))
w.writeframes(bytes(out)); w.close()
args = sys.argv[3:]
for k in range(0, len(args) - 2, 3):
    s, lead = schedule(int(args[k + 1])), int(args[k + 2])
    with open(args[k], 'w') as f:
        f.write('w,h1,h2\n')
        for t in range(secs * fps):
            f.write('0,0,%g\n' % (8.0 if is_on(s, (t + lead + 0.5) / fps) else 0.0))
EOF
}

# tracks A B: the largest difference of w, h1 and h2 between two JSON
# track files, or a JSON file and a CSV; "n A B" when the counts differ.
tracks() {
	"${PYTHON3_SYSTEM:-python3}" - "$1" "$2" <<'EOF'
import json, sys
def load(p):
    if p.endswith('.csv'):
        return [[float(v) for v in l.split(',')] for l in open(p).read().split('\n')[1:] if l]
    return [[json.loads(l)[k] for k in ('w', 'h1', 'h2')] for l in open(p)]
a, b = load(sys.argv[1]), load(sys.argv[2])
if len(a) != len(b):
    print('n', len(a), len(b))
else:
    print(max(abs(x - y) for r, s in zip(a, b) for x, y in zip(r, s)))
EOF
}
# within A B LIMIT: the tracks agree to LIMIT pixels.
within() {
	d=$(tracks "$1" "$2")
	case $d in n*) return 1 ;; esac
	awk -v d="$d" -v l="$3" 'BEGIN { exit !(d <= l) }'
}
