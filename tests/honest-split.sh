# honest-split.sh: the honest split of DATA.md, made with "import csv".
# Source it after lib.sh; needs $AVANIM, $MAT and a python3 with scipy.
#
# honest_split DB: import the MAT-file as mp5 into DB, then make sets
# hs/train (utterances 0-59 of mp5/train), hs/valid (60-69) and hs/test
# (70-79). Utterance k runs from its first speech frame to the frame
# before utterance k+1 begins (the last one to the end of the set).
# Returns non-zero when something fails.

honest_python() {
	for p in "${PYTHON3_SYSTEM:-}" /usr/bin/python3 python3; do
		[ -n "$p" ] && "$p" -c 'import scipy.io' 2>/dev/null &&
			{ echo "$p"; return 0; }
	done
	return 1
}

honest_split() {
	_db=$1
	_dir=$(dirname "$_db")
	_py=$(honest_python) || return 1
	"$AVANIM" -d "$_db" init >/dev/null || return 1
	"$AVANIM" -d "$_db" import mat "$MAT" --name mp5 >/dev/null || return 1
	"$AVANIM" -d "$_db" show mp5/train --json >"$_dir/mp5-train.json" ||
		return 1
	"$_py" - "$MAT" "$_dir/mp5-train.json" "$_dir" <<'PY' || return 1
import json, sys
import numpy as np
import scipy.io
mat = scipy.io.loadmat(sys.argv[1], squeeze_me=False)
info = json.load(open(sys.argv[2]))
av = mat["av_train"][0, 0]
audio = np.asarray(av["audio"], dtype=float).T
visual = np.asarray(av["visual"], dtype=float).T
first = [s["first"] for s in info["segments"]]
assert len(first) == 80, len(first)
n = audio.shape[0]
ranges = {"train": (first[0], first[60]), "valid": (first[60], first[70]),
          "test": (first[70], n)}
for name, (a, b) in ranges.items():
    np.savetxt("%s/%s-audio.csv" % (sys.argv[3], name), audio[a:b],
               delimiter=",", fmt="%.17g")
    np.savetxt("%s/%s-visual.csv" % (sys.argv[3], name), visual[a:b],
               delimiter=",", fmt="%.17g")
    print(name, a, b - 1)
sil = np.asarray(mat["silenceModel"], dtype=float).ravel()
open("%s/silence.txt" % sys.argv[3], "w").write("%.17g,%.17g\n" % tuple(sil))
PY
	_sil=$(cat "$_dir/silence.txt")
	for _s in train valid test; do
		"$AVANIM" -d "$_db" import csv --audio "$_dir/$_s-audio.csv" \
		    --visual "$_dir/$_s-visual.csv" --silence "$_sil" \
		    --name "hs/$_s" >/dev/null || return 1
	done
	return 0
}
