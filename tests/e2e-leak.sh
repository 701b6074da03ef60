#!/bin/sh
# Nothing of a cross-validation's test repetition reaches the trainer:
# with AVANIM_TRACE_TRAINER the trainer writes what it received (its
# frames, and each repetition's frames and mean targets, the means that
# centring uses). On the course-shaped data the tests make, every fold's
# trainer must have received exactly the other repetitions, as the test
# recomputes them from the MAT-file with its own reader, so a centring
# mean that includes the test repetition cannot be asked for. Then what
# each network of a training learns: its targets per repetition are the
# repetition's own means, or, centred, the pool's mean, for the
# dimensions --center-targets names and for the outputs a joint
# network learns without speaking for them (whenever any centring is
# asked).
. "$top_srcdir/tests/lib.sh"
need_course
PY=${PYTHON3_SYSTEM:-/usr/bin/python3}
[ -x "$PY" ] || skip "no python3 at $PY"
export PYTHONPATH="$top_srcdir/tests"

# checked RC WHAT: pass WHAT with the check's last line when the check
# script exited RC 0, else fail with what it printed.
checked() {
	if [ "$1" -eq 0 ]; then
		pass "$2 ($(tail -n 1 "$TMP/check"))"
	else
		fail "$2: $(head -c 800 "$TMP/check")"
	fi
}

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
reps = mat5.repetitions(audio, visual, silence)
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
	checked $? "by $by: each fold's trainer received the other repetitions only"
done

av split c/train --train 0-69 --valid 70-79 --name s
expect_rc 0 "the course data split for training"
for center in w,h2 h1 none; do
	rm -f "$TMP/trace"
	AVANIM_TRACE_TRAINER="$TMP/trace" av train --train s/train \
	    --valid s/valid --epochs 3 --committee 2 --center-targets $center \
	    --name "c-$center"
	expect_rc 0 "train, centring $center"
	"$PY" - "$MAT" "$TMP/trace" $center >"$TMP/check" 2>&1 <<'PYEOF'
import sys, mat5
sets, silence = mat5.sets(sys.argv[1])
audio, visual = sets['train']
center = [] if sys.argv[3] == 'none' else sys.argv[3].split(',')
dims = ['w', 'h1', 'h2']
reps = mat5.repetitions(audio, visual, silence)
total = sum(f for f, _ in reps)
pool = [sum(f * m[d] for f, m in reps) / total for d in range(3)]
nets, bad, joint_aux = {}, 0, 0
for line in open(sys.argv[2]):
    w = line.split()
    if w[0] != 'net':
        continue
    k = int(w[1])
    if w[2] == 'learns':
        i = w.index('speaks')
        nets[k] = (w[3:i], w[i + 1:], [])
    else:
        nets[k][2].append((int(w[3]) - 1, int(w[5]), [float(x) for x in w[7:]]))
if len(nets) < 2:
    print('MISMATCH: %d networks traced' % len(nets)); sys.exit(1)
for k, (learns, speaks, got) in sorted(nets.items()):
    if len(got) < 7:
        print('MISMATCH net %d: %d repetitions' % (k, len(got))); bad += 1
    for r, frames, means in got:
        if frames != reps[r][0]:
            print('MISMATCH net %d repetition %d: %d frames, not %d' % (k, r + 1, frames, reps[r][0])); bad += 1
        for j, d in enumerate(learns):
            di = dims.index(d)
            centred = d in center or (center and d not in speaks)
            joint_aux += d not in speaks
            want = pool[di] if centred else reps[r][1][di]
            if abs(means[j] - want) > 1e-5:
                print('MISMATCH net %d repetition %d %s: mean target %.6f, want %.6f (%s)'
                      % (k, r + 1, d, means[j], want, 'centred' if centred else 'its own'))
                bad += 1
if joint_aux == 0:
    print('MISMATCH: no joint network learns a dimension it does not speak for'); bad += 1
print('%d networks' % len(nets))
sys.exit(1 if bad else 0)
PYEOF
	checked $? "centring $center: each network's targets are as asked"
done
finish
