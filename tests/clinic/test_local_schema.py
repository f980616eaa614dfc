"""Schema v8 of the home's database: stable session identifiers and the sync bookkeeping."""

from __future__ import annotations

import re
import sqlite3

from assessment.storage import Database
from assessment.storage.salvage import salvage
from tests.clinic.home_seed import add_session, make_home

UUID4 = re.compile(r"^[0-9a-f]{8}-[0-9a-f]{4}-4[0-9a-f]{3}-[89ab][0-9a-f]{3}-[0-9a-f]{12}$")


def test_sessions_stored_before_v8_get_distinct_uuids_and_new_ones_get_one_too(tmp_path):
    path = tmp_path / "home.sqlite3"
    with Database.open(path, schema_version=7) as db:
        pid = db.add_patient("Old Patient")
        for i in range(8):
            add_session(db, pid, seconds=1.0, seed=i, frames=False)
    with Database.open(path) as db:
        assert db.schema_version >= 8 and db.integrity_check() == []
        old = [r[0] for r in db.conn.execute("SELECT uuid FROM sessions ORDER BY id")]
        assert len(old) == 8 == len(set(old)) and all(UUID4.match(u) for u in old)
        sid = add_session(db, pid, seconds=1.0, seed=99, frames=False)
        new = db.conn.execute("SELECT uuid FROM sessions WHERE id = ?", (sid,)).fetchone()[0]
        assert UUID4.match(new) and new not in old
        # The identifier is unique: a copy of another session's cannot be stored.
        try:
            db.conn.execute("UPDATE sessions SET uuid = ? WHERE id = ?", (old[0], sid))
            raise AssertionError("a duplicate uuid was accepted")
        except sqlite3.IntegrityError:
            pass


def test_a_recovered_database_keeps_the_session_identifiers(tmp_path):
    make_home(tmp_path / "home.sqlite3", n_sessions=2, seconds=1.0)
    with Database.open(tmp_path / "home.sqlite3") as db:
        before = [r[0] for r in db.conn.execute("SELECT uuid FROM sessions ORDER BY id")]
    salvage(tmp_path / "home.sqlite3", tmp_path / "copy.sqlite3")
    with Database.open(tmp_path / "copy.sqlite3") as db:
        assert [r[0] for r in db.conn.execute("SELECT uuid FROM sessions ORDER BY id")] == before
