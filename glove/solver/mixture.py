"""Reduced layouts under a mixture of synergy priors: MAP over components, one MAP IK per component.

One Gaussian prior cannot hold both the reach-and-grasp postures of the CyberGlove recordings and the
rehabilitation postures (a full fist, a full extension): fitted on the first it pulls a fist towards its mean,
fitted on both it blurs the grasp correlations (measured in ``resources/layout_optimisation.md``). A mixture
keeps each: every frame is solved under each component (:class:`~glove.solver.synergy_solver.SynergySolver`), and the
component with the largest posterior weight, ``pi_c p(y | c)`` with the Laplace evidence ``p(y | c)``, gives
the angles. The SD is that of the whole mixture posterior about the angles given: each component's Laplace
variance plus its squared distance from the chosen angles, weighted by the components' posterior weights,
so a frame that two components explain differently says so.

Joints the IMUs do not pin down one by one are decided by the prior: those no IMU observes (in the shipped
reduced layout the little finger, the ring PIP, every DIP) and those an IMU sees only inside a sum (one IMU on
a digit's middle phalanx shows MCP + PIP, not how they split; :func:`undetermined_joints`). Only a prior fitted
on real hands says how good such a guess is: their variance is at least that of the ``real`` component (the
CyberGlove grasp prior) about the angles given (its Laplace variance plus its squared distance from them).
The rehabilitation component's correlations are the simulator's (its scripted postures and patient model),
not a measurement of how a patient's little finger follows the ring finger or how a fist splits between MCP
and PIP; they may choose the angles, never make such a joint look measured. The sums themselves stay as
well determined as the IMUs make them (``bench rehab-postures`` scores them).

The joints the IMUs do determine keep only part of each component's own SD factor
(:data:`DETERMINED_SCALE_POWER`), and last every SD but the DIPs' is multiplied by its group's calibrated
factor (:data:`GROUP_SD_SCALES`, fitted and scored by ``bench uncertainty``; ``docs/joint-uncertainty.md``).

Each frame is solved independently of the others (only the flexion-sum unwrapping carries over, inside each
component), so :meth:`MixtureSolver.step` gives the same numbers as :meth:`MixtureSolver.solve`.
"""

from __future__ import annotations

import numpy as np

from glove.hand_model.hand import Hand
from glove.hand_model.joints import JOINT_NAMES, N_JOINTS
from glove.solver.geometry import digit_geometry, segment_position
from glove.solver.synergy_solver import SynergySolver
from glove.synergy.model import SynergyModel

SD_SCALES = (1.4, 0.65)
"""Factor on each shipped component's Laplace SD (grasp, rehabilitation), chosen on calibration data apart from
both the fitted and the evaluated data, so that |error| < 1 SD for about 68 % and < 2 SD for about 95 % of the
samples of the joints some IMU observes (the 12 outside :func:`unobserved_joints`; the errors have heavier
tails than a Gaussian, so both cannot hold exactly): whole-pipeline runs of CyberGlove subjects s1-s3, each
left out of a grasp prior fitted on the other two (72.3 % and 92.1 % at 1.4: the Laplace SD alone
underestimates how far a new hand departs from the training hands), and simulated validation patients (seeds
from 200000; 73.3 % and 91.9 % at 0.65: the simulated hands follow the simulated synergies more closely than
the Laplace SD allows for). Held-out figures: ``resources/layout_optimisation.md``."""

SD_GROUPS = ("thumb", "finger_abduction", "finger_flex", "undetermined")
"""The groups of joints whose SD carries one calibrated factor (:data:`GROUP_SD_SCALES`): the joints the IMUs
determine (:func:`undetermined_joints`), by kind (thumb, finger abduction, finger MCP/PIP flexion), and the
non-DIP joints they do not (whose SD is at least the grasp prior's, the honest floor). The DIPs are in none:
no recording measures them, so their SD (the coupling's spread) is not scaled."""

GROUP_SD_SCALES = {"thumb": 0.45, "finger_abduction": 1.06, "finger_flex": 0.49, "undetermined": 1.0}
"""Factor on the reduced layout's SD per group of :data:`SD_GROUPS`, applied last (after the components are
combined and the undetermined joints floored), fitted by ``bench uncertainty --fit`` on
:data:`GROUP_SD_SCALES_FIT_DATA`: for each group the factor whose shares of |error| < 1 SD and < 2 SD come
closest to 68 % and 95 % (squared misses in units of the tolerance, 5 and 3 points), real motion and
simulated patients weighing the same; the undetermined joints on real motion alone (their floor is the
real-hand prior's, which simulated hands need not follow) and never below 1 (a floor the fit may widen, not
narrow: fitted freely it would be 0.94, which would show the little finger's abduction, seen by no IMU, as
measured in most frames). Four numbers: per joint rather than per group
would fit noise. Refitted after each group got its own :data:`DETERMINED_SCALE_POWER` (before: thumb 0.46,
finger flexion 0.52). The held-out coverage (leave one subject and a group of patients out, the factors refitted
on the rest) is what ``bench uncertainty`` prints and ``docs/joint-uncertainty.md`` records."""

GROUP_SD_SCALES_FIT_DATA = {"subjects": ["s1", "s2", "s3", "s4", "s5"], "repetitions_per_subject": 4,
                            "patient_seeds": list(range(100, 112))}
"""What :data:`GROUP_SD_SCALES` was fitted on (``bench uncertainty --fit``, these options)."""

DETERMINED_SCALE_POWER = {"thumb": 0.75, "finger_abduction": 0.5, "finger_flex": 0.0}
"""How much of each component's own factor (:data:`SD_SCALES`) the joints the IMUs determine keep, per group
of :data:`SD_GROUPS`: a joint's SD under component ``c`` is its Laplace SD times ``SD_SCALES[c] ** power``
(then times the group's factor). The components' factors were chosen for how far a prior's guess departs
from a hand, which matters little where an IMU shows the joint itself: the ring MCP's error is the same
under either component (0.8 deg RMS on real motion, chosen by the grasp component, and on simulated patients,
by the rehabilitation one), while at one power for all (0.5, before) its SD was 1.9 against 1.2 deg, so real
motion was over-covered (88 % within 1 SD) and simulated patients under-covered (64 %) whatever the group's
factor. Each group's power was chosen by cross-validation among 0, 0.25, 0.5, 0.75 and 1 on
:data:`GROUP_SD_SCALES_FIT_DATA` (leave one CyberGlove subject and a fifth of the patients out, the group's
factor refitted on the rest; the power of least held-out miss, as :func:`glove.benchmarks.uncertainty.
fit_group_scale` scores it, real and simulated summed). Held-out within 1 SD / 2 SD, real / simulated:
thumb 62/88 83/97 at 0, 66/91 73/94 at 0.5, **69/95 69/92 at 0.75**, 72/97 66/90 at 1; finger abduction
66/88 78/96 at 0, **71/92 71/93 at 0.5**, 81/96 66/90 at 1; ring MCP flexion **74/95 63/93 at 0**, 84/98
59/91 at 0.5, 94/99 62/92 at 1."""


def sd_groups(hand: Hand, sensor_segments) -> list[str | None]:
    """The :data:`SD_GROUPS` name of each of the 20 joints (None for the DIPs)."""
    undetermined = set(undetermined_joints(hand, sensor_segments).tolist())
    out: list[str | None] = []
    for j, name in enumerate(JOINT_NAMES):
        if name.endswith("_dip_flex"):
            out.append(None)
        elif j in undetermined:
            out.append("undetermined")
        elif name.startswith("thumb_"):
            out.append("thumb")
        else:
            out.append("finger_abduction" if name.endswith("_abd") else "finger_flex")
    return out


def group_sd_factors(groups: list[str | None], scales: dict[str, float]) -> np.ndarray:
    """``(20,)`` factor on each joint's SD from the joints' ``groups`` (:func:`sd_groups`) and per-group
    factors ``{group: factor}``; 1 for a joint whose group is not given (the DIPs always)."""
    unknown = set(scales) - set(SD_GROUPS)
    if unknown:
        raise ValueError(f"unknown SD groups {sorted(unknown)}; known: {', '.join(SD_GROUPS)}")
    if not all(c > 0 for c in scales.values()):
        raise ValueError(f"SD factors must be > 0, got {scales}")
    return np.array([float(scales.get(g, 1.0)) if g is not None else 1.0 for g in groups])


def determined_powers(groups: list[str | None], power) -> np.ndarray:
    """``(20,)`` power of each joint in :data:`DETERMINED_SCALE_POWER`'s sense from the joints' ``groups``
    (:func:`sd_groups`) and ``power`` (one number for every determined joint, or ``{group: power}``); 1 for
    the joints the IMUs do not determine and for a group not given."""
    if isinstance(power, dict):
        unknown = set(power) - (set(SD_GROUPS) - {"undetermined"})
        if unknown:
            raise ValueError(f"unknown groups of determined joints {sorted(unknown)}")
        table = {g: float(p) for g, p in power.items()}
    else:
        table = {g: float(power) for g in SD_GROUPS if g != "undetermined"}
    return np.array([table.get(g, 1.0) if g not in (None, "undetermined") else 1.0 for g in groups])


class MixtureSolver:
    """MAP joint angles under a mixture of synergy priors.

    Parameters
    ----------
    hand, sensor_segments
        As :class:`~glove.solver.synergy_solver.SynergySolver`.
    models
        One :class:`~glove.synergy.model.SynergyModel` per component.
    weights
        Prior weight of each component (normalised here).
    sd_scales
        Factor on each component's Laplace SD (``sd_scale`` of
        :class:`~glove.solver.synergy_solver.SynergySolver`); None leaves each at its default.
    real
        Index of the component fitted on real hands, whose posterior bounds the SD of unobserved joints
        from below (None: no bound).
    group_sd_scales
        ``{group: factor}`` on the mixture's final SD per group of :data:`SD_GROUPS` (the floor of the
        undetermined joints included); None: :data:`GROUP_SD_SCALES`; ``{}``: none (``bench uncertainty``
        fits them on these).
    determined_scale_power
        :data:`DETERMINED_SCALE_POWER` when None; one number for every determined joint, or ``{group: power}``
        (a group not given: 1, each component's own factor, as before the groups).
    **kwargs
        Passed to each component's :class:`~glove.solver.synergy_solver.SynergySolver` (``noise_deg``, ``dip``, ...).
    """

    def __init__(self, hand: Hand, sensor_segments, models, weights, sd_scales=None, real: int | None = 0,
                 group_sd_scales: dict[str, float] | None = None, determined_scale_power: float | None = None,
                 **kwargs):
        models = list(models)
        w = np.asarray(weights, dtype=float)
        if len(models) < 1 or w.shape != (len(models),) or np.any(w <= 0):
            raise ValueError(f"need one positive weight per model, got {len(models)} models and weights {weights}")
        if not all(isinstance(m, SynergyModel) for m in models):
            raise TypeError("models must be SynergyModel instances")
        scales = [None] * len(models) if sd_scales is None else list(sd_scales)
        if len(scales) != len(models):
            raise ValueError(f"need one sd_scale per model, got {len(scales)} for {len(models)}")
        self.components = [SynergySolver(hand, sensor_segments, model=m, sd_scale=c, **kwargs)
                           for m, c in zip(models, scales)]
        self.weights = w / w.sum()
        self._log_w = np.log(self.weights)
        self.sensor_segments = self.components[0].sensor_segments
        self.last_component = np.zeros(0, dtype=int)
        self.real = None if real is None else int(real)
        self.undetermined = undetermined_joints(hand, self.sensor_segments)
        self.sd_groups = sd_groups(hand, self.sensor_segments)
        self.determined = np.array([j for j, g in enumerate(self.sd_groups) if g not in (None, "undetermined")],
                                   dtype=int)
        # (C, 20) factor on each component's SD: each determined joint keeps its group's power of the
        # component's own factor; the others keep all of it (1).
        powers = determined_powers(self.sd_groups, DETERMINED_SCALE_POWER if determined_scale_power is None
                                   else determined_scale_power)
        self._determined_rescale = np.array([c.sd_scale for c in self.components])[:, None] ** (powers - 1.0)[None]
        self.sd_factors = group_sd_factors(self.sd_groups, GROUP_SD_SCALES if group_sd_scales is None
                                           else group_sd_scales)

    def reset(self) -> None:
        """Forget the previous frames (each component's flexion-sum unwrapping)."""
        for c in self.components:
            c.reset()
        self.last_component = np.zeros(0, dtype=int)

    def solve(self, seg_rot_palm: np.ndarray) -> np.ndarray:
        """Joint angles (N, 20) rad from palm <- segment rotations (N, S, 3, 3)."""
        return self._solve(seg_rot_palm, want_sd=False)[0]

    def step(self, seg_rot_palm_frame: np.ndarray) -> np.ndarray:
        """Joint angles (20,) of one frame (S, 3, 3), the same numbers as :meth:`solve`."""
        return self.solve(np.asarray(seg_rot_palm_frame, dtype=float)[None])[0]

    def solve_with_sd(self, seg_rot_palm: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """Joint angles (N, 20) rad and their 1-SD error (N, 20) rad (see the module docstring)."""
        return self._solve(seg_rot_palm, want_sd=True)

    def _solve(self, seg_rot_palm: np.ndarray, want_sd: bool) -> tuple[np.ndarray, np.ndarray | None]:
        th, sd, score = self.posterior_parts(seg_rot_palm, want_sd)
        n = th.shape[1]
        if n == 0:
            self.last_component = np.zeros(0, dtype=int)
            return np.zeros((0, N_JOINTS)), np.zeros((0, N_JOINTS))
        best = np.argmax(score, axis=0)
        out = th[best, np.arange(n)]
        self.last_component = best
        if not want_sd:
            return out, None
        return out, self.combine_sd(th, sd, score)

    def posterior_parts(self, seg_rot_palm: np.ndarray, want_sd: bool = True):
        """Each component's answer to the frames (N, S, 3, 3): postures ``th`` (C, N, 20) rad, SDs ``sd``
        (C, N, 20) rad (each determined joint's already at its group's power of the component's factor; None
        unless ``want_sd``) and unnormalised log posterior weights ``score`` (C, N). The angles given are
        ``th[argmax(score)]``; :meth:`combine_sd` makes the SD. Continues the components' flexion-sum
        unwrapping, as :meth:`solve` does."""
        # The components share the hand and the segments, so what each IMU shows is computed once.
        meas = self.components[0]._measured(seg_rot_palm)
        abd_raw = self.components[0]._abd_raw(meas)
        th, sd, nle = zip(*(c._evidence(meas, want_sd, abd_raw) for c in self.components))
        th = np.stack(th)  # (C, N, 20)
        score = self._log_w[:, None] - np.stack(nle)  # (C, N) log posterior weight, unnormalised
        if not want_sd or th.shape[1] == 0:
            return th, None, score
        sd = np.stack(sd)
        # What limits a joint the IMUs determine is mostly the IMUs, not how well a prior fits the hand:
        # each component's own factor enters these only as their group's DETERMINED_SCALE_POWER.
        sd *= self._determined_rescale[:, None, :]
        return th, sd, score

    def combine_sd(self, th: np.ndarray, sd: np.ndarray, score: np.ndarray, floor: bool = True,
                   factors: bool = True) -> np.ndarray:
        """SD (N, 20) rad of the mixture's answer from :meth:`posterior_parts`: the components' variances and
        squared distances from the chosen angles, weighted by their posterior weights; the undetermined joints
        floored at the ``real`` component's (unless ``floor`` is False: ``bench uncertainty`` shows what the
        floor does); times the groups' factors (unless ``factors`` is False)."""
        n = th.shape[1]
        best = np.argmax(score, axis=0)
        out = th[best, np.arange(n)]
        resp = np.exp(score - score[best, np.arange(n)])
        resp /= resp.sum(axis=0)
        var = np.sum(resp[:, :, None] * (sd**2 + (th - out[None]) ** 2), axis=0)
        if floor and self.real is not None and self.undetermined.size:
            u = self.undetermined
            real_var = sd[self.real][:, u] ** 2 + (th[self.real][:, u] - out[:, u]) ** 2
            var[:, u] = np.maximum(var[:, u], real_var)
        return np.sqrt(var) * self.sd_factors if factors else np.sqrt(var)

    def step_with_sd(self, seg_rot_palm_frame: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """Joint angles (20,) and their SD (20,) rad of one frame (S, 3, 3), as :meth:`solve_with_sd`."""
        th, sd = self.solve_with_sd(np.asarray(seg_rot_palm_frame, dtype=float)[None])
        return th[0], sd[0]


def unobserved_joints(hand: Hand, sensor_segments) -> np.ndarray:
    """Indices of the joints outside every IMU's chain (no IMU's orientation depends on them), sorted.

    An IMU on a digit's k-th segment sees that digit's root abduction and its first k flexions (as a sum,
    :mod:`glove.solver.geometry`); the palm IMU sees none.
    """
    geometry = digit_geometry(hand)
    seen = set()
    for seg in sensor_segments:
        if seg == "palm":
            continue
        digit, k = segment_position(seg)
        g = geometry[digit]
        seen.add(g.abd)
        seen.update(g.flex[:k])
    return np.array([j for j in range(N_JOINTS) if j not in seen], dtype=int)


def undetermined_joints(hand: Hand, sensor_segments) -> np.ndarray:
    """Indices of the joints the IMUs do not determine one by one, sorted: the unobserved ones
    (:func:`unobserved_joints`) and those seen only inside a flexion sum of two or more joints.

    Along a digit, the IMUs' flexion sums differ by the joints between consecutive IMUs (from the palm's):
    a joint is determined when it is alone in such a difference; an abduction is determined by any IMU on its
    digit.
    """
    geometry = digit_geometry(hand)
    depth: dict[str, list[int]] = {}
    for seg in sensor_segments:
        if seg != "palm":
            digit, k = segment_position(seg)
            depth.setdefault(digit, []).append(k)
    determined = set()
    for digit, ks in depth.items():
        g = geometry[digit]
        determined.add(g.abd)
        prev = 0
        for k in sorted(set(ks)):
            between = list(g.flex[prev:k])
            if len(between) == 1:
                determined.add(between[0])
            prev = k
    return np.array([j for j in range(N_JOINTS) if j not in determined], dtype=int)
