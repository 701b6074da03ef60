"""Speak a text with libespeak-ng and keep what it says it did.

usage: espeak-say.py VOICE RATE TEXT OUT.wav OUT.json

Writes the speech as a 16-bit mono WAV and, in OUT.json, the phoneme
events eSpeak NG reports while speaking: [{"phone": NAME, "start": S}],
S in seconds from the start of the sound.  The tests compare an
alignment against these: they are the speaking voice's own times.
"""
import ctypes
import ctypes.util
import json
import struct
import sys
import wave

AUDIO_OUTPUT_SYNCHRONOUS = 2
INIT_PHONEME_EVENTS = 1
EVENT_LIST_TERMINATED, EVENT_PHONEME = 0, 7
CHARS_UTF8 = 1
RATE, PITCH = 1, 3


class Event(ctypes.Structure):
    _fields_ = [("type", ctypes.c_int), ("unique_identifier", ctypes.c_uint),
                ("text_position", ctypes.c_int), ("length", ctypes.c_int),
                ("audio_position", ctypes.c_int), ("sample", ctypes.c_int),
                ("user_data", ctypes.c_void_p),
                ("id", ctypes.c_char * 8)]


def main(voice, rate, text, wav_path, json_path):
    lib = ctypes.CDLL(ctypes.util.find_library("espeak-ng") or
                      "libespeak-ng.so.1")
    hz = lib.espeak_Initialize(AUDIO_OUTPUT_SYNCHRONOUS, 0, None,
                               INIT_PHONEME_EVENTS | 0x8000)
    if hz <= 0:
        sys.exit("eSpeak NG cannot start")
    samples, phones = [], []
    cb_type = ctypes.CFUNCTYPE(ctypes.c_int, ctypes.POINTER(ctypes.c_short),
                               ctypes.c_int, ctypes.POINTER(Event))

    def cb(wav, n, ev):
        i = 0
        while ev[i].type != EVENT_LIST_TERMINATED:
            if ev[i].type == EVENT_PHONEME:
                name = bytes(ev[i].id).split(b"\0")[0].decode()
                phones.append({"phone": name,
                               "start": ev[i].audio_position / 1000.0})
            i += 1
        if wav and n > 0:
            samples.extend(wav[:n])
        return 0

    keep = cb_type(cb)
    lib.espeak_SetSynthCallback(keep)
    if lib.espeak_SetVoiceByName(voice.encode()) != 0:
        sys.exit("eSpeak NG has no voice " + voice)
    lib.espeak_SetParameter(RATE, int(rate), 0)
    lib.espeak_SetParameter(PITCH, 50, 0)
    t = text.encode() + b"\0"
    lib.espeak_Synth(t, len(t), 0, 0, 0, CHARS_UTF8, None, None)
    lib.espeak_Synchronize()
    w = wave.open(wav_path, "wb")
    w.setnchannels(1)
    w.setsampwidth(2)
    w.setframerate(hz)
    w.writeframes(struct.pack("<%dh" % len(samples), *samples))
    w.close()
    with open(json_path, "w") as f:
        json.dump(phones, f)


if __name__ == "__main__":
    main(*sys.argv[1:6])
