#!/bin/sh
# bench-train-speed.sh: how long the default recipe takes on the course
# data: train (mp5/train, mp5/validate beside it, seed 1) and cv by
# repetition on mp5/train (8 folds), wall and CPU seconds (user + system,
# every thread), medians of 3. The goals are wall times on an idle
# 2-core machine: train under 2 s, cv under 15 s; the load average before
# the runs is printed, since on a busy machine the wall time is not the
# program's alone. When OPENBLAS_CORETYPE picks OpenBLAS's kernels, the
# same rows follow with OpenBLAS's own choice. Never fails the build.
: "${AVANIM:?run through make bench}"
PY=${PYTHON3_SYSTEM:-/usr/bin/python3}
. "$(dirname "$0")/lib.sh"
bench_need_ece417
bench_tmp
DB="$TMP/bench.db"
bench_course_store "$DB"

# timed CMD...: "WALL CPU" in seconds, medians of 3 runs of CMD (each
# figure its own median), or "failed".
timed() {
	"$PY" - "$@" <<'PYEOF'
import resource, subprocess, sys, time
def once():
    r0 = resource.getrusage(resource.RUSAGE_CHILDREN)
    t0 = time.monotonic()
    p = subprocess.run(sys.argv[1:], stdout=subprocess.DEVNULL,
                       stderr=subprocess.PIPE)
    t1 = time.monotonic()
    r1 = resource.getrusage(resource.RUSAGE_CHILDREN)
    if p.returncode != 0:
        sys.stderr.write(p.stderr.decode(errors="replace")[:300])
        return None
    return (t1 - t0, (r1.ru_utime - r0.ru_utime) +
            (r1.ru_stime - r0.ru_stime))
t = [once() for _ in range(3)]
if None in t:
    print("failed failed")
else:
    print("%.2f %.2f" % (sorted(x[0] for x in t)[1],
                         sorted(x[1] for x in t)[1]))
PYEOF
}
row() { printf '  %-44s %8s %8s\n' "$@"; }
goal() {
	if awk -v w="$2" -v g="$3" 'BEGIN { exit !(w + 0 > 0 && w + 0 < g) }'; then
		echo "  goal: $1 under $3 s wall: met ($2 s)"
	else
		echo "  goal: $1 under $3 s wall: NOT met ($2 s)"
	fi
}

# rows: the train and cv rows of the present environment, $label after
# their names.
rows() {
	set -- $(timed "$AVANIM" -d "$DB" train --train mp5/train \
	    --valid mp5/validate --seed 1)
	tw=$1
	row "default train, mp5/train$label" "$1" "$2"
	set -- $(timed "$AVANIM" -d "$DB" cv --on mp5/train --by repetition)
	cw=$1
	row "default cv, 8 folds of mp5/train$label" "$1" "$2"
}

echo "load average before: $(cut -d' ' -f1-3 /proc/loadavg 2>/dev/null)" \
    "on $(nproc 2>/dev/null) processors"
row "" "WALL_S" "CPU_S"
label=
rows
goal "train" "$tw" 2
goal "cv" "$cw" 15
if [ -n "${OPENBLAS_CORETYPE:-}" ]; then
	echo "OPENBLAS_CORETYPE=$OPENBLAS_CORETYPE here; OpenBLAS's own choice:"
	label=" (own)"
	keep=$OPENBLAS_CORETYPE
	unset OPENBLAS_CORETYPE
	rows
	OPENBLAS_CORETYPE=$keep
	export OPENBLAS_CORETYPE
fi
echo "load average after: $(cut -d' ' -f1-3 /proc/loadavg 2>/dev/null)"
