"""The patient's weekly goal and streak, for the start view: a reason to come back, in words and numbers.

The goal (``docs/programs.md``, "Weekly goal and streak"):

- **with a home program** in force on some days of a week, that week's goal is the program's: its days a
  week (its share of the days it is in force, as adherence counts it:
  :func:`~assessment.programs.adherence.prescribed_days`), and a day is *met* when every exercise of the
  program in force that day has its sessions a day done (counted as adherence counts them: complete, the
  prescribed exercise, enough repetitions with a movement, not the unaffected hand);
- **without one**, the goal is :data:`DEFAULT_DAYS_PER_WEEK` days a week, and a day is met when it holds at
  least one session *done* of any exercise or game (complete, a repetition with a movement, not the
  unaffected hand).

A week (Monday to Sunday, in the patient's calendar: :mod:`assessment.programs.calendar`) is met when its
days met reach its goal. The **week streak** is the number of weeks met in a row up to this one: this week
counts once it is met, and a week not met yet does not break the streak until it is over. The **day streak**
is the number of days met in a row up to today, likewise (today counts once met; yesterday's streak is
still alive today). Both are computed from the stored sessions, nothing stored of their own.
"""

from __future__ import annotations

from collections import defaultdict
from dataclasses import dataclass
from datetime import date, datetime, timedelta

from assessment.programs.adherence import exercise_day, prescribed_days, program_on
from assessment.programs.calendar import week_days, week_start
from assessment.programs.counting import DONE, SessionRecord, classify
from assessment.programs.model import Program
from assessment.translations import QT_TRANSLATE_NOOP, translate

DEFAULT_DAYS_PER_WEEK = 5
"""The goal of a patient without a home program: most days of the week, as home programs usually ask."""
MAX_WEEKS = 104
"""How far back a streak is looked for (two years of weeks)."""


@dataclass(frozen=True)
class WeekGoal:
    """One week: its Monday, the days ``goal``, the days ``met`` (Monday to Sunday, True where met),
    and whether the goal came from a program (``from_program``)."""

    monday: date
    goal: int
    met_days: tuple[bool, ...]
    from_program: bool

    @property
    def met(self) -> int:
        return sum(self.met_days)

    @property
    def reached(self) -> bool:
        return self.goal > 0 and self.met >= self.goal


@dataclass(frozen=True)
class GoalStatus:
    """The goal and streaks on ``today``: ``week`` (this week), ``week_streak`` (weeks met in a row up to
    this one), ``day_streak`` (days met in a row up to today), ``today_met``, ``sessions_per_day``
    of the program in force today (1 without one), and the calendar's ``zone_name``."""

    today: date
    week: WeekGoal
    week_streak: int
    day_streak: int
    today_met: bool
    sessions_per_day: int
    zone_name: str = "UTC"

    def short_line(self) -> str:
        """The same in one short line, for beside the start view's heading: ``"This week 3 of 5 days (✔Mo ✔Tu
        ✔Th) · streak 2 days, 1 week"`` (the days met, each a mark and its name), in the current language."""
        w = self.week
        met = " ".join("✔" + d for m, d in zip(w.met_days, _day_names()) if m)
        return (translate("goal", "This week {met} of {goal} days").format(met=w.met, goal=w.goal)
                + (f" ({met})" if met else "")
                + (" ✔ " + translate("goal", "goal reached") if w.reached else "")
                + " · " + translate("goal", "streak {days}, {weeks}").format(days=_days(self.day_streak),
                                                                            weeks=_weeks(self.week_streak)))

    def lines(self) -> list[str]:
        """The goal in words and numbers, shapes for the days (✔ met, ○ not), never colour alone; in the current
        language (:func:`assessment.translations.translate`, context ``goal``)."""
        w = self.week
        source = (translate("goal", "from your home program") if w.from_program
                  else translate("goal", "a default goal"))
        per_day = (translate("goal", ", {n} sessions each day").format(n=self.sessions_per_day)
                   if self.sessions_per_day > 1 else "")
        marks = " ".join(("✔" if m else "○") + d for m, d in zip(w.met_days, _day_names()))
        goal = translate("goal", "Goal: {days} a week{per_day} ({source})").format(
            days=_days(w.goal), per_day=per_day, source=source)
        week = (translate("goal", "This week: {met} of {goal} days done").format(met=w.met, goal=w.goal)
                + (" - " + translate("goal", "goal reached!") if w.reached else "") + f"   {marks}")
        streak = translate("goal", "Streak: {weeks} in a row with the goal reached, {days} in a row "
                                   "exercised").format(weeks=_weeks(self.week_streak), days=_days(self.day_streak))
        if not self.today_met:
            streak += " - " + (translate("goal", "exercise today to keep it going") if self.day_streak
                               else translate("goal", "start one today"))
        return [goal, week, streak]


# The days' short names, Monday first (marked here, translated where shown).
DAY_NAMES = (QT_TRANSLATE_NOOP("goal", "Mo"), QT_TRANSLATE_NOOP("goal", "Tu"), QT_TRANSLATE_NOOP("goal", "We"),
             QT_TRANSLATE_NOOP("goal", "Th"), QT_TRANSLATE_NOOP("goal", "Fr"), QT_TRANSLATE_NOOP("goal", "Sa"),
             QT_TRANSLATE_NOOP("goal", "Su"))


def _day_names() -> list[str]:
    return [translate("goal", d) for d in DAY_NAMES]


# Singular and plural by hand: English, German and Spanish all have just these two forms.
def _days(n: int) -> str:
    return translate("goal", "1 day") if n == 1 else translate("goal", "{n} days").format(n=n)


def _weeks(n: int) -> str:
    return translate("goal", "1 week") if n == 1 else translate("goal", "{n} weeks").format(n=n)


def _day_met(programs: list[Program], day_sessions: list[SessionRecord], day: date) -> tuple[bool, bool]:
    """(met, a program in force) for one day (the rules of the module docstring)."""
    p = program_on(programs, day)
    if p is None:
        return any(classify(s, 1) == DONE for s in day_sessions), False
    return all(exercise_day(p, e.protocol, day_sessions).counted >= p.sessions_per_day
               for e in p.exercises), True


def week_goal(programs: list[Program], by_day: dict[date, list[SessionRecord]], monday: date) -> WeekGoal:
    """The goal of the week starting ``monday`` and its days met (``by_day``: sessions by local day)."""
    met, in_force = [], defaultdict(int)
    for day in week_days(monday):
        ok, _ = _day_met(programs, by_day.get(day, []), day)
        met.append(ok)
        p = program_on(programs, day)
        if p is not None:
            in_force[p.uuid] += 1
    if in_force:
        by_uuid = {p.uuid: p for p in programs}
        goal = sum(prescribed_days(by_uuid[u].days_per_week, n) for u, n in in_force.items())
        # Days met outside the program's days do not count towards the program's goal.
        met = [m and program_on(programs, d) is not None for m, d in zip(met, week_days(monday))]
        return WeekGoal(monday, goal, tuple(met), True)
    return WeekGoal(monday, DEFAULT_DAYS_PER_WEEK, tuple(met), False)


def goal_status(programs: list[Program], sessions: list[SessionRecord], zone_name: str, today: date) -> GoalStatus:
    """The goal and streaks on ``today`` in the patient's calendar (zone ``zone_name``)."""
    by_day: dict[date, list[SessionRecord]] = defaultdict(list)
    for s in sessions:
        by_day[s.day(zone_name)].append(s)
    first = min(by_day, default=today)
    this = week_goal(programs, by_day, week_start(today))
    streak, monday = 0, week_start(today)
    if not this.reached:
        monday -= timedelta(days=7)  # this week is not over: it does not break the streak yet
    for _ in range(MAX_WEEKS):
        if monday < week_start(first):
            break
        if not week_goal(programs, by_day, monday).reached:
            break
        streak += 1
        monday -= timedelta(days=7)
    today_met, _ = _day_met(programs, by_day.get(today, []), today)
    days, day = 0, today if today_met else today - timedelta(days=1)
    while day >= first and _day_met(programs, by_day.get(day, []), day)[0]:
        days += 1
        day -= timedelta(days=1)
    p = program_on(programs, today)
    return GoalStatus(today, this, streak, days, today_met, 1 if p is None else p.sessions_per_day, zone_name)


def patient_goal(db, patient_id: int, now_utc: datetime | None = None) -> GoalStatus:
    """The goal and streaks of ``patient_id`` now, from the stored programs and sessions; the patient's own
    zone, or this computer's when none is stored yet (no program was ever set)."""
    from assessment.programs.calendar import local_zone_name, today
    from assessment.programs.counting import session_records
    from assessment.programs.store import patient_timezone, programs

    zone_name = patient_timezone(db, patient_id) or local_zone_name()
    return goal_status(programs(db, patient_id), session_records(db, patient_id), zone_name,
                       today(zone_name, now_utc))
