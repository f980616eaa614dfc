"""Whether a repetition succeeded, and the success rate over a session.

A repetition is judged by what the glove measured against the posture that was asked, with the conditions
below, all required. The gesture recogniser (:mod:`assessment.recognition`) judges separately which gesture the
hand made; its verdict is stored beside this one and does not enter it:

1. a movement started within ``max_reaction_s`` of the "go" cue (timing, :mod:`~assessment.metrics.timing`);
2. attainment >= ``min_attainment``: the fraction of the asked-for excursion that was reached,

       attainment = (θ_peak - θ_start) · (θ_target - θ_start) / |θ_target - θ_start|²

   over the joints the gesture uses (θ_start the posture at onset, θ_peak at the largest excursion,
   θ_target the gesture's posture): 1 when the target was reached, 0 when the hand did not move towards it,
   above 1 when it overshot;
3. the gesture was held for at least ``min_hold_s``;
4. for a gesture with fingers that must stay still (index point), when ``min_individuation`` > 0: the
   individuation index (:mod:`~assessment.metrics.individuation`) is at least that (if the still finger
   closed along with the others, the gesture made was not the one asked for).

Success rate = successes / repetitions, with the Wilson score interval (Wilson 1927, J Am Stat Assoc
22:209-212), which stays inside [0, 1] and is honest for the few repetitions of one session.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np


@dataclass(frozen=True)
class SuccessCriteria:
    """Thresholds of a successful repetition: seconds, and a fraction of the target excursion."""

    max_reaction_s: float = 3.0
    min_attainment: float = 0.5
    min_hold_s: float = 0.5
    min_individuation: float = 0.0  # 0: not a criterion


@dataclass(frozen=True)
class SuccessRate:
    """``successes`` of ``n``; ``rate`` and its 95 % Wilson interval ``low``-``high`` (fractions)."""

    successes: int
    n: int
    rate: float
    low: float
    high: float


def attainment(start_rad: np.ndarray, peak_rad: np.ndarray, target_rad: np.ndarray) -> float:
    """Fraction of the excursion from ``start_rad`` to ``target_rad`` (J,) that ``peak_rad`` (J,) covered."""
    d = np.asarray(target_rad, dtype=float) - np.asarray(start_rad, dtype=float)
    reached = np.asarray(peak_rad, dtype=float) - np.asarray(start_rad, dtype=float)
    norm2 = float(d @ d)
    if norm2 < np.radians(1.0) ** 2:
        raise ValueError("the target is the start posture: attainment is undefined")
    return float(reached @ d / norm2)


def is_success(reaction_s: float, attained: float, hold_s: float, criteria: SuccessCriteria = SuccessCriteria(),
               individuation: float = float("nan")) -> bool:
    """The conditions of the module docstring (``nan`` inputs fail; an undefined individuation does not count)."""
    indiv_ok = not (criteria.min_individuation > 0.0 and np.isfinite(individuation)
                    and individuation < criteria.min_individuation)
    return bool(np.isfinite(reaction_s) and 0.0 <= reaction_s <= criteria.max_reaction_s
                and np.isfinite(attained) and attained >= criteria.min_attainment
                and np.isfinite(hold_s) and hold_s >= criteria.min_hold_s and indiv_ok)


def success_rate(successes, z: float = 1.959964) -> SuccessRate:
    """Success rate of a sequence of booleans with its Wilson score interval (``z`` = 1.96 for 95 %)."""
    s = np.asarray(list(successes), dtype=bool)
    n = int(s.size)
    if n == 0:
        return SuccessRate(0, 0, float("nan"), float("nan"), float("nan"))
    k = int(s.sum())
    p = k / n
    denom = 1.0 + z * z / n
    centre = (p + z * z / (2 * n)) / denom
    half = z * np.sqrt(p * (1 - p) / n + z * z / (4 * n * n)) / denom
    return SuccessRate(k, n, p, float(max(0.0, centre - half)), float(min(1.0, centre + half)))
