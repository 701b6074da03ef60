#!/bin/sh
# Nothing of a cross-validation's test repetition reaches the trainer:
# with AVANIM_TRACE_TRAINER the trainer writes what it received (its
# frames, and each repetition's frames and mean targets, the means that
# centring uses). On the course-shaped data the tests make, every fold's
# trainer must have received exactly the other repetitions, as the test
# recomputes them from the MAT-file with its own reader, so a centring
# mean that includes the test repetition cannot be asked for.
. "$top_srcdir/tests/lib.sh"
need_course
PY=${PYTHON3_SYSTEM:-/usr/bin/python3}
[ -x "$PY" ] || skip "no python3 at $PY"
export PYTHONPATH="$top_srcdir/tests"

av init
av import mat "$MAT" --name c
av segment c/train --labels 1234567890
expect_rc 0 "the course data is imported"
for by in repetition valid; do
	rm -f "$TMP/trace"
	AVANIM_TRACE_TRAINER="$TMP/trace" av cv --on c/train --epochs 3 \
	    --committee 2 --committee-by $by --center-targets repetition
	expect_rc 0 "cv, the committee stopping by $by"
	"$PY" - "$MAT" "$TMP/trace" $by >"$TMP/check" 2>&1 <<'PYEOF'
import sys, mat5
sets, silence = mat5.sets(sys.argv[1])
audio, visual = sets['train']
by = sys.argv[3]
speech = mat5.speech_mask(audio, silence)
utts = mat5.utterances(speech)
n = len(audio)
# repetition r: utterances 10r .. 10r+9, from the first one's first
# speech frame to the frame before the next repetition's first utterance
reps = []
for r in range(8):
    lo = utts[10 * r][0]
    hi = utts[10 * r + 10][0] if r < 7 else n
    frames = [t for t in range(lo, hi) if speech[t]]
    reps.append((len(frames), [sum(visual[t][d] for t in frames) / len(frames)
                                for d in range(3)]))
folds = []
for line in open(sys.argv[2]):
    w = line.split()
    if w[0] == 'fold':
        folds.append((int(w[4]) - 1, []))
    elif w[0] == 'repetition':
        folds[-1][1].append((int(w[3]), [float(x) for x in w[5:8]]))
bad = 0
if len(folds) != 8:
    print('MISMATCH: %d folds traced' % len(folds)); sys.exit(1)
for test, got in folds:
    # with a committee by repetition every other repetition is trained
    # on; else the one after the test repetition is the validation set,
    # pooled after the others
    want = [r for r in range(8) if r != test]
    if by == 'valid':
        v = (test + 1) % 8
        want = [r for r in want if r != v] + [v]
    if len(got) != len(want):
        print('MISMATCH fold %d: %d repetitions received' % (test + 1, len(got)))
        bad += 1
        continue
    for (frames, mean), r in zip(got, want):
        wf, wm = reps[r]
        if frames != wf or any(abs(a - b) > 1e-5 for a, b in zip(mean, wm)):
            print('MISMATCH fold %d: received %d frames mean %s, repetition %d has %d mean %s'
                  % (test + 1, frames, mean, r + 1, wf, wm))
            bad += 1
    tf, tm = reps[test]
    for frames, mean in got:
        if frames == tf and all(abs(a - b) <= 1e-5 for a, b in zip(mean, tm)):
            print('LEAK fold %d: the test repetition reached the trainer' % (test + 1))
            bad += 1
print('checked %d folds' % len(folds))
sys.exit(1 if bad else 0)
PYEOF
	if [ $? -eq 0 ]; then
		pass "by $by: each fold's trainer received the other repetitions only ($(tail -n 1 "$TMP/check"))"
	else
		fail "by $by: $(head -c 800 "$TMP/check")"
	fi
done
finish
