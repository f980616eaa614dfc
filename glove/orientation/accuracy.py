"""Orientation errors in the earth frame, split into heading and inclination as in BROAD (Laidig et al. 2021)."""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from glove import quaternion as quat


@dataclass(frozen=True)
class ErrorRmse:
    """Root-mean-square errors in degrees."""

    total_deg: float
    heading_deg: float
    inclination_deg: float


def earth_errors_rad(q_est: np.ndarray, q_true: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Total, heading and inclination error angles (...,) in rad of estimates against truth (..., 4).

    The error quaternion is ``q_err = q_est ⊗ q_true⁻¹``, expressed in the earth frame; total error is its
    rotation angle, heading error ``2 atan(|z / w|)`` (its part about the vertical), inclination error
    ``2 acos(sqrt(w² + z²))`` (the rest). NaN in either input gives NaN.
    """
    q_est = np.asarray(q_est, float)
    q_true = np.asarray(q_true, float)
    e = quat.multiply(q_est / np.linalg.norm(q_est, axis=-1, keepdims=True),
                      quat.conjugate(q_true / np.linalg.norm(q_true, axis=-1, keepdims=True)))
    e = e / np.linalg.norm(e, axis=-1, keepdims=True)
    w, z = e[..., 0], e[..., 3]
    total = 2.0 * np.arccos(np.clip(np.abs(w), 0.0, 1.0))
    with np.errstate(divide="ignore"):
        heading = 2.0 * np.arctan(np.abs(z / w))
    inclination = 2.0 * np.arccos(np.clip(np.sqrt(w * w + z * z), 0.0, 1.0))
    return total, heading, inclination


def rmse_deg(q_est: np.ndarray, q_true: np.ndarray, mask: np.ndarray | None = None) -> ErrorRmse:
    """RMSE in degrees of the three error angles over the samples selected by ``mask`` (NaN samples ignored).

    Parameters
    ----------
    q_est, q_true
        (N, 4) quaternions, wxyz, same convention.
    mask
        (N,) bool, the samples to score; all when ``None``.
    """
    angles = earth_errors_rad(q_est, q_true)
    if mask is not None:
        angles = tuple(a[np.asarray(mask, bool)] for a in angles)

    def rms(a: np.ndarray) -> float:
        a = a[np.isfinite(a)]
        if a.size == 0:
            raise ValueError("no finite samples to score")
        return float(np.degrees(np.sqrt(np.mean(a * a))))

    return ErrorRmse(*(rms(a) for a in angles))
