"""Adherence on hand-made session sets: which sessions count, per day, per week, across programs and zones.

Every expected figure is worked out by hand in the comments from the rules of ``docs/programs.md``.
"""

from __future__ import annotations

from datetime import date

import pytest

from assessment.programs import Exercise, Program, SessionRecord, compute_week, program_on, todays_plan
from assessment.programs.adherence import prescribed_days, replaced_from, weeks_to_compute
from assessment.programs.calendar import local_date, local_zone_name, today, week_start
from assessment.programs.counting import DONE, NOT_COUNTED, PARTIAL, classify

BERLIN = "Europe/Berlin"  # UTC+1 in December
MON, SUN = date(2026, 12, 14), date(2026, 12, 20)
AFTER = date(2026, 12, 28)  # a day after the week: it is final


def session(sid, protocol, utc, status="complete", role="affected", reps=20):
    return SessionRecord(sid, protocol, utc, status, role, reps)


def prog(*exercises, per_day=2, days=5, start=date(2026, 12, 7), end=None, created="2026-12-01T00:00:00+00:00",
         **kw):
    return Program(exercises=exercises, sessions_per_day=per_day, days_per_week=days, start=start, end=end,
                   created_utc=created, updated_utc=created, **kw)


FIST = Exercise("fist_clench", repetitions=10, sets=2)  # a session must hold 20 repetitions with a movement
POINT = Exercise("index_point", repetitions=10)


def test_which_session_counts():
    assert classify(session(1, "fist_clench", "x"), 20) == DONE
    assert classify(session(1, "fist_clench", "x", reps=25), 20) == DONE
    assert classify(session(1, "fist_clench", "x", reps=19), 20) == PARTIAL  # complete, but fewer done
    assert classify(session(1, "fist_clench", "x", status="incomplete", reps=20), 20) == PARTIAL  # ended early
    assert classify(session(1, "fist_clench", "x", status="failed", reps=5), 20) == PARTIAL
    assert classify(session(1, "fist_clench", "x", status="incomplete", reps=0), 20) == NOT_COUNTED  # nothing done
    assert classify(session(1, "fist_clench", "x", status="recording"), 20) == NOT_COUNTED  # still running
    assert classify(session(1, "fist_clench", "x", role="unaffected"), 20) == NOT_COUNTED  # the norm's session
    assert classify(session(1, "fist_clench", "x", role="unknown"), 20) == DONE


def test_a_program_change_mid_week_splits_the_week_and_counts_what_the_hand_did():
    a = prog(FIST, per_day=2, days=5)  # Mon-Wed in force: round(5 * 3 / 7) = 2 days x 2 = 4 prescribed
    b = prog(POINT, per_day=1, days=7, start=date(2026, 12, 17))  # Thu-Sun: round(7 * 4 / 7) = 4 x 1 = 4
    sessions = [
        # Monday: three complete fist sessions when two are prescribed: 2 count, 1 extra.
        session(1, "fist_clench", "2026-12-14T08:00:00+00:00"),
        session(2, "fist_clench", "2026-12-14T12:00:00+00:00"),
        session(3, "fist_clench", "2026-12-14T18:00:00+00:00"),
        session(4, "fist_clench", "2026-12-15T08:00:00+00:00"),  # Tuesday: 1
        session(5, "fist_clench", "2026-12-16T08:00:00+00:00", status="incomplete", reps=12),  # Wed: partial
        session(6, "fist_clench", "2026-12-17T08:00:00+00:00"),  # Thursday: fist is no longer prescribed
        session(7, "index_point", "2026-12-17T09:00:00+00:00", reps=10),  # Thursday: 1
        session(8, "index_point", "2026-12-18T09:00:00+00:00", reps=9),  # Friday: fewer than 10: partial
        session(9, "index_point", "2026-12-19T09:00:00+00:00", reps=10, role="unaffected"),  # Saturday: the norm
        # Monday 21st 00:30 in Berlin is still Sunday 20th in UTC: it belongs to the next week.
        session(10, "index_point", "2026-12-20T23:30:00+00:00", reps=10),
    ]
    w = compute_week([b, a], sessions, BERLIN, MON, AFTER)
    assert (w.sessions_done, w.sessions_prescribed, w.sessions_partial, w.extra) == (3 + 1, 4 + 4, 2, 1)
    assert w.rate == pytest.approx(4 / 8) and w.final
    assert [d.program_uuid for d in w.days] == [a.uuid] * 3 + [b.uuid] * 4
    assert {u for u, _ in w.programs} == {a.uuid, b.uuid}
    monday = w.days[0].exercises["fist_clench"]
    assert (monday.done, monday.counted, monday.partial) == (3, 2, 0)
    assert set(w.days[3].exercises) == {"index_point"}
    nxt = compute_week([a, b], sessions, BERLIN, date(2026, 12, 21), AFTER)
    assert nxt.days[0].exercises["index_point"].done == 1


def test_days_per_week_cap_the_week_and_each_exercise_is_capped_on_its_own():
    three = prog(FIST, per_day=1, days=3)  # 3 prescribed; a session every day of the week counts 3
    every_day = [session(i, "fist_clench", f"2026-12-{14 + i}T10:00:00+00:00") for i in range(7)]
    w = compute_week([three], every_day, BERLIN, MON, AFTER)
    assert (w.sessions_done, w.sessions_prescribed) == (3, 3) and w.rate == 1.0

    both = prog(FIST, POINT, per_day=1, days=7)  # 7 + 7 prescribed; twice the fist does not make up for the point
    twice = every_day + [session(10 + i, "fist_clench", f"2026-12-{14 + i}T16:00:00+00:00") for i in range(7)]
    w = compute_week([both], twice, BERLIN, MON, AFTER)
    assert (w.sessions_done, w.sessions_prescribed, w.extra) == (7, 14, 7)


def test_a_program_that_starts_or_ends_mid_week_prescribes_its_share():
    thursday = prog(FIST, per_day=2, days=5, start=date(2026, 12, 17))  # round(5 * 4 / 7 = 2.86) = 3 days x 2
    w = compute_week([thursday], [], BERLIN, MON, AFTER)
    assert (w.sessions_done, w.sessions_prescribed) == (0, 6) and w.rate == 0.0
    ending = prog(FIST, per_day=1, days=7, end=date(2026, 12, 15))  # Mon-Tue: 2 days x 1
    w = compute_week([ending], [session(1, "fist_clench", "2026-12-16T10:00:00+00:00")], BERLIN, MON, AFTER)
    assert (w.sessions_done, w.sessions_prescribed) == (0, 2)  # the Wednesday session came after its end
    assert [d.program_uuid for d in w.days][2:] == [None] * 5
    assert compute_week([prog(FIST, start=date(2027, 1, 4))], [], BERLIN, MON, AFTER).sessions_prescribed == 0
    assert [prescribed_days(d, n) for d, n in ((5, 7), (7, 7), (1, 7), (1, 3), (1, 4), (3, 1), (6, 6))] == \
        [5, 7, 1, 0, 1, 0, 5]


def test_the_running_week_is_not_final_and_a_week_starts_on_monday():
    p = prog(FIST, per_day=1, days=7)
    assert not compute_week([p], [], BERLIN, MON, SUN).final  # Sunday itself: still running
    assert compute_week([p], [], BERLIN, MON, date(2026, 12, 21)).final
    with pytest.raises(ValueError, match="starts on a Monday"):
        compute_week([p], [], BERLIN, date(2026, 12, 15), AFTER)
    assert weeks_to_compute([p], date(2026, 12, 16)) == [date(2026, 12, 7), MON]
    assert weeks_to_compute([prog(FIST, start=date(2027, 1, 1))], date(2026, 12, 16)) == []


def test_which_program_is_in_force():
    old = prog(FIST, start=date(2026, 12, 1))
    new = prog(POINT, start=date(2026, 12, 16))
    assert program_on([new, old], date(2026, 11, 30)) is None
    assert program_on([new, old], date(2026, 12, 15)) is old
    assert program_on([new, old], date(2026, 12, 16)) is new  # replaced from its start date
    same_day = prog(FIST, start=date(2026, 12, 16), created="2026-12-02T00:00:00+00:00")
    assert program_on([new, same_day, old], date(2026, 12, 20)) is same_day  # set last
    ended = prog(POINT, start=date(2026, 12, 16), end=date(2026, 12, 18))
    assert program_on([old, ended], date(2026, 12, 19)) is None  # an older program is not revived
    withdrawn = prog(POINT, start=date(2026, 12, 16), withdrawn_utc="2026-12-17T00:00:00+00:00")
    assert program_on([old, withdrawn], date(2026, 12, 19)) is old  # as if it had never been set
    assert replaced_from([old, new, same_day], old) == date(2026, 12, 16)
    assert replaced_from([old, new, same_day], new) == date(2026, 12, 16)  # never in force: set again that day
    assert replaced_from([old, new, same_day], same_day) is None
    assert replaced_from([old, withdrawn], old) is None
    short = prog(FIST, start=date(2026, 12, 1), end=date(2026, 12, 10))
    assert replaced_from([short, new], short) is None  # it ended before the new one started


@pytest.mark.parametrize("zone_name, utc, local", [
    ("America/New_York", "2026-12-16T04:30:00+00:00", date(2026, 12, 15)),  # 23:30 on the 15th, local
    ("Europe/Berlin", "2026-12-15T22:30:00+00:00", date(2026, 12, 15)),  # 23:30 on the 15th
    ("Europe/Berlin", "2026-12-15T23:30:00+00:00", date(2026, 12, 16)),  # 00:30 on the 16th
    ("Asia/Tokyo", "2026-12-15T15:30:00Z", date(2026, 12, 16)),  # 00:30 on the 16th
    ("Europe/Berlin", "2026-03-29T22:30:00+00:00", date(2026, 3, 30)),  # summer time: UTC+2 since that morning
    ("Europe/Berlin", "2026-03-28T22:30:00+00:00", date(2026, 3, 28)),  # winter time the evening before
])
def test_a_session_counts_on_the_patients_local_day(zone_name, utc, local):
    assert local_date(utc, zone_name) == local
    p = prog(POINT, per_day=1, days=7, start=date(2026, 1, 1))
    w = compute_week([p], [session(1, "index_point", utc, reps=10)], zone_name, week_start(local), AFTER)
    counted = {d.day: d.exercises["index_point"].counted for d in w.days}
    assert counted[local] == 1 and sum(counted.values()) == 1


def test_today_in_the_patients_zone_and_this_computers_zone():
    from datetime import datetime, timezone

    late = datetime(2026, 12, 16, 4, 30, tzinfo=timezone.utc)
    assert today("America/New_York", late) == date(2026, 12, 15)
    assert today("Europe/Berlin", late) == date(2026, 12, 16)
    assert local_zone_name({"TZ": "Asia/Tokyo"}) == "Asia/Tokyo"
    assert local_zone_name({"TZ": ":Europe/Paris"}) == "Europe/Paris"
    assert local_zone_name({"TZ": "Not/AZone"}, localtime=__import__("pathlib").Path("/nonexistent")) == "UTC"
    with pytest.raises(ValueError, match="unknown time zone"):
        today("Mars/Olympus", late)


def test_todays_plan_says_what_is_done():
    p = prog(FIST, POINT, per_day=2, days=5, notes="Slowly, and breathe.")
    sessions = [session(1, "fist_clench", "2026-12-15T08:00:00+00:00"),
                session(2, "index_point", "2026-12-15T09:00:00+00:00", reps=4, status="incomplete"),
                session(3, "fist_clench", "2026-12-14T08:00:00+00:00")]
    plan = todays_plan([p], sessions, BERLIN, date(2026, 12, 15))
    assert plan.lines() == ["Fist clench 2 x 10: 1 of 2 done", "Index point (\"number one\") 10: 0 of 2 done, "
                            "1 stopped early", "This week: 2 of 20 sessions done", "Note from your therapist: "
                            "Slowly, and breathe."]
    assert [i.complete for i in plan.items] == [False, False]
    more = sessions + [session(4, "fist_clench", f"2026-12-15T{h}:00:00+00:00") for h in (10, 11)]
    assert todays_plan([p], more, BERLIN, date(2026, 12, 15)).lines()[0] == \
        "Fist clench 2 x 10: 2 of 2 done (1 more than asked)"
    assert todays_plan([p], [], BERLIN, date(2026, 12, 1)).lines() == ["No exercise program for today."]


@pytest.mark.parametrize("kwargs, message", [
    ({"exercises": ()}, "at least one exercise"),
    ({"exercises": (FIST, FIST)}, "appears once"),
    ({"sessions_per_day": 0}, "sessions per day"),
    ({"days_per_week": 8}, "days per week"),
    ({"end": date(2026, 12, 1)}, "ends .* before it starts"),
    ({"uuid": "not-a-uuid"}, "UUID|hexadecimal"),
])
def test_a_program_that_makes_no_sense_is_refused_plainly(kwargs, message):
    base = dict(exercises=(FIST,), sessions_per_day=2, days_per_week=5, start=date(2026, 12, 7))
    with pytest.raises(ValueError, match=message):
        Program(**{**base, **kwargs})


@pytest.mark.parametrize("kwargs, message", [
    ({"protocol": "juggling"}, "unknown exercise"),
    ({"repetitions": 0}, "repetitions must be"),
    ({"sets": 11}, "sets must be"),
    ({"repetitions": 60, "sets": 2}, "120 repetitions in one session; at most 100"),
    ({"target_tam_rad": -1.0}, "TAM target"),
    ({"target_success_rate": 1.5}, "success-rate target"),
])
def test_an_exercise_that_makes_no_sense_is_refused_plainly(kwargs, message):
    with pytest.raises(ValueError, match=message):
        Exercise(**{"protocol": "fist_clench", "repetitions": 10, **kwargs})
