#!/bin/sh
# bench-speed.sh: the speed figures side by side with an older avanim,
# built in the same run from git (commit $AVANIM_BENCH_BASE, default
# 4c31f22, the main of the day the work began) in a temporary folder,
# and with the peers: training and cv CPU time on the ECE417 data, the
# largest change of a predicted track, whole renders (Y4M, PNG) of a
# 456-frame track on the course's mouth and on a 1950 x 1185 one beside
# OpenCV's per-triangle warp (through Python, and in C++ when
# libopencv-dev is installed: bench/warp-opencv.cpp), the workbench idle on Runs with 1,000
# runs, show and list of a 390,000-frame set (memory and CPU), and the
# CPU time of "avanim help". CPU times are of the process
# and its threads (the machine may be busy with other work: CPU time is
# what does not depend on that); medians of 3. Never fails the build.
: "${AVANIM:?run through make bench}"
: "${top_srcdir:?run through make bench}"
top_builddir=${top_builddir:-.}
PY=${PYTHON3_SYSTEM:-/usr/bin/python3}
[ -x "$PY" ] || PY=/usr/bin/python3
BASE=${AVANIM_BENCH_BASE:-4c31f22}
. "$top_srcdir/bench/lib.sh"
bench_need_ece417
if ! git -C "$top_srcdir" rev-parse --verify -q "$BASE^{commit}" >/dev/null; then
	echo "skipped: $top_srcdir is not a git checkout holding $BASE"
	exit 0
fi
TMP=$(mktemp -d "${TMPDIR:-/tmp}/avanim-bench.XXXXXX")
SOCK="avanim-speed-$$"
trap 'tmux -L "$SOCK" kill-server 2>/dev/null; rm -rf "$TMP"' EXIT
NEW=$AVANIM
NEW_RENDER="$top_builddir/bench/bench-render"
NEW_WARP="$top_builddir/bench/bench-warp"

# --- the older avanim, from git --------------------------------------
echo "building $BASE in a temporary folder (about a minute)..."
mkdir "$TMP/base"
if ! (git -C "$top_srcdir" archive "$BASE" | tar -x -C "$TMP/base" &&
    cd "$TMP/base" && autoreconf -fi && ./configure -q &&
    make -j2 avanim libavcore.a) >"$TMP/base.log" 2>&1; then
	echo "skipped: $BASE does not build:"
	tail -5 "$TMP/base.log"
	exit 0
fi
OLD="$TMP/base/avanim"
# The same render driver, against the older libraries.
OLD_RENDER="$TMP/base/bench-render"
# shellcheck disable=SC2046
if ! cc -std=c11 -O2 -D_POSIX_C_SOURCE=200809L -I"$TMP/base" \
    -I"$TMP/base/src" -o "$OLD_RENDER" "$top_srcdir/bench/bench-render.c" \
    "$TMP/base/libavcore.a" $(pkg-config --libs matio zlib libpng libjpeg \
    nettle lapacke blas fftw3 sndfile espeak-ng) -lm -lpthread \
    2>"$TMP/cc.log"; then
	echo "(the render driver does not build against $BASE: $(head -c 300 "$TMP/cc.log"))"
	OLD_RENDER=""
fi

# cpu CMD...: CPU seconds (user + system, children and threads) of CMD,
# median of 3; its output goes to $TMP/cpu.out.
cpu() {
	"$PY" - "$@" <<'PYEOF'
import resource, subprocess, sys
def once():
    r0 = resource.getrusage(resource.RUSAGE_CHILDREN)
    p = subprocess.run(sys.argv[1:], stdout=subprocess.PIPE,
                       stderr=subprocess.STDOUT)
    r1 = resource.getrusage(resource.RUSAGE_CHILDREN)
    if p.returncode != 0:
        sys.stderr.write(p.stdout.decode(errors="replace")[:300])
        return None
    return (r1.ru_utime - r0.ru_utime) + (r1.ru_stime - r0.ru_stime)
t = [once() for _ in range(3)]
if None in t:
    print("failed")
else:
    print("%.3f" % sorted(t)[1])
PYEOF
}
# ratio A B: A / B as "N.NNx", or "-".
ratio() {
	awk -v a="$1" -v b="$2" 'BEGIN { if (a + 0 > 0 && b + 0 > 0)
	    printf "%.2fx", a / b; else printf "-" }'
}
row() { printf '  %-44s %11s %11s %8s %11s\n' "$@"; }
goal() {
	if awk "BEGIN { exit !($2) }"; then echo "  goal $1: met"
	else echo "  goal $1: NOT met"; fi
}

# --- data ---------------------------------------------------------------
# Each binary makes its own store (an older avanim cannot read a newer
# store's schema) from the same MAT-file, and trains in it.
. "$top_srcdir/tests/honest-split.sh"
for side in new old; do
	if [ $side = new ]; then AVANIM=$NEW; else AVANIM=$OLD; fi
	if ! honest_split "$TMP/$side.db" >"$TMP/split.log" 2>&1 ||
	    ! "$AVANIM" -d "$TMP/$side.db" segment mp5/train --labels 1234567890 >/dev/null 2>&1 ||
	    ! "$AVANIM" -d "$TMP/$side.db" import face --image "$ECE417_DIR/mouth.png" \
		--mesh "$ECE417_DIR/mesh.txt" --name mouth >/dev/null; then
		echo "skipped: could not set up the $side store: $(tail -3 "$TMP/split.log")"
		exit 0
	fi
done
AVANIM=$NEW

echo
echo "side by side: this tree (new) and $BASE (old), one run, CPU seconds"
echo
row "" new old "old/new" peer
# --- training -------------------------------------------------------------
# The same work on both sides: the older avanim's default (rprop, hidden
# 20, one network per dimension, a committee of 3 stopped on the
# validation set, at most 1000 epochs, 6 failed checks, no context), which
# the newer one makes with these options; a fresh run name each time.
OLDDEF="--algo rprop --per-dim --committee 3 --committee-by valid --epochs 1000 --context 0 --deltas none --noise 0 --center-targets none --center-inputs none --patience 6 --check-every 1"
TRAIN='exec "$0" -d "$1" train --train hs/train --valid hs/valid --seed 1 --name "t$(date +%s%N)" $2'
tn=$(cpu sh -c "$TRAIN" "$NEW" "$TMP/new.db" "$OLDDEF")
to=$(cpu sh -c "$TRAIN" "$OLD" "$TMP/old.db" "")
td=$(cpu sh -c "$TRAIN" "$NEW" "$TMP/new.db" "")
peer="-"
if [ -x "$top_builddir/bench/fann-train" ] &&
    "$PY" "$top_srcdir/bench/split-csv.py" "$MAT" "$TMP/split.log" "$TMP" \
	>/dev/null 2>&1; then
	sil=$(cat "$TMP/silence.txt")
	peer=$(cpu "$top_builddir/bench/fann-train" "$TMP/train-audio.csv" \
	    "$TMP/train-visual.csv" "$TMP/valid-audio.csv" \
	    "$TMP/valid-visual.csv" "$TMP/test-audio.csv" "${sil%,*}" \
	    "${sil#*,}" 1 "$TMP/fann.csv")
	peer="$peer FANN*"
fi
row "train, the old default (rprop, committee 3), s" "$tn" "$to" "$(ratio "$to" "$tn")" "$peer"
row "  train, today's default recipe, s" "$td" "" "" ""
# shellcheck disable=SC2086
cn=$(cpu "$NEW" -d "$TMP/new.db" cv --on mp5/train --by repetition $OLDDEF)
co=$(cpu "$OLD" -d "$TMP/old.db" cv --on mp5/train --by repetition)
cd_=$(cpu "$NEW" -d "$TMP/new.db" cv --on mp5/train --by repetition)
row "cv, 8 folds by repetition, the old default, s" "$cn" "$co" "$(ratio "$co" "$cn")" "-"
row "  cv, today's default recipe, s" "$cd_" "" "" ""
# The same seed's tracks.
for side in new old; do
	if [ $side = new ]; then b=$NEW opts=$OLDDEF; else b=$OLD opts=; fi
	# shellcheck disable=SC2086
	"$b" -d "$TMP/$side.db" train --train hs/train --valid hs/valid \
	    --seed 1 --name same $opts >"$TMP/same.log" 2>&1 &&
	"$b" -d "$TMP/$side.db" predict same --on mp5/test \
	    -o "$TMP/p-$side.csv" >>"$TMP/same.log" 2>&1 ||
		echo "  ($side: $(tail -1 "$TMP/same.log"))"
done
diff=$(paste -d, "$TMP/p-new.csv" "$TMP/p-old.csv" | awk -F, 'NR > 1 {
	for (i = 1; i <= 3; i++) { d = $i - $(i + 3); if (d < 0) d = -d
	    if (d > m) m = d } n++ }
	END { if (n) printf "%.2g", m; else print "?" }')
echo "  largest change of the seed-1 track, new vs old: $diff px over the 456 frames of mp5/test"
echo "  (* FANN: one network, 1 RPROP net per dimension, as bench-train)"

# --- rendering -------------------------------------------------------------
# The same frames on both sides: the neutral image inside the mouth (the
# older avanim drew no inside); the drawn inside, today's default for the
# course's rig, on a row of its own.
cp "$TMP/p-new.csv" "$TMP/run.csv" || exit 0
render_fig() { # DRIVER MESH IMAGE TRACK FORMAT [drawn]: "cpu_fps wall_fps bytes"
	[ -n "$1" ] && [ -x "$1" ] || { echo "- - -"; return; }
	rm -rf "$TMP/out"
	"$1" "$2" "$3" "$4" "$5" "$TMP/out" ${6:+"$6"} >"$TMP/r.out" 2>&1 ||
		{ echo "- - -"; return; }
	printf '%s %s %s\n' "$(sed -n 's/^render_cpu_fps //p' "$TMP/r.out")" \
	    "$(sed -n 's/^render_wall_fps //p' "$TMP/r.out")" \
	    "$(sed -n 's/^render_bytes //p' "$TMP/r.out")"
}
best_render() { # as render_fig, best CPU fps of 3
	_best="- - -"
	for _i in 1 2 3; do
		_f=$(render_fig "$@")
		if [ "${_best%% *}" = "-" ] || awk "BEGIN { exit !(${_f%% *} + 0 > ${_best%% *}) }"; then
			_best=$_f
		fi
	done
	echo "$_best"
}
# OpenCV's per-triangle warp of the same frames (frames a second).
opencv_fps() { # MESH IMAGE TRACK
	mkdir -p "$TMP/bw"
	"$NEW_WARP" run "$1" "$2" "$3" "$TMP/bw" "$TMP/verts.csv" >/dev/null 2>&1 &&
	"$PY" "$top_srcdir/bench/bench-warp-peers.py" "$2" "$1" \
	    "$TMP/verts.csv" 3 2>/dev/null | sed -n 's/^peer opencv \([0-9.]*\)$/\1/p'
	rm -rf "$TMP/bw"
}
# The same warp in C++ (bench/warp-opencv.cpp), built here when
# OpenCV's development files are there (Debian's libopencv-dev): the
# honest peer, without Python between the two (frames a second).
CVPP=""
if command -v c++ >/dev/null 2>&1 && pkg-config --exists opencv4 2>/dev/null &&
    c++ -O2 -std=c++17 -o "$TMP/warp-opencv" "$top_srcdir/bench/warp-opencv.cpp" \
	$(pkg-config --cflags --libs opencv4) 2>"$TMP/cvpp.log"; then
	CVPP="$TMP/warp-opencv"
fi
opencv_cpp_fps() { # MESH IMAGE TRACK
	[ -n "$CVPP" ] || return 0
	mkdir -p "$TMP/bw"
	"$NEW_WARP" run "$1" "$2" "$3" "$TMP/bw" "$TMP/verts.csv" >/dev/null 2>&1 &&
	"$CVPP" "$2" "$1" "$TMP/verts.csv" 3 2>/dev/null |
	    sed -n 's/^peer opencv-c++ \([0-9.]*\)$/\1/p'
	rm -rf "$TMP/bw"
}
M="$ECE417_DIR/mesh.txt" I="$ECE417_DIR/mouth.png"
cv_small=$(opencv_fps "$M" "$I" "$TMP/run.csv")
cpp_small=$(opencv_cpp_fps "$M" "$I" "$TMP/run.csv")
set -- $(best_render "$NEW_RENDER" "$M" "$I" "$TMP/run.csv" y4m)
yn=$1 ynw=$2
set -- $(best_render "$OLD_RENDER" "$M" "$I" "$TMP/run.csv" y4m)
yo=$1 yow=$2
echo
row "render, frames/s of CPU" new old "new/old" "OpenCV"
row "Y4M, 456-frame track, 130 x 79" "$yn" "$yo" "$(ratio "$yn" "$yo")" "${cv_small:--}"
row "  the same, frames/s of wall time" "$ynw" "$yow" "$(ratio "$ynw" "$yow")" ""
row "  OpenCV in C++ (peer), warp alone" "" "" "" "${cpp_small:-no OpenCV}"
row "  Y4M render / the C++ peer's warp" "$(ratio "$yn" "$cpp_small")" "" "" ""
set -- $(best_render "$NEW_RENDER" "$M" "$I" "$TMP/run.csv" y4m drawn)
row "  the same with the mouth's inside drawn" "$1" "" "" ""
set -- $(best_render "$NEW_RENDER" "$M" "$I" "$TMP/run.csv" png)
pn=$1 pnw=$2 pnb=$3
set -- $(best_render "$OLD_RENDER" "$M" "$I" "$TMP/run.csv" png)
po=$1 pow=$2 pob=$3
row "PNG, 456-frame track, 130 x 79" "$pn" "$po" "$(ratio "$pn" "$po")" ""
row "  the same, frames/s of wall time" "$pnw" "$pow" "$(ratio "$pnw" "$pow")" ""
row "  the same, MB of PNG files" \
    "$(awk -v b="$pnb" 'BEGIN { printf "%.2f", b / 1e6 }')" \
    "$(awk -v b="$pob" 'BEGIN { printf "%.2f", b / 1e6 }')" "" ""
# The large face: the mouth 15 times as large (1950 x 1185), its mesh
# and the track scaled alike; the first 120 frames (a Y4M of 456 would be
# 1.6 GB).
if "$PY" - "$I" "$M" "$TMP/run.csv" "$TMP" <<'PYEOF'
import sys
import cv2
img = cv2.imread(sys.argv[1], cv2.IMREAD_UNCHANGED)
big = cv2.resize(img, (img.shape[1] * 15, img.shape[0] * 15),
                 interpolation=cv2.INTER_LINEAR)
cv2.imwrite(sys.argv[4] + "/big.png", big)
tok = open(sys.argv[2]).read().split()
n = int(tok[0])
out = [str(n)]
for k in range(n):
    x, y = float(tok[1 + 2 * k]), float(tok[2 + 2 * k])
    out.append("%.6f %.6f" % ((x - 0.5) * 15 + 0.5, (y - 0.5) * 15 + 0.5))
out.extend(tok[1 + 2 * n:])
open(sys.argv[4] + "/big-mesh.txt", "w").write(
    out[0] + "\n" + "\n".join(out[1:n + 1]) + "\n" + " ".join(out[n + 1:]) + "\n")
lines = open(sys.argv[3]).read().split("\n")
with open(sys.argv[4] + "/big.csv", "w") as f:
    f.write(lines[0] + "\n")
    for l in lines[1:121]:
        if l:
            f.write(",".join("%.6f" % (15 * float(v)) for v in l.split(",")) + "\n")
PYEOF
then
	BM="$TMP/big-mesh.txt" BI="$TMP/big.png"
	cv_big=$(opencv_fps "$BM" "$BI" "$TMP/big.csv")
	cpp_big=$(opencv_cpp_fps "$BM" "$BI" "$TMP/big.csv")
	set -- $(best_render "$NEW_RENDER" "$BM" "$BI" "$TMP/big.csv" y4m)
	bn=$1 bnw=$2
	set -- $(best_render "$OLD_RENDER" "$BM" "$BI" "$TMP/big.csv" y4m)
	bo=$1 bow=$2
	row "Y4M, 120 frames, 1950 x 1185" "$bn" "$bo" "$(ratio "$bn" "$bo")" "${cv_big:--}"
	row "  the same, frames/s of wall time" "$bnw" "$bow" "$(ratio "$bnw" "$bow")" ""
	row "  OpenCV in C++ (peer), warp alone" "" "" "" "${cpp_big:-no OpenCV}"
	row "  Y4M render / the C++ peer's warp" "$(ratio "$bn" "$cpp_big")" "" "" ""
else
	echo "  (no 1950 x 1185 face: OpenCV is not in $PY)"
fi

# --- the workbench idle on Runs with 1,000 runs --------------------------
idle_ms() { # BIN DB: CPU ms of the workbench in 10 s on Runs, once quiet
	command -v tmux >/dev/null 2>&1 || { echo "-"; return; }
	tmux -L "$SOCK" -f /dev/null new-session -d -x 80 -y 24 \
	    "env TERM=tmux-256color $1 -d $2 tui"
	sleep 1
	tmux -L "$SOCK" send-keys 2
	sleep 20	# the first polls after a change reread; then quiet
	_pid=$(tmux -L "$SOCK" list-panes -F '#{pane_pid}' 2>/dev/null)
	_a=$(awk '{ print $14 + $15 }' "/proc/$_pid/stat" 2>/dev/null)
	sleep 10
	_b=$(awk '{ print $14 + $15 }' "/proc/$_pid/stat" 2>/dev/null)
	tmux -L "$SOCK" kill-server 2>/dev/null
	if [ -n "$_a" ] && [ -n "$_b" ]; then
		echo $(( (_b - _a) * 1000 / $(getconf CLK_TCK) ))
	else
		echo "-"
	fi
}
# Each side's store gets copies of its first run up to 1,000 runs.
# Where the store keeps a run's weights: the row (weights) or, from
# schema version 10, the blob table, named by weights_blob (the copies
# name their first run's: listing reads none of it).
for side in new old; do
	cp "$TMP/$side.db" "$TMP/idle-$side.db"
	w=weights
	[ "$(sqlite3 "$TMP/idle-$side.db" "SELECT count(*) FROM
	    pragma_table_info('run') WHERE name = 'weights_blob'")" = 1 ] &&
		w=weights_blob
	sqlite3 "$TMP/idle-$side.db" "WITH RECURSIVE k(v) AS (SELECT 1 UNION ALL
	    SELECT v + 1 FROM k WHERE v < 1000 - (SELECT count(*) FROM run))
	    INSERT INTO run (name, status, algo, hidden, nets, config, train_set_id,
	    valid_set_id, train_set, valid_set, seed, started, updated, finished,
	    epochs, max_epochs, elapsed_s, best_epoch, best_valid_mse, stop_reason,
	    $w) SELECT 'copy' || k.v, status, algo, hidden, nets, config,
	    train_set_id, valid_set_id, train_set, valid_set, seed, started,
	    updated, finished, epochs, max_epochs, elapsed_s, best_epoch,
	    best_valid_mse, stop_reason, $w FROM run, k
	    WHERE run.id = (SELECT min(id) FROM run)" 2>/dev/null
done
nruns=$(sqlite3 "$TMP/idle-new.db" "SELECT count(*) FROM run")
in=$(idle_ms "$NEW" "$TMP/idle-new.db")
io=$(idle_ms "$OLD" "$TMP/idle-old.db")
echo
row "other" new old "old/new" ""
row "workbench idle on Runs, $nruns runs, ms/10 s" "$in" "$io" "$(ratio "$io" "$in")" ""

# --- describing a long set --------------------------------------------------
# A set of 390,000 frames (tests/mkdata mat big), imported by each binary
# into a store of its own; show and list of it: the most memory (max RSS,
# MB) and the CPU seconds, the worse of show, show --json and list.
desc() {
	_mb=0 _s=0
	for _c in "show big/train" "show big/train --json" "list"; do
		# shellcheck disable=SC2086
		/usr/bin/time -f '%M %U %S' -o "$TMP/desc.t" "$1" -d "$2" $_c \
		    >/dev/null 2>&1 || { echo "- -"; return; }
		read -r _k _u _y <"$TMP/desc.t"
		_mb=$(awk -v a="$_mb" -v k="$_k" 'BEGIN { m = k / 1024; print (m > a ? m : a) }')
		_s=$(awk -v a="$_s" -v u="$_u" -v y="$_y" 'BEGIN { c = u + y; print (c > a ? c : a) }')
	done
	printf '%.1f %.2f\n' "$_mb" "$_s"
}
bn_mb=- bn_s=- bo_mb=- bo_s=-
if [ -x /usr/bin/time ] && "$top_builddir/tests/mkdata" mat big "$TMP/big.mat" 2>/dev/null; then
	for side in new old; do
		if [ "$side" = new ]; then _bin=$NEW; else _bin=$OLD; fi
		"$_bin" -d "$TMP/big-$side.db" init >/dev/null 2>&1 &&
		    "$_bin" -d "$TMP/big-$side.db" import mat "$TMP/big.mat" --name big >/dev/null 2>&1 ||
		    continue
		read -r _m _c <<EOF2
$(desc "$_bin" "$TMP/big-$side.db")
EOF2
		if [ "$side" = new ]; then bn_mb=$_m bn_s=$_c; else bo_mb=$_m bo_s=$_c; fi
	done
	rm -f "$TMP/big.mat" "$TMP"/big-*.db
fi
row "show/list of a 390,000-frame set, MB" "$bn_mb" "$bo_mb" "$(ratio "$bo_mb" "$bn_mb")" ""
row "show/list of a 390,000-frame set, CPU s" "$bn_s" "$bo_s" "$(ratio "$bo_s" "$bn_s")" ""

# --- BLAS threads -------------------------------------------------------------
if [ -x "$top_builddir/bench/bench-blas" ]; then
	echo
	echo "  OpenBLAS, one thread and every processor, on avanim's products"
	echo "  (avanim uses more than one from 1e9 flops, LINALG_THREAD_FLOPS):"
	"$top_builddir/bench/bench-blas" | sed 's/^/  /'
fi

# --- start-up ---------------------------------------------------------------
hn=$(cpu sh -c 'for i in 1 2 3 4 5 6 7 8 9 10; do "$0" help >/dev/null; done' "$NEW")
ho=$(cpu sh -c 'for i in 1 2 3 4 5 6 7 8 9 10; do "$0" help >/dev/null; done' "$OLD")
hs=$(cpu sh -c 'for i in 1 2 3 4 5 6 7 8 9 10; do "$0" -c true; done' /bin/sh)
hn=$(awk -v a="$hn" -v s="$hs" 'BEGIN { printf "%.1f", (a - s) * 100 }')
ho=$(awk -v a="$ho" -v s="$hs" 'BEGIN { printf "%.1f", (a - s) * 100 }')
row "avanim help, CPU ms" "$hn" "$ho" "$(ratio "$ho" "$hn")" ""
row "shared objects loaded by help" "$(LD_DEBUG=libs "$NEW" help 2>&1 >/dev/null | grep -c 'calling init')" \
    "$(LD_DEBUG=libs "$OLD" help 2>&1 >/dev/null | grep -c 'calling init')" "" ""

echo
goal "train 1.5x faster than $BASE" "$(ratio "$to" "$tn" | tr -d x) + 0 >= 1.5"
goal "cv 1.5x faster than $BASE" "$(ratio "$co" "$cn" | tr -d x) + 0 >= 1.5"
goal "the seed-1 track within 1e-9 px of $BASE's" "$diff + 0 <= 1e-9"
goal "Y4M render >= 15000 frames/s (CPU)" "${yn:-0} + 0 >= 15000"
[ -n "${cv_big:-}" ] && goal "Y4M render of the large face >= 3x OpenCV's warp" \
    "${bn:-0} + 0 >= 3 * $cv_big"
[ -n "${cpp_small:-}" ] && echo "  the Y4M render against OpenCV in C++: $(ratio "$yn" "$cpp_small") on the course's face, $(ratio "${bn:-}" "${cpp_big:-}") on the 1950 x 1185 one"
goal "PNG render >= 2x $BASE's" "$(ratio "$pn" "$po" | tr -d x) + 0 >= 2"
goal "workbench idle < 50 ms per 10 s" "${in:-999} + 0 < 50"
goal "avanim help < 8 ms of CPU" "$hn + 0 < 8"
goal "show/list of a 390,000-frame set under 50 MB and 0.1 s" \
    "\"$bn_mb\" != \"-\" && $bn_mb + 0 < 50 && $bn_s + 0 < 0.1"
exit 0
