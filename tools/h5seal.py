#!/usr/bin/python3
"""Writes (or checks) the file guard of a Bolt HDF5 file: roadmap, composite roadmap, checkpoint.

Bolt reads only HDF5 files whose guard matches their bytes (docs/FORMAT.md, "File guard"): a file
edited with h5py, or written by another program, is refused until it is sealed again. Seal only
a file you trust: the guard is what keeps damaged bytes away from the HDF5 library.

    tools/h5seal.py FILE...          seal each FILE (an HDF5 file with a 512-byte user block)
    tools/h5seal.py --check FILE...  exit 1 unless every FILE's guard matches

A file made with h5py gets the user block with h5py.File(name, "w", userblock_size=512).
Needs Debian's python3-xxhash.
"""
import os
import struct
import sys

import xxhash

MAGIC = b"BOLTHDF5"
HDF5_SIGNATURE = b"\x89HDF\r\n\x1a\n"
BLOCK = 512
VERSION = 1


def data_hash(f, size):
    h = xxhash.xxh3_64()
    f.seek(BLOCK)
    left = size - BLOCK
    while left > 0:
        chunk = f.read(min(left, 1 << 20))
        if not chunk:
            raise OSError("short read")
        h.update(chunk)
        left -= len(chunk)
    return h.intdigest()


def record(size, digest):
    head = MAGIC + struct.pack("<IIQQ", VERSION, BLOCK, size, digest)
    return head + struct.pack("<Q", xxhash.xxh3_64_intdigest(head))


def seal(path):
    with open(path, "r+b") as f:
        size = os.fstat(f.fileno()).st_size
        f.seek(BLOCK)
        if size < BLOCK + 8 or f.read(8) != HDF5_SIGNATURE:
            raise SystemExit(f"{path}: file_guard: not an HDF5 file with a {BLOCK}-byte user block")
        rec = record(size, data_hash(f, size))
        f.seek(0)
        f.write(rec)
        f.flush()
        os.fsync(f.fileno())


def check(path):
    with open(path, "rb") as f:
        size = os.fstat(f.fileno()).st_size
        head = f.read(40)
        return size >= BLOCK + 8 and head == record(size, data_hash(f, size))


def main(argv):
    if not argv or argv[0] in ("-h", "--help"):
        print(__doc__.strip())
        return 0 if argv else 2
    if argv[0] == "--check":
        bad = [p for p in argv[1:] if not check(p)]
        for p in bad:
            print(f"{p}: file_guard: does not match", file=sys.stderr)
        return 1 if bad else 0
    for p in argv:
        seal(p)
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
