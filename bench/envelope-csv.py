# envelope-csv.py MAT OUTDIR: write av_train's frames as CSV (audio.csv,
# visual.csv) twice over, with the frame's own c0 (column 25 of 60)
# replaced by another envelope of the same frame: log-rms.csv holds the
# log of the RMS amplitude of the spectrum the frame's 12 cepstral
# coefficients describe (log|X(w)| = c0 + 2 sum c_k cos(k w), k = 1..11),
# lin-rms.csv that RMS amplitude itself (scaled to 1 at the loudest
# frame), and silence.txt the silence model. eval --sync then scores
# the recorded lips against each. band-LO-HI.csv holds the log RMS
# amplitude of that spectrum within LO..HI of its band (fractions of
# the Nyquist frequency, which the course data does not give in Hz):
# the F2 region, 800-2200 Hz, is 0.10-0.275 of it at 16 kHz and
# 0.20-0.55 at 8 kHz.
import math
import os
import sys

sys.path.insert(0, os.path.join(os.path.dirname(__file__), '..', 'tests'))
import mat5  # noqa: E402

OWN = 24        # 0-based column of the frame's own c0
NW = 64         # frequencies sampled over 0..pi
BANDS = ((0.10, 0.275), (0.20, 0.55))
mat = mat5.load(sys.argv[1])
av = mat['av_train']
audio, visual = av['audio'], av['visual']
cosk = [[math.cos(k * math.pi * i / (NW - 1)) for k in range(1, 12)]
        for i in range(NW)]


def log_rms(c, lo=0.0, hi=1.0):
    """The log RMS amplitude of the spectrum cepstra c describe, over
    the fractions lo..hi of its band."""
    power, n = 0.0, 0
    for i, row in enumerate(cosk):
        if lo <= i / (NW - 1) <= hi:
            logmag = c[0] + 2 * sum(ck * ci for ck, ci in zip(c[1:], row))
            power += math.exp(2 * logmag)
            n += 1
    return 0.5 * math.log(power / n)


frames = [col[OWN:OWN + 12] for col in audio]
logrms = [log_rms(c) for c in frames]
top = max(logrms)
out = sys.argv[2]
envs = [('log-rms', logrms), ('lin-rms', [math.exp(v - top) for v in logrms])]
for lo, hi in BANDS:
    envs.append(('band-%g-%g' % (lo, hi), [log_rms(c, lo, hi) for c in frames]))
for name, env in envs:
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
