# split-csv.py MAT SPLITLOG OUTDIR: write the honest split's frames as CSV
# (NAME-audio.csv, NAME-visual.csv for train, valid, test) and the silence
# thresholds (silence.txt), for the peers that read CSV. SPLITLOG has lines
# "NAME FIRST LAST" (frames of av_train), as honest_split prints them.
import os
import sys

sys.path.insert(0, os.path.join(os.path.dirname(__file__), '..', 'tests'))
import mat5  # noqa: E402

mat = mat5.load(sys.argv[1])
av = mat['av_train']
audio, visual = av['audio'], av['visual']     # lists of columns (frames)
for line in open(sys.argv[2]):
    name, first, last = line.split()
    first, last = int(first), int(last)
    for kind, cols in (('audio', audio), ('visual', visual)):
        with open(os.path.join(sys.argv[3], '%s-%s.csv' % (name, kind)), 'w') as f:
            for t in range(first, last + 1):
                f.write(','.join('%.17g' % v for v in cols[t]) + '\n')
sil = mat['silenceModel']
sil = [v for col in sil for v in col] if isinstance(sil[0], list) else sil
with open(os.path.join(sys.argv[3], 'silence.txt'), 'w') as f:
    f.write('%.17g,%.17g\n' % (sil[0], sil[1]))
