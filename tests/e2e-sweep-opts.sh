#!/bin/sh
# Training options given both to sweep and in its grid: the grid's value
# wins, and the ridge row, like every configuration of the grid, takes
# only what it uses (configurations left the same are one); an option
# given twice in the grid, or that changes no configuration, is refused. The command lines are read
# from --emit, which prints what sweep runs; the ridge row's is run.
. "$top_srcdir/tests/lib.sh"
need_course
course_store

av sweep --on mp5/train --grid 'hidden=2,3' --hidden 7 --emit \
	--shards "$TMP/sh1"
expect_rc 0 "sweep --emit with --hidden and a grid of hidden"
grep -v '/ridge.db' "$TMP/out" >"$TMP/configs"
if [ "$(wc -l <"$TMP/configs")" -eq 2 ] && ! grep -q -- '--hidden 7' "$TMP/configs" &&
    grep -q -- '--hidden 2 ' "$TMP/configs" && grep -q -- '--hidden 3 ' "$TMP/configs"; then
	pass "the grid's hidden wins over sweep's"
else
	fail "configurations: $(cat "$TMP/configs")"
fi

av sweep --on mp5/train --grid 'lr=0.01,0.1' --hidden 7 --algo adam \
	--emit --shards "$TMP/sh2"
expect_rc 0 "sweep --emit with --hidden and a grid of lr"
grep '/ridge.db' "$TMP/out" >"$TMP/ridge"
grep -v '/ridge.db' "$TMP/out" >"$TMP/configs"
if grep -q -- '--hidden' "$TMP/ridge" || grep -q -- '--algo adam' "$TMP/ridge"; then
	fail "the ridge row takes a network's options: $(cat "$TMP/ridge")"
else
	pass "the ridge row leaves out what ridge regression does not use"
fi
[ "$(grep -c -- '--hidden 7' "$TMP/configs")" -eq 2 ] &&
	pass "every configuration has sweep's --hidden" ||
	fail "configurations: $(cat "$TMP/configs")"
# the emitted commands start the program as it was invoked: by its
# absolute path here, so a line runs from any folder with no avanim on
# PATH
case "$(cat "$TMP/ridge")" in
"mkdir -p $TMP/sh2 && $AVANIM -d "*) pass "an emitted line starts the program by the path it was invoked by" ;;
*) fail "the ridge row: $(cat "$TMP/ridge")" ;;
esac
mkdir "$TMP/elsewhere"
(cd "$TMP/elsewhere" && PATH=/usr/bin:/bin sh -c "$(cat "$TMP/ridge")") 2>"$TMP/ridge.err"
[ $? -eq 0 ] && [ -f "$TMP/sh2/ridge.db" ] &&
	pass "the ridge row runs from another folder without avanim on PATH" ||
	fail "the ridge row failed: $(head -c 300 "$TMP/ridge.err")"
# by a relative path it stays that; by a bare name it is avanim
(cd "$(dirname "$AVANIM")" && ./avanim -d "$DB" sweep --on mp5/train \
	--grid 'hidden=2' --emit --shards "$TMP/sh4") >"$TMP/out4" 2>"$TMP/err"
if [ $? -eq 0 ] && [ "$(grep -c ' && \./avanim -d ' "$TMP/out4")" -eq 2 ]; then
	pass "./avanim emits ./avanim"
else
	fail "emitted: $(head -c 300 "$TMP/out4") $(head -c 300 "$TMP/err")"
fi
(PATH="$(dirname "$AVANIM"):$PATH"; avanim -d "$DB" sweep --on mp5/train \
	--grid 'hidden=2' --emit --shards "$TMP/sh4") >"$TMP/out4" 2>"$TMP/err"
if [ $? -eq 0 ] && [ "$(grep -c ' && avanim -d ' "$TMP/out4")" -eq 2 ]; then
	pass "avanim from PATH emits avanim"
else
	fail "emitted: $(head -c 300 "$TMP/out4") $(head -c 300 "$TMP/err")"
fi

# what ridge regression refuses as doing nothing (--lr, --noise) stays
# out of its row, and what it uses (--lambda) goes in
av sweep --on mp5/train --grid 'hidden=2' --lr 0.003 --noise 0.5 --lambda 4 \
	--epochs 30 --patience 4 --check-every 2 --goal 0.5 --seed 3 \
	--emit --shards "$TMP/sh3"
expect_rc 0 "sweep --emit with --lr, --noise, --lambda, --epochs..."
grep '/ridge.db' "$TMP/out" >"$TMP/ridge3"
if grep -q -- '--lambda 4' "$TMP/ridge3" &&
    ! grep -q -- '--lr\|--noise\|--epochs\|--patience\|--check-every\|--goal\|--seed' "$TMP/ridge3"; then
	pass "the ridge row takes --lambda and leaves out --lr, --noise, --epochs, --patience, --check-every, --goal and --seed"
else
	fail "the ridge row: $(cat "$TMP/ridge3")"
fi

# a grid whose configurations are ridge gives them only what ridge uses:
# the networks' options go to the others, and the grid runs
net="--epochs 5 --patience 4 --check-every 2 --goal 0.5 --seed 3 --lr 0.02 --noise 0.5 --hidden 2 --committee 2"
for algo in ridge w=ridge/h1=ridge/h2=ridge; do
	av sweep --on mp5/train --grid "algo=adam,$algo" $net --emit --shards "$TMP/sh5"
	expect_rc 0 "sweep --emit with a grid of algo=adam,$algo and a network's options"
	grep -- "--algo $(echo $algo | tr / ,) --shard" "$TMP/out" >"$TMP/ridge5"
	grep -- '--algo adam --shard' "$TMP/out" >"$TMP/adam5"
	if [ "$(wc -l <"$TMP/ridge5")" -eq 1 ] &&
	    ! grep -q -- '--epochs\|--patience\|--check-every\|--goal\|--seed\|--lr\|--noise\|--hidden\|--committee' "$TMP/ridge5"; then
		pass "the $algo configuration leaves out every option ridge does not use"
	else
		fail "the $algo configuration: $(cat "$TMP/ridge5")"
	fi
	[ "$(grep -o -- '--epochs 5 \|--patience 4 \|--check-every 2 \|--goal 0.5 \|--seed 3 \|--lr 0.02 \|--noise 0.5 \|--hidden 2 \|--committee 2 ' "$TMP/adam5" | wc -l)" -eq 9 ] &&
		pass "the adam configuration has them all" ||
		fail "the adam configuration: $(cat "$TMP/adam5")"
done
av sweep --on mp5/train --grid 'algo=adam,ridge' $net --committee-by valid --jobs 2
expect_rc 0 "sweep with a grid of algo=adam,ridge and a network's options runs"
expect_out '^ *[12] +algo=ridge +[0-9]' "the ridge configuration has its figures"
# configurations that differ only in what ridge does not use are one
av sweep --on mp5/train --grid 'algo=adam,ridge hidden=2,3 seed=1,2' --epochs 5 \
	--emit --shards "$TMP/sh6"
expect_rc 0 "sweep --emit with a grid of algo, hidden and seed"
if [ "$(wc -l <"$TMP/out")" -eq 6 ] &&
    [ "$(grep -c -- '--algo ridge --shard' "$TMP/out")" -eq 1 ] &&
    grep -q -- "--algo ridge --shard $TMP/sh6/config-0005.db" "$TMP/out"; then
	pass "the four adam configurations and one ridge configuration, with the ridge row"
else
	fail "emitted: $(cat "$TMP/out")"
fi
av sweep --on mp5/train --grid 'algo=ridge,adam hidden=2,3' --epochs 5 --committee 1 \
	--jobs 2
expect_rc 0 "sweep with a grid of algo and hidden"
expect_out '^sweep on mp5/train: 3 configurations' "it runs 3 configurations"
expect_out '^ *[123] +algo=ridge +[0-9]' "the ridge configuration is labelled algo=ridge"

store_dump "$TMP/before"
# an option that changes no configuration is refused, as train refuses it
av sweep --on mp5/train --grid 'algo=ridge hidden=2,3'
expect_rc 2 "a grid key no configuration uses is a usage error"
[ "$(head -1 "$TMP/err")" = "avanim: sweep: --grid: hidden changes none of the configurations: ridge regression has no hidden layer" ] &&
	pass "it says why" || fail "stderr: $(head -c 300 "$TMP/err")"
av sweep --on mp5/train --grid 'algo=ridge lambda=1,10' --epochs 5
expect_rc 2 "sweep's own option no configuration uses is a usage error"
[ "$(head -1 "$TMP/err")" = "avanim: sweep: --epochs is for networks trained in epochs, and every dimension is ridge, solved at once (--algo ridge)" ] &&
	pass "it says why, as train does" || fail "stderr: $(head -c 300 "$TMP/err")"
av sweep --on mp5/train --grid 'algo=adam' --lambda 4 --emit --shards "$TMP/sh7"
expect_rc 0 "--lambda for the ridge row alone"
# what train accepts for ridge alone, asking for what it does, is only
# left out
av sweep --on mp5/train --grid 'algo=ridge lambda=1,10' --committee 1 --noise 0 \
	--emit --shards "$TMP/sh8"
expect_rc 0 "--committee 1 and --noise 0 with a grid of ridge alone"
[ "$(wc -l <"$TMP/out")" -eq 3 ] && ! grep -q -- '--committee\|--noise' "$TMP/out" &&
	pass "they are left out of every line" || fail "emitted: $(cat "$TMP/out") $(head -c 300 "$TMP/err")"
av sweep --on mp5/train --grid 'hidden=2 hidden=3'
expect_rc 2 "a key twice in the grid is a usage error"
[ "$(head -1 "$TMP/err")" = "avanim: sweep: --grid: hidden is given twice (give its values once, comma-separated)" ] &&
	pass "it says which key" || fail "stderr: $(cat "$TMP/err")"
av sweep --on mp5/train --grid 'hidden=2 layers=3,3'
expect_rc 2 "--hidden and --layers both in the grid are refused"
store_dump "$TMP/after"
cmp -s "$TMP/before" "$TMP/after" && pass "the store is unchanged" ||
	fail "the store changed"
finish
