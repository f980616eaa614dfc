"""What the program widgets read and write, as plain functions for background jobs (like :mod:`app.data`):
each opens its own connection and returns plain data, so the GUI thread never waits on SQLite."""

from __future__ import annotations

from dataclasses import dataclass, field
from datetime import date
from pathlib import Path

from assessment import programs as prog
from assessment.programs.calendar import local_zone_name, today
from assessment.programs.targets import target_checks
from assessment.storage import Database


@dataclass(frozen=True)
class ProgramState:
    """A patient's programs as the widgets show them.

    Attributes
    ----------
    today : today in the patient's calendar (this computer's zone until a program stores theirs).
    zone_name : that calendar's IANA zone.
    plan : today's plan (None: no program was ever set).
    programs : every program set, oldest first, withdrawn ones included.
    weeks : the adherence per week, refreshed and stored (computed only when the database cannot be
        written), oldest first.
    """

    today: date
    zone_name: str
    plan: prog.TodaysPlan | None
    programs: list[prog.Program]
    weeks: list[prog.StoredWeek]
    targets: list = field(default_factory=list)
    """:class:`~assessment.programs.targets.TargetCheck` of the program in force (the last 7 days)."""

    @property
    def latest(self) -> prog.Program | None:
        """The program to start an edit from: the last one set that is not withdrawn."""
        live = [p for p in self.programs if p.withdrawn_utc is None]
        return live[-1] if live else None


def program_state(db_path: Path, patient_id: int) -> ProgramState:
    """The patient's plan, programs and adherence (the weeks are refreshed and stored on the way)."""
    with Database.open(db_path) as db:
        zone_name = prog.patient_timezone(db, patient_id) or local_zone_name()
        weeks = prog.weeks_to_show(db, patient_id)
        plan = prog.plan_for_today(db, patient_id)
        day = today(zone_name)
        checks = [] if plan is None or plan.program is None else \
            target_checks(db, patient_id, plan.program, zone_name, day)
        return ProgramState(day, zone_name, plan, prog.programs(db, patient_id), weeks, checks)


def save_program(db_path: Path, patient_id: int, program: prog.Program) -> None:
    """Store a new program for the patient and refresh their adherence."""
    with Database.open(db_path) as db:
        prog.save_program(db, patient_id, program)
        prog.weeks_to_show(db, patient_id)  # stored now, or at the next look when the disk is full
