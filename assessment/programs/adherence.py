"""Adherence per week: sessions done of the sessions prescribed, in the patient's local ISO week.

The rules (``docs/programs.md``, version :data:`RULE_VERSION`):

- **The program in force on a day** is, among the patient's programs not withdrawn that start on or before
  that day, the one that starts last (two starting the same day: the one set last); none when that one has
  ended (a newer program replaces an older one from its start date; an ended program is not revived by an
  older one). Days before the first program, or after the last one's end, prescribe nothing.
- **A day**: for each exercise of the program in force, the sessions *done* that day
  (:mod:`assessment.programs.counting`) count up to ``sessions_per_day``: a third session on a day that
  prescribes two adds nothing (it is shown as extra).
- **A week** (Monday to Sunday): each program in force on some of its days prescribes, per exercise,
  ``sessions_per_day`` × its days-per-week share of the days it is in force, ``round(days_per_week × n / 7)``
  (halves up) for ``n`` days: a whole week prescribes ``days_per_week`` days, a program that starts on
  Thursday 4 of 7 of them, and a change of program mid-week splits the week between the two. The sessions
  counted on that program's days count up to that figure, exercise by exercise (the patient chooses which
  days; doing one exercise twice as often does not make up for another).
- **Adherence** = sessions done / sessions prescribed (None when nothing is prescribed), at most 1.

Partial sessions are counted apart and never enter adherence. A week is *final* once its Sunday is past.
"""

from __future__ import annotations

import json
import math
from collections import defaultdict
from dataclasses import dataclass, field
from datetime import date

from assessment.programs.calendar import week_days, week_start
from assessment.programs.counting import DONE, PARTIAL, SessionRecord, classify
from assessment.programs.model import Program

RULE_VERSION = 1
"""Stored with each week: a later change of these rules is visible in the figures it gives."""


def program_on(programs: list[Program], day: date) -> Program | None:
    """The program in force on ``day`` (first rule of the module docstring), or None."""
    started = [p for p in programs if p.withdrawn_utc is None and p.start <= day]
    if not started:
        return None
    latest = max(started, key=lambda p: (p.start, p.created_utc, p.uuid))
    return latest if latest.end is None or day <= latest.end else None


def replaced_from(programs: list[Program], program: Program) -> date | None:
    """The day from which another program replaces ``program`` (None: none does, before its end)."""
    key = (program.start, program.created_utc, program.uuid)
    later = [p.start for p in programs if p.withdrawn_utc is None and (p.start, p.created_utc, p.uuid) > key
             and (program.end is None or p.start <= program.end)]
    return min(later) if later else None


@dataclass(frozen=True)
class ExerciseDay:
    """One exercise on one day: sessions ``done``, of them ``counted`` (at most the sessions per day), and
    ``partial`` sessions."""

    done: int
    counted: int
    partial: int


@dataclass(frozen=True)
class DayCount:
    """One day of the week: the program in force (its uuid, None: none) and each exercise's counts."""

    day: date
    program_uuid: str | None
    exercises: dict[str, ExerciseDay] = field(default_factory=dict)


@dataclass(frozen=True)
class WeekAdherence:
    """A week's adherence (see the module docstring).

    Attributes
    ----------
    week_start : its Monday.
    sessions_done, sessions_prescribed, sessions_partial : counts over the week.
    final : the week is over (its Sunday is before the day it was computed on).
    programs : (uuid, updated_utc) of each program in force on some day of the week.
    days : the seven days' counts.
    """

    week_start: date
    sessions_done: int
    sessions_prescribed: int
    sessions_partial: int
    final: bool
    programs: tuple[tuple[str, str], ...]
    days: tuple[DayCount, ...]

    @property
    def rate(self) -> float | None:
        """Sessions done / prescribed (0-1), None when nothing was prescribed."""
        return None if self.sessions_prescribed == 0 else self.sessions_done / self.sessions_prescribed

    @property
    def extra(self) -> int:
        """Sessions done beyond a day's prescription (not counted)."""
        return sum(x.done - x.counted for d in self.days for x in d.exercises.values())

    def programs_json(self) -> str:
        return json.dumps([{"uuid": u, "updated_utc": t} for u, t in self.programs])

    def days_json(self) -> str:
        return json.dumps({d.day.isoformat(): {"program": d.program_uuid, "exercises": {
            k: {"done": x.done, "counted": x.counted, "partial": x.partial} for k, x in sorted(d.exercises.items())}}
            for d in self.days}, sort_keys=True)


def prescribed_days(days_per_week: int, days_in_force: int) -> int:
    """Days of sessions a program prescribes in a week where it is in force ``days_in_force`` of 7 days:
    its share of ``days_per_week``, rounded half up (never more than the days it is in force)."""
    return min(days_in_force, math.floor(days_per_week * days_in_force / 7 + 0.5))


def exercise_day(program: Program, protocol: str, sessions: list[SessionRecord]) -> ExerciseDay:
    """Counts of one exercise of ``program`` from the sessions of one day (any protocol; filtered here)."""
    exercise = program.exercise(protocol)
    kinds = [classify(s, exercise.required_repetitions) for s in sessions if s.protocol == protocol]
    done = kinds.count(DONE)
    return ExerciseDay(done=done, counted=min(done, program.sessions_per_day), partial=kinds.count(PARTIAL))


def compute_week(programs: list[Program], sessions: list[SessionRecord], zone_name: str, monday: date,
                 today: date) -> WeekAdherence:
    """The adherence of the week starting ``monday`` (a Monday) from the patient's programs and sessions,
    dates in zone ``zone_name``; ``today`` decides whether the week is final."""
    if week_start(monday) != monday:
        raise ValueError(f"a week starts on a Monday, not on {monday:%A} {monday}")
    by_day: dict[date, list[SessionRecord]] = defaultdict(list)
    for s in sessions:
        by_day[s.day(zone_name)].append(s)
    days, in_force = [], {}
    for day in week_days(monday):
        p = program_on(programs, day)
        if p is None:
            days.append(DayCount(day, None))
            continue
        in_force.setdefault(p.uuid, p)
        days.append(DayCount(day, p.uuid, {e.protocol: exercise_day(p, e.protocol, by_day[day])
                                           for e in p.exercises}))
    done = prescribed = partial = 0
    for uuid, p in in_force.items():
        mine = [d for d in days if d.program_uuid == uuid]
        cap = prescribed_days(p.days_per_week, len(mine)) * p.sessions_per_day
        for e in p.exercises:
            done += min(cap, sum(d.exercises[e.protocol].counted for d in mine))
            partial += sum(d.exercises[e.protocol].partial for d in mine)
            prescribed += cap
    return WeekAdherence(week_start=monday, sessions_done=done, sessions_prescribed=prescribed,
                         sessions_partial=partial, final=week_days(monday)[-1] < today,
                         programs=tuple((u, p.updated_utc) for u, p in in_force.items()), days=tuple(days))


def weeks_to_compute(programs: list[Program], today: date) -> list[date]:
    """The Mondays from the week of the first program's start to this week (none before a program starts)."""
    starts = [p.start for p in programs]
    if not starts or min(starts) > today:
        return []
    first, last = week_start(min(starts)), week_start(today)
    return [date.fromordinal(d) for d in range(first.toordinal(), last.toordinal() + 1, 7)]
