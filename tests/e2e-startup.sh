#!/bin/sh
# e2e-startup.sh: commands load only the libraries they use. help and
# list load no BLAS, MAT-file, sound, FFT, resampling or speech library (so they start no
# BLAS thread and work under a small memory limit); the commands that
# need one load it and work.
. "$top_srcdir/tests/lib.sh"

# loaded ARGS...: the shared objects "avanim ARGS" loaded, one a line.
loaded() {
	LD_DEBUG=libs "$AVANIM" "$@" 2>&1 >/dev/null |
		sed -n 's/.*calling init: \(.*\)$/\1/p' | sed 's,.*/,,' | sort -u
}

lazy='libopenblas|libblas|liblapack|libmatio|libhdf5|libsndfile|libespeak|libgfortran|libfftw3|libsoxr|libgomp|libpocketsphinx|libsphinxbase'

av init
expect_rc 0 "init"
for cmd in help list; do
	if [ "$cmd" = help ]; then set -- help; else set -- -d "$DB" list; fi
	libs=$(loaded "$@")
	if [ -z "$libs" ]; then
		skip "the dynamic loader does not report its libraries (LD_DEBUG)"
	fi
	if echo "$libs" | grep -Eq "$lazy"; then
		fail "$cmd loads $(echo "$libs" | grep -E "$lazy" | tr '\n' ' ')"
	else
		pass "$cmd loads none of the libraries it does not use"
	fi
done

# Under a memory limit a command without linear algebra finishes (with
# OpenBLAS's threads started at load it never returned). A sanitizer
# build cannot run under the limit at all: then this part is skipped.
(ulimit -v 200000; timeout 60 "$AVANIM" -d "$DB" list >"$TMP/out" 2>"$TMP/err")
rc=$?
if grep -q Sanitizer "$TMP/err"; then
	echo "sanitizer build: the memory-limit check is skipped"
else
	expect_rc 0 "list under ulimit -v 200000"
fi

# Sound analysis loads FFTW and libsoxr when it needs them, and works.
if command -v sox >/dev/null 2>&1; then
	sox -n -r 16000 -b 16 -c 1 "$TMP/tone.wav" synth 1 sine 300 2>/dev/null
	libs=$(loaded -d "$DB" import wav "$TMP/tone.wav" --name tone)
	if echo "$libs" | grep -q libfftw3 && echo "$libs" | grep -q libsoxr; then
		pass "import wav loads FFTW and libsoxr"
	else
		fail "import wav did not load FFTW and libsoxr: $(echo "$libs" | tr '\n' ' ')"
	fi
	av show tone
	expect_out "^frames +30 " "the sound was analysed: 30 frames"
else
	echo "note: sox is not installed; sound analysis was not checked"
fi

need_course
av import mat "$MAT" --name c
expect_rc 0 "import mat (loads libmatio)"
libs=$(loaded -d "$DB" train --train c/train --valid c/validate --name r \
    --committee 1 --epochs 5)
if echo "$libs" | grep -Eq 'libblas|libopenblas'; then
	pass "train loads BLAS"
else
	fail "train did not load BLAS: $(echo "$libs" | tr '\n' ' ')"
fi
av predict r --on c/test -o "$TMP/p.csv"
expect_rc 0 "predict with the trained run"
finish
