# envelope-csv.py MAT OUTDIR: write av_train's frames as CSV (audio.csv,
# visual.csv) twice over, with the frame's own c0 (column 25 of 60)
# replaced by another envelope of the same frame: log-rms.csv holds the
# log of the RMS amplitude of the spectrum the frame's 12 cepstral
# coefficients describe (log|X(w)| = c0 + 2 sum c_k cos(k w), k = 1..11),
# lin-rms.csv that RMS amplitude itself (scaled to 1 at the loudest
# frame), and silence.txt the silence model. eval --sync then scores
# the recorded lips against each.
import math
import os
import sys

sys.path.insert(0, os.path.join(os.path.dirname(__file__), '..', 'tests'))
import mat5  # noqa: E402

OWN = 24        # 0-based column of the frame's own c0
NW = 64         # frequencies sampled over 0..pi
mat = mat5.load(sys.argv[1])
av = mat['av_train']
audio, visual = av['audio'], av['visual']
cosk = [[math.cos(k * math.pi * i / (NW - 1)) for k in range(1, 12)]
        for i in range(NW)]
logrms = []
for col in audio:
    c = col[OWN:OWN + 12]
    power = 0.0
    for row in cosk:
        logmag = c[0] + 2 * sum(ck * ci for ck, ci in zip(c[1:], row))
        power += math.exp(2 * logmag)
    logrms.append(0.5 * math.log(power / NW))
top = max(logrms)
out = sys.argv[2]
for name, env in (('log-rms', logrms),
                  ('lin-rms', [math.exp(v - top) for v in logrms])):
    with open(os.path.join(out, name + '.csv'), 'w') as f:
        for col, e in zip(audio, env):
            row = list(col)
            row[OWN] = e
            f.write(','.join('%.17g' % v for v in row) + '\n')
with open(os.path.join(out, 'visual.csv'), 'w') as f:
    for col in visual:
        f.write(','.join('%.17g' % v for v in col) + '\n')
sil = mat['silenceModel']
sil = [v for col in sil for v in col] if isinstance(sil[0], list) else sil
with open(os.path.join(out, 'silence.txt'), 'w') as f:
    f.write('%.17g,%.17g\n' % (sil[0], sil[1]))
