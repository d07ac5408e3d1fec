#!/usr/bin/python3
"""Writes the malformed checkpoints of tests/corpus/malformed/checkpoint/ and the seed corpus of
fuzz/corpus/fuzz_checkpoint/ from a real checkpoint of tests/corpus/checkpoint_base/case.toml:

    build/release/rheodem run tests/corpus/checkpoint_base/case.toml -o /tmp/base -q
    /usr/bin/python3 scripts/make-checkpoint-corpus.py /tmp/base/checkpoint.ckpt

Each variant damages one thing (header, checksum, a record, a value); where the point is to reach
a check behind the checksum, the checksum is recomputed. Format: src/io/checkpoint.h."""
import os
import re
import struct
import sys

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
# The format version this rheodem reads (a corpus file of another version only trips that check).
FORMAT = int(re.search(r"kCheckpointFormat = (\d+);",
                       open(os.path.join(ROOT, "src", "io", "checkpoint.h")).read()).group(1))
SCALAR, VEC3, STR = {1, 2}, 3, 4
ELEM = {5: 8, 6: 4, 7: 8, 8: 1}


def fnv(data):
    h = 0xcbf29ce484222325
    for b in data:
        h = ((h ^ b) * 0x100000001b3) & 0xFFFFFFFFFFFFFFFF
    return h


def records(payload):
    """(name, tag, start of value, end of value) of every top-level record."""
    out, p = [], 0
    while p < len(payload):
        (n,) = struct.unpack_from("<H", payload, p)
        name = payload[p + 2:p + 2 + n].decode()
        tag = payload[p + 2 + n]
        v = p + 3 + n
        if tag in SCALAR:
            e = v + 8
        elif tag == VEC3:
            e = v + 24
        elif tag == STR or tag in ELEM:
            (k,) = struct.unpack_from("<Q", payload, v)
            e = v + 8 + k * (1 if tag == STR else ELEM[tag])
        elif tag in (9, 10):  # bodies, drives: count + records each (none in the base case)
            (k,) = struct.unpack_from("<Q", payload, v)
            assert k == 0, "the base case has no mesh bodies"
            e = v + 8
        else:
            raise ValueError(f"unknown tag {tag} at {p}")
        out.append((name, tag, v, e))
        p = e
    return out


def pack(payload, fmt=FORMAT):
    return b"RHEOCKPT" + struct.pack("<IIQQ", fmt, 0x01020304, len(payload), fnv(payload)) + payload


def main():
    good = open(sys.argv[1], "rb").read()
    payload = good[32:]
    rec = {r[0]: r for r in records(payload)}

    def patched(name, value_bytes, offset=0):
        _, tag, v, e = rec[name]
        start = v + (8 if tag in ELEM or tag == STR else 0) + offset
        p = bytearray(payload)
        p[start:start + len(value_bytes)] = value_bytes
        return bytes(p)

    def replaced_string(name, text):
        _, tag, v, e = rec[name]
        b = text.encode()
        return payload[:v] + struct.pack("<Q", len(b)) + b + payload[e:]

    out = os.path.join(ROOT, "tests", "corpus", "malformed", "checkpoint")
    os.makedirs(out, exist_ok=True)
    bad = {
        "empty.ckpt": b"",
        "text_file.ckpt": b"id,x,y,z,radius\n1,0,0,0.001,0.001\n",
        "header_only_20_bytes.ckpt": good[:20],
        "truncated_half.ckpt": good[:len(good) // 2],
        "truncated_last_byte.ckpt": good[:-1],
        "wrong_magic.ckpt": b"RHEOCKPX" + good[8:],
        "future_format_version.ckpt": pack(payload, fmt=99),
        "older_format_version.ckpt": pack(payload, fmt=FORMAT - 1),
        "other_byte_order.ckpt": good[:12] + struct.pack(">I", 0x01020304) + good[16:],
        "bad_checksum.ckpt": good[:-100] + bytes([good[-100] ^ 0x40]) + good[-99:],
        "other_rheodem_version.ckpt": pack(replaced_string("rheodem_version", "9.9.9")),
        "other_case_hash.ckpt": pack(patched("case_hash", struct.pack("<q", 12345))),
        "renamed_record.ckpt": pack(payload.replace(b"nbr.hist", b"nbr.hisT", 1)),
        "particle_count_mismatch.ckpt": pack(patched("n", struct.pack("<q", 3))),
        "nan_position.ckpt": pack(patched("x", struct.pack("<d", float("nan")))),
        "material_out_of_range.ckpt": pack(patched("material", struct.pack("<i", 7))),
        "trailing_bytes.ckpt": pack(payload + b"\0" * 16),
        "kind_failure_state.ckpt": pack(replaced_string("kind", "failure")),
    }
    for name, data in bad.items():
        open(os.path.join(out, name), "wb").write(data)
    seeds = os.path.join(ROOT, "fuzz", "corpus", "fuzz_checkpoint")
    os.makedirs(seeds, exist_ok=True)
    open(os.path.join(seeds, "base_case.ckpt"), "wb").write(good)
    print(f"wrote {len(bad)} malformed checkpoints to {out} and a seed to {seeds}")


main()
