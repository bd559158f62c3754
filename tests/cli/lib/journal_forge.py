#!/usr/bin/env python3
"""Forges a femxdem record journal (steps.bin, ve_paths.bin; engine/src/io/
record_journal.cpp) for the CLI tests: a value changed inside one record WITH
its checksum recomputed (so that the checks of what a journal holds, not the
checksum, must refuse it), or a bit flipped WITHOUT (damage).

  journal_forge.py FILE flip RECORD BYTE          flip bit 0 of a record's payload byte
  journal_forge.py FILE steps-node VALUE          steps.bin: element 0's first node index
  journal_forge.py FILE steps-elements COUNT      steps.bin: the header's element count
  journal_forge.py FILE steps-field-keys COUNT    steps.bin: the header's field-key count
  journal_forge.py FILE steps-short-field          steps.bin: step 0's first field one value short

Layout: magic "FXDMJRNL", u32 version, str kind (u64 length + bytes), u64
fingerprint, u64 FNV-1a of all that; then records "RECD", u64 n, n payload
bytes, u64 FNV-1a of the payload. Little-endian throughout.
"""
import struct
import sys


def fnv1a64(data):
    h = 0xCBF29CE484222325
    for b in data:
        h ^= b
        h = (h * 0x100000001B3) & 0xFFFFFFFFFFFFFFFF
    return h


def split(data):
    assert data[:8] == b"FXDMJRNL", "not a femxdem journal"
    p = 12
    (n,) = struct.unpack_from("<Q", data, p)
    p += 8 + n + 8 + 8  # kind, fingerprint, header checksum
    head, records = data[:p], []
    while p < len(data):
        assert data[p:p + 4] == b"RECD", "record %d: no RECD tag" % len(records)
        (n,) = struct.unpack_from("<Q", data, p + 4)
        records.append(bytearray(data[p + 12:p + 12 + n]))
        p += 12 + n + 8
    return head, records


def join(head, records, sums):
    out = bytearray(head)
    for rec, s in zip(records, sums):
        out += b"RECD" + struct.pack("<Q", len(rec)) + rec + struct.pack("<Q", s)
    return out


def steps_header_offsets(rec):
    """Offsets in the steps.bin header record (frame/step_journal.cpp) of the
    element count, the first node index and the field-key count."""
    assert rec[:4] == b"STPH", "not a steps.bin header record"
    p = 4 + 4  # section tag, layout
    (n,) = struct.unpack_from("<Q", rec, p)
    p += 8 + n  # scene name
    elements = p
    (ne,) = struct.unpack_from("<Q", rec, p)
    return elements, elements + 8, elements + 8 + 32 * ne


def shorten_first_field(rec):
    """Drops the last value of the first field of a steps.bin step record
    (frame/step_journal.cpp: section, step, eps11, values, nodes, Gauss
    points, field count, then each field's name, location, map, values)."""
    assert rec[:4] == b"STEP", "not a steps.bin step record"
    p = 4 + 4 + 8
    for width in (8, 16, 16):  # values, nodes, Gauss points
        (n,) = struct.unpack_from("<Q", rec, p)
        p += 8 + width * n
    p += 8  # field count
    (n,) = struct.unpack_from("<Q", rec, p)
    p += 8 + n + 2  # name, location, map
    (n,) = struct.unpack_from("<Q", rec, p)
    struct.pack_into("<Q", rec, p, n - 1)
    end = p + 8 + 8 * n
    del rec[end - 8:end]


def main(argv):
    path, op = argv[1], argv[2]
    data = open(path, "rb").read()
    head, records = split(data)
    sums = [fnv1a64(r) for r in records]
    if op == "flip":
        k, byte = int(argv[3]), int(argv[4])
        records[k][byte] ^= 1  # its checksum stays the old one: damage
    elif op == "steps-short-field":
        shorten_first_field(records[1])
        sums[1] = fnv1a64(records[1])
    else:
        elements, node, keys = steps_header_offsets(records[0])
        value = int(argv[3])
        if op == "steps-node":
            struct.pack_into("<i", records[0], node, value)
        elif op == "steps-elements":
            struct.pack_into("<Q", records[0], elements, value)
        elif op == "steps-field-keys":
            struct.pack_into("<Q", records[0], keys, value)
        else:
            sys.exit("unknown operation " + op)
        sums[0] = fnv1a64(records[0])  # recomputed: a valid checksum
    open(path, "wb").write(join(head, records, sums))


if __name__ == "__main__":
    main(sys.argv)
