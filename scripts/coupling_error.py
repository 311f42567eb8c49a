#!/usr/bin/env python3
"""Largest mimic-coupling error in a recording (docs/recording-format.md).

    scripts/coupling_error.py RECORDING.gsrec FOLLOWER=MASTER:GAIN:OFFSET [...]

For each coupling prints max over the recorded frames of |q_follower - (gain q_master + offset)|
[rad or m], the frame time where it occurs, and the master's range over the run. Frames are those
recorded (graspsim sim --record-rate, trials at their record rate), not every physics step.
Needs only the standard library: the recording's CBOR items are decoded here.
"""
import struct
import sys


def cbor_item(data, i):
    """Decodes the CBOR data item at data[i]; returns (value, next index)."""
    head = data[i]
    major, info = head >> 5, head & 31
    i += 1
    if major == 7:  # simple values and floats
        if info == 25:
            return struct.unpack(">e", data[i:i + 2])[0], i + 2
        if info == 26:
            return struct.unpack(">f", data[i:i + 4])[0], i + 4
        if info == 27:
            return struct.unpack(">d", data[i:i + 8])[0], i + 8
        return {20: False, 21: True, 22: None}.get(info), i
    if info < 24:
        arg = info
    else:
        size = {24: 1, 25: 2, 26: 4, 27: 8}[info]
        arg = int.from_bytes(data[i:i + size], "big")
        i += size
    if major == 0:
        return arg, i
    if major == 1:
        return -1 - arg, i
    if major in (2, 3):
        raw = bytes(data[i:i + arg])
        return (raw if major == 2 else raw.decode()), i + arg
    if major == 4:
        items = []
        for _ in range(arg):
            value, i = cbor_item(data, i)
            items.append(value)
        return items, i
    if major == 5:
        mapping = {}
        for _ in range(arg):
            key, i = cbor_item(data, i)
            mapping[key], i = cbor_item(data, i)
        return mapping, i
    raise ValueError(f"unsupported CBOR major type {major}")


def recording_items(path):
    data = open(path, "rb").read()
    i = 0
    while i + 4 <= len(data):
        n = int.from_bytes(data[i:i + 4], "little")
        if i + 4 + n > len(data):
            break  # a truncated last item
        yield cbor_item(data[i + 4:i + 4 + n], 0)[0]
        i += 4 + n


def parse_coupling(text):
    follower, rest = text.split("=")
    master, gain, offset = rest.split(":")
    return follower, master, float(gain), float(offset)


def main(argv):
    if len(argv) < 3:
        sys.exit(__doc__)
    items = recording_items(argv[1])
    header = next(items)
    joints = header["joints"]
    couplings = [parse_coupling(a) for a in argv[2:]]
    worst = [(0.0, 0.0) for _ in couplings]
    master_range = [(float("inf"), float("-inf")) for _ in couplings]
    for frame in items:
        q = struct.unpack(f"<{len(joints)}d", frame["q"])
        for k, (follower, master, gain, offset) in enumerate(couplings):
            qm = q[joints.index(master)]
            error = abs(q[joints.index(follower)] - (gain * qm + offset))
            if error > worst[k][0]:
                worst[k] = (error, frame["t"])
            master_range[k] = (min(master_range[k][0], qm), max(master_range[k][1], qm))
    for (follower, master, _, _), (error, t), (lo, hi) in zip(couplings, worst, master_range):
        print(f"{follower} = f({master}): max error {error:.3g} at t = {t:.4f} s; {master} in [{lo:.4f}, {hi:.4f}]")


if __name__ == "__main__":
    main(sys.argv)
