"""``glove-rehab record``: raw frames from any source into a recording, and the link's counters.

A recording made here holds what came over the link and nothing else: no ground truth, even from ``sim://``.
It ends after ``--seconds`` of device time, when a finite source ends, at ``--timeout-s`` of wall time, or
when the glove restarts or changes (a recording's device clock must increase throughout).
"""

from __future__ import annotations

import argparse
import json
import sys
import time

import numpy as np

from glove.cli.options import MAX_RECORD_S, bounded_float
from glove.protocol import DataFrame


def add_arguments(p: argparse.ArgumentParser) -> None:
    p.add_argument("--source", required=True, metavar="URL",
                   help="serial:///dev/ttyACM0, serial://auto, sim://?motion=fist_clench, replay://REC.npz")
    p.add_argument("--seconds", type=bounded_float(0.0, MAX_RECORD_S, low_open=True), required=True,
                   help=f"device-clock seconds to record, at most {MAX_RECORD_S:g}")
    p.add_argument("--out", required=True, help="the .npz file to write")
    p.add_argument("--timeout-s", type=bounded_float(0.0, 2 * MAX_RECORD_S + 10.0, low_open=True), default=None,
                   help="give up after this much wall time (default: twice --seconds plus 10 s)")
    p.add_argument("--hello-timeout-s", type=bounded_float(0.0, 600.0, low_open=True), default=10.0,
                   help="wait this long for the glove's hello")
    p.add_argument("--json", action="store_true", help="print one JSON object instead of text")


def frames_to_recording(glove, frames: list[DataFrame], source: str):
    """A :class:`glove.files.recording.Recording` of ``frames`` (in arrival order) from ``glove``."""
    from glove.files.recording import Recording

    s = glove.n_imus
    n = len(frames)

    def stack(name, shape, dtype):
        return np.stack([getattr(f, name) for f in frames]).astype(dtype) if n else np.zeros((0, *shape), dtype)

    return Recording(
        glove=glove,
        device_timestamp_us=np.array([f.device_timestamp_us for f in frames], dtype=np.int64),
        seq=np.array([f.seq for f in frames], dtype=np.uint16),
        raw_gyr=stack("raw_gyr", (s, 3), np.int16),
        raw_acc=stack("raw_acc", (s, 3), np.int16),
        raw_mag=stack("raw_mag", (s, 3), np.int16),
        imu_status=stack("imu_status", (s,), np.uint8),
        source=source,
    )


def record(source, seconds: float, timeout_s: float):
    """Read frames until ``seconds`` of device time are covered.

    Returns the frames, why it stopped, and the link counters as they stood at the last frame kept (the
    frame that showed the time was up is not part of the recording, nor are the losses before it).
    """
    from glove.sources import GloveChangedError

    frames: list[DataFrame] = []
    counters = source.counters()
    deadline = time.monotonic() + timeout_s
    limit_us = round(seconds * 1e6)
    while True:
        remaining = deadline - time.monotonic()
        if remaining <= 0:
            return frames, f"wall-clock timeout after {timeout_s:g} s", counters
        try:
            f = source.read(timeout_s=min(remaining, 0.5))
        except GloveChangedError as exc:
            return frames, str(exc), counters
        if f is None:
            if source.finished:
                return frames, "the source ended", source.counters()
            continue
        if frames and f.device_timestamp_us <= frames[-1].device_timestamp_us:
            return frames, "the glove's clock went back (it restarted)", counters
        if frames and f.device_timestamp_us - frames[0].device_timestamp_us >= limit_us:
            return frames, f"{seconds:g} s recorded", counters
        frames.append(f)
        counters = source.counters()


def run(args: argparse.Namespace) -> int:
    from glove.files.recording import save
    from glove.sources import LinkState, SourceError, open_source

    if not args.seconds > 0:
        print("glove-rehab record: --seconds must be positive", file=sys.stderr)
        return 2
    timeout_s = args.timeout_s if args.timeout_s is not None else 2 * args.seconds + 10.0
    try:
        source = open_source(args.source)
    except (SourceError, ValueError, FileNotFoundError) as exc:
        print(f"glove-rehab record: {exc}", file=sys.stderr)
        return 2
    try:
        glove = source.read_hello(timeout_s=args.hello_timeout_s)
        frames, why, counters = record(source, args.seconds, timeout_s)
        state = source.state.value
        final = source.counters()
    except SourceError as exc:
        print(f"glove-rehab record: {exc}", file=sys.stderr)
        return 1
    finally:
        source.close()
    if not frames:
        print(f"glove-rehab record: no frames came from {args.source} ({why}); nothing written", file=sys.stderr)
        return 1
    # A glove that went away and did not come back before the time was up: the frames before it are kept,
    # but the recording is short and the command says so (exit 1), with the disconnect it saw.
    glove_lost = state in (LinkState.LOST.value, LinkState.RECONNECTING.value)
    if glove_lost:
        why = f"the glove was lost and did not come back ({why})"
    try:
        rec = frames_to_recording(glove, frames, args.source)
        path = save(rec, args.out)
    except OSError as exc:
        print(f"glove-rehab record: cannot write {args.out}: {exc.strerror or exc}", file=sys.stderr)
        return 1
    summary = {
        "out": str(path),
        "frames": rec.n_frames,
        "seconds": float(rec.t_s[-1]),
        "stopped": why,
        "state": state,
        "glove_lost": glove_lost,
        "serial_number": glove.serial_number,
        **counters.as_dict(),
        # The counters above stand at the last frame kept; disconnects after it are counted here.
        "disconnects_at_end": final.disconnects,
    }
    if args.json:
        print(json.dumps(summary))
    else:
        print(f"wrote {path}: {rec.n_frames} frames, {summary['seconds']:.2f} s ({why})")
        print("link: " + ", ".join(f"{k} {v}" for k, v in counters.as_dict().items()))
    if glove_lost:
        print(f"glove-rehab record: the glove was lost {summary['seconds']:.2f} s into the recording and did not "
              f"come back; the {rec.n_frames} frames before it are in {path}", file=sys.stderr)
        return 1
    return 0
