"""What the recogniser looks at in one repetition: the held posture, relative to the hand's own rest.

A repetition (as the protocol runner segmented it, :class:`~assessment.metrics.RepetitionResult`) gives
two postures, each the per-joint median of the joint angles over a window (the median ignores tremor,
a spike or a few frames of a corrective stroke):

- the **rest** posture: the ``PRE_CUE_S`` (0.5 s) before the "go" cue, the hand relaxed;
- the **hold** posture: the hold the runner found, from the end of the movement to the start of the
  release (to the cued release when it found none), when that hold lasts at least :data:`MIN_HOLD_S`.
  Otherwise (no movement detected: the patient did not move, the gesture asked for is rest, or the
  movement was too small for the runner's finger-flexion detector, as a weak pinch or a thumb-only
  change; or the release came at once) the :data:`MIN_HOLD_S` window in which the hand is furthest
  from its rest posture (mean Euclidean distance over the 20 joints), searched from the cue to
  :data:`SEARCH_AFTER_RELEASE_S` after the cued release.

The features (:func:`gesture_features`, 40 numbers, radians) are the hold posture minus the rest
posture (what the hand did: the same direction whatever its own rest, its flexion bias or its size) and
the hold posture minus the calibration reference pose (where the hand went: rest and open hand start
from the same place but end in different ones). Both are angles, so a hand's size does not enter.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from assessment.metrics import RepetitionResult
from assessment.protocols.definitions import Protocol
from assessment.protocols.runner import PRE_CUE_S
from glove.hand_model.joints import JOINT_NAMES

MIN_HOLD_S = 0.5  # shortest hold of the runner's used as it is, and the length of the searched window, s
SEARCH_AFTER_RELEASE_S = 0.5  # the searched window may end this long after the cued release, s
N_FEATURES = 2 * len(JOINT_NAMES)
FEATURE_NAMES: tuple[str, ...] = tuple(f"{j}_from_rest" for j in JOINT_NAMES) + tuple(
    f"{j}_from_reference" for j in JOINT_NAMES)


@dataclass(frozen=True)
class RepetitionPostures:
    """The postures of one repetition, ``(20,)`` rad each, and where they came from.

    ``hold_window_s`` is ``(start, end)`` s; ``window`` says which rule chose it: ``hold`` (the runner's) or
    ``displaced`` (the searched window).
    """

    rest_rad: np.ndarray
    hold_rad: np.ndarray
    hold_window_s: tuple[float, float]
    window: str


def runner_hold_s(result: RepetitionResult, protocol: Protocol) -> tuple[float, float] | None:
    """The hold the runner found, ``(start, end)`` s, if it lasts at least :data:`MIN_HOLD_S`; else None."""
    if not (result.detected and np.isfinite(result.movement_end_s)):
        return None
    tm = protocol.timing
    end = result.release_s if np.isfinite(result.release_s) else result.cue_s + tm.move_s + tm.hold_s
    if end - result.movement_end_s < MIN_HOLD_S:
        return None
    return float(result.movement_end_s), float(end)


def most_displaced_window_s(t_s: np.ndarray, angles_rad: np.ndarray, rest_rad: np.ndarray, cue_s: float,
                            protocol: Protocol) -> tuple[float, float]:
    """The :data:`MIN_HOLD_S` window where the hand is furthest from ``rest_rad`` after the cue, ``(start, end)`` s."""
    tm = protocol.timing
    sel = (t_s >= cue_s) & (t_s < cue_s + tm.move_s + tm.hold_s + SEARCH_AFTER_RELEASE_S)
    t, a = t_s[sel], angles_rad[sel]
    if t.size < 2:
        return float(cue_s + tm.move_s), float(cue_s + tm.move_s + tm.hold_s)
    dist = np.linalg.norm(np.nan_to_num(a - rest_rad), axis=1)
    n = max(1, min(t.size, int(round(MIN_HOLD_S / np.median(np.diff(t))))))
    mean = np.convolve(dist, np.ones(n) / n, mode="valid")
    i = int(np.argmax(mean))
    return float(t[i]), float(t[i + n - 1] + 1e-9)


def _median(t: np.ndarray, a: np.ndarray, lo: float, hi: float) -> np.ndarray:
    sel = (t >= lo) & (t < hi)
    if not sel.any():  # a window between two samples: the nearest sample
        sel = np.zeros(t.size, dtype=bool)
        sel[int(np.argmin(np.abs(t - 0.5 * (lo + hi))))] = True
    return np.nanmedian(a[sel], axis=0)


def repetition_postures(t_s: np.ndarray, angles_rad: np.ndarray, result: RepetitionResult,
                        protocol: Protocol) -> RepetitionPostures:
    """Rest and hold postures of one repetition from its samples ``t_s`` (N,) s, ``angles_rad`` (N, 20) rad.

    The samples must cover the repetition's window (from ``PRE_CUE_S`` before its cue to its end).
    """
    t = np.asarray(t_s, dtype=float)
    a = np.asarray(angles_rad, dtype=float)
    if a.shape != (t.size, len(JOINT_NAMES)):
        raise ValueError(f"angles must be (N, {len(JOINT_NAMES)}) in JOINT_NAMES order, got {a.shape}")
    if t.size == 0 or t[0] > result.cue_s or t[-1] < result.cue_s:
        raise ValueError(f"the samples do not cover the cue of repetition {result.index} at {result.cue_s:.2f} s")
    rest = _median(t, a, result.cue_s - PRE_CUE_S, result.cue_s)
    window, rule = runner_hold_s(result, protocol), "hold"
    if window is None:
        window, rule = most_displaced_window_s(t, a, rest, result.cue_s, protocol), "displaced"
    return RepetitionPostures(rest_rad=rest, hold_rad=_median(t, a, *window), hold_window_s=window, window=rule)


def gesture_features(postures: RepetitionPostures, reference_rad: np.ndarray | None = None) -> np.ndarray:
    """``(40,)`` features: hold minus rest, then hold minus the calibration reference (zeros when None)."""
    ref = np.zeros(len(JOINT_NAMES)) if reference_rad is None else np.asarray(reference_rad, dtype=float)
    return np.concatenate((postures.hold_rad - postures.rest_rad, postures.hold_rad - ref))
