"""Programs and adherence in the database: idempotent saving by uuid, the patient's zone, stored weeks that
never change without trace, read-only databases."""

from __future__ import annotations

import dataclasses
import os
from datetime import date, datetime, timezone

import pytest

from assessment.programs import (
    Exercise,
    Program,
    patient_adherence,
    patient_timezone,
    plan_for_today,
    programs,
    refresh_adherence,
    save_program,
    stored_weeks,
    withdraw_program,
)
from assessment.storage import Database
from tests.assessment.program_helpers import store_session

FIST = Exercise("fist_clench", repetitions=10, sets=2)


def utc(text: str) -> datetime:
    return datetime.fromisoformat(text).replace(tzinfo=timezone.utc)


@pytest.fixture
def db(tmp_path):
    with Database.open(tmp_path / "db.sqlite3") as d:
        yield d


def test_saving_a_program_is_idempotent_by_uuid_and_the_newer_copy_wins(db):
    pid = db.add_patient("Ann")
    p = Program((FIST,), sessions_per_day=2, days_per_week=5, start=date(2026, 12, 14), notes="Slowly",
                created_utc="2026-12-10T09:00:00+00:00", updated_utc="2026-12-10T09:00:00+00:00")
    assert save_program(db, pid, p, zone_name="Europe/Berlin")
    assert not save_program(db, pid, p)  # the same copy again: nothing changes
    assert programs(db, pid) == [p]
    newer = dataclasses.replace(p, exercises=(Exercise("index_point", 5, 3, target_success_rate=0.7),),
                                notes="Faster", origin="clinic", updated_utc="2026-12-11T09:00:00+00:00")
    assert save_program(db, pid, newer)
    assert programs(db, pid) == [newer]  # its exercises replaced, not added
    assert not save_program(db, pid, p)  # an older copy does not undo the newer one
    assert programs(db, pid) == [newer]
    assert db.conn.execute("SELECT count(*) FROM program_exercises").fetchone()[0] == 1
    # Times compare as instants, whatever their spelling: 09:30Z is newer than 09:00+00:00, 10:00+01:00 is not.
    assert not save_program(db, pid, dataclasses.replace(p, notes="x", updated_utc="2026-12-11T10:00:00+01:00"))
    assert save_program(db, pid, dataclasses.replace(newer, notes="Z", updated_utc="2026-12-11T09:30:00Z"))
    assert programs(db, pid)[0].notes == "Z"
    with pytest.raises(ValueError, match="not a time"):
        save_program(db, pid, dataclasses.replace(newer, updated_utc="yesterday"))
    other = db.add_patient("Bob")
    with pytest.raises(ValueError, match="another patient"):
        save_program(db, other, dataclasses.replace(newer, updated_utc="2026-12-12T09:00:00+00:00"))
    with pytest.raises(ValueError, match="no patient"):
        save_program(db, 999, dataclasses.replace(p, uuid="0b8b2a7e-1d1a-4c1e-9b7e-3f1f7c9f0a11"))


def test_a_program_travels_as_json_and_back_unchanged(db):
    """What a clinic sends down is the ``program show --json`` object; a broken one is refused plainly."""
    import json

    p = Program((FIST, Exercise("index_point", 5, target_tam_rad=3.5, target_success_rate=0.75)), 3, 6,
                date(2026, 12, 14), date(2027, 1, 31), notes="Slowly", author="T.", origin="clinic",
                created_utc="2026-12-10T09:00:00+00:00", updated_utc="2026-12-11T09:00:00+00:00")
    assert Program.from_dict(json.loads(json.dumps(p.to_dict()))) == p
    broken = p.to_dict()
    del broken["days_per_week"]
    with pytest.raises(ValueError, match="not a program: missing or malformed 'days_per_week'"):
        Program.from_dict(broken)
    with pytest.raises(ValueError, match="sessions per day"):
        Program.from_dict({**p.to_dict(), "sessions_per_day": 99})


def test_the_patients_zone_is_stored_with_the_first_program(db):
    pid = db.add_patient("Ann")
    assert patient_timezone(db, pid) is None
    save_program(db, pid, Program((FIST,), 1, 7, date(2026, 12, 14)), zone_name="America/New_York")
    save_program(db, pid, Program((FIST,), 1, 7, date(2026, 12, 21)), zone_name="Asia/Tokyo")
    assert patient_timezone(db, pid) == "America/New_York"  # the calendar stays the patient's
    with pytest.raises(ValueError, match="unknown time zone"):
        save_program(db, db.add_patient("Cy"), Program((FIST,), 1, 7, date(2026, 12, 14)), zone_name="Nowhere/X")
    assert patient_timezone(db, db.patient_id("Cy")) is None  # nothing half-stored


def test_stored_weeks_grow_while_running_and_keep_their_trace_once_over(db):
    pid = db.add_patient("Ann")
    a = Program((FIST,), sessions_per_day=2, days_per_week=5, start=date(2026, 12, 14),
                created_utc="2026-12-13T09:00:00+00:00")
    save_program(db, pid, a, zone_name="Europe/Berlin")
    store_session(db, pid, "fist_clench", "2026-12-14T08:00:00+00:00", moved=20)  # done
    store_session(db, pid, "fist_clench", "2026-12-14T18:00:00+00:00", moved=20, still=3)  # done
    store_session(db, pid, "fist_clench", "2026-12-14T20:00:00+00:00", moved=20)  # a third: extra
    store_session(db, pid, "fist_clench", "2026-12-15T08:00:00+00:00", moved=18, still=2)  # 18 of 20: partial
    store_session(db, pid, "fist_clench", "2026-12-16T08:00:00+00:00", moved=20, status="incomplete")  # partial
    store_session(db, pid, "fist_clench", "2026-12-16T22:30:00+00:00", moved=20)  # 23:30 Berlin: Wednesday
    store_session(db, pid, "fist_clench", "2026-12-17T08:00:00+00:00", moved=20, hand_role="unaffected")

    wed = utc("2026-12-16T23:00:00")  # midnight in Berlin: Thursday the 17th
    weeks = refresh_adherence(db, pid, wed)
    assert [(w.week_start, w.sessions_done, w.sessions_prescribed, w.sessions_partial, w.final) for w in weeks] == \
        [(date(2026, 12, 14), 3, 10, 2, False)]
    assert weeks[0].days["2026-12-14"]["exercises"]["fist_clench"] == {"done": 3, "counted": 2, "partial": 0}
    store_session(db, pid, "fist_clench", "2026-12-18T08:00:00+00:00", moved=20)
    weeks = refresh_adherence(db, pid, utc("2026-12-18T12:00:00"))
    assert (weeks[0].sessions_done, weeks[0].revised) == (4, False)  # a running week is updated in place
    assert stored_weeks(db, pid, superseded=True) == []

    after = utc("2026-12-22T12:00:00")
    weeks = refresh_adherence(db, pid, after)
    assert [(w.week_start, w.sessions_done, w.sessions_prescribed, w.final) for w in weeks] == \
        [(date(2026, 12, 14), 4, 10, True), (date(2026, 12, 21), 0, 10, False)]
    assert all(len(w.uuid) == 36 for w in weeks) and len({w.uuid for w in weeks}) == 2
    before = db.conn.execute("SELECT count(*) FROM adherence_weeks").fetchone()[0]
    assert refresh_adherence(db, pid, after) == weeks  # nothing changed: nothing written
    assert db.conn.execute("SELECT count(*) FROM adherence_weeks").fetchone()[0] == before

    # The clinic back-dates a program of 1 session a day over the whole past week: the stored figure of that
    # week (4 of 10) is kept, superseded, beside the new one: one session counts on each of Monday, Wednesday
    # (its 23:30) and Friday, Tuesday held only a partial one and Thursday the unaffected hand: 3 of 5.
    b = Program((FIST,), sessions_per_day=1, days_per_week=5, start=date(2026, 12, 14), origin="clinic",
                created_utc="2026-12-21T09:00:00+00:00")
    save_program(db, pid, b)
    weeks = refresh_adherence(db, pid, after)
    assert [(w.sessions_done, w.sessions_prescribed, w.revised) for w in weeks][0] == (3, 5, True)
    old = stored_weeks(db, pid, superseded=True)
    assert [(w.week_start, w.sessions_done, w.sessions_prescribed) for w in old] == [(date(2026, 12, 14), 4, 10)]
    assert weeks[0].programs == (b.uuid,) and old[0].programs == (a.uuid,)

    assert withdraw_program(db, b.uuid) and not withdraw_program(db, b.uuid)
    weeks = refresh_adherence(db, pid, after)  # a back to its week, and that change is traced too
    assert (weeks[0].sessions_done, weeks[0].sessions_prescribed) == (4, 10)
    assert len(stored_weeks(db, pid, superseded=True)) == 2
    assert [p.withdrawn_utc is not None for p in programs(db, pid)] == [False, True]  # history kept

    plan = plan_for_today(db, pid, utc("2026-12-14T21:00:00"))
    assert [i.text() for i in plan.items] == ["Fist clench 2 x 10: 2 of 2 done (1 more than asked)"]
    with pytest.raises(ValueError, match="no patient named"):
        patient_adherence(db, "Nobody")


def test_a_read_only_database_gives_the_figures_without_storing_them(tmp_path):
    path = tmp_path / "db.sqlite3"
    with Database.open(path) as db:
        pid = db.add_patient("Ann")
        save_program(db, pid, Program((FIST,), 1, 7, date(2026, 12, 14)), zone_name="UTC")
        store_session(db, pid, "fist_clench", "2026-12-14T08:00:00+00:00", moved=20)
    os.chmod(path, 0o444)
    try:
        with Database.open(path, create=False) as db:
            assert db.read_only
            weeks, program = patient_adherence(db, "Ann", utc("2026-12-15T08:00:00"))
            assert [(w.sessions_done, w.sessions_prescribed, w.stored) for w in weeks] == [(1, 7, False)]
            assert program is not None and program.exercises == (FIST,)
            assert db.conn.execute("SELECT count(*) FROM adherence_weeks").fetchone()[0] == 0
    finally:
        os.chmod(path, 0o600)


def test_the_adherence_benchmark_counts_two_weeks_as_the_rules_say():
    from assessment.benchmarks.adherence import measure

    r = measure(14)
    # Sessions k = 0-3 a day (fist 8:00, 17:00, index 8:00, 17:00); (4 * day + k) % 10 == 9 stops early. Week 2
    # (days 7-13, 28 sessions) stops early at 29 (day 7, fist), 39 (day 9, index) and 49 (day 12, fist): fist 12
    # done, index 13, each capped at 5 days x 2 = 10. The third week is today's, with nothing done yet.
    assert (r["sessions"], r["weeks"]) == (56, 3)
    assert r["last_full_week"] == {"week_start": "2026-01-12", "done": 20, "prescribed": 20, "partial": 3}


def test_a_full_database_still_shows_the_figures_and_refuses_to_store_them_plainly(db):
    """SQLITE_FULL forced with PRAGMA max_page_count: history, the report and the window still read the
    weeks (computed, not stored); storing says so in a plain StorageError."""
    from assessment.storage import StorageError

    pid = db.add_patient("Ann")
    save_program(db, pid, Program((FIST,), 1, 7, date(2026, 1, 5)), zone_name="UTC")  # 51 weeks to store
    for day in range(14, 21):
        store_session(db, pid, "fist_clench", f"2026-12-{day}T08:00:00+00:00", moved=20)
    pages = db.conn.execute("PRAGMA page_count").fetchone()[0]
    db.conn.execute(f"PRAGMA max_page_count = {pages}")
    now = utc("2026-12-22T08:00:00")
    with pytest.raises(StorageError, match="full"):
        refresh_adherence(db, pid, now)
    weeks, program = patient_adherence(db, "Ann", now)
    assert len(weeks) == 51 and not any(w.stored for w in weeks)
    assert [(w.week_start, w.sessions_done, w.sessions_prescribed) for w in weeks[-2:]] == \
        [(date(2026, 12, 14), 7, 7), (date(2026, 12, 21), 0, 7)]
    assert program is not None and stored_weeks(db, pid) == []
