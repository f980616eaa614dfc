"""Sessions stored through the real database API, at chosen times, for the program and adherence tests."""

from __future__ import annotations

from assessment.metrics import RepetitionResult
from tests.assessment import recording_child as child


def store_session(db, patient_id: int, protocol: str, started_utc: str, *, moved: int, still: int = 0,
                  status: str = "complete", hand_role: str = "affected") -> int:
    """A stored session of ``protocol`` begun at ``started_utc`` (ISO 8601 UTC) with ``moved`` repetitions
    in which a movement was detected (alternately successful and not) and ``still`` with none."""
    sid = db.start_session(patient_id, child.glove(), protocol, hand="right", hand_role=hand_role)
    for i in range(moved + still):
        detected = i < moved
        db.add_repetition(sid, RepetitionResult(index=i, gesture=protocol, cue_s=1.0 + 10 * i, detected=detected,
                                                onset_s=1.5 + 10 * i if detected else float("nan"),
                                                success=detected and i % 2 == 0))
    db.set_status(sid, status)
    # The start time is the database's own (now); a test needs the session on a chosen day.
    with db.transaction() as c:
        c.execute("UPDATE sessions SET started_utc = ? WHERE id = ?", (started_utc, sid))
    return sid
