"""The weekly goal and streak (assessment/programs/goal.py) on hand-made sessions: the default goal and the
home program's, weeks in the patient's own calendar (a late-evening session, Monday in Berlin while still
Sunday in UTC, a daylight-saving change), streaks that a week not over yet does not break."""

from __future__ import annotations

from datetime import date, datetime, timezone

from assessment.programs import Exercise, Program, SessionRecord
from assessment.programs.goal import DEFAULT_DAYS_PER_WEEK, goal_status, patient_goal

BERLIN = "Europe/Berlin"  # UTC+1 in winter, UTC+2 in summer
MON = date(2026, 12, 14)


def s(sid, utc, protocol="fist_clench", status="complete", role="affected", reps=5):
    return SessionRecord(sid, protocol, utc, status, role, reps)


def days_of(first: date, n: int, hour_utc: int = 9, protocol="fist_clench"):
    return [s(100 + i, f"{date.fromordinal(first.toordinal() + i).isoformat()}T{hour_utc:02d}:00:00+00:00",
              protocol) for i in range(n)]


def test_the_default_goal_counts_any_exercise_or_game_done_per_day():
    sessions = [s(1, "2026-12-14T09:00:00+00:00"), s(2, "2026-12-15T09:00:00+00:00", protocol="game_notes"),
                s(3, "2026-12-16T09:00:00+00:00", status="incomplete"),  # stopped early: not done
                s(4, "2026-12-17T09:00:00+00:00", role="unaffected"),  # the norm's session: not exercise
                s(5, "2026-12-18T09:00:00+00:00", reps=0)]  # no movement at all
    g = goal_status([], sessions, BERLIN, date(2026, 12, 18))
    assert g.week.goal == DEFAULT_DAYS_PER_WEEK and not g.week.from_program
    assert g.week.met_days == (True, True, False, False, False, False, False) and g.week.met == 2
    assert g.day_streak == 0 and not g.today_met  # Wednesday and Thursday broke it
    lines = g.lines()
    assert lines[0] == "Goal: 5 days a week (a default goal)"
    assert lines[1].startswith("This week: 2 of 5 days done") and "✔Mo ✔Tu ○We" in lines[1]
    assert "0 weeks in a row" in lines[2] and "0 days in a row" in lines[2]
    assert g.short_line() == "This week 2 of 5 days (✔Mo ✔Tu) · streak 0 days, 0 weeks"


def test_a_late_evening_session_counts_on_its_local_day_and_a_utc_sunday_can_be_a_local_monday():
    # 23:30 in Berlin on Monday is 22:30 UTC Monday; 00:30 Berlin Monday is 23:30 UTC Sunday.
    sessions = [s(1, "2026-12-13T23:30:00+00:00"), s(2, "2026-12-14T22:30:00+00:00")]
    g = goal_status([], sessions, BERLIN, MON)
    assert g.week.monday == MON and g.week.met_days[0] and g.week.met == 1  # both on Monday, one day
    utc = goal_status([], sessions, "UTC", MON)
    assert utc.week.met == 1 and utc.day_streak == 2  # in UTC: Sunday of last week, then Monday


def test_week_streak_counts_weeks_met_and_this_week_does_not_break_it_before_it_is_over():
    # Three whole weeks of five days (Mon-Fri) before this one, and this week Monday and Tuesday so far.
    sessions = []
    for w in range(3, 0, -1):
        sessions += days_of(date.fromordinal(MON.toordinal() - 7 * w), 5)
    sessions += days_of(MON, 2)
    g = goal_status([], sessions, BERLIN, date(2026, 12, 16))  # Wednesday, nothing yet today
    assert g.week_streak == 3 and g.week.met == 2 and not g.week.reached
    assert g.day_streak == 2 and not g.today_met  # Mon and Tue: alive, not yet extended today
    assert g.lines()[2].endswith("exercise today to keep it going")
    # The week reached: it counts at once.
    g = goal_status([], sessions + days_of(date(2026, 12, 16), 3), BERLIN, date(2026, 12, 18))
    assert g.week.reached and g.week_streak == 4 and g.day_streak == 5 and g.today_met
    assert "goal reached!" in g.lines()[1]
    # A week missed in between breaks the streak.
    broken = [x for x in sessions if not "2026-11-30" <= x.started_utc[:10] <= "2026-12-04"]
    assert goal_status([], broken, BERLIN, date(2026, 12, 16)).week_streak == 1


def test_a_home_program_sets_the_goal_and_what_a_day_needs():
    fist = Exercise("fist_clench", repetitions=5)
    program = Program(exercises=(fist,), sessions_per_day=2, days_per_week=3, start=date(2026, 12, 7),
                      created_utc="2026-12-01T00:00:00+00:00", updated_utc="2026-12-01T00:00:00+00:00")
    sessions = [
        # Last week (the program's first): Monday, Wednesday, Friday twice each: met 3 of 3.
        *[s(i, f"2026-12-{d:02d}T{h:02d}:00:00+00:00") for i, (d, h) in
          enumerate([(7, 8), (7, 15), (9, 8), (9, 15), (11, 8), (11, 15)])],
        # This week: Monday twice (met), Tuesday once (not: two a day), Wednesday a game only (not the program's).
        s(20, "2026-12-14T08:00:00+00:00"), s(21, "2026-12-14T15:00:00+00:00"), s(22, "2026-12-15T08:00:00+00:00"),
        s(23, "2026-12-16T08:00:00+00:00", protocol="game_notes"),
    ]
    g = goal_status([program], sessions, BERLIN, date(2026, 12, 16))
    assert g.week.from_program and g.week.goal == 3 and g.sessions_per_day == 2
    assert g.week.met_days[:3] == (True, False, False) and g.week_streak == 1
    assert g.lines()[0] == "Goal: 3 days a week, 2 sessions each day (from your home program)"
    # A program starting on Thursday of a week prescribes its share: round(3 * 4 / 7) = 2 days.
    late = Program(exercises=(fist,), sessions_per_day=1, days_per_week=3, start=date(2026, 12, 17),
                   created_utc="2026-12-01T00:00:00+00:00", updated_utc="2026-12-01T00:00:00+00:00")
    g = goal_status([late], [s(1, "2026-12-14T08:00:00+00:00")], BERLIN, date(2026, 12, 17))
    assert g.week.goal == 2 and g.week.met == 0  # Monday's session was before the program: not its days


def test_the_streak_crosses_a_daylight_saving_change():
    # Berlin leaves summer time on Sunday 25 October 2026; a session every day at 23:15 local time.
    utc = ["2026-10-23T21:15:00+00:00", "2026-10-24T21:15:00+00:00",  # UTC+2
           "2026-10-25T22:15:00+00:00", "2026-10-26T22:15:00+00:00"]  # UTC+1
    g = goal_status([], [s(i, u) for i, u in enumerate(utc)], BERLIN, date(2026, 10, 26))
    assert g.day_streak == 4 and g.today_met


def test_patient_goal_reads_the_stored_sessions(tmp_path):
    from assessment.storage import Database
    from tests.assessment.program_helpers import store_session

    with Database.open(tmp_path / "db.sqlite3") as db:
        pid = db.add_patient("P")
        store_session(db, pid, "game_notes", "2026-12-14T09:00:00+00:00", moved=3)
        store_session(db, pid, "fist_clench", "2026-12-15T09:00:00+00:00", moved=3)
        g = patient_goal(db, pid, now_utc=datetime(2026, 12, 15, 12, tzinfo=timezone.utc))
        assert g.week.met == 2 and g.day_streak == 2 and g.today_met
