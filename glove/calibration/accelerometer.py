"""Accelerometer offset, scale and cross-axis coupling from a few static poses: MAP fit of ``|a| = g``."""

from __future__ import annotations

from typing import Sequence

import numpy as np
from scipy.optimize import least_squares

from glove.calibration.coverage import spread
from glove.calibration.result import AccCalibration
from glove.messages import QT_TRANSLATE_NOOP

GRAVITY_M_S2 = 9.81
#: Poses needed: the offsets and scales (six unknowns) must be fixed by the data; the cross terms may lean on
#: the prior.
MIN_POSES = 6
#: Spread of pose directions below which the fit is poorly determined (six cube faces give 1, a 45-degree cone
#: of tilts around one axis about 0.5).
MIN_COVERAGE = 0.3
#: Rms of ``|a| - g`` after the fit above which something moved during a pose, m/s^2.
MAX_RESIDUAL_M_S2 = 0.05
#: Rms deviation within one pose above which the IMU was not held still, m/s^2.
MAX_POSE_NOISE_M_S2 = 0.2
#: Prior of the fit (MAP rather than plain least squares): the MPU9250 datasheet's tolerances, scale +-3 %,
#: cross-axis +-2 % and zero-g offset +-80 mg, as one standard deviation each; and the error of one pose's |a|
#: (noise, and the sway of a hand holding a pose). Poses that leave a direction undetermined (a sensor on the
#: thumb, turned about its bone, sees gravity near few of its axes) then keep that direction near the datasheet's
#: nominal instead of fitting noise: unregularised, such fits were seen to make the tilt error several times worse.
PRIOR_SCALE_SD = 0.03
PRIOR_CROSS_SD = 0.02  # datasheet: cross-axis sensitivity +-2 %
PRIOR_OFFSET_SD_M_S2 = 0.08 * 9.80665
POSE_NORM_SD_M_S2 = 0.01


def fit_accelerometer(poses: Sequence[np.ndarray], gravity_m_s2: float = GRAVITY_M_S2) -> AccCalibration:
    """Offset and symmetric scale matrix such that ``|matrix @ (a - offset)| = g`` in every static pose.

    A MAP fit: the datasheet's tolerances are the prior, so a direction the poses leave undetermined stays
    near nominal. The matrix's diagonal is the per-axis scale; its off-diagonal the symmetric cross-axis part.

    Parameters
    ----------
    poses
        One (N_i, 3) array of raw samples (m/s^2) per static pose, or (3,) pose means; at least six poses, best the
        six faces of a box plus a few tilted ones: with exactly six poses the six unknowns fit exactly and the
        residual says nothing.
    gravity_m_s2
        Local gravity, m/s^2.

    Returns
    -------
    An :class:`AccCalibration` with residual, pose count and coverage; ``problems`` lists what to repeat.
    """
    if len(poses) < MIN_POSES:
        raise ValueError(f"need at least {MIN_POSES} static poses, got {len(poses)}")
    means = []
    noisy = []
    for i, p in enumerate(poses):
        a = np.atleast_2d(np.asarray(p, dtype=float))
        if a.shape[-1] != 3 or a.ndim != 2 or not np.all(np.isfinite(a)):
            raise ValueError(f"pose {i} must be finite samples of shape (N, 3) or (3,), got {np.shape(p)}")
        means.append(a.mean(axis=0))
        if len(a) > 1 and np.sqrt(np.mean(np.sum((a - a.mean(axis=0)) ** 2, axis=1))) > MAX_POSE_NOISE_M_S2:
            noisy.append(i)
    m = np.array(means)

    upper = np.triu_indices(3)
    on_diagonal = upper[0] == upper[1]
    prior_sd = np.concatenate((np.full(3, PRIOR_OFFSET_SD_M_S2), np.where(on_diagonal, PRIOR_SCALE_SD, PRIOR_CROSS_SD)))

    def unpack(p: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        e = np.zeros((3, 3))
        e[upper] = p[3:]
        return p[:3], np.eye(3) + e + np.triu(e, 1).T

    def norm_errors(p: np.ndarray) -> np.ndarray:
        offset, matrix = unpack(p)
        return np.linalg.norm((m - offset) @ matrix.T, axis=1) - gravity_m_s2

    def residuals(p: np.ndarray) -> np.ndarray:
        return np.concatenate((norm_errors(p) / POSE_NORM_SD_M_S2, p / prior_sd))

    # Start from the datasheet's nominal (no offset, identity); the problem is smooth and nearly linear.
    fit = least_squares(residuals, np.zeros(9), method="lm")
    offset, matrix = unpack(fit.x)
    scale = np.diag(matrix)
    residual = float(np.sqrt(np.mean(norm_errors(fit.x) ** 2)))
    coverage = spread(m - offset)
    problems = []
    if noisy:
        problems.append(QT_TRANSLATE_NOOP("glove", "poses {poses} were not held still").format(poses=f"{noisy}"))
    if coverage < MIN_COVERAGE:
        problems.append(QT_TRANSLATE_NOOP("glove", "poses cover too few directions (spread {spread} < "
                                                   "{needed})").format(
            spread=f"{coverage:.2f}", needed=f"{MIN_COVERAGE}"))
    if residual > MAX_RESIDUAL_M_S2:
        problems.append(QT_TRANSLATE_NOOP("glove", "residual {residual} m/s^2 exceeds {limit} m/s^2").format(
            residual=f"{residual:.3f}", limit=f"{MAX_RESIDUAL_M_S2}"))
    if np.any(scale <= 0):
        problems.append(QT_TRANSLATE_NOOP("glove", "the fit found a negative scale: poses are inconsistent"))
    return AccCalibration(offset_m_s2=offset, matrix=matrix, residual_m_s2=residual, n_poses=len(m),
                          coverage=coverage, problems=tuple(problems))
