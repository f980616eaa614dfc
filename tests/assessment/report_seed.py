"""A seeded database for the summaries, the report and the progress view: one patient, six sessions over five
weeks, with known figures (direct Database and SessionRecorder calls; the clock of the storage is set so
that the sessions fall on known dates).

- session 1 (week 0): as stored before schema v5: no SD, no outcome, no failure reason, no "finished" norm;
- sessions 2-6: outcomes (success, not successful with a reason, no movement), SDs and "estimated" flags
  (the reduced layout's DIPs and little finger), the norm each TAM was taken against, whether it is graded;
- session 4: incomplete, with lost frames, a reconnection and magnetic disturbance.
"""

from __future__ import annotations

from contextlib import contextmanager
from dataclasses import dataclass
from datetime import datetime, timedelta, timezone

import numpy as np

from assessment.storage import Database, SessionRecorder
from assessment.storage import database as storage_database
from glove.hand_model.joints import JOINT_NAMES
from glove.hardware.device import GloveInfo
from glove.hardware.layouts import layout_segments

PATIENT = "Seed Patient"
START = datetime(2026, 10, 5, 9, 30, tzinfo=timezone.utc)
DAYS = (0, 7, 14, 21, 28, 35)
LAYOUTS = ("reduced", "full", "reduced", "full", "reduced", "reduced")
# Per session, the outcome of each repetition: s success, n not successful, 0 no movement.
OUTCOMES = ("ssnn00", "sssnn0", "sssn", "ssnsss", "ssss", "ssss0s")  # 4 of 4: the interval ends at the rate
REASON = "did not hold the gesture: 0.4 s (at least 1.0 s)"  # as the recogniser writes it (a marked template)
TAM_PERCENT = {"index": (40, 50, 58, 66, 74, 82), "middle": (45, 52, 60, 68, 76, 84),
               "ring": (38, 46, 55, 63, 70, 78), "little": (30, 36, 44, 52, 60, 66)}
ESTIMATED_SD_DEG = 12.0  # of the estimated joints and the little finger's TAM on the reduced glove
MEASURED_SD_DEG = 2.0
UNAFFECTED_NORM = "the unaffected right hand, session 2"  # as PatientNorms.source writes it
REACTION_SD_S = 0.03
SPEED_SD_DEG_S = 30.0  # the reduced glove's peak speed: an estimate


def arom_deg(session: int, joint: str) -> float:
    return 20.0 + JOINT_NAMES.index(joint) + 4.0 * session


def session_date(session: int) -> datetime:
    return START + timedelta(days=DAYS[session])


@dataclass(frozen=True)
class SeedRepetition:
    """What :meth:`Database.add_repetition` reads of a repetition result."""

    index: int
    gesture: str
    cue_s: float
    onset_s: float
    peak_s: float
    release_s: float
    release_end_s: float
    success: bool
    reaction_time_s: float
    peak_speed_rad_s: float
    outcome: str | None = None
    failure_reason: str | None = None
    with_sd: bool = False  # the SDs of the timing (sessions 2-6): 30 ms, and 30 deg/s on the reduced glove
    reduced: bool = False

    def uncertainty(self) -> dict[str, tuple[float, bool]]:
        """What :meth:`RepetitionResult.uncertainty` gives: ``{metric: (sd, estimated)}``."""
        if not self.with_sd:
            return {}
        speed_sd = float(np.radians(SPEED_SD_DEG_S if self.reduced else 3.0))
        return {k: v for k, v in {"reaction_time_s": (REACTION_SD_S, False),
                                  "peak_speed_rad_s": (speed_sd, self.reduced)}.items()
                if k in self.metrics()}

    def metrics(self) -> dict[str, tuple[float, str]]:
        if self.outcome == "no_movement":
            return {}
        out = {"reaction_time_s": (self.reaction_time_s, "s"), "peak_speed_rad_s": (self.peak_speed_rad_s, "rad/s"),
               "hold_s": (1.2 if self.success else 0.4, "s")}
        return {k: v for k, v in out.items() if np.isfinite(v[0])}


@contextmanager
def storage_clock(when: datetime):
    """The storage's clock (``utc_now``) reads ``when``: the session is started and ended at that date."""
    real = storage_database.utc_now
    storage_database.utc_now = lambda: when.isoformat(timespec="milliseconds")
    try:
        yield
    finally:
        storage_database.utc_now = real


def reaction_s(session: int, rep: int) -> float:
    return 0.9 - 0.08 * session + 0.01 * rep


def seed(db_path, name: str = PATIENT) -> int:
    """Create the patient and the six sessions; returns the patient id."""
    with Database.open(db_path) as db:
        pid = db.add_patient(name, affected_hand="right")
        for s, (layout, outcomes) in enumerate(zip(LAYOUTS, OUTCOMES)):
            glove = GloveInfo(f"SEED-{layout}", "test", layout, layout_segments(layout), 100.0)
            v5 = s > 0
            with storage_clock(session_date(s)):
                gid = db.register_glove(glove)
                sid = db.start_session(pid, glove, "fist_clench", source="seed://", glove_id=gid)
                rec = SessionRecorder(db, sid)
                n = glove.n_imus
                seq = np.arange(200, dtype=np.uint16)
                if s == 3:
                    seq = np.concatenate([seq[:100], seq[100:] + 30]).astype(np.uint16)  # 30 frames lost
                    rec.note_reconnection()
                    rec.add_magnetic_disturbance(12.5)
                ts = np.arange(200, dtype=np.int64) * 10_000
                z = np.zeros((200, n, 3), np.int16)
                rec.add_frames(ts, seq, z, z, z, np.zeros((200, n), np.uint8))
                for k, o in enumerate(outcomes):
                    outcome = {"s": "success", "n": "not_successful", "0": "no_movement"}[o]
                    rep = SeedRepetition(
                        index=k, gesture="fist_clench", cue_s=5.0 + 6 * k, onset_s=5.0 + 6 * k + reaction_s(s, k),
                        peak_s=6.5 + 6 * k, release_s=8.0 + 6 * k, release_end_s=9.0 + 6 * k, success=o == "s",
                        reaction_time_s=reaction_s(s, k), peak_speed_rad_s=float(np.radians(150 + 10 * s)),
                        outcome=outcome if v5 else None, with_sd=v5, reduced=layout == "reduced",
                        failure_reason=(REASON if o == "n" else "no movement "
                                                                "detected" if o == "0" else "") if v5 else None)
                    if not v5 and o == "0":  # before v5 a repetition without movement was just not successful
                        rep = SeedRepetition(**{**rep.__dict__, "reaction_time_s": float("nan"),
                                                "peak_speed_rad_s": float("nan")})
                    rid = db.add_repetition(sid, rep)
                    db.add_metric(sid, "recognition_confidence", 0.9, "1", subject="fist_clench", repetition_id=rid)
                tam_events = {}
                for f, series in TAM_PERCENT.items():
                    pct = float(series[s])
                    est = v5 and layout == "reduced" and f == "little"
                    sd = float(np.radians(ESTIMATED_SD_DEG if est else MEASURED_SD_DEG)) if v5 else None
                    norm = float(np.radians(260.0))
                    tam = pct / 100.0 * norm
                    db.add_metric(sid, "tam_rad", tam, "rad", subject=f, sd=sd, estimated=est if v5 else None)
                    db.add_metric(sid, "tam_percent_of_normal", pct, "%", subject=f)
                    tam_events[f] = {"finger": f, "tam_rad": tam, "percent_of_normal": pct, "sd_rad": sd,
                                     "estimated": est, "graded": True, "norm_rad": norm,
                                     "norm_source": UNAFFECTED_NORM if s == 5 else "published norm (260 deg)"}
                for j in JOINT_NAMES:
                    est = v5 and (j.endswith("_dip_flex") or (layout == "reduced" and j.startswith("little")))
                    sd = float(np.radians(ESTIMATED_SD_DEG if est else MEASURED_SD_DEG)) if v5 else None
                    db.add_metric(sid, "arom_rad", float(np.radians(arom_deg(s, j))), "rad", subject=j, sd=sd,
                                  estimated=est if v5 else None)
                if v5:
                    rec.add_event(40.0, "finished", {"complete": s != 3, "tam": tam_events})
                rec.finish("incomplete" if s == 3 else "complete", "the glove stream ended before the protocol did"
                           if s == 3 else "")
    return pid
