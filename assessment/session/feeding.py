"""Reading a glove source in chunks and feeding a session with them: the loop's two steps that the headless
session (``assessment/cli/session.py``) and a headless game (``assessment/games/play.py``) share."""

from __future__ import annotations

import numpy as np


def read_chunk(source, max_frames: int) -> list:
    """Frames available now, at most ``max_frames`` (waiting up to 50 ms for the first); [] when none came."""
    frames = []
    frame = source.read(timeout_s=0.05)
    while frame is not None:
        frames.append(frame)
        if len(frames) >= max_frames:
            break
        frame = source.read(timeout_s=0.0)
    return frames


def feed_chunk(session, pipeline, frames: list) -> list:
    """Stack ``frames`` (raw data frames, in order) into arrays, run them through ``pipeline`` and give the
    raw frames with what it made of them to ``session``; returns the session's updates."""
    ts = np.array([f.device_timestamp_us for f in frames], dtype=np.int64)
    seq = np.array([f.seq for f in frames], dtype=np.uint16)
    gyr, acc = np.stack([f.raw_gyr for f in frames]), np.stack([f.raw_acc for f in frames])
    mag, status = np.stack([f.raw_mag for f in frames]), np.stack([f.imu_status for f in frames])
    return session.feed(ts, seq, gyr, acc, mag, status, pipeline.feed(gyr, acc, mag, status, ts))
