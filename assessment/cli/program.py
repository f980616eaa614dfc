"""``glove-rehab program``: a therapist sets, shows and withdraws a patient's home program.

    glove-rehab program set --patient NAME --exercise fist_clench --reps 10 --sets 2 --per-day 2
        --days-per-week 5 [--start 2026-12-14] [--end ...] [--notes ...] [--target-tam-deg D]
        [--target-success-percent P] [--timezone ZONE] [--author NAME] [--new-patient] [--db PATH] [--json]
    glove-rehab program show --patient NAME [--json]
    glove-rehab program withdraw --patient NAME --uuid UUID

``--exercise`` may be given several times; ``--reps``, ``--sets`` and the targets then apply to all of them
when given once, or to each in turn when given once per exercise. A new program replaces the one in force
from its start date (``docs/programs.md``); the earlier ones stay in the history (``show --all``).
"""

from __future__ import annotations

import argparse
import json
import math
import sys
from datetime import date

from assessment.cli import open_database
from assessment.storage import StorageError
from glove.cli.options import bounded_float, bounded_int

FIRST_DATE, LAST_DATE = date(2000, 1, 1), date(2100, 12, 31)


def program_date(text: str) -> date:
    """An argparse ``type`` for a calendar date ``YYYY-MM-DD`` from 2000 to 2100."""
    try:
        day = date.fromisoformat(text.strip())
    except ValueError:
        raise argparse.ArgumentTypeError(f"not a date: {text!r} (give a date as YYYY-MM-DD, e.g. 2026-12-14)") from None
    if not FIRST_DATE <= day <= LAST_DATE:
        raise argparse.ArgumentTypeError(f"must be a date from {FIRST_DATE} to {LAST_DATE}, got {text.strip()}")
    return day


def _common(p: argparse.ArgumentParser) -> None:
    p.add_argument("--patient", required=True, help="the patient's name")
    p.add_argument("--db", default=argparse.SUPPRESS,
                   help="session database (default: $GLOVE_REHAB_DB or the user's data folder)")


def add_arguments(p: argparse.ArgumentParser) -> None:
    from assessment.programs.model import (
        DAYS_PER_WEEK_RANGE,
        PER_DAY_RANGE,
        REPETITIONS_RANGE,
        SETS_RANGE,
        TAM_TARGET_RANGE_DEG,
    )

    sub = p.add_subparsers(dest="action", metavar="ACTION", required=True)
    s = sub.add_parser("set", help="set the patient's program (replaces the one in force from its start date)")
    _common(s)
    s.add_argument("--exercise", action="append", required=True, metavar="PROTOCOL",
                   help="an exercise: index_point, fist_clench, range_of_motion (repeat for several)")
    s.add_argument("--reps", action="append", required=True, type=bounded_int(*REPETITIONS_RANGE),
                   help=f"repetitions of a set, {REPETITIONS_RANGE[0]}-{REPETITIONS_RANGE[1]}")
    s.add_argument("--sets", action="append", type=bounded_int(*SETS_RANGE),
                   help=f"sets in a session, {SETS_RANGE[0]}-{SETS_RANGE[1]} (default 1)")
    s.add_argument("--per-day", required=True, type=bounded_int(*PER_DAY_RANGE),
                   help=f"sessions of each exercise a day, {PER_DAY_RANGE[0]}-{PER_DAY_RANGE[1]}")
    s.add_argument("--days-per-week", required=True, type=bounded_int(*DAYS_PER_WEEK_RANGE),
                   help=f"days a week with sessions, {DAYS_PER_WEEK_RANGE[0]}-{DAYS_PER_WEEK_RANGE[1]}")
    s.add_argument("--start", type=program_date, default=None,
                   help="first day, YYYY-MM-DD, today or later (default: today, in the patient's calendar)")
    s.add_argument("--end", type=program_date, default=None, help="last day, YYYY-MM-DD (default: until replaced)")
    s.add_argument("--notes", default="", help="notes for the patient, shown with today's plan")
    s.add_argument("--author", default="", help="who sets the program (shown to the clinic)")
    s.add_argument("--target-tam-deg", action="append", type=bounded_float(*TAM_TARGET_RANGE_DEG),
                   help="target mean Total Active Motion of the four fingers, degrees (optional)")
    s.add_argument("--target-success-percent", action="append", type=bounded_float(0.0, 100.0),
                   help="target share of successful repetitions, percent (optional)")
    s.add_argument("--timezone", default=None,
                   help="the patient's time zone, an IANA name such as Europe/Berlin (default: the one stored "
                        "for the patient, else this computer's)")
    s.add_argument("--new-patient", action="store_true", help="add the patient when there is none of that name")
    s.add_argument("--json", action="store_true", help="print the program set as one JSON object")
    s.set_defaults(func=_set, action_func=_set)

    show = sub.add_parser("show", help="the program in force, today's plan and adherence per week")
    _common(show)
    show.add_argument("--all", action="store_true", help="every program set, withdrawn ones included")
    show.add_argument("--json", action="store_true", help="print one JSON object")
    show.set_defaults(func=_show, action_func=_show)

    w = sub.add_parser("withdraw", help="withdraw a program (kept in the history, no longer in force)")
    _common(w)
    w.add_argument("--uuid", required=True, help="the program's identifier (program show --all lists them)")
    w.set_defaults(func=_withdraw, action_func=_withdraw)


def run(args: argparse.Namespace) -> int:
    return args.action_func(args)


def _fail(message: str, code: int = 1) -> int:
    print(f"glove-rehab program: {message}", file=sys.stderr)
    return code


def _per_exercise(values: list | None, n: int, what: str, default=None) -> list:
    if not values:
        return [default] * n
    if len(values) == 1:
        return values * n
    if len(values) != n:
        raise ValueError(f"give {what} once for all exercises or once for each of the {n} exercises, "
                         f"not {len(values)} times")
    return list(values)


def _set(args: argparse.Namespace) -> int:
    from assessment.programs import Exercise, Program, save_program
    from assessment.programs.calendar import local_zone_name, today, zone
    from assessment.programs.store import patient_timezone, set_patient_timezone

    n = len(args.exercise)
    try:
        reps = _per_exercise(args.reps, n, "--reps")
        sets = _per_exercise(args.sets, n, "--sets", 1)
        tam = _per_exercise(args.target_tam_deg, n, "--target-tam-deg")
        success = _per_exercise(args.target_success_percent, n, "--target-success-percent")
        if args.timezone is not None:
            zone(args.timezone)
        exercises = tuple(Exercise(name, r, s, None if t is None else math.radians(t), None if p is None else p / 100)
                          for name, r, s, t, p in zip(args.exercise, reps, sets, tam, success))
    except ValueError as exc:
        return _fail(str(exc), 2)
    db = open_database(args, "program")
    if db is None:
        return 1
    try:
        pid = db.patient_id(args.patient)
        if pid is None:
            if not args.new_patient:
                return _fail(f"no patient named {args.patient!r}: check the name, or add --new-patient to add them")
            pid = db.add_patient(args.patient)
        zone_name = args.timezone or patient_timezone(db, pid) or local_zone_name()
        day = today(zone_name)
        start = args.start or day
        if start < day:
            return _fail(f"the program would start on {start}, before today ({day}, {zone_name}): a program starts "
                         "today or later, so that past weeks keep the program they had", 2)
        program = Program(exercises=exercises, sessions_per_day=args.per_day, days_per_week=args.days_per_week,
                          start=start, end=args.end, notes=args.notes.strip(), author=args.author.strip())
        if args.timezone is not None:
            set_patient_timezone(db, pid, args.timezone)
        save_program(db, pid, program, zone_name=zone_name)
        from assessment.programs import weeks_to_show

        weeks_to_show(db, pid)  # stored now, or at the next look when the disk is full
    except ValueError as exc:
        return _fail(str(exc), 2)
    except StorageError as exc:  # a full disk, a read-only file: one line, never a traceback
        return _fail(str(exc))
    finally:
        db.close()
    if args.json:
        print(json.dumps({"patient": args.patient, "timezone": zone_name, "program": program.to_dict()}))
    else:
        print(f"program set for {args.patient} from {start}" + (f" to {program.end}" if program.end else "")
              + f" ({zone_name}): {describe(program)}")
    return 0


def describe(program) -> str:
    """``"Fist clench 2 x 10; 2 session(s) a day, 5 day(s) a week"`` (one line)."""
    from assessment.programs.report import exercises_text

    return (f"{exercises_text(program)}; {program.sessions_per_day} session(s) a day, {program.days_per_week} "
            "day(s) a week")


def _show(args: argparse.Namespace) -> int:
    from assessment.programs import plan_for_today, programs, weeks_to_show
    from assessment.programs.store import patient_timezone
    from assessment.programs.targets import target_checks

    db = open_database(args, "program", create=False)
    if db is None:
        return 1
    try:
        pid = db.patient_id(args.patient)
        if pid is None:
            return _fail(f"no patient named {args.patient!r}")
        progs = programs(db, pid)
        weeks = weeks_to_show(db, pid)
        plan = plan_for_today(db, pid)
        zone_name = patient_timezone(db, pid)
        checks = [] if plan is None or plan.program is None else \
            target_checks(db, pid, plan.program, zone_name, plan.day)
    except StorageError as exc:  # a full disk, a read-only file: one line, never a traceback
        return _fail(str(exc))
    finally:
        db.close()
    current = None if plan is None else plan.program
    if args.json:
        print(json.dumps({
            "patient": args.patient, "timezone": zone_name, "today": None if plan is None else plan.day.isoformat(),
            "program": None if current is None else current.to_dict(),
            "plan": [] if plan is None else [{"protocol": i.exercise.protocol, "text": i.text(), "done": i.done,
                                              "partial": i.partial, "per_day": i.per_day} for i in plan.items],
            "programs": [p.to_dict() for p in progs], "adherence": [w.to_dict() for w in weeks],
            "targets": [c.to_dict() for c in checks]}))
        return 0
    if not progs:
        print(f"{args.patient}: no program set")
        return 0
    print(f"{args.patient}: today {plan.day} ({zone_name})")
    if current is not None:
        print(f"program in force since {current.start}" + (f" until {current.end}" if current.end else "")
              + f": {describe(current)}")
    for line in plan.lines():
        print(f"  {line}")
    if checks:
        print("targets (the last 7 days, what the glove measured):")
        for c in checks:
            print(f"  {c.text()}")
    if args.all:
        print("programs set (oldest first):")
        from assessment.programs.report import state

        for p in progs:
            print(f"  {p.uuid}  from {p.start}" + (f" to {p.end}" if p.end else "")
                  + f", {state(progs, p)}: {describe(p)}")
    print_adherence(weeks)
    return 0


def print_adherence(weeks) -> None:
    """The weekly adherence table (``program show`` and ``history``)."""
    from assessment.programs import format_rate

    if not weeks:
        return
    print("adherence per week (sessions done / prescribed; Monday to Sunday, the patient's calendar):")
    for w in weeks:
        marks = [] if w.final else ["this week, so far"]
        if w.sessions_partial:
            marks.append(f"{w.sessions_partial} stopped early, not counted")
        if w.revised:
            marks.append("revised: an earlier figure is kept")
        print(f"  week of {w.week_start}: {w.sessions_done:>3} / {w.sessions_prescribed:<3} {format_rate(w.rate):>6}"
              + (f"  ({'; '.join(marks)})" if marks else ""))


def _withdraw(args: argparse.Namespace) -> int:
    from assessment.programs import programs, withdraw_program
    from assessment.programs.store import program

    db = open_database(args, "program")
    if db is None:
        return 1
    try:
        pid = db.patient_id(args.patient)
        found = program(db, args.uuid.strip())
        if pid is None or found is None or found.uuid not in {p.uuid for p in programs(db, pid)}:
            return _fail(f"{args.patient!r} has no program {args.uuid!r} (program show --all lists them)")
        changed = withdraw_program(db, found.uuid)
        from assessment.programs import weeks_to_show

        weeks_to_show(db, pid)  # stored now, or at the next look when the disk is full
    except StorageError as exc:  # a full disk, a read-only file: one line, never a traceback
        return _fail(str(exc))
    finally:
        db.close()
    print(f"program {found.uuid} withdrawn" if changed else f"program {found.uuid} was already withdrawn")
    return 0
