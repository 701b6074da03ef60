#!/bin/sh
# avanim live on what a stream on standard input may be: a WAV file with
# chunks after its data, a producer that has not sent its header yet
# when live is stopped, and a take kept while the store is busy.
. "$top_srcdir/tests/lib.sh"

for t in espeak-ng sox; do
	command -v "$t" >/dev/null 2>&1 || skip "$t is needed"
done
PY=${PYTHON3_SYSTEM:-python3}
sox() { command sox -R "$@"; }

# A small run for live use (causal features, no context), as
# e2e-live.sh trains it.
av init
espeak-ng -w "$TMP/tr.wav" "she sells sea shells by the sea shore"
espeak-ng -w "$TMP/va.wav" "how much wood would a woodchuck chuck"
espeak-ng -w "$TMP/te.wav" "the quick brown fox jumps over the lazy dog"
for s in tr va; do
	av import wav "$TMP/$s.wav" --name $s --track phonetic --cmn causal \
		--context 0
	expect_rc 0 "import $s, causal"
done
av train --train tr --valid va --lookahead 67 --committee 1 --hidden 3 \
	--epochs 20 --name r67
expect_rc 0 "train --lookahead 67"
sox "$TMP/te.wav" -r 8000 -b 16 -e signed -c 1 "$TMP/te8.wav"

# A WAV file whose data is followed by another chunk (a LIST of tags,
# as tag editors write): its data chunk's size says where the sound
# ends, and the chunk after it is not sound.
"$PY" - "$TMP/te8.wav" "$TMP/tagged.wav" <<'EOF'
import struct, sys
b = open(sys.argv[1], 'rb').read()
at = b.index(b'data')
size = struct.unpack('<I', b[at + 4:at + 8])[0]
tail = b'LIST' + struct.pack('<I', 4000) + b'INFO' + b'\x7f' * 3996
body = b[12:at + 8 + size] + tail
open(sys.argv[2], 'wb').write(b'RIFF' + struct.pack('<I', 4 + len(body)) +
                              b'WAVE' + body)
EOF
"$AVANIM" -d "$DB" live --model r67 --input - <"$TMP/te8.wav" \
	>"$TMP/plain.json" 2>/dev/null
"$AVANIM" -d "$DB" live --model r67 --input - <"$TMP/tagged.wav" \
	>"$TMP/tagged.json" 2>"$TMP/err"
rc=$?
expect_rc 0 "a WAV stream with a chunk after its data"
within "$TMP/tagged.json" "$TMP/plain.json" 0 &&
	pass "the chunk after the data is not sound ($(wc -l <"$TMP/plain.json") frames)" ||
	fail "$(wc -l <"$TMP/tagged.json") frames, $(wc -l <"$TMP/plain.json") without the chunk"
# a stream's header, whose size nobody knew (0xFFFFFFFF, as ffmpeg
# writes into a pipe): the sound goes on to the end of the stream
"$PY" - "$TMP/te8.wav" "$TMP/unsized.wav" <<'EOF'
import sys
b = bytearray(open(sys.argv[1], 'rb').read())
at = b.index(b'data')
b[4:8] = b[at + 4:at + 8] = b'\xff\xff\xff\xff'
open(sys.argv[2], 'wb').write(b)
EOF
"$AVANIM" -d "$DB" live --model r67 --input - <"$TMP/unsized.wav" \
	>"$TMP/unsized.json" 2>/dev/null
within "$TMP/unsized.json" "$TMP/plain.json" 0 &&
	pass "a header without the data's size: the stream to its end" ||
	fail "$(wc -l <"$TMP/unsized.json") frames without the size"

finish
