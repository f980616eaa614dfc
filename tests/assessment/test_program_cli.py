"""``glove-rehab program set/show/withdraw`` and the adherence in ``history``: through the real parser, on a
real database, with sessions stored through the storage API; bad input refused in one plain line."""

from __future__ import annotations

import json
from datetime import datetime, timedelta, timezone

import pytest

from app.cli import main
from assessment.programs.calendar import today
from assessment.storage import Database
from tests.assessment.program_helpers import store_session

ZONE = "Pacific/Kiritimati"  # UTC+14: the patient's "today" is not the UTC date for most of the day
SET = ["program", "set", "--patient", "Ann", "--exercise", "fist_clench", "--reps", "10", "--sets", "2",
       "--per-day", "2", "--days-per-week", "5"]


def run_cli(capsys, *argv) -> tuple[int, str, str]:
    try:
        code = main(list(argv))
    except SystemExit as exc:  # argparse refuses an option before the command runs
        code = exc.code
    out = capsys.readouterr()
    return code, out.out, out.err


@pytest.fixture
def db_path(tmp_path):
    path = tmp_path / "db.sqlite3"
    with Database.open(path) as db:
        db.add_patient("Ann")
    return str(path)


def test_a_program_is_set_shown_and_counted_in_the_patients_calendar(db_path, capsys):
    code, out, err = run_cli(capsys, *SET, "--notes", "Slowly, and breathe.", "--timezone", ZONE,
                             "--target-tam-deg", "200", "--target-success-percent", "80", "--db", db_path, "--json")
    assert code == 0, err
    got = json.loads(out)
    day = today(ZONE)
    assert got["timezone"] == ZONE and got["program"]["start"] == day.isoformat()
    ex = got["program"]["exercises"][0]
    assert (ex["protocol"], ex["repetitions"], ex["sets"], ex["target_success_rate"]) == ("fist_clench", 10, 2, 0.8)
    assert ex["target_tam_rad"] == pytest.approx(3.4907, abs=1e-4)  # 200 deg, stored in rad

    now = datetime.now(timezone.utc)
    with Database.open(db_path) as db:
        pid = db.patient_id("Ann")
        store_session(db, pid, "fist_clench", now.isoformat(), moved=20)  # done
        store_session(db, pid, "fist_clench", now.isoformat(), moved=7, status="incomplete")  # stopped early
        store_session(db, pid, "fist_clench", (now - timedelta(days=3)).isoformat(), moved=20)  # before the start
    code, out, _ = run_cli(capsys, "program", "show", "--patient", "Ann", "--db", db_path)
    assert code == 0
    assert "  Fist clench 2 x 10: 1 of 2 done, 1 stopped early\n" in out
    assert "  Note from your therapist: Slowly, and breathe.\n" in out
    assert "target TAM 200 deg, target success 80 %" in out
    assert f"week of {day - timedelta(days=day.weekday())}:   1 / " in out and "this week, so far" in out
    # Targets against what was measured since the program began (the session of 3 days ago is not): 10 + 4
    # successful of 27 repetitions with a movement (the helper's sessions succeed every other repetition).
    assert f"  Fist clench, {day} to {day} (2 session(s)): success 14 of 27 repetitions with a movement (52 %), " \
        "target 80 %; mean TAM not measured, target 200 deg\n" in out

    code, out, _ = run_cli(capsys, "program", "show", "--patient", "Ann", "--db", db_path, "--json")
    shown = json.loads(out)
    assert shown["plan"][0]["done"] == 1 and shown["plan"][0]["partial"] == 1
    assert shown["adherence"][0]["sessions_done"] == 1 and shown["adherence"][0]["sessions_partial"] == 1
    assert [(t["successes"], t["attempts"], t["tam_rad"]) for t in shown["targets"]] == [(14, 27, None)]

    code, out, _ = run_cli(capsys, "history", "--patient", "Ann", "--db", db_path, "--json")
    hist = json.loads(out)
    assert hist["adherence"] == shown["adherence"] and hist["program"]["uuid"] == got["program"]["uuid"]
    code, out, _ = run_cli(capsys, "history", "--patient", "Ann", "--db", db_path)
    assert "adherence per week" in out and "1 stopped early, not counted" in out

    # A new program from tomorrow replaces it then; both stay in the history. Withdrawing the new one
    # leaves the first in force.
    tomorrow = (day + timedelta(days=1)).isoformat()
    code, out, err = run_cli(capsys, "program", "set", "--patient", "Ann", "--exercise", "index_point",
                             "--exercise", "range_of_motion", "--reps", "5", "--reps", "3", "--per-day", "1",
                             "--days-per-week", "7", "--start", tomorrow, "--db", db_path, "--json")
    assert code == 0, err
    second = json.loads(out)["program"]
    assert [(e["protocol"], e["repetitions"], e["sets"]) for e in second["exercises"]] == \
        [("index_point", 5, 1), ("range_of_motion", 3, 1)]
    code, out, _ = run_cli(capsys, "program", "show", "--patient", "Ann", "--all", "--db", db_path)
    assert out.count(" from ") >= 2 and second["uuid"] in out and got["program"]["uuid"] in out
    assert f"; replaced from {tomorrow}: Fist clench 2 x 10" in out
    code, out, _ = run_cli(capsys, "program", "withdraw", "--patient", "Ann", "--uuid", second["uuid"],
                           "--db", db_path)
    assert code == 0 and "withdrawn" in out
    code, out, _ = run_cli(capsys, "program", "show", "--patient", "Ann", "--all", "--json", "--db", db_path)
    shown = json.loads(out)
    assert [p["withdrawn_utc"] is not None for p in shown["programs"]] == [False, True]
    assert shown["program"]["uuid"] == got["program"]["uuid"]


@pytest.mark.parametrize("extra, code, message", [
    (["--per-day", "9"], 2, "argument --per-day: must be a whole number from 1 to 6, got 9"),
    (["--days-per-week", "0"], 2, "argument --days-per-week: must be a whole number from 1 to 7, got 0"),
    (["--reps", "1e3"], 2, "argument --reps: not a whole number"),
    (["--start", "2026-02-30"], 2, "argument --start: not a date: '2026-02-30'"),
    (["--start", "1999-12-31"], 2, "must be a date from 2000-01-01 to 2100-12-31"),
    (["--start", "2001-01-01"], 2, "before today"),
    (["--end", "2001-01-01"], 2, "ends (2001-01-01) before it starts"),
    (["--exercise", "juggling"], 2, "unknown exercise 'juggling'"),
    (["--reps", "3", "--reps", "4"], 2, "give --reps once for all exercises or once for each"),
    (["--timezone", "Mars/Olympus"], 2, "unknown time zone 'Mars/Olympus'"),
    (["--target-success-percent", "120"], 2, "argument --target-success-percent: must be from 0 to 100"),
])
def test_bad_input_is_refused_in_one_plain_line_and_nothing_is_stored(db_path, capsys, extra, code, message):
    got, _, err = run_cli(capsys, *SET, *extra, "--db", db_path)
    assert got == code and message in err and err.count("\n") == 1 and "Traceback" not in err, err
    with Database.open(db_path) as db:
        assert db.conn.execute("SELECT count(*) FROM programs").fetchone()[0] == 0


def test_an_unknown_patient_is_refused_unless_added_on_purpose(db_path, capsys):
    code, _, err = run_cli(capsys, *[a if a != "Ann" else "Anne" for a in SET], "--db", db_path)
    assert code == 1 and "no patient named 'Anne'" in err and "--new-patient" in err
    code, out, _ = run_cli(capsys, *[a if a != "Ann" else "Anne" for a in SET], "--new-patient", "--db", db_path)
    assert code == 0 and out.startswith("program set for Anne from ")
    code, out, _ = run_cli(capsys, "program", "show", "--patient", "Nobody", "--db", db_path)
    assert code == 1
    code, out, _ = run_cli(capsys, "program", "show", "--patient", "Ann", "--db", db_path)
    assert (code, out) == (0, "Ann: no program set\n")
    code, _, err = run_cli(capsys, "program", "withdraw", "--patient", "Ann", "--uuid", "nope", "--db", db_path)
    assert code == 1 and "has no program 'nope'" in err


@pytest.mark.slow
def test_real_guided_sessions_count_by_the_repetitions_the_glove_measured(db_path, capsys):
    """End to end: two guided sessions of a simulated patient (``session --headless``), stored and read back;
    the one with fewer repetitions than prescribed is partial, the other done."""
    code, _, err = run_cli(capsys, "program", "set", "--patient", "Ann", "--exercise", "fist_clench", "--reps", "3",
                           "--per-day", "2", "--days-per-week", "7", "--db", db_path)
    assert code == 0, err
    for reps in (2, 3):
        code, out, err = run_cli(capsys, "session", "--headless", "--patient", "Ann", "--protocol", "fist_clench",
                                 "--reps", str(reps), "--source", "sim://?speed=max&seed=3", "--db", db_path, "--json")
        assert code == 0, err
    with Database.open(db_path) as db:
        moved = [sum(r["outcome"] != "no_movement" for r in db.repetitions(s.id)) for s in db.sessions()]
    assert moved == [2, 3]  # what the glove measured (the simulated patient follows every cue)
    code, out, _ = run_cli(capsys, "program", "show", "--patient", "Ann", "--db", db_path, "--json")
    plan = json.loads(out)["plan"][0]
    assert (plan["done"], plan["partial"]) == (1, 1) and plan["text"] == "Fist clench 3: 1 of 2 done, 1 stopped early"
