"""A game (or any guided session) played headless to its end: the source read in chunks, the pipeline fed.

What ``bench game`` and the tests run; the window runs the same :class:`~assessment.games.GameSession`
through its worker thread instead.
"""

from __future__ import annotations

import numpy as np

from assessment.session import GuidedSession, session_hand
from glove.pipeline import Pipeline
from glove.solver import solver_for_layout

CHUNK_FRAMES = 50


def _chunk(source) -> list:
    """Frames available now, at most :data:`CHUNK_FRAMES` (waiting up to 50 ms for the first)."""
    frames = []
    frame = source.read(timeout_s=0.05)
    while frame is not None:
        frames.append(frame)
        if len(frames) >= CHUNK_FRAMES:
            break
        frame = source.read(timeout_s=0.0)
    return frames


def play(session: GuidedSession, hand_length_mm: float | None = None, prepare=None) -> GuidedSession:
    """Run ``session`` (not begun) to its end and close it; returns it.

    ``prepare(source)``, when given, is called once the source is open (a test makes its patient still).
    """
    source = session.open_source()
    try:
        if prepare is not None:
            prepare(source)
        glove = source.read_hello()
        hand, _ = session_hand(hand_length_mm, session.source_url, side=session.exercise_hand)
        pipeline = Pipeline(glove, hand, session.calibration(glove),
                            solver=solver_for_layout(hand, glove.sensor_segments))
        session.begin(pipeline)
        reason = "done"
        while not session.done:
            frames = _chunk(source)
            if not frames:
                if source.finished:
                    reason = "ended"
                    break
                continue
            ts = np.array([f.device_timestamp_us for f in frames], dtype=np.int64)
            gyr, acc = np.stack([f.raw_gyr for f in frames]), np.stack([f.raw_acc for f in frames])
            mag, status = np.stack([f.raw_mag for f in frames]), np.stack([f.imu_status for f in frames])
            seq = np.array([f.seq for f in frames], dtype=np.uint16)
            session.feed(ts, seq, gyr, acc, mag, status, pipeline.feed(gyr, acc, mag, status, ts))
        session.finish(reason)
    finally:
        source.close()
    return session
