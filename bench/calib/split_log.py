#!/usr/bin/env python3
"""Splits an LCM log at a fraction of its time span into two logs (events as they are, byte
for byte), for calibrating on one part of a recording and scoring the patch on the other
(cairn-calibrate --apply):

    bench/calib/split_log.py IN.lcmlog --fraction 0.5 FIRST.lcmlog SECOND.lcmlog
"""

import argparse
import struct

SYNC = 0xEDA1DA01
HEADER = struct.Struct(">IqqII")  # sync, event number, utime, channel length, data length


def events(path):
    with open(path, "rb") as f:
        data = f.read()
    at = 0
    while at + HEADER.size <= len(data):
        sync, number, utime, channel_length, data_length = HEADER.unpack_from(data, at)
        if sync != SYNC:
            raise SystemExit("%s: bad sync word at byte %d" % (path, at))
        end = at + HEADER.size + channel_length + data_length
        if end > len(data):
            raise SystemExit("%s: truncated event at byte %d" % (path, at))
        yield utime, data[at + HEADER.size:at + HEADER.size + channel_length], data[at + HEADER.size + channel_length:end]
        at = end


def write(path, items):
    with open(path, "wb") as f:
        for number, (utime, channel, payload) in enumerate(items):
            f.write(HEADER.pack(SYNC, number, utime, len(channel), len(payload)) + channel + payload)


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("log")
    parser.add_argument("first")
    parser.add_argument("second")
    parser.add_argument("--fraction", type=float, default=0.5)
    args = parser.parse_args()
    items = list(events(args.log))
    if not items:
        raise SystemExit("%s: no events" % args.log)
    t0, t1 = min(e[0] for e in items), max(e[0] for e in items)
    split = t0 + args.fraction * (t1 - t0)
    first = [e for e in items if e[0] < split]
    second = [e for e in items if e[0] >= split]
    write(args.first, first)
    write(args.second, second)
    print("%s: %d events over %.1f s; %d before %.1f s, %d after" % (
        args.log, len(items), (t1 - t0) * 1e-6, len(first), (split - t0) * 1e-6, len(second)))


if __name__ == "__main__":
    main()
