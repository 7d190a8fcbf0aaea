#!/usr/bin/env python3
"""Writes the fuzzers' seed corpus: a few valid TUIO packets (each prefixed by the
two control bytes of fuzz_tuio_packet: sender, time step) and recording lines."""
import os, struct

def pad(b):
    return b + b"\0" * (4 - len(b) % 4)

def msg(path, *args):
    tags, data = ",", b""
    for a in args:
        if isinstance(a, str):
            tags += "s"; data += pad(a.encode())
        elif isinstance(a, float):
            tags += "f"; data += struct.pack(">f", a)
        else:
            tags += "i"; data += struct.pack(">i", a)
    return pad(path.encode()) + pad(tags.encode()) + data

def bundle(*msgs):
    out = b"#bundle\0" + struct.pack(">Q", 1)
    for m in msgs:
        out += struct.pack(">i", len(m)) + m
    return out

here = os.path.dirname(os.path.abspath(__file__))
packets = {
    "frame": bundle(msg("/tuio/2Dcur", "source", "seed@127.0.0.1"), msg("/tuio/2Dcur", "alive", 1, 2),
                    msg("/tuio/2Dcur", "set", 1, 0.5, 0.5, 0.1, 0.0, 0.0),
                    msg("/tuio/2Dcur", "set", 2, 0.25, 0.75, 0.0, 0.0, 0.0), msg("/tuio/2Dcur", "fseq", 7)),
    "blob": bundle(msg("/tuio/2Dblb", "alive", 1),
                   msg("/tuio/2Dblb", "set", 1, 0.5, 0.5, 0.0, 0.1, 0.1, 0.01, 0.0, 0.0, 0.0, 0.0, 0.0),
                   msg("/tuio/2Dblb", "fseq", 3)),
    "accel": msg("/accxyz", 0.1, 0.2, -0.9),
    "fseq": msg("/tuio/2Dcur", "fseq", -1),
}
os.makedirs(os.path.join(here, "seeds/packet"), exist_ok=True)
os.makedirs(os.path.join(here, "seeds/line"), exist_ok=True)
for name, p in packets.items():
    with open(os.path.join(here, "seeds/packet", name), "wb") as f:
        f.write(bytes([1, 16]) + p)
lines = {
    "set": 'eec9e367.903137af /tuio/2Dcur sifffff "set" 1 0.500000 0.250000 0 0 0',
    "start": 'eec9e367.903137af /sticky/start s "sticky 0.1"',
    "mixed": '/x dhTc 1.5 12345678901 #T \'a\'',
}
for name, l in lines.items():
    with open(os.path.join(here, "seeds/line", name), "w") as f:
        f.write(l)
expressions = {"sum": "$x0 + 0.2 * cos($angle)", "nested": "-(1 + (2 * (3 - sqrt(abs($a)))))", "deg": "deg(90) / 2"}
os.makedirs(os.path.join(here, "seeds/expression"), exist_ok=True)
for name, e in expressions.items():
    with open(os.path.join(here, "seeds/expression", name), "w") as f:
        f.write(e)
