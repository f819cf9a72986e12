#!/usr/bin/env python3
"""Hashes of rendered EXRs that ignore what legitimately changes run to run (render time, date).

    image_hashes.py FILE.exr...   -> one line per file: sha256  name

The hash covers every part's data and display windows, every channel's name, pixel type and
sampling, and the raw bytes of every channel, so two files hash alike exactly when their images
are bit-identical; header attributes (render time, DateTime, software version) are left out.
"""
import hashlib
import sys

import OpenEXR


def image_hash(path):
    h = hashlib.sha256()
    with OpenEXR.File(path, separate_channels=True) as f:
        for part in f.parts:
            header = part.header
            for key in ("dataWindow", "displayWindow"):
                h.update(repr(header.get(key)).encode())
            for name in sorted(part.channels):
                channel = part.channels[name]
                h.update(name.encode())
                h.update(str(channel.pixels.dtype).encode())
                h.update(repr(channel.pixels.shape).encode())
                h.update(channel.pixels.tobytes())
    return h.hexdigest()


if __name__ == "__main__":
    for p in sys.argv[1:]:
        print(f"{image_hash(p)}  {p}")
