"""The program's targets beside what the hand did: for each exercise with a target, its sessions of the last
7 days of the patient's calendar (since the program's start, when that is later), the successful
repetitions of those with a movement and the mean Total Active Motion of the four fingers
(:mod:`assessment.summaries`, the figures of ``history`` and the report).

Every session of the exercise counts here, partial ones too: a target is about how the hand moves, the dose
is adherence's business (:mod:`assessment.programs.counting`). Sessions of the unaffected hand do not.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from datetime import date, timedelta

import numpy as np

from assessment.programs.calendar import local_date
from assessment.programs.model import Program
from assessment.translations import number, translate

WINDOW_DAYS = 7


@dataclass(frozen=True)
class TargetCheck:
    """One exercise's figures over ``first``-``last`` (local dates) beside its targets.

    Attributes
    ----------
    sessions : sessions of the exercise in those days.
    successes, attempts : successful repetitions of those with a movement detected.
    tam_rad : mean over the sessions of the four fingers' mean TAM, rad (None: none measured).
    tam_estimated : at least one of those TAMs is an estimate.
    """

    protocol: str
    title: str
    first: date
    last: date
    sessions: int
    successes: int
    attempts: int
    tam_rad: float | None
    tam_estimated: bool
    target_success_rate: float | None
    target_tam_rad: float | None

    def text(self, day=date.isoformat) -> str:
        """``"Fist clench, 2026-12-09 to 2026-12-15 (4 sessions): success 18 of 25 (72 %), target 80 %; ..."``,
        in the current language (:func:`assessment.translations.translate`, context ``programs``; English for the
        command line); ``day`` writes a date (ISO 8601 unless told: the window passes its locale's short date)."""
        head = translate("programs", "{exercise}, {first} to {last}").format(
            exercise=translate("protocols", self.title), first=day(self.first), last=day(self.last))
        if not self.sessions:
            return translate("programs", "{head}: no session, nothing to compare with the targets").format(head=head)
        parts = []
        if self.target_success_rate is not None:
            rate = number(f"{100 * self.successes / self.attempts:.0f} %") if self.attempts else "-"
            parts.append(translate("programs", "success {ok} of {n} repetitions with a movement ({rate}), target "
                                               "{target} %").format(ok=self.successes, n=self.attempts, rate=rate,
                                                                    target=f"{100 * self.target_success_rate:.0f}"))
        if self.target_tam_rad is not None:
            target = f"{math.degrees(self.target_tam_rad):.0f}"
            if self.tam_rad is None:
                words = translate("programs", "mean TAM not measured, target {target} deg").format(target=target)
            elif self.tam_estimated:
                words = translate("programs", "mean TAM about {tam} deg (estimated), target {target} deg").format(
                    tam=f"{math.degrees(self.tam_rad):.0f}", target=target)
            else:
                words = translate("programs", "mean TAM {tam} deg, target {target} deg").format(
                    tam=f"{math.degrees(self.tam_rad):.0f}", target=target)
            parts.append(words)
        sessions = translate("programs", "{head} ({n} session(s))").format(head=head, n=self.sessions)
        return sessions + ": " + "; ".join(parts)

    def to_dict(self) -> dict:
        return {"protocol": self.protocol, "first": self.first.isoformat(), "last": self.last.isoformat(),
                "sessions": self.sessions, "successes": self.successes, "attempts": self.attempts,
                "tam_rad": self.tam_rad, "tam_estimated": self.tam_estimated,
                "target_success_rate": self.target_success_rate, "target_tam_rad": self.target_tam_rad}


def target_checks(db, patient_id: int, program: Program, zone_name: str, today: date) -> list[TargetCheck]:
    """A :class:`TargetCheck` for each exercise of ``program`` with a target, over the last 7 days (from the
    program's start when it began later: sessions before it were not asked for by it)."""
    from assessment.summaries import session_summary

    first = max(today - timedelta(days=WINDOW_DAYS - 1), program.start)
    sessions = [s for s in db.sessions(patient_id) if s.status != "recording" and s.hand_role != "unaffected"
                and first <= local_date(s.started_utc, zone_name) <= today]
    out = []
    for e in program.exercises:
        if e.target_tam_rad is None and e.target_success_rate is None:
            continue
        summaries = [session_summary(db, s) for s in sessions if s.protocol == e.protocol]
        tams = [(np.mean([f.tam.value for f in s.fingers.values()]), any(f.tam.estimated for f in s.fingers.values()))
                for s in summaries if s.fingers]
        out.append(TargetCheck(
            e.protocol, e.title(), first, today, len(summaries), sum(s.success.successes for s in summaries),
            sum(s.success.attempts for s in summaries), float(np.mean([t for t, _ in tams])) if tams else None,
            any(est for _, est in tams), e.target_success_rate, e.target_tam_rad))
    return out
