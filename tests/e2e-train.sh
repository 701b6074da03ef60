#!/bin/sh
# Training end to end on synthetic sets: train, show, predict, weights
# export and import, determinism, live progress, SIGINT and kill -9.
. "$top_srcdir/tests/lib.sh"

command -v sqlite3 >/dev/null 2>&1 || skip "the sqlite3 program is missing"

# gen N SEED NOISE: audio.csv and visual.csv in $TMP/$4 of N frames: 8
# audio dims uniform in [-1, 1), frames whose first value is at most
# -0.98 silent under --silence -0.98,-2, and a visual track that is a
# smooth function of a few dims (plus NOISE times uniform noise).
gen() {
	mkdir -p "$TMP/$4"
	awk -v n="$1" -v seed="$2" -v noise="$3" -v dir="$TMP/$4" 'BEGIN {
		srand(seed)
		for (t = 0; t < n; t++) {
			line = ""
			for (i = 1; i <= 8; i++) {
				a[i] = rand() * 2 - 1
				line = line (i > 1 ? "," : "") a[i]
			}
			if (t % 9 == 4) { a[1] = -1; sub(/^[^,]*/, "-1", line) }
			print line > (dir "/audio.csv")
			w = 3 * sin(2 * a[2]) + a[3] + noise * (rand() - 0.5)
			h1 = 2 * a[4] * a[5] + noise * (rand() - 0.5)
			e = exp(2 * (a[6] + a[7]))
			h2 = 4 * (e - 1) / (e + 1) + noise * (rand() - 0.5)
			printf "%.10g,%.10g,%.10g\n", w, h1, h2 > (dir "/visual.csv")
		}
	}'
}

import_set() {
	av import csv --audio "$TMP/$1/audio.csv" --visual "$TMP/$1/visual.csv" \
	    --silence -0.98,-2 --name "$2"
	expect_rc 0 "import $2"
}

# field KEY: a top-level number or string of the last av's JSON output.
field() {
	sed -n -e "s/^  \"$1\": \"\(.*\)\",\{0,1\}\$/\1/p" \
	    -e "s/^  \"$1\": \([^\"]*[^\",]\),\{0,1\}\$/\1/p" "$TMP/out" | head -1
}

av init
gen 400 1 0.2 train
gen 150 2 0.2 valid
gen 3000 3 40 big
import_set train syn/train
import_set valid syn/valid
import_set big syn/big

# --- a run, shown and predicted ---
# the course's networks: the frames of these sets are independent of
# each other, so temporal context, which the default uses for real
# speech, has nothing to see
COURSE="--algo rprop --per-dim --context 0 --deltas none --noise 0
    --center-targets none --center-inputs none --committee-by valid
    --check-every 1 --patience 6 --epochs 1000"
av train --train syn/train --valid syn/valid --name r1 --seed 5 $COURSE --committee 5
expect_rc 0 "train r1"
expect_out '^run r1: done \((validation|epochs|gradient)\)' "train prints the result"
av show r1 --json
expect_rc 0 "show r1"
[ "$(field status)" = done ] && pass "r1 is done" || fail "r1 status $(field status)"
[ "$(field has_weights)" = true ] && pass "r1 has weights" || fail "r1 has no weights"
[ "$(field epochs)" -gt 0 ] && pass "r1 recorded epochs" || fail "r1 epochs $(field epochs)"
n=$(grep -c '"valid_mse"' "$TMP/out")
[ "$n" -eq 15 ] && pass "show --json has a curve per network" || fail "$n curves"
av list runs
expect_out '^r1 +done +rprop +20 +[0-9.]+ +syn/train$' "list runs shows r1"
expect_narrow "list runs"
av show r1
expect_out '^algorithm +rprop, hidden 20, 15 networks$' "show r1 gives 5 networks for each of 3 dims"

av predict r1 --on syn/valid -o "$TMP/p1.csv"
expect_rc 0 "predict to a file"
[ "$(head -1 "$TMP/p1.csv")" = "w,h1,h2" ] && pass "track header" || fail "track header $(head -1 "$TMP/p1.csv")"
[ "$(wc -l <"$TMP/p1.csv")" -eq 151 ] && pass "a row per frame" || fail "$(wc -l <"$TMP/p1.csv") rows"
av predict r1 --on syn/valid
cmp -s "$TMP/out" "$TMP/p1.csv" && pass "stdout is the same track" || fail "stdout differs from -o"
# --smooth 1: silent frames are exactly 0
av train --train syn/train --valid syn/valid --name raw --smooth 1 $COURSE
expect_rc 0 "train with --smooth 1"
av predict raw --on syn/valid -o "$TMP/raw.csv"
bad=$(awk -F, 'NR == FNR { s[FNR] = ($1 <= -0.98); next }
	FNR > 1 && s[FNR - 1] && ($1 != 0 || $2 != 0 || $3 != 0)' \
	"$TMP/valid/audio.csv" "$TMP/raw.csv" | wc -l)
sil=$(awk -F, '$1 <= -0.98' "$TMP/valid/audio.csv" | wc -l)
[ "$sil" -gt 0 ] && [ "$bad" -eq 0 ] && pass "the $sil silent frames predict 0" ||
	fail "$bad of $sil silent frames are not 0"
# the unsmoothed track fits the nonlinear w on the speech frames: MSE
# below 0.1, where the best linear fit (ridge) has about 0.26
mse=$(paste -d, "$TMP/valid/audio.csv" "$TMP/valid/visual.csv" |
	awk -F, -v pred="$TMP/raw.csv" 'BEGIN { getline line < pred }
	{ getline line < pred; split(line, p, ",")
	  if ($1 > -0.98) { d = p[1] - $9; s += d * d; n++ } }
	END { printf "%.4f", s / n }')
awk -v m="$mse" 'BEGIN { exit !(m < 0.1) }' && pass "w MSE $mse < 0.1 on speech frames" || fail "w MSE $mse"

# --- weights round trip ---
av weights export r1 -o "$TMP/w1.txt"
expect_rc 0 "weights export"
head -1 "$TMP/w1.txt" | grep -q '^avanim-weights 3$' && pass "weights text header" || fail "weights header"
sed -n 2p "$TMP/w1.txt" | grep -q '^frontend external dims=[0-9]* ' &&
	pass "the weights of a run on CSV features name an external front end" ||
	fail "weights line 2: $(sed -n 2p "$TMP/w1.txt")"
# "-" is standard output, as it is standard input for live --input: no
# file named "-" is made.
(cd "$TMP" && "$AVANIM" -d "$DB" weights export r1 -o - >"$TMP/w1-stdout.txt" 2>"$TMP/err")
rc=$?
expect_rc 0 "weights export -o -"
cmp -s "$TMP/w1.txt" "$TMP/w1-stdout.txt" && [ ! -e "$TMP/-" ] &&
	pass "weights export -o - writes the weights to standard output" ||
	fail "weights export -o -: $(ls "$TMP")"
(cd "$TMP" && "$AVANIM" -d "$DB" predict r1 --on syn/valid -o - >"$TMP/p1-stdout.csv" 2>"$TMP/err")
rc=$?
expect_rc 0 "predict -o -"
cmp -s "$TMP/p1.csv" "$TMP/p1-stdout.csv" && [ ! -e "$TMP/-" ] &&
	pass "predict -o - writes the track to standard output" ||
	fail "predict -o -: $(ls "$TMP")"
av weights import "$TMP/w1.txt" --name r1copy
expect_rc 0 "weights import"
av predict r1copy --on syn/valid -o "$TMP/p2.csv"
cmp -s "$TMP/p1.csv" "$TMP/p2.csv" && pass "imported weights predict the same" || fail "imported weights predict otherwise"
av weights export r1copy -o "$TMP/w2.txt"
cmp -s "$TMP/w1.txt" "$TMP/w2.txt" && pass "export of the import is the same text" || fail "weights text changed"
# An editor's byte order mark, Windows line ends: the same weights.
{ printf '\357\273\277'; sed 's/$/\r/' "$TMP/w1.txt"; } >"$TMP/w1-edited.txt"
av weights import "$TMP/w1-edited.txt" --name r1edited
expect_rc 0 "weights import of a file saved by an editor (a byte order mark, CRLF)"
av weights export r1edited -o "$TMP/w3.txt"
cmp -s "$TMP/w1.txt" "$TMP/w3.txt" && pass "the edited file reads as the same weights" ||
	fail "the edited file's weights differ"
sed 's/^layer 1$/layer 7/' "$TMP/w1.txt" >"$TMP/bad.txt"
store_dump "$TMP/before"
av weights import "$TMP/bad.txt" --name broken
expect_rc 1 "a damaged weights file is refused"
expect_err_line 'bad\.txt: line [0-9]+: the layer number .7.' "the error names the file and line"
store_dump "$TMP/after"
cmp -s "$TMP/before" "$TMP/after" && pass "a refused import leaves the store as it was" || fail "the store changed"

# --- determinism ---
for k in 1 2; do
	av train --train syn/train --valid syn/valid --name same$k --algo adam --seed 9
	expect_rc 0 "train same$k"
	av weights export same$k -o "$TMP/same$k.txt"
done
cmp -s "$TMP/same1.txt" "$TMP/same2.txt" && pass "same seed, same weights" || fail "same seed gave other weights"
sqlite3 "$DB" "SELECT count(DISTINCT b.data) FROM run r JOIN blob b ON b.id = r.weights_blob WHERE r.name IN ('same1', 'same2')" >"$TMP/n"
[ "$(cat "$TMP/n")" = 1 ] && pass "the stored weights are identical" || fail "stored weights differ"

# The networks of a model train at once, a processor each; on one
# processor (taskset) one after the other: the same bits, and the same
# curves in the same order.
if command -v taskset >/dev/null; then
	av train --train syn/train --valid syn/valid --name atonce --seed 9
	expect_rc 0 "train the default recipe on $(nproc) processors"
	ON1="taskset -c 0"
	$ON1 "$AVANIM" -d "$DB" train --train syn/train --valid syn/valid \
	    --name oneby --seed 9 >/dev/null 2>"$TMP/err" ||
		fail "train on one processor: $(cat "$TMP/err")"
	for r in atonce oneby; do
		av weights export $r -o "$TMP/$r.txt"
		sqlite3 "$DB" "SELECT e.net, e.epoch, e.train_mse, e.valid_mse
		    FROM run_epoch e JOIN run r ON r.id = e.run_id
		    WHERE r.name = '$r' ORDER BY e.rowid" >"$TMP/$r.curves"
	done
	cmp -s "$TMP/atonce.txt" "$TMP/oneby.txt" &&
		pass "on $(nproc) processors and on one: the same weights" ||
		fail "the weights trained on one processor differ"
	[ -s "$TMP/oneby.curves" ] && cmp -s "$TMP/atonce.curves" "$TMP/oneby.curves" &&
		pass "and the same curves, network after network" ||
		fail "the curves differ between $(nproc) processors and one"
else
	skip_part "training on one processor (taskset is not installed)"
fi

# --- the default recipe: networks for w and for h2, ridge for h1 ---
av train --train syn/train --valid syn/valid --name dflt
expect_rc 0 "train the default recipe"
cp "$TMP/out" "$TMP/dflt.train"
av list runs
expect_out '^dflt +done +w=adam,h1=ridge,h2=adam +20 +[0-9.]+ +syn/train$' "list runs shows the recipe"
expect_narrow "list runs with the recipe"
# a column has one number of decimals: three, as show's and compare's
odd=$(awk 'NR > 1 && $(NF - 1) != "-" && $(NF - 1) !~ /^[0-9]+\.[0-9][0-9][0-9]$/ { print $1 "=" $(NF - 1) }' "$TMP/out")
[ -z "$odd" ] && pass "list runs: VALID_MSE has three decimals in every row" ||
	fail "list runs: VALID_MSE $odd"
av show dflt
# ridge is solved, not iterated: 0 epochs for h1's network and for each
# member's copy of it, in train's table as in show's, with the same MSE
awk '$1 ~ /^[0-9]+$/ { print $1, $3, $4, $5 }' "$TMP/dflt.train" >"$TMP/dflt.t"
awk '/^NET/ { on = 1; next } on && $1 ~ /^[0-9]+$/ { print $1, $3, $4, $6 } /^$/ { on = 0 }' \
    "$TMP/out" >"$TMP/dflt.s"
[ "$(wc -l <"$TMP/dflt.t")" = 28 ] && cmp -s "$TMP/dflt.t" "$TMP/dflt.s" &&
	pass "train and show give each network the same epochs and MSE" ||
	fail "train and show differ: $(diff "$TMP/dflt.t" "$TMP/dflt.s" | head -4 | tr '\n' ';')"
[ "$(awk '$2 == "h1" && $3 == 0 && $4 == 0' "$TMP/dflt.train" | wc -l)" = 7 ] &&
	pass "the 7 ridge networks for h1 count 0 epochs" ||
	fail "ridge networks: $(awk '$2 == "h1"' "$TMP/dflt.train" | head -2 | tr '\n' ';')"
if grep -q 'not trained' "$TMP/out"; then
	fail "show calls a copy of a ridge model not trained: $(grep 'not trained' "$TMP/out" | head -1)"
else pass "show has a curve for every network, the ridge copies too"; fi
expect_out '^algorithm +w=adam,h1=ridge,h2=adam, hidden 20, 28 networks$' "show gives its 28 networks"
expect_out '^ +1 +w ' "network 1 speaks for w"
expect_out '^ +2 +h1 ' "network 2 for h1"
expect_out '^ +3 +h2 ' "network 3 for h2"
av predict dflt --on syn/valid -o "$TMP/pd.csv"
expect_rc 0 "predict with the default recipe"

# --- what train --help calls a default is what a run given no option
# records: the numbers (patience in epochs: its checks times the epochs
# between), and the dimensions given deltas ---
av show dflt --json
cp "$TMP/out" "$TMP/dflt.json"
av train --help
# one line an option, its wrapped help joined
help_rows "$TMP/out" >"$TMP/rows"
for pair in committee:committee hidden:hidden epochs:epochs seed:seed \
    smooth:smooth lambda:lambda noise:noise check-every:check_every lr:lr \
    patience:max_fail*.check_every; do
	opt=${pair%%:*} key=${pair#*:}
	said=$(sed -n "s/^  --$opt .*(default \([0-9.][0-9.]*\)[;)].*/\1/p" "$TMP/rows")
	got=$(jq -r ".config | [.$key] | map(if type == \"array\" then .[0] else . end) | .[0]" \
	    "$TMP/dflt.json" 2>/dev/null)
	[ -n "$said" ] && awk -v a="$said" -v b="$got" 'BEGIN { exit !(a + 0 == b + 0) }' &&
		pass "--$opt: help's default $said is the run's" ||
		fail "--$opt: help says default '$said', a run given none records '$got'"
done
said=$(sed -n 's/^  --deltas .*(default \([a-z0-9,]*\))$/\1/p' "$TMP/rows")
got=$(jq -r '[.config.inputs | to_entries[] | select(.value | contains("+deltas")) | .key] | join(",")' \
    "$TMP/dflt.json" 2>/dev/null)
[ "$got" = "$(echo "$said" | sed 's/^all$/w,h1,h2/')" ] &&
	pass "--deltas: help's default $said is the run's ($got)" ||
	fail "--deltas: help says default '$said', a run given none has deltas for '$got'"
said=$(sed -n 's/^  --center-inputs .* as \([a-z0-9=,]*\) (the default).*/\1/p' "$TMP/rows")
got=$(jq -r '[(.config.center_inputs[] | . + "=cmn"), (.config.center_inputs_both[] | . + "=both")] | join(",")' \
    "$TMP/dflt.json" 2>/dev/null)
[ -n "$said" ] && [ "$got" = "$said" ] &&
	pass "--center-inputs: help's default $said is the run's" ||
	fail "--center-inputs: help says default '$said', a run given none centres '$got'"

# --- each repetition's mean input taken away, kept with the weights ---
av train --train syn/train --valid syn/valid --name cmn --center-inputs w \
    --committee 2 --epochs 30
expect_rc 0 "train with --center-inputs w"
av show cmn --json
jq -e '.config.center_inputs == ["w"] and (.config.inputs.w | endswith("+cmn")) and (.config.inputs.h2 | endswith("+cmn") | not)' \
    "$TMP/out" >/dev/null && pass "the run records which inputs are centred" ||
	fail "centred inputs not recorded: $(jq -c .config.inputs "$TMP/out")"
# inputs_lines FILE: the weights file's inputs lines, each kind once with
# its count ("2 inputs 8 0 8 0 1 1 0;...")
inputs_lines() {
	grep '^inputs' "$1" | sort | uniq -c | awk '{ $1 = $1; print }' |
	    tr '\n' ';'
}
av weights export cmn -o "$TMP/cmn.txt"
got=$(inputs_lines "$TMP/cmn.txt")
[ "$got" = "2 inputs 8 0 8 0 1 1 0;2 inputs 8 0 8 12 2 1 0;2 inputs 8 0 8 8 1 1 10;" ] &&
	pass "the weights file says which networks centre over 10 utterances" ||
	fail "weights inputs lines: $got"
av predict cmn --on syn/valid -o "$TMP/cmn1.csv"
av weights import "$TMP/cmn.txt" --name cmncopy
av predict cmncopy --on syn/valid -o "$TMP/cmn2.csv"
cmp -s "$TMP/cmn1.csv" "$TMP/cmn2.csv" &&
	pass "imported centring weights predict the same" ||
	fail "imported centring weights predict otherwise"
av train --train syn/train --valid syn/valid --name nocmn --committee 2 \
    --epochs 30 --center-inputs none
av predict nocmn --on syn/valid -o "$TMP/nocmn.csv"
cmp -s "$TMP/cmn1.csv" "$TMP/nocmn.csv" &&
	fail "centring the inputs changed nothing" ||
	pass "centring the inputs changes the prediction"
# both ways (the default for w): a committee on the inputs as they are
# and one on them centred, for w alone; predict averages all of them
av train --train syn/train --valid syn/valid --name both --committee 2 \
    --epochs 30 --center-inputs w=both,h2=cmn --json
expect_rc 0 "train with --center-inputs w=both,h2=cmn"
[ "$(jq -r '.nets | length' "$TMP/out")" = 8 ] &&
	pass "w centred both ways adds a network to each member (8)" ||
	fail "nets: $(jq -c '.nets | length' "$TMP/out")"
av show both --json
jq -e '.config.center_inputs == ["h2"] and .config.center_inputs_both == ["w"] and .config.inputs.w == "context 8+deltas and +cmn" and (.config.inputs.h2 | endswith("+deltas+cmn"))' \
    "$TMP/out" >/dev/null && pass "the run records w both ways and h2 centred" ||
	fail "both ways not recorded: $(jq -c '[.config.inputs, .config.center_inputs, .config.center_inputs_both]' "$TMP/out")"
av show both
expect_out '^ +3 +h2\+cmn ' "show marks the networks on centred inputs (h2+cmn)"
expect_out '^ +4 +w\+cmn ' "and w's second network of each member (w+cmn)"
expect_out '^ +1 +w ' "and not w's first"
av weights export both -o "$TMP/both.txt"
# per member: w as it is, h1 ridge, h2 centred, and w centred
got=$(inputs_lines "$TMP/both.txt")
[ "$got" = "2 inputs 8 0 8 0 1 1 0;2 inputs 8 0 8 12 2 1 10;2 inputs 8 0 8 8 1 1 0;2 inputs 8 0 8 8 1 1 10;" ] &&
	pass "the weights file holds w's networks both ways" ||
	fail "weights inputs lines: $got"
# the w of the whole is the mean of its halves' w: split the file into
# the networks on centred inputs and those on the inputs as they are
# (each half keeps h1's and h2's networks), predict each unsmoothed
av train --train syn/train --valid syn/valid --name both1 --committee 2 \
    --epochs 30 --center-inputs w=both,h2=cmn --smooth 1
av weights export both1 -o "$TMP/both1.txt"
for half in 10 0; do
	awk -v keep=$half '
	# the networks of w (context 8) on the other kind of inputs go
	function flush() {
		if (buf != "" && !drop) { n++; body[n] = buf }
		buf = ""; drop = 0
	}
	/^net [0-9]+$/ { flush(); buf = "\n"; next }
	/^end$/ { flush(); next }
	buf != "" { buf = buf $0 "\n"
		if ($1 == "inputs" && $5 == 8 && $NF != keep) drop = 1
		next }
	{ head[++h] = $0 }
	END { for (i = 1; i <= h; i++)
			print (head[i] ~ /^nets / ? "nets " n : head[i])
		for (i = 1; i <= n; i++) printf "net %d%s", i, body[i]
		print "end" }' "$TMP/both1.txt" >"$TMP/half$half.txt"
	av weights import "$TMP/half$half.txt" --name half$half
	expect_rc 0 "import the half of w's networks with CENTER $half"
	av predict half$half --on syn/valid -o "$TMP/half$half.csv"
done
av predict both1 --on syn/valid -o "$TMP/both1.csv"
bad=$(paste -d, "$TMP/both1.csv" "$TMP/half10.csv" "$TMP/half0.csv" |
    awk -F, 'NR > 1 { d = $1 - ($4 + $7) / 2; if (d < 0) d = -d
	if (d > 1e-9 || $2 != $5 || $2 != $8) n++ } END { print n + 0 }')
[ "$bad" = 0 ] && [ "$(wc -l <"$TMP/both1.csv")" = 151 ] &&
	! cmp -s "$TMP/half10.csv" "$TMP/half0.csv" &&
	pass "w is the mean of its centred and uncentred networks" ||
	fail "$bad frames where w is not the mean of its halves"
av train --train syn/train --valid syn/valid --name bad --center-inputs w=half
expect_rc 2 "--center-inputs w=half is a usage error"
head -1 "$TMP/err" | grep -q 'center-inputs is repetition.*cmn, both or none' &&
	pass "and says what it takes" || fail "stderr: $(head -c 300 "$TMP/err")"
# a version 2 file (no CENTER) still reads, as not centred
sed -e '1s/ 3$/ 2/' -e 's/^\(inputs .*\) 0$/\1/' "$TMP/w1.txt" >"$TMP/w1v2.txt"
av weights import "$TMP/w1v2.txt" --name r1v2
expect_rc 0 "a version 2 weights file imports"
av predict r1v2 --on syn/valid -o "$TMP/p3.csv"
cmp -s "$TMP/p1.csv" "$TMP/p3.csv" &&
	pass "a version 2 file predicts as it did" ||
	fail "a version 2 file predicts otherwise"

# --- ridge, joint, lm ---
av train --train syn/train --valid syn/valid --name ridge --algo ridge --json
expect_rc 0 "train ridge"
[ "$(field stop_reason)" = solved ] && pass "ridge is solved" || fail "ridge stop $(field stop_reason)"
# Ridge has no validation MSE: the table says "-", as list and show do.
av train --train syn/train --valid syn/valid --name ridge-t --algo ridge
expect_rc 0 "train ridge, the table"
if grep -qi nan "$TMP/out"; then fail "ridge's table prints nan: $(head -3 "$TMP/out")"
else pass "ridge's table prints no nan"; fi
expect_out "best valid MSE -$" "ridge's summary line has no valid MSE"
expect_out "^ +1 +[^ ]+ +0 +0 +[0-9.]+ +- +solved$" "ridge's networks show 0 epochs and - for VALID_MSE"
expect_out "^run ridge-t: done \(solved\) after 0 epochs " "a ridge run counts no epochs"
av train --train syn/train --valid syn/valid --name joint --joint --layers 8,4 --algo lm --committee 1 --context 0 --deltas none --center-inputs none
expect_rc 0 "train a joint two-layer LM network"
av show joint --json
hidden=$(tr -d ' \n' <"$TMP/out" | sed -n 's/^{[^[]*"hidden":\(\[[0-9,]*\]\).*/\1/p')
[ "$(field nets)" = 1 ] && [ "$hidden" = "[8,4]" ] && pass "joint run has 1 network 8,4" || fail "joint: nets $(field nets) hidden $hidden"
grep -q '"mu": \[' "$TMP/out" && ! grep -A2 '"mu": \[' "$TMP/out" | grep -q null &&
	pass "LM records mu" || fail "LM mu missing"
av predict joint --on syn/valid -o "$TMP/pj.csv"
expect_rc 0 "predict with the joint run"

# --- usage and bad data ---
store_dump "$TMP/before"
av train --train syn/train --valid syn/valid --smooth 2
expect_rc 2 "--smooth 2 is bad usage"
av train --train syn/train
expect_rc 2 "--valid is required"
av train --train syn/train --valid syn/valid --name r1
expect_rc 1 "a taken name is refused"
av train --train nosuch --valid syn/valid
expect_rc 1 "a missing set is refused"
av train --train syn/big --valid syn/valid --algo lm --hidden 4096
expect_rc 1 "an LM system too big is refused before the run begins"
# an option no dimension's algorithm reads is refused, not ignored
av train --train syn/train --valid syn/valid --algo rprop --lr 0.1
expect_rc 2 "--lr without adam is bad usage"
[ "$(head -1 "$TMP/err")" = "avanim: train: --lr is Adam's learning rate, and no dimension is trained with adam (--algo rprop)" ] &&
	pass "and says --lr is Adam's" || fail "stderr: $(head -c 300 "$TMP/err")"
av train --train syn/train --valid syn/valid --algo lm --noise 0.5
expect_rc 2 "--noise with lm alone is bad usage"
[ "$(head -1 "$TMP/err")" = "avanim: train: --noise is for adam, rprop and gd, and ridge and lm ignore it (--algo lm)" ] &&
	pass "and says lm ignores it" || fail "stderr: $(head -c 300 "$TMP/err")"
av train --train syn/train --valid syn/valid --algo adam --lambda 3
expect_rc 2 "--lambda without ridge is bad usage"
[ "$(head -1 "$TMP/err")" = "avanim: train: --lambda is ridge regression's penalty, and no dimension is ridge (--algo adam)" ] &&
	pass "and says --lambda is ridge's" || fail "stderr: $(head -c 300 "$TMP/err")"
# ridge alone is solved at once from no initial weights: what counts,
# stops or checks epochs, and the seed, do nothing for it (the seed was
# checked to change none of its predictions, by either --committee-by)
for opt in "epochs 30" "patience 4" "check-every 2" "goal 0.5"; do
	av train --train syn/train --valid syn/valid --algo ridge --${opt% *} ${opt#* }
	expect_rc 2 "--${opt% *} with ridge alone is bad usage"
	[ "$(head -1 "$TMP/err")" = "avanim: train: --${opt% *} is for networks trained in epochs, and every dimension is ridge, solved at once (--algo ridge)" ] &&
		pass "and says ridge has no epochs" || fail "stderr: $(head -c 300 "$TMP/err")"
done
av train --train syn/train --valid syn/valid --algo ridge --seed 4
expect_rc 2 "--seed with ridge alone is bad usage"
[ "$(head -1 "$TMP/err")" = "avanim: train: --seed draws a network's initial weights and noise, and every dimension is ridge, which has neither (--algo ridge)" ] &&
	pass "and says ridge has no initial weights" || fail "stderr: $(head -c 300 "$TMP/err")"
av cv --on syn/train --reps 4 --algo ridge --epochs 30
expect_rc 2 "cv: --epochs with ridge alone is bad usage"
# its members would be one solution of the same frames, by either
# --committee-by: a committee of them is refused, not recorded as 1
for by in repetition valid; do
	av train --train syn/train --valid syn/valid --algo w=ridge,h1=ridge,h2=ridge \
	    --committee 3 --committee-by $by
	expect_rc 2 "--committee 3 with ridge alone, by $by, is bad usage"
	[ "$(head -1 "$TMP/err")" = "avanim: train: --committee averages members that start and stop differently, and every dimension is ridge, whose members would all be one solution of the same frames (--algo ridge)" ] &&
		pass "and says its members would be one" || fail "stderr: $(head -c 300 "$TMP/err")"
done
av cv --on syn/train --reps 4 --algo ridge --committee 2
expect_rc 2 "cv: --committee 2 with ridge alone is bad usage"
store_dump "$TMP/after"
cmp -s "$TMP/before" "$TMP/after" && pass "refused trainings leave the store as it was" || fail "the store changed"
# --committee 1 is what ridge alone is
av train --train syn/train --valid syn/valid --algo ridge --committee 1 --name ridge-c1 --json
expect_rc 0 "--committee 1 with ridge alone"
av show ridge-c1 --json
grep -q '"committee": 1,' "$TMP/out" && pass "the run records a committee of 1" ||
	fail "show: $(grep committee "$TMP/out")"
# with one dimension not ridge, they are that network's
av train --train syn/train --valid syn/valid --algo w=ridge,h1=rprop,h2=ridge \
    --epochs 5 --seed 4 --patience 4 --check-every 2 --goal 0.5 --committee 2 --name mixed-opts
expect_rc 0 "--epochs, --seed, --committee... with one dimension not ridge"
av predict nosuch --on syn/valid
expect_rc 1 "predict with a missing run"

# --- live progress, SIGINT, kill -9 ---
# A slow run that keeps improving: a big network memorising noise, with
# the training set as its validation set.
start_slow() {
	"$AVANIM" -d "$DB" train --train syn/big --valid syn/big --name "$1" \
	    --hidden 60 --epochs 10000000 --goal 0 >"$TMP/slow.out" \
	    2>"$TMP/slow.err" &
	pid=$!
	i=0
	while [ $i -lt 100 ]; do
		av show "$1" --json
		[ "$(field status)" = running ] && [ "$(field epochs)" -gt 0 ] && return 0
		sleep 0.1
		i=$((i + 1))
	done
	return 1
}

if start_slow live; then
	e1=$(field epochs)
	sleep 1
	av show live --json
	e2=$(field epochs)
	[ "$(field status)" = running ] && [ "$e2" -gt "$e1" ] &&
		pass "a second process sees the epochs advance ($e1, $e2)" ||
		fail "epochs did not advance: $e1, $e2, $(field status)"
	kill -INT $pid
	wait $pid
	rc=$?
	[ $rc -eq 1 ] && pass "SIGINT ends train with 1" || fail "SIGINT: exit $rc"
	av show live --json
	[ "$(field status)" = stopped ] && [ "$(field stop_reason)" = signal ] &&
		[ "$(field has_weights)" = true ] &&
		pass "SIGINT leaves a stopped run with weights" ||
		fail "after SIGINT: $(field status) $(field stop_reason) $(field has_weights)"
	# stopped in its first networks of 21: the others never trained
	av predict live --on syn/valid -o "$TMP/pl.csv"
	expect_rc 1 "a run stopped before all its networks trained is refused"
else
	fail "the slow run never showed as running: $(cat "$TMP/slow.err")"
	kill -9 $pid 2>/dev/null
	wait $pid
fi
[ "$(sqlite3 "$DB" 'PRAGMA integrity_check')" = ok ] && pass "integrity after SIGINT" || fail "integrity after SIGINT"

if start_slow killed; then
	kill -9 $pid
	wait $pid
	[ "$(sqlite3 "$DB" 'PRAGMA integrity_check')" = ok ] && pass "integrity after kill -9" || fail "integrity after kill -9"
	av show killed --json
	expect_rc 0 "the store opens after kill -9"
	[ "$(field status)" = failed ] && pass "the killed run shows failed" || fail "killed run: $(field status)"
else
	fail "the second slow run never showed as running"
	kill -9 $pid 2>/dev/null
	wait $pid
fi
finish
