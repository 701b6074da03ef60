#!/bin/sh
# bench-warp.sh: the rig and warp over all 456 frames of a track on the
# ECE417 mouth (130 x 79): avanim's warp alone and with PNG writing, in
# frames a second of one core, side by side with scikit-image's
# PiecewiseAffineTransform + warp and OpenCV's per-triangle warpAffine on
# the same deformed meshes in the same run, and the wall time of a whole
# 456-frame PNG export by avanim render.
#
# Environment (set by make bench): AVANIM, top_srcdir, top_builddir,
# ECE417_DIR, PYTHON3_SYSTEM. Prints a table; never fails.

: "${AVANIM:?run through make bench}"
: "${top_srcdir:?run through make bench}"
: "${top_builddir:=$top_srcdir}"
PY=${PYTHON3_SYSTEM:-/usr/bin/python3}
BW="$top_builddir/bench/bench-warp"
FRAMES=456
MAT="$ECE417_DIR/ECE417_MP5_AV_Data.mat"

if [ ! -f "$MAT" ]; then
	echo "skipped: the ECE417 data is not at $ECE417_DIR"
	exit 0
fi
if [ ! -x "$BW" ]; then
	echo "skipped: $BW is not built (make first)"
	exit 0
fi
TMP=$(mktemp -d "${TMPDIR:-/tmp}/avanim-bench.XXXXXX")
trap 'rm -rf "$TMP"' EXIT
DB="$TMP/b.db"

# The tracks, 456 frames each:
#   run       what a ridge mapping trained on av_train predicts for
#             testAudio (456 frames), as avanim predict writes it;
#   validate  the first 456 frames of av_validate's visual track (real
#             speech, silent frames included);
#   moving    synthetic, every frame moving every lip vertex: the worst
#             case for avanim, which skips triangles that do not move.
"$AVANIM" -d "$DB" init >/dev/null
"$AVANIM" -d "$DB" import face --image "$ECE417_DIR/mouth.png" \
	--mesh "$ECE417_DIR/mesh.txt" --name mouth >/dev/null
tracks=""
if "$AVANIM" -d "$DB" import mat "$MAT" --name mp5 >/dev/null 2>&1 &&
    "$AVANIM" -d "$DB" train --train mp5/train --valid mp5/validate \
	--algo ridge --name bench >/dev/null 2>&1 &&
    "$AVANIM" -d "$DB" predict bench --on mp5/test -o "$TMP/run.csv" \
	>/dev/null 2>&1; then
	tracks="run"
else
	echo "(no trained track: train or predict is not in this build)"
fi
"$BW" track "$MAT" "$FRAMES" "$TMP/validate.csv" || exit 0
tracks="$tracks validate moving"
awk -v n="$FRAMES" 'BEGIN {
	print "w,h1,h2"
	for (i = 0; i < n; i++)
		printf "%.6f,%.6f,%.6f\n", -3 + 4 * sin(i * 0.13),
		    1.5 * sin(i * 0.07 + 1), 8 + 8 * sin(i * 0.11)
}' >"$TMP/moving.csv"
first=${tracks%% *}

# One figure from bench-warp's output.
figure() { sed -n "s/^$1 //p" "$2"; }

for t in $tracks; do
	# Best of three runs, each into a fresh folder: the machine may be
	# busy with other work.
	best=0
	for run in 1 2 3; do
		mkdir "$TMP/png-$t-$run"
		"$BW" run "$ECE417_DIR/mesh.txt" "$ECE417_DIR/mouth.png" \
			"$TMP/$t.csv" "$TMP/png-$t-$run" "$TMP/verts-$t.csv" \
			>"$TMP/bw-$t.$run" || exit 0
		fps=$(figure warp_only_fps "$TMP/bw-$t.$run")
		if [ "$fps" -gt "$best" ]; then
			best=$fps
			cp "$TMP/bw-$t.$run" "$TMP/bw-$t"
		fi
		rm -rf "$TMP/png-$t-$run"
	done
done

# The peers warp the first track's frames.
peer_fps() { sed -n "s/^peer $1 \([0-9.]*\)$/\1/p" "$TMP/peers"; }
if [ -x "$PY" ]; then
	"$PY" "$top_srcdir/bench/bench-warp-peers.py" "$ECE417_DIR/mouth.png" \
		"$ECE417_DIR/mesh.txt" "$TMP/verts-$first.csv" 3 >"$TMP/peers" 2>&1
else
	echo "peer skimage skipped: no $PY" >"$TMP/peers"
	echo "peer opencv skipped: no $PY" >>"$TMP/peers"
fi

# The whole export: avanim render of the first track into a fresh
# folder, best of three.
export_s=""
for run in 1 2 3; do
	t0=$(date +%s.%N)
	"$AVANIM" -d "$DB" render --track "$TMP/$first.csv" --face mouth \
		-o "$TMP/export-$run" >/dev/null 2>"$TMP/render.err" || {
		echo "avanim render failed: $(cat "$TMP/render.err")"; break; }
	t1=$(date +%s.%N)
	s=$(echo "$t0 $t1" | awk '{ printf "%.3f", $2 - $1 }')
	if [ -z "$export_s" ] || awk "BEGIN { exit !($s < $export_s) }"; then
		export_s=$s
	fi
done
nfiles=$(ls "$TMP/export-1" 2>/dev/null | grep -c '^frame_')

sk=$(peer_fps skimage)
cv=$(peer_fps opencv)
fastest=$(printf '%s\n%s\n' "$sk" "$cv" | grep . | sort -g | tail -1)
first_fps=$(figure warp_only_fps "$TMP/bw-$first")

echo "$(head -1 "$TMP/bw-$first") (CPU time of one core, best of 3)"
echo
row() { printf '  %-46s %10s %11s\n' "$1" "$2" "$3"; }
ratio() {
	[ -n "$fastest" ] || { echo "-"; return; }
	awk -v a="$1" -v b="$fastest" 'BEGIN { printf "%.0fx", a / b }'
}
row "" "frames/s" "vs fastest"
for t in $tracks; do
	case $t in
	run) what="trained run's track" ;;
	validate) what="av_validate track" ;;
	moving) what="every frame moving" ;;
	esac
	f=$(figure warp_only_fps "$TMP/bw-$t")
	row "avanim warp only, $what" "$f" "$(ratio "$f")"
	row "avanim warp + PNG, $what" "$(figure warp_png_fps "$TMP/bw-$t")" ""
done
if [ -n "$sk" ]; then
	row "scikit-image PiecewiseAffineTransform+warp" "$sk" ""
else
	echo "  scikit-image: $(grep '^peer skimage' "$TMP/peers" | sed 's/^peer skimage //')"
fi
if [ -n "$cv" ]; then
	row "OpenCV per-triangle warpAffine" "$cv" ""
else
	echo "  OpenCV: $(grep '^peer opencv' "$TMP/peers" | sed 's/^peer opencv //')"
fi
grep -v '^peer ' "$TMP/peers" | sed 's/^/  (peers) /'
echo "  (the peers warp the $first track's frames)"
echo
echo "  avanim render, $nfiles PNG frames: ${export_s:-?} s wall (best of 3)"
echo
goal() { if awk "BEGIN { exit !($2) }"; then echo "  $1: met"; else echo "  $1: NOT met"; fi; }
goal "warp >= 20000 frames/s ($first)" "$first_fps >= 20000"
[ -n "$fastest" ] && goal "warp >= 50 x the fastest peer, $fastest ($first)" \
	"$first_fps >= 50 * $fastest"
[ -n "$export_s" ] && goal "456-frame PNG export < 1 s" "$export_s < 1"
exit 0
