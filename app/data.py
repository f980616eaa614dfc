"""What the views read from and write to the session database, as plain functions for background jobs.

Each function opens its own connection (it runs in a pool thread) and returns plain data, so the GUI thread
never waits on SQLite and never shares a connection across threads. No SQL here: sessions are summed up by
:mod:`assessment.summaries` (the same figures as ``history`` and the PDF report) and everything else goes
through :class:`~assessment.storage.Database`.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

from assessment import summaries
from assessment.storage import Database, SessionInfo
from assessment.summaries import SessionSummary


@dataclass(frozen=True)
class SessionDetail:
    """A session's recorded curves and repetitions (for the detail panel and the 3D replay)."""

    info: SessionInfo
    t_s: np.ndarray
    angles_rad: np.ndarray
    joint_names: tuple[str, ...]
    repetitions: list[dict] = field(default_factory=list)
    events: list[tuple[float, str, dict]] = field(default_factory=list)
    summary: SessionSummary | None = None


def list_patients(db_path: Path) -> list[tuple[int, str, float | None]]:
    """(id, name, hand length in mm or None) of every patient, by name (:func:`assessment.summaries.patients`)."""
    with Database.open(db_path) as db:
        return summaries.patients(db)


def add_patient(db_path: Path, name: str, hand_length_mm: float | None = None) -> tuple[int, str]:
    """Add a patient (hand length in mm, or None); returns its id and its name as stored (stripped)."""
    with Database.open(db_path) as db:
        pid = db.add_patient(name, hand_length_mm=hand_length_mm)
        return pid, name.strip()


def patient_history(db_path: Path, patient_id: int) -> list[SessionSummary]:
    """Every session of a patient, oldest first, summed up by :mod:`assessment.summaries` (as ``history``
    and the PDF report do)."""
    with Database.open(db_path) as db:
        return summaries.patient_sessions(db, patient_id)


def session_detail(db_path: Path, session_id: int) -> SessionDetail:
    """One session's angles, repetitions, events and summary, read on a connection of its own."""
    with Database.open(db_path) as db:
        t, a, names = db.angles(session_id)
        info = db.session(session_id)
        return SessionDetail(info, t, a, names, db.repetitions(session_id), db.events(session_id),
                             summaries.session_summary(db, info))


def write_progress_report(db_path: Path, patient_name: str, out: Path, language: str = "en") -> Path:
    """The patient's progress report (:func:`assessment.report.write_report`, the PDF of ``glove-rehab
    report``) written to ``out`` in ``language``; runs in a pool thread, on its own connection."""
    from assessment import report

    with Database.open(db_path) as db:
        return report.write_report(db, patient_name, out, language)


def export_session_files(db_path: Path, session_id: int, out_dir: Path) -> dict[str, Path]:
    """Export a session to ``out_dir`` (:func:`assessment.storage.export_session`); the files written by kind."""
    from assessment.storage import export_session

    with Database.open(db_path) as db:
        return export_session(db, session_id, out_dir)


def affected_hand(db_path: Path, patient_id: int) -> str:
    """The hand the stroke affected, as recorded for the patient: ``left``, ``right`` or ``unknown``."""
    with Database.open(db_path) as db:
        return db.affected_hand(patient_id)


def set_affected_hand(db_path: Path, patient_id: int, side: str) -> str:
    """Record the hand the stroke affected (``left``, ``right``, ``unknown``); returns it."""
    with Database.open(db_path) as db:
        db.set_affected_hand(patient_id, side)
        return side
