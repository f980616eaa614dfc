"""A home program as a therapist prescribes it: exercises (protocols) with repetitions and sets, sessions per
day, days per week, start and end dates, optional targets and notes.

Plain frozen objects, checked on construction with plain messages; dates are the patient's local calendar
dates (:mod:`assessment.programs.calendar`). A program is identified by a random ``uuid`` that travels with
it to and from a clinic server, and carries ``updated_utc``: the newer copy of the same uuid wins
(:func:`assessment.storage.programs.save_program`).
"""

from __future__ import annotations

import math
import uuid as uuid_module
from dataclasses import dataclass, field
from datetime import date

from assessment.translations import QT_TRANSLATE_NOOP

REPETITIONS_RANGE = (1, 100)
"""Repetitions of one set (the schema checks the same range)."""
SETS_RANGE = (1, 10)
PER_DAY_RANGE = (1, 6)
"""Sessions a day: more than six guided sessions of one exercise a day is not a home program."""
DAYS_PER_WEEK_RANGE = (1, 7)
MAX_SESSION_REPS = 100
"""Repetitions × sets of one session at most: the most the window's exercise page runs in one session (its
sets and repetitions boxes allow it), so that every program can be done from the window; 100 fist clenches
take about 18 minutes with their rests, the long end of a home session."""
TAM_TARGET_RANGE_DEG = (1.0, 1100.0)
"""A target Total Active Motion per finger, degrees (a finger's TAM norm is about 260 deg; 1100 leaves room
for the thumb and any norm)."""
ORIGINS = ("home", "clinic")


def _whole(value, what: str, bounds: tuple[int, int]) -> int:
    lo, hi = bounds
    if isinstance(value, bool) or not isinstance(value, int) or not lo <= value <= hi:
        raise ValueError(f"{what} must be a whole number from {lo} to {hi}, got {value!r}")
    return value


@dataclass(frozen=True)
class Exercise:
    """One prescribed exercise.

    Attributes
    ----------
    protocol : a protocol name (:func:`assessment.protocols.protocol_names`).
    repetitions, sets : a session of this exercise asks for ``sets`` × ``repetitions`` repetitions.
    target_tam_rad : optional target mean Total Active Motion of the four fingers, rad (None: no target).
    target_success_rate : optional target share of successful repetitions, 0-1 (None: no target).
    """

    protocol: str
    repetitions: int
    sets: int = 1
    target_tam_rad: float | None = None
    target_success_rate: float | None = None

    def __post_init__(self):
        from assessment.protocols import protocol_names

        if self.protocol not in protocol_names():
            raise ValueError(f"unknown exercise {self.protocol!r}; known: {', '.join(protocol_names())}")
        _whole(self.repetitions, "repetitions", REPETITIONS_RANGE)
        _whole(self.sets, "sets", SETS_RANGE)
        if self.required_repetitions > MAX_SESSION_REPS:
            # Marked (context "programs"): the program editor shows it translated (translate_message).
            raise ValueError(QT_TRANSLATE_NOOP("programs", "{sets} sets of {repetitions} make {n} repetitions in one "
                                                           "session; at most {most} (the most one session runs in the "
                                                           "window): prescribe more sessions a day instead").format(
                sets=self.sets, repetitions=self.repetitions, n=self.required_repetitions, most=MAX_SESSION_REPS))
        if self.target_tam_rad is not None:
            lo, hi = (math.radians(x) for x in TAM_TARGET_RANGE_DEG)
            if not (isinstance(self.target_tam_rad, (int, float)) and lo <= self.target_tam_rad <= hi):
                raise ValueError(f"a TAM target must be {TAM_TARGET_RANGE_DEG[0]:g}-{TAM_TARGET_RANGE_DEG[1]:g} deg")
        if self.target_success_rate is not None and not (
                isinstance(self.target_success_rate, (int, float)) and 0.0 <= self.target_success_rate <= 1.0):
            raise ValueError("a success-rate target must be from 0 to 100 %")

    @property
    def required_repetitions(self) -> int:
        """Repetitions with a movement a session must hold to count (``docs/programs.md``)."""
        return self.sets * self.repetitions

    def title(self) -> str:
        """The exercise's title as the patient reads it, e.g. "Fist clench"."""
        from assessment.protocols import load_protocol

        return load_protocol(self.protocol).title

    def dose(self) -> str:
        """``"2 x 10"`` (sets x repetitions), or ``"10"`` for one set."""
        return f"{self.sets} x {self.repetitions}" if self.sets > 1 else f"{self.repetitions}"


@dataclass(frozen=True)
class Program:
    """A patient's home program.

    Attributes
    ----------
    exercises : at least one, each protocol once.
    sessions_per_day : sessions of each exercise a day.
    days_per_week : days a week with sessions (the patient chooses which).
    start, end : first and last day (local calendar); ``end`` None: until replaced.
    notes, author : free text for the patient; who set it.
    uuid, updated_utc : identity and version for the clinic's copy (a new random uuid by default).
    origin : where it was set (``home`` or ``clinic``).
    created_utc, withdrawn_utc : when it was set; when it was withdrawn (None: in use).
    """

    exercises: tuple[Exercise, ...]
    sessions_per_day: int
    days_per_week: int
    start: date
    end: date | None = None
    notes: str = ""
    author: str = ""
    uuid: str = field(default_factory=lambda: str(uuid_module.uuid4()))
    origin: str = "home"
    created_utc: str = ""
    updated_utc: str = ""
    withdrawn_utc: str | None = None

    def __post_init__(self):
        object.__setattr__(self, "exercises", tuple(self.exercises))
        if not self.exercises:
            raise ValueError(QT_TRANSLATE_NOOP("programs", "a program needs at least one exercise"))
        names = [e.protocol for e in self.exercises]
        if len(set(names)) != len(names):
            raise ValueError("each exercise appears once in a program (give it more sets or sessions instead)")
        _whole(self.sessions_per_day, "sessions per day", PER_DAY_RANGE)
        _whole(self.days_per_week, "days per week", DAYS_PER_WEEK_RANGE)
        if self.end is not None and self.end < self.start:
            raise ValueError(QT_TRANSLATE_NOOP("programs", "the program ends ({end}) before it starts "
                                                           "({start})").format(end=self.end, start=self.start))
        if self.origin not in ORIGINS:
            raise ValueError(f"unknown program origin {self.origin!r}")
        uuid_module.UUID(self.uuid)  # ValueError for anything but a UUID

    def in_force_on(self, day: date) -> bool:
        """Whether ``day`` lies between its start and its end (replacement by a newer program aside)."""
        return self.withdrawn_utc is None and self.start <= day and (self.end is None or day <= self.end)

    def exercise(self, protocol: str) -> Exercise | None:
        return next((e for e in self.exercises if e.protocol == protocol), None)

    @classmethod
    def from_dict(cls, d: dict) -> "Program":
        """The program of :meth:`to_dict` (e.g. sent down by a clinic), checked like any other: ``ValueError``
        with a plain message for anything missing or out of range."""
        try:
            exercises = tuple(Exercise(e["protocol"], e["repetitions"], e.get("sets", 1), e.get("target_tam_rad"),
                                       e.get("target_success_rate")) for e in d["exercises"])
            return cls(exercises=exercises, sessions_per_day=d["sessions_per_day"], days_per_week=d["days_per_week"],
                       start=date.fromisoformat(d["start"]),
                       end=None if d.get("end") is None else date.fromisoformat(d["end"]),
                       notes=d.get("notes", ""), author=d.get("author", ""), uuid=d["uuid"],
                       origin=d.get("origin", "home"), created_utc=d.get("created_utc", ""),
                       updated_utc=d.get("updated_utc", ""), withdrawn_utc=d.get("withdrawn_utc"))
        except (KeyError, TypeError, AttributeError) as exc:
            raise ValueError(f"not a program: missing or malformed {exc}") from None

    def to_dict(self) -> dict:
        """JSON-able: dates ISO, TAM targets in rad (SI), as ``program show --json`` prints it."""
        return {
            "uuid": self.uuid, "start": self.start.isoformat(),
            "end": None if self.end is None else self.end.isoformat(),
            "sessions_per_day": self.sessions_per_day, "days_per_week": self.days_per_week, "notes": self.notes,
            "author": self.author, "origin": self.origin, "created_utc": self.created_utc,
            "updated_utc": self.updated_utc, "withdrawn_utc": self.withdrawn_utc,
            "exercises": [{"protocol": e.protocol, "repetitions": e.repetitions, "sets": e.sets,
                           "target_tam_rad": e.target_tam_rad, "target_success_rate": e.target_success_rate}
                          for e in self.exercises],
        }
