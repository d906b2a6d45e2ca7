#!/usr/bin/env python3
"""LCM log files (LCM's event format) for the bench scripts.

    from lcmlog import log_events               # with bench/tools on sys.path
    lcmlog.py first-half IN.lcmlog OUT.lcmlog   # copies the events up to the middle of the
                                                # log's time span, prints that time in s

An event is a 28-byte big-endian header (sync, event number, utime, channel length, data
length), the channel and the data. Standard library only.
"""
import struct
import sys

LCM_SYNC = 0xEDA1DA01


def log_spans(data, path="log"):
    """(begin, end, utime, channel length) of every event in the bytes of a log."""
    i = 0
    while i + 28 <= len(data):
        sync, _, utime, clen, dlen = struct.unpack(">IqqII", data[i:i + 28])
        if sync != LCM_SYNC:
            raise ValueError(f"{path}: bad LCM sync at byte {i}")
        yield i, i + 28 + clen + dlen, utime, clen
        i += 28 + clen + dlen


def log_events(path):
    """(utime, channel, data) of every event of the log at `path`."""
    with open(path, "rb") as f:
        data = f.read()
    for begin, end, utime, clen in log_spans(data, path):
        yield utime, data[begin + 28:begin + 28 + clen].decode(), data[begin + 28 + clen:end]


def first_half(src, dst):
    """Writes the events of `src` up to the middle of its time span to `dst`; returns that utime."""
    with open(src, "rb") as f:
        data = f.read()
    events = list(log_spans(data, src))
    t_half = (events[0][2] + events[-1][2]) // 2
    with open(dst, "wb") as f:
        for begin, end, utime, _ in events:
            if utime > t_half:
                break
            f.write(data[begin:end])
    return t_half


def main(argv):
    if len(argv) != 4 or argv[1] != "first-half":
        sys.exit("usage: lcmlog.py first-half IN.lcmlog OUT.lcmlog")
    print(f"{first_half(argv[2], argv[3]) / 1e6:.6f}")


if __name__ == "__main__":
    main(sys.argv)
