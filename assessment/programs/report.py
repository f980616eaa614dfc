"""The report's home-program section as plain text and table rows (:mod:`assessment.report` draws them):
the program in force with its targets, the earlier programs, and the adherence per week."""

from __future__ import annotations

import math
from dataclasses import dataclass

from assessment.programs.model import Program
from assessment.programs.store import StoredWeek, format_rate, patient_adherence, patient_timezone, programs

WEEK_HEADER = ["week (Monday)", "sessions done / prescribed", "adherence", "stopped early (not counted)", "note"]
PROGRAM_HEADER = ["from", "to", "exercises (sets x repetitions, targets)", "sessions", "state"]


@dataclass(frozen=True)
class ProgramSection:
    """What the report prints: ``summary`` (paragraphs: the program in force and its notes, how the figures
    are counted), ``programs`` (one row per program set) and ``weeks`` (one row per week)."""

    summary: list[str]
    programs: list[list[str]]
    weeks: list[list[str]]


def exercises_text(p: Program) -> str:
    """``"Fist clench 2 x 10, target TAM 200 deg; Index point 10"``: the exercises, doses and targets."""
    parts = []
    for e in p.exercises:
        words = f"{e.title()} {e.dose()}"
        if e.target_tam_rad is not None:
            words += f", target TAM {math.degrees(e.target_tam_rad):.0f} deg"
        if e.target_success_rate is not None:
            words += f", target success {100 * e.target_success_rate:.0f} %"
        parts.append(words)
    return "; ".join(parts)


def state(progs: list[Program], p: Program) -> str:
    """``"set 2026-12-01 by T. at the clinic; replaced from 2026-12-09"``, or withdrawn."""
    from assessment.programs.adherence import replaced_from

    words = f"withdrawn {p.withdrawn_utc[:10]}" if p.withdrawn_utc else f"set {p.created_utc[:10]}"
    words += (f" by {p.author}" if p.author else "") + (" at the clinic" if p.origin == "clinic" else "")
    replaced = None if p.withdrawn_utc else replaced_from(progs, p)
    return words + (f"; replaced from {replaced}" if replaced is not None else "")


def _week_row(w: StoredWeek) -> list[str]:
    notes = [] if w.final else ["this week, so far"]
    if w.revised:
        notes.append("revised (the earlier figure is kept in the database)")
    return [w.week_start.isoformat(), f"{w.sessions_done} / {w.sessions_prescribed}", format_rate(w.rate),
            str(w.sessions_partial), "; ".join(notes)]


def program_section(db, patient_name: str) -> ProgramSection | None:
    """The section of the patient's report, None when no program was ever set for them."""
    pid = db.patient_id(patient_name)
    progs = [] if pid is None else programs(db, pid)
    if not progs:
        return None
    weeks, current = patient_adherence(db, patient_name)
    zone_name = patient_timezone(db, pid)
    if current is None:
        summary = ["No program is in force today."]
    else:
        summary = [f"Program in force since {current.start}" + (f" until {current.end}" if current.end else "")
                   + f": {exercises_text(current)}; {current.sessions_per_day} session(s) of each a day, "
                   f"{current.days_per_week} day(s) a week." + (f" Notes: {current.notes}" if current.notes else "")]
    if current is not None:
        from assessment.programs.calendar import today
        from assessment.programs.targets import target_checks

        checks = target_checks(db, pid, current, zone_name, today(zone_name))
        if checks:
            summary.append("Targets, against what the glove measured: " + " ".join(f"{c.text()}." for c in checks))
    summary.append(
        f"Adherence per week, Monday to Sunday in the patient's calendar ({zone_name}): sessions done of the "
        "sessions prescribed. A session is done when it ran the prescribed exercise to its end with at least the "
        "prescribed sets x repetitions in which the glove measured a movement; each day counts at most the "
        "sessions prescribed for it, each week at most its days per week. A session stopped early, or with fewer "
        "repetitions, is counted apart and not as done.")
    rows = [[p.start.isoformat(), "-" if p.end is None else p.end.isoformat(), exercises_text(p),
             f"{p.sessions_per_day} a day, {p.days_per_week} days a week",
             state(progs, p)] for p in progs]
    return ProgramSection(summary, rows, [_week_row(w) for w in weeks])
