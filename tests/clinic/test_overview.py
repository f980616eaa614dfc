"""The overview from the server's daily aggregates (``clinic.session_days``): the same rows and figures as the
reference query over every session, the aggregates kept right by the server's triggers whoever writes the
sessions, row-level security on them, and the upgrade of a clinic database made before they existed."""

from __future__ import annotations

import math
import uuid
from datetime import datetime, timedelta

import numpy as np
import psycopg
import pytest

from assessment.clinic import admin, session_days
from assessment.clinic.overview import SESSIONS_OVERVIEW_SQL, overview

INSERT = (
    "INSERT INTO clinic.sessions (uuid, patient_id, protocol, layout, rate_hz, glove_json, joint_names, "
    "started_utc, status, summary, mean_tam_percent, mean_arom_rad, quality_warnings, n_repetitions, n_metrics, "
    "n_events, n_angle_samples) VALUES (%s, %s, 'fist_clench', 'full', 100, '{}', '{}', %s, 'complete', '{}', "
    "%s, %s, %s, 0, 0, 0, 0)")


def _seed(conn, rng, pid: str, now: datetime, *, days: float, per_day: float, slope_per_day: float = 0.0,
          missing: float = 0.1) -> int:
    """Sessions at random times over the last ``days`` days (a few just past the 28-, 14- and 7-day and the
    week's edges), figures with a trend, some without TAM or AROM, some with quality warnings."""
    n = int(days * per_day)
    ages = list(rng.uniform(0, days, n))
    week_start = (now - timedelta(days=now.weekday())).replace(hour=0, minute=0, second=0, microsecond=0)
    for edge in (28, 14, 7, (now - week_start).total_seconds() / 86400):  # 10 min either side of each edge
        ages += [edge - 1 / 144, edge + 1 / 144]
    rows = []
    for age in ages:
        t = now - timedelta(days=float(age))
        tam = 60 - slope_per_day * age + rng.normal(0, 3)
        rows.append((str(uuid.uuid4()), pid, t, None if rng.random() < missing else float(tam),
                     None if rng.random() < missing else float(0.8 + 0.01 * rng.normal()),
                     int(rng.random() < 0.3)))
    with conn.cursor() as cur:
        cur.executemany(INSERT, rows)
    return len(rows)


def _same(a: list[dict], b: list[dict]) -> None:
    assert [r["code"] for r in a] == [r["code"] for r in b]
    for ra, rb in zip(a, b):
        assert ra.keys() == rb.keys()
        for k in ra:
            if isinstance(ra[k], float) and rb[k] is not None:
                assert ra[k] == pytest.approx(rb[k], rel=1e-9, abs=1e-9), (ra["code"], k)
            else:
                assert ra[k] == rb[k], (ra["code"], k)


@pytest.fixture
def seeded(clinic):
    """Eight patients of one therapist with every case the overview meets; returns (therapist's connection, ids)."""
    rng = np.random.default_rng(15)
    now = clinic.admin.execute("SELECT now()").fetchone()[0]
    pids = {code: admin.add_patient(clinic.admin, code, f"Patient {code}") for code in
            ("P-1", "P-2", "P-3", "P-4", "P-5", "P-6", "P-7", "P-8")}
    _seed(clinic.admin, rng, pids["P-1"], now, days=40, per_day=2, slope_per_day=-0.5)      # declining
    _seed(clinic.admin, rng, pids["P-2"], now, days=90, per_day=2, slope_per_day=0.3)       # improving
    _seed(clinic.admin, rng, pids["P-3"], now, days=30, per_day=3, missing=0.6)             # figures missing
    _seed(clinic.admin, rng, pids["P-4"], now - timedelta(days=40), days=20, per_day=1)     # none in 4 weeks
    clinic.admin.execute(INSERT, (str(uuid.uuid4()), pids["P-5"], now - timedelta(days=2), 55.0, 0.7, 0))  # one
    same = now - timedelta(days=3)  # two sessions at one instant: no slope (regr_slope is NULL)
    for _ in range(2):
        clinic.admin.execute(INSERT, (str(uuid.uuid4()), pids["P-6"], same, 50.0, 0.6, 1))
    _seed(clinic.admin, rng, pids["P-7"], now, days=10, per_day=4, missing=1.0)             # no figures at all
    # P-8: no session ever.
    pw = admin.add_therapist(clinic.admin, "t_all", "Dr All")
    for code in pids:
        admin.assign(clinic.admin, "t_all", code)
    return clinic.connect("t_all", pw), pids


def test_the_overview_from_daily_aggregates_has_the_rows_and_figures_of_the_sessions_query(clinic, seeded):
    therapist, pids = seeded
    for conn in (therapist, clinic.admin):
        with conn.transaction():  # one now() for both
            fast, reference = overview(conn), overview(conn, SESSIONS_OVERVIEW_SQL)
        _same(fast, reference)
    rows = {r["code"]: r for r in fast}
    assert len(rows) == 8
    # The cases are there (the comparison is not of empty figures).
    assert "declining" in rows["P-1"]["flags"] and rows["P-2"]["tam_trend_percent_per_week"] > 0
    assert rows["P-1"]["trend_sessions"] > 40 and rows["P-1"]["sessions_this_week"] > 0
    assert rows["P-1"]["poor_quality_sessions"] > 0 and rows["P-1"]["tam_recent_percent"] is not None
    assert rows["P-4"]["trend_sessions"] == 0 and rows["P-4"]["last_session_utc"] is not None
    assert "missed sessions" in rows["P-4"]["flags"]
    assert rows["P-5"]["trend_sessions"] == 1 and rows["P-5"]["tam_trend_percent_per_week"] is None
    assert rows["P-6"]["trend_sessions"] == 2 and rows["P-6"]["tam_trend_percent_per_week"] is None
    assert rows["P-7"]["tam_recent_percent"] is None and rows["P-7"]["trend_sessions"] == 0
    assert rows["P-8"]["last_session_utc"] is None and "missed sessions" in rows["P-8"]["flags"]


def _table(conn) -> list[tuple]:
    cols = ", ".join(session_days.COLUMNS)
    return [tuple(round(v, 9) if isinstance(v, float) else v for v in row)
            for row in conn.execute(f"SELECT {cols} FROM clinic.session_days ORDER BY patient_id, day")]


def _recomputed(conn) -> list[tuple]:
    sel = session_days.aggregate_select("clinic.sessions s")
    return [tuple(round(v, 9) if isinstance(v, float) else v for v in row)
            for row in conn.execute(f"SELECT * FROM ({sel}) a ORDER BY 1, 2")]


def test_the_server_keeps_the_aggregates_whoever_writes_the_sessions(clinic, seeded):
    therapist, pids = seeded
    a = clinic.admin
    assert _table(a) == _recomputed(a) and len(_table(a)) > 100
    # A home's upload (INSERT as the home's login, which may not write the aggregates itself).
    cred = admin.enrol_home(a, "P-8", clinic.address)
    home = clinic.connect(cred.user, cred.password)
    t = a.execute("SELECT now()").fetchone()[0]
    for k in range(3):
        home.execute(INSERT, (str(uuid.uuid4()), pids["P-8"], t - timedelta(hours=k), 40.0 + k, 0.5, k % 2))
    home.execute(INSERT, (str(uuid.uuid4()), pids["P-8"], t - timedelta(days=1), None, None, 0))
    assert _table(a) == _recomputed(a)
    assert a.execute("SELECT sum(n) FROM clinic.session_days WHERE patient_id = %s", (pids["P-8"],)).fetchone() == (4,)
    # The administrator's deletes and updates are recounted; a truncate empties them.
    a.execute("DELETE FROM clinic.sessions WHERE patient_id = %s AND started_utc > now() - interval '20 days'",
              (pids["P-1"],))
    a.execute("UPDATE clinic.sessions SET started_utc = started_utc - interval '1 day', mean_tam_percent = 1 "
              "WHERE patient_id = %s", (pids["P-2"],))
    assert _table(a) == _recomputed(a)
    with therapist.transaction():
        _same(overview(therapist), overview(therapist, SESSIONS_OVERVIEW_SQL))
    a.execute("DELETE FROM clinic.patients WHERE code = 'P-3'")
    assert _table(a) == _recomputed(a)
    a.execute("TRUNCATE clinic.sessions CASCADE")
    assert _table(a) == [] == _recomputed(a)


def test_only_the_assigned_therapist_and_the_own_home_read_the_aggregates_and_nobody_writes_them(clinic, seeded):
    therapist, pids = seeded
    a = clinic.admin
    other_pw = admin.add_therapist(a, "t_one", "Dr One")
    admin.assign(a, "t_one", "P-2")
    other = clinic.connect("t_one", other_pw)
    seen = {str(p) for (p,) in other.execute("SELECT DISTINCT patient_id FROM clinic.session_days")}
    assert seen == {pids["P-2"]}
    assert [r["code"] for r in overview(other)] == ["P-2"]
    cred = admin.enrol_home(a, "P-1", clinic.address)
    home = clinic.connect(cred.user, cred.password)
    seen = {str(p) for (p,) in home.execute("SELECT DISTINCT patient_id FROM clinic.session_days")}
    assert seen == {pids["P-1"]}

    for conn in (home, therapist):
        for statement in ("DELETE FROM clinic.session_days", "UPDATE clinic.session_days SET n = 0",
                          "INSERT INTO clinic.session_days SELECT * FROM clinic.session_days LIMIT 1",
                          "TRUNCATE clinic.session_days", "SELECT clinic.session_days_truncate()"):
            with pytest.raises((psycopg.errors.InsufficientPrivilege, psycopg.errors.FeatureNotSupported)):
                conn.execute(statement)
    # A home inserting another patient's session is still refused, and nothing reached the aggregates.
    before = _table(a)
    with pytest.raises(psycopg.errors.InsufficientPrivilege, match="row-level security"):
        home.execute(INSERT, (str(uuid.uuid4()), pids["P-2"], datetime.now().astimezone(), 1.0, 1.0, 0))
    assert _table(a) == before
    # A therapist unassigned reads no more of them.
    admin.unassign(a, "t_one", "P-2")
    assert other.execute("SELECT count(*) FROM clinic.session_days").fetchone() == (0,)


def test_clinic_init_upgrades_a_version_1_database_and_fills_the_aggregates(clinic, seeded, capsys):
    therapist, pids = seeded
    a = clinic.admin
    # A clinic database of schema version 1: as made before clinic.session_days existed.
    a.execute("DROP TABLE clinic.session_days")
    for trigger in ("insert", "delete", "update", "truncate"):
        a.execute(f"DROP TRIGGER session_days_{trigger} ON clinic.sessions")
    for fn in ("add", "recompute", "truncate"):
        a.execute(f"DROP FUNCTION clinic.session_days_{fn}()")
    a.execute("UPDATE clinic.meta SET value = '1' WHERE key = 'schema_version'")
    n_sessions = a.execute("SELECT count(*) FROM clinic.sessions").fetchone()[0]
    with therapist.transaction():
        reference = overview(therapist, SESSIONS_OVERVIEW_SQL)

    from app.cli import main

    assert main(["clinic", "init", "--dsn", clinic.dsn()]) == 0  # what a clinic runs after the upgrade
    assert "ready in database" in (out := capsys.readouterr().out) and "(upgraded from version 1)" in out
    assert admin.schema_version(a) == admin.SCHEMA_VERSION == 2
    assert a.execute("SELECT sum(n) FROM clinic.session_days").fetchone()[0] == n_sessions
    assert _table(a) == _recomputed(a)
    with therapist.transaction():
        _same(overview(therapist), overview(therapist, SESSIONS_OVERVIEW_SQL))
    _same([{k: v for k, v in r.items() if k != "as_of_utc"} for r in overview(therapist)],
          [{k: v for k, v in r.items() if k != "as_of_utc"} for r in reference])
    # Run again: nothing changes; and the triggers count what comes after the upgrade.
    assert admin.init_clinic(a) == 2
    a.execute(INSERT, (str(uuid.uuid4()), pids["P-8"], datetime.now().astimezone(), 33.0, 0.4, 0))
    assert _table(a) == _recomputed(a)
    assert math.isclose(a.execute("SELECT tam_sy FROM clinic.session_days WHERE patient_id = %s",
                                  (pids["P-8"],)).fetchone()[0], 33.0)


def test_two_computers_of_one_patient_uploading_at_once_both_count(clinic):
    """Two homes of one patient insert sessions of the same day in overlapping transactions: the second
    waits on the day's aggregate row and adds to it, so neither upload is lost from the overview."""
    import threading

    pid = admin.add_patient(clinic.admin, "P-A", "Ann Example")
    creds = [admin.enrol_home(clinic.admin, "P-A", clinic.address) for _ in range(2)]
    first, second = (psycopg.connect(clinic.dsn(c.user, c.password)) for c in creds)  # not autocommit
    # Two starts on one UTC day: its first hours (one aggregate row).
    t = clinic.admin.execute("SELECT date_trunc('day', now() AT TIME ZONE 'UTC') AT TIME ZONE 'UTC'").fetchone()[0]
    try:
        first.execute(INSERT, (str(uuid.uuid4()), pid, t + timedelta(minutes=30), 50.0, 0.5, 0))
        done = threading.Event()

        def upload():
            second.execute(INSERT, (str(uuid.uuid4()), pid, t + timedelta(minutes=90), 60.0, 0.6, 1))
            second.commit()
            done.set()

        worker = threading.Thread(target=upload)
        worker.start()
        assert not done.wait(0.5)  # held by the first upload's row lock on the day's aggregates
        first.commit()
        worker.join(10)
        assert done.is_set()
    finally:
        first.close()
        second.close()
    assert _table(clinic.admin) == _recomputed(clinic.admin)
    row = clinic.admin.execute("SELECT n, n_poor, tam_sy FROM clinic.session_days").fetchall()
    assert row == [(2, 1, 110.0)]


def test_a_homes_sync_keeps_its_patients_aggregates_and_the_overview(clinic, make_enrolled_home):
    """The real upload path (``sync``), as the home's login: the aggregates follow, the therapist's overview
    from them equals the reference query's."""
    from assessment.clinic.sync import sync
    from assessment.storage import Database

    home = make_enrolled_home(3)
    with Database.open(home.db_path) as db:
        assert len(sync(db, home.credential, home.credential_file).uploaded) == 3
    assert _table(clinic.admin) == _recomputed(clinic.admin)
    assert clinic.admin.execute("SELECT sum(n) FROM clinic.session_days").fetchone() == (3,)
    pw = admin.add_therapist(clinic.admin, "t_sync", "Dr Sync")
    admin.assign(clinic.admin, "t_sync", "P-A")
    t = clinic.connect("t_sync", pw)
    with t.transaction():
        fast, reference = overview(t), overview(t, SESSIONS_OVERVIEW_SQL)
    # The one known difference: the seeded sessions were recorded milliseconds apart, where the reference's
    # regr_slope is an arbitrary figure (millions of % a week) and the overview says no slope (start times
    # with an SD under a minute, overview.py). Every other figure is the same.
    for key in ("tam_trend_percent_per_week", "arom_trend_rad_per_week"):
        assert fast[0][key] is None and reference[0][key] is not None and abs(reference[0][key]) > 1e3
        reference[0][key] = None
    _same(fast, reference)


def test_clinic_init_refuses_a_newer_schema_and_leaves_it_as_it_is(clinic, capsys):
    from app.cli import main

    a = clinic.admin
    newer = admin.SCHEMA_VERSION + 1
    a.execute("UPDATE clinic.meta SET value = %s WHERE key = 'schema_version'", (str(newer),))
    policies = a.execute("SELECT count(*) FROM pg_policies WHERE schemaname = 'clinic'").fetchone()
    assert main(["clinic", "init", "--dsn", clinic.dsn()]) != 0
    err = capsys.readouterr().err
    assert f"schema version {newer}, newer than this program's {admin.SCHEMA_VERSION}" in err
    assert "Traceback" not in err
    assert admin.schema_version(a) == newer
    assert a.execute("SELECT count(*) FROM pg_policies WHERE schemaname = 'clinic'").fetchone() == policies
