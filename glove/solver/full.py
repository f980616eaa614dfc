"""Full layout: joint angles straight from the relative orientations of neighbouring segments.

With an IMU on every segment between two joints (palm, the thumb's three bones, each finger's proximal and
middle phalanx), each joint lies between two measured segments: the first segment of a digit gives the root
abduction and flexion (:func:`glove.solver.geometry.abduction_and_flexion`), each next one the flexion of
the joint between (:func:`glove.solver.geometry.flexion_between`). Nothing measures the finger DIPs; they
come from one of three rules (``dip=``):

- ``'coupling'`` (default): the published DIP-PIP coupling of active motion, theta_DIP = 2/3 theta_PIP
  (:func:`glove.synergy.dip.dip_from_pip`; Rijpkema & Girard 1991, the paper's eq. 29);
- ``'curve'``: the DIP(PIP) curve of the synergy model's posture database. That is the CyberGlove software's
  own function of PIP, not a measurement (``docs/cyberglove-mapping.md``): it scores best against the
  CyberGlove's DIP columns (``resources/layout_optimisation.md``) because it is what wrote them;
- ``'synergy'``: the synergy model's Gaussian conditioned on the 16 measured joints (learnt from the same
  columns).
"""

from __future__ import annotations

import numpy as np

from glove.hand_model.hand import Hand
from glove.hand_model.joints import DIGIT_SEGMENTS, FINGERS, JOINT_NAMES, N_JOINTS, indices
from glove.hardware.layouts import validate_segments
from glove.solver.geometry import abduction_and_flexion, digit_geometry, flexion_between
from glove.solver.uncertainty import FULL_LAYOUT_IMU_ERROR, IMU_CLASSES, ImuErrorModel, full_layout_sd, imu_class
from glove.synergy.dip import DIP_COUPLING, dip_from_pip, dip_sd_rad
from glove.synergy.model import SynergyModel, load_synergy_model

DIP_RULES = ("curve", "synergy", "coupling")
_PIP = indices(f"{f}_pip_flex" for f in FINGERS)
_DIP = indices(f"{f}_dip_flex" for f in FINGERS)
_NON_DIP = tuple(n for n in JOINT_NAMES if not n.endswith("_dip_flex"))


def covers_all_joints(sensor_segments) -> bool:
    """True when every joint but the finger DIPs lies between two IMUs (the palm counts as one)."""
    segs = set(sensor_segments)
    if "palm" not in segs:
        return False
    for d, chain in DIGIT_SEGMENTS.items():
        needed = chain if d == "thumb" else chain[:2]
        if not set(needed) <= segs:
            return False
    return True


def _compiled_observation(digits):
    """``(kernel, B, X, sin alpha_1, D)`` of :func:`glove.solver.ik_numba.abduction_and_raw_flexion` for the first
    segment of each digit (the same numbers as :func:`abduction_and_flexion` to rounding, without numpy's
    per-call overhead on a live frame), or None without numba."""
    try:
        from glove.solver.ik_numba import abduction_and_raw_flexion
    except (ImportError, RuntimeError):  # no numba; or it cannot cache, e.g. a frozen app without sources
        return None
    return (abduction_and_raw_flexion, np.array([g.base for g in digits]), np.array([g.twist for g in digits]),
            np.array([g.twist_sin for g in digits]), np.array([g.to_segment for g in digits]))


def wrap_to_range(angle_rad: np.ndarray, limits_rad: np.ndarray) -> np.ndarray:
    """Angles shifted by whole turns into the turn centred on the middle of ``limits_rad`` (2,) or (..., 2)."""
    centre = 0.5 * (limits_rad[..., 0] + limits_rad[..., 1])
    return centre + np.mod(angle_rad - centre + np.pi, 2.0 * np.pi) - np.pi


class FullLayoutSolver:
    """Joint angles of a layout that measures every joint but the DIPs (e.g. layout ``'full'``).

    Parameters
    ----------
    hand
        The hand model (its rest directions; lengths play no part).
    sensor_segments
        Segment of each IMU, in the order of the orientations given to :meth:`solve`.
    model
        Synergy model for the DIP rule and the joint range (default: the shipped one).
    dip
        ``'curve'``, ``'synergy'`` or ``'coupling'`` (see the module docstring).
    clip
        Keep the result within ``model.limits_rad``.
    noise_deg
        RMS orientation error of each IMU, degrees: the measured joints' uncertainty in the ``'synergy'``
        DIP rule. Needed: the data's abductions obey an exact linear constraint (``docs/cyberglove-mapping.md``),
        so the exact conditional would amplify any abduction error without bound.
    imu_error
        The IMUs' orientation error model behind the SD (default
        :data:`glove.solver.uncertainty.FULL_LAYOUT_IMU_ERROR`, fitted by ``bench uncertainty --fit``).

    Both :meth:`solve` and :meth:`step` are memoryless: each frame's angles depend on that frame alone.
    """

    def __init__(
        self,
        hand: Hand,
        sensor_segments,
        model: SynergyModel | None = None,
        dip: str = "coupling",
        clip: bool = True,
        noise_deg: float = 2.0,
        imu_error: ImuErrorModel = FULL_LAYOUT_IMU_ERROR,
    ):
        self.sensor_segments = validate_segments(sensor_segments)
        if not covers_all_joints(self.sensor_segments):
            raise ValueError(
                "FullLayoutSolver needs IMUs on the palm, the three thumb bones and each finger's proximal and "
                f"middle phalanx; got {list(self.sensor_segments)} (use SynergySolver for fewer IMUs)"
            )
        if dip not in DIP_RULES:
            raise ValueError(f"dip must be one of {DIP_RULES}, got {dip!r}")
        self.hand = hand
        self.model = model if model is not None else load_synergy_model()
        self.dip = dip
        self.clip = clip
        # A joint angle from two IMUs' orientations: both errors, sigma^2 / 3 per axis each.
        self._joint_sigma = np.radians(max(float(noise_deg), 0.05)) * np.sqrt(2.0 / 3.0)
        self._geometry = digit_geometry(hand)
        self._col = {s: i for i, s in enumerate(self.sensor_segments)}
        self.imu_error = imu_error
        self._measured_dips = tuple(f for f in FINGERS if f"{f}_distal" in self._col)
        self._first_cols = [self._col[g.segments[0]] for g in self._geometry.values()]
        self._nb_observe = _compiled_observation(list(self._geometry.values()))
        # The IMU pairs around each joint flexion_between measures, in the order solve() visits them.
        pairs = [(self._col[g.segments[k - 1]], self._col[g.segments[k]]) for g in self._geometry.values()
                 for k in (1, 2) if g.segments[k] in self._col]
        self._nb_between = None
        if self._nb_observe is not None:
            from glove.solver.full_numba import flexions_between

            self._nb_between = (flexions_between, np.array(pairs, dtype=np.int64).reshape(-1, 2))
        self._nb_sd = self._compiled_sd()
        self._nb_sd_error = self.imu_error  # the error model self._nb_sd holds

    def solve(self, seg_rot_palm: np.ndarray) -> np.ndarray:
        """Joint angles (N, 20) rad, JOINT_NAMES order, from palm <- segment rotations (N, S, 3, 3)."""
        r = np.asarray(seg_rot_palm, dtype=float)
        if r.ndim != 4 or r.shape[1:] != (len(self.sensor_segments), 3, 3):
            raise ValueError(f"expected (N, {len(self.sensor_segments)}, 3, 3) rotations, got shape {r.shape}")
        lim = self.model.limits_rad
        theta = np.zeros((r.shape[0], N_JOINTS))
        if self._nb_observe is not None:
            abd_all, flex_all = self._nb_observe[0](np.ascontiguousarray(r[:, self._first_cols]), *self._nb_observe[1:])
            between = self._nb_between[0](np.ascontiguousarray(r), self._nb_between[1])
        m = 0
        for i, g in enumerate(self._geometry.values()):
            if self._nb_observe is not None:
                abd, flex = abd_all[:, i], flex_all[:, i]
            else:
                abd, flex = abduction_and_flexion(g, r[:, self._col[g.segments[0]]])
            theta[:, g.abd] = wrap_to_range(abd, lim[g.abd])
            theta[:, g.flex[0]] = wrap_to_range(flex, lim[g.flex[0]])
            for k in (1, 2):
                if g.segments[k] in self._col:
                    if self._nb_observe is not None:
                        rel = between[:, m]
                    else:
                        rel = flexion_between(r[:, self._col[g.segments[k - 1]]], r[:, self._col[g.segments[k]]])
                    m += 1
                    theta[:, g.flex[k]] = wrap_to_range(rel, lim[g.flex[k]])
        unmeasured = [i for i, f in zip(_DIP, FINGERS) if f"{f}_distal" not in self._col]
        if unmeasured:
            theta[:, unmeasured] = self._dip(theta)[:, [_DIP.index(i) for i in unmeasured]]
        if self.clip:
            theta = np.clip(theta, lim[:, 0], lim[:, 1])
        return theta

    def step(self, seg_rot_palm_frame: np.ndarray) -> np.ndarray:
        """Joint angles (20,) of one frame (S, 3, 3): the same numbers as :meth:`solve`."""
        return self.solve(np.asarray(seg_rot_palm_frame, dtype=float)[None])[0]

    def solve_with_sd(self, seg_rot_palm: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """Joint angles (N, 20) rad as :meth:`solve`, and their 1-SD uncertainty (N, 20) rad.

        Each IMU's orientation error (``imu_error``) propagated through the relative orientation and the
        decomposition; the DIPs carry the coupling's spread (:mod:`glove.solver.uncertainty`).
        """
        theta = self.solve(seg_rot_palm)
        if self._nb_sd is not None:
            if self._nb_sd_error is not self.imu_error:  # the error model was replaced after construction
                self._nb_sd, self._nb_sd_error = self._compiled_sd(), self.imu_error
            return theta, np.sqrt(self._nb_sd[0](np.ascontiguousarray(theta), *self._nb_sd[1:]))
        sd = full_layout_sd(self._geometry, self.sensor_segments, theta, self.imu_error, self._measured_dips)
        return theta, sd

    def _compiled_sd(self):
        """Arguments of :func:`glove.solver.full_numba.full_layout_var` (the kernel first) for this layout and
        error model, or None without numba (then :func:`full_layout_sd` runs: the same numbers to rounding)."""
        try:
            from glove.solver.full_numba import full_layout_var
        except (ImportError, RuntimeError):  # no numba; or it cannot cache, e.g. a frozen app without sources
            return None
        segs = set(self.sensor_segments)
        digits = [g for g in self._geometry.values() if g.segments[0] in segs]
        cls = lambda seg: IMU_CLASSES.index(imu_class(seg)) * 3  # noqa: E731 - parameter index of the x axis
        between = [(g.flex[k], cls(g.segments[k - 1]) + 1, cls(g.segments[k]) + 1)
                   for g in self._geometry.values() for k in (1, 2)
                   if g.segments[k] in segs and g.segments[k - 1] in segs]
        dips = [(j, p, float(dip_sd_rad(f, 0.0)) ** 2) if f not in self._measured_dips else (-1, -1, 0.0)
                for f, p, j in zip(FINGERS, _PIP, _DIP)]
        return (full_layout_var, np.array([g.base for g in digits]), np.array([g.twist for g in digits]),
                np.array([g.to_segment for g in digits]), np.array([g.abd for g in digits], dtype=np.int64),
                np.array([g.flex[0] for g in digits], dtype=np.int64),
                np.array([cls(g.segments[0]) for g in digits], dtype=np.int64), self.imu_error.variances_rad2(),
                np.array(between, dtype=np.int64).reshape(-1, 3), np.array(dips, dtype=float), float(DIP_COUPLING))

    def step_with_sd(self, seg_rot_palm_frame: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """One frame (S, 3, 3): angles (20,) and SD (20,), the same numbers as :meth:`solve_with_sd`."""
        theta, sd = self.solve_with_sd(np.asarray(seg_rot_palm_frame, dtype=float)[None])
        return theta[0], sd[0]

    def reset(self) -> None:
        """Nothing to forget (the solver is memoryless); here for the interface."""

    def _dip(self, theta: np.ndarray) -> np.ndarray:
        """(N, 4) DIP flexion of index..little from the measured joints."""
        if self.dip == "coupling":
            return np.stack([dip_from_pip(f, theta[:, p]) for f, p in zip(FINGERS, _PIP)], axis=1)
        if self.dip == "curve":
            return np.stack([self.model.dip_curve(f, theta[:, p]) for f, p in zip(FINGERS, _PIP)], axis=1)
        cond = self.model.conditional(_NON_DIP, theta[:, indices(_NON_DIP)], noise_rad=self._joint_sigma)
        return cond[:, _DIP]
