#!/bin/sh
# bench-choose.sh: how the default was chosen, on the training
# repetitions of the honest split only: sweeps cross-validate recipes on
# utterances 0-69 of mp5/train (repetitions 1-7, 7 folds); repetition 8,
# the honest split's test, is never seen. The leaderboards have ridge
# regression and the neutral mouth beside the recipes. One seed's figure
# moves by 0.02-0.05 px from seed to seed, so each recipe runs on several
# seeds and is judged by their mean. The inputs: w from each frame of
# t-8 .. t+8 and h2 from every second frame of t-12 .. t+12, each in a
# network of its own that learns all three dimensions, beat the former
# shared network on t-10 .. t+10 by 2 steps (w 1.754 against 1.817 over
# seeds 1-4, h2 2.877 against 2.884); taking away each repetition's mean
# input (--center-inputs) made w worse. A committee of 5 beat 3, and 7
# beat 5 (w 1.750, h2 2.867 against 1.754, 2.877; overall lower on each
# seed): the default, now that a committee's networks train at once on
# the 2 cores within the 3 s the default may take on the honest split.
# Adam's rate and patience made no difference with the former inputs;
# with w both ways a patience of 400 is a little lower (w 1.801, h2
# 2.871 against 1.813, 2.874, the rate sweep below), but the default
# trained so takes 5.3 s on the honest split, past its 3 s. The deltas and delta-deltas of the frame's own cepstra, first
# chosen for h1 alone, help w and h2 too (w 1.746, h2 2.848 against
# 1.750, 2.867 over seeds 1-4; overall lower on three of the four):
# the default gives them to every dimension. The figures above were
# measured without them; the sweeps below run with them. Last, w from
# both a committee on the inputs as they are and one on each
# repetition's inputs centred, all averaged (--center-inputs w=both):
# w 1.740 against 1.746 on the inputs as they are alone and 1.748 for a
# committee of 14 of those (as many networks), lower than either on
# three of the four seeds, h2 the same: the default. Its other networks
# are those of --center-inputs none, bit for bit, so the comparison is
# paired. The other sweeps run with it.
: "${AVANIM:?run through make bench}"
. "$(dirname "$0")/lib.sh"
bench_need_ece417
bench_tmp
DB="$TMP/bench.db"
bench_course_store "$DB"
"$AVANIM" -d "$DB" split mp5/train --train 0-69 --name sel >/dev/null || {
	echo "could not set up the store"; exit 0; }

# seed_means FILE: the mean over the seeds of each configuration of the
# leaderboard in FILE.
seed_means() {
	echo "mean over the seeds:"
	awk '/^ *[0-9]+  / {
		n = NF; cfg = ""
		for (i = 2; i <= n - 5; i++)
			if ($i !~ /^seed=/)
				cfg = cfg " " $i
		if (!(cfg in k))
			order[++m] = cfg
		k[cfg]++; w[cfg] += $(n - 4); a[cfg] += $(n - 3)
		b[cfg] += $(n - 2)
	}
	END {
		printf "  %-40s %6s %6s %6s %6s\n", "CONFIGURATION", "SEEDS",
		    "W", "H1", "H2"
		for (j = 1; j <= m; j++) {
			c = order[j]
			printf "  %-40s %6d %6.3f %6.3f %6.3f\n", c, k[c],
			    w[c] / k[c], a[c] / k[c], b[c] / k[c]
		}
	}' "$1"
}

# sweep NAME ARGS...: a sweep on sel/train, its leaderboard and the
# means over its seeds.
sweep() {
	name=$1
	shift
	t0=$(date +%s)
	"$AVANIM" -d "$DB" sweep --on sel/train --reps 7 --jobs 2 "$@" \
	    >"$TMP/$name.txt" 2>&1 || echo "(the sweep failed)"
	cat "$TMP/$name.txt"
	echo
	seed_means "$TMP/$name.txt"
	echo "($(($(date +%s) - t0)) s)"
	echo
}

sweep deltas --grid 'deltas=h1,w/h1,all seed=1,2,3,4'
sweep context --grid 'context=w=10:2/h2=10:2,w=6:1/h2=10:2,w=8:1/h2=10:2,w=8:1/h2=12:2,w=8:1/h2=16:2 seed=1,2,3,4'
sweep center-inputs --grid 'center-inputs=none,w,w/h2,w=both seed=1,2,3,4'
sweep same-size --center-inputs none --grid 'committee=14 seed=1,2,3,4'
sweep committee --grid 'committee=3,5,7 seed=1,2,3,4'
sweep rate --epochs 3000 --context w=10:2,h2=10:2 \
    --grid 'lr=0.003,0.01 patience=100,400 seed=1,2,3'
exit 0
