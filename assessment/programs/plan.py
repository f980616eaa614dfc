"""Today's plan as the patient's start view shows it: each exercise of the program in force today, its dose,
and how many of today's sessions are done ("Fist clench 2 x 10: 1 of 2 done"), with this week's figure."""

from __future__ import annotations

from dataclasses import dataclass
from datetime import date

from assessment.programs.adherence import WeekAdherence, compute_week, exercise_day, program_on
from assessment.programs.calendar import week_start
from assessment.programs.counting import SessionRecord
from assessment.programs.model import Exercise, Program


@dataclass(frozen=True)
class PlanItem:
    """One exercise today: sessions ``done`` (counted or not), ``partial`` ones, of ``per_day`` prescribed."""

    exercise: Exercise
    title: str
    done: int
    partial: int
    per_day: int

    def text(self) -> str:
        """``"Fist clench 2 x 10: 1 of 2 done"``, with partial and extra sessions said in words."""
        words = f"{self.title} {self.exercise.dose()}: {min(self.done, self.per_day)} of {self.per_day} done"
        if self.done > self.per_day:
            words += f" ({self.done - self.per_day} more than asked)"
        if self.partial:
            words += f", {self.partial} stopped early"
        return words

    @property
    def complete(self) -> bool:
        return self.done >= self.per_day


@dataclass(frozen=True)
class TodaysPlan:
    """The plan of ``day``: the program in force (None: no program today), its items, and the week so far."""

    day: date
    program: Program | None
    items: tuple[PlanItem, ...]
    week: WeekAdherence | None

    def lines(self) -> list[str]:
        """The plan in plain words, one line per exercise, then the week and the therapist's notes."""
        if self.program is None:
            return ["No exercise program for today."]
        out = [item.text() for item in self.items]
        w = self.week
        if w is not None and w.sessions_prescribed:
            out.append(f"This week: {w.sessions_done} of {w.sessions_prescribed} sessions done")
        if self.program.notes:
            out.append(f"Note from your therapist: {self.program.notes}")
        return out


def todays_plan(programs: list[Program], sessions: list[SessionRecord], zone_name: str, day: date) -> TodaysPlan:
    """The plan of ``day`` in the patient's calendar (zone ``zone_name``)."""
    program = program_on(programs, day)
    if program is None:
        return TodaysPlan(day, None, (), None)
    mine = [s for s in sessions if s.day(zone_name) == day]
    items = []
    for e in program.exercises:
        counts = exercise_day(program, e.protocol, mine)
        items.append(PlanItem(e, e.title(), counts.done, counts.partial, program.sessions_per_day))
    week = compute_week(programs, sessions, zone_name, week_start(day), day)
    return TodaysPlan(day, program, tuple(items), week)
