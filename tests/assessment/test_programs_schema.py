"""Schema v7: home programs, their exercises, the patient's time zone and stored weekly adherence."""

from __future__ import annotations

import sqlite3
import uuid

import pytest

from assessment.storage import LATEST_VERSION, Database
from assessment.storage.schema import migrate
from tests.assessment.test_storage import populate_v1

PROGRAM = ("INSERT INTO programs (uuid, patient_id, start_date, end_date, sessions_per_day, days_per_week, "
           "created_utc, updated_utc) VALUES (?, ?, ?, ?, ?, ?, '2026-12-14T09:00:00+00:00', "
           "'2026-12-14T09:00:00+00:00')")
EXERCISE = ("INSERT INTO program_exercises (program_id, position, protocol, repetitions, sets, target_tam_rad, "
            "target_success_rate) VALUES (?, ?, ?, ?, ?, ?, ?)")
WEEK = ("INSERT INTO adherence_weeks (uuid, patient_id, week_start, timezone, sessions_done, sessions_prescribed, "
        "sessions_partial, final, programs_json, days_json, rule_version, computed_utc, superseded_utc) "
        "VALUES (?, ?, ?, 'Europe/Berlin', ?, 10, 0, 1, '[]', '{}', 1, 'now', ?)")


def at_version(tmp_path, version: int):
    path = tmp_path / "db.sqlite3"
    if version >= 1:
        populate_v1(path)
        conn = sqlite3.connect(path, isolation_level=None)
        try:
            migrate(conn, version)
        finally:
            conn.close()
    return path


@pytest.mark.parametrize("start_version", range(0, 7))
def test_v7_from_every_earlier_version_adds_programs_and_adherence(tmp_path, start_version):
    """Old patients and sessions survive; the new tables take programs and weeks and check what they hold."""
    with Database.open(at_version(tmp_path, start_version)) as db:
        assert db.schema_version == LATEST_VERSION >= 7 and db.integrity_check() == []
        c = db.conn
        pid = db.patient_id_or_add("Old Patient")
        assert c.execute("SELECT timezone FROM patients WHERE id = ?", (pid,)).fetchone()[0] is None
        c.execute("UPDATE patients SET timezone = 'Europe/Berlin' WHERE id = ?", (pid,))
        if start_version >= 1:
            assert db.session(1).protocol == "fist_clench"  # the old session is still there
        u = str(uuid.uuid4())
        prog = c.execute(PROGRAM, (u, pid, "2026-12-14", None, 2, 5)).lastrowid
        c.execute(EXERCISE, (prog, 0, "fist_clench", 10, 2, None, 0.8))
        c.execute(EXERCISE, (prog, 1, "index_point", 5, 1, 3.5, None))
        row = c.execute("SELECT origin, notes, author, withdrawn_utc FROM programs WHERE uuid = ?", (u,)).fetchone()
        assert tuple(row) == ("home", "", "", None)
        assert c.execute("SELECT count(*) FROM program_exercises WHERE program_id = ?", (prog,)).fetchone()[0] == 2

        refused = [
            (PROGRAM, (u, pid, "2026-12-21", None, 1, 5)),  # the uuid is unique
            (PROGRAM, ("short", pid, "2026-12-21", None, 1, 5)),
            (PROGRAM, (str(uuid.uuid4()), pid, "2026-02-30", None, 1, 5)),  # not a date
            (PROGRAM, (str(uuid.uuid4()), pid, "14.12.2026", None, 1, 5)),
            (PROGRAM, (str(uuid.uuid4()), pid, "2026-12-14", "2026-12-13", 1, 5)),  # ends before it starts
            (PROGRAM, (str(uuid.uuid4()), pid, "2026-12-14", None, 0, 5)),
            (PROGRAM, (str(uuid.uuid4()), pid, "2026-12-14", None, 1, 8)),
            (PROGRAM, (str(uuid.uuid4()), 999, "2026-12-14", None, 1, 5)),  # no such patient
            (EXERCISE, (prog, 2, "fist_clench", 10, 2, None, None)),  # once per program
            (EXERCISE, (prog, 1, "range_of_motion", 10, 2, None, None)),  # position taken
            (EXERCISE, (prog, 3, "range_of_motion", 0, 2, None, None)),
            (EXERCISE, (prog, 3, "range_of_motion", 10, 11, None, None)),
            (EXERCISE, (prog, 3, "range_of_motion", 10, 2, -1.0, None)),
            (EXERCISE, (prog, 3, "range_of_motion", 10, 2, None, 1.5)),
            (WEEK, (str(uuid.uuid4()), pid, "2026-12-15", 3, None)),  # weeks start on Monday
            (WEEK, (str(uuid.uuid4()), pid, "2026-12-14", 11, None)),  # more done than prescribed
        ]
        for sql, args in refused:
            with pytest.raises(sqlite3.IntegrityError):
                c.execute(sql, args)

        c.execute(WEEK, (str(uuid.uuid4()), pid, "2026-12-14", 3, "later"))  # a superseded figure
        c.execute(WEEK, (str(uuid.uuid4()), pid, "2026-12-14", 4, None))  # the current one
        with pytest.raises(sqlite3.IntegrityError):  # one current figure per patient and week
            c.execute(WEEK, (str(uuid.uuid4()), pid, "2026-12-14", 5, None))
        with pytest.raises(sqlite3.IntegrityError):  # a patient with programs cannot be deleted
            c.execute("DELETE FROM patients WHERE id = ?", (pid,))
        c.execute("DELETE FROM programs WHERE id = ?", (prog,))  # its exercises go with it
        assert c.execute("SELECT count(*) FROM program_exercises").fetchone()[0] == 0
