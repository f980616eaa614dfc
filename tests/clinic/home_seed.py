"""A home's session database with finished sessions of every kind of row the sync sends: frames, joint angles
with their SDs, repetitions, session and repetition metrics, events. Stored through the real
:class:`~assessment.storage.SessionRecorder` and :class:`~assessment.storage.Database` calls, as a session
stores them; the figures are deterministic from the seed, so a copy on the server can be compared byte for
byte."""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path

import numpy as np

from assessment.storage import Database, SessionRecorder
from glove.hand_model.joints import JOINT_NAMES
from glove.hardware.device import GloveInfo
from glove.hardware.layouts import layout_segments

PATIENT = "Ann Example"


@dataclass(frozen=True)
class Rep:
    """What :meth:`Database.add_repetition` reads of a repetition result."""

    index: int
    gesture: str
    cue_s: float
    onset_s: float
    peak_s: float
    release_s: float
    release_end_s: float
    success: bool
    outcome: str
    failure_reason: str

    def metrics(self) -> dict[str, tuple[float, str]]:
        return {"reaction_time_s": (self.onset_s - self.cue_s, "s"), "hold_s": (1.1, "s")}


def add_session(db: Database, patient_id: int, *, seconds: float = 6.0, seed: int = 0, frames: bool = True,
                layout: str = "reduced", status: str = "complete") -> int:
    """One finished session of ``seconds`` at 100 Hz; returns its id."""
    rng = np.random.default_rng(seed)
    glove = GloveInfo(f"HOME-{layout}", "test", layout, layout_segments(layout), 100.0)
    gid = db.register_glove(glove)
    sid = db.start_session(patient_id, glove, "fist_clench", source="sim://", glove_id=gid, hand="right",
                           hand_role="affected")
    rec = SessionRecorder(db, sid)
    n = int(seconds * 100)
    t = np.arange(n) / 100.0
    if frames:
        s = glove.n_imus
        raw = rng.integers(-3000, 3000, size=(3, n, s, 3)).astype(np.int16)
        rec.add_frames(np.arange(n, dtype=np.int64) * 10_000 + 5, np.arange(n, dtype=np.uint16), raw[0], raw[1],
                       raw[2], np.zeros((n, s), np.uint8))
    angles = 0.6 * (1 - np.cos(2 * np.pi * t[:, None] / 3.0)) * rng.uniform(0.5, 1.0, len(JOINT_NAMES))
    rec.add_angles(t, angles, np.full_like(angles, np.radians(3.0)))
    for k in range(max(1, int(seconds // 3))):
        ok = bool(rng.random() < 0.7)
        rep = Rep(k, "fist_clench", 3.0 * k, 3.0 * k + 0.4, 3.0 * k + 1.2, 3.0 * k + 2.0, 3.0 * k + 2.6, ok,
                  "success" if ok else "not_successful", "" if ok else "held the fist 0.4 s of the 1.0 s asked")
        rid = db.add_repetition(sid, rep)
        db.add_metric(sid, "recognition_confidence", 0.9, "1", subject="fist_clench", repetition_id=rid)
        rec.add_event(3.0 * k, "cue", {"text": "Make a fist", "index": k})
    for f in ("index", "middle", "ring", "little"):
        tam = float(np.radians(rng.uniform(150, 250)))
        db.add_metric(sid, "tam_rad", tam, "rad", subject=f, sd=float(np.radians(4.0)), estimated=False)
        db.add_metric(sid, "tam_percent_of_normal", 100 * tam / np.radians(260.0), "%", subject=f)
    for j in JOINT_NAMES:
        db.add_metric(sid, "arom_rad", float(np.radians(rng.uniform(20, 90))), "rad", subject=j,
                      sd=float(np.radians(3.0)), estimated=j.endswith("_dip_flex"))
    rec.add_event(seconds, "finished", {"complete": status == "complete"})
    rec.finish(status)
    return sid


def make_home(path: Path, n_sessions: int = 3, **kw) -> int:
    """A new database at ``path`` with the patient and ``n_sessions`` sessions; returns the patient id."""
    with Database.open(path) as db:
        pid = db.add_patient(PATIENT, affected_hand="right")
        for i in range(n_sessions):
            add_session(db, pid, seed=i, **kw)
    return pid
