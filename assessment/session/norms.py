"""The patient's own norm: the unaffected hand's most recent good session.

ASSH recommends the patient's own unaffected finger as the TAM norm. A session of the affected hand is
measured against the **most recent good session of the unaffected hand started before it**:

- of the same patient, with ``hand_role`` ``unaffected`` on the other side than the session's;
- complete, with no data-quality warning (:func:`assessment.summaries.quality_warnings`: no frames lost,
  no reconnection, no more than a second of magnetic disturbance);
- with at least one finger whose TAM can be a norm (graded: the protocol asked for full flexion and full
  extension, e.g. ``range_of_motion``; its SD at most
  :data:`~assessment.metrics.range_of_motion.NORM_MAX_TAM_SD_RAD`).

Its TAMs (:func:`~assessment.metrics.range_of_motion.unaffected_hand_norms`) and its measured joint ranges
(:func:`~assessment.metrics.norms.unaffected_joint_norms`) are the norms; every other finger or joint keeps the
published norm. "Before it" keeps a stored session's figures what they were when it was measured: a later
session of the unaffected hand changes the norm of later sessions only. Sessions of the unaffected hand, and
of a patient whose affected side was never recorded, use the published norms.

The norm a session used is stored with it (its ``norms`` event,
:meth:`assessment.metrics.norms.PatientNorms.to_event`), so the history, the report and the progress view say
which norm they use without choosing again.
"""

from __future__ import annotations

from assessment.metrics.norms import PatientNorms, unaffected_joint_norms
from assessment.metrics.range_of_motion import FingerTAM, unaffected_hand_norms
from assessment.session.sides import SIDES, other_side


def _tam_of(summary) -> dict[str, FingerTAM]:
    """The stored TAMs of a summarised session as :class:`FingerTAM` (what the norm rule reads)."""
    out = {}
    for f, s in summary.fingers.items():
        sd = float("nan") if s.tam.sd is None else float(s.tam.sd)
        out[f] = FingerTAM(finger=f, flexion_rad=float("nan"), extension_deficit_rad=float("nan"),
                           tam_rad=float(s.tam.value), percent_of_normal=float(s.percent_of_normal), grade=s.grade,
                           sd_rad=sd, estimated=bool(s.tam.estimated), graded=s.graded is True)
    return out


def norms_from_session(summary, side: str) -> PatientNorms:
    """The norms a summarised session of the unaffected hand ``side`` gives (maybe none)."""
    sid = int(summary.session_id)
    tam = unaffected_hand_norms(_tam_of(summary), sid, side)
    source = f"the unaffected {side} hand, session {sid}"
    joints = unaffected_joint_norms({j: s.arom.value for j, s in summary.joints.items()},
                                    {j: s.arom.estimated for j, s in summary.joints.items()}, source)
    return PatientNorms(sid, side, tam, joints)


def patient_norms(db, patient_id: int, side: str, role: str, before_utc: str | None = None) -> PatientNorms:
    """The norms for a session of ``patient_id``'s hand ``side`` in role ``role`` (see the module docstring).

    ``before_utc``: only sessions started before this ISO time count (the session's own start); None: all.
    """
    from assessment.summaries import session_summary

    if role != "affected" or side not in SIDES:
        return PatientNorms()
    other = other_side(side)
    candidates = [s for s in db.sessions(patient_id)
                  if s.hand == other and s.hand_role == "unaffected" and s.status == "complete"
                  and (before_utc is None or s.started_utc < before_utc)]
    for info in reversed(candidates):  # newest first
        summary = session_summary(db, info)
        if summary.quality.warnings:
            continue
        norms = norms_from_session(summary, other)
        if norms.tam:
            return norms
    return PatientNorms()


__all__ = ["norms_from_session", "patient_norms"]
