"""Magnetometer hard- and soft-iron correction from an ellipsoid fit to a slow figure-eight.

In a clean environment the raw samples of a turning magnetometer lie on an ellipsoid: its centre is the hard-iron
offset (fields fixed to the sensor board), its shape the soft-iron distortion (material that bends the field).
The fit is algebraic first (linear least squares on the general quadric, no starting guess needed) and is then
optionally refined by nonlinear least squares on the geometric residual ``|W (m - o)| - F``.
"""

from __future__ import annotations

import numpy as np
from scipy.optimize import least_squares

from glove.calibration.coverage import sphere_coverage, spread
from glove.calibration.result import MagCalibration
from glove.messages import QT_TRANSLATE_NOOP

#: Samples needed (nine quadric coefficients, with margin).
MIN_SAMPLES = 30
#: Fraction of direction cells a good figure-eight visits.
MIN_COVERAGE = 0.5
#: Isotropy of the directions below which the ellipsoid is poorly determined.
MIN_SPREAD = 0.2
#: Residual above which the environment was not clean (or the sensor moved through a disturbance), as a fraction
#: of the field.
MAX_RELATIVE_RESIDUAL = 0.03


def _sqrtm_spd(m: np.ndarray) -> np.ndarray:
    w, v = np.linalg.eigh(m)
    return (v * np.sqrt(w)) @ v.T


def fit_ellipsoid(mag_uT: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Algebraic ellipsoid fit: centre (3,) and shape ``M`` (3, 3) with ``(m - c)^T M (m - c) = 1``.

    Solves ``D v = 1`` in the least-squares sense, ``D`` the rows ``[x², y², z², 2yz, 2xz, 2xy, 2x, 2y, 2z]``,
    on samples centred and scaled first for conditioning.

    Raises
    ------
    ValueError
        When the fitted quadric is not an ellipsoid (too few directions visited, or no rotation at all).
    """
    m = np.asarray(mag_uT, dtype=float)
    mu = m.mean(axis=0)
    scale = np.sqrt(np.mean(np.sum((m - mu) ** 2, axis=1)))
    if not scale > 0:
        raise ValueError("the magnetometer samples do not vary: turn the sensor through a figure-eight")
    x, y, z = ((m - mu) / scale).T
    D = np.column_stack((x * x, y * y, z * z, 2 * y * z, 2 * x * z, 2 * x * y, 2 * x, 2 * y, 2 * z))
    v, *_ = np.linalg.lstsq(D, np.ones(len(m)), rcond=None)
    A = np.array([[v[0], v[5], v[4]], [v[5], v[1], v[3]], [v[4], v[3], v[2]]])
    b = v[6:]
    try:
        centre = -np.linalg.solve(A, b)
    except np.linalg.LinAlgError:
        raise ValueError("the magnetometer samples do not determine an ellipsoid: cover more directions") from None
    k = 1.0 + centre @ A @ centre
    M = A / k
    if not np.all(np.linalg.eigvalsh(M) > 0):
        raise ValueError("the fitted quadric is not an ellipsoid: cover more directions in the figure-eight")
    return mu + scale * centre, M / scale**2


def fit_magnetometer(mag_uT: np.ndarray, field_uT: float | None = None, refine: bool = True) -> MagCalibration:
    """Hard- and soft-iron correction from samples of a slow figure-eight.

    Parameters
    ----------
    mag_uT
        (N, 3) raw samples, uT, turning through as many directions as possible.
    field_uT
        Local field strength the corrected samples should have; when ``None`` the correction preserves volume
        (``det(soft_iron) = 1``) and the field is the geometric-mean radius of the ellipsoid.
    refine
        Polish the algebraic fit by nonlinear least squares on the geometric residual.

    Returns
    -------
    A :class:`MagCalibration` (``soft_iron`` symmetric positive definite) with residual and coverage figures.
    """
    m = np.asarray(mag_uT, dtype=float)
    if m.ndim != 2 or m.shape[1] != 3:
        raise ValueError(f"mag_uT must have shape (N, 3), got {m.shape}")
    m = m[np.all(np.isfinite(m), axis=1)]
    if len(m) < MIN_SAMPLES:
        raise ValueError(f"need at least {MIN_SAMPLES} finite samples, got {len(m)}")
    centre, M = fit_ellipsoid(m)
    radius = float(np.linalg.det(M) ** (-1.0 / 6.0))
    target = radius if field_uT is None else float(field_uT)
    if not target > 0:
        raise ValueError(f"field_uT must be positive, got {field_uT!r}")
    W = target * _sqrtm_spd(M)

    if refine:
        iu = np.triu_indices(3)

        def unpack(p: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
            w = np.zeros((3, 3))
            w[iu] = p[3:]
            return p[:3], w + np.triu(w, 1).T

        def residuals(p: np.ndarray) -> np.ndarray:
            c, w = unpack(p)
            return np.linalg.norm((m - c) @ w.T, axis=1) - target

        fit = least_squares(residuals, np.concatenate((centre, W[iu])), method="lm")
        c, w = unpack(fit.x)
        # Keep the refinement only if it is still a proper (positive definite) correction.
        if np.all(np.linalg.eigvalsh(w) > 0):
            centre, W = c, w
        if field_uT is None:
            # Restore the volume-preserving normalisation the free scale of W may have drifted from.
            k = np.linalg.det(W) ** (-1.0 / 3.0)
            W, target = W * k, target * k

    corrected = (m - centre) @ W.T
    residual = float(np.sqrt(np.mean((np.linalg.norm(corrected, axis=1) - target) ** 2)))
    cov, spr = sphere_coverage(corrected), spread(corrected)
    problems = []
    if cov < MIN_COVERAGE:
        problems.append(QT_TRANSLATE_NOOP("glove", "figure-eight covered {covered} of directions (need "
                                                   "{needed})").format(
            covered=f"{cov:.0%}", needed=f"{MIN_COVERAGE:.0%}"))
    if spr < MIN_SPREAD:
        problems.append(QT_TRANSLATE_NOOP("glove", "directions bunched on one side (spread {spread} < "
                                                   "{needed})").format(
            spread=f"{spr:.2f}", needed=f"{MIN_SPREAD}"))
    if residual > MAX_RELATIVE_RESIDUAL * target:
        problems.append(QT_TRANSLATE_NOOP("glove", "residual {residual} uT is large: move away from steel and "
                                                   "electronics and repeat").format(residual=f"{residual:.2f}"))
    return MagCalibration(hard_iron_uT=centre, soft_iron=W, field_uT=target, residual_uT=residual, coverage=cov,
                          spread=spr, problems=tuple(problems))
