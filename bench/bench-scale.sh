#!/bin/sh
# bench-scale.sh: avanim on more data and in larger stores, beside the
# avanim of commit $AVANIM_SCALE_BASE (default 62d71b1), built from git in
# a temporary folder. Rows: the CPU of a 456-frame render --format mp4;
# the default recipe's training (epochs capped at $SCALE_EPOCHS, the same
# at every size) and a 28-network run's evaluation on the course data
# tiled 1x, 10x and 100x (bench/tile-mat.py), their growth from 10x to
# 100x as an exponent, and the forward pass alone at 100x (bench-forward);
# CPU times are of the process and its children (the machine may be busy
# with other work: CPU time is what does not depend on that), medians of
# 3. AVANIM_SCALE_OLD names an older avanim already built, instead;
# SCALE_SIZES the tilings (default "1 10 100").
# Never fails the build.
: "${AVANIM:?run through make bench}"
: "${top_srcdir:?run through make bench}"
top_builddir=${top_builddir:-.}
PY=${PYTHON3_SYSTEM:-/usr/bin/python3}
BASE=${AVANIM_SCALE_BASE:-62d71b1}
. "$top_srcdir/bench/lib.sh"
bench_need_ece417
bench_tmp
NEW=$AVANIM

# --- the older avanim, from git ---------------------------------------
OLD=${AVANIM_SCALE_OLD:-}
if [ -n "$OLD" ]; then
	echo "(before: $OLD)"
elif git -C "$top_srcdir" rev-parse --verify -q "$BASE^{commit}" >/dev/null; then
	echo "building $BASE in a temporary folder (about a minute)..."
	mkdir "$TMP/base"
	if (git -C "$top_srcdir" archive "$BASE" | tar -x -C "$TMP/base" &&
	    cd "$TMP/base" && autoreconf -fi && ./configure -q &&
	    make -j2 avanim) >"$TMP/base.log" 2>&1; then
		OLD="$TMP/base/avanim"
	else
		echo "($BASE does not build: no figures before)"
	fi
else
	echo "($top_srcdir is not a git checkout holding $BASE: no figures before)"
fi

# cpu CMD...: CPU seconds (user + system, children and threads) of CMD,
# median of 3.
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
print("failed" if None in t else "%.3f" % sorted(t)[1])
PYEOF
}
row() { printf '  %-46s %10s %10s %8s\n' "$@"; }
ratio() {
	awk -v a="$1" -v b="$2" 'BEGIN { if (a + 0 > 0 && b + 0 > 0)
	    printf "%.2fx", a / b; else printf "-" }'
}
goal() {
	if awk "BEGIN { exit !($2) }"; then echo "  goal $1: met"
	else echo "  goal $1: NOT met"; fi
}

# --- MP4 ----------------------------------------------------------------
# A 456-frame track (the course's test utterance, predicted by ridge) on
# the course's mouth; ffmpeg's own CPU is counted (it is a child).
echo
row "" new old "old/new"
bench_course_store "$TMP/c.db"
"$NEW" -d "$TMP/c.db" import face --image "$ECE417_DIR/mouth.png" \
    --mesh "$ECE417_DIR/mesh.txt" --name mouth >/dev/null &&
"$NEW" -d "$TMP/c.db" train --train mp5/train --valid mp5/validate \
    --algo ridge --name r >/dev/null &&
"$NEW" -d "$TMP/c.db" predict r --on mp5/test -o "$TMP/track.csv" >/dev/null ||
	{ echo "could not make a track"; exit 0; }
if command -v ffmpeg >/dev/null 2>&1; then
	MP4='exec "$0" -d "$1" render --track "$2" --face mouth -o "$3" --format mp4 --replace'
	mn=$(cpu sh -c "$MP4" "$NEW" "$TMP/c.db" "$TMP/track.csv" "$TMP/mp4n")
	mo=-
	if [ -n "$OLD" ]; then
		"$OLD" -d "$TMP/old.db" init >/dev/null &&
		"$OLD" -d "$TMP/old.db" import face --image "$ECE417_DIR/mouth.png" \
		    --mesh "$ECE417_DIR/mesh.txt" --name mouth >/dev/null &&
		mo=$(cpu sh -c "$MP4" "$OLD" "$TMP/old.db" "$TMP/track.csv" "$TMP/mp4o")
	fi
	enc=$(cpu ffmpeg -hide_banner -encoders)
	row "render --format mp4, 456 frames, CPU s" "$mn" "$mo" "$(ratio "$mo" "$mn")"
	row "  (ffmpeg -encoders alone, CPU s)" "$enc" "" ""
	if strace -V >/dev/null 2>&1; then
		lists() { # BIN DB: the ffmpeg runs that list encoders
			[ -n "$1" ] || { echo -; return; }
			strace -f -qq -e trace=execve -o "$TMP/exec.log" sh -c \
			    "$MP4" "$1" "$2" "$TMP/track.csv" "$TMP/mp4s" \
			    >/dev/null 2>&1
			grep -c '"-encoders"' "$TMP/exec.log"
		}
		ln=$(lists "$NEW" "$TMP/c.db")
		row "  ffmpeg runs listing encoders, a render" "$ln" \
		    "$(lists "$OLD" "$TMP/old.db")" ""
		goal "no encoder listing in an MP4 render" "$ln + 0 == 0"
	fi
else
	echo "  (no ffmpeg: no MP4 figures)"
fi

# --- a store of 200 default runs -------------------------------------------
# The course store's default run (28 networks) copied to 200 runs; list
# against list sets (CPU ms, 10 calls, median of 3), and the workbench on
# Runs while another process trains, CPU ms per 10 s (as bench-tui.sh
# reads it: the pane's process in /proc).
echo
"$NEW" -d "$TMP/c.db" train --train mp5/train --valid mp5/validate \
    --name d >/dev/null 2>&1 || { echo "could not train the default"; exit 0; }
# each copy with weights of its own (a BLOB of its own), as a trained run
ncopy=$(( 200 - $(sqlite3 "$TMP/c.db" "SELECT count(*) FROM run") ))
{ echo "BEGIN;"
  k=1
  while [ "$k" -le "$ncopy" ]; do
	echo "INSERT INTO blob (bytes, sha256, data) SELECT bytes, sha256, data
	    FROM blob WHERE id = (SELECT weights_blob FROM run WHERE name = 'd');
	INSERT INTO run (name, status, algo, hidden, nets, config,
	    train_set_id, valid_set_id, train_set, valid_set, seed, started,
	    updated, finished, epochs, max_epochs, elapsed_s, best_epoch,
	    best_valid_mse, stop_reason, frontend, weights_blob)
	    SELECT 'copy$k', status, algo, hidden, nets, config, train_set_id,
	    valid_set_id, train_set, valid_set, seed, started, updated,
	    finished, epochs, max_epochs, elapsed_s, best_epoch,
	    best_valid_mse, stop_reason, frontend, last_insert_rowid()
	    FROM run WHERE name = 'd';"
	k=$((k + 1))
  done
  echo "COMMIT;"; } | sqlite3 "$TMP/c.db" ||
	{ echo "could not copy the runs"; exit 0; }
nruns=$(sqlite3 "$TMP/c.db" "SELECT count(*) FROM run")
L10='for i in 1 2 3 4 5 6 7 8 9 10; do "$0" -d "$1" $2 >/dev/null; done'
ms10() { awk -v a="$1" 'BEGIN { if (a + 0 > 0) printf "%.1f", a * 100; else print "-" }'; }
ln=$(ms10 "$(cpu sh -c "$L10" "$NEW" "$TMP/c.db" list)")
lsn=$(ms10 "$(cpu sh -c "$L10" "$NEW" "$TMP/c.db" "list sets")")
row "list, $nruns runs of 28 networks, CPU ms" "$ln" "" ""
row "  list sets, CPU ms" "$lsn" "" ""
goal "list <= 2x list sets" "\"$ln\" != \"-\" && $ln + 0 <= 2 * ($lsn + 0.5)"
tui_ms() { # BIN DB: CPU ms of the workbench in 10 s on Runs while a run trains
	command -v tmux >/dev/null 2>&1 || { echo "-"; return; }
	_s="avanim-scale-$$"
	tmux -L "$_s" -f /dev/null new-session -d -x 80 -y 24 \
	    "env TERM=tmux-256color $1 -d $2 tui"
	sleep 1
	tmux -L "$_s" send-keys 2
	# validating on the training set with no patience limit: it trains
	# through the 10 s
	"$1" -d "$2" train --train mp5/train --valid mp5/train \
	    --epochs 100000 --patience 100000 --name "busy$$" >/dev/null 2>&1 &
	_tp=$!
	sleep 5		# the run is listed and trains
	_pid=$(tmux -L "$_s" list-panes -F '#{pane_pid}' 2>/dev/null)
	_a=$(awk '{ print $14 + $15 }' "/proc/$_pid/stat" 2>/dev/null)
	sleep 10
	_b=$(awk '{ print $14 + $15 }' "/proc/$_pid/stat" 2>/dev/null)
	kill -0 "$_tp" 2>/dev/null || _a=	# it stopped: no figure
	kill "$_tp" 2>/dev/null
	wait "$_tp" 2>/dev/null
	tmux -L "$_s" kill-server 2>/dev/null
	"$1" -d "$2" delete "busy$$" >/dev/null 2>&1
	if [ -n "$_a" ] && [ -n "$_b" ]; then
		echo $(( (_b - _a) * 1000 / $(getconf CLK_TCK) ))
	else
		echo "-"
	fi
}
tn=$(tui_ms "$NEW" "$TMP/c.db")
row "workbench on Runs while a run trains, ms/10 s" "$tn" "" ""
goal "workbench <= 100 ms per 10 s while a run trains" "\"$tn\" != \"-\" && $tn + 0 <= 100"

# --- more data ----------------------------------------------------------
SCALE_EPOCHS=${SCALE_EPOCHS:-20}
# cpu1 CMD...: CPU seconds of one run of CMD (training at 100x takes
# minutes: once is enough to see its growth).
cpu1() {
	"$PY" - "$@" <<'PYEOF'
import resource, subprocess, sys
r0 = resource.getrusage(resource.RUSAGE_CHILDREN)
p = subprocess.run(sys.argv[1:], stdout=subprocess.DEVNULL,
                   stderr=subprocess.PIPE)
r1 = resource.getrusage(resource.RUSAGE_CHILDREN)
if p.returncode != 0:
    sys.stderr.write(p.stderr.decode(errors="replace")[:300])
    print("failed")
else:
    print("%.3f" % ((r1.ru_utime - r0.ru_utime) + (r1.ru_stime - r0.ru_stime)))
PYEOF
}
# exponent A B: log10(B / A), the growth from 10x to 100x.
exponent() {
	awk -v a="$1" -v b="$2" 'BEGIN { if (a + 0 > 0 && b + 0 > 0)
	    printf "%.2f", log(b / a) / log(10); else printf "-" }'
}
echo
echo "the default recipe on the course data tiled (train --epochs $SCALE_EPOCHS; eval of"
echo "a run trained so at 1x, on the tiled training set), CPU seconds"
printf '  %-8s %10s %10s %10s %10s\n' size frames train eval "old eval"
"$NEW" -d "$TMP/c.db" train --train mp5/train --valid mp5/validate \
    --epochs "$SCALE_EPOCHS" --name e >/dev/null &&
"$NEW" -d "$TMP/c.db" weights export e -o "$TMP/e.txt" ||
	{ echo "could not train at 1x"; exit 0; }
for x in ${SCALE_SIZES:-1 10 100}; do
	"$PY" "$top_srcdir/bench/tile-mat.py" "$MAT" "$TMP/t.mat" "$x" &&
	"$NEW" -d "$TMP/t$x.db" init >/dev/null &&
	"$NEW" -d "$TMP/t$x.db" import mat "$TMP/t.mat" --name t >/dev/null &&
	"$NEW" -d "$TMP/t$x.db" segment t/train --labels 1234567890 >/dev/null &&
	"$NEW" -d "$TMP/t$x.db" weights import "$TMP/e.txt" --name e >/dev/null ||
		{ echo "could not make the ${x}x store"; exit 0; }
	# the older avanim cannot open a store of the newer schema: its own
	if [ -n "$OLD" ] && ! { "$OLD" -d "$TMP/o$x.db" init >/dev/null &&
	    "$OLD" -d "$TMP/o$x.db" import mat "$TMP/t.mat" --name t >/dev/null &&
	    "$OLD" -d "$TMP/o$x.db" segment t/train --labels 1234567890 >/dev/null &&
	    "$OLD" -d "$TMP/o$x.db" weights import "$TMP/e.txt" --name e >/dev/null; }; then
		rm -f "$TMP/o$x.db"
	fi
	rm -f "$TMP/t.mat"
	frames=$(sqlite3 "$TMP/t$x.db" "SELECT frames FROM featureset WHERE name = 't/train'" 2>/dev/null)
	tr=$(cpu1 "$NEW" -d "$TMP/t$x.db" train --train t/train --valid t/validate \
	    --epochs "$SCALE_EPOCHS" --name s)
	ev=$(cpu "$NEW" -d "$TMP/t$x.db" eval e --on t/train)
	eo=-
	[ -f "$TMP/o$x.db" ] && eo=$(cpu "$OLD" -d "$TMP/o$x.db" eval e --on t/train)
	rm -f "$TMP/o$x.db"
	printf '  %-8s %10s %10s %10s %10s\n' "${x}x" "${frames:--}" "$tr" "$ev" "$eo"
	eval "tr$x=\$tr ev$x=\$ev fr$x=\${frames:-0}"
	[ "$x" = 100 ] || rm -f "$TMP/t$x.db"
done
fw=-
if [ -x "$top_builddir/bench/bench-forward" ] && [ "${fr100:-0}" -gt 0 ]; then
	fw=$("$top_builddir/bench/bench-forward" "$TMP/e.txt" "$fr100" |
	    sed -n 's/^forward_cpu_s //p')
fi
xt=$(exponent "$tr10" "$tr100")
xe=$(exponent "$ev10" "$ev100")
echo "  growth from 10x to 100x: train exponent $xt, eval exponent $xe"
echo "  eval at 100x: $ev100 s; its forward pass alone (28 networks, $fr100 frames): $fw s ($(ratio "$ev100" "$fw"))"
goal "the 100x default training runs to the end" \
    "\"${tr100:-failed}\" != \"failed\""
goal "training grows with an exponent <= 1.1" "\"$xt\" != \"-\" && $xt + 0 <= 1.1"
goal "evaluation grows with an exponent <= 1.1" "\"$xe\" != \"-\" && $xe + 0 <= 1.1"
goal "eval at 100x within 3x of its forward pass" \
    "\"$fw\" != \"-\" && ${ev100:-0} + 0 > 0 && ${ev100:-0} + 0 <= 3 * $fw"
rm -f "$TMP/t100.db"
exit 0
