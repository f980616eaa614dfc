"""Programs and weekly adherence in the session database (schema v7, ``docs/programs.md``).

- :func:`save_program` stores a program, or replaces the stored copy of the same ``uuid`` when the one
  given is newer (``updated_utc``): saving the same copy twice, or an older one, changes nothing, so a
  program sent down from a clinic can be applied again and again. Programs are never deleted: a program
  is replaced from its start date by a newer one, or withdrawn (:func:`withdraw_program`); the history stays.
- :func:`refresh_adherence` computes every week from the first program's to this one and stores it. A
  week still running is updated in place; a week that is over (*final*) and would now give other figures
  (a program back-dated at the clinic, a session recovered later, other counting rules) keeps its stored
  row, marked superseded with the time, beside the new one: past weeks never change without trace.
"""

from __future__ import annotations

import json
import math
import sqlite3
import uuid as uuid_module
from dataclasses import dataclass
from datetime import date, datetime

from assessment.programs.adherence import RULE_VERSION, WeekAdherence, compute_week, weeks_to_compute
from assessment.programs.calendar import local_zone_name, parse_utc, today, week_start, zone
from assessment.programs.counting import session_records
from assessment.programs.model import Exercise, Program
from assessment.programs.plan import TodaysPlan, todays_plan
from assessment.storage.database import utc_now
from assessment.storage.errors import StorageError

_PROGRAM_COLUMNS = ("uuid, start_date, end_date, sessions_per_day, days_per_week, notes, author, origin, "
                    "created_utc, updated_utc, withdrawn_utc, id")


# --- the patient's calendar -------------------------------------------------------------------------------

def patient_timezone(db, patient_id: int) -> str | None:
    """The IANA zone of the patient's calendar, None when none is stored yet."""
    row = db.conn.execute("SELECT timezone FROM patients WHERE id = ?", (patient_id,)).fetchone()
    if row is None:
        raise ValueError(f"no patient with id {patient_id}")
    return row[0]


def set_patient_timezone(db, patient_id: int, zone_name: str) -> None:
    """Store the zone of the patient's calendar (``ValueError`` for a name that is not an IANA zone)."""
    zone(zone_name)
    with db.transaction() as c:
        c.execute("UPDATE patients SET timezone = ? WHERE id = ?", (zone_name, patient_id))


# --- programs ---------------------------------------------------------------------------------------------

def save_program(db, patient_id: int, program: Program, *, zone_name: str | None = None) -> bool:
    """Store ``program`` for the patient; returns whether anything changed (see the module docstring).

    A program without times gets now as its ``created_utc`` and ``updated_utc``. The patient's calendar
    zone is stored with their first program: ``zone_name``, else this computer's.
    """
    now = utc_now()
    created = program.created_utc or now
    updated = program.updated_utc or created
    for stamp in (created, updated, program.withdrawn_utc):
        if stamp is not None:
            try:
                parse_utc(stamp)
            except ValueError:
                raise ValueError(f"not a time: {stamp!r} (ISO 8601, e.g. 2026-12-14T09:00:00+00:00)") from None
    with db.transaction() as c:
        if c.execute("SELECT 1 FROM patients WHERE id = ?", (patient_id,)).fetchone() is None:
            raise ValueError(f"no patient with id {patient_id}")
        row = c.execute("SELECT id, patient_id, updated_utc FROM programs WHERE uuid = ?", (program.uuid,)).fetchone()
        if row is not None and row[1] != patient_id:
            raise ValueError(f"program {program.uuid} belongs to another patient")
        if row is not None and parse_utc(row[2]) >= parse_utc(updated):
            return False  # the stored copy is this one or newer (as instants: a clinic may write "Z")
        values = (program.start.isoformat(), None if program.end is None else program.end.isoformat(),
                  program.sessions_per_day, program.days_per_week, program.notes, program.author, program.origin,
                  created, updated, program.withdrawn_utc)
        if row is None:
            pid = c.execute("INSERT INTO programs (start_date, end_date, sessions_per_day, days_per_week, notes, "
                            "author, origin, created_utc, updated_utc, withdrawn_utc, uuid, patient_id) "
                            "VALUES (?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?)",
                            (*values, program.uuid, patient_id)).lastrowid
        else:
            pid = row[0]
            c.execute("UPDATE programs SET start_date = ?, end_date = ?, sessions_per_day = ?, days_per_week = ?, "
                      "notes = ?, author = ?, origin = ?, created_utc = ?, updated_utc = ?, withdrawn_utc = ? "
                      "WHERE id = ?", (*values, pid))
            c.execute("DELETE FROM program_exercises WHERE program_id = ?", (pid,))
        for i, e in enumerate(program.exercises):
            c.execute("INSERT INTO program_exercises (program_id, position, protocol, repetitions, sets, "
                      "target_tam_rad, target_success_rate) VALUES (?, ?, ?, ?, ?, ?, ?)",
                      (pid, i, e.protocol, e.repetitions, e.sets, e.target_tam_rad, e.target_success_rate))
        if c.execute("SELECT timezone FROM patients WHERE id = ?", (patient_id,)).fetchone()[0] is None:
            name = zone_name or local_zone_name()
            zone(name)
            c.execute("UPDATE patients SET timezone = ? WHERE id = ?", (name, patient_id))
    return True


def withdraw_program(db, program_uuid: str) -> bool:
    """Withdraw a program (kept in the history, no longer in force); False when it already was."""
    now = utc_now()
    with db.transaction() as c:
        n = c.execute("UPDATE programs SET withdrawn_utc = ?, updated_utc = ? WHERE uuid = ? AND withdrawn_utc IS NULL",
                      (now, now, program_uuid)).rowcount
        if n == 0 and c.execute("SELECT 1 FROM programs WHERE uuid = ?", (program_uuid,)).fetchone() is None:
            raise ValueError(f"no program {program_uuid}")
    return n == 1


def _program(db, row) -> Program:
    ex = db.conn.execute("SELECT protocol, repetitions, sets, target_tam_rad, target_success_rate FROM "
                         "program_exercises WHERE program_id = ? ORDER BY position", (row[11],)).fetchall()
    return Program(exercises=tuple(Exercise(*e) for e in ex), sessions_per_day=row[3], days_per_week=row[4],
                   start=date.fromisoformat(row[1]), end=None if row[2] is None else date.fromisoformat(row[2]),
                   notes=row[5], author=row[6], uuid=row[0], origin=row[7], created_utc=row[8], updated_utc=row[9],
                   withdrawn_utc=row[10])


def programs(db, patient_id: int) -> list[Program]:
    """Every program of the patient, withdrawn ones included, in the order they were set (start, then set)."""
    rows = db.conn.execute(f"SELECT {_PROGRAM_COLUMNS} FROM programs WHERE patient_id = ? "
                           "ORDER BY start_date, created_utc, uuid", (patient_id,)).fetchall()
    return [_program(db, r) for r in rows]


def program(db, program_uuid: str) -> Program | None:
    """The program with ``program_uuid``, None when there is none."""
    row = db.conn.execute(f"SELECT {_PROGRAM_COLUMNS} FROM programs WHERE uuid = ?", (program_uuid,)).fetchone()
    return None if row is None else _program(db, row)


# --- adherence --------------------------------------------------------------------------------------------

@dataclass(frozen=True)
class StoredWeek:
    """A week's adherence as stored (or as computed, ``stored`` False, on a read-only database).

    ``revised``: an earlier figure of this week was superseded (``history`` says so); ``days``: each day's
    counts as stored (:meth:`WeekAdherence.days_json`).
    """

    week_start: date
    sessions_done: int
    sessions_prescribed: int
    sessions_partial: int
    final: bool
    timezone: str
    programs: tuple[str, ...]
    computed_utc: str
    revised: bool
    days: dict
    stored: bool = True
    uuid: str = ""
    """The stored row's identifier (for the clinic's copy); '' when not stored."""

    @property
    def rate(self) -> float | None:
        return None if self.sessions_prescribed == 0 else self.sessions_done / self.sessions_prescribed

    def to_dict(self) -> dict:
        return {"week_start": self.week_start.isoformat(), "sessions_done": self.sessions_done,
                "sessions_prescribed": self.sessions_prescribed, "sessions_partial": self.sessions_partial,
                "adherence": None if self.rate is None else round(self.rate, 4), "final": self.final,
                "timezone": self.timezone, "programs": list(self.programs), "computed_utc": self.computed_utc,
                "revised": self.revised, "days": self.days, "uuid": self.uuid or None}


def _same_figures(row, week: WeekAdherence, zone_name: str) -> bool:
    return (row["sessions_done"], row["sessions_prescribed"], row["sessions_partial"], row["programs_json"],
            row["days_json"], row["rule_version"], row["timezone"]) == (
        week.sessions_done, week.sessions_prescribed, week.sessions_partial, week.programs_json(), week.days_json(),
        RULE_VERSION, zone_name)


def _store_week(c: sqlite3.Connection, patient_id: int, week: WeekAdherence, zone_name: str, now: str) -> None:
    c.row_factory = sqlite3.Row
    try:
        row = c.execute("SELECT * FROM adherence_weeks WHERE patient_id = ? AND week_start = ? AND "
                        "superseded_utc IS NULL", (patient_id, week.week_start.isoformat())).fetchone()
    finally:
        c.row_factory = None
    values = (zone_name, week.sessions_done, week.sessions_prescribed, week.sessions_partial, int(week.final),
              week.programs_json(), week.days_json(), RULE_VERSION, now)
    if row is not None and _same_figures(row, week, zone_name):
        if week.final and not row["final"]:  # the same figures, now for the whole week
            c.execute("UPDATE adherence_weeks SET final = 1, computed_utc = ? WHERE id = ?", (now, row["id"]))
        return
    if row is None and week.sessions_prescribed == 0 and week.sessions_partial == 0:
        return  # nothing prescribed and nothing stored: no row
    if row is not None and not row["final"]:  # a running week: its figure grows with its sessions
        c.execute("UPDATE adherence_weeks SET timezone = ?, sessions_done = ?, sessions_prescribed = ?, "
                  "sessions_partial = ?, final = ?, programs_json = ?, days_json = ?, rule_version = ?, "
                  "computed_utc = ? WHERE id = ?", (*values, row["id"]))
        return
    if row is not None:  # a week that was over: keep what was shown, beside what is computed now
        c.execute("UPDATE adherence_weeks SET superseded_utc = ? WHERE id = ?", (now, row["id"]))
    c.execute("INSERT INTO adherence_weeks (timezone, sessions_done, sessions_prescribed, sessions_partial, final, "
              "programs_json, days_json, rule_version, computed_utc, uuid, patient_id, week_start) "
              "VALUES (?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?)",
              (*values, str(uuid_module.uuid4()), patient_id, week.week_start.isoformat()))


def compute_weeks(db, patient_id: int, now_utc: datetime | None = None) -> tuple[str | None, list[WeekAdherence]]:
    """(the patient's zone, every week from the first program's to this one, and the weeks stored before),
    computed from the stored programs and sessions; nothing is written."""
    zone_name = patient_timezone(db, patient_id)
    progs = programs(db, patient_id)
    if zone_name is None or not progs:
        return zone_name, []
    day = today(zone_name, now_utc)
    mondays = set(weeks_to_compute(progs, day))
    mondays |= {date.fromisoformat(r[0]) for r in db.conn.execute(
        "SELECT week_start FROM adherence_weeks WHERE patient_id = ? AND superseded_utc IS NULL", (patient_id,))}
    by_week: dict[date, list] = {}
    for s in session_records(db, patient_id):  # each week reads its own sessions only
        by_week.setdefault(week_start(s.day(zone_name)), []).append(s)
    return zone_name, [compute_week(progs, by_week.get(m, []), zone_name, m, day) for m in sorted(mondays)]


def refresh_adherence(db, patient_id: int, now_utc: datetime | None = None) -> list[StoredWeek]:
    """Compute and store the patient's weekly adherence (module docstring); returns the current figures of
    every week with something prescribed or stored, oldest first. On a read-only database the figures are
    computed and returned, not stored (``stored`` False)."""
    if db.read_only:
        return computed_weeks(db, patient_id, now_utc)
    now = utc_now()
    # Read and write in one transaction: two views refreshing at once (each on its own connection) never
    # store figures computed from an older state over newer ones.
    with db.transaction() as c:
        zone_name, weeks = compute_weeks(db, patient_id, now_utc)
        for w in weeks:
            _store_week(c, patient_id, w, zone_name, now)
    return stored_weeks(db, patient_id)


def computed_weeks(db, patient_id: int, now_utc: datetime | None = None) -> list[StoredWeek]:
    """The weekly figures as :func:`refresh_adherence` would store them, computed only (``stored`` False)."""
    zone_name, weeks = compute_weeks(db, patient_id, now_utc)
    return [StoredWeek(w.week_start, w.sessions_done, w.sessions_prescribed, w.sessions_partial, w.final,
                       zone_name, tuple(u for u, _ in w.programs), "", False, json.loads(w.days_json()), False)
            for w in weeks if w.sessions_prescribed or w.sessions_partial]


def stored_weeks(db, patient_id: int, *, superseded: bool = False) -> list[StoredWeek]:
    """The stored weekly figures, oldest first: the current ones, or (``superseded``) the earlier ones."""
    rows = db.conn.execute(
        "SELECT week_start, sessions_done, sessions_prescribed, sessions_partial, final, timezone, programs_json, "
        "computed_utc, days_json, (SELECT count(*) FROM adherence_weeks o WHERE o.patient_id = a.patient_id AND "
        "o.week_start = a.week_start AND o.superseded_utc IS NOT NULL), uuid FROM adherence_weeks a "
        "WHERE patient_id = ? "
        f"AND superseded_utc IS {'NOT ' if superseded else ''}NULL ORDER BY week_start, computed_utc",
        (patient_id,)).fetchall()
    return [StoredWeek(date.fromisoformat(r[0]), r[1], r[2], r[3], bool(r[4]), r[5],
                       tuple(p["uuid"] for p in json.loads(r[6])), r[7], r[9] > 0, json.loads(r[8]), True, r[10])
            for r in rows]


def plan_for_today(db, patient_id: int, now_utc: datetime | None = None) -> TodaysPlan | None:
    """Today's plan of the patient (None when no program was ever set)."""
    zone_name = patient_timezone(db, patient_id)
    progs = programs(db, patient_id)
    if zone_name is None or not progs:
        return None
    return todays_plan(progs, session_records(db, patient_id), zone_name, today(zone_name, now_utc))


def patient_adherence(db, patient_name: str, now_utc: datetime | None = None) -> tuple[list[StoredWeek],
                                                                                    Program | None]:
    """(the patient's weekly adherence, refreshed and stored; the program in force today or None): what
    ``history``, the report and the progress view show. ``ValueError`` for an unknown patient."""
    pid = db.patient_id(patient_name)
    if pid is None:
        raise ValueError(f"no patient named {patient_name!r}")
    plan = plan_for_today(db, pid, now_utc)
    return weeks_to_show(db, pid, now_utc), None if plan is None else plan.program


def weeks_to_show(db, patient_id: int, now_utc: datetime | None = None) -> list[StoredWeek]:
    """:func:`refresh_adherence`, or the figures computed only (``stored`` False) when the database cannot
    be written: a full or failing disk must not keep anyone from reading (``docs/storage.md``, "Faults")."""
    try:
        return refresh_adherence(db, patient_id, now_utc)
    except StorageError:
        return computed_weeks(db, patient_id, now_utc)


def format_rate(rate: float | None) -> str:
    """Adherence as a percentage for people, ``-`` when nothing was prescribed."""
    return "-" if rate is None or not math.isfinite(rate) else f"{100 * rate:.0f} %"
