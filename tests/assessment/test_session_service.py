"""The guided session service on its own: a full disk in the middle of a session, and the end of a
session stored where the protocol ended (the two-adapter test is tests/app/test_session_service.py)."""

from __future__ import annotations

import numpy as np
import pytest

from assessment.cli.session import CHUNK_FRAMES
from assessment.protocols import load_protocol
from assessment.session import GuidedSession, session_hand
from assessment.session.feeding import feed_chunk, read_chunk
from assessment.storage import Database
from glove.pipeline import Pipeline
from glove.solver import solver_for_layout

SIM = "sim://?layout=reduced&impairment=0.2&seed=11&glove_seed=12&speed=max"


def start(db: Database, reps: int = 2, side: str = "right") -> tuple[GuidedSession, Pipeline]:
    sim = SIM + f"&hand={side}"
    session = GuidedSession(db, db.add_patient("P"), load_protocol("fist_clench", reps), sim, hand=side)
    glove = session.open_source().read_hello()
    hand, _ = session_hand(None, sim, side=side)
    pipeline = Pipeline(glove, hand, session.calibration(glove), solver=solver_for_layout(hand, glove.sensor_segments))
    session.begin(pipeline)
    return session, pipeline


def run(session: GuidedSession, pipeline: Pipeline, stop_when=lambda updates: False) -> list:
    seen = []
    while not session.done:
        chunk = read_chunk(session.source, CHUNK_FRAMES)
        if not chunk:
            assert not session.source.finished
            continue
        updates = feed_chunk(session, pipeline, chunk)
        seen += updates
        if stop_when(updates):
            break
    return seen


def test_a_full_disk_mid_session_fails_the_session_cleanly(tmp_path):
    with Database.open(tmp_path / "db.sqlite3") as db:
        session, pipeline = start(db)
        try:
            pages = db.conn.execute("PRAGMA page_count").fetchone()[0]
            db.conn.execute(f"PRAGMA max_page_count = {pages + 60}")
            updates = run(session, pipeline)
            session.finish("done")
        finally:
            session.source.close()
        stopped = [u for u in updates if u.recording_stopped]
        assert len(stopped) == 1 and "disk is full" in stopped[0].message
        assert session.done and session.status == "failed"
        info = db.session(session.session_id)
        assert info.status == "failed" and "disk is full" in info.status_message
        assert db.integrity_check() == []
        assert session.window_summary("done")["failure"].startswith("Recording stopped")


@pytest.mark.parametrize("side", ["right", "left"])
def test_nothing_after_the_protocols_end_is_stored(tmp_path, side):
    with Database.open(tmp_path / "db.sqlite3") as db:
        session, pipeline = start(db, side=side)
        try:
            run(session, pipeline)
            session.finish("done")
        finally:
            session.source.close()
        assert session.status == "complete"
        end_s = max(t for t, _, _ in db.events(session.session_id))
        t, _, _ = db.angles(session.session_id)
        frames = db.recording(session.session_id).device_timestamp_us
        assert t[-1] <= end_s + 1e-9 and end_s - t[-1] < 0.05  # up to the end, not a sample more
        assert (frames[-1] - frames[0]) * 1e-6 <= end_s + 1e-9
        assert np.all(np.diff(t) > 0)
        res = session.results()
        assert res["status"] == "complete" and len(res["repetitions"]) == 2
        assert res["hand"] == side == db.session(session.session_id).hand and res["hand_role"] == "unknown"
        assert all(r["recognised"] == "fist_clench" and r["success"] for r in res["repetitions"])
        assert res["quality"]["frames"] == frames.size
