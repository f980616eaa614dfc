"""Programs down, adherence up: the clinic's side of a home program (``docs/programs.md``, ``docs/clinic.md``).

- A therapist sets or edits a patient's program at the clinic (:func:`send_program`, on the therapist's own
  login: the policies admit only assigned patients). It is stored whole (``Program.to_dict()``) by its uuid
  with its ``updated_utc``; an edit is a newer copy of the same uuid, a withdrawal a copy with
  ``withdrawn_utc`` set.
- Each sync pass brings the patient's programs down (:func:`pull_programs`) and stores each with
  :func:`assessment.programs.save_program`, which keeps the newer of the two copies: applying the same
  program twice changes nothing, and the home's database stays the source of truth for what was in force.
- Each pass sends the home's weekly adherence up (:func:`push_adherence`): every ``adherence_weeks`` row by
  its uuid, its figures updated in place (the running week) and ``superseded_utc`` set when a week was
  revised, so the overview shows the home's own figure.
"""

from __future__ import annotations

import json
from datetime import datetime, timezone

import psycopg

from assessment.clinic.errors import ClinicError
from assessment.programs import Program, refresh_adherence, save_program
from assessment.storage.database import Database
from assessment.storage.errors import StorageError


def send_program(conn: psycopg.Connection, patient_code: str, program: Program) -> Program:
    """Store ``program`` for the patient ``patient_code`` on the server, as set at the clinic now.

    Returns the copy stored (``origin`` ``clinic``, ``updated_utc`` now). :class:`ClinicError` when the
    connection may not see that patient (not assigned) or the program belongs to another patient.
    """
    row = conn.execute("SELECT id FROM clinic.patients WHERE code = %s", (patient_code,)).fetchone()
    if row is None:
        raise ClinicError(f"no patient {patient_code!r} that this login may read")
    now = datetime.now(timezone.utc).isoformat(timespec="milliseconds")
    d = program.to_dict()
    d.update(origin="clinic", updated_utc=now, created_utc=d.get("created_utc") or now)
    stored = Program.from_dict(d)
    with conn.transaction():
        owner = conn.execute("SELECT patient_id FROM clinic.programs WHERE uuid = %s", (stored.uuid,)).fetchone()
        if owner is not None and owner[0] != row[0]:
            raise ClinicError(f"program {stored.uuid} belongs to another patient")
        conn.execute("INSERT INTO clinic.programs (uuid, patient_id, program, updated_utc) VALUES (%s, %s, %s, %s) "
                     "ON CONFLICT (uuid) DO UPDATE SET program = EXCLUDED.program, updated_utc = EXCLUDED.updated_utc, "
                     "set_by = session_user", (stored.uuid, row[0], json.dumps(stored.to_dict()), now))
    return stored


def pull_programs(conn: psycopg.Connection, db: Database, patient_id: int) -> int:
    """Store the patient's programs from the server at home; returns how many changed the home's copy.

    A program the home cannot accept (malformed) raises :class:`ClinicError`; nothing of it is stored.
    """
    changed = 0
    for (doc,) in conn.execute("SELECT program FROM clinic.programs ORDER BY updated_utc").fetchall():
        try:
            program = Program.from_dict(doc)
        except ValueError as exc:
            raise ClinicError(f"the clinic sent a program this computer cannot use: {exc}") from None
        changed += bool(save_program(db, patient_id, program))
    return changed


def push_adherence(conn: psycopg.Connection, db: Database, patient_id: int, server_patient: str) -> int:
    """Send the home's weekly adherence rows (refreshed first where the database can be written); returns
    how many rows were sent."""
    try:
        refresh_adherence(db, patient_id)
    except (StorageError, ValueError):
        pass  # a read-only or full database: send what is stored
    rows = db.conn.execute("SELECT uuid, week_start, timezone, sessions_done, sessions_prescribed, sessions_partial, "
                           "final, computed_utc, superseded_utc FROM adherence_weeks WHERE patient_id = ?",
                           (patient_id,)).fetchall()
    if not rows:
        return 0
    with conn.transaction():
        conn.cursor().executemany(
            "INSERT INTO clinic.adherence_weeks (uuid, patient_id, week_start, timezone, sessions_done, "
            "sessions_prescribed, sessions_partial, final, computed_utc, superseded_utc) "
            "VALUES (%s, %s, %s, %s, %s, %s, %s, %s, %s, %s) ON CONFLICT (uuid) DO UPDATE SET "
            "sessions_done = EXCLUDED.sessions_done, sessions_prescribed = EXCLUDED.sessions_prescribed, "
            "sessions_partial = EXCLUDED.sessions_partial, final = EXCLUDED.final, "
            "computed_utc = EXCLUDED.computed_utc, superseded_utc = EXCLUDED.superseded_utc",
            [(r[0], server_patient, r[1], r[2], r[3], r[4], r[5], bool(r[6]), r[7], r[8]) for r in rows])
    return len(rows)
