"""How one number, ``impairment`` from 0 (healthy) to 1 (severe), changes a hand's movements after stroke.

Each effect is a linear blend between a healthy and a severely impaired value. The healthy values come from
the literature cited beside them; the severe ends are of the order reported after stroke but are a modelling
choice (no single study gives all of them for one patient).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from glove.hand_model.joints import FINGERS, JOINT_NAMES, indices

# Enslaving ("follower" row, "leader" column, order FINGERS): the fraction of a leader finger's commanded
# flexion that a follower finger makes along with it. Healthy: neighbours couple most, middle-ring most of
# all, the index least, giving individuation indices of about 0.85-0.95 (Häger-Ross & Schieber 2000,
# J Neurosci 20:8542-8550; force enslaving of the same pattern in Zatsiorsky, Li & Latash 2000, Exp Brain Res
# 131:187-195). After stroke individuation drops (indices down to about 0.5 in severe cases, Lang & Schieber
# 2003, J Neurophysiol 90:1160-1170; 2004, J Neurophysiol 91:1722-1733) and enslaving grows (Li et al. 2003,
# Clin Neurophysiol 114:1646-1655).
ENSLAVING_HEALTHY = np.array([
    [0.00, 0.08, 0.03, 0.01],
    [0.10, 0.00, 0.15, 0.04],
    [0.04, 0.18, 0.00, 0.14],
    [0.01, 0.05, 0.15, 0.00],
])
ENSLAVING_SEVERE = np.array([
    [0.00, 0.30, 0.12, 0.06],
    [0.30, 0.00, 0.35, 0.12],
    [0.12, 0.35, 0.00, 0.30],
    [0.06, 0.12, 0.30, 0.00],
])

_FLEX_KINDS = ("mcp_flex", "pip_flex", "dip_flex")
# (3 kinds, 4 fingers) column indices of the finger flexion joints the enslaving couples.
_FINGER_FLEX = np.array([indices([f"{f}_{k}" for f in FINGERS]) for k in _FLEX_KINDS])
# Joints whose positive direction is an extension-like effort: abduction (finger spread by the interossei,
# thumb palmar abduction), which weakens after stroke like extension does.
_ABDUCTION = np.array([n.endswith("_abd") for n in JOINT_NAMES])


def _blend(healthy, severe, impairment: float):
    return healthy + impairment * (np.asarray(severe) - np.asarray(healthy))


@dataclass(frozen=True)
class MotorProfile:
    """Movement parameters of one hand at a given impairment (multipliers of the nominal healthy timing).

    Attributes
    ----------
    impairment
        0 (healthy) to 1 (severe).
    reaction_scale, reaction_cv
        Reaction time = nominal × scale, with this coefficient of variation across repetitions.
    slowness, duration_cv
        Movement and release durations = nominal × slowness, with this coefficient of variation.
    termination_delay_s
        Extra time the hand stays in the gesture before it lets go.
    flexion_gain, extension_gain
        Fraction of the intended excursion reached when flexing; when extending or abducting.
    amplitude_cv
        Repetition-to-repetition coefficient of variation of the excursion.
    extra_submovements
        Maximum number of corrective strokes added to a movement (binomial with p = impairment).
    enslaving
        ``(4, 4)`` coupling of finger flexion, :data:`ENSLAVING_HEALTHY` to :data:`ENSLAVING_SEVERE`.
    posture_sd_rad, rest_sd_rad
        Per-joint SD of a repetition's target posture and of where the hand comes back to rest.
    patient_sd_rad
        Per-joint SD of this person's own rest posture around the published one (fixed per seed).
    tremor_rad, drift_rad
        Peak amplitude (bound) of the 8-12 Hz tremor and of the slow posture drift per joint.
    """

    impairment: float
    reaction_scale: float
    reaction_cv: float
    slowness: float
    duration_cv: float
    termination_delay_s: float
    flexion_gain: float
    extension_gain: float
    amplitude_cv: float
    extra_submovements: int
    enslaving: np.ndarray
    posture_sd_rad: float
    rest_sd_rad: float
    patient_sd_rad: float
    tremor_rad: float
    drift_rad: float


def motor_profile(impairment: float) -> MotorProfile:
    """The :class:`MotorProfile` of a hand with ``impairment`` in [0, 1]."""
    imp = float(impairment)
    if not 0.0 <= imp <= 1.0:
        raise ValueError(f"impairment must be in [0, 1], got {impairment}")
    deg = np.radians(1.0)
    return MotorProfile(
        impairment=imp,
        # Reaction times to a "go" cue of about 0.2-0.5 s in healthy adults; initiation of a contraction is
        # delayed by a few hundred ms in hemiparesis (Chae et al. 2002, Muscle Nerve 25:568-575): up to 2x.
        reaction_scale=float(_blend(1.0, 2.0, imp)),
        reaction_cv=float(_blend(0.15, 0.30, imp)),
        # Paretic hand movements are slower: movement times of the order of 2-3x (Lang et al. 2005, Exp Brain
        # Res 166:126-136, grasp during acute hemiparesis); 2.5x at the severe end.
        slowness=float(_blend(1.0, 2.5, imp)),
        duration_cv=float(_blend(0.08, 0.20, imp)),
        # Delayed termination of contraction (Chae et al. 2002): the hand lets go late.
        termination_delay_s=float(_blend(0.0, 0.4, imp)),
        # Active range shrinks, extension more than flexion: weakness and flexor co-activation (Kamper et al.
        # 2006, Arch Phys Med Rehabil 87:1262-1269; Kamper & Rymer 2001, Muscle Nerve 24:673-681).
        flexion_gain=float(_blend(1.0, 0.6, imp)),
        extension_gain=float(_blend(1.0, 0.3, imp)),
        amplitude_cv=float(_blend(0.04, 0.12, imp)),
        # Severe: up to 3 corrective strokes (Krebs et al. 1999; Rohrer et al. 2002).
        extra_submovements=3 if imp > 0.0 else 0,
        enslaving=_blend(ENSLAVING_HEALTHY, ENSLAVING_SEVERE, imp),
        posture_sd_rad=float(_blend(1.5, 3.0, imp)) * deg,
        rest_sd_rad=float(_blend(0.8, 1.5, imp)) * deg,
        patient_sd_rad=1.5 * deg,
        # Physiological tremor, 8-12 Hz (McAuley & Marsden 2000, Brain 123:1545-1567; Elble & Koller 1990,
        # "Tremor"): fractions of a degree at the finger joints. Enhanced by weakness and fatigue; tripled at
        # the severe end (a modelling choice: no stroke-specific value).
        tremor_rad=float(_blend(0.25, 0.75, imp)) * deg,
        # Slow wandering of a posture that is "held still" (a modelling choice).
        drift_rad=float(_blend(1.0, 2.0, imp)) * deg,
    )


def enslave(delta_rad: np.ndarray, enslaving: np.ndarray) -> np.ndarray:
    """Finger flexion excursions ``(..., 20)`` after coupling: each finger is pulled towards its leaders.

    ``Δ'_f = Δ_f + Σ_g E[f, g] (Δ_g - Δ_f)`` for the MCP, PIP and DIP flexions of the four fingers; thumb and
    abduction are left alone. When all fingers are asked for the same excursion nothing changes (a fist stays
    a fist); when one finger must stay while the others move (index point) it is dragged along.
    """
    out = np.array(delta_rad, dtype=float, copy=True)
    e = np.asarray(enslaving, dtype=float)
    for cols in _FINGER_FLEX:
        d = np.asarray(delta_rad, dtype=float)[..., cols]
        out[..., cols] = d + d @ e.T - d * e.sum(axis=1)
    return out


def scale_excursion(delta_rad: np.ndarray, profile: MotorProfile) -> np.ndarray:
    """Excursions ``(..., 20)`` scaled by the flexion or the extension gain, by direction of movement."""
    d = np.asarray(delta_rad, dtype=float)
    extending = (d < 0.0) & ~_ABDUCTION | (d > 0.0) & _ABDUCTION
    return d * np.where(extending, profile.extension_gain, profile.flexion_gain)
