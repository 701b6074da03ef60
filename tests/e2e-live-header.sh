#!/bin/sh
# avanim live on a WAV stream cut inside its header (a recorder killed
# as it starts, a pipe closed early): whatever byte it ends at, one line
# that says so, exit 1, never a message of stray bytes. --phones: no
# store, and the header is read before the recogniser starts.
. "$top_srcdir/tests/lib.sh"

PY=${PYTHON3_SYSTEM:-python3}
test_wav "$TMP/s.wav" 1600 16000
# the header with a chunk of tags between format and data, as tag
# editors write: RIFF, WAVE, fmt (8 + 16), LIST (8 + 4), data (8)
"$PY" - "$TMP/s.wav" "$TMP/tags.wav" <<'EOF_PY'
import struct, sys
d = open(sys.argv[1], 'rb').read()
assert d[36:40] == b'data'
tags = b'LIST' + struct.pack('<I', 4) + b'INFO'
open(sys.argv[2], 'wb').write(d[:36] + tags + d[36:])
EOF_PY
for f in s tags; do
	hdr=$(($(wc -c <"$TMP/$f.wav") - 3200))
	n=1
	while [ $n -lt "$hdr" ]; do
		head -c $n "$TMP/$f.wav" >"$TMP/cut"
		av live --phones --input - --out json <"$TMP/cut"
		if [ "$rc" -ne 1 ] || [ "$(wc -l <"$TMP/err")" -ne 1 ] ||
		    ! grep -Eq '^avanim: live: standard input: (the stream ends inside its WAV header|no data chunk)$' \
		    "$TMP/err"; then
			fail "$f.wav cut after $n bytes: exit $rc, stderr: $(od -c "$TMP/err" | head -3)"
			break
		fi
		n=$((n + 1))
	done
	[ $n -eq "$hdr" ] &&
		pass "$f.wav cut after each of the header's $((hdr - 1)) bytes: one line saying so"
done
# the whole header and no samples
head -c 44 "$TMP/s.wav" >"$TMP/cut"
av live --phones --input - --out json <"$TMP/cut"
expect_rc 1 "a header and no samples"
expect_err_line '^avanim: live: standard input: no samples$' "a header and no samples: one line"
finish
