#!/bin/sh
# Hostile inputs for the importers that the foundation's bad-input test
# does not cover: weights files, sound files, rig files and tracks. Each
# must fail with exit 1 and one line naming the file, without a crash,
# and leave the store's content exactly as it was.
. "$top_srcdir/tests/lib.sh"
MKDATA="$(dirname "$AVANIM")/tests/mkdata"
[ -x "$MKDATA" ] || skip "tests/mkdata is not built"

av init
awk 'BEGIN { for (t = 0; t < 60; t++) printf "%.6f,%.6f,%.6f\n", sin(t / 5), cos(t / 7), (t % 9) / 9 }' >"$TMP/a.csv"
awk 'BEGIN { for (t = 0; t < 60; t++) printf "%.6f,%.6f,%.6f\n", 2 * sin(t / 5), -cos(t / 7), t % 3 }' >"$TMP/v.csv"
av import csv --audio "$TMP/a.csv" --visual "$TMP/v.csv" --name s
expect_rc 0 "a small set"
av train --train s --valid s --hidden 3 --epochs 20 --name good
expect_rc 0 "a small run"
av weights export good -o "$TMP/good.txt"
expect_rc 0 "its weights exported"

# --- weights files -------------------------------------------------------
W="$TMP/good.txt"
size=$(wc -c <"$W")
n=0
for cut in 1 12 40 $((size / 3)) $((size / 2)) $((size - 3)); do
	head -c $cut "$W" >"$TMP/wcut$cut.txt"
	expect_refused "cut$cut\.txt" "weights cut at $cut bytes" weights import "$TMP/wcut$cut.txt" --name x
	n=$((n + 1))
done
sed 's/^nets [0-9]*/nets 999999999/' "$W" >"$TMP/wnets.txt"
sed '0,/^layers /s/^layers .*/layers 60 99999999 1/' "$W" >"$TMP/whuge.txt"
sed '0,/^layers /s/^layers .*/layers 3 0 1/' "$W" >"$TMP/wzero.txt"
awk 'NR == 20 { $1 = "nan" } { print }' "$W" >"$TMP/wnan.txt"
awk 'NR == 20 { $1 = "1e999" } { print }' "$W" >"$TMP/winf.txt"
awk 'NR == 20 { $1 = "seven" } { print }' "$W" >"$TMP/wword.txt"
sed '1s/.*/avanim-weights 9/' "$W" >"$TMP/wversion.txt"
{ cat "$W"; echo "1 2 3"; } >"$TMP/wextra.txt"
printf '\000\001\002\377garbage' >"$TMP/wbin.txt"
: >"$TMP/wempty.txt"
for f in wnets whuge wzero wnan winf wword wversion wextra wbin wempty; do
	expect_refused "$f\.txt" "weights file $f" weights import "$TMP/$f.txt" --name x
	n=$((n + 1))
done
mkfifo "$TMP/wfifo"
expect_refused "wfifo: not a regular file" "weights file that is a FIFO" weights import "$TMP/wfifo" --name x
expect_refused "$TMP: not a regular file" "weights file that is a directory" weights import "$TMP" --name x
pass "$((n + 2)) malformed weights files refused"

# --- sound files ---------------------------------------------------------
"$MKDATA" png 4 4 1 "$TMP/image.wav"
printf 'RIFF\377\377\377\177WAVEfmt \020\000\000\000\001\000\001\000\100\037\000\000\200\076\000\000\002\000\020\000data\377\377\377\177\000\000' >"$TMP/claims.wav"
printf 'RIFF\044\000\000\000WAVEfmt \020\000\000\000\001\000\000\000\100\037\000\000\200\076\000\000\002\000\020\000data\000\000\000\000' >"$TMP/nochan.wav"
printf 'RIFF\044\000\000\000WAVEfmt \020\000\000\000\001\000\001\000\000\000\000\000\000\000\000\000\002\000\020\000data\000\000\000\000' >"$TMP/norate.wav"
printf 'RIFF\044\000\000\000WAVEfmt \020\000\000\000\001\000\001\000\100\037\000\000\200\076\000\000\002\000\020\000data\000\000\000\000' >"$TMP/nosamples.wav"
head -c 30 "$TMP/claims.wav" >"$TMP/cut.wav"
head -c 4000 /dev/urandom >"$TMP/random.wav"
: >"$TMP/empty.wav"
odd="$TMP/dir with space/é"
mkdir -p "$odd"
cp "$TMP/random.wav" "$odd/bad sound.wav"
for f in image claims nochan norate nosamples cut random empty; do
	expect_refused "$f\.wav" "sound file $f" import wav "$TMP/$f.wav" --name x
done
expect_refused "bad sound\.wav" "a bad sound file at an odd path" import wav "$odd/bad sound.wav" --name x
mkfifo "$TMP/sfifo"
expect_refused "sfifo: not a regular file" "sound file that is a FIFO" import wav "$TMP/sfifo" --name x
expect_refused "$TMP: not a regular file" "sound file that is a directory" import wav "$TMP" --name x

# --- rig files -----------------------------------------------------------
printf '4\n1 1\n20 1\n20 20\n1 20\n2\n1 2 3\n1 3 4\n' >"$TMP/m.txt"
"$MKDATA" png 30 30 1 "$TMP/img.png"
printf 'avanim-rig 1\nvertices 4\nparam w\n1 -0.5 0\n2 0.5 0\n' >"$TMP/good.rig"
av import face --image "$TMP/img.png" --mesh "$TMP/m.txt" --rig "$TMP/good.rig" --name f
expect_rc 0 "a face with a good rig file"
printf 'avanim-rig 2\nvertices 4\n' >"$TMP/r-version.rig"
printf 'avanim-rig 1\nvertices 5\nparam w\n1 1 0\n' >"$TMP/r-count.rig"
printf 'avanim-rig 1\nvertices 4\nparam w\n9 1 0\n' >"$TMP/r-range.rig"
printf 'avanim-rig 1\nvertices 4\nparam w\n1 1 0\n1 2 0\n' >"$TMP/r-twice.rig"
printf 'avanim-rig 1\nvertices 4\nparam mouth\n1 1 0\n' >"$TMP/r-param.rig"
printf 'avanim-rig 1\nvertices 4\nparam w\n1 nan 0\n' >"$TMP/r-nan.rig"
printf 'avanim-rig 1\nvertices 4\nparam w\n1 1\n' >"$TMP/r-short.rig"
printf 'avanim-rig 1\nvertices 4\nclamp w 5 -5\nparam w\n1 1 0\n' >"$TMP/r-clamp.rig"
printf 'avanim-rig 1\nvertices 4\nwobble 3\n' >"$TMP/r-word.rig"
printf 'avanim-rig 1\nvertices 99999999999\n' >"$TMP/r-huge.rig"
: >"$TMP/r-empty.rig"
printf '\000\377\001' >"$TMP/r-bin.rig"
for f in r-version r-count r-range r-twice r-param r-nan r-short r-clamp r-word r-huge r-empty r-bin; do
	expect_refused "$f\.rig" "rig file $f" import face --image "$TMP/img.png" --mesh "$TMP/m.txt" --rig "$TMP/$f.rig" --name y
done

# --- tracks for render -----------------------------------------------------
printf 'w,h1,h2\n0,0,0\n1,2\n' >"$TMP/t-ragged.csv"
printf 'w,h1\n0,0\n1,2\n' >"$TMP/t-two.csv"
printf 'w,h1,h2\n0,0,nan\n' >"$TMP/t-nan.csv"
printf 'w,h1,h2\n' >"$TMP/t-empty.csv"
printf 'w,h1,h2\n0,0,1e300\n' >"$TMP/t-huge.csv"
for f in t-ragged t-two t-nan t-empty; do
	expect_refused "$f\.csv" "track $f" render --track "$TMP/$f.csv" --face f -o "$TMP/out-$f"
	[ -e "$TMP/out-$f/frame_0000.png" ] && fail "track $f: frames were written"
done

# --- MATLAB v7.3 (HDF5) MAT-files, whole and damaged -----------------------
# libmatio's own writer makes the file; 120 damaged copies (a byte changed
# at a random place, with a fixed seed, or cut short) must each be refused
# with one line of avanim's, no diagnostics of libhdf5's, no crash.
"$MKDATA" mat v73 "$TMP/v73.mat" || fail "mkdata mat v73"
expect_refused "v73\.mat: a MATLAB v7\.3 \(HDF5\) MAT-file.*-v7" "a v7.3 MAT-file" import mat "$TMP/v73.mat" --name v
size=$(wc -c <"$TMP/v73.mat")
awk -v n="$size" 'BEGIN { srand(7); for (i = 0; i < 120; i++) printf "%d %d %d\n", i % 4, int(rand() * n), int(rand() * 255) + 1 }' >"$TMP/v73.plan"
bad=0
while read -r how off val; do
	f="$TMP/v73-damaged.mat"
	if [ "$how" = 0 ]; then
		head -c "$off" "$TMP/v73.mat" >"$f"
	else
		cp "$TMP/v73.mat" "$f"
		printf "$(printf '\\%03o' "$val")" | dd of="$f" bs=1 seek="$off" conv=notrunc 2>/dev/null
	fi
	"$AVANIM" -d "$DB" import mat "$f" --name v >"$TMP/out" 2>"$TMP/err"
	rc=$?
	if [ "$rc" -ne 1 ] || [ "$(wc -l <"$TMP/err")" -ne 1 ] || ! grep -q "^avanim: import: .*v73-damaged.mat" "$TMP/err"; then
		bad=$((bad + 1))
		fail "v7.3 damaged ($how $off $val): exit $rc: $(head -c 300 "$TMP/err")"
	fi
done <"$TMP/v73.plan"
[ "$bad" -eq 0 ] && pass "120 damaged v7.3 MAT-files refused with one line each"
finish
