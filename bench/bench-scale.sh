#!/bin/sh
# bench-scale.sh: avanim on more data and in larger stores, beside the
# avanim of commit $AVANIM_SCALE_BASE (default 62d71b1), built from git in
# a temporary folder. Rows: the CPU of a 456-frame render --format mp4;
# CPU times are of the process and its children (the machine may be busy
# with other work: CPU time is what does not depend on that), medians of
# 3. AVANIM_SCALE_OLD names an older avanim already built, instead.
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
exit 0
