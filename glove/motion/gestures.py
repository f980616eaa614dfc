"""Protocol gestures, the calibration reference pose and the rest posture (``resources/gestures.json``).

Postures are the intended postures of a healthy hand, in radians, :data:`glove.hand_model.joints.JOINT_NAMES` order;
wrist postures are ``(flexion, radial deviation)`` in radians. What an impaired hand actually reaches is
decided by :mod:`glove.motion.impairment`.
"""

from __future__ import annotations

from functools import lru_cache

import numpy as np

import resources
from glove.hand_model.hand import joint_limits_rad
from glove.hand_model.joints import JOINT_NAMES

GESTURES: tuple[str, ...] = ("rest", "index_point", "fist_clench", "open_hand", "pinch", "thumbs_up")

# Labels a sample can carry besides a gesture name.
REFERENCE_LABEL = "reference"
REST_LABEL = "rest"

# How far every planned posture stays inside the active joint limits. Tremor and posture drift are bounded
# below this together (see glove.motion.impairment), so a motion never leaves the limits.
LIMIT_MARGIN_RAD = float(np.radians(4.0))


def _posture(joints_deg: dict, what: str) -> np.ndarray:
    missing = [n for n in JOINT_NAMES if n not in joints_deg]
    extra = [n for n in joints_deg if n not in JOINT_NAMES]
    if missing or extra:
        raise ValueError(f"gestures.json {what}: missing joints {missing}, unknown joints {extra}")
    return np.radians(np.array([joints_deg[n] for n in JOINT_NAMES], dtype=float))


@lru_cache(maxsize=1)
def _data() -> dict:
    """Parsed and checked ``gestures.json``: ``{name: (joints (20,), wrist (2,))}`` plus the rest bias."""
    raw = resources.load_json("gestures.json")
    out: dict = {}
    out["reference"] = (_posture(raw["reference_pose"]["joints_deg"], "reference_pose"),
                        np.radians(np.asarray(raw["reference_pose"]["wrist_deg"], dtype=float)))
    rest = raw["rest_posture"]
    out["rest"] = (_posture(rest["joints_deg"], "rest_posture"), np.radians(np.asarray(rest["wrist_deg"], float)))
    out["rest_bias"] = (_posture(rest["flexion_bias_deg"], "rest_posture.flexion_bias_deg"),
                        np.radians(np.asarray(rest["wrist_flexion_bias_deg"], dtype=float)))
    gestures = {}
    for name in GESTURES:
        g = raw["gestures"][name]
        if g.get("same_as") == "rest_posture":
            gestures[name] = out["rest"]
        else:
            gestures[name] = (_posture(g["joints_deg"], name), np.radians(np.asarray(g["wrist_deg"], dtype=float)))
    out["gestures"] = gestures
    lim = joint_limits_rad()
    lo, hi = lim[:, 0] + LIMIT_MARGIN_RAD, lim[:, 1] - LIMIT_MARGIN_RAD
    checked = {"reference_pose": out["reference"][0], "rest_posture": out["rest"][0],
               "impaired rest_posture": out["rest"][0] + out["rest_bias"][0],
               **{k: v[0] for k, v in gestures.items()}}
    for what, p in checked.items():
        bad = [JOINT_NAMES[i] for i in np.flatnonzero((p < lo - 1e-12) | (p > hi + 1e-12))]
        if bad:
            raise ValueError(f"gestures.json {what}: {bad} closer than 4 degrees to the joint limits")
    return out


def _check_gesture(gesture: str) -> None:
    if gesture not in GESTURES:
        raise ValueError(f"unknown gesture {gesture!r}; known: {', '.join(GESTURES)}")


def reference_pose_rad() -> np.ndarray:
    """``(20,)`` calibration reference pose (hand flat on the table, natural extension: all joints 0), rad."""
    return _data()["reference"][0].copy()


def reference_wrist_rad() -> np.ndarray:
    """``(2,)`` wrist (flexion, radial deviation) in the reference pose, rad."""
    return _data()["reference"][1].copy()


def _check_impairment(impairment: float) -> float:
    impairment = float(impairment)
    if not 0.0 <= impairment <= 1.0:
        raise ValueError(f"impairment must be in [0, 1], got {impairment}")
    return impairment


def rest_posture_rad(impairment: float = 0.0) -> np.ndarray:
    """``(20,)`` natural rest posture (slight flexion), rad, with the flexion bias of an impaired hand.

    Parameters
    ----------
    impairment
        0 (healthy) to 1 (severe); the spastic-like flexion bias of ``gestures.json`` is added in proportion.
    """
    impairment = _check_impairment(impairment)
    d = _data()
    return d["rest"][0] + impairment * d["rest_bias"][0]


def rest_wrist_rad(impairment: float = 0.0) -> np.ndarray:
    """``(2,)`` wrist (flexion, radial deviation) at rest, rad; impaired wrists rest more flexed."""
    impairment = _check_impairment(impairment)
    d = _data()
    return d["rest"][1] + impairment * d["rest_bias"][1]


def target_posture_rad(gesture: str) -> np.ndarray:
    """``(20,)`` posture a healthy hand aims at for ``gesture`` (one of :data:`GESTURES`), rad."""
    _check_gesture(gesture)
    return _data()["gestures"][gesture][0].copy()


def target_wrist_rad(gesture: str) -> np.ndarray:
    """``(2,)`` wrist (flexion, radial deviation) that accompanies ``gesture``, rad."""
    _check_gesture(gesture)
    return _data()["gestures"][gesture][1].copy()


def clip_to_limits(angles_rad: np.ndarray, margin_rad: float = LIMIT_MARGIN_RAD) -> np.ndarray:
    """Clip ``(..., 20)`` joint angles to the active limits shrunk by ``margin_rad`` on each side."""
    lim = joint_limits_rad()
    return np.clip(angles_rad, lim[:, 0] + margin_rad, lim[:, 1] - margin_rad)
