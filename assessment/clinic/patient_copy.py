"""A patient's data from the clinic server, as a home session database: what the clinic window opens.

A therapist at the clinic sees the same progress view and report as at the patient's home, computed by the
same code (:mod:`assessment.summaries`, :mod:`assessment.report`) from the same rows. The sync sends the
home's rows as they are stored (:mod:`.sync`); :func:`copy_patient` does the reverse, on the therapist's own
login (so the server's row-level security decides what may be copied): it writes the patient's sessions,
repetitions, metrics, events, joint angles (with their SDs) and programs into a new SQLite database of the
home's schema, through the same columns (raw frames too, where the server holds them). Summaries computed
from the copy equal the home's (``tests/clinic/test_patient_copy.py`` compares them field by field).

What the server does not hold stays unknown in the copy, never guessed: the patient's hand length (the 3D
replay draws the default hand) and the glove's calibrations. The affected hand is taken from the sessions:
the hand of a session recorded as the affected one. The patient's
calendar (for adherence) is the time zone of the home's latest adherence week. Raw frames are on the server
only where the home was asked to send them (``sync --frames``): a session without them counts no frames
stored in the copy (its data-quality line says so), its figures are the same.

The copy is patient data: it goes in a folder readable by the user only (:func:`private_copy_dir`), which
the window removes when it closes.
"""

from __future__ import annotations

import json
import os
import shutil
import tempfile
from dataclasses import dataclass
from datetime import datetime, timezone
from pathlib import Path
from typing import TYPE_CHECKING

from assessment.clinic.errors import ClinicError
from assessment.clinic.sync import FRAME_COLUMNS
from assessment.programs import Program, save_program, set_patient_timezone
from assessment.storage.database import Database

if TYPE_CHECKING:
    import psycopg


@dataclass(frozen=True)
class PatientCopy:
    """A copied patient: the database file, the patient's id and name in it, and what was copied.

    Attributes
    ----------
    db_path : Path
        The SQLite database (home schema, latest version).
    patient_id : int
        The patient's id in it.
    name : str
        The name the copy gives the patient: ``"<code> <display name>"`` (the clinic's code keeps two
        patients of the same name apart).
    sessions : int
        Sessions copied.
    programs : int
        Programs copied.
    """

    db_path: Path
    patient_id: int
    name: str
    sessions: int
    programs: int


def private_copy_dir() -> Path:
    """A new folder for one copy, readable by the user only (mode 0700, in the system's temporary folder)."""
    path = Path(tempfile.mkdtemp(prefix="glove-rehab-clinic-"))
    os.chmod(path, 0o700)
    return path


def remove_copy(copy: PatientCopy) -> None:
    """Delete a copy's folder (and the database in it)."""
    shutil.rmtree(copy.db_path.parent, ignore_errors=True)


def _iso(t: datetime | None) -> str | None:
    """A server time as the home stores it: UTC, ISO 8601 with milliseconds (``utc_now``'s form)."""
    return None if t is None else t.astimezone(timezone.utc).isoformat(timespec="milliseconds")


def copy_patient(conn: psycopg.Connection, patient_code: str, db_path: str | os.PathLike, *,
                 with_frames: bool = True) -> PatientCopy:
    """Copy the patient ``patient_code``'s data from the server into a new database at ``db_path``.

    ``with_frames``: also the raw frames the server holds (those a home sent with ``sync --frames``); without
    them a session's "frames stored" counts only what the copy holds.

    ``conn`` is a therapist's (or an administrator's) connection; a patient this login may not read is
    refused with :class:`ClinicError`, as is a ``db_path`` that exists already (a copy never writes into a
    home's database). The whole copy is read in one repeatable-read transaction, so a home uploading
    meanwhile cannot leave it half of one state and half of another.
    """
    db_path = Path(db_path)
    if db_path.exists():
        raise ClinicError(f"{db_path} exists already: a clinic copy is always a new database")
    with conn.transaction():
        conn.execute("SET TRANSACTION ISOLATION LEVEL REPEATABLE READ, READ ONLY")
        row = conn.execute("SELECT id, code, display_name, notes FROM clinic.patients WHERE code = %s",
                           (patient_code,)).fetchone()
        if row is None:
            raise ClinicError(f"no patient {patient_code!r} that this login may read")
        server_id, code, display_name, notes = row
        sessions = conn.execute(
            "SELECT uuid, protocol, layout, rate_hz, glove_json, joint_names, source, started_utc, ended_utc, status, "
            "status_message, lost_frames, magnetic_disturbance_s, reconnections, hand, hand_role "
            "FROM clinic.sessions WHERE patient_id = %s ORDER BY started_utc, uuid", (server_id,)).fetchall()
        reps = _by_session(conn.execute(
            "SELECT session_uuid, idx, gesture, cue_s, onset_s, peak_s, release_s, end_s, success, outcome, "
            "failure_reason FROM clinic.repetitions WHERE patient_id = %s ORDER BY session_uuid, idx",
            (server_id,)).fetchall())
        metrics = _by_session(conn.execute(
            "SELECT session_uuid, repetition_idx, name, subject, value, unit, sd, estimated FROM clinic.metrics "
            "WHERE patient_id = %s ORDER BY session_uuid, seq", (server_id,)).fetchall())
        events = _by_session(conn.execute(
            "SELECT session_uuid, t_s, kind, payload FROM clinic.events WHERE patient_id = %s "
            "ORDER BY session_uuid, seq", (server_id,)).fetchall())
        angles = _by_session(conn.execute(
            "SELECT session_uuid, first_sample, n_samples, t_s, angles_rad, angles_sd_rad FROM clinic.angle_batches "
            "WHERE patient_id = %s ORDER BY session_uuid, first_sample", (server_id,)).fetchall())
        frames = _by_session(conn.execute(
            f"SELECT session_uuid, {', '.join(FRAME_COLUMNS)} FROM clinic.frame_batches WHERE patient_id = %s "
            "ORDER BY session_uuid, first_frame", (server_id,)).fetchall()) if with_frames else {}
        programs = [doc for (doc,) in conn.execute(
            "SELECT program FROM clinic.programs WHERE patient_id = %s ORDER BY updated_utc", (server_id,))]
        zone_row = conn.execute(
            "SELECT timezone FROM clinic.adherence_weeks WHERE patient_id = %s "
            "ORDER BY week_start DESC, computed_utc DESC LIMIT 1", (server_id,)).fetchone()

    name = f"{code} {display_name}"
    affected = next((s[14] for s in reversed(sessions) if s[15] == "affected" and s[14] in ("left", "right")),
                    None) or next((_other(s[14]) for s in reversed(sessions)
                                   if s[15] == "unaffected" and s[14] in ("left", "right")), "unknown")
    with Database.open(db_path) as db:
        os.chmod(db_path, 0o600)
        pid = db.add_patient(name, notes=notes, affected_hand=affected)
        if zone_row is not None:
            set_patient_timezone(db, pid, zone_row[0])
        with db.transaction() as c:
            for s in sessions:
                key = str(s[0])
                _insert_session(c, pid, s, reps.get(key, []), metrics.get(key, []), events.get(key, []),
                                angles.get(key, []), frames.get(key, []))
        for doc in programs:
            try:
                save_program(db, pid, Program.from_dict(doc))
            except ValueError as exc:
                raise ClinicError(f"the clinic holds a program this program cannot read: {exc}") from None
    return PatientCopy(db_path, pid, name, len(sessions), len(programs))


def _other(side: str) -> str:
    return "left" if side == "right" else "right"


def _by_session(rows: list[tuple]) -> dict[str, list[tuple]]:
    """Rows keyed by their first column (the session's uuid, as text), the rest in order."""
    out: dict[str, list[tuple]] = {}
    for r in rows:
        out.setdefault(str(r[0]), []).append(tuple(r[1:]))
    return out


def _insert_session(c, patient_id: int, s: tuple, reps: list[tuple], metrics: list[tuple], events: list[tuple],
                    angles: list[tuple], frames: list[tuple]) -> None:
    """One session and its rows, in the home's columns (the recorder's forms: JSON text, 0/1 flags)."""
    (uuid, protocol, layout, rate_hz, glove_json, joint_names, source, started, ended, status, message, lost,
     disturbance_s, reconnections, hand, hand_role) = s
    sid = c.execute(
        "INSERT INTO sessions (patient_id, protocol, layout, rate_hz, glove_json, joint_names_json, source, "
        "started_utc, ended_utc, status, status_message, lost_frames, magnetic_disturbance_s, reconnections, hand, "
        "hand_role, uuid) VALUES (?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?)",
        (patient_id, protocol, layout, rate_hz, glove_json, json.dumps(list(joint_names)), source, _iso(started),
         _iso(ended), status, message, lost, disturbance_s, reconnections, hand, hand_role, str(uuid))).lastrowid
    rep_ids = {}
    for idx, gesture, cue, onset, peak, release, end, success, outcome, reason in reps:
        rep_ids[idx] = c.execute(
            "INSERT INTO repetitions (session_id, idx, gesture, cue_s, onset_s, peak_s, release_s, end_s, success, "
            "outcome, failure_reason) VALUES (?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?)",
            (sid, idx, gesture, cue, onset, peak, release, end, int(success), outcome, reason)).lastrowid
    c.executemany(
        "INSERT INTO metrics (session_id, repetition_id, name, subject, value, unit, sd, estimated) "
        "VALUES (?, ?, ?, ?, ?, ?, ?, ?)",
        [(sid, None if rep_idx is None else rep_ids[rep_idx], name, subject, value, unit, sd,
          None if estimated is None else int(estimated))
         for rep_idx, name, subject, value, unit, sd, estimated in metrics])
    # The payload goes back as the text the home stored: psycopg reads jsonb as Python values.
    c.executemany("INSERT INTO session_events (session_id, t_s, kind, payload_json) VALUES (?, ?, ?, ?)",
                  [(sid, t, kind, json.dumps(payload)) for t, kind, payload in events])
    c.executemany(
        "INSERT INTO angle_batches (session_id, first_sample, n_samples, t_s, angles_rad, angles_sd_rad) "
        "VALUES (?, ?, ?, ?, ?, ?)",
        [(sid, first, n, bytes(t), bytes(a), None if sd is None else bytes(sd)) for first, n, t, a, sd in angles])
    c.executemany(
        f"INSERT INTO frame_batches (session_id, {', '.join(FRAME_COLUMNS)}) "
        f"VALUES (?, {', '.join(['?'] * len(FRAME_COLUMNS))})",
        [(sid, first, n, *(bytes(b) for b in blobs)) for first, n, *blobs in frames])
