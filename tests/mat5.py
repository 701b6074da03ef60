# mat5.py: a small reader of MATLAB level-5 MAT-files of doubles and
# structs, written for the tests so that they check avanim against a
# reading of the data that shares no code with it. Python standard
# library only.
import struct
import zlib

_NUM = {1: 'b', 2: 'B', 3: 'h', 4: 'H', 5: 'i', 6: 'I', 7: 'f', 9: 'd',
        12: 'q', 13: 'Q'}


def _elements(buf, pos, end):
    """Yield (type, payload) of the data elements in buf[pos:end]."""
    while pos + 8 <= end:
        typ, size = struct.unpack_from('<II', buf, pos)
        if typ >> 16:                       # small data element
            size, typ = typ >> 16, typ & 0xffff
            yield typ, buf[pos + 4:pos + 4 + size]
            pos += 8
            continue
        payload = buf[pos + 8:pos + 8 + size]
        pos += 8 + size
        if typ != 15:
            pos += (8 - size % 8) % 8
        yield typ, payload


def _numbers(typ, payload):
    fmt = _NUM[typ]
    n = len(payload) // struct.calcsize(fmt)
    return list(struct.unpack('<%d%s' % (n, fmt), payload[:n * struct.calcsize(fmt)]))


def _matrix(payload):
    """A miMATRIX payload: (name, value); a double array is a list of
    columns (MATLAB is column-major), a struct a dict."""
    parts = list(_elements(payload, 0, len(payload)))
    flags = _numbers(parts[0][0], parts[0][1])[0]
    cls = flags & 0xff
    dims = _numbers(parts[1][0], parts[1][1])
    name = parts[2][1].decode('latin-1')
    if cls == 2:                            # struct
        flen = _numbers(parts[3][0], parts[3][1])[0]
        raw = parts[4][1]
        fields = [raw[i:i + flen].split(b'\0')[0].decode('latin-1')
                  for i in range(0, len(raw), flen)]
        value = {}
        for f, (typ, sub) in zip(fields, parts[5:]):
            value[f] = _matrix(sub)[1]
        return name, value
    data = _numbers(parts[3][0], parts[3][1])
    rows, cols = dims[0], dims[1]
    return name, [data[c * rows:(c + 1) * rows] for c in range(cols)]


def load(path):
    """The variables of a MAT-file: {name: value}."""
    with open(path, 'rb') as f:
        buf = f.read()
    out = {}
    for typ, payload in _elements(buf, 128, len(buf)):
        if typ == 15:
            payload = zlib.decompress(payload)
            typ, size = struct.unpack_from('<II', payload, 0)
            payload = payload[8:8 + size]
        if typ == 14:
            name, value = _matrix(payload)
            out[name] = value
    return out


def speech_mask(audio_columns, silence):
    """Speech when audio(1) > t1 and audio(2) > t2, per frame."""
    return [col[0] > silence[0] and col[1] > silence[1]
            for col in audio_columns]


def utterances(mask, gap=10, shortest=5):
    """(first, last) speech frames of the utterances: runs of speech
    joined when at most gap silent frames lie between them, then runs
    of fewer than shortest frames dropped."""
    runs = []
    t = 0
    while t < len(mask):
        if mask[t]:
            s = t
            while t < len(mask) and mask[t]:
                t += 1
            runs.append([s, t - 1])
        else:
            t += 1
    merged = []
    for r in runs:
        if merged and r[0] - merged[-1][1] - 1 <= gap:
            merged[-1][1] = r[1]
        else:
            merged.append(r)
    return [(a, b) for a, b in merged if b - a + 1 >= shortest]


def repetitions(audio, visual, silence, reps=8, length=10):
    """Each repetition of the set as (speech frames, [their mean w, h1,
    h2]): repetition r is utterances length*r .. length*r+length-1, from
    the first one's first speech frame to the frame before the next
    repetition's first utterance (the last to the end of the set)."""
    speech = speech_mask(audio, silence)
    utts = utterances(speech)
    out = []
    for r in range(reps):
        lo = utts[length * r][0]
        hi = utts[length * r + length][0] if r < reps - 1 else len(audio)
        frames = [t for t in range(lo, hi) if speech[t]]
        out.append((len(frames), [sum(visual[t][d] for t in frames) /
                                  len(frames) for d in range(3)]))
    return out


def sets(path):
    """The three ECE417 sets as {name: (audio columns, visual columns or
    None)} and the silence model."""
    v = load(path)
    silence = [c[0] for c in v['silenceModel']] if len(v['silenceModel']) > 1 \
        else v['silenceModel'][0]
    return {
        'train': (v['av_train']['audio'], v['av_train']['visual']),
        'validate': (v['av_validate']['audio'], v['av_validate']['visual']),
        'test': (v['testAudio'], None),
    }, silence
