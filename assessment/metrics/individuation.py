"""Finger individuation: how well the fingers that should stay put stay put while the others move.

After Häger-Ross & Schieber, "Quantifying the independence of human finger movements", J Neurosci
20:8542-8550, 2000, and its use after stroke by Lang & Schieber, "Differential impairment of individuated
finger movements in humans after damage to the motor cortex or the corticospinal tract", J Neurophysiol
90:1160-1170, 2003, and "Reduced muscle selectivity during individuated finger movements in humans after
damage to the motor cortex or corticospinal tract", J Neurophysiol 91:1722-1733, 2004. Their
individuation index compares the excursion of the non-instructed fingers with that of the instructed
one: 1 when only the instructed finger moves, 0 when all move together.

Here, for a gesture that moves some fingers (index point: middle, ring, little flex) while others must
stay (the index stays straight), with F_f(t) = θ_MCP + θ_PIP + θ_DIP the total flexion of finger f and t₀
the movement onset:

    E_moving = mean over moving fingers f of  max_t |F_f(t) - F_f(t₀)|
    e_still  = mean over still fingers g of   max_t (F_g(t) - F_g(t₀))⁺
    individuation = 1 - e_still / E_moving        (clipped to [0, 1])

Only flexion of a still finger counts against it (the enslaving pull of the flexing neighbours); a still
finger that extends a little while its neighbours close is doing what it was asked. The maxima are taken
from the onset to the start of the release, so the return to rest does not count.
"""

from __future__ import annotations

import numpy as np

from glove.hand_model.joints import FINGERS, JOINT_INDEX

_KINDS = ("mcp_flex", "pip_flex", "dip_flex")


def finger_flexion(angles_rad: np.ndarray, finger: str, joint_names=None) -> np.ndarray:
    """``(N,)`` total flexion F = MCP + PIP + DIP of ``finger``, rad, from angles ``(N, J)``."""
    index = JOINT_INDEX if joint_names is None else {n: i for i, n in enumerate(joint_names)}
    cols = [index[f"{finger}_{k}"] for k in _KINDS]
    return np.asarray(angles_rad, dtype=float)[:, cols].sum(axis=1)


def individuation_index(angles_rad: np.ndarray, moving: tuple[str, ...], still: tuple[str, ...],
                        joint_names=None) -> float:
    """Individuation (0-1) over a window ``angles_rad`` (N, J) rad that starts at the movement onset.

    Parameters
    ----------
    angles_rad
        Joint angles from the onset (first row) to the start of the release (last row), rad.
    moving, still
        Fingers the gesture moves, and fingers that should stay (names of :data:`glove.hand_model.joints.FINGERS`).
    joint_names
        Column names of ``angles_rad``; the 20 model joints when ``None``.

    Returns ``nan`` when the moving fingers did not move (no reference excursion).
    """
    bad = [f for f in (*moving, *still) if f not in FINGERS]
    if bad or not moving or not still or set(moving) & set(still):
        raise ValueError(f"moving and still must be disjoint, non-empty sets of {FINGERS}, got {moving}, {still}")
    a = np.asarray(angles_rad, dtype=float)
    if a.shape[0] < 2:
        return float("nan")
    big = np.mean([np.max(np.abs(finger_flexion(a, f, joint_names) - finger_flexion(a, f, joint_names)[0]))
                   for f in moving])
    if not big > np.radians(5.0):  # below 5° of total flexion the moving fingers did not really move
        return float("nan")
    small = np.mean([max(0.0, float(np.max(finger_flexion(a, g, joint_names) - finger_flexion(a, g, joint_names)[0])))
                     for g in still])
    return float(np.clip(1.0 - small / big, 0.0, 1.0))
