"""Which segments should K IMUs sit on? Search by reconstruction error on held-out real finger motion.

Two stages:

1. **Screening** (:func:`screen_layouts`): every choice of K - 1 segments besides the palm, scored in closed
   form. With one IMU showing a digit's abduction and one flexion sum (:mod:`glove.solver.geometry`), the
   synergy solver's start is a linear-Gaussian estimator ``theta = mu + G (H theta_true + v - H mu)`` whose
   per-joint mean squared error over the held-out frames is exactly
   ``diag((I - G H) S (I - G H)^T + sigma^2 G G^T)``, with ``S`` the second moment of ``theta_true - mu``.
2. **Measurement** (:func:`evaluate_layout`): the best screened layouts are run through the real solver on
   orientations simulated from the held-out CyberGlove trajectories with :func:`glove.hand_model.kinematics.forward`,
   for several hand sizes, with slowly varying orientation errors of ``noise_deg`` RMS per IMU and a few
   seeds; the per-joint RMSE pools every frame.

Ranking criterion (``criterion=``): the worst joint's RMSE by default (a layout is as good as the joint it
loses), ``'median'`` or ``'mean'`` of the 20 per-joint RMSEs otherwise.
"""

from __future__ import annotations

import itertools
from dataclasses import dataclass, field

import numpy as np
from scipy.ndimage import gaussian_filter1d

from glove import quaternion as quat
from glove.hand_model.hand import hand_from_size
from glove.hand_model.joints import JOINT_NAMES, N_JOINTS, SEGMENT_INDEX, SEGMENT_NAMES
from glove.hand_model.kinematics import forward
from glove.solver import solver_for_layout
from glove.solver.geometry import digit_geometry, segment_position
from glove.synergy.model import SynergyModel

CRITERIA = ("max", "median", "mean")
DEFAULT_HAND_LENGTHS_MM = (160.0, 185.0, 205.0)
NOISE_CORRELATION_S = 0.5
"""Time scale of the simulated orientation errors (an EKF's errors drift; they are not white)."""


def score(rmse_deg: np.ndarray, criterion: str = "max") -> float:
    """The number layouts are ranked by (smaller is better) from per-joint RMSEs (20,) in degrees."""
    if criterion not in CRITERIA:
        raise ValueError(f"criterion must be one of {CRITERIA}, got {criterion!r}")
    r = np.asarray(rmse_deg, dtype=float)
    return float({"max": np.max, "median": np.median, "mean": np.mean}[criterion](r))


def per_joint_rmse_deg(estimate_rad: np.ndarray, truth_rad: np.ndarray) -> np.ndarray:
    """(20,) RMSE in degrees of each joint over all frames of (N, 20) estimates against (N, 20) truth."""
    return np.degrees(np.sqrt(np.mean((np.asarray(estimate_rad) - np.asarray(truth_rad)) ** 2, axis=0)))


def observation_matrix(sensor_segments) -> np.ndarray:
    """(2 S', 20) linear map from joint angles to (abduction, flexion sum) of each non-palm IMU."""
    geometry = digit_geometry(hand_from_size(180.0))
    rows = []
    for seg in sensor_segments:
        digit, k = segment_position(seg)
        if k == 0:
            continue
        g = geometry[digit]
        a = np.zeros(N_JOINTS)
        a[g.abd] = 1.0
        f = np.zeros(N_JOINTS)
        f[list(g.flex[:k])] = 1.0
        rows += [a, f]
    return np.array(rows).reshape(-1, N_JOINTS)


def linear_rmse_deg(sensor_segments, model: SynergyModel, second_moment: np.ndarray,
                    noise_deg: float = 0.0) -> np.ndarray:
    """(20,) per-joint RMSE (degrees) of the linear-Gaussian estimator for a layout (screening, stage 1).

    ``second_moment`` (20, 20) is ``mean((theta - mu)(theta - mu)^T)`` over the held-out frames.
    """
    h = observation_matrix(sensor_segments)
    c = model.covariance(N_JOINTS)
    r = (np.radians(max(noise_deg, 0.05)) ** 2 * 2.0 / 3.0) * np.eye(h.shape[0])
    g = np.linalg.solve(h @ c @ h.T + r, h @ c).T
    e = np.eye(N_JOINTS) - g @ h
    mse = np.diag(e @ second_moment @ e.T + g @ r @ g.T)
    return np.degrees(np.sqrt(np.maximum(mse, 0.0)))


@dataclass(frozen=True)
class LayoutResult:
    """One layout's per-joint RMSE (degrees, JOINT_NAMES order) and its score."""

    segments: tuple[str, ...]
    rmse_deg: np.ndarray
    score: float
    stage: str  # 'screened' or 'measured'
    details: dict = field(default_factory=dict)

    @property
    def median_deg(self) -> float:
        return float(np.median(self.rmse_deg))

    @property
    def max_deg(self) -> float:
        return float(np.max(self.rmse_deg))

    @property
    def worst_joint(self) -> str:
        return JOINT_NAMES[int(np.argmax(self.rmse_deg))]


def candidate_layouts(n_sensors: int, required=()) -> list[tuple[str, ...]]:
    """Every layout of ``n_sensors`` IMUs: the palm, the ``required`` segments, and any others."""
    if n_sensors < 2 or n_sensors > len(SEGMENT_NAMES):
        raise ValueError(f"--sensors must be 2..{len(SEGMENT_NAMES)}, got {n_sensors}")
    fixed = ("palm",) + tuple(s for s in required if s != "palm")
    rest = [s for s in SEGMENT_NAMES if s not in fixed]
    return [fixed + c for c in itertools.combinations(rest, n_sensors - len(fixed))]


def screen_layouts(
    n_sensors: int, model: SynergyModel, truth_rad: np.ndarray, noise_deg: float = 0.0, criterion: str = "max"
) -> list[LayoutResult]:
    """Stage 1: every layout of ``n_sensors`` IMUs scored in closed form on held-out postures (N, 20), best first."""
    x = np.asarray(truth_rad, dtype=float) - model.mean_rad
    second = x.T @ x / x.shape[0]
    out = []
    for segs in candidate_layouts(n_sensors):
        r = linear_rmse_deg(segs, model, second, noise_deg)
        out.append(LayoutResult(segs, r, score(r, criterion), "screened"))
    return sorted(out, key=lambda res: (res.score, float(np.mean(res.rmse_deg))))


def noisy_relative_rotations(
    rotations: np.ndarray, noise_deg: float, rate_hz: float, rng: np.random.Generator
) -> np.ndarray:
    """Palm <- segment rotations (N, S, 3, 3) as a glove would measure them: each IMU (palm first) with its own
    slowly varying orientation error of ``noise_deg`` RMS total angle, smooth over :data:`NOISE_CORRELATION_S`."""
    r = np.asarray(rotations, dtype=float)
    if noise_deg <= 0:
        return r.copy()
    n, s = r.shape[:2]
    sigma = NOISE_CORRELATION_S * rate_hz
    w = gaussian_filter1d(rng.standard_normal((n + int(8 * sigma), s, 3)), sigma, axis=0, mode="wrap")[:n]
    w *= np.radians(noise_deg) / np.sqrt(np.mean(np.sum(w**2, axis=-1)))  # RMS angle over frames and IMUs
    err = quat.to_matrix(quat.from_rotation_vector(w))  # (N, S, 3, 3) earth-side error of each IMU
    palm = err[:, :1] @ r[:, :1]  # the palm's own measured orientation (identity truth relative to itself)
    meas = err @ r
    return np.swapaxes(palm, -1, -2) @ meas


def evaluate_layout(
    sensor_segments,
    trajectories,
    model: SynergyModel,
    noise_deg: float = 2.0,
    hand_lengths_mm=DEFAULT_HAND_LENGTHS_MM,
    seeds=(0,),
    rate_hz: float = 100.0,
    solver_kwargs: dict | None = None,
) -> np.ndarray:
    """Stage 2: per-joint RMSE (20,) degrees of the real solver for one layout, pooled over every trajectory
    (each (T, 20) rad), hand size and seed. Orientations come from the simulated hand; the solver uses the
    default hand (orientations do not depend on size)."""
    segs = tuple(sensor_segments)
    cols = [SEGMENT_INDEX[s] for s in segs]
    solver = solver_for_layout(hand_from_size(180.0), segs, model=model, noise_deg=max(noise_deg, 0.0),
                         **(solver_kwargs or {}))
    sq = np.zeros(N_JOINTS)
    count = 0
    for length in hand_lengths_mm:
        hand = hand_from_size(length)
        for seed in seeds:
            rng = np.random.default_rng([int(seed), int(length)])
            for traj in trajectories:
                rot = forward(hand, traj).segment_rotation[:, cols]
                solver.reset()
                est = solver.solve(noisy_relative_rotations(rot, noise_deg, rate_hz, rng))
                sq += np.sum((est - traj) ** 2, axis=0)
                count += traj.shape[0]
    return np.degrees(np.sqrt(sq / count))


def optimise_layout(
    n_sensors: int,
    model: SynergyModel,
    trajectories,
    noise_deg: float = 2.0,
    measure_top: int = 8,
    criterion: str = "max",
    hand_lengths_mm=DEFAULT_HAND_LENGTHS_MM,
    seeds=(0,),
    rate_hz: float = 100.0,
    solver_kwargs: dict | None = None,
) -> tuple[list[LayoutResult], list[LayoutResult]]:
    """Screen every layout, then measure the ``measure_top`` best with the solver.

    Returns ``(measured, screened)``, each best first.
    """
    truth = np.concatenate(list(trajectories))
    screened = screen_layouts(n_sensors, model, truth, noise_deg, criterion)
    measured = []
    for res in screened[:measure_top]:
        r = evaluate_layout(res.segments, trajectories, model, noise_deg, hand_lengths_mm, seeds, rate_hz,
                            solver_kwargs)
        measured.append(LayoutResult(res.segments, r, score(r, criterion), "measured", {"screened_score": res.score}))
    measured.sort(key=lambda res: (res.score, float(np.mean(res.rmse_deg))))
    return measured, screened
