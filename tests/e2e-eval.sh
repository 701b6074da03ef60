#!/bin/sh
# eval, compare and cv on course-shaped data. The figures avanim prints are
# recomputed here from predict's CSV and the MAT-file, read by the test's
# own reader (tests/mat5.py), with the utterances found by the test's own
# segmentation.
. "$top_srcdir/tests/lib.sh"
need_course
PY=${PYTHON3_SYSTEM:-/usr/bin/python3}
[ -x "$PY" ] || skip "no python3 at $PY"
export PYTHONPATH="$top_srcdir/tests"

av init
av import mat "$MAT" --name mp5
av segment mp5/train --labels 1234567890
av segment mp5/validate --labels 1234567890
expect_rc 0 "label the sets"
# a long source's name is cut to fit 80 columns; show has it whole
av list sets
expect_narrow "list sets"
expect_out '^mp5/validate +.* made_course_av_dat[a-z_.]*\.\.\.$' "list sets cuts the source's name, marked"
av train --train mp5/train --valid mp5/validate --name r1 --epochs 60
expect_rc 0 "train r1"
av train --train mp5/train --valid mp5/validate --name ridge --algo ridge
expect_rc 0 "train a ridge run"

# The table: ten digit rows, the overall row, the neutral reference.
av eval r1 --on mp5/validate
expect_rc 0 "eval r1 --on mp5/validate"
cp "$TMP/out" "$TMP/table"
rows=$(grep -cE '^[0-9] +[0-9]+ ' "$TMP/table")
[ "$rows" -eq 10 ] && pass "ten digit rows" || fail "$rows digit rows: $(cat "$TMP/table")"
digits=$(grep -E '^[0-9] +[0-9]+ ' "$TMP/table" | cut -c1 | tr -d '\n')
[ "$digits" = 1234567890 ] && pass "digits in label order" || fail "digits '$digits'"
grep -qE '^overall +[0-9]+ ' "$TMP/table" && pass "the overall row with its speech frames" ||
	fail "no overall row: $(cat "$TMP/table")"
grep -qE '^neutral +[0-9]+ ' "$TMP/table" && pass "the neutral row" || fail "no neutral row"
grep -q '█' "$TMP/table" && pass "bars in block characters" || fail "no bars"

av eval r1 --on mp5/validate --json
expect_rc 0 "eval --json"
cp "$TMP/out" "$TMP/eval.json"
av predict r1 --on mp5/validate -o "$TMP/track.csv"
expect_rc 0 "predict r1 to CSV"

# Recompute every RMSE from the CSV and the MAT-file.
"$PY" - "$MAT" "$TMP/track.csv" "$TMP/eval.json" >"$TMP/check" 2>&1 <<'PYEOF'
import json, math, sys, mat5
sets, silence = mat5.sets(sys.argv[1])
audio, visual = sets['validate']
rows = [l.strip().split(',') for l in open(sys.argv[2]) if l.strip()]
if rows[0][0] == 'w':
    rows = rows[1:]
pred = [[float(x) for x in r] for r in rows]
ev = json.load(open(sys.argv[3]))
speech = mat5.speech_mask(audio, silence)
utts = mat5.utterances(speech)
n = len(audio)
bad = 0
def check(what, got, want, tol=1e-9):
    global bad
    if got is None or abs(got - want) > tol:
        print('MISMATCH %s: avanim %r, test %r' % (what, got, want))
        bad += 1
    else:
        print('ok %s %.12f' % (what, want))
def rmse(frames, d, zero=False):
    s = sum(((0 if zero else pred[t][d]) - visual[t][d]) ** 2 for t in frames)
    return math.sqrt(s / len(frames))
def rmse_all(frames, zero=False):
    return math.sqrt(sum(rmse(frames, d, zero) ** 2 for d in range(3)) / 3)
def corr(frames, d):
    x = [visual[t][d] for t in frames]; y = [pred[t][d] for t in frames]
    mx = sum(x) / len(x); my = sum(y) / len(y)
    sxy = sum((a - mx) * (b - my) for a, b in zip(x, y))
    sxx = sum((a - mx) ** 2 for a in x); syy = sum((b - my) ** 2 for b in y)
    return sxy / math.sqrt(sxx * syy)
if len(pred) != n:
    print('MISMATCH: %d predicted frames, %d in the set' % (len(pred), n)); sys.exit(1)
frames = [t for t in range(n) if speech[t]]
check('frames', ev['overall']['frames'], len(frames), 0)
for d, k in enumerate(('w', 'h1', 'h2')):
    check('overall rmse ' + k, ev['overall']['rmse'][k], rmse(frames, d))
    check('overall corr ' + k, ev['overall']['corr'][k], corr(frames, d))
    check('neutral rmse ' + k, ev['neutral']['rmse'][k], rmse(frames, d, True))
check('overall rmse all', ev['overall']['rmse']['all'], rmse_all(frames))
# Digits: the frames of utterance k run to the start of utterance k+1.
labels = '1234567890'
if [g['label'] for g in ev['digits']] != list(labels):
    print('MISMATCH digit labels', [g['label'] for g in ev['digits']]); bad += 1
for k, (a, b) in enumerate(utts):
    end = utts[k + 1][0] if k + 1 < len(utts) else n
    fr = [t for t in range(a, end) if speech[t]]
    g = ev['digits'][k]
    check('digit %s frames' % g['label'], g['frames'], len(fr), 0)
    for d, key in enumerate(('w', 'h1', 'h2')):
        check('digit %s rmse %s' % (g['label'], key), g['rmse'][key], rmse(fr, d))
    check('digit %s neutral' % g['label'], g['neutral_rmse']['all'], rmse_all(fr, True))
sys.exit(1 if bad else 0)
PYEOF
if [ $? -eq 0 ]; then
	pass "overall, neutral and per-digit figures equal the test's from predict's CSV (1e-9): $(grep -c '^ok' "$TMP/check") checks"
else
	fail "figures differ: $(grep -v '^ok' "$TMP/check" | head -5 | tr '\n' ' ')"
fi

# Stored: list and show.
av list evals
expect_out '^eval-1 +eval +r1 +mp5/validate +[0-9]+ ' "list evals shows the evaluation"
av show eval-1 --json
cmp -s "$TMP/out" "$TMP/eval.json" && pass "show --json gives the stored JSON" ||
	fail "show --json differs from eval --json"
av show eval-1
rows=$(grep -cE '^[0-9] +[0-9]+ ' "$TMP/out")
[ "$rows" -eq 10 ] && grep -qE '^overall +[0-9]+ ' "$TMP/out" &&
	pass "show eval-1 prints the same table" || fail "show eval-1: $(head -c 300 "$TMP/out")"

# Refusals.
store_dump "$TMP/before"
av eval r1 --on mp5/test
expect_rc 1 "eval on a set without a visual track"
expect_err_line "mp5/test has no visual track" "the message says so"
av eval nosuchrun --on mp5/validate
expect_rc 1 "eval of a run that does not exist"
av eval r1
expect_rc 2 "eval without --on"
store_dump "$TMP/after"
cmp -s "$TMP/before" "$TMP/after" && pass "failed evals store nothing" ||
	fail "the store changed"

# compare: best of each row marked, the same figures as eval.
av compare r1 ridge --on mp5/validate
expect_rc 0 "compare r1 ridge"
expect_narrow "compare, its table and its legend"
grep -qE '^rmse all ' "$TMP/out" && grep -qE '^digit 5 ' "$TMP/out" &&
	pass "compare has dimension and digit rows" || fail "compare: $(head -c 300 "$TMP/out")"
marked=$(grep -E '^(rmse|corr|digit) ' "$TMP/out" | grep -c '\*')
total=$(grep -cE '^(rmse|corr|digit) ' "$TMP/out")
[ "$marked" -eq "$total" ] && [ "$total" -eq 18 ] && pass "each of the 18 rows has its best marked" ||
	fail "$marked of $total rows marked"
av compare r1 ridge r1 --on mp5/validate
expect_rc 2 "compare with a run named twice"
[ "$(head -1 "$TMP/err")" = "avanim: compare: run r1 is named twice" ] &&
	pass "it says which" || fail "stderr: $(head -c 300 "$TMP/err")"
av compare r1 ridge --on mp5/validate --json
"$PY" - "$TMP/out" "$TMP/eval.json" <<'PYEOF' && pass "compare --json agrees with eval and picks the best" || fail "compare --json is inconsistent"
import json, sys
c = json.load(open(sys.argv[1])); e = json.load(open(sys.argv[2]))
r1 = [r for r in c['runs'] if r['run'] == 'r1'][0]
assert abs(r1['overall']['rmse']['all'] - e['overall']['rmse']['all']) < 1e-12
for k in ('w', 'h1', 'h2', 'all'):
    best = min(c['runs'], key=lambda r: r['overall']['rmse'][k])['run']
    assert c['best']['rmse'][k] == best, k
PYEOF

# cv with ridge (fast): 8 folds by repetition; the held-out frames are
# every speech frame of the utterance spans, and the neutral reference
# is their root mean square, both computed here.
av cv --on mp5/train --by repetition --algo ridge --json
expect_rc 0 "cv --algo ridge"
cp "$TMP/out" "$TMP/cv.json"
"$PY" - "$MAT" "$TMP/cv.json" >"$TMP/check" 2>&1 <<'PYEOF'
import json, math, sys, mat5
sets, silence = mat5.sets(sys.argv[1])
audio, visual = sets['train']
cv = json.load(open(sys.argv[2]))
speech = mat5.speech_mask(audio, silence)
utts = mat5.utterances(speech)
frames = [t for t in range(utts[0][0], len(audio)) if speech[t]]
assert cv['kind'] == 'cv' and cv['reps'] == 8 and len(cv['folds']) == 8
assert cv['overall']['frames'] == len(frames), (cv['overall']['frames'], len(frames))
for d, k in enumerate(('w', 'h1', 'h2')):
    want = math.sqrt(sum(visual[t][d] ** 2 for t in frames) / len(frames))
    assert abs(cv['neutral']['rmse'][k] - want) < 1e-9, k
    pooled = math.sqrt(sum(f['frames'] * f['rmse'][k] ** 2 for f in cv['folds'])
                       / sum(f['frames'] for f in cv['folds']))
    assert abs(cv['overall']['rmse'][k] - pooled) < 1e-9, k
assert [f['test_rep'] for f in cv['folds']] == list(range(1, 9))
# the committee stops on training repetitions: no repetition is set
# aside for validation
assert all('valid_rep' not in f for f in cv['folds'])
assert [g['label'] for g in cv['digits']] == list('1234567890')
assert sum(g['frames'] for g in cv['digits']) == len(frames)
print('ok')
PYEOF
if [ $? -eq 0 ]; then pass "cv pools the 8 held-out repetitions"
else fail "cv figures: $(tail -3 "$TMP/check" | tr '\n' ' ')"; fi
av list evals
expect_out '^eval-[0-9]+ +cv +- +mp5/train ' "the cv is stored"
cvid=$(awk '$2 == "cv" { print $1 }' "$TMP/out" | tail -1)
# A sync score among them: the errors' table as it was, then under a
# blank line the sync scores' own, with the score show gives.
av eval --sync r1 --on mp5/validate
expect_rc 0 "eval --sync r1"
syncid=$(sed -n 's/^\(eval-[0-9]*\): sync of .*/\1/p' "$TMP/out")
coh=$(sed -n 's/^coherence  *\([^ ]*\) .*/\1/p' "$TMP/out")
for what in "list evals" list; do
	av $what
	awk -v id="$syncid" -v coh="$coh" '
	    /^EVAL +KIND +RUN +SET +FRAMES +RMSE W / { errs = NR }
	    errs && !blank && $1 ~ /^eval-/ && $2 == "sync" { mixed = 1 }
	    errs && !blank && /^$/ { blank = NR }
	    blank == NR - 1 && /^EVAL +TRACK +SET +FRAMES +COH +Z +P +LAG$/ { head = NR }
	    head && $1 == id && $2 == "r1" && $3 == "mp5/validate" && $5 == coh { row = 1 }
	    END { exit !(errs && blank && head && row && !mixed) }' "$TMP/out" &&
		pass "$what: the errors, then the sync score $syncid in its own table (coherence $coh)" ||
		fail "$what: $(head -c 900 "$TMP/out")"
	[ "$what" = list ] || expect_narrow "$what"
done
av show "$cvid"
expect_out '^folds +8, by repetition' "show $cvid names the folds"
expect_out '^training +(ridge|[^ ]+, hidden ([0-9,]+|none)), [0-9.]+ s for all folds$' "show $cvid says hidden as show RUN does (none for ridge alone)"
grep -qE '^overall +[0-9]+ ' "$TMP/out" && pass "show $cvid has the pooled table" ||
	fail "show $cvid: $(head -c 300 "$TMP/out")"
av cv --on mp5/train --algo ridge
folds=$(grep -cE '^ +[1-8] +[1-8] +the rest +[0-9]+ +[0-9]+ ' "$TMP/out")
[ "$folds" -eq 8 ] && pass "cv prints one line per fold" || fail "$folds fold lines: $(head -c 400 "$TMP/out")"
av cv --on mp5/train --algo ridge --committee-by valid
folds=$(grep -cE '^ +[1-8] +[1-8] +[1-8] +[0-9]+ +[0-9]+ ' "$TMP/out")
[ "$folds" -eq 8 ] && pass "by valid, each fold names its validation repetition" ||
	fail "$folds fold lines: $(head -c 400 "$TMP/out")"
# EPOCHS adds up the fold's networks: one network of 2 members, 3 each
av cv --on mp5/train --algo adam --hidden 2 --epochs 3 --committee 2 --context 0 \
	--deltas none --center-inputs none
[ "$(grep -cE '^ +[1-8] +[1-8] +the rest +[0-9]+ +[0-9]+ +.* 6$' "$TMP/out")" -eq 8 ] &&
	expect_out "^EPOCHS: those of all the fold's networks, added up \(--epochs bounds each\)\.$" \
	"6 epochs a fold, and the line under the table says they are added up" ||
	fail "cv: $(head -c 900 "$TMP/out")"
av cv --on mp5/train --reps 7 --algo ridge
expect_rc 1 "80 utterances in 7 repetitions"
expect_err_line "80 utterances do not make 7 repetitions" "the message says why"
av cv --on mp5/train --by speaker
expect_rc 2 "--by another kind"
# without --reps the folds are the repetitions of 10 utterances that
# train counts: 4 for 40 utterances, not 8 of 5
av split mp5/train --train 0-39 --name four
av cv --on four/train --algo ridge --json
expect_rc 0 "cv on 40 utterances"
"$PY" -c 'import json, sys; cv = json.load(open(sys.argv[1])); sys.exit(not (cv["reps"] == 4 and len(cv["folds"]) == 4))' "$TMP/out" &&
	pass "4 folds, one a repetition" || fail "cv: $(head -c 300 "$TMP/out")"
av split mp5/train --train 0-44 --name odd
av cv --on odd/train --algo ridge
expect_rc 1 "cv on 45 utterances without --reps"
expect_err_line '^avanim: cv: odd/train: 45 utterances are not repetitions of 10 \(give their number with --reps\)$' \
	"it asks for --reps"
av cv --on odd/train --algo ridge --reps 5
expect_rc 0 "cv on 45 utterances with --reps 5"
av split mp5/train --train 0-19 --name two
av cv --on two/train --algo ridge
expect_rc 1 "cv on 2 repetitions"
expect_err_line '^avanim: cv: two/train: 20 utterances are 2 repetitions of 10, and cross-validation needs 3 \(or give their number with --reps\)$' \
	"it says 3 are needed"
# sweep likewise, and says how many folds cv made
av sweep --on four/train --grid 'lambda=1,10' --algo ridge
expect_rc 0 "sweep on 40 utterances"
expect_out '^sweep on four/train: 2 configurations, 4 folds each$' "sweep says 4 folds"
av sweep --on four/train --grid 'lambda=1,10' --algo ridge --emit
if [ "$(wc -l <"$TMP/out")" -eq 3 ] && ! grep -q -- '--reps' "$TMP/out"; then
	pass "sweep --emit leaves the folds to cv"
else
	fail "emitted: $(cat "$TMP/out")"
fi
finish
