# cv-fann.py MAT FANN_TRAIN DIR: FANN's network under the folds of
# "avanim cv --on mp5/train --by repetition": fold r tests on repetition
# r (utterances 10r .. 10r+9 with their spans), stops on the next one
# and trains on the other six, as the course's network does there. The
# fold's frames are written as CSV in DIR for fann-train, which trains
# one RPROP network per dimension and writes the test track (silent
# frames 0, smoothed over 3 frames). Prints the pooled RMSE over the
# held-out speech frames: "FRAMES W H1 H2 ALL", ALL over the three.
import math
import os
import subprocess
import sys

sys.path.insert(0, os.path.join(os.path.dirname(__file__), '..', 'tests'))
import mat5  # noqa: E402

mat_path, fann, tmp = sys.argv[1:4]
sets, silence = mat5.sets(mat_path)
audio, visual = sets['train']
speech = mat5.speech_mask(audio, silence)
utts = mat5.utterances(speech)
reps = len(utts) // 10
span = [(utts[10 * r][0], utts[10 * r + 10][0] if r < reps - 1 else len(audio))
        for r in range(reps)]


def write(name, frames):
    for kind, rows in (('audio', audio), ('visual', visual)):
        with open(os.path.join(tmp, '%s-%s.csv' % (name, kind)), 'w') as f:
            for t in frames:
                f.write(','.join('%.17g' % v for v in rows[t]) + '\n')


sq = [0.0] * 3
n = 0
for r in range(reps):
    v = (r + 1) % reps
    train = [t for k in range(reps) if k not in (r, v)
             for t in range(*span[k])]
    write('train', train)
    write('valid', list(range(*span[v])))
    test = list(range(*span[r]))
    write('test', test)
    out = os.path.join(tmp, 'fold.csv')
    subprocess.run([fann] + [os.path.join(tmp, f) for f in (
        'train-audio.csv', 'train-visual.csv', 'valid-audio.csv',
        'valid-visual.csv', 'test-audio.csv')] +
        ['%.17g' % silence[0], '%.17g' % silence[1], '1', out], check=True)
    pred = [[float(x) for x in line.split(',')]
            for line in open(out).read().split('\n')[1:] if line]
    assert len(pred) == len(test), (len(pred), len(test))
    for p, t in zip(pred, test):
        if speech[t]:
            n += 1
            for d in range(3):
                sq[d] += (p[d] - visual[t][d]) ** 2
rmse = [math.sqrt(s / n) for s in sq]
print('%d %.3f %.3f %.3f %.3f' % (n, rmse[0], rmse[1], rmse[2],
                                  math.sqrt(sum(sq) / (3 * n))))
