"""What a guided session reports: a repetition as the terminal and the ``--json`` object show it, a
repetition as the window shows it, and the session-level metrics it stores (SI units; ``nan`` -> None)."""

from __future__ import annotations

import numpy as np

from assessment.storage import Database


def num(x, digits: int | None = None):
    """``x`` as a float (rounded to ``digits``), None when it is not finite."""
    x = float(x)
    if not np.isfinite(x):
        return None
    return round(x, digits) if digits is not None else x


def repetition_row(result, recognition) -> dict:
    """A repetition of the ``--json`` object: cued and recognised gesture, confidence, metrics."""
    return {
        "index": int(result.index), "cued": result.gesture, "recognised": recognition.label,
        "best_guess": recognition.gesture, "confidence": num(recognition.confidence, 4),
        "agrees": bool(recognition.gesture == result.gesture and not recognition.unsure),
        "detected": bool(result.detected), "success": bool(result.success),
        "outcome": result.outcome, "failure_reason": str(result.failure_reason),
        "metrics": {name: num(v, 4) for name, (v, _unit) in result.metrics().items()},
        "metric_sd": {name: num(sd, 4) for name, (sd, _est) in result.uncertainty().items()},
        "estimated": list(result.estimated_metrics),
    }


def repetition_summary(result) -> dict:
    """The figures of a repetition the window shows."""
    return {
        "index": int(result.index), "gesture": result.gesture, "detected": bool(result.detected),
        "success": bool(result.success), "outcome": result.outcome, "failure_reason": str(result.failure_reason),
        "reaction_time_s": num(result.reaction_time_s), "movement_time_s": num(result.movement_time_s),
        "peak_speed_rad_s": num(result.peak_speed_rad_s), "sparc": num(result.sparc), "hold_s": num(result.hold_s),
        "attainment": num(result.attainment), "attainment_sd": num(result.attainment_sd),
        "attainment_estimated": "attainment" in result.estimated_metrics,
    }


def _sd(x) -> float | None:
    return None if x is None or not np.isfinite(x) else float(x)


def store_session_metrics(db: Database, session_id: int, finished, agreement: float | None) -> None:
    """The session-level metrics of a finished protocol: TAM per finger and its percent of the norm (with the
    SD and whether it is an estimate), AROM per joint (likewise), the success rate, the share of repetitions
    recognised as cued. Which norm a TAM was taken against and whether it is graded travel in the stored
    ``finished`` event."""
    for finger, tam in finished.tam.items():
        if np.isfinite(tam.tam_rad):
            sd = _sd(tam.sd_rad)
            db.add_metric(session_id, "tam_rad", tam.tam_rad, "rad", subject=finger, sd=sd, estimated=tam.estimated)
            pct_sd = None if sd is None or not tam.norm_rad > 0 else 100.0 * sd / float(tam.norm_rad)
            db.add_metric(session_id, "tam_percent_of_normal", tam.percent_of_normal, "%", subject=finger,
                          sd=pct_sd, estimated=tam.estimated)
    for joint, arom in finished.arom_rad.items():
        if np.isfinite(arom):
            db.add_metric(session_id, "arom_rad", arom, "rad", subject=joint, sd=_sd(finished.arom_sd_rad.get(joint)),
                          estimated=finished.arom_estimated.get(joint))
    if finished.success is not None and finished.success.n:
        db.add_metric(session_id, "success_rate", finished.success.rate, "1")
    if agreement is not None:
        db.add_metric(session_id, "recognition_agreement", agreement, "1")
