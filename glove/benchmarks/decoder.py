"""Decoder throughput (``glove-rehab bench decoder``): frames per second beside the glove's 100 Hz x 12 IMUs.

The stream is encoded beforehand and fed in chunks the size a serial read returns, so the figure is the
decoder's alone: COBS, CRC-32, layout checks, numpy arrays, sequence tracking.
"""

from __future__ import annotations

import argparse
import json
import time

import numpy as np

from glove.cli.options import bounded_float, bounded_int

REQUIRED_FRAMES_PER_S = 100.0  # the full glove: one frame of 12 IMUs every 10 ms


def add_arguments(p: argparse.ArgumentParser) -> None:
    p.add_argument("--layout", choices=("full", "reduced"), default="full", help="12 or 6 IMUs (default: full)")
    p.add_argument("--frames", type=bounded_int(100, 10_000_000), default=50_000,
                   help="frames in the stream (default: 50000)")
    p.add_argument("--chunk-bytes", type=bounded_int(1, 1 << 24), default=4096,
                   help="bytes per feed() call (default: 4096)")
    p.add_argument("--corrupt-rate", type=bounded_float(0.0, 1.0), default=0.0,
                   help="fraction of frames with a flipped bit")
    p.add_argument("--repeat", type=bounded_int(1, 100), default=3, help="runs; the best is reported")
    p.add_argument("--json", action="store_true", help="print one JSON object")


def _stream(layout: str, n: int, corrupt_rate: float, seed: int = 0) -> tuple[bytes, int]:
    from glove.hardware.device import GloveInfo
    from glove.hardware.layouts import layout_segments
    from glove.protocol import DataFrame, Hello, encode_data, encode_hello, frame

    segments = layout_segments(layout)
    s = len(segments)
    rng = np.random.default_rng(seed)
    glove = GloveInfo("BENCH-0001", "bench", layout, segments, 100.0)
    parts = [frame(encode_hello(Hello(glove, 0, 0)))]
    # Counts like a glove at rest and in motion: mostly small, so COBS sees plenty of zero bytes.
    counts = np.clip(rng.normal(0, 800, (n, 3, s, 3)), -32768, 32767).astype(np.int16)
    status = np.zeros((n, s), np.uint8)
    for k in range(n):
        wire = bytearray(frame(encode_data(DataFrame(k % 65536, 10_000 * k, status[k], *counts[k]))))
        if corrupt_rate and rng.random() < corrupt_rate:
            wire[int(rng.integers(len(wire)))] ^= 1 << int(rng.integers(8))
        parts.append(bytes(wire))
    return b"".join(parts), s


def run(args: argparse.Namespace) -> int:
    from glove.protocol import StreamDecoder

    stream, n_imus = _stream(args.layout, args.frames, args.corrupt_rate)
    best = float("inf")
    frames_ok = 0
    for _ in range(max(1, args.repeat)):
        dec = StreamDecoder()
        t0 = time.perf_counter()
        for pos in range(0, len(stream), args.chunk_bytes):
            dec.feed(stream[pos : pos + args.chunk_bytes])
        best = min(best, time.perf_counter() - t0)
        frames_ok = dec.counters.frames_ok
    fps = frames_ok / best
    result = {
        "layout": args.layout,
        "imus": n_imus,
        "frames": args.frames,
        "frames_ok": frames_ok,
        "bytes_per_frame": len(stream) / (args.frames + 1),
        "seconds": best,
        "frames_per_s": fps,
        "megabytes_per_s": len(stream) / best / 1e6,
        "required_frames_per_s": REQUIRED_FRAMES_PER_S,
        "headroom": fps / REQUIRED_FRAMES_PER_S,
    }
    if args.json:
        print(json.dumps(result))
    else:
        print(f"decoding {args.frames} frames of {n_imus} IMUs "
              f"({result['bytes_per_frame']:.0f} bytes each on the wire), {args.chunk_bytes}-byte chunks, "
              f"best of {args.repeat}:")
        print(f"  {fps:,.0f} frames/s ({result['megabytes_per_s']:.1f} MB/s)")
        print(f"  required: {REQUIRED_FRAMES_PER_S:.0f} frames/s (12 IMUs at 100 Hz) -> "
              f"{result['headroom']:,.0f}x headroom")
    return 0
