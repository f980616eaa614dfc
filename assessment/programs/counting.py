"""Which stored sessions count against a program, read from what the hand did.

A session counts as **done** for an exercise on a day when all of these hold (``docs/programs.md``):

1. it ran that exercise's protocol (``sessions.protocol``);
2. it started on that day of the patient's calendar (:func:`assessment.programs.calendar.local_date`);
3. it is ``complete``: the protocol ran to its end;
4. it holds at least the prescribed ``sets`` × ``repetitions`` repetitions **with a movement detected**
   (outcome ``success`` or ``not_successful``; a cue the hand did not answer, ``no_movement``, is not a
   repetition done), so a session cut short, or run with fewer repetitions than prescribed, is not done;
5. it did not measure the unaffected hand (``hand_role`` ``unaffected``: that session is the patient's own
   norm, not the exercise of the affected hand).

A session of the exercise on that day that misses 3 or 4 but holds at least one repetition with a movement
is **partial**: shown to the patient and the therapist ("1 partial"), never counted as done, since half a
dose is not the dose. A session still ``recording`` is neither.
"""

from __future__ import annotations

from dataclasses import dataclass
from datetime import date

from assessment.programs.calendar import local_date

DONE_OUTCOMES = ("success", "not_successful")
"""Repetition outcomes with a movement detected: repetitions the hand did, successful or not."""

DONE, PARTIAL, NOT_COUNTED = "done", "partial", "not_counted"


@dataclass(frozen=True)
class SessionRecord:
    """What counting needs of a stored session.

    Attributes
    ----------
    session_id, protocol, started_utc (ISO 8601), status, hand_role : as stored.
    repetitions_done : repetitions with a movement detected (:data:`DONE_OUTCOMES`).
    """

    session_id: int
    protocol: str
    started_utc: str
    status: str
    hand_role: str
    repetitions_done: int

    def day(self, zone_name: str) -> date:
        return local_date(self.started_utc, zone_name)


def classify(session: SessionRecord, required_repetitions: int) -> str:
    """:data:`DONE`, :data:`PARTIAL` or :data:`NOT_COUNTED` for a session of the prescribed exercise on
    the prescribed day (rules 3-5 of the module docstring; 1 and 2 are the caller's)."""
    if session.hand_role == "unaffected" or session.status == "recording" or session.repetitions_done < 1:
        return NOT_COUNTED
    if session.status == "complete" and session.repetitions_done >= required_repetitions:
        return DONE
    return PARTIAL


def session_records(db, patient_id: int) -> list[SessionRecord]:
    """Every stored session of a patient as a :class:`SessionRecord`, in start order (as
    :meth:`~assessment.storage.Database.sessions` orders them).

    One query for the sessions and their repetitions done together, the columns counting needs only: a year
    of two sessions a day of two exercises is 1,460 sessions, read whenever the plan is shown.
    """
    marks = ", ".join("?" * len(DONE_OUTCOMES))
    rows = db.conn.execute(
        "SELECT s.id, s.protocol, s.started_utc, s.status, s.hand_role, "
        f"(SELECT count(*) FROM repetitions r WHERE r.session_id = s.id AND r.outcome IN ({marks})) "
        "FROM sessions s WHERE s.patient_id = ? ORDER BY s.started_utc, s.id",
        (*DONE_OUTCOMES, patient_id)).fetchall()
    return [SessionRecord(*r) for r in rows]
