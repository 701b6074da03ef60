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
