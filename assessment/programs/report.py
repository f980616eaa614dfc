"""The report's home-program section as plain text and table rows (:mod:`assessment.report` draws them):
the program in force with its targets, the earlier programs, and the adherence per week; in the current language
of :mod:`assessment.translations` (English unless a report or the window says otherwise; context ``programs``).
The targets' comparison (:mod:`assessment.programs.targets`) stays English."""

from __future__ import annotations

import math
from dataclasses import dataclass

from assessment.programs.model import Program
from assessment.programs.store import StoredWeek, format_rate, patient_adherence, patient_timezone, programs
from assessment.translations import QT_TRANSLATE_NOOP, translate

# Marked here; translated where drawn (translate("programs", header)).
WEEK_HEADER = [QT_TRANSLATE_NOOP("programs", "week (Monday)"),
               QT_TRANSLATE_NOOP("programs", "sessions done / prescribed"), QT_TRANSLATE_NOOP("programs", "adherence"),
               QT_TRANSLATE_NOOP("programs", "stopped early (not counted)"), QT_TRANSLATE_NOOP("programs", "note")]
PROGRAM_HEADER = [QT_TRANSLATE_NOOP("programs", "from"), QT_TRANSLATE_NOOP("programs", "to"),
                  QT_TRANSLATE_NOOP("programs", "exercises (sets x repetitions, targets)"),
                  QT_TRANSLATE_NOOP("programs", "sessions"), QT_TRANSLATE_NOOP("programs", "state")]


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
        words = f"{translate('protocols', e.title())} {e.dose()}"
        if e.target_tam_rad is not None:
            words += ", " + translate("programs", "target TAM {deg} deg").format(
                deg=f"{math.degrees(e.target_tam_rad):.0f}")
        if e.target_success_rate is not None:
            words += ", " + translate("programs", "target success {percent} %").format(
                percent=f"{100 * e.target_success_rate:.0f}")
        parts.append(words)
    return "; ".join(parts)


def state(progs: list[Program], p: Program) -> str:
    """``"set 2026-12-01 by T. at the clinic; replaced from 2026-12-09"``, or withdrawn."""
    from assessment.programs.adherence import replaced_from

    words = (translate("programs", "withdrawn {date}").format(date=p.withdrawn_utc[:10]) if p.withdrawn_utc
             else translate("programs", "set {date}").format(date=p.created_utc[:10]))
    words += (" " + translate("programs", "by {author}").format(author=p.author) if p.author else "") + (
        " " + translate("programs", "at the clinic") if p.origin == "clinic" else "")
    replaced = None if p.withdrawn_utc else replaced_from(progs, p)
    return words + ("; " + translate("programs", "replaced from {date}").format(date=replaced)
                    if replaced is not None else "")


def _week_row(w: StoredWeek) -> list[str]:
    notes = [] if w.final else [translate("programs", "this week, so far")]
    if w.revised:
        notes.append(translate("programs", "revised (the earlier figure is kept in the database)"))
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
        summary = [translate("programs", "No program is in force today.")]
    else:
        since = (translate("programs", "Program in force since {start} until {end}").format(
            start=current.start, end=current.end) if current.end
                 else translate("programs", "Program in force since {start}").format(start=current.start))
        summary = [since + ": " + translate("programs", "{exercises}; {per_day} session(s) of each a day, {days} "
                                                        "day(s) a week.").format(
            exercises=exercises_text(current), per_day=current.sessions_per_day, days=current.days_per_week)
                   + (" " + translate("programs", "Notes: {notes}").format(notes=current.notes)
                      if current.notes else "")]
    if current is not None:
        from assessment.programs.calendar import today
        from assessment.programs.targets import target_checks

        checks = target_checks(db, pid, current, zone_name, today(zone_name))
        if checks:
            summary.append(translate("programs", "Targets, against what the glove measured:") + " "
                           + " ".join(f"{c.text()}." for c in checks))
    summary.append(translate(
        "programs", "Adherence per week, Monday to Sunday in the patient's calendar ({zone}): sessions done of the "
        "sessions prescribed. A session is done when it ran the prescribed exercise to its end with at least the "
        "prescribed sets x repetitions in which the glove measured a movement; each day counts at most the "
        "sessions prescribed for it, each week at most its days per week. A session stopped early, or with fewer "
        "repetitions, is counted apart and not as done.").format(zone=zone_name))
    rows = [[p.start.isoformat(), "-" if p.end is None else p.end.isoformat(), exercises_text(p),
             translate("programs", "{per_day} a day, {days} days a week").format(per_day=p.sessions_per_day,
                                                                               days=p.days_per_week),
             state(progs, p)] for p in progs]
    return ProgramSection(summary, rows, [_week_row(w) for w in weeks])
