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

if [ ! -f "$ECE417_DIR/ECE417_MP5_AV_Data.mat" ]; then
	echo "skipped: the ECE417 data is not at $ECE417_DIR"
	exit 0
fi
if [ ! -x "$BW" ]; then
	echo "skipped: $BW is not built (make first)"
	exit 0
fi
TMP=$(mktemp -d "${TMPDIR:-/tmp}/avanim-bench.XXXXXX")
trap 'rm -rf "$TMP"' EXIT

# The tracks: the first 456 frames of av_validate's visual track (real
# speech, silent frames included), and a synthetic one where every
# frame moves every lip vertex (the worst case for avanim, which skips
# triangles that do not move).
"$BW" track "$ECE417_DIR/ECE417_MP5_AV_Data.mat" "$FRAMES" "$TMP/track.csv" || exit 0
awk -v n="$FRAMES" 'BEGIN {
	print "w,h1,h2"
	for (i = 0; i < n; i++)
		printf "%.6f,%.6f,%.6f\n", -3 + 4 * sin(i * 0.13),
		    1.5 * sin(i * 0.07 + 1), 8 + 8 * sin(i * 0.11)
}' >"$TMP/moving.csv"

# One figure from bench-warp's output.
figure() { sed -n "s/^$1 //p" "$2"; }

for t in track moving; do
	mkdir "$TMP/png-$t"
	# Best of three runs: the machine may be busy with other work.
	best=0
	for run in 1 2 3; do
		rm -f "$TMP/png-$t"/*
		"$BW" run "$ECE417_DIR/mesh.txt" "$ECE417_DIR/mouth.png" \
			"$TMP/$t.csv" "$TMP/png-$t" "$TMP/verts-$t.csv" \
			>"$TMP/bw-$t.$run" || exit 0
		fps=$(figure warp_only_fps "$TMP/bw-$t.$run")
		if [ "$fps" -gt "$best" ]; then
			best=$fps
			cp "$TMP/bw-$t.$run" "$TMP/bw-$t"
		fi
	done
done

peer_fps() { sed -n "s/^peer $1 \([0-9.]*\)$/\1/p" "$TMP/peers"; }
if [ -x "$PY" ]; then
	"$PY" "$top_srcdir/bench/bench-warp-peers.py" "$ECE417_DIR/mouth.png" \
		"$ECE417_DIR/mesh.txt" "$TMP/verts-track.csv" 3 >"$TMP/peers" 2>&1
else
	echo "peer skimage skipped: no $PY" >"$TMP/peers"
	echo "peer opencv skipped: no $PY" >>"$TMP/peers"
fi

# The whole export: avanim render into a fresh folder, best of three.
"$AVANIM" -d "$TMP/b.db" init >/dev/null
"$AVANIM" -d "$TMP/b.db" import face --image "$ECE417_DIR/mouth.png" \
	--mesh "$ECE417_DIR/mesh.txt" --name mouth >/dev/null
export_s=""
for run in 1 2 3; do
	t0=$(date +%s.%N)
	"$AVANIM" -d "$TMP/b.db" render --track "$TMP/track.csv" --face mouth \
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
real_fps=$(figure warp_only_fps "$TMP/bw-track")

echo "$(head -1 "$TMP/bw-track") (CPU time of one core, best of 3)"
echo
row() { printf '  %-44s %10s %12s\n' "$1" "$2" "$3"; }
ratio() {
	[ -n "$fastest" ] || { echo "-"; return; }
	awk -v a="$1" -v b="$fastest" 'BEGIN { printf "%.0fx", a / b }'
}
row "" "frames/s" "vs fastest"
row "avanim warp only, av_validate track" "$real_fps" "$(ratio "$real_fps")"
row "avanim warp + PNG, av_validate track" \
	"$(figure warp_png_fps "$TMP/bw-track")" ""
m=$(figure warp_only_fps "$TMP/bw-moving")
row "avanim warp only, every frame moving" "$m" "$(ratio "$m")"
row "avanim warp + PNG, every frame moving" \
	"$(figure warp_png_fps "$TMP/bw-moving")" ""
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
echo
echo "  avanim render, $nfiles PNG frames: ${export_s:-?} s wall (best of 3)"
echo
goal() { if awk "BEGIN { exit !($2) }"; then echo "  $1: met"; else echo "  $1: NOT met"; fi; }
goal "warp >= 20000 frames/s" "$real_fps >= 20000"
[ -n "$fastest" ] && goal "warp >= 50 x the fastest peer ($fastest)" \
	"$real_fps >= 50 * $fastest"
[ -n "$export_s" ] && goal "456-frame PNG export < 1 s" "$export_s < 1"
exit 0
