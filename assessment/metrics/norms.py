"""Published normal active ranges of the joints, to show beside a patient's active range of motion.

From ``resources/hand_model.json`` (``joint_norms_deg``, each with its source and page or table): the
average normal active range of a joint, as its extension end ``min`` and flexion end ``max`` (negative is
hyperextension), or only its arc where the source gives a total motion whose zero is not the model's (the
thumb's trapeziometacarpal joint, Cooney et al. 1981). A joint without a checked published norm (finger
abduction) has none, and its active range is shown without a normal. These are averages, not limits: the
model's joint limits (``joint_limits_deg``, :func:`glove.hand_model.hand.joint_limits_rad`) are wider.

Where the patient's unaffected hand has been measured, its ranges are that patient's own norm
(:func:`unaffected_joint_norms`; which session, :func:`assessment.session.norms.patient_norms`).
"""

from __future__ import annotations

from dataclasses import dataclass, field
from functools import lru_cache

import numpy as np

import resources
from assessment.metrics.range_of_motion import PUBLISHED_NORM, TamNorm
from assessment.translations import QT_TRANSLATE_NOOP
from glove.hand_model.joints import JOINT_NAMES


@dataclass(frozen=True)
class JointNorm:
    """Normal active range of one joint, rad: ends (``nan`` when only the arc is published) and arc."""

    joint: str
    min_rad: float
    max_rad: float
    arc_rad: float
    source: str


@lru_cache(maxsize=1)
def joint_norms() -> dict[str, JointNorm]:
    """``{joint: JointNorm}`` for the joints with a published norm (see the module docstring)."""
    raw = resources.load_json("hand_model.json")["joint_norms_deg"]
    out = {}
    for name in JOINT_NAMES:
        d = raw.get(name)
        if d is None:
            continue
        lo, hi = (np.nan if d[k] is None else float(d[k]) for k in ("min", "max"))
        out[name] = JointNorm(name, float(np.radians(lo)), float(np.radians(hi)), float(np.radians(d["arc"])),
                              str(d["source"]))
    return out


def unaffected_joint_norms(arom_rad: dict[str, float], estimated: dict[str, bool], source: str
                           ) -> dict[str, JointNorm]:
    """Normal active ranges from the patient's unaffected hand: ``{joint: JointNorm}`` (its arc only).

    ``arom_rad`` is each joint's active range measured on that hand (rad), ``estimated`` whether it is an
    estimate; ``source`` says where it comes from ("the unaffected right hand, session 12"). Only a range
    that was measured (not estimated) and is positive becomes a norm: a joint left out keeps its published
    norm (:func:`joint_norms`), so a DIP, which no layout measures, always does.
    """
    return {j: JointNorm(j, float("nan"), float("nan"), float(a), source) for j, a in arom_rad.items()
            if j in JOINT_NAMES and np.isfinite(a) and a > 0.0 and estimated.get(j) is False}


NORMS_EVENT = "norms"  # the stored event kind


@dataclass(frozen=True)
class PatientNorms:
    """The norms of one session: the unaffected hand's session (None: the published norms), its side,
    ``tam`` ``{finger: TamNorm}`` and ``joints`` ``{joint: JointNorm}`` where that hand gives one."""

    session_id: int | None = None
    side: str | None = None
    tam: dict[str, TamNorm] = field(default_factory=dict)
    joints: dict[str, JointNorm] = field(default_factory=dict)

    @property
    def source(self) -> str:
        """``"the unaffected right hand, session 12"`` or the published norm's words."""
        if self.session_id is None:
            return PUBLISHED_NORM.source
        # Whole per side (marked, context "norms"): "unaffected" agrees with the hand in other languages.
        words = {"left": QT_TRANSLATE_NOOP("norms", "the unaffected left hand, session {session}"),
                 "right": QT_TRANSLATE_NOOP("norms", "the unaffected right hand, session {session}")}
        return words.get(self.side, "the unaffected " + str(self.side) + " hand, session {session}").format(
            session=self.session_id)

    def to_event(self) -> dict:
        """The ``norms`` event's payload (SI units)."""
        return {"session_id": self.session_id, "side": self.side, "source": self.source,
                "tam": {f: {"norm_rad": n.norm_rad, "source": n.source} for f, n in self.tam.items()},
                "arom": {j: {"arc_rad": n.arc_rad, "source": n.source} for j, n in self.joints.items()}}

    @classmethod
    def from_event(cls, payload: dict) -> PatientNorms:
        """The norms a stored session used (a ``norms`` event's payload)."""
        tam = {f: TamNorm(float(d["norm_rad"]), str(d["source"])) for f, d in (payload.get("tam") or {}).items()}
        joints = {j: JointNorm(j, float("nan"), float("nan"), float(d["arc_rad"]), str(d["source"]))
                  for j, d in (payload.get("arom") or {}).items()}
        sid = payload.get("session_id")
        return cls(None if sid is None else int(sid), payload.get("side"), tam, joints)


def stored_norms(events) -> PatientNorms | None:
    """The norms a stored session used (its ``norms`` event), None for a session stored without one."""
    for _t, kind, payload in events:
        if kind == NORMS_EVENT:
            return PatientNorms.from_event(payload)
    return None


def norm_words(sources) -> str:
    """The norms a set of results used, in words: one source, or ``"mixed: ..."``."""
    found = sorted({str(s) for s in sources if s})
    if not found:
        return PUBLISHED_NORM.source
    return found[0] if len(found) == 1 else QT_TRANSLATE_NOOP("norms", "mixed: {sources}").format(
        sources=NORM_SEPARATOR.join(found))


#: The sources of a mixed norm (:func:`norm_words`) are joined with this.
NORM_SEPARATOR = "; "
