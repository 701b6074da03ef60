#!/bin/sh
# make-seeds.sh MKDATA OUTDIR: write the seed corpus of every fuzz target,
# OUTDIR/TARGET/*: tiny valid files and truncations of them.
set -eu
mkdata=$1
out=$2
mkdir -p "$out/csv" "$out/mesh" "$out/image" "$out/matfile"

# truncations FILE: FILE cut at a few offsets, beside it.
truncations() {
	size=$(wc -c <"$1")
	for cut in 1 7 $((size / 3)) $((size / 2)) $((size - 1)); do
		[ "$cut" -gt 0 ] && [ "$cut" -lt "$size" ] || continue
		head -c "$cut" "$1" >"$1.cut$cut"
	done
}

printf 'w,h1,h2\n0,0,0\n1.5,-2,3e-1\n' >"$out/csv/header.csv"
printf '1,2\r\n3,4\r\n' >"$out/csv/crlf.csv"
printf ' 1 , 2 \n\n\n' >"$out/csv/spaces.csv"
printf '1,2\n3,nan\n' >"$out/csv/nan.csv"
printf '1,2,3\n4,5\n' >"$out/csv/ragged.csv"
truncations "$out/csv/header.csv"

printf '4\n1 1\n11 1\n11 11\n1 11\n2\n1 2 3\n1 3 4\n' >"$out/mesh/square.txt"
printf '3\n1 1\n5 5\n9 9\n1\n1 2 3\n' >"$out/mesh/flat.txt"
printf '3\n1 1\n5 1\n1 5\n1\n1 2 4\n' >"$out/mesh/range.txt"
truncations "$out/mesh/square.txt"

"$mkdata" png 9 7 1 "$out/image/gray.png"
"$mkdata" png 5 4 3 "$out/image/rgb.png"
"$mkdata" jpg 16 8 1 "$out/image/gray.jpg"
"$mkdata" jpg 8 8 3 "$out/image/rgb.jpg"
for f in "$out"/image/*.png "$out"/image/*.jpg; do truncations "$f"; done

"$mkdata" mat ok "$out/matfile/ok.mat"
"$mkdata" mat test-nan "$out/matfile/nan.mat"
"$mkdata" mat no-visual-field "$out/matfile/nofield.mat"
"$mkdata" mat zlib "$out/matfile/zlib.mat"
truncations "$out/matfile/zlib.mat"
truncations "$out/matfile/ok.mat"

# MATLAB v7.3 (HDF5) files, written by libmatio itself, and truncations.
mkdir -p "$out/mat73"
"$mkdata" mat v73 "$out/mat73/ok.mat"
truncations "$out/mat73/ok.mat"

# WAV: 16 samples of 16-bit mono at 8000 Hz; the same claiming far more
# data than it has; a 2-channel 32-bit float one; truncations.
mkdir -p "$out/wav"
wavhead() {	# wavhead CHANNELS FORMAT BITS RATE-BYTES BYTERATE-BYTES ALIGN DATASIZE
	printf 'RIFF\044\000\000\000WAVEfmt \020\000\000\000'
	printf "$2\000$1\000$4$5$6\000$3\000data$7"
}
{ wavhead '\001' '\001' '\020' '\100\037\000\000' '\200\076\000\000' '\002' \
	'\040\000\000\000'
  printf '\000\000\377\177\000\200\001\000\000\020\000\360\377\377\000\000'
  printf '\000\001\000\002\000\003\000\004\000\005\000\006\000\007\000\010'
} >"$out/wav/pcm16.wav"
{ wavhead '\001' '\001' '\020' '\100\037\000\000' '\200\076\000\000' '\002' \
	'\377\377\377\177'
  printf '\000\000\377\177\000\200\001\000'
} >"$out/wav/claims-more.wav"
{ wavhead '\002' '\003' '\040' '\100\037\000\000' '\000\372\000\000' '\010' \
	'\020\000\000\000'
  printf '\000\000\200\077\000\000\200\277\000\000\300\177\000\000\000\000'
} >"$out/wav/float-nan.wav"
truncations "$out/wav/pcm16.wav"

# Rig files: a good one, and a few broken ones.
mkdir -p "$out/rig"
printf 'avanim-rig 1\nvertices 4\nneutral 0 0 0\nclamp h2 -5 25\n# the jaw\nparam w\n1 -0.5 0\n2 0.5 0\nparam h2\n3 0 1\n4 0 1\n' >"$out/rig/good.rig"
printf 'avanim-rig 1\nvertices 4\nparam w\n9 1 1\n' >"$out/rig/range.rig"
printf 'avanim-rig 2\n' >"$out/rig/version.rig"
truncations "$out/rig/good.rig"

# Weights: what avanim itself exports for a tiny run, when it is given.
mkdir -p "$out/weights"
if [ -n "${3:-}" ] && [ -x "$3" ]; then
	wdb="$out/weights-store.db"
	awk 'BEGIN { for (t = 0; t < 40; t++) printf "%g,%g\n", sin(t / 5), cos(t / 7) }' >"$out/wa.csv"
	awk 'BEGIN { for (t = 0; t < 40; t++) printf "%g,%g,%g\n", sin(t / 5), 0, t % 3 }' >"$out/wv.csv"
	"$3" -d "$wdb" init >/dev/null &&
	"$3" -d "$wdb" import csv --audio "$out/wa.csv" --visual "$out/wv.csv" --name s >/dev/null &&
	"$3" -d "$wdb" train --train s --valid s --hidden 2 --epochs 3 --name w >/dev/null 2>&1 &&
	"$3" -d "$wdb" weights export w -o "$out/weights/tiny.txt" >/dev/null &&
	"$3" -d "$wdb" train --train s --valid s --layers 3,2 --joint --epochs 2 --name j >/dev/null 2>&1 &&
	"$3" -d "$wdb" weights export j -o "$out/weights/joint.txt" >/dev/null
	rm -f "$wdb" "$wdb-wal" "$wdb-shm" "$out/wa.csv" "$out/wv.csv"
	for f in "$out"/weights/*.txt; do [ -f "$f" ] && truncations "$f"; done
fi
