"""A game (or any guided session) played headless to its end: the source read in chunks, the pipeline fed.

What ``bench game`` and the tests run; the window runs the same :class:`~assessment.games.GameSession`
through its worker thread instead.
"""

from __future__ import annotations

from assessment.session import GuidedSession, session_hand
from assessment.session.feeding import feed_chunk, read_chunk
from glove.pipeline import Pipeline
from glove.solver import solver_for_layout

CHUNK_FRAMES = 50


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
            frames = read_chunk(source, CHUNK_FRAMES)
            if not frames:
                if source.finished:
                    reason = "ended"
                    break
                session.tick()
                continue
            feed_chunk(session, pipeline, frames)
        session.finish(reason)
    finally:
        source.close()
    return session
