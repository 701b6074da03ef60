#!/usr/bin/python3
"""tile-mat.py IN.mat OUT.mat N: the course's MAT-file with each set's
frames repeated N times end to end (training, validation and test
alike), for benchmarks of larger data."""
import sys

import numpy as np
import scipy.io

src, dst, times = sys.argv[1], sys.argv[2], int(sys.argv[3])
m = scipy.io.loadmat(src, squeeze_me=False, struct_as_record=True)
out = {"silenceModel": m["silenceModel"],
       "testAudio": np.tile(m["testAudio"], (1, times))}
for name in ("av_train", "av_validate"):
    s = m[name][0, 0]
    rec = np.zeros((1, 1), dtype=[("audio", object), ("visual", object)])
    rec[0, 0]["audio"] = np.tile(s["audio"], (1, times))
    rec[0, 0]["visual"] = np.tile(s["visual"], (1, times))
    out[name] = rec
scipy.io.savemat(dst, out, format="5")
